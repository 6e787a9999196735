#include <algorithm>
#include <cstdio>
#include <deal.II/base/mpi.h>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <strata/core/system_memory.h>
#include <sys/resource.h>
#include <vector>

namespace strata::Core
{
  namespace
  {
    constexpr double unlimited = std::numeric_limits<double>::infinity();

    /** The value of "key: value [kB]" in a /proc file, in bytes; -1 if absent.
     */
    double
    proc_value(const std::string &file, const std::string &key)
    {
      std::ifstream in(file);
      std::string   line;
      while (std::getline(in, line))
        if (line.rfind(key + ":", 0) == 0)
        {
          std::istringstream s(line.substr(key.size() + 1));
          double             value = 0;
          std::string        unit;
          s >> value >> unit;
          return unit == "kB" ? 1024. * value : value;
        }
      return -1;
    }

    /** The first number in a file; "max" (cgroup v2) and absurd values are
     * unlimited, a missing file -1. */
    double
    file_number(const std::string &file)
    {
      std::ifstream in(file);
      std::string   word;
      if (!(in >> word))
        return -1;
      if (word == "max")
        return unlimited;
      try
      {
        const double value = std::stod(word);
        // cgroup v1 writes "no limit" as a huge page-aligned number.
        return value >= 1e18 ? unlimited : value;
      }
      catch (...)
      {
        return -1;
      }
    }

    /** "key value" in a cgroup memory.stat, bytes; 0 if absent. */
    double
    stat_value(const std::string &file, const std::string &key)
    {
      std::ifstream in(file);
      std::string   name;
      double        value = 0;
      while (in >> name >> value)
        if (name == key)
          return value;
      return 0;
    }

    /**
     * What the memory cgroups of this process leave free: for its cgroup
     * and each ancestor that has a limit, the limit less the usage without
     * the inactive page cache (which the kernel reclaims before it fails an
     * allocation). Unlimited if there is no limit.
     */
    double
    cgroup_free()
    {
      namespace fs         = std::filesystem;
      double        result = unlimited;
      std::ifstream in("/proc/self/cgroup");
      std::string   line;
      while (std::getline(in, line))
      {
        // "ID:controllers:path"; v2 has ID 0 and no controllers.
        const auto first = line.find(':'), second = line.find(':', first + 1);
        if (first == std::string::npos || second == std::string::npos)
          continue;
        const std::string        controllers = line.substr(first + 1, second - first - 1);
        const std::string        path        = line.substr(second + 1);
        std::vector<std::string> bases;
        std::string              limit_file, usage_file, inactive_key;
        if (controllers.empty())
        {
          bases        = {"/sys/fs/cgroup", "/sys/fs/cgroup/unified"};
          limit_file   = "memory.max";
          usage_file   = "memory.current";
          inactive_key = "inactive_file";
        }
        else if (("," + controllers + ",").find(",memory,") != std::string::npos)
        {
          bases        = {"/sys/fs/cgroup/memory"};
          limit_file   = "memory.limit_in_bytes";
          usage_file   = "memory.usage_in_bytes";
          inactive_key = "total_inactive_file";
        }
        else
          continue;
        for (const auto &base : bases)
        {
          std::error_code error;
          // Inside a container the path may not exist in its namespace:
          // then the root of the mount is the process's cgroup.
          fs::path dir = fs::path(base) / fs::path(path).relative_path();
          if (!fs::is_directory(dir, error))
            dir = base;
          while (true)
          {
            const double limit = file_number((dir / limit_file).string());
            if (limit >= 0 && limit < unlimited)
            {
              const double usage = std::max(0., file_number((dir / usage_file).string()));
              const double cache = stat_value((dir / "memory.stat").string(), inactive_key);
              result = std::min(result, std::max(0., limit - std::max(0., usage - cache)));
            }
            if (dir == fs::path(base) || !dir.has_parent_path() || dir.parent_path() == dir)
              break;
            dir = dir.parent_path();
          }
        }
      }
      return result;
    }

    double
    rlimit(const int resource)
    {
      struct rlimit r;
      if (getrlimit(resource, &r) != 0 || r.rlim_cur == RLIM_INFINITY)
        return unlimited;
      return static_cast<double>(r.rlim_cur);
    }
  } // namespace

  AvailableMemory
  available_memory(MPI_Comm comm)
  {
    MPI_Comm node;
    MPI_Comm_split_type(comm, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node);
    int n_node = 1;
    MPI_Comm_size(node, &n_node);
    MPI_Comm_free(&node);

    const std::string status   = "/proc/self/status";
    const double      resident = std::max(0., proc_value(status, "VmRSS"));

    AvailableMemory mine;
    mine.ranks_on_node  = n_node;
    mine.bytes          = unlimited;
    const auto consider = [&mine](const double bytes, const std::string &what)
    {
      if (bytes < mine.bytes)
      {
        mine.bytes = bytes;
        mine.limit = what;
      }
    };
    const double free = proc_value("/proc/meminfo", "MemAvailable");
    if (free >= 0)
      consider(free / n_node + resident, "the free memory of the node (MemAvailable)");
    const double cgroup = cgroup_free();
    if (cgroup < unlimited)
      consider(cgroup / n_node + resident, "the memory limit of the cgroup");
    const double as = rlimit(RLIMIT_AS);
    if (as < unlimited)
      consider(as - std::max(0., proc_value(status, "VmSize") - resident),
               "the address-space limit RLIMIT_AS (ulimit -v)");
    const double data = rlimit(RLIMIT_DATA);
    if (data < unlimited)
      consider(data - std::max(0.,
                               proc_value(status, "VmData") -
                                 std::max(0., proc_value(status, "RssAnon"))),
               "the data limit RLIMIT_DATA (ulimit -d)");
    if (mine.limit.empty())
      mine.limit = "no limit found";

    // The rank with the least decides, on every rank alike.
    std::ostringstream encoded;
    encoded.precision(17);
    encoded << mine.bytes << ' ' << mine.ranks_on_node << ' ' << mine.limit;
    AvailableMemory least;
    least.bytes = unlimited;
    for (const auto &text : dealii::Utilities::MPI::all_gather(comm, encoded.str()))
    {
      std::istringstream in(text);
      AvailableMemory    a;
      std::string        bytes;
      in >> bytes >> a.ranks_on_node;
      a.bytes = bytes == "inf" ? unlimited : std::stod(bytes);
      std::getline(in >> std::ws, a.limit);
      if (a.bytes < least.bytes || least.limit.empty())
        least = a;
    }
    return least;
  }

  std::string
  format_bytes(const double bytes)
  {
    char text[64];
    if (!(bytes < unlimited))
      return "unlimited";
    if (bytes >= 1e12)
      std::snprintf(text, sizeof(text), "%.3g TB", bytes / 1e12);
    else if (bytes >= 1e9)
      std::snprintf(text, sizeof(text), "%.3g GB", bytes / 1e9);
    else
      std::snprintf(text, sizeof(text), "%.3g MB", bytes / 1e6);
    return text;
  }
} // namespace strata::Core
