#pragma once

#include <mpi.h>
#include <string>

namespace strata::Core
{
  /**
   * The memory one rank of this run may use, from the operating system,
   * so that a run too large for the machine is refused before it allocates
   * (doc/memory.md).
   *
   * Three limits, the smallest of which applies:
   * - the node's free memory, MemAvailable of /proc/meminfo;
   * - the memory cgroup's limit less what the cgroup uses besides the
   *   reclaimable page cache (v2: memory.max, memory.current, memory.stat;
   *   v1: memory.limit_in_bytes, memory.usage_in_bytes, memory.stat; the
   *   process's own cgroup and its ancestors);
   * - the process's RLIMIT_AS and RLIMIT_DATA (`ulimit -v`, `prlimit`),
   *   less the address space mapped but not resident now (libraries,
   *   reservations), which a limit on the address space counts as well.
   * The first two are shared by the ranks of a node
   * (MPI_Comm_split_type SHARED) and divided among them; the third is per
   * process. What this rank already uses (its resident memory) is added
   * back to the shared ones, since they count it as taken.
   */
  struct AvailableMemory
  {
    /** Bytes this rank may use in all, the smallest of the limits. */
    double bytes = 0;
    /** Which limit that is ("free memory of the node", "the cgroup limit",
     * "RLIMIT_AS (ulimit -v)", "RLIMIT_DATA"). */
    std::string limit;
    /** Ranks of this run on this node. */
    unsigned int ranks_on_node = 1;
  };

  /**
   * Collective: the available memory of the rank that has the least, the
   * same on every rank.
   */
  AvailableMemory
  available_memory(MPI_Comm comm);

  /** Bytes as "1.23 GB" (or MB below 1 GB). */
  std::string
  format_bytes(double bytes);
} // namespace strata::Core
