#pragma once

#include <mpi.h>
#include <string>
#include <vector>

namespace strata::Output
{
  /** A path a run will write: a folder it writes into, or a file. */
  struct OutputPath
  {
    std::string path;
    bool        is_folder = false;
    /** For a folder that does not exist yet: create it now (else only its
     * parent, already checked, must be writable). */
    bool create = true;
  };

  /**
   * Check, on rank 0, that every path a run will write can be written,
   * before the run computes anything: a folder exists as a folder (or is
   * created) and a probe file can be written into it and removed; a file is
   * not a folder, its temporary `NAME.tmp` is not a folder, and an existing
   * file is writable. Every path is first checked for what exists,
   * changing nothing (so that a refused run leaves the output directory as
   * it was); only then are missing folders created, in order (put a folder
   * before what it holds).
   *
   * Collective: returns "" or, on every rank alike, what is wrong with the
   * first path that fails, e.g. "'out/fields' is a regular file, expected a
   * folder".
   */
  std::string
  check_output_paths(const std::vector<OutputPath> &paths, MPI_Comm comm);

  /**
   * Collective: make sure @p folder exists as a folder (rank 0 creates it;
   * the file system is shared). Throws Core::RunError naming the folder on
   * every rank if it cannot, e.g. when a file has taken its place during
   * the run.
   */
  void
  ensure_folder(const std::string &folder, MPI_Comm comm);
} // namespace strata::Output
