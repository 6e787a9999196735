// deal.II's floor for moving particles: the least a code built on deal.II 9.4 spends
// per particle and step, measured on the same kind of mesh and particles as a Strata
// run, so that contrib/benchmark_particles.py can print Strata's advection and sorting
// next to it (issue 20, item 5).
//
//   euler  one forward Euler step with the velocity of an FE field: per cell, the
//          particles' reference locations, FEPointEvaluation::reinit and evaluate
//          (values only) on the cell's velocity DoFs, and set_location(x + dt u);
//   sort   ParticleHandler::sort_particles_into_subdomains_and_cells() after it.
//
// The mesh is a box [0, 1]^dim of n^dim cells on a parallel::distributed
// Triangulation, the velocity FE_Q(degree)^dim interpolated from a cellular
// divergence-free flow with no normal component on the box, dt such that the
// fastest particle moves half a cell (Courant number 0.5, Strata's default), and
// every cell starts with p random particles carrying 3 properties (a viscous
// scene's material, reference weight, weight). Times are the wall time of the
// slowest rank, per particle (all ranks), mean over the steps after the first.
//
// Build and run (the target is not built by default):
//   cmake -S . -B build -DSTRATA_BENCHMARKS=ON
//   cmake --build build --target bench_particle_floor
//   build/contrib/bench/bench_particle_floor DIM DEGREE CELLS PER_CELL [STEPS]
//   mpirun -np 2 build/contrib/bench/bench_particle_floor 2 2 110 30
// prints one line: "floor dim .. degree .. cells .. particles .. euler_ns .. sort_ns ..".

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <deal.II/base/function.h>
#include <deal.II/base/mpi.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q1.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/lac/la_parallel_vector.h>
#include <deal.II/matrix_free/fe_point_evaluation.h>
#include <deal.II/numerics/vector_tools.h>
#include <deal.II/particles/particle_handler.h>
#include <random>
#include <vector>

using namespace dealii;

namespace
{
  /** Cells of the flow (sin pi x cos pi y, -cos pi x sin pi y) in 2D; in 3D
   * the sum of that and the same flow in the (y, z) plane. Divergence-free,
   * tangential on the faces of [0, 1]^dim, largest speed 1 (2D). */
  template <int dim>
  class CellularFlow : public Function<dim>
  {
  public:
    CellularFlow()
        : Function<dim>(dim)
    {
    }

    double
    value(const Point<dim> &x, const unsigned int component) const override
    {
      const double pi = M_PI;
      double       u  = 0;
      if (component == 0)
        u = std::sin(pi * x[0]) * std::cos(pi * x[1]);
      if (component == 1)
        u = -std::cos(pi * x[0]) * std::sin(pi * x[1]);
      if (dim == 3 && component == 1)
        u += std::sin(pi * x[1]) * std::cos(pi * x[dim - 1]);
      if (dim == 3 && component == 2)
        u = -std::cos(pi * x[1]) * std::sin(pi * x[dim - 1]);
      return u;
    }
  };

  template <int dim>
  void
  run(const unsigned int degree,
      const unsigned int n_cells,
      const unsigned int per_cell,
      const unsigned int n_steps)
  {
    const MPI_Comm                            comm = MPI_COMM_WORLD;
    parallel::distributed::Triangulation<dim> tria(comm);
    GridGenerator::subdivided_hyper_cube(tria, n_cells);
    const MappingQ1<dim> mapping;
    const FESystem<dim>  fe(FE_Q<dim>(degree), dim);
    DoFHandler<dim>      dofs(tria);
    dofs.distribute_dofs(fe);
    IndexSet relevant;
    DoFTools::extract_locally_relevant_dofs(dofs, relevant);
    LinearAlgebra::distributed::Vector<double> velocity(dofs.locally_owned_dofs(), relevant, comm);
    VectorTools::interpolate(mapping, dofs, CellularFlow<dim>(), velocity);
    velocity.update_ghost_values();
    const double h  = 1. / n_cells;
    const double dt = 0.5 * h / (dim == 3 ? 2. : 1.); // largest speed 2 in 3D

    Particles::ParticleHandler<dim>        particles(tria, mapping, 3);
    std::mt19937                           random(1 + Utilities::MPI::this_mpi_process(comm));
    std::uniform_real_distribution<double> unit(0, 1);
    const std::vector<double>              properties = {0., h, h};
    // Globally unique ids: k * ranks + rank.
    const types::particle_index ranks = Utilities::MPI::n_mpi_processes(comm);
    types::particle_index       id    = Utilities::MPI::this_mpi_process(comm);
    for (const auto &cell : tria.active_cell_iterators())
      if (cell->is_locally_owned())
        for (unsigned int k = 0; k < per_cell; ++k)
        {
          Point<dim> xi;
          for (unsigned int d = 0; d < dim; ++d)
            xi[d] = unit(random);
          particles.insert_particle(mapping.transform_unit_to_real_cell(cell, xi),
                                    xi,
                                    id,
                                    cell,
                                    make_array_view(properties));
          id += ranks;
        }
    particles.update_cached_numbers();

    FEPointEvaluation<dim, dim> evaluation(mapping, fe, update_values);
    std::vector<double>         cell_dofs(fe.n_dofs_per_cell());
    std::vector<Point<dim>>     reference;
    double                      euler = 0, sort = 0;
    for (unsigned int step = 0; step < n_steps; ++step)
    {
      MPI_Barrier(comm);
      const auto start = std::chrono::steady_clock::now();
      for (const auto &cell : dofs.active_cell_iterators())
      {
        if (!cell->is_locally_owned())
          continue;
        const auto range = particles.particles_in_cell(cell);
        if (range.begin() == range.end())
          continue;
        reference.clear();
        for (const auto &p : range)
          reference.push_back(p.get_reference_location());
        cell->get_dof_values(velocity, cell_dofs.begin(), cell_dofs.end());
        evaluation.reinit(cell, reference);
        evaluation.evaluate(cell_dofs, EvaluationFlags::values);
        unsigned int q = 0;
        for (auto &p : range)
          p.set_location(p.get_location() + dt * evaluation.get_value(q++));
      }
      const auto moved = std::chrono::steady_clock::now();
      particles.sort_particles_into_subdomains_and_cells();
      const auto   sorted = std::chrono::steady_clock::now();
      const double n      = particles.n_global_particles();
      const double e =
        Utilities::MPI::max(std::chrono::duration<double>(moved - start).count(), comm);
      const double s =
        Utilities::MPI::max(std::chrono::duration<double>(sorted - moved).count(), comm);
      if (step > 0) // the first step warms up the caches and the allocator
      {
        euler += 1e9 * e / n / (n_steps - 1);
        sort += 1e9 * s / n / (n_steps - 1);
      }
    }
    if (Utilities::MPI::this_mpi_process(comm) == 0)
      std::printf("floor dim %d degree %u cells %u particles %llu ranks %u euler_ns %.1f "
                  "sort_ns %.1f\n",
                  dim,
                  degree,
                  tria.n_global_active_cells() > 0 ?
                    static_cast<unsigned int>(tria.n_global_active_cells()) :
                    0u,
                  static_cast<unsigned long long>(particles.n_global_particles()),
                  Utilities::MPI::n_mpi_processes(comm),
                  euler,
                  sort);
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  if (argc < 5)
  {
    std::fprintf(stderr, "usage: %s DIM DEGREE CELLS PER_CELL [STEPS]\n", argv[0]);
    return 1;
  }
  const int          dim      = std::atoi(argv[1]);
  const unsigned int degree   = std::atoi(argv[2]);
  const unsigned int cells    = std::atoi(argv[3]);
  const unsigned int per_cell = std::atoi(argv[4]);
  const unsigned int steps    = argc > 5 ? std::atoi(argv[5]) : 6;
  if (dim == 2)
    run<2>(degree, cells, per_cell, std::max(2u, steps));
  else
    run<3>(degree, cells, per_cell, std::max(2u, steps));
  return 0;
}
