#include <algorithm>
#include <cmath>
#include <sstream>
#include <strata/core/input_error.h>
#include <strata/memory_estimate.h>
#include <vector>

namespace strata
{
  namespace
  {
    /**
     * Bytes per item, fitted to the peak resident memory (VmHWM) of
     * measured runs (doc/memory.md, "The estimate before the run"). They
     * hold everything that grows with the item: the Stokes matrix, the
     * pressure mass matrix, the AMG hierarchy, the Krylov vectors, the mesh
     * and DoF handler per Stokes DoF; the temperature matrix, vectors and
     * solver per temperature DoF; the stored properties, deal.II's
     * containers and the generation and sorting buffers per particle.
     */
    struct Factors
    {
      double fixed;             // per rank
      double per_stokes_dof;    // Q2-P1disc
      double per_stokes_dof_q1; // Q1-P0 (more cells per DoF)
      double per_temperature_dof;
      double per_particle; // without properties
      double per_property; // per property of a particle
    };

    constexpr Factors factors_2d = {185e6, 1290, 1680, 550, 140, 20};
    // The 3D temperature factor is not measured: the 2D one scaled as the
    // Stokes factors scale (more couplings per matrix row).
    constexpr Factors factors_3d = {185e6, 4400, 2800, 1800, 160, 20};
    /** On more than one rank: ghost cells and particles, the partition's
     * imbalance (measured 1.11 for the sinking block on 2 ranks). */
    constexpr double parallel_overhead = 1.1;
  } // namespace

  template <int dim>
  MemoryEstimate
  estimate_memory(const Parameters                                              &parameters,
                  const std::function<unsigned int(const dealii::Point<dim> &)> &extra_levels,
                  const unsigned int n_particle_properties,
                  const unsigned int n_ranks)
  {
    const auto  &box = parameters.scene.box;
    const double r   = box.global_refinement;
    // Cells per direction after global refinement, in doubles: the product
    // may exceed every integer type.
    std::vector<double> n(dim);
    double              base_cells = 1;
    for (unsigned int d = 0; d < dim; ++d)
    {
      n[d] = box.cells[d] * std::pow(2., r);
      base_cells *= n[d];
    }

    // Refinement regions: the average of 2^(dim levels) over blocks of
    // cells, each block at the most levels any of its sample points asks
    // for, then graded (a neighbour of a block at level l has at least
    // l - 1).
    double refinement_factor = 1;
    if (extra_levels && box.max_extra_levels() > 0)
    {
      std::vector<unsigned int> blocks(dim);
      unsigned int              n_blocks      = 1;
      const unsigned int        per_direction = static_cast<unsigned int>(std::pow(2., 14. / dim));
      for (unsigned int d = 0; d < dim; ++d)
      {
        blocks[d] = static_cast<unsigned int>(std::min<double>(n[d], per_direction));
        n_blocks *= blocks[d];
      }
      std::vector<unsigned int> level(n_blocks, 0);
      const auto                index = [&](const std::vector<unsigned int> &i)
      {
        unsigned int k = 0;
        for (int d = dim - 1; d >= 0; --d)
          k = k * blocks[d] + i[d];
        return k;
      };
      std::vector<unsigned int> i(dim, 0);
      for (unsigned int b = 0; b < n_blocks; ++b)
      {
        unsigned int rest = b;
        for (unsigned int d = 0; d < dim; ++d)
        {
          i[d] = rest % blocks[d];
          rest /= blocks[d];
        }
        unsigned int wanted = 0;
        for (unsigned int p = 0; p < std::pow(3, dim); ++p)
        {
          dealii::Point<dim> x;
          unsigned int       q = p;
          for (unsigned int d = 0; d < dim; ++d)
          {
            x[d] = box.origin[d] + box.extent[d] * (i[d] + 0.5 * (q % 3)) / blocks[d];
            q /= 3;
          }
          wanted = std::max(wanted, extra_levels(x));
        }
        level[index(i)] = std::min(wanted, box.max_extra_levels());
      }
      // Grading: repeat until no block rises.
      for (bool changed = true; changed;)
      {
        changed = false;
        for (unsigned int b = 0; b < n_blocks; ++b)
        {
          unsigned int rest = b;
          for (unsigned int d = 0; d < dim; ++d)
          {
            i[d] = rest % blocks[d];
            rest /= blocks[d];
          }
          for (unsigned int d = 0; d < dim; ++d)
            for (const int step : {-1, 1})
            {
              const int j = static_cast<int>(i[d]) + step;
              if (j < 0 || j >= static_cast<int>(blocks[d]))
                continue;
              auto neighbour       = i;
              neighbour[d]         = j;
              const unsigned int l = level[index(neighbour)];
              if (l > level[b] + 1)
              {
                level[b] = l - 1;
                changed  = true;
              }
            }
        }
      }
      double sum = 0;
      for (const unsigned int l : level)
        sum += std::pow(2., dim * static_cast<double>(l));
      refinement_factor = sum / n_blocks;
    }

    MemoryEstimate e;
    e.cells = base_cells * refinement_factor;
    // Nodes of a continuous element of degree k: prod(k n + 1) on the
    // uniform mesh, scaled with the cells where regions refine.
    const auto nodes = [&](const unsigned int k)
    {
      double result = 1;
      for (unsigned int d = 0; d < dim; ++d)
        result *= k * n[d] + 1;
      return result * refinement_factor;
    };
    const auto   element           = parameters.element.element;
    const bool   q1                = element == FE::StokesElement::q1_p0;
    const double pressure_per_cell = q1 ? 1 : dim + 1;
    e.stokes_dofs = dim * nodes(FE::velocity_degree(element)) + pressure_per_cell * e.cells;
    if (parameters.temperature.enabled)
      e.temperature_dofs = nodes(parameters.temperature.degree > 0 ? parameters.temperature.degree :
                                                                     FE::velocity_degree(element));
    if (parameters.swarm.enabled())
      e.particles = parameters.swarm.particles_per_cell * e.cells;
    // An adaptive mesh: counted at 'Maximum number of cells' where that
    // exceeds the initial mesh (the DoFs and particles with the cells),
    // else at the initial mesh, which the start-up line then says.
    const auto &adaptivity = parameters.adaptivity;
    if (adaptivity.enabled() && adaptivity.max_cells > 0)
    {
      e.at_cell_limit     = true;
      const double growth = std::max(1., static_cast<double>(adaptivity.max_cells) / e.cells);
      e.cells *= growth;
      e.stokes_dofs *= growth;
      e.temperature_dofs *= growth;
      e.particles *= growth;
    }

    const Factors &f = dim == 2 ? factors_2d : factors_3d;
    e.mesh_bytes     = e.stokes_dofs * (q1 ? f.per_stokes_dof_q1 : f.per_stokes_dof) +
                   e.temperature_dofs * f.per_temperature_dof;
    // The factors were fitted with CG inner solves: FGMRES then stores about
    // 30 vectors (2 per outer iteration). V-cycle iterations need more:
    // 60-70 outer iterations measured in 2D, over 100 in 3D, up to the
    // restart length.
    if (parameters.solver.method == Stokes::SolverParameters::Method::fgmres &&
        parameters.solver.velocity_solve != Stokes::SolverParameters::VelocitySolve::cg)
    {
      const double restart = parameters.solver.restart_length;
      const double vectors = 2 * (dim == 2 ? std::min(restart, 70.) : restart);
      e.mesh_bytes += e.stokes_dofs * 8. * std::max(0., vectors - 30);
    }
    e.particle_bytes = e.particles * (f.per_particle + f.per_property * n_particle_properties);
    e.fixed_bytes    = f.fixed;
    e.bytes_per_rank = f.fixed + (e.mesh_bytes + e.particle_bytes) / std::max(1u, n_ranks) *
                                   (n_ranks > 1 ? parallel_overhead : 1.);
    return e;
  }

  template MemoryEstimate
  estimate_memory<2>(const Parameters &,
                     const std::function<unsigned int(const dealii::Point<2> &)> &,
                     unsigned int,
                     unsigned int);
  template MemoryEstimate
  estimate_memory<3>(const Parameters &,
                     const std::function<unsigned int(const dealii::Point<3> &)> &,
                     unsigned int,
                     unsigned int);

  template <int dim>
  void
  refuse_if_too_large(const MemoryEstimate        &e,
                      const Core::AvailableMemory &available_memory,
                      const Parameters            &parameters,
                      const Core::PrmReader       &reader,
                      const unsigned int           n_ranks)
  {
    if (!(e.bytes_per_rank > available_memory.bytes))
      return;

    // Name what drives the estimate: an adaptive mesh's cell limit, the
    // particles, or of the mesh's two factors the larger, coarse cells or
    // refinement.
    const auto &box          = parameters.scene.box;
    double      coarse_cells = 1;
    for (unsigned int d = 0; d < dim; ++d)
      coarse_cells *= box.cells[d];
    std::string path = "Geometry/Global refinement";
    if (e.at_cell_limit)
      path = "Adaptivity/Maximum number of cells";
    else if (e.particle_bytes > e.mesh_bytes)
      path = "Particles/Particles per cell";
    else if (coarse_cells > std::pow(2., dim * box.global_refinement))
      path = "Geometry/Cells per direction";
    std::ostringstream what;
    what.precision(3);
    what << "gives a run too large for this machine: about " << e.cells << " cells, "
         << e.stokes_dofs << " Stokes DoFs";
    if (e.temperature_dofs > 0)
      what << ", " << e.temperature_dofs << " temperature DoFs";
    if (e.particles > 0)
      what << ", " << e.particles << " particles";
    what << ", an estimated " << Core::format_bytes(e.bytes_per_rank) << " per rank on " << n_ranks
         << " rank(s), but " << Core::format_bytes(available_memory.bytes)
         << " per rank are available (" << available_memory.limit << ", "
         << available_memory.ranks_on_node
         << " rank(s) on this node). Coarsen the mesh, use fewer particles per "
            "cell, or run "
            "on more nodes (doc/memory.md explains the estimate)";
    Core::throw_input_error(reader, path, what.str());
  }

  template void
  refuse_if_too_large<2>(const MemoryEstimate &,
                         const Core::AvailableMemory &,
                         const Parameters &,
                         const Core::PrmReader &,
                         unsigned int);
  template void
  refuse_if_too_large<3>(const MemoryEstimate &,
                         const Core::AvailableMemory &,
                         const Parameters &,
                         const Core::PrmReader &,
                         unsigned int);
} // namespace strata
