#include <boost/serialization/utility.hpp>
#include <boost/serialization/vector.hpp>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <strata/core/input_error.h>
#include <strata/fe/nodal_csv.h>
#include <strata/fe/node_key.h>

namespace strata::FE
{
  template <int dim>
  void
  write_nodal_csv(const std::string              &filename,
                  const std::vector<std::string> &value_names,
                  const std::vector<std::pair<dealii::Point<dim>, std::vector<double>>> &rows,
                  const MPI_Comm                                                         comm)
  {
    const auto  all = dealii::Utilities::MPI::gather(comm, rows, 0);
    std::string problem;
    if (dealii::Utilities::MPI::this_mpi_process(comm) == 0)
    {
      const std::string part = filename + ".tmp";
      {
        std::ofstream      out(part);
        static const char *axes[] = {"x", "y", "z"};
        for (unsigned int d = 0; d < dim; ++d)
          out << axes[d] << ",";
        for (unsigned int c = 0; c < value_names.size(); ++c)
          out << value_names[c] << (c + 1 < value_names.size() ? "," : "\n");
        out.precision(17);
        for (const auto &piece : all)
          for (const auto &[x, values] : piece)
          {
            for (unsigned int d = 0; d < dim; ++d)
              out << x[d] << ",";
            for (unsigned int c = 0; c < values.size(); ++c)
              out << values[c] << (c + 1 < values.size() ? "," : "\n");
          }
        out.close();
        if (!out)
        {
          std::remove(part.c_str());
          problem = "cannot write " + filename + " (disk full or output folder not writable?)";
        }
      }
      if (problem.empty() && std::rename(part.c_str(), filename.c_str()) != 0)
        problem = "cannot replace " + filename;
    }
    // Every rank stops alike, not only the one that writes.
    problem = dealii::Utilities::MPI::broadcast(comm, problem, 0);
    if (!problem.empty())
      throw Core::RunError(problem);
  }

  template <int dim>
  std::map<std::array<long long, dim>, std::vector<double>>
  read_nodal_csv(const std::string     &filename,
                 const unsigned int     n_values,
                 const std::string     &kind,
                 const Core::PrmReader &reader,
                 const std::string     &path)
  {
    std::ifstream in(filename);
    if (!in)
      Core::throw_input_error(reader, path, "cannot open '" + filename + "'");
    const unsigned int                                        n_columns = dim + n_values;
    std::map<std::array<long long, dim>, std::vector<double>> nodes;
    std::string                                               line;
    std::getline(in, line); // the header
    for (unsigned int line_number = 2; std::getline(in, line); ++line_number)
    {
      if (line.find_first_not_of(" \t\r") == std::string::npos)
        continue;
      std::istringstream  s(line);
      std::vector<double> v;
      for (std::string item; std::getline(s, item, ',');)
      {
        char        *end   = nullptr;
        const double value = std::strtod(item.c_str(), &end);
        if (end == item.c_str() ||
            item.find_first_not_of(" \t\r", end - item.c_str()) != std::string::npos)
          Core::throw_input_error(reader,
                                  path,
                                  "'" + filename + "' line " + std::to_string(line_number) + ": '" +
                                    item + "' is not a number");
        v.push_back(value);
      }
      if (v.size() != n_columns)
        Core::throw_input_error(reader,
                                path,
                                "'" + filename + "' does not have " + std::to_string(n_columns) +
                                  " columns per line (" + kind + " of a " + std::to_string(dim) +
                                  "D run): line " + std::to_string(line_number) + " has " +
                                  std::to_string(v.size()));
      dealii::Point<dim> x;
      for (unsigned int d = 0; d < dim; ++d)
        x[d] = v[d];
      nodes[node_key(x)] = std::vector<double>(v.begin() + dim, v.end());
    }
    return nodes;
  }

  template void
  write_nodal_csv<2>(const std::string &,
                     const std::vector<std::string> &,
                     const std::vector<std::pair<dealii::Point<2>, std::vector<double>>> &,
                     MPI_Comm);
  template void
  write_nodal_csv<3>(const std::string &,
                     const std::vector<std::string> &,
                     const std::vector<std::pair<dealii::Point<3>, std::vector<double>>> &,
                     MPI_Comm);
  template std::map<std::array<long long, 2>, std::vector<double>>
  read_nodal_csv<2>(const std::string &,
                    unsigned int,
                    const std::string &,
                    const Core::PrmReader &,
                    const std::string &);
  template std::map<std::array<long long, 3>, std::vector<double>>
  read_nodal_csv<3>(const std::string &,
                    unsigned int,
                    const std::string &,
                    const Core::PrmReader &,
                    const std::string &);
} // namespace strata::FE
