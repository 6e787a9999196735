#pragma once

#include <cstdint>
#include <cstring>

namespace strata::Core
{
  /**
   * A 64-bit hash (FNV-1a over the bytes) of a sequence of numbers, to tell
   * whether the inputs of a computation are bit-for-bit those of an earlier
   * one without storing them: equal sequences give equal fingerprints, and
   * any change of a bit changes it (except with a chance of about 2^-64).
   * Used to keep an assembled matrix whose inputs did not change
   * (doc/method.md, section 9, 'Keeping the matrix').
   */
  class Fingerprint
  {
  public:
    void
    add(const double x)
    {
      std::uint64_t bits;
      std::memcpy(&bits, &x, sizeof bits);
      add(bits);
    }

    void
    add(const std::uint64_t bits)
    {
      for (unsigned int byte = 0; byte < 8; ++byte)
      {
        hash ^= (bits >> (8 * byte)) & 0xffu;
        hash *= 1099511628211ull;
      }
    }

    std::uint64_t
    value() const
    {
      return hash;
    }

  private:
    std::uint64_t hash = 14695981039346656037ull;
  };
} // namespace strata::Core
