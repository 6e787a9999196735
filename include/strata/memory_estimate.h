#pragma once

#include <deal.II/base/point.h>
#include <functional>
#include <strata/core/prm_reader.h>
#include <strata/core/system_memory.h>
#include <strata/parameters.h>

namespace strata
{
  /**
   * The memory a run will need, estimated from its parameters alone before
   * the mesh exists, so that a run too large for the machine is refused at
   * once (with the estimate) instead of failing in an allocation minutes
   * later (doc/memory.md).
   *
   * Counts: cells = prod(Cells per direction) 2^(dim refinement), times
   * 2^(dim levels) where refinement regions refine (their conditions
   * sampled on the mesh, see estimate_memory()); Stokes and temperature
   * DoFs from the element's nodes on that mesh; particles = particles per
   * cell times cells; an adaptive mesh at 'Adaptivity/Maximum number of
   * cells' if that is more. Bytes: a fixed part per rank plus measured factors per
   * Stokes DoF, per temperature DoF and per particle (by its number of
   * properties), for 2D and 3D (doc/memory.md gives the measurements).
   */
  struct MemoryEstimate
  {
    double cells            = 0;
    double stokes_dofs      = 0;
    double temperature_dofs = 0;
    double particles        = 0;
    /** Bytes on each rank: the fixed part plus its share of the rest. */
    double bytes_per_rank = 0;
    /** The fixed part of bytes_per_rank (libraries, MPI, Trilinos). */
    double fixed_bytes = 0;
    /** Of the rest, in all ranks together: the particles' part and the
     * mesh's (Stokes and temperature DoFs). */
    double particle_bytes = 0;
    double mesh_bytes     = 0;
    /** An adaptive mesh counted at 'Adaptivity/Maximum number of cells'
     * (else, if the mesh adapts, at the initial mesh). */
    bool at_cell_limit = false;
  };

  /**
   * The estimate for @p parameters on @p n_ranks ranks, with particles of
   * @p n_particle_properties properties. @p extra_levels is
   * the scene's refinement-region function (may be empty); it is sampled
   * on at most 2^14 blocks of cells, at 3^dim points of each block, and the
   * block is counted as refined to the most levels any point asks for, plus
   * one level of grading around it: an upper estimate of what
   * Mesh::create_box() makes.
   */
  template <int dim>
  MemoryEstimate
  estimate_memory(const Parameters                                              &parameters,
                  const std::function<unsigned int(const dealii::Point<dim> &)> &extra_levels,
                  unsigned int n_particle_properties,
                  unsigned int n_ranks);

  /**
   * Refuse (InputError) a run whose estimate @p e exceeds the memory
   * @p available per rank, naming what drives the estimate: the particles
   * ('Particles/Particles per cell') or, of the mesh's two factors, the
   * larger ('Geometry/Cells per direction' or 'Geometry/Global refinement').
   */
  template <int dim>
  void
  refuse_if_too_large(const MemoryEstimate        &e,
                      const Core::AvailableMemory &available,
                      const Parameters            &parameters,
                      const Core::PrmReader       &reader,
                      unsigned int                 n_ranks);
} // namespace strata
