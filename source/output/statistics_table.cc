#include <strata/core/input_error.h>
#include <strata/output/statistics_table.h>

#include <deal.II/base/mpi.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace strata::Output
{
  StatisticsTable::StatisticsTable(const std::string &filename, MPI_Comm comm)
    : filename(filename)
    , is_root(dealii::Utilities::MPI::this_mpi_process(comm) == 0)
  {}

  void
  StatisticsTable::set(const std::string &column, const double value)
  {
    std::ostringstream s;
    s.precision(10);
    s << value;
    set(column, s.str());
  }

  void
  StatisticsTable::set(const std::string &column, const std::string &value)
  {
    if (std::find(columns.begin(), columns.end(), column) == columns.end())
      columns.push_back(column);
    current[column] = value;
  }

  void
  StatisticsTable::write_row()
  {
    rows.push_back(current);
    current.clear();
    if (!is_root)
      return;
    const std::string tmp = filename + ".tmp";
    {
      std::ofstream out(tmp);
      for (std::size_t c = 0; c < columns.size(); ++c)
        out << (c ? "," : "") << columns[c];
      out << '\n';
      for (const auto &row : rows)
        {
          for (std::size_t c = 0; c < columns.size(); ++c)
            {
              const auto it = row.find(columns[c]);
              out << (c ? "," : "") << (it == row.end() ? "" : it->second);
            }
          out << '\n';
        }
      if (!out)
        throw Core::RunError("cannot write " + tmp + " (disk full?)");
    }
    if (std::rename(tmp.c_str(), filename.c_str()) != 0)
      throw Core::RunError("cannot replace " + filename);
  }
} // namespace strata::Output
