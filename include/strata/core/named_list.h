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
   * The position of the first @p c in @p text outside parentheses, or
   * std::string::npos. muparser reads "a, b" as two expressions and keeps
   * the value of the last, so a ',' outside parentheses in a condition is a
   * mistake (min(a, b) is not).
   */
  std::size_t
  find_top_level(const std::string &text, char c);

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
   * and wrong counts throw an InputError that points at the parameter. A
   * value that looks like an expression (letters, parentheses, operators)
   * is answered with the accepted forms and @p expression_hint, which says
   * where a varying value can be had instead.
   */
  std::vector<double>
  parse_material_values(const std::string              &text,
                        const std::vector<std::string> &names,
                        const PrmReader                &reader,
                        const std::string              &path,
                        bool                            fallback_allowed = false,
                        double                          fallback         = 0.,
                        const std::string              &expression_hint  = "");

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
   * The entries of a per-material list whose values may be expressions, as
   * text: the forms of parse_material_values() (one for all, one per
   * material, 'name: value'), every material given; entries are separated
   * by the commas outside parentheses (so 'min(a, b)' is one), and an entry
   * is named where the text before its first ':' is a material name (so
   * 'y > 0.5 ? 1 : 2' is not). Errors name @p path.
   */
  std::vector<std::string>
  parse_material_entries(const std::string              &text,
                         const std::vector<std::string> &names,
                         const PrmReader                &reader,
                         const std::string              &path);

  /** Whether @p text reads as one finite number (and nothing else). */
  bool
  is_number(const std::string &text);

  /**
   * Named constants 'a = 1, b = 2e3' for muparser expressions, from the
   * parameter @p path. A name is an ASCII identifier ([A-Za-z_][A-Za-z0-9_]*)
   * of at most 64 characters that is not reserved_expression_names(); a
   * malformed entry, an invalid, reserved or repeated name throws an
   * InputError naming @p path (muparser itself would throw mu::ParserError,
   * or silently let the constant shadow a variable or function).
   */
  std::vector<std::pair<std::string, double>>
  parse_constants(const std::string &text, const PrmReader &reader, const std::string &path);

  /**
   * The names an expression constant may not take: the variables x, y, z,
   * t, T, the constants pi, _pi, _e and every muparser and deal.II
   * FunctionParser function (sin, if, pow, ...).
   */
  const std::vector<std::string> &
  reserved_expression_names();

  /**
   * @p text cut to @p max_length characters with "... (N characters)"
   * appended when it is longer: for messages that quote user input, which
   * may be a whole (huge) line.
   */
  std::string
  abbreviate(const std::string &text, std::size_t max_length);

  /** The items quoted and separated by commas: 'a', 'b' (for messages). */
  std::string
  quoted_list(const std::vector<std::string> &items);

  /** A number as a user would write it (shortest form, e.g. 1e+21, -1). */
  std::string
  format_number(double value);

  /** Parse a number, throwing an InputError naming @p path if it is not one. */
  double
  parse_number(const std::string &text, const PrmReader &reader, const std::string &path);
} // namespace strata::Core
