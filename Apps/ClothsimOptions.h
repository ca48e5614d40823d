// clothsim's command line: the simulation's options come from Core's parameter
// table (ParameterTable.h), one per property, parsed by CLI11 (vtk_cli11.h) and
// applied to the vtkClothSimulation source; the run's own options (threads,
// output, the cantilever strip) are declared here.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

class vtkClothSimulation;

namespace clothsim
{

/// A bad command line: clothsim prints it and exits with status 2.
struct UsageError : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

struct Options
{
  std::string scene;  // the Scene key ("hanging", "cusick", ...)
  std::string output; // the .pvd written; results/<scene>.pvd by default
  bool write = true;
  bool quiet = false;
  int threads = 0;       // 0: OMP_NUM_THREADS, else all cores
  std::string fitLoop;   // --fit-loop: fit a KES loop instead of simulating
  double overhang = 0.0; // cantilever: 0 = 2 (B / (W g))^(1/3)
  int segments = 24;     // cantilever resolution
  bool settle = false;   // cusick: read the drape once settled, not at --duration
  std::vector<std::string> validate; // --validate: the measured fabric tables to run
  int checkResolution = 0; // --check-resolution: each fabric again at this one
  double inputBand = 0.0;  // --input-band: B and G times 1 -/+ this for each fabric's DC band
  bool help = false;     // --help: the text is in helpText
  std::string helpText;
};

/// The path of a file written beside the .pvd: the output without ".pvd",
/// then `suffix` ("-loop.csv", ".ckp").
std::string besideOutput(const Options& options, const char* suffix);

/// Reads the command line and applies it to `source`; throws UsageError.
Options parseCommandLine(int argc, char* argv[], vtkClothSimulation* source);

} // namespace clothsim
