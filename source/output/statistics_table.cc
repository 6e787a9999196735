#include <algorithm>
#include <cstdio>
#include <deal.II/base/mpi.h>
#include <fstream>
#include <sstream>
#include <strata/core/input_error.h>
#include <strata/output/statistics_table.h>

namespace strata::Output
{
  StatisticsTable::StatisticsTable(const std::string &filename, MPI_Comm comm)
      : filename(filename)
      , comm(comm)
      , is_root(dealii::Utilities::MPI::this_mpi_process(comm) == 0)
  {
  }

  void
  StatisticsTable::set(const std::string &column, const double value)
  {
    // 12 significant digits: a relative difference of 1e-10 between two
    // runs' errors is then resolved (5e-12 at most from the rounding).
    std::ostringstream s;
    s.precision(12);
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
    write_file();
  }

  std::string
  StatisticsTable::save() const
  {
    std::ostringstream out;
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
    return out.str();
  }

  void
  StatisticsTable::load(const std::string &csv)
  {
    const auto split = [](const std::string &line)
    {
      std::vector<std::string> cells;
      std::size_t              start = 0;
      while (true)
      {
        const auto comma = line.find(',', start);
        cells.push_back(line.substr(start, comma - start));
        if (comma == std::string::npos)
          break;
        start = comma + 1;
      }
      return cells;
    };
    columns.clear();
    rows.clear();
    current.clear();
    std::istringstream in(csv);
    std::string        line;
    if (std::getline(in, line) && !line.empty())
      columns = split(line);
    while (std::getline(in, line))
    {
      const auto                         cells = split(line);
      std::map<std::string, std::string> row;
      for (std::size_t c = 0; c < cells.size() && c < columns.size(); ++c)
        if (!cells[c].empty())
          row[columns[c]] = cells[c];
      rows.push_back(row);
    }
    write_file();
  }

  void
  StatisticsTable::write_file() const
  {
    std::string problem;
    if (is_root)
    {
      const std::string tmp = filename + ".tmp";
      {
        std::ofstream out(tmp);
        out << save();
        out.close();
        if (!out)
        {
          std::remove(tmp.c_str());
          problem = "cannot write " + filename + " (disk full or output folder not writable?)";
        }
      }
      if (problem.empty() && std::rename(tmp.c_str(), filename.c_str()) != 0)
        problem = "cannot replace " + filename;
    }
    problem = dealii::Utilities::MPI::broadcast(comm, problem, 0);
    if (!problem.empty())
      throw Core::RunError(problem);
  }
} // namespace strata::Output
