// The Simulator's checks before a run computes anything: is there memory
// enough, can every output path be written, does the output directory hold
// another run's checkpoints (doc/memory.md, doc/restart.md).

#include <cmath>
#include <deal.II/base/mpi.h>
#include <fstream>
#include <sstream>
#include <strata/core/input_error.h>
#include <strata/core/parameter_printer.h>
#include <strata/output/output_paths.h>
#include <strata/simulator.h>

namespace strata
{
  template <int dim>
  void
  Simulator<dim>::check_memory(const bool refuse)
  {
    const unsigned int n_ranks = dealii::Utilities::MPI::n_mpi_processes(comm);
    memory_estimate            = estimate_memory<dim>(parameters,
                                           scene.refinement_levels,
                                           parameters.swarm.enabled() ?
                                                        properties.n_properties() :
                                                        0,
                                           n_ranks);
    available_memory           = Core::available_memory(comm);
    const auto &e              = memory_estimate;
    if (!refuse || !(e.bytes_per_rank > available_memory.bytes))
      return;

    // Name what drives the estimate: the particles, or of the mesh's two
    // factors the larger, coarse cells or refinement.
    const auto &box          = parameters.scene.box;
    double      coarse_cells = 1;
    for (unsigned int d = 0; d < dim; ++d)
      coarse_cells *= box.cells[d];
    std::string path = "Geometry/Global refinement";
    if (e.particle_bytes > e.mesh_bytes)
      path = "Particles/Particles per cell";
    else if (coarse_cells > std::pow(2., dim * box.global_refinement))
      path = "Geometry/Cells per direction";
    std::ostringstream what;
    what.precision(3);
    what << "gives a run too large for this machine: about " << e.cells
         << " cells, " << e.stokes_dofs << " Stokes DoFs";
    if (e.temperature_dofs > 0)
      what << ", " << e.temperature_dofs << " temperature DoFs";
    if (e.particles > 0)
      what << ", " << e.particles << " particles";
    what << ", an estimated " << Core::format_bytes(e.bytes_per_rank)
         << " per rank on " << n_ranks << " rank(s), but "
         << Core::format_bytes(available_memory.bytes)
         << " per rank are available (" << available_memory.limit << ", "
         << available_memory.ranks_on_node
         << " rank(s) on this node). Coarsen the mesh, use fewer particles per "
            "cell, or run "
            "on more nodes (doc/memory.md explains the estimate)";
    Core::throw_input_error(reader, path, what.str());
  }

  template <int dim>
  void
  Simulator<dim>::prepare_output(const bool resuming)
  {
    const std::string &dir = parameters.run.output_directory;
    // A new run next to another run's checkpoints would mix them: its own
    // slot pruning would count the old slots, a later --resume could pick
    // an old one, and its output would overwrite the files that the old
    // checkpoints' series refer to.
    if (!resuming)
    {
      std::string slots;
      if (dealii::Utilities::MPI::this_mpi_process(comm) == 0)
      {
        const auto all = checkpoints.slots();
        for (unsigned int i = 0; i < all.size() && i < 3; ++i)
          slots += (i ? ", " : "") + all[i].substr(all[i].rfind('/') + 1);
        if (all.size() > 3)
          slots += ", ...";
        if (!all.empty())
          slots = std::to_string(all.size()) + " checkpoint(s) (" + slots + ")";
      }
      slots = dealii::Utilities::MPI::broadcast(comm, slots, 0);
      if (!slots.empty())
        Core::throw_input_error(reader,
                                "Output directory",
                                "the folder " + dir + "/checkpoints holds " +
                                  slots +
                                  " of an earlier run; continue that run with "
                                  "--resume, or start afresh "
                                  "after removing that folder (or in another "
                                  "'Output directory'). A new run "
                                  "does not start next to another run's "
                                  "checkpoints, which it would mix with "
                                  "its own");
    }

    // Every path the run will write, folders before their contents.
    using Output::OutputPath;
    std::vector<OutputPath> paths = {{dir, true, true},
                                     {dir + "/parameters.prm", false},
                                     {dir + "/statistics.csv", false}};
    if (parameters.output.write_fields)
    {
      // Field and particle pieces are written into fields/.
      paths.push_back({dir + "/fields", true, true});
      paths.push_back({dir + "/solution.pvd", false});
    }
    if (tracers)
      paths.push_back({dir + "/tracers.csv", false});
    if (temperature && parameters.temperature.write_final)
      paths.push_back({dir + "/temperature.csv", false});
    if (parameters.postprocess.write_nodal_velocity)
      paths.push_back({dir + "/nodal_velocity.csv", false});
    if (parameters.checkpoint.enabled() || parameters.checkpoint.on_signal)
      // Created by the first checkpoint; the output folder is writable.
      paths.push_back({dir + "/checkpoints", true, false});
    const std::string problem = Output::check_output_paths(paths, comm);
    if (!problem.empty())
      Core::throw_input_error(reader,
                              "Output directory",
                              "cannot write the run's output: " + problem);

    std::string failed;
    if (dealii::Utilities::MPI::this_mpi_process(comm) == 0)
    {
      const std::string name = dir + "/parameters.prm";
      std::ofstream     out(name);
      out << "# The fully resolved parameters of this run: every parameter,\n"
             "# with its default where the run changed it. Running strata on\n"
             "# this file repeats the run.\n\n";
      Core::print_documented_parameters(resolved, out);
      out.close();
      if (!out)
        failed = "cannot write " + name + " (disk full?)";
    }
    failed = dealii::Utilities::MPI::broadcast(comm, failed, 0);
    if (!failed.empty())
      throw Core::RunError(failed);
  }

  template class Simulator<2>;
  template class Simulator<3>;
} // namespace strata
