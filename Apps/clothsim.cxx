// clothsim: the headless runner. Drives the same vtkClothSimulation source as the
// ParaView GUI through every output time, optionally writes the series as a .pvd
// (ParaView's vtkXMLPVDWriter, one .vtp per time), and prints, last, one JSON line
// of figures for scripts and benchmarks. The options are ClothsimOptions.h, the
// runs ClothsimRun.h, the figures ClothsimReport.h.
#include "ClothsimOptions.h"
#include "ClothsimRun.h"
#include "vtkClothSimulation.h"

#include "vtkNew.h"

#include <iostream>
#include <stdexcept>

int main(int argc, char* argv[])
{
  vtkNew<vtkClothSimulation> source;
  clothsim::Options options;
  try
  {
    options = clothsim::parseCommandLine(argc, argv, source);
  }
  catch (const clothsim::UsageError& e)
  {
    std::cerr << "clothsim: " << e.what() << "\n";
    return 2;
  }
  if (options.help)
  {
    std::cout << options.helpText;
    return 0;
  }
  if (!options.fitLoop.empty())
  {
    return clothsim::fitLoop(options.fitLoop);
  }
  int threads = 0;
  try
  {
    threads = clothsim::useThreads(options);
  }
  catch (const std::invalid_argument& e)
  {
    std::cerr << "clothsim: error: --threads: " << e.what() << "\n";
    return 1;
  }
  if (!options.validate.empty())
  {
    return clothsim::runValidation(options, source, threads);
  }
  if (options.scene == "cantilever")
  {
    return clothsim::runCantilever(options, source, threads);
  }
  if (options.settle)
  {
    return clothsim::runSettledCusick(options, source, threads);
  }
  return clothsim::runSeries(options, source, threads);
}
