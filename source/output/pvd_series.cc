#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <strata/core/input_error.h>
#include <strata/output/pvd_series.h>

namespace strata::Output
{
  PvdSeries::PvdSeries(std::string filename)
      : filename(std::move(filename))
  {
  }

  void
  PvdSeries::add(const double time, const unsigned int part, const std::string &file)
  {
    entries.push_back({time, part, file});
  }

  void
  PvdSeries::write() const
  {
    const std::string tmp = filename + ".tmp";
    {
      std::ofstream out(tmp);
      out << "<?xml version=\"1.0\"?>\n"
             "<VTKFile type=\"Collection\" version=\"0.1\" ByteOrder=\"LittleEndian\">\n"
             "  <Collection>\n";
      out.precision(16);
      for (const auto &e : entries)
        out << "    <DataSet timestep=\"" << e.time << "\" group=\"\" part=\"" << e.part
            << "\" file=\"" << e.file << "\"/>\n";
      out << "  </Collection>\n</VTKFile>\n";
      out.close();
      if (!out)
      {
        std::remove(tmp.c_str());
        throw Core::RunError("cannot write " + filename + " (disk full?)");
      }
    }
    if (std::rename(tmp.c_str(), filename.c_str()) != 0)
      throw Core::RunError("cannot replace " + filename);
  }

  std::string
  PvdSeries::save() const
  {
    std::ostringstream out;
    for (const auto &e : entries)
    {
      char time[64];
      std::snprintf(time, sizeof(time), "%a", e.time);
      out << time << ' ' << e.part << ' ' << e.file << '\n';
    }
    return out.str();
  }

  void
  PvdSeries::load(const std::string &text)
  {
    entries.clear();
    std::istringstream in(text);
    std::string        time, file;
    unsigned int       part = 0;
    while (in >> time >> part >> file)
      entries.push_back({std::strtod(time.c_str(), nullptr), part, file});
  }
} // namespace strata::Output
