#pragma once

#include <strata/core/prm_reader.h>

#include <string>
#include <utility>
#include <vector>

namespace strata::Core
{
  /**
   * Split @p text at @p separator, trimming blanks; an empty text gives an
   * empty list.
   */
  std::vector<std::string>
  split_list(const std::string &text, char separator = ',');

  /**
   * Read a per-material list of numbers from the parameter @p path.
   *
   * Accepted forms, for materials @p names:
   * - a single number, which applies to every material: `1e21`;
   * - one number per material, in the order of @p names: `1, 3.3e3`;
   * - named entries `fluid: 1, block: 1e3`; materials that are not named take
   *   @p fallback, or are an error when @p fallback_allowed is false.
   *
   * Unknown material names (with the nearest valid name), malformed numbers
   * and wrong counts throw an InputError that points at the parameter.
   */
  std::vector<double>
  parse_material_values(const std::string              &text,
                        const std::vector<std::string> &names,
                        const PrmReader                &reader,
                        const std::string              &path,
                        bool                            fallback_allowed = false,
                        double                          fallback = 0.);

  /**
   * The same forms as parse_material_values(), for words (e.g. model
   * names): one for all, one per material, or 'name: word' entries; unnamed
   * materials take @p fallback.
   */
  std::vector<std::string>
  parse_material_words(const std::string              &text,
                       const std::vector<std::string> &names,
                       const PrmReader                &reader,
                       const std::string              &path,
                       const std::string              &fallback);

  /**
   * Named constants 'a = 1, b = 2e3' for muparser expressions, from the
   * parameter @p path; a malformed entry throws an InputError naming it.
   */
  std::vector<std::pair<std::string, double>>
  parse_constants(const std::string &text, const PrmReader &reader, const std::string &path);

  /** A number as a user would write it (shortest form, e.g. 1e+21, -1). */
  std::string
  format_number(double value);

  /** Parse a number, throwing an InputError naming @p path if it is not one. */
  double
  parse_number(const std::string &text,
               const PrmReader   &reader,
               const std::string &path);
} // namespace strata::Core
