#include <cstdio>
#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>
#include <exception>
#include <fstream>
#include <sstream>
#include <stdexcept>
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

    /** Insert @p field_data into the FieldData of the VTU text @p vtu. */
    std::string
    with_field_data(const std::string &vtu, const std::string &field_data)
    {
      if (field_data.empty())
        return vtu;
      const auto end = vtu.find("</FieldData>");
      if (end != std::string::npos)
        return vtu.substr(0, end) + field_data + vtu.substr(end);
      const std::string grid = "<UnstructuredGrid>";
      const auto        at   = vtu.find(grid);
      if (at == std::string::npos)
        return vtu;
      const auto after = at + grid.size();
      return vtu.substr(0, after) + "\n<FieldData>\n" + field_data + "</FieldData>" +
             vtu.substr(after);
    }
  } // namespace

  std::string
  string_field_data(const std::string &name, const std::vector<std::string> &values)
  {
    std::string xml = "<Array type=\"String\" Name=\"" + name + "\" NumberOfTuples=\"" +
                      std::to_string(values.size()) + "\" format=\"ascii\">\n";
    for (const auto &v : values)
    {
      for (const char c : v)
        xml += std::to_string(static_cast<unsigned int>(static_cast<unsigned char>(c))) + " ";
      xml += "0\n";
    }
    return xml + "</Array>\n";
  }

  template <int patch_dim, int spacedim>
  std::string
  write_vtu_files(const dealii::DataOutInterface<patch_dim, spacedim> &data_out,
                  const std::string                                   &directory,
                  const std::string                                   &base,
                  const unsigned int                                   step,
                  MPI_Comm                                             comm,
                  const std::string                                   &field_data)
  {
    const unsigned int rank    = dealii::Utilities::MPI::this_mpi_process(comm);
    const unsigned int n_ranks = dealii::Utilities::MPI::n_mpi_processes(comm);
    const unsigned int digits  = dealii::Utilities::needed_digits(n_ranks - 1);
    const std::string  stem    = base + "_" + dealii::Utilities::int_to_string(step, 5);
    const auto         piece   = [&](const unsigned int r)
    { return stem + "." + dealii::Utilities::int_to_string(r, digits) + ".vtu"; };

    throw_if_any(write_atomically(directory + "/" + piece(rank),
                                  [&](std::ostream &out)
                                  {
                                    if (field_data.empty())
                                    {
                                      data_out.write_vtu(out);
                                      return;
                                    }
                                    std::ostringstream vtu;
                                    data_out.write_vtu(vtu);
                                    out << with_field_data(vtu.str(), field_data);
                                    if (!out)
                                      throw std::runtime_error("write failed");
                                  }),
                 comm);
    const std::string record = stem + ".pvtu";
    std::string       problem;
    if (rank == 0)
    {
      std::vector<std::string> pieces;
      for (unsigned int r = 0; r < n_ranks; ++r)
        pieces.push_back(piece(r));
      problem =
        write_atomically(directory + "/" + record,
                         [&](std::ostream &out) { data_out.write_pvtu_record(out, pieces); });
    }
    throw_if_any(problem, comm);
    return record;
  }

  template std::string
  write_vtu_files(const dealii::DataOutInterface<2, 2> &,
                  const std::string &,
                  const std::string &,
                  unsigned int,
                  MPI_Comm,
                  const std::string &);
  template std::string
  write_vtu_files(const dealii::DataOutInterface<3, 3> &,
                  const std::string &,
                  const std::string &,
                  unsigned int,
                  MPI_Comm,
                  const std::string &);
  template std::string
  write_vtu_files(const dealii::DataOutInterface<0, 2> &,
                  const std::string &,
                  const std::string &,
                  unsigned int,
                  MPI_Comm,
                  const std::string &);
  template std::string
  write_vtu_files(const dealii::DataOutInterface<0, 3> &,
                  const std::string &,
                  const std::string &,
                  unsigned int,
                  MPI_Comm,
                  const std::string &);
} // namespace strata::Output
