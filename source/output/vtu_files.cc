#include <cstdio>
#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>
#include <exception>
#include <fstream>
#include <strata/core/input_error.h>
#include <strata/output/vtu_files.h>
#include <vector>

namespace strata::Output
{
  namespace
  {
    /** Write @p write's output to @p file via a temporary; "" or what failed.
     */
    template <typename Writer>
    std::string
    write_atomically(const std::string &file, const Writer &write)
    {
      const std::string tmp = file + ".tmp";
      {
        std::ofstream out(tmp);
        if (!out)
          return "cannot create " + tmp + " (is the output folder writable?)";
        bool ok = true;
        try
        {
          write(out);
        }
        catch (const std::exception &)
        {
          // deal.II's writers throw ExcIO when the stream fails.
          ok = false;
        }
        out.close();
        if (!ok || !out)
        {
          std::remove(tmp.c_str());
          return "cannot write " + file + " (disk full?)";
        }
      }
      if (std::rename(tmp.c_str(), file.c_str()) != 0)
        return "cannot rename " + tmp + " to " + file;
      return "";
    }

    /** Throw on every rank if any rank failed, with the first message. */
    void
    throw_if_any(const std::string &problem, MPI_Comm comm)
    {
      const auto all = dealii::Utilities::MPI::all_gather(comm, problem);
      for (const auto &p : all)
        if (!p.empty())
          throw Core::RunError(p);
    }
  } // namespace

  template <int patch_dim, int spacedim>
  std::string
  write_vtu_files(const dealii::DataOutInterface<patch_dim, spacedim> &data_out,
                  const std::string &directory,
                  const std::string &base,
                  const unsigned int step,
                  MPI_Comm           comm)
  {
    const unsigned int rank    = dealii::Utilities::MPI::this_mpi_process(comm);
    const unsigned int n_ranks = dealii::Utilities::MPI::n_mpi_processes(comm);
    const unsigned int digits  = dealii::Utilities::needed_digits(n_ranks - 1);
    const std::string  stem =
      base + "_" + dealii::Utilities::int_to_string(step, 5);
    const auto piece = [&](const unsigned int r) {
      return stem + "." + dealii::Utilities::int_to_string(r, digits) + ".vtu";
    };

    throw_if_any(write_atomically(directory + "/" + piece(rank),
                                  [&](std::ostream &out)
                                  { data_out.write_vtu(out); }),
                 comm);
    const std::string record = stem + ".pvtu";
    std::string       problem;
    if (rank == 0)
    {
      std::vector<std::string> pieces;
      for (unsigned int r = 0; r < n_ranks; ++r)
        pieces.push_back(piece(r));
      problem = write_atomically(directory + "/" + record,
                                 [&](std::ostream &out)
                                 { data_out.write_pvtu_record(out, pieces); });
    }
    throw_if_any(problem, comm);
    return record;
  }

  template std::string
  write_vtu_files(const dealii::DataOutInterface<2, 2> &,
                  const std::string &,
                  const std::string &,
                  unsigned int,
                  MPI_Comm);
  template std::string
  write_vtu_files(const dealii::DataOutInterface<3, 3> &,
                  const std::string &,
                  const std::string &,
                  unsigned int,
                  MPI_Comm);
  template std::string
  write_vtu_files(const dealii::DataOutInterface<0, 2> &,
                  const std::string &,
                  const std::string &,
                  unsigned int,
                  MPI_Comm);
  template std::string
  write_vtu_files(const dealii::DataOutInterface<0, 3> &,
                  const std::string &,
                  const std::string &,
                  unsigned int,
                  MPI_Comm);
} // namespace strata::Output
