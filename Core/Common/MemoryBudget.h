// What memory a run may count on, so that a grid too large for the machine is
// refused with the figures before it is attempted (a 3000 x 3000 grid otherwise
// ends, minutes later, in std::bad_alloc that tells the user nothing).
#pragma once

#include <cstdint>
#include <string>

namespace cloth
{

/// Bytes this process can still allocate, and what limits it.
struct MemoryBudget
{
  std::uint64_t bytes = 0;
  std::string limitedBy; // "MemAvailable", "the address-space limit (ulimit -v)", ...
};

/// The smallest of the system's MemAvailable (/proc/meminfo) and, where set,
/// the address-space and data-size limits (ulimit -v, -d) less what this process
/// already maps. When none can be read: unbounded (UINT64_MAX).
MemoryBudget availableMemory();

/// "1.5 GB", "820 MB": a byte count for a message.
std::string describeBytes(double bytes);

} // namespace cloth
