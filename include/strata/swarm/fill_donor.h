#pragma once

#include <vector>

namespace strata::Swarm
{
  /** The most voters fill_donor counts. */
  inline constexpr unsigned int max_fill_voters = 16;

  /**
   * The particle whose properties a particle added by the population
   * control takes (doc/method.md section 4, fill): among the @p voters
   * particles nearest to it (@p distance_squared, one per candidate), the
   * material most of them carry (@p material; a tie goes to the material of
   * the nearest), and of that material the nearest particle. With one voter,
   * or where all voters carry one material, this is the nearest particle;
   * with several, near a stray particle of another material it is not that
   * particle. Returns an index into the arrays (which must not be empty);
   * 1 <= voters <= max_fill_voters.
   */
  unsigned int
  fill_donor(const std::vector<double> &distance_squared,
             const std::vector<double> &material,
             unsigned int               voters);
} // namespace strata::Swarm
