#include <boost/property_tree/json_parser.hpp>
#include <boost/property_tree/ptree.hpp>
#include <sstream>
#include <strata/checkpoint/resume_parameters.h>

namespace strata::Checkpoint
{
  namespace
  {
    using Tree = boost::property_tree::ptree;

    void
    flatten(const Tree &tree, const std::string &prefix, std::map<std::string, std::string> &out)
    {
      for (const auto &[name, node] : tree)
      {
        if (node.count("value") > 0)
          out[prefix + name] = node.get<std::string>("value");
        else
          flatten(node, prefix + name + "/", out);
      }
    }
  } // namespace

  std::map<std::string, std::string>
  flatten_parameters(const dealii::ParameterHandler &prm)
  {
    std::stringstream json;
    prm.print_parameters(json, dealii::ParameterHandler::JSON);
    Tree tree;
    boost::property_tree::read_json(json, tree);
    std::map<std::string, std::string> out;
    flatten(tree, "", out);
    return out;
  }

  std::string
  to_text(const std::map<std::string, std::string> &parameters)
  {
    std::ostringstream out;
    for (const auto &[path, value] : parameters)
      out << path << " = " << value << '\n';
    return out.str();
  }

  std::map<std::string, std::string>
  from_text(const std::string &text)
  {
    std::map<std::string, std::string> out;
    std::istringstream                 in(text);
    std::string                        line;
    while (std::getline(in, line))
    {
      const auto eq = line.find(" = ");
      if (eq != std::string::npos)
        out[line.substr(0, eq)] = line.substr(eq + 3);
    }
    return out;
  }

  bool
  may_change_on_resume(const std::string &path)
  {
    for (const char *prefix : {"Output/", "Checkpoints/"})
      if (path.rfind(prefix, 0) == 0)
        return true;
    for (const char *name : {"Output directory",
                             "Time/End time",
                             "Time/Maximum number of steps",
                             "Stokes solver/On nonconvergence",
                             "Nonlinear solver/On nonconvergence"})
      if (path == name)
        return true;
    return false;
  }

  std::string
  check_resume_parameters(const std::map<std::string, std::string> &saved,
                          const std::map<std::string, std::string> &now)
  {
    for (const auto &[path, value] : now)
    {
      if (may_change_on_resume(path))
        continue;
      const auto        it = saved.find(path);
      const std::string before =
        it == saved.end() ? "(not a parameter then)" : "'" + it->second + "'";
      if (it == saved.end() || it->second != value)
        return "'" + path + "' is '" + value + "', but the checkpoint was written with " + before +
               "; a resumed run must keep every parameter that defines the "
               "state and its "
               "evolution (only the output directory, the end time, the "
               "maximum number of steps, the Output and "
               "Checkpoints subsections and the reactions to nonconvergence "
               "may change)";
    }
    return "";
  }
} // namespace strata::Checkpoint
