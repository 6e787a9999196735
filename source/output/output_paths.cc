#include <deal.II/base/mpi.h>
#include <filesystem>
#include <fstream>
#include <strata/core/input_error.h>
#include <strata/output/output_paths.h>
#include <unistd.h>

namespace strata::Output
{
  namespace fs = std::filesystem;

  namespace
  {
    /** What a path is, for messages: "a regular file", "a folder", ... */
    std::string
    kind(const fs::file_status &status)
    {
      switch (status.type())
      {
        case fs::file_type::regular:
          return "a regular file";
        case fs::file_type::directory:
          return "a folder";
        case fs::file_type::symlink:
          return "a broken symbolic link";
        default:
          return "neither a file nor a folder";
      }
    }

    /** "" or why the existing @p p is no folder. */
    std::string
    check_folder_kind(const OutputPath &p)
    {
      std::error_code error;
      const auto      status = fs::status(p.path, error);
      if (fs::exists(status) && !fs::is_directory(status))
        return "'" + p.path + "' is " + kind(status) + ", expected a folder";
      return "";
    }

    /** Create @p p if asked and it does not exist; write and remove a
     * probe file in it. */
    std::string
    prepare_folder(const OutputPath &p)
    {
      std::error_code error;
      if (!fs::exists(fs::status(p.path, error)))
      {
        if (!p.create)
          return "";
        // A broken link or a file in the way shows as an error here.
        fs::create_directories(p.path, error);
        if (error)
          return "cannot create or write the folder '" + p.path + "' (" + error.message() + ")";
      }
      const std::string probe = p.path + "/.strata-write-test";
      {
        std::ofstream out(probe);
        out << "ok" << std::endl;
        out.close();
        if (!out)
        {
          fs::remove(probe, error);
          return "cannot create or write a file in the folder '" + p.path + "'";
        }
      }
      fs::remove(probe, error);
      return "";
    }

    std::string
    check_file(const OutputPath &p)
    {
      std::error_code error;
      for (const std::string &name : {p.path, p.path + ".tmp"})
      {
        const auto status = fs::symlink_status(name, error);
        if (!fs::exists(status))
          continue;
        if (fs::is_directory(status))
          return "'" + name + "' is a folder, expected a file";
        if (name == p.path && fs::is_regular_file(status) && ::access(name.c_str(), W_OK) != 0)
          return "'" + name + "' exists and is not writable";
      }
      return "";
    }
  } // namespace

  std::string
  check_output_paths(const std::vector<OutputPath> &paths, MPI_Comm comm)
  {
    std::string problem;
    if (dealii::Utilities::MPI::this_mpi_process(comm) == 0)
    {
      // First what exists, without changing anything; then create.
      for (const auto &p : paths)
        if (problem.empty())
          problem = p.is_folder ? check_folder_kind(p) : check_file(p);
      for (const auto &p : paths)
        if (problem.empty() && p.is_folder)
          problem = prepare_folder(p);
    }
    return dealii::Utilities::MPI::broadcast(comm, problem, 0);
  }

  void
  ensure_folder(const std::string &folder, MPI_Comm comm)
  {
    std::string problem;
    if (dealii::Utilities::MPI::this_mpi_process(comm) == 0)
    {
      std::error_code error;
      const auto      status = fs::status(folder, error);
      if (fs::exists(status) && !fs::is_directory(status))
        problem =
          "cannot write into '" + folder + "': it is " + kind(status) + ", expected a folder";
      else if (!fs::exists(status))
      {
        fs::create_directories(folder, error);
        if (error)
          problem = "cannot create the folder '" + folder + "' (" + error.message() + ")";
      }
    }
    problem = dealii::Utilities::MPI::broadcast(comm, problem, 0);
    if (!problem.empty())
      throw Core::RunError(problem);
  }
} // namespace strata::Output
