#include <strata/core/input_error.h>
#include <strata/core/named_list.h>
#include <strata/core/nearest_name.h>

#include <algorithm>
#include <cmath>
#include <sstream>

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

  std::string
  format_number(const double value)
  {
    std::ostringstream s;
    s.precision(12);
    s << value;
    return s.str();
  }

  double
  parse_number(const std::string &text,
               const PrmReader   &reader,
               const std::string &path)
  {
    std::size_t used = 0;
    double      value;
    try
      {
        value = std::stod(text, &used);
      }
    catch (...)
      {
        used = 0;
      }
    if (used == 0 || trim(text.substr(used)).size() > 0 || !std::isfinite(value))
      throw_input_error(reader,
                        path,
                        "'" + text + "' is not a finite number");
    return value;
  }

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
    const bool named = std::any_of(items.begin(), items.end(), [](auto &s) {
      return s.find(':') != std::string::npos;
    });
    if (!named)
      {
        if (items.size() == 1)
          return std::vector<std::string>(names.size(), items[0]);
        if (items.size() != names.size())
          throw_input_error(reader,
                            path,
                            "has " + std::to_string(items.size()) + " entries for " +
                              std::to_string(names.size()) +
                              " materials; give one, one per material, or "
                              "'name: value' entries");
        return items;
      }
    std::vector<std::string> words(names.size(), fallback);
    for (const auto &item : items)
      {
        const auto colon = item.find(':');
        if (colon == std::string::npos)
          throw_input_error(reader, path,
                            "mixes named and unnamed entries ('" + item + "')");
        const std::string name = trim(item.substr(0, colon));
        const auto        it   = std::find(names.begin(), names.end(), name);
        if (it == names.end())
          throw_input_error(reader, path,
                            "names an unknown material '" + name + "'" +
                              did_you_mean(name, names));
        words[it - names.begin()] = trim(item.substr(colon + 1));
      }
    return words;
  }

  std::vector<double>
  parse_material_values(const std::string              &text,
                        const std::vector<std::string> &names,
                        const PrmReader                &reader,
                        const std::string              &path,
                        const bool                      fallback_allowed,
                        const double                    fallback)
  {
    const std::vector<std::string> items = split_list(text);
    const bool named = std::any_of(items.begin(), items.end(), [](auto &s) {
      return s.find(':') != std::string::npos;
    });

    if (items.empty())
      {
        if (fallback_allowed)
          return std::vector<double>(names.size(), fallback);
        throw_input_error(reader,
                          path,
                          "needs a value for each material (" +
                            std::to_string(names.size()) + ")");
      }

    if (!named)
      {
        if (items.size() == 1)
          return std::vector<double>(names.size(),
                                     parse_number(items[0], reader, path));
        if (items.size() != names.size())
          throw_input_error(reader,
                            path,
                            "has " + std::to_string(items.size()) +
                              " values for " + std::to_string(names.size()) +
                              " materials; give one value, one per material, "
                              "or 'name: value' entries");
        std::vector<double> values;
        for (const auto &item : items)
          values.push_back(parse_number(item, reader, path));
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
                            "names an unknown material '" + name + "'" +
                              did_you_mean(name, names));
        const auto i = static_cast<std::size_t>(it - names.begin());
        if (given[i])
          throw_input_error(reader,
                            path,
                            "gives material '" + name + "' twice");
        values[i] = parse_number(trim(item.substr(colon + 1)), reader, path);
        given[i]  = true;
      }
    if (!fallback_allowed)
      for (std::size_t i = 0; i < names.size(); ++i)
        if (!given[i])
          throw_input_error(reader,
                            path,
                            "has no value for material '" + names[i] + "'");
    return values;
  }
  std::vector<std::pair<std::string, double>>
  parse_constants(const std::string &text, const PrmReader &reader, const std::string &path)
  {
    std::vector<std::pair<std::string, double>> constants;
    for (const auto &item : split_list(text))
      {
        const auto eq = item.find('=');
        if (eq == std::string::npos)
          throw_input_error(reader, path, "entry '" + item + "' needs the form 'name = value'");
        std::string name = item.substr(0, eq);
        name.erase(name.find_last_not_of(' ') + 1);
        constants.emplace_back(name, parse_number(item.substr(eq + 1), reader, path));
      }
    return constants;
  }
} // namespace strata::Core
