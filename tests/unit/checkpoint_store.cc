// Checkpoint slots: a committed slot is valid, a missing, truncated or
// changed file or an unfinished slot is detected and named, the newest valid
// slot is chosen, old slots are deleted; which parameters a resume may change.

#include "check.h"

#include <deal.II/base/mpi.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <strata/checkpoint/checkpoint_store.h>
#include <strata/checkpoint/resume_parameters.h>
#include <strata/core/input_error.h>

using namespace strata;
using namespace strata::test;

namespace
{
  bool
  mentions(const std::string &text, const std::string &part)
  {
    const bool ok = text.find(part) != std::string::npos;
    if (!ok)
      std::printf("     message: %s\n", text.c_str());
    return ok;
  }

  /** A checkpoint of @p step with two files. */
  void
  make_slot(Checkpoint::CheckpointStore &store, const unsigned int step)
  {
    const std::string folder = store.begin(step);
    write(folder + "/state.txt", "step = " + std::to_string(step) + "\n");
    write(folder + "/data", std::string(1000 + step, 'x'));
    store.commit(step);
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  namespace fs          = std::filesystem;
  const std::string dir = fs::temp_directory_path() / "strata-unit-checkpoint";
  fs::remove_all(dir);

  Checkpoint::CheckpointStore store(dir, 2, MPI_COMM_WORLD);
  bool                        none = false;
  try
  {
    std::ostringstream log;
    store.newest_valid(log);
  }
  catch (const Core::InputError &e)
  {
    none = mentions(e.what(), "there is no checkpoint");
  }
  check_true("no slot: InputError 'there is no checkpoint'", none);

  for (const unsigned int step : {10u, 20u, 30u})
    make_slot(store, step);
  const auto slots = store.slots();
  check_true("two slots kept, newest first",
             slots.size() == 2 && mentions(slots[0], "step-000030") &&
               mentions(slots[1], "step-000020"));
  check_true("committed slot is valid", Checkpoint::CheckpointStore::check(slots[0]).empty());

  // An unfinished checkpoint is never a slot.
  store.begin(40);
  check_true("unfinished .writing folder ignored", store.slots().size() == 2);

  // A truncated file.
  fs::resize_file(slots[0] + "/data", 500);
  check_true("truncated file named with its sizes",
             mentions(Checkpoint::CheckpointStore::check(slots[0]),
                      "the file data has 500 bytes, the manifest lists 1030"));
  std::ostringstream log;
  check_true("falls back to the previous slot",
             store.newest_valid(log) == slots[1] && mentions(log.str(), "step-000030"));

  // A changed file of the same size, a missing file, no manifest.
  write(slots[1] + "/data", std::string(1020, 'y'));
  check_true("changed file: wrong checksum",
             mentions(Checkpoint::CheckpointStore::check(slots[1]), "wrong checksum"));
  write(slots[1] + "/data", std::string(1020, 'x'));
  fs::remove(slots[1] + "/state.txt");
  check_true("missing file named",
             mentions(Checkpoint::CheckpointStore::check(slots[1]), "state.txt is missing"));
  fs::remove(slots[1] + "/MANIFEST");
  check_true("no manifest", mentions(Checkpoint::CheckpointStore::check(slots[1]), "MANIFEST"));
  bool all_bad = false;
  try
  {
    std::ostringstream l;
    store.newest_valid(l);
  }
  catch (const Core::InputError &e)
  {
    all_bad = mentions(e.what(), "is complete and intact");
  }
  check_true("no valid slot: InputError", all_bad);

  // Parameters.
  const std::map<std::string, std::string> saved = {{"Time/End time", "1"},
                                                    {"Output/Interval", "5"},
                                                    {"Geometry/Global refinement", "4"}};
  auto                                     now   = saved;
  now["Time/End time"]                           = "2";
  now["Output/Interval"]                         = "1";
  check_true("end time and output may change",
             Checkpoint::check_resume_parameters(saved, now).empty());
  now["Geometry/Global refinement"] = "5";
  check_true("refinement may not change, named",
             mentions(Checkpoint::check_resume_parameters(saved, now),
                      "'Geometry/Global refinement' is '5', but the checkpoint was written "
                      "with '4'"));
  check_true("round trip of the flat parameters",
             Checkpoint::from_text(Checkpoint::to_text(saved)) == saved);

  fs::remove_all(dir);
  return failures;
}
