#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>
#include <sstream>
#include <strata/core/parameter_printer.h>
#include <string>

namespace strata::Core
{
  namespace
  {
    using Tree = boost::property_tree::ptree;

    /** Word-wrap @p text into comment lines of at most ~78 characters. */
    void
    print_comment(std::ostream &out, const std::string &indent, const std::string &text)
    {
      std::istringstream words(text);
      std::string        line, word;
      while (words >> word)
      {
        if (!line.empty() && indent.size() + 2 + line.size() + 1 + word.size() > 78)
        {
          out << indent << "# " << line << '\n';
          line.clear();
        }
        line += (line.empty() ? "" : " ") + word;
      }
      if (!line.empty())
        out << indent << "# " << line << '\n';
    }

    void
    print_tree(std::ostream &out, const Tree &tree, const std::string &indent)
    {
      // Entries first, then subsections, as in deal.II's own output.
      for (const bool entries : {true, false})
        for (const auto &[name, node] : tree)
        {
          const bool is_entry = node.count("value") > 0;
          if (is_entry != entries)
            continue;
          if (is_entry)
          {
            const std::string value = node.get<std::string>("value");
            const std::string def   = node.get<std::string>("default_value");
            print_comment(out, indent, node.get<std::string>("documentation", ""));
            print_comment(out,
                          indent,
                          "Pattern: " + node.get<std::string>("pattern_description", ""));
            if (value != def)
              print_comment(out, indent, "Default: '" + def + "'");
            out << indent << "set " << name << " = " << value << "\n\n";
          }
          else
          {
            out << indent << "subsection " << name << '\n';
            print_tree(out, node, indent + "  ");
            out << indent << "end\n\n";
          }
        }
    }
  } // namespace

  void
  print_documented_parameters(const dealii::ParameterHandler &prm, std::ostream &out)
  {
    std::stringstream json;
    prm.print_parameters(json, dealii::ParameterHandler::JSON);
    Tree tree;
    boost::property_tree::read_json(json, tree);
    print_tree(out, tree, "");
  }
} // namespace strata::Core
