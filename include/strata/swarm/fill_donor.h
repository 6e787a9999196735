#pragma once

#include <vector>

namespace strata::Swarm
{
  /** How many of a new particle's nearest particles vote on its material
   * (fill_donor). */
  inline constexpr unsigned int fill_voters = 5;

  /**
   * The particle whose properties a particle added by the population
   * control takes (doc/method.md section 4, fill): among the fill_voters
   * particles nearest to it (@p distance_squared, one per candidate), the
   * material most of them carry (@p material; a tie goes to the material of
   * the nearest), and of that material the nearest particle. Where all
   * candidates carry one material this is the nearest particle; near a
   * stray particle of another material it is not that particle, so the
   * fill does not multiply it. Returns an index into the arrays (which must
   * not be empty).
   */
  unsigned int
  fill_donor(const std::vector<double> &distance_squared, const std::vector<double> &material);
} // namespace strata::Swarm
