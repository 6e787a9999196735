#pragma once

#include <string>
#include <vector>

namespace strata::Core
{
  /**
   * Edit (Levenshtein) distance between two strings, ignoring case and
   * treating runs of blanks as one blank.
   */
  unsigned int
  edit_distance(const std::string &a, const std::string &b);

  /**
   * The candidate closest to @p name, or an empty string when none is close
   * enough to be a plausible misspelling (distance above a third of the
   * length, at least 2 allowed).
   */
  std::string
  nearest_name(const std::string &name, const std::vector<std::string> &candidates);

  /**
   * " (did you mean 'X'?)" for the nearest candidate, or an empty string.
   */
  std::string
  did_you_mean(const std::string &name, const std::vector<std::string> &candidates);
} // namespace strata::Core
