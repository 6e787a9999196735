#include <algorithm>
#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>
#include <cctype>
#include <deal.II/base/exceptions.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <strata/core/input_error.h>
#include <strata/core/nearest_name.h>
#include <strata/core/prm_reader.h>
#include <tuple>

namespace strata::Core
{
  namespace
  {
    std::string
    trim(const std::string &s)
    {
      const auto first = s.find_first_not_of(" \t\r\n");
      if (first == std::string::npos)
        return "";
      const auto last = s.find_last_not_of(" \t\r\n");
      return s.substr(first, last - first + 1);
    }

    std::string
    join(const std::vector<std::string> &parts, const std::string &name)
    {
      std::string out;
      for (const auto &p : parts)
        out += p + "/";
      if (name.empty() && !out.empty())
        out.pop_back();
      return out + name;
    }

    /** Remove a comment (an unescaped '#'), turning "\#" into "#". */
    std::string
    strip_comment(const std::string &line)
    {
      std::string out;
      for (std::size_t i = 0; i < line.size(); ++i)
      {
        if (line[i] == '\\' && i + 1 < line.size() && line[i + 1] == '#')
        {
          out.push_back('#');
          ++i;
        }
        else if (line[i] == '#')
          break;
        else
          out.push_back(line[i]);
      }
      return out;
    }

    /** The options of a "[Selection a|b|c ]" pattern description. */
    std::vector<std::string>
    selection_options(const std::string &description)
    {
      const std::string key = "[Selection ";
      const auto        at  = description.find(key);
      if (at == std::string::npos)
        return {};
      const auto  end  = description.find(']', at);
      std::string body = trim(description.substr(at + key.size(), end - at - key.size()));
      std::vector<std::string> options;
      std::stringstream        ss(body);
      for (std::string item; std::getline(ss, item, '|');)
        options.push_back(trim(item));
      return options;
    }

    /**
     * Top-level subsections of other geodynamics codes (mostly ASPECT's
     * names) and where their content lives in Strata; asked only when the
     * edit distance finds no near name.
     */
    std::string
    foreign_subsection_hint(const std::string &name)
    {
      struct Foreign
      {
        const char *name, *strata, *detail;
      };
      static const Foreign table[] = {
        {"Material model", "Materials", ""},
        {"Compositional fields", "Materials", "'Names' and 'Layout'"},
        {"Initial composition model", "Materials", "'Layout'"},
        {"Boundary velocity model", "Boundary conditions", ""},
        {"Boundary traction model", "Boundary conditions", "'open' is zero traction"},
        {"Boundary temperature model", "Temperature", "'Fixed temperature'"},
        {"Initial temperature model", "Temperature", "'Initial temperature'"},
        {"Heating model", "Temperature", "'Internal heating'"},
        {"Geometry model", "Geometry", ""},
        {"Mesh refinement", "Geometry", "'Global refinement' and 'Refinement regions'"},
        {"Gravity model", "Gravity", ""},
        {"Solver parameters", "Stokes solver", ""},
        {"Time stepping", "Time", ""},
        {"Checkpointing", "Checkpoints", ""},
      };
      std::string lower;
      for (const char c : name)
        lower.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
      for (const auto &f : table)
      {
        std::string candidate;
        for (const char *c = f.name; *c; ++c)
          candidate.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(*c))));
        if (candidate == lower)
          return std::string(" (Strata's subsection for this is '") + f.strata + "'" +
                 (*f.detail ? std::string(": ") + f.detail : std::string()) + ")";
      }
      return "";
    }

    /** The keyword @p word stands for when written in another case. */
    std::string
    keyword_in_other_case(const std::string &word)
    {
      std::string lower;
      for (const char c : word)
        lower.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(c))));
      for (const char *keyword : {"set", "subsection", "end", "include"})
        if (lower == keyword && word != keyword)
          return keyword;
      return "";
    }

    /** "is a directory, not a parameter file (it holds a.prm, ...)" */
    std::string
    directory_message(const std::filesystem::path &path)
    {
      std::vector<std::string> prm_files;
      std::error_code          error;
      for (const auto &entry : std::filesystem::directory_iterator(path, error))
        if (entry.path().extension() == ".prm")
          prm_files.push_back(entry.path().filename().string());
      std::sort(prm_files.begin(), prm_files.end());
      std::string hint;
      for (std::size_t i = 0; i < prm_files.size() && i < 3; ++i)
        hint += (i ? ", " : " (it holds ") + prm_files[i];
      if (!hint.empty())
        hint += prm_files.size() > 3 ? ", ...)" : ")";
      return "is a directory, not a parameter file" + hint;
    }
  } // namespace

  PrmReader::PrmReader(dealii::ParameterHandler &prm)
      : prm(prm)
  {
    // The declared tree from the handler's JSON export, the
    // machine-readable form that ParameterHandler reads back itself
    // (parse_input_from_json): names unmangled, and with each entry its
    // default and its pattern's description.
    std::stringstream json;
    prm.print_parameters(json, dealii::ParameterHandler::JSON);
    boost::property_tree::ptree tree;
    boost::property_tree::read_json(json, tree);
    const auto is_entry = [](const boost::property_tree::ptree &node)
    {
      const auto d = node.find("default_value");
      const auto p = node.find("pattern_description");
      return d != node.not_found() && d->second.empty() && p != node.not_found() &&
             p->second.empty();
    };
    std::vector<std::tuple<const boost::property_tree::ptree *, Node *, std::string>> todo{
      {&tree, &declared, ""}};
    while (!todo.empty())
    {
      const auto [node, into, path] = todo.back();
      todo.pop_back();
      for (const auto &[name, child] : *node)
        if (is_entry(child))
        {
          const std::string full = path.empty() ? name : path + "/" + name;
          into->entries.insert(name);
          defaults[full] = child.get<std::string>("default_value");
          patterns[full] = child.get<std::string>("pattern_description");
        }
        else
          todo.emplace_back(&child,
                            &into->subsections[name],
                            path.empty() ? name : path + "/" + name);
    }
  }

  void
  PrmReader::parse_file(const std::string &filename)
  {
    // An ifstream opens a directory on Linux and reads nothing from it,
    // which would run the defaults.
    if (std::filesystem::is_directory(filename))
      throw InputError("'" + filename + "' " + directory_message(filename));
    std::ifstream in(filename);
    if (!in)
      throw InputError(
        "cannot open the parameter file '" + filename + "': " +
        (std::filesystem::exists(filename) ? "it exists but is not readable" : "no such file"));
    if (main_filename.empty())
      main_filename = filename;
    parse_stream(in, filename, 0);
  }

  void
  PrmReader::parse_string(const std::string &text, const std::string &name)
  {
    if (main_filename.empty())
      main_filename = name;
    std::istringstream in(text);
    parse_stream(in, name, 0);
  }

  void
  PrmReader::parse_stream(std::istream &in, const std::string &name, const unsigned int depth)
  {
    if (depth > 16)
      throw InputError(name + ": include files nested more than 16 deep "
                              "(an include cycle?)");

    std::vector<std::string>            path;
    std::vector<unsigned int>           opened_at;
    std::map<std::string, unsigned int> set_here; // duplicates in this file
    unsigned int                        line_number = 0;

    for (std::string raw; std::getline(in, raw);)
    {
      ++line_number;
      const unsigned int first_line = line_number;
      std::string        line       = strip_comment(raw);
      // A trailing backslash continues the line.
      while (!trim(line).empty() && trim(line).back() == '\\')
      {
        line = trim(line);
        line.pop_back();
        std::string next;
        if (!std::getline(in, next))
          break;
        ++line_number;
        line += " " + trim(strip_comment(next));
      }
      const std::string t = trim(line);
      if (t.empty())
        continue;

      const std::string location = name + ":" + std::to_string(first_line) + ": ";
      const Node       *node     = find_node(path);

      if (t.rfind("subsection ", 0) == 0 || t == "subsection")
      {
        const std::string sub = trim(t.substr(10));
        if (sub.empty())
          throw InputError(location + "'subsection' needs a name");
        if (node->subsections.count(sub) == 0)
        {
          std::vector<std::string> names;
          for (const auto &s : node->subsections)
            names.push_back(s.first);
          std::string hint = did_you_mean(sub, names);
          if (hint.empty() && node->entries.count(sub))
            hint = " ('" + sub + "' is a parameter: write 'set " + sub + " = ...')";
          if (hint.empty() && path.empty())
            hint = foreign_subsection_hint(sub);
          throw InputError(
            location + "unknown subsection '" + sub + "'" +
            (path.empty() ? std::string(" at top level") : " in '" + join(path, "") + "'") + hint);
        }
        path.push_back(sub);
        opened_at.push_back(first_line);
      }
      else if (t == "end")
      {
        if (path.empty())
          throw InputError(location + "'end' without a matching 'subsection'");
        path.pop_back();
        opened_at.pop_back();
      }
      else if (t.rfind("set ", 0) == 0)
      {
        const auto eq = t.find('=');
        if (eq == std::string::npos)
          throw InputError(location + "cannot parse '" + t + "': expected 'set NAME = VALUE'");
        const std::string entry = trim(t.substr(4, eq - 4));
        const std::string value = trim(t.substr(eq + 1));
        const std::string full  = join(path, entry);
        if (set_here.count(full))
          throw InputError(location + "'" + full + "' is already set on line " +
                           std::to_string(set_here[full]) + " of this file");
        set_here[full] = first_line;
        set_value(path, entry, value, location, {name, first_line});
        ++n_file_sets;
      }
      else if (t.rfind("include ", 0) == 0)
      {
        std::filesystem::path file = trim(t.substr(8));
        if (file.is_relative())
          file = std::filesystem::path(name).parent_path() / file;
        if (std::filesystem::is_directory(file))
          throw InputError(location + "cannot include '" + file.string() + "': it " +
                           directory_message(file));
        std::ifstream included(file);
        if (!included)
          throw InputError(location + "cannot open the included file '" + file.string() + "'");
        if (!path.empty())
          throw InputError(location + "'include' is only allowed at top level");
        parse_stream(included, file.string(), depth + 1);
      }
      else
      {
        const std::string keyword = keyword_in_other_case(t.substr(0, t.find_first_of(" \t")));
        if (!keyword.empty())
          throw InputError(location + "cannot parse '" + t +
                           "': keywords are lower case (did you mean '" + keyword + "'?)");
        throw InputError(location + "cannot parse '" + t +
                         "': expected 'set NAME = VALUE', "
                         "'subsection NAME', 'end' or 'include FILE'");
      }
    }

    if (in.bad())
      throw InputError(name + ": cannot read the file after line " + std::to_string(line_number));
    if (!path.empty())
      throw InputError(name + ":" + std::to_string(opened_at.back()) + ": subsection '" +
                       path.back() + "' is not closed with 'end'");
  }

  const PrmReader::Node *
  PrmReader::find_node(const std::vector<std::string> &path) const
  {
    const Node *node = &declared;
    for (const auto &p : path)
    {
      const auto it = node->subsections.find(p);
      if (it == node->subsections.end())
        return nullptr;
      node = &it->second;
    }
    return node;
  }

  void
  PrmReader::set_value(const std::vector<std::string> &subsections,
                       const std::string              &name,
                       const std::string              &value,
                       const std::string              &location,
                       const Origin                   &origin)
  {
    const std::string full = join(subsections, name);
    const Node       *node = find_node(subsections);
    if (node == nullptr)
      throw InputError(location + "unknown subsection in '" + full + "'");
    if (node->entries.count(name) == 0)
    {
      std::vector<std::string> names(node->entries.begin(), node->entries.end());
      std::string              hint = did_you_mean(name, names);
      if (hint.empty())
      {
        // Perhaps the parameter exists, but in another subsection.
        std::vector<std::pair<std::vector<std::string>, const Node *>> todo{{{}, &declared}};
        while (!todo.empty() && hint.empty())
        {
          auto [p, n] = todo.back();
          todo.pop_back();
          if (n->entries.count(name) && p != subsections)
            hint = " ('" + name + "' is a parameter of " +
                   (p.empty() ? std::string("the top level") : "subsection '" + join(p, "") + "'") +
                   ")";
          for (const auto &s : n->subsections)
          {
            auto q = p;
            q.push_back(s.first);
            todo.emplace_back(q, &s.second);
          }
        }
      }
      throw InputError(
        location + "unknown parameter '" + name + "'" +
        (subsections.empty() ?
           std::string(" at top level") :
           " in subsection '" + full.substr(0, full.size() - name.size() - 1) + "'") +
        hint);
    }

    // The value is checked against the entry's own pattern (rebuilt from
    // its description by deal.II's pattern factory) before it is set, so
    // that the message comes from the declaration, not from an exception.
    const std::string &description = patterns.at(full);
    const auto         pattern     = dealii::Patterns::pattern_factory(description);
    if (pattern && !pattern->match(value))
    {
      std::string hint;
      const auto  options = selection_options(description);
      if (!options.empty())
        hint = did_you_mean(value, options);
      throw InputError(location + "invalid value '" + value + "' for '" + full + "': expected " +
                       description + hint);
    }
    for (const auto &s : subsections)
      prm.enter_subsection(s);
    prm.set(name, value);
    for (unsigned int i = 0; i < subsections.size(); ++i)
      prm.leave_subsection();
    origins[full] = origin;
    values[full]  = value;
  }

  void
  PrmReader::apply_override(const std::string &assignment)
  {
    const auto eq = assignment.find('=');
    if (eq == std::string::npos)
      throw InputError("--set '" + assignment + "': expected --set \"Subsection/Name=value\"");
    const std::string        path_text = trim(assignment.substr(0, eq));
    const std::string        value     = trim(assignment.substr(eq + 1));
    std::vector<std::string> parts;
    std::stringstream        ss(path_text);
    for (std::string p; std::getline(ss, p, '/');)
      parts.push_back(trim(p));
    if (parts.empty() || parts.back().empty())
      throw InputError("--set '" + assignment + "': empty parameter name");
    const std::string name = parts.back();
    parts.pop_back();

    // Check the subsections one by one, for a precise message.
    std::vector<std::string> prefix;
    for (const auto &p : parts)
    {
      const Node *node = find_node(prefix);
      if (node->subsections.count(p) == 0)
      {
        std::vector<std::string> names;
        for (const auto &s : node->subsections)
          names.push_back(s.first);
        std::string hint = did_you_mean(p, names);
        if (hint.empty() && prefix.empty())
          hint = foreign_subsection_hint(p);
        throw InputError("--set '" + assignment + "': unknown subsection '" + p + "'" + hint);
      }
      prefix.push_back(p);
    }
    set_value(parts, name, value, "--set '" + assignment + "': ", {"--set", 0});
  }

  bool
  PrmReader::is_set(const std::string &path) const
  {
    return origins.count(path) > 0;
  }

  bool
  PrmReader::is_changed(const std::string &path) const
  {
    if (!is_set(path))
      return false;
    const auto d = defaults.find(path);
    return d == defaults.end() || trim(values.at(path)) != d->second;
  }

  unsigned int
  PrmReader::n_set_in_files() const
  {
    return n_file_sets;
  }

  void
  PrmReader::warn(const std::string &path, const std::string &what) const
  {
    recorded_warnings.push_back(where(path) + ": " + what);
  }

  void
  PrmReader::warn(const std::string &message) const
  {
    recorded_warnings.push_back(message);
  }

  const std::vector<std::string> &
  PrmReader::warnings() const
  {
    return recorded_warnings;
  }

  std::vector<std::string>
  PrmReader::set_paths_under(const std::string &prefix) const
  {
    std::vector<std::string> out;
    for (const auto &o : origins)
      if (o.first.rfind(prefix, 0) == 0 && is_changed(o.first))
        out.push_back(o.first);
    return out;
  }

  std::string
  PrmReader::where(const std::string &path) const
  {
    const auto it = origins.find(path);
    if (it == origins.end())
      return (main_filename.empty() ? std::string("input") : main_filename) + ": '" + path +
             "' (default value)";
    if (it->second.line == 0)
      return "--set '" + path + "'";
    return it->second.file + ":" + std::to_string(it->second.line) + ": '" + path + "'";
  }

  const std::string &
  PrmReader::main_file() const
  {
    return main_filename;
  }

  std::vector<std::string>
  PrmReader::declared_entries(const std::string &subsection_path) const
  {
    std::vector<std::string> parts;
    std::stringstream        ss(subsection_path);
    for (std::string p; std::getline(ss, p, '/');)
      if (!p.empty())
        parts.push_back(p);
    const Node *node = find_node(parts);
    if (node == nullptr)
      return {};
    return {node->entries.begin(), node->entries.end()};
  }

  void
  throw_input_error(const PrmReader &reader, const std::string &path, const std::string &what)
  {
    throw InputError(reader.where(path) + ": " + what);
  }
} // namespace strata::Core
