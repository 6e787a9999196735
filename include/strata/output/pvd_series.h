#pragma once

#include <string>
#include <vector>

namespace strata::Output
{
  /**
   * The PVD time-series index `solution.pvd`: one entry per output step and
   * part (part 0: the fields, part 1: the particles), which ParaView opens
   * as one multiblock series. Written by rank 0 after every output step
   * (write a temporary file, then rename), and only after the files it
   * lists are complete.
   */
  class PvdSeries
  {
  public:
    explicit PvdSeries(std::string filename);

    /** Add @p file (relative to the PVD's folder) for @p time and @p part. */
    void
    add(double time, unsigned int part, const std::string &file);

    /** Write the index (call on rank 0). */
    void
    write() const;

    /** The entries so far as text (for a checkpoint; times exact). */
    std::string
    save() const;

    /** Replace the entries by those of save(): a resumed run drops the
     * entries written after its checkpoint. */
    void
    load(const std::string &text);

  private:
    struct Entry
    {
      double       time;
      unsigned int part;
      std::string  file;
    };
    std::string        filename;
    std::vector<Entry> entries;
  };
} // namespace strata::Output
