#pragma once

#include <array>
#include <deal.II/base/mpi.h>
#include <deal.II/base/point.h>
#include <map>
#include <strata/core/prm_reader.h>
#include <string>
#include <utility>
#include <vector>

namespace strata::FE
{
  /**
   * Write nodal values from every rank to one CSV file, on rank 0: columns
   * x, y (, z) and then @p value_names, one row per node (the rows of rank
   * 0 first), 17 significant digits. The file is written as FILE.tmp and
   * renamed into place, so that no reader sees half a file. Collective;
   * rank 0 throws a RunError if it cannot write.
   */
  template <int dim>
  void
  write_nodal_csv(const std::string              &filename,
                  const std::vector<std::string> &value_names,
                  const std::vector<std::pair<dealii::Point<dim>, std::vector<double>>> &rows,
                  MPI_Comm                                                               comm);

  /**
   * Read a file of nodal values as write_nodal_csv writes it: a header line,
   * then per line the dim coordinates and @p n_values values, separated by
   * commas (blank lines are skipped). Returns the values by the node_key of
   * the position, for matching the nodes of this run's mesh.
   *
   * Every rank reads the file. A file that cannot be opened, a line with
   * another number of columns and an entry that is not a number are
   * Core::InputErrors that name @p path (the parameter that gave the file),
   * the file, the line and what was expected; @p kind says what the file
   * should be, e.g. "a temperature.csv".
   */
  template <int dim>
  std::map<std::array<long long, dim>, std::vector<double>>
  read_nodal_csv(const std::string     &filename,
                 unsigned int           n_values,
                 const std::string     &kind,
                 const Core::PrmReader &reader,
                 const std::string     &path);
} // namespace strata::FE
