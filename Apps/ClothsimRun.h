// clothsim's runs: the time series of the simulated scenes (written as a .pvd
// or only stepped through), the cantilever test, and the fit of a KES loop.
// Each prints its figures (ClothsimReport.h) and returns the exit status.
#pragma once

#include "ClothsimOptions.h"

#include <string>

class vtkClothSimulation;

namespace clothsim
{

/// Applies --threads; the number of threads the run uses. Throws
/// std::invalid_argument beyond cloth::MaxThreads.
int useThreads(const Options& options);

/// Fits the KES loop CSV at `path` and prints the fit.
int fitLoop(const std::string& path);

/// The virtual cantilever test on the Core, with the source's parameters.
int runCantilever(const Options& options, vtkClothSimulation* source, int threads);

/// The Cusick test read once the drape has settled (--settle).
int runSettledCusick(const Options& options, vtkClothSimulation* source, int threads);

/// The settled Cusick test of every fabric of one or more measured tables
/// (--validate).
int runValidation(const Options& options, vtkClothSimulation* source, int threads);

/// The time-series scenes (all but the cantilever): through every output
/// time, with progress on stderr, then the report.
int runSeries(const Options& options, vtkClothSimulation* source, int threads);

} // namespace clothsim
