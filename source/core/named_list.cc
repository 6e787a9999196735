#include <algorithm>
#include <cctype>
#include <cmath>
#include <sstream>
#include <strata/core/input_error.h>
#include <strata/core/named_list.h>
#include <strata/core/nearest_name.h>

namespace strata::Core
{
  namespace
  {
    std::string
    trim(const std::string &s)
    {
      const auto first = s.find_first_not_of(" \t");
      if (first == std::string::npos)
        return "";
      const auto last = s.find_last_not_of(" \t");
      return s.substr(first, last - first + 1);
    }
  } // namespace

  std::vector<std::string>
  split_list(const std::string &text, const char separator)
  {
    std::vector<std::string> out;
    if (trim(text).empty())
      return out;
    std::stringstream ss(text);
    for (std::string item; std::getline(ss, item, separator);)
      out.push_back(trim(item));
    if (!text.empty() && text.back() == separator)
      out.push_back("");
    return out;
  }

  std::size_t
  find_top_level(const std::string &text, const char c)
  {
    int depth = 0;
    for (std::size_t i = 0; i < text.size(); ++i)
      if (text[i] == '(')
        ++depth;
      else if (text[i] == ')')
        --depth;
      else if (text[i] == c && depth <= 0)
        return i;
    return std::string::npos;
  }

  std::string
  quoted_list(const std::vector<std::string> &items)
  {
    std::string list;
    for (const auto &item : items)
      list += (list.empty() ? "'" : ", '") + item + "'";
    return list;
  }

  std::string
  format_number(const double value)
  {
    std::ostringstream s;
    s.precision(12);
    s << value;
    return s.str();
  }

  bool
  is_number(const std::string &text)
  {
    std::size_t used = 0;
    try
    {
      const double value = std::stod(text, &used);
      return used > 0 && trim(text.substr(used)).empty() && std::isfinite(value);
    }
    catch (...)
    {
      return false;
    }
  }

  double
  parse_number(const std::string &text, const PrmReader &reader, const std::string &path)
  {
    if (!is_number(text))
      throw_input_error(reader, path, "'" + abbreviate(text, 60) + "' is not a finite number");
    return std::stod(text);
  }

  namespace
  {
    /** The unnamed forms of a per-material list of @p items: one for all,
     * or one per material; else an error naming @p path. */
    std::vector<std::string>
    unnamed_entries(const std::vector<std::string> &items,
                    const std::vector<std::string> &names,
                    const PrmReader                &reader,
                    const std::string              &path,
                    const std::string              &note)
    {
      if (items.size() == 1)
        return std::vector<std::string>(names.size(), items[0]);
      if (items.size() != names.size())
        throw_input_error(reader,
                          path,
                          "has " + std::to_string(items.size()) + " values for " +
                            std::to_string(names.size()) +
                            " materials; give one value, one per material, "
                            "or 'name: value' entries" +
                            note);
      return items;
    }

    /** Whether @p text, which is not a number, looks like an expression. */
    bool
    looks_like_expression(const std::string &text)
    {
      return std::any_of(text.begin(),
                         text.end(),
                         [](const char c)
                         {
                           return std::isalpha(static_cast<unsigned char>(c)) || c == '_' ||
                                  std::string("()*/^").find(c) != std::string::npos;
                         });
    }

    /** parse_number() for an entry of a per-material list of numbers. */
    double
    parse_material_number(const std::string &text,
                          const PrmReader   &reader,
                          const std::string &path,
                          const std::string &expression_hint)
    {
      try
      {
        return parse_number(text, reader, path);
      }
      catch (const InputError &e)
      {
        if (!looks_like_expression(text))
          throw;
        throw InputError(std::string(e.what()) + "; '" + path +
                         "' takes numbers, not expressions: one for every material, "
                         "one per material or 'name: value' entries" +
                         (expression_hint.empty() ? std::string() : "; " + expression_hint));
      }
    }
  } // namespace

  std::vector<std::string>
  parse_material_words(const std::string              &text,
                       const std::vector<std::string> &names,
                       const PrmReader                &reader,
                       const std::string              &path,
                       const std::string              &fallback)
  {
    const std::vector<std::string> items = split_list(text);
    if (items.empty())
      return std::vector<std::string>(names.size(), fallback);
    const bool named = std::any_of(items.begin(),
                                   items.end(),
                                   [](auto &s) { return s.find(':') != std::string::npos; });
    if (!named)
      return unnamed_entries(items, names, reader, path, "");
    std::vector<std::string> words(names.size(), fallback);
    for (const auto &item : items)
    {
      const auto colon = item.find(':');
      if (colon == std::string::npos)
        throw_input_error(reader, path, "mixes named and unnamed entries ('" + item + "')");
      const std::string name = trim(item.substr(0, colon));
      const auto        it   = std::find(names.begin(), names.end(), name);
      if (it == names.end())
        throw_input_error(reader,
                          path,
                          "names an unknown material '" + name + "'" + did_you_mean(name, names));
      words[it - names.begin()] = trim(item.substr(colon + 1));
    }
    return words;
  }

  std::vector<std::string>
  parse_material_entries(const std::string              &text,
                         const std::vector<std::string> &names,
                         const PrmReader                &reader,
                         const std::string              &path)
  {
    std::vector<std::string> items;
    for (std::string rest = text;;)
    {
      const auto comma = find_top_level(rest, ',');
      items.push_back(trim(rest.substr(0, comma)));
      if (comma == std::string::npos)
        break;
      rest = rest.substr(comma + 1);
    }
    if (items.size() == 1 && items[0].empty())
      throw_input_error(reader,
                        path,
                        "needs a value for each material (" + std::to_string(names.size()) + ")");
    const auto name_of = [](const std::string &item)
    {
      const auto colon = item.find(':');
      if (colon == std::string::npos)
        return std::string();
      const std::string name = trim(item.substr(0, colon));
      const bool        identifier =
        !name.empty() &&
        std::all_of(name.begin(),
                    name.end(),
                    [](const char c)
                    { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
      return identifier ? name : std::string();
    };
    const bool named = std::any_of(items.begin(),
                                   items.end(),
                                   [&](const auto &item) { return !name_of(item).empty(); });
    for (const auto &item : items)
      if (item.empty())
        throw_input_error(reader, path, "has an empty entry");
    if (!named)
      return unnamed_entries(items,
                             names,
                             reader,
                             path,
                             " (commas inside parentheses do not separate entries)");
    std::vector<std::string> entries(names.size());
    for (const auto &item : items)
    {
      const std::string name = name_of(item);
      if (name.empty())
        throw_input_error(reader,
                          path,
                          "mixes named and unnamed entries ('" + abbreviate(item, 40) +
                            "'); write 'name: value' for every entry");
      const auto it = std::find(names.begin(), names.end(), name);
      if (it == names.end())
        throw_input_error(reader,
                          path,
                          "names an unknown material '" + name + "'" + did_you_mean(name, names));
      auto &entry = entries[it - names.begin()];
      if (!entry.empty())
        throw_input_error(reader, path, "gives material '" + name + "' twice");
      entry = trim(item.substr(item.find(':') + 1));
      if (entry.empty())
        throw_input_error(reader, path, "has no value after '" + name + ":'");
    }
    for (std::size_t i = 0; i < names.size(); ++i)
      if (entries[i].empty())
        throw_input_error(reader, path, "has no value for material '" + names[i] + "'");
    return entries;
  }

  std::vector<double>
  parse_material_values(const std::string              &text,
                        const std::vector<std::string> &names,
                        const PrmReader                &reader,
                        const std::string              &path,
                        const bool                      fallback_allowed,
                        const double                    fallback,
                        const std::string              &expression_hint)
  {
    const std::vector<std::string> items = split_list(text);
    const bool                     named = std::any_of(items.begin(),
                                   items.end(),
                                   [](auto &s) { return s.find(':') != std::string::npos; });

    if (items.empty())
    {
      if (fallback_allowed)
        return std::vector<double>(names.size(), fallback);
      throw_input_error(reader,
                        path,
                        "needs a value for each material (" + std::to_string(names.size()) + ")");
    }

    if (!named)
    {
      if (items.size() == 1)
        return std::vector<double>(names.size(),
                                   parse_material_number(items[0], reader, path, expression_hint));
      if (items.size() != names.size())
        throw_input_error(reader,
                          path,
                          "has " + std::to_string(items.size()) + " values for " +
                            std::to_string(names.size()) +
                            " materials; give one value, one per material, "
                            "or 'name: value' entries");
      std::vector<double> values;
      for (const auto &item : items)
        values.push_back(parse_material_number(item, reader, path, expression_hint));
      return values;
    }

    std::vector<double> values(names.size(), fallback);
    std::vector<bool>   given(names.size(), false);
    for (const auto &item : items)
    {
      const auto colon = item.find(':');
      if (colon == std::string::npos)
        throw_input_error(reader,
                          path,
                          "mixes named and unnamed entries ('" + item +
                            "'); write 'name: value' for every entry");
      const std::string name = trim(item.substr(0, colon));
      const auto        it   = std::find(names.begin(), names.end(), name);
      if (it == names.end())
        throw_input_error(reader,
                          path,
                          "names an unknown material '" + name + "'" + did_you_mean(name, names));
      const auto i = static_cast<std::size_t>(it - names.begin());
      if (given[i])
        throw_input_error(reader, path, "gives material '" + name + "' twice");
      values[i] =
        parse_material_number(trim(item.substr(colon + 1)), reader, path, expression_hint);
      given[i] = true;
    }
    if (!fallback_allowed)
      for (std::size_t i = 0; i < names.size(); ++i)
        if (!given[i])
          throw_input_error(reader, path, "has no value for material '" + names[i] + "'");
    return values;
  }
  const std::vector<std::string> &
  reserved_expression_names()
  {
    // The coordinates and time, the temperature (reserved for expressions
    // of T), the constant Strata defines (pi) and muparser's own (_pi, _e),
    // and every function muparser and deal.II's FunctionParser know
    // (dealii::internal::FunctionParser::get_function_names(), deal.II 9.4).
    // Not 'e': neither defines it (Euler's number is '_e'), and scenes use
    // it as a strain rate (prm/maxwell-buildup.prm).
    static const std::vector<std::string> names = {
      "x",     "y",    "z",     "t",    "T",    "pi",       "_pi",  "_e",    "sin",   "cos",
      "tan",   "asin", "acos",  "atan", "sinh", "cosh",     "tanh", "asinh", "acosh", "atanh",
      "atan2", "log2", "log10", "log",  "ln",   "exp",      "sqrt", "sign",  "rint",  "abs",
      "min",   "max",  "sum",   "avg",  "if",   "int",      "ceil", "cot",   "csc",   "floor",
      "sec",   "pow",  "erf",   "erfc", "rand", "rand_seed"};
    return names;
  }

  std::string
  abbreviate(const std::string &text, const std::size_t max_length)
  {
    if (text.size() <= max_length)
      return text;
    return text.substr(0, max_length) + "... (" + std::to_string(text.size()) + " characters)";
  }

  std::vector<std::pair<std::string, double>>
  parse_constants(const std::string &text, const PrmReader &reader, const std::string &path)
  {
    constexpr std::size_t                       max_name_length = 64;
    std::vector<std::pair<std::string, double>> constants;
    for (const auto &item : split_list(text))
    {
      const auto eq = item.find('=');
      if (eq == std::string::npos)
        throw_input_error(reader,
                          path,
                          "entry '" + abbreviate(item, 40) + "' needs the form 'name = value'");
      const std::string name = trim(item.substr(0, eq));
      const bool identifier = !name.empty() && !std::isdigit(static_cast<unsigned char>(name[0])) &&
                              std::all_of(name.begin(),
                                          name.end(),
                                          [](const char c)
                                          {
                                            // ASCII only: std::isalnum would accept letters of the
                                            // locale.
                                            return (c >= 'a' && c <= 'z') ||
                                                   (c >= 'A' && c <= 'Z') ||
                                                   (c >= '0' && c <= '9') || c == '_';
                                          });
      if (!identifier)
        throw_input_error(reader,
                          path,
                          "'" + abbreviate(name, 40) +
                            "' is not a valid constant name: a name is a letter or '_' "
                            "followed by letters, digits and '_' (ASCII)");
      if (name.size() > max_name_length)
        throw_input_error(reader,
                          path,
                          "the constant name '" + abbreviate(name, 40) + "' is longer than " +
                            std::to_string(max_name_length) + " characters");
      const auto &reserved = reserved_expression_names();
      if (std::find(reserved.begin(), reserved.end(), name) != reserved.end())
      {
        std::string list;
        for (const auto &r : reserved)
          list += (list.empty() ? "" : ", ") + r;
        throw_input_error(reader,
                          path,
                          "'" + name +
                            "' is a reserved name (a variable, constant or function "
                            "of the expressions); reserved are " +
                            list);
      }
      for (const auto &c : constants)
        if (c.first == name)
          throw_input_error(reader, path, "defines '" + name + "' twice");
      constants.emplace_back(name, parse_number(trim(item.substr(eq + 1)), reader, path));
    }
    return constants;
  }
} // namespace strata::Core
