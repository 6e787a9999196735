#pragma once

#include <cstdint>
#include <mpi.h>
#include <ostream>
#include <string>
#include <vector>

namespace strata::Checkpoint
{
  /**
   * The checkpoint slots of a run: folders `step-NNNNNN` in
   * `OUTPUT/checkpoints`, each with the files of one checkpoint and a
   * `MANIFEST` (name, size and FNV-1a checksum of every file) that is
   * written last.
   *
   * A checkpoint is written into `.writing-step-NNNNNN`; commit() reads
   * every file back for the manifest, flushes the files to disk, and only
   * then renames the folder into its slot and deletes the oldest slots
   * beyond the number kept, and any slot of a later step (left by the run a
   * resume continued from an older slot, because the newer were damaged).
   * A run killed while writing leaves a
   * `.writing-*` folder, which is never read and is removed by the next
   * begin(). A slot is valid if its manifest is complete and every file
   * has the listed size and checksum.
   */
  class CheckpointStore
  {
  public:
    CheckpointStore(std::string directory, unsigned int n_slots, MPI_Comm comm);

    /** Collective: a new, empty folder for the checkpoint of @p step. */
    std::string
    begin(unsigned int step);

    /**
     * Collective, after every rank wrote its files into the folder of
     * begin(): write the manifest, switch the folder into its slot, delete
     * old slots. Returns the checkpoint's size in bytes.
     */
    std::uint64_t
    commit(unsigned int step);

    /**
     * Collective: the newest valid slot. Each slot skipped is named in
     * @p log (rank 0 prints it) with what is wrong with it; when no valid
     * slot exists, throws Core::InputError listing every slot with what
     * is wrong with it.
     */
    std::string
    newest_valid(std::ostream &log) const;

    /** What is wrong with the slot @p folder ("" if it is valid). */
    static std::string
    check(const std::string &folder);

    /** Slot folders, newest first. */
    std::vector<std::string>
    slots() const;

  private:
    std::string  directory;
    unsigned int n_slots;
    MPI_Comm     comm;
    bool         is_root;
  };
} // namespace strata::Checkpoint
