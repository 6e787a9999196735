#include <boost/serialization/utility.hpp>
#include <boost/serialization/vector.hpp>
#include <cstdio>
#include <fstream>
#include <strata/core/input_error.h>
#include <strata/fe/nodal_csv.h>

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
} // namespace strata::FE
