#pragma once

#include <deal.II/base/mpi.h>
#include <deal.II/base/point.h>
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
} // namespace strata::FE
