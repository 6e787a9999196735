#include <algorithm>
#include <cstdio>
#include <deal.II/base/mpi.h>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <strata/checkpoint/checkpoint_store.h>
#include <strata/core/input_error.h>
#include <unistd.h>

namespace strata::Checkpoint
{
  namespace fs = std::filesystem;

  namespace
  {
    const std::string manifest_name = "MANIFEST";
    const std::string manifest_head = "strata checkpoint manifest 1";

    std::string
    slot_name(const unsigned int step)
    {
      std::ostringstream s;
      s << "step-" << std::setw(6) << std::setfill('0') << step;
      return s.str();
    }

    /** The step of a slot folder "DIR/step-NNNNNN". */
    unsigned long
    slot_step(const std::string &folder)
    {
      return std::stoul(folder.substr(folder.rfind("step-") + 5));
    }

    /** FNV-1a (64 bit) of a file's bytes; false if it cannot be read. */
    bool
    checksum(const std::string &file, std::uint64_t &hash, std::uint64_t &size)
    {
      std::ifstream in(file, std::ios::binary);
      if (!in)
        return false;
      hash = 1469598103934665603ull;
      size = 0;
      std::vector<char> buffer(1 << 20);
      while (in)
      {
        in.read(buffer.data(), buffer.size());
        const std::streamsize n = in.gcount();
        for (std::streamsize i = 0; i < n; ++i)
        {
          hash ^= static_cast<unsigned char>(buffer[i]);
          hash *= 1099511628211ull;
        }
        size += n;
      }
      return in.eof();
    }

    /** Flush a file or folder to the disk. */
    void
    sync(const std::string &path)
    {
      const int fd = ::open(path.c_str(), O_RDONLY);
      if (fd >= 0)
      {
        ::fsync(fd);
        ::close(fd);
      }
    }
  } // namespace

  CheckpointStore::CheckpointStore(std::string directory, const unsigned int n_slots, MPI_Comm comm)
      : directory(std::move(directory))
      , n_slots(n_slots)
      , comm(comm)
      , is_root(dealii::Utilities::MPI::this_mpi_process(comm) == 0)
  {
  }

  std::string
  CheckpointStore::begin(const unsigned int step)
  {
    const std::string folder = directory + "/.writing-" + slot_name(step);
    std::string       problem;
    if (is_root)
    {
      std::error_code error;
      fs::create_directories(directory, error);
      // Left by a run killed while writing.
      for (const auto &e : fs::directory_iterator(directory, error))
        if (e.path().filename().string().rfind(".writing-", 0) == 0)
          fs::remove_all(e.path(), error);
      error.clear();
      fs::create_directories(folder, error);
      if (error)
        problem = "cannot create the checkpoint folder " + folder + " (" + error.message() + ")";
    }
    problem = dealii::Utilities::MPI::broadcast(comm, problem, 0);
    if (!problem.empty())
      throw Core::RunError(problem);
    return folder;
  }

  std::uint64_t
  CheckpointStore::commit(const unsigned int step)
  {
    // Every rank's files are closed.
    MPI_Barrier(comm);
    const std::string folder = directory + "/.writing-" + slot_name(step);
    const std::string slot   = directory + "/" + slot_name(step);
    std::string       problem;
    std::uint64_t     total = 0;
    if (is_root)
    {
      std::vector<std::string> files;
      std::error_code          listing;
      for (const auto &e : fs::directory_iterator(folder, listing))
        files.push_back(e.path().filename().string());
      if (listing)
        problem = "cannot list " + folder + " (" + listing.message() + ")";
      std::sort(files.begin(), files.end());
      std::ostringstream manifest;
      manifest << manifest_head << '\n';
      for (const auto &f : files)
      {
        std::uint64_t hash = 0, size = 0;
        if (!checksum(folder + "/" + f, hash, size))
        {
          problem = "cannot read back " + folder + "/" + f;
          break;
        }
        sync(folder + "/" + f);
        manifest << f << ' ' << size << ' ' << std::hex << hash << std::dec << '\n';
        total += size;
      }
      manifest << "end\n";
      if (problem.empty())
      {
        const std::string name = folder + "/" + manifest_name;
        {
          std::ofstream out(name);
          out << manifest.str();
          out.close();
          if (!out)
            problem = "cannot write " + name + " (disk full?)";
        }
        sync(name);
        sync(folder);
      }
      if (problem.empty())
      {
        std::error_code error;
        // A slot of the same step (a resumed run passes it again).
        fs::remove_all(slot, error);
        fs::rename(folder, slot, error);
        if (error)
          problem = "cannot rename " + folder + " to " + slot + " (" + error.message() + ")";
        sync(directory);
      }
      if (problem.empty())
      {
        // Slots of later steps are of the timeline this run left when it
        // resumed from an older slot (the newer ones were damaged): they
        // go, and do not count against the slots kept, which would delete
        // the new checkpoint at once.
        std::size_t kept = 0;
        for (const auto &other : slots())
        {
          std::error_code error;
          if (slot_step(other) > step || ++kept > n_slots)
            fs::remove_all(other, error);
        }
      }
    }
    problem = dealii::Utilities::MPI::broadcast(comm, problem, 0);
    if (!problem.empty())
      throw Core::RunError("the checkpoint of step " + std::to_string(step) +
                           " could not be written: " + problem);
    return dealii::Utilities::MPI::broadcast(comm, total, 0);
  }

  std::vector<std::string>
  CheckpointStore::slots() const
  {
    std::vector<std::pair<unsigned long, std::string>> found;
    std::error_code                                    error;
    if (fs::is_directory(directory, error))
      for (const auto &e : fs::directory_iterator(directory, error))
      {
        const std::string name = e.path().filename().string();
        std::error_code   kind;
        if (name.rfind("step-", 0) != 0 || !e.is_directory(kind))
          continue;
        const std::string digits = name.substr(5);
        if (digits.empty() ||
            !std::all_of(digits.begin(), digits.end(), [](char c) { return std::isdigit(c); }))
          continue;
        found.emplace_back(std::stoul(digits), e.path().string());
      }
    std::sort(found.rbegin(), found.rend());
    std::vector<std::string> result;
    for (const auto &f : found)
      result.push_back(f.second);
    return result;
  }

  std::string
  CheckpointStore::check(const std::string &folder)
  {
    std::ifstream manifest(folder + "/" + manifest_name);
    if (!manifest)
      return "it has no " + manifest_name + " (the run stopped while writing it)";
    std::string line;
    if (!std::getline(manifest, line) || line != manifest_head)
      return manifest_name + " does not start with '" + manifest_head + "'";
    bool complete = false;
    while (std::getline(manifest, line))
    {
      if (line == "end")
      {
        complete = true;
        break;
      }
      std::istringstream entry(line);
      std::string        file;
      std::uint64_t      size = 0, hash = 0;
      if (!(entry >> file >> size >> std::hex >> hash))
        return manifest_name + " has an unreadable line '" + line + "'";
      std::uint64_t actual_hash = 0, actual_size = 0;
      if (!checksum(folder + "/" + file, actual_hash, actual_size))
        return "the file " + file + " is missing or unreadable";
      if (actual_size != size)
        return "the file " + file + " has " + std::to_string(actual_size) +
               " bytes, the manifest lists " + std::to_string(size);
      if (actual_hash != hash)
        return "the file " + file + " has a wrong checksum (its contents changed)";
    }
    if (!complete)
      return manifest_name + " is incomplete";
    return "";
  }

  std::string
  CheckpointStore::newest_valid(std::ostream &log) const
  {
    std::string chosen, problem;
    if (is_root)
    {
      const auto                                       all = slots();
      std::vector<std::pair<std::string, std::string>> skipped;
      for (const auto &slot : all)
      {
        const std::string what = check(slot);
        if (what.empty())
        {
          chosen = slot;
          break;
        }
        skipped.emplace_back(slot, what);
      }
      if (!chosen.empty())
        for (const auto &[slot, what] : skipped)
          log << "Warning: skipping the checkpoint " << slot << ": " << what
              << "; trying an older one" << std::endl;
      else if (all.empty())
        problem = "--resume: there is no checkpoint in " + directory +
                  " (write them with 'Checkpoints/Steps between "
                  "checkpoints' or 'Checkpoints/Wall time between "
                  "checkpoints')";
      else
      {
        // The reasons are the message: nothing was printed before it.
        problem = "--resume: none of the " + std::to_string(all.size()) + " checkpoint(s) in " +
                  directory + " is complete and intact:";
        for (const auto &[slot, what] : skipped)
          problem += "\n  " + slot + ": " + what;
      }
    }
    problem = dealii::Utilities::MPI::broadcast(comm, problem, 0);
    if (!problem.empty())
      throw Core::InputError(problem);
    return dealii::Utilities::MPI::broadcast(comm, chosen, 0);
  }
} // namespace strata::Checkpoint
