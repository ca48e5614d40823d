// The memory budget of MemoryBudget.h from Linux's /proc and the resource limits.
#include "MemoryBudget.h"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

namespace cloth
{

namespace
{
/// MemAvailable of /proc/meminfo in bytes; 0 when it cannot be read.
std::uint64_t systemAvailable()
{
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  std::uint64_t kilobytes = 0;
  std::string unit;
  while (meminfo >> key >> kilobytes >> unit)
  {
    if (key == "MemAvailable:")
    {
      return kilobytes * 1024;
    }
  }
  return 0;
}

/// What this process maps now (VmSize, /proc/self/statm), bytes.
std::uint64_t mappedNow()
{
  std::ifstream statm("/proc/self/statm");
  std::uint64_t pages = 0;
  statm >> pages;
  return pages * static_cast<std::uint64_t>(sysconf(_SC_PAGESIZE));
}

/// The soft limit of `resource` less what is mapped; UINT64_MAX when unlimited.
std::uint64_t limitLeft(int resource)
{
  rlimit limit{};
  if (getrlimit(resource, &limit) != 0 || limit.rlim_cur == RLIM_INFINITY)
  {
    return std::numeric_limits<std::uint64_t>::max();
  }
  const std::uint64_t mapped = mappedNow();
  return limit.rlim_cur > mapped ? limit.rlim_cur - mapped : 0;
}
} // namespace

MemoryBudget availableMemory()
{
  MemoryBudget budget{ std::numeric_limits<std::uint64_t>::max(), "nothing (no limit could be read)" };
  auto consider = [&](std::uint64_t bytes, const char* what) {
    if (bytes < budget.bytes)
    {
      budget = { bytes, what };
    }
  };
  if (const std::uint64_t system = systemAvailable())
  {
    consider(system, "the system's available memory (MemAvailable)");
  }
  consider(limitLeft(RLIMIT_AS), "the address-space limit (ulimit -v)");
  consider(limitLeft(RLIMIT_DATA), "the data-size limit (ulimit -d)");
  return budget;
}

std::string describeBytes(double bytes)
{
  char text[32];
  if (bytes >= 1e9)
  {
    std::snprintf(text, sizeof(text), "%.1f GB", bytes / 1e9);
  }
  else
  {
    std::snprintf(text, sizeof(text), "%.0f MB", std::max(1.0, bytes / 1e6));
  }
  return text;
}

} // namespace cloth
