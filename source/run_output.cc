// Before a run computes anything: the output directory is its own, every
// path the run writes can be written, and parameters.prm is written
// (doc/restart.md).

#include <deal.II/base/mpi.h>
#include <fstream>
#include <strata/core/input_error.h>
#include <strata/core/parameter_printer.h>
#include <strata/output/output_paths.h>
#include <strata/run_output.h>

namespace strata
{
  void
  prepare_output(const Parameters                  &parameters,
                 const Core::PrmReader             &reader,
                 const dealii::ParameterHandler    &resolved,
                 const Checkpoint::CheckpointStore &checkpoints,
                 const bool                         tracers,
                 const bool                         resuming,
                 MPI_Comm                           comm)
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
                                "the folder " + dir + "/checkpoints holds " + slots +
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
    if (parameters.temperature.enabled && parameters.temperature.write_final)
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

} // namespace strata
