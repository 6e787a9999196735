#pragma once

#include <mpi.h>
#include <strata/swarm/particle_set.h>
#include <string>
#include <vector>

namespace strata::Output
{
  /**
   * Writes the particles of an output step (positions and every property:
   * material, reference and current integration weight, and the history the
   * scene carries, tensors by component: stress_xx, stress_yy, stress_xy,
   * ...) as VTU pieces with a PVTU record into fields/, and returns the
   * record's name relative to the output folder. The field data
   * material_names names each number of 'material'.
   */
  template <int dim>
  std::string
  write_particles(const Swarm::ParticleSet<dim>  &swarm,
                  const std::vector<std::string> &material_names,
                  const std::string              &output_directory,
                  unsigned int                    step,
                  double                          time,
                  MPI_Comm                        comm);
} // namespace strata::Output
