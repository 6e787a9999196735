// strata: run a scene from a parameter file.

#include <cstdlib>
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <filesystem>
#include <iostream>
#include <new>
#include <strata/checkpoint/stop_signal.h>
#include <strata/core/input_error.h>
#include <strata/core/nearest_name.h>
#include <strata/core/parameter_printer.h>
#include <strata/core/prm_reader.h>
#include <strata/parameters.h>
#include <strata/simulator.h>
#include <string>
#include <vector>

namespace
{
  const char *usage = "Usage: strata [options] FILE.prm\n"
                      "\n"
                      "Runs the scene described by FILE.prm (Stokes flow of rock on a box\n"
                      "mesh; see README.md and the prm/ folder for examples).\n"
                      "\n"
                      "Options:\n"
                      "  --set \"Subsection/Name=value\"  override one parameter (repeatable;\n"
                      "                                 applied after the file, in order)\n"
                      "  --resume                       continue from the newest complete\n"
                      "                                 checkpoint in the output directory\n"
                      "                                 (see the Checkpoints subsection)\n"
                      "  --no-memory-check              run even if the memory estimate\n"
                      "                                 exceeds the memory available (the\n"
                      "                                 estimate is a model: doc/memory.md)\n"
                      "  --print-parameters             print every parameter with its\n"
                      "                                 default, pattern and documentation\n"
                      "  --help                         this text\n"
                      "\n"
                      "Run in parallel with: mpirun -np N strata FILE.prm\n"
                      "\n"
                      "Exit status: 0 finished, 2 input error, 3 the run stopped (solver\n"
                      "failure, NaN, failed write, out of memory), 4 internal error, 5 stopped\n"
                      "by SIGTERM, SIGINT or SIGUSR1 after writing a checkpoint (continue with\n"
                      "--resume); a second such signal stops at once without a checkpoint:\n"
                      "130 (SIGINT), 143 (SIGTERM), 138 (SIGUSR1).\n";

  struct Options
  {
    bool                     help             = false;
    bool                     print_parameters = false;
    bool                     resume           = false;
    bool                     memory_check     = true;
    std::string              file;
    std::vector<std::string> overrides;
  };

  Options
  parse_command_line(const int argc, char **argv)
  {
    using strata::Core::InputError;
    Options                        o;
    const std::vector<std::string> known = {"--set",
                                            "--resume",
                                            "--no-memory-check",
                                            "--print-parameters",
                                            "--help"};
    for (int i = 1; i < argc; ++i)
    {
      const std::string a = argv[i];
      if (a == "--help" || a == "-h")
        o.help = true;
      else if (a == "--print-parameters")
        o.print_parameters = true;
      else if (a == "--resume")
        o.resume = true;
      else if (a == "--no-memory-check")
        o.memory_check = false;
      else if (a == "--set")
      {
        if (i + 1 >= argc)
          throw InputError("--set needs an argument \"Subsection/Name=value\"");
        o.overrides.emplace_back(argv[++i]);
      }
      else if (a.rfind("--set=", 0) == 0)
        o.overrides.push_back(a.substr(6));
      else if (a.rfind("-", 0) == 0)
        throw InputError("unknown option '" + a + "'" + strata::Core::did_you_mean(a, known) +
                         "; see strata --help");
      else if (o.file.empty())
        o.file = a;
      else
        throw InputError("more than one parameter file given ('" + o.file + "' and '" + a + "')");
    }
    return o;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                           comm = MPI_COMM_WORLD;
  const bool root = dealii::Utilities::MPI::this_mpi_process(comm) == 0;

  try
  {
    const Options            options = parse_command_line(argc, argv);
    dealii::ParameterHandler prm;
    strata::Parameters::declare_parameters(prm);

    if (options.help)
    {
      if (root)
        std::cout << usage;
      return 0;
    }
    if (options.print_parameters)
    {
      if (root)
        strata::Core::print_documented_parameters(prm, std::cout);
      return 0;
    }
    if (options.file.empty())
      throw strata::Core::InputError("no parameter file given\n\n" + std::string(usage));

    strata::Core::PrmReader reader(prm);
    reader.parse_file(options.file);
    for (const auto &o : options.overrides)
      reader.apply_override(o);

    // An empty file (or one of comments only) may run the defaults, but
    // not without saying so.
    if (reader.n_set_in_files() == 0)
      reader.warn("'" + options.file + "' sets no parameter; running the built-in defaults" +
                  (options.overrides.empty() ? std::string() : " with the --set overrides") +
                  " (strata --print-parameters lists them)");

    strata::Parameters parameters;
    parameters.parse_parameters(prm, reader);
    // Every rank parsed the same input and recorded the same warnings.
    if (root)
      for (const auto &w : reader.warnings())
        std::cerr << "strata: warning: " << w << std::endl;

    if (parameters.run.dimension == 2)
      strata::Simulator<2>(parameters, reader, prm, comm, options.resume, options.memory_check)
        .run();
    else
      strata::Simulator<3>(parameters, reader, prm, comm, options.resume, options.memory_check)
        .run();
  }
  catch (const strata::Checkpoint::Stopped &e)
  {
    if (root)
      std::cerr << "strata: " << e.what() << std::endl;
    return 5;
  }
  catch (const strata::Core::InputError &e)
  {
    if (root)
      std::cerr << "strata: error: " << e.what() << std::endl;
    return 2;
  }
  catch (const strata::Core::RunError &e)
  {
    if (root)
      std::cerr << "strata: the run stopped: " << e.what() << std::endl;
    return 3;
  }
  catch (const std::bad_alloc &)
  {
    // On one rank, usually: say so there, and end the others too (they
    // may wait in a collective call for this one).
    const unsigned int n_ranks = dealii::Utilities::MPI::n_mpi_processes(comm);
    std::cerr << "strata: the run stopped: out of memory"
              << (n_ranks > 1 ?
                    " on rank " + std::to_string(dealii::Utilities::MPI::this_mpi_process(comm)) :
                    std::string())
              << " (an allocation failed). The start-up line gives the estimated memory "
                 "and what was available; use fewer cells or particles per rank, or more "
                 "ranks on more nodes (doc/memory.md)"
              << std::endl;
    // Not through the destructors and MPI_Finalize: after a failed
    // allocation the libraries' clean-up may fail too (measured: a
    // segmentation fault after the message).
    if (n_ranks > 1)
      MPI_Abort(comm, 3);
    std::cout.flush();
    std::_Exit(3);
  }
  catch (const std::filesystem::filesystem_error &e)
  {
    // Strata's own writes report their failures collectively as
    // RunErrors; this is what a library call or an unforeseen path
    // raised on this rank.
    const unsigned int n_ranks = dealii::Utilities::MPI::n_mpi_processes(comm);
    std::cerr << "strata: the run stopped: a file operation failed"
              << (n_ranks > 1 ?
                    " on rank " + std::to_string(dealii::Utilities::MPI::this_mpi_process(comm)) :
                    std::string())
              << ": " << e.what() << std::endl;
    if (n_ranks > 1)
      MPI_Abort(comm, 3);
    return 3;
  }
  catch (const std::exception &e)
  {
    // A programming error or an unexpected library failure.
    std::cerr << "strata: internal error (please report it): " << e.what() << std::endl;
    return 4;
  }
  return 0;
}
