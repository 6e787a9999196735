// The reader of nodal CSV files (FE::read_nodal_csv, used for 'Postprocess/Reference
// nodal velocity' and 'Temperature/Initial temperature file'): it reads what
// write_nodal_csv writes, and a missing file, a line with the wrong number of columns
// and an entry that is not a number are InputErrors naming the parameter, the file,
// the line and what was expected.

#include "check.h"

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <filesystem>
#include <fstream>
#include <strata/core/input_error.h>
#include <strata/fe/nodal_csv.h>
#include <strata/fe/node_key.h>

using namespace strata;
using namespace strata::test;

namespace
{
  /** The message of the InputError that reading @p file throws ("" if none). */
  std::string
  error_of(const std::string &file, const unsigned int n_values, const Core::PrmReader &reader)
  {
    try
    {
      FE::read_nodal_csv<2>(file, n_values, "a temperature.csv", reader, "Temperature/File");
    }
    catch (const Core::InputError &e)
    {
      return e.what();
    }
    return "";
  }

  bool
  mentions(const std::string &text, const std::string &part)
  {
    const bool ok = text.find(part) != std::string::npos;
    if (!ok)
      std::printf("     message: %s\n", text.c_str());
    return ok;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  namespace fs          = std::filesystem;
  const std::string dir = fs::temp_directory_path() / "strata-unit-nodal-csv";
  fs::remove_all(dir);
  fs::create_directories(dir);
  dealii::ParameterHandler prm;
  Core::PrmReader          reader(prm);

  // What write_nodal_csv writes, read back.
  const std::string written = dir + "/written.csv";
  FE::write_nodal_csv<2>(written,
                         {"u", "v"},
                         {{dealii::Point<2>(0, 0.5), {1.5, -2}},
                          {dealii::Point<2>(1. / 3, 1), {1e-20, 3}}},
                         MPI_COMM_WORLD);
  const auto nodes = FE::read_nodal_csv<2>(written, 2, "a nodal_velocity.csv", reader, "P/F");
  check_true("two nodes read", nodes.size() == 2);
  const auto second = nodes.find(FE::node_key(dealii::Point<2>(1. / 3, 1)));
  check_true("node (1/3, 1) found", second != nodes.end());
  if (second != nodes.end())
  {
    check_near("u at (1/3, 1)", second->second[0], 1e-20, 0);
    check_near("v at (1/3, 1)", second->second[1], 3, 0);
  }

  // Blank lines (and a Windows line end) are accepted.
  const std::string blank = dir + "/blank.csv";
  write(blank, "x,y,T\r\n0,0,1\r\n\r\n1,0,2\r\n");
  check_true("blank lines skipped", error_of(blank, 1, reader).empty());

  // Mistakes.
  std::string message = error_of(dir + "/missing.csv", 1, reader);
  check_true("missing file: names the parameter",
             mentions(message, "'Temperature/File' (default value)"));
  check_true("missing file: cannot open", mentions(message, "cannot open '" + dir + "/missing"));

  const std::string columns = dir + "/columns.csv";
  write(columns, "x,y,T\n0,0,1\n1,0,2,4\n");
  message = error_of(columns, 1, reader);
  check_true("columns: what was expected",
             mentions(message,
                      "columns.csv' does not have 3 columns per line (a temperature.csv "
                      "of a 2D run): line 3 has 4"));

  const std::string text = dir + "/text.csv";
  write(text, "x,y,T\n0,0,1\n1,zero,2\n");
  message = error_of(text, 1, reader);
  check_true("not a number: file, line and entry",
             mentions(message, "text.csv' line 3: 'zero' is not a number"));

  const std::string empty_entry = dir + "/empty_entry.csv";
  write(empty_entry, "x,y,T\n0,,1\n");
  message = error_of(empty_entry, 1, reader);
  check_true("empty entry: not a number", mentions(message, "line 2: '' is not a number"));

  fs::remove_all(dir);
  return summary();
}
