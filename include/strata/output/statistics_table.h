#pragma once

#include <map>
#include <mpi.h>
#include <string>
#include <vector>

namespace strata::Output
{
  /**
   * statistics.csv: one row per time step with named columns. Columns are
   * kept in the order in which they first appear; a row that lacks a column
   * leaves it empty. Rank 0 rewrites the whole file after each row (write a
   * temporary, then rename), so the file on disk is always complete; a
   * failed write (full disk) throws Core::RunError on every rank.
   */
  class StatisticsTable
  {
  public:
    StatisticsTable(const std::string &filename, MPI_Comm comm);

    /** Set a value in the current row. */
    void
    set(const std::string &column, double value);

    void
    set(const std::string &column, const std::string &value);

    /** Close the current row and write the file. */
    void
    write_row();

    /** The rows so far as the CSV text of the file (for a checkpoint). */
    std::string
    save() const;

    /** Replace the rows by those of save() and rewrite the file (collective):
     * a resumed run drops the rows written after its checkpoint. */
    void
    load(const std::string &csv);

  private:
    /** Write the file on rank 0; throws on every rank if that failed. */
    void
    write_file() const;

    std::string                                     filename;
    MPI_Comm                                        comm;
    bool                                            is_root;
    std::vector<std::string>                        columns;
    std::vector<std::map<std::string, std::string>> rows;
    std::map<std::string, std::string>              current;
  };
} // namespace strata::Output
