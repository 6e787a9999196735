#pragma once

#include <deal.II/fe/mapping.h>
#include <deal.II/lac/trilinos_parallel_block_vector.h>
#include <deal.II/lac/trilinos_vector.h>
#include <strata/fe/stokes_dofs.h>
#include <strata/stokes/stokes_assembler.h>
#include <string>
#include <utility>
#include <vector>

namespace strata::Output
{
  /**
   * Writes the Stokes fields of an output step as VTU pieces (one per rank)
   * with a PVTU record into fields/ of the output folder and returns the
   * record's name relative to the output folder. Point data: velocity, pressure,
   * strain_rate_II = sqrt(eps:eps / 2); cell data: viscosity, density,
   * material, rank; with a temperature field, temperature. Field data:
   * TIME, CYCLE and material_names, the name of each number of 'material'.
   */
  template <int dim>
  class FieldWriter
  {
  public:
    FieldWriter(const std::string &output_directory, MPI_Comm comm);

    /** Write step @p step at @p time; @p solution must be ghosted. */
    std::string
    write(unsigned int                                      step,
          double                                            time,
          const FE::StokesDofs<dim>                        &dofs,
          const dealii::Mapping<dim>                       &mapping,
          const dealii::TrilinosWrappers::MPI::BlockVector &solution,
          const Stokes::CellMaterialFields                 &cell_fields,
          const std::vector<std::string>                   &material_names,
          const dealii::DoFHandler<dim>                    *temperature_dofs = nullptr,
          const dealii::TrilinosWrappers::MPI::Vector      *temperature      = nullptr);

  private:
    std::string directory;
    MPI_Comm    comm;
  };
} // namespace strata::Output
