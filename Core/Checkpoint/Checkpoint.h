// Checkpoint and resume: a run's whole state (Simulation::save) in one file, so
// that a run of hours survives a crash, a kill or a reboot and continues bit
// for bit. The file:
//   "CLOTHCKP"                      8 bytes, the magic
//   uint32 format version           CheckpointFormatVersion
//   uint32 byte-order mark          0x01020304 as written by this machine
//   uint64 n, n bytes of header     UTF-8 lines "key = value": the program's
//                                   version, the time (s) and step count, then
//                                   the front end's configuration (every
//                                   parameter that shapes the run)
//   uint64 m, m bytes of archive    the named arrays (BinaryArchive.h)
//   uint64 FNV-1a hash of the header and archive bytes, so a damaged or cut
//                                   file is refused rather than resumed.
// A checkpoint is refused, with what differs, when its program version,
// format, byte order or configuration is not this run's.
#pragma once

#include "Simulation.h"

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace cloth
{

// 3: the summary carries accelerationMax (the explicit contact bound reads it).
constexpr std::uint32_t CheckpointFormatVersion = 3;

/// The parameters that shape a run, as the front end names them ("Resolution"
/// = "65 65"): a checkpoint resumes only into a run configured the same.
/// Duration and the output interval are not among them: resuming to go on
/// further is the point.
using CheckpointConfiguration = std::vector<std::pair<std::string, std::string>>;

/// What a checkpoint's header says.
struct CheckpointHeader
{
  std::string program;  // "ClothSimulation 0.1.0"
  double time = 0.0;    // simulated time, s
  long long steps = 0;  // steps since t = 0
  CheckpointConfiguration configuration;
};

/// This build's program line ("ClothSimulation <version>").
std::string checkpointProgram();

/// Writes the simulation's state to `path` atomically: into `path`.partial,
/// flushed to disk, then renamed over `path`, so that a run killed while
/// writing leaves the previous checkpoint whole. ArchiveError when it cannot
/// (the previous file is then untouched).
void writeCheckpoint(const std::string& path, const Simulation& simulation, const CheckpointConfiguration& configuration);

/// Reads the header alone (the time to resume at); ArchiveError naming the
/// file when it is not a checkpoint of this program's format.
CheckpointHeader readCheckpointHeader(const std::string& path);

/// Continues `simulation` (built from the run's parameters) from the
/// checkpoint at `path`: ArchiveError, naming each difference, when its
/// version or configuration is not `configuration`, or when it is damaged;
/// then the simulation is unchanged. Returns its header.
CheckpointHeader resumeFromCheckpoint(
  const std::string& path, Simulation& simulation, const CheckpointConfiguration& configuration);

} // namespace cloth
