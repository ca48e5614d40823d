// The runs of clothsim: time series, cantilever, loop fit.
#include "ClothsimRun.h"

#include "ClothsimReport.h"
#include "ClothsimSeries.h"

#include "CantileverInstrument.h"
#include "CusickInstrument.h"
#include "DrapeValidation.h"
#include "FabricTable.h"
#include "KesLoopFit.h"
#include "Parallel.h"
#include "vtkClothFieldNames.h"
#include "vtkClothSimulation.h"
#include "vtkClothSimulationParameters.h"

#include "vtkCallbackCommand.h"
#include "vtkExecutive.h"
#include "vtkInformation.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkStreamingDemandDrivenPipeline.h"

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <vector>

namespace clothsim
{

namespace
{

namespace fields = cloth::fields;

struct ProgressReporter
{
  bool quiet = false;
  bool failed = false;
  std::vector<double> times;
  double peakStrain = 0.0;
  vtkClothSimulation* source = nullptr;
};

void onSourceEvent(vtkObject*, unsigned long event, void* clientData, void* callData)
{
  auto* r = static_cast<ProgressReporter*>(clientData);
  if (event == vtkCommand::ErrorEvent)
  {
    // An observed error is not printed by VTK: print the message itself, which
    // names the property or the failure, without VTK's source-line preamble.
    r->failed = true;
    std::string message = callData ? static_cast<const char*>(callData) : "unknown error";
    const std::size_t colon = message.find("): ");
    if (colon != std::string::npos)
    {
      message = message.substr(colon + 3);
    }
    while (!message.empty() && (message.back() == '\n' || message.back() == ' '))
    {
      message.pop_back();
    }
    std::cerr << "clothsim: error: " << message << "\n";
    return;
  }
  if (r->failed)
  {
    return;
  }
  vtkPolyData* out = r->source->GetOutput();
  r->peakStrain = std::max(r->peakStrain, fieldValue(out, fields::MaxStrain));
  if (!r->quiet)
  {
    const double t = fieldValue(out, fields::SimulationTime);
    const double end = r->times.empty() ? t : r->times.back();
    std::cerr << "clothsim: t = " << std::setw(8) << t << " s of " << end << " s, "
              << static_cast<long long>(fieldValue(out, fields::StepCount)) << " steps, dt = "
              << fieldValue(out, fields::TimeStep) << " s, max strain "
              << fieldValue(out, fields::MaxStrain) << "\n";
  }
}

/// The output times the source advertises.
std::vector<double> outputTimes(vtkClothSimulation* source)
{
  vtkInformation* info = source->GetOutputInformation(0);
  const int count = info->Length(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  const double* times = info->Get(vtkStreamingDemandDrivenPipeline::TIME_STEPS());
  return std::vector<double>(times, times + count);
}

/// Simulates through every output time, writing each frame when `writer` is
/// given; false at the first failure (the frames before it stay written).
bool simulateSeries(const std::vector<double>& times, vtkClothSimulation* source, SeriesWriter* writer)
{
  if (writer && !writer->open())
  {
    return false;
  }
  for (double t : times)
  {
    if (!source->UpdateTimeStep(t))
    {
      return false;
    }
    if (writer && !writer->write(source->GetOutput(), t))
    {
      return false;
    }
  }
  return true;
}

/// Reports a finished series: the Cusick line, then the figures (with the KES
/// loop written beside the .pvd); the exit status.
int report(const Options& options, vtkClothSimulation* source, const SeriesRun& run)
{
  if (options.scene == "cusick")
  {
    vtkPolyData* last = source->GetOutput();
    printCusickLine(fieldValue(last, fields::DrapeCoefficient), fieldValue(last, fields::DrapeNodes),
      fieldValue(last, fields::ProjectedArea), fieldValue(last, fields::SimulationTime));
  }
  Json figures;
  if (!seriesFigures(options, source, run, figures))
  {
    return 1;
  }
  std::cout << jsonLine(figures) << std::endl;
  return 0;
}

} // namespace

int useThreads(const Options& options)
{
  if (options.threads > 0)
  {
    cloth::setThreadCount(options.threads);
  }
  return options.threads > 0 ? options.threads : cloth::threadCount();
}

int fitLoop(const std::string& path)
{
  cloth::KesLoopFit fit;
  try
  {
    fit = cloth::fitKesLoop(path);
  }
  catch (const std::exception& e)
  {
    std::cerr << "clothsim: error: " << e.what() << "\n";
    return 1;
  }
  std::cout << jsonLine(fitFigures(path, fit)) << std::endl;
  return 0;
}

int runCantilever(const Options& options, vtkClothSimulation* source, int threads)
{
  const cloth::ModelParameters model = cloth::modelParameters(source);
  const cloth::StepControl control = cloth::stepControl(source);
  const bool ratchets =
    control.integrator == cloth::Integrator::RungeKutta4 || control.integrator == cloth::Integrator::TrBdf2;
  if (ratchets &&
    (model.bendingHysteresisWeft > 0.0 || model.bendingHysteresisWarp > 0.0 || model.shearHysteresis > 0.0))
  {
    // Measured on cotton's strip: relaxed with RK4 its tip creeps on at about
    // 0.1 rad/s (bending loop) or it keeps shaking at 2 cm/s (shear loop alone)
    // and never meets the settling test (30 s of relaxation, tens of millions
    // of steps); explicit Euler and leapfrog settle it in 0.6 s. TR-BDF2's tip
    // stops, but the forces of the vibration it keeps (1-5 % of the particles'
    // weight) stay above the reading's 0.1 %; without the loops it settles.
    std::cerr << "clothsim: error: --integrator "
              << cloth::findChoice(cloth::parameter(cloth::ParameterId::Integrator), static_cast<int>(control.integrator))
                   ->key
              << " cannot relax the cantilever strip of a fabric with hysteresis (2HB or 2HG > 0, here the "
              << cloth::materialSource(source)
              << " fabric's): its stages keep the loops walking and the strip never settles. Use "
                 "implicit-euler-newton (the default), semi-implicit-euler, explicit-euler or leapfrog, or a fabric "
                 "without hysteresis (--d-bending 0 0 --d-shear 0)\n";
    return 1;
  }
  cloth::CantileverParameters test;
  test.segments = options.segments;
  test.overhang = options.overhang;
  if (test.overhang == 0.0 && model.bendingRigidityWeft > 0.0 && model.arealDensity > 0.0 &&
    cloth::norm(model.gravity) > 0.0)
  {
    // Twice the bending length (B / (W g))^(1/3) under the gravity in use, where
    // the tip droops to about 41.5 degrees.
    test.overhang = 2.0 * cloth::expectedBendingLength(model);
  }
  const auto start = std::chrono::steady_clock::now();
  cloth::CantileverResult r;
  try
  {
    r = cloth::runCantileverTest(test, model, control);
  }
  catch (const std::exception& e)
  {
    std::cerr << "clothsim: error: " << e.what() << "\n";
    return 1;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  Json figures = cantileverFigures(test, r, threads, wall);
  figures["fabric"] = fabricFigures(model, cloth::materialSource(source));
  std::cout << jsonLine(figures) << std::endl;
  if (!r.converged)
  {
    std::cerr << "clothsim: the strip did not settle within " << test.maxSimulatedTime
              << " s of relaxation\n";
    return 1;
  }
  return 0;
}

int runSettledCusick(const Options&, vtkClothSimulation* source, int threads)
{
  cloth::CusickSettling settling;
  settling.maxTime = source->GetDuration();
  const auto start = std::chrono::steady_clock::now();
  cloth::CusickResult r;
  try
  {
    r = cloth::runCusickTest(cloth::sceneParameters(source), cloth::modelParameters(source),
      cloth::stepControl(source), settling);
  }
  catch (const std::exception& e)
  {
    std::cerr << "clothsim: error: " << e.what() << "\n";
    return 1;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  printCusickLine(r.reading.coefficient, r.reading.nodes, r.reading.projectedArea, r.settledTime,
    r.settled ? "settled" : "not settled");
  std::cout << jsonLine(settledCusickFigures(source, r, threads, wall)) << std::endl;
  if (!r.settled)
  {
    std::cerr << "clothsim: the drape did not settle within --duration " << settling.maxTime << " s\n";
    return 1;
  }
  return 0;
}

int runValidation(const Options& options, vtkClothSimulation* source, int threads)
{
  const auto start = std::chrono::steady_clock::now();
  cloth::ValidationSummary summary;
  cloth::ValidationRun run;
  try
  {
    std::vector<cloth::FabricTable> tables;
    for (const std::string& path : options.validate)
    {
      tables.push_back(cloth::readFabricTable(path));
    }
    run.resolution = source->GetResolution()[0];
    run.checkResolution = options.checkResolution;
    run.control = cloth::stepControl(source);
    run.model = cloth::modelParameters(source);
    run.scales = { source->GetM(), source->GetF() };
    run.inputBand = options.inputBand;
    run.settling.maxTime = source->GetDuration();
    summary = cloth::validateDrape(tables, run, [&](const cloth::FabricValidation& v) {
      if (!options.quiet)
      {
        std::cerr << "clothsim: " << std::filesystem::path(v.table).filename().string() << ", " << v.fabric
                  << ": DC " << v.simulated << " (measured " << v.measured << "), "
                  << (v.settled ? "settled at " : "not settled by ") << v.settledTime << " s\n";
      }
    });
  }
  catch (const std::exception& e)
  {
    std::cerr << "clothsim: error: " << e.what() << "\n";
    return 1;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::cout << jsonLine(validationFigures(options.validate, run, summary, source, threads, wall)) << std::endl;
  return 0;
}

int runSeries(const Options& options, vtkClothSimulation* source, int threads)
{
  ProgressReporter reporter;
  reporter.quiet = options.quiet;
  reporter.source = source;
  vtkNew<vtkCallbackCommand> callback;
  callback->SetCallback(onSourceEvent);
  callback->SetClientData(&reporter);
  source->AddObserver(vtkCommand::ErrorEvent, callback);
  source->AddObserver(vtkCommand::EndEvent, callback);
  // The executive follows the source's own error with its "returned failure
  // for request" dump of the pipeline request: the message above already says
  // what failed, so an observer takes the dump and prints nothing.
  vtkNew<vtkCallbackCommand> silence;
  source->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, silence);

  source->UpdateInformation();
  if (reporter.failed)
  {
    return 1;
  }
  reporter.times = outputTimes(source);

  const auto start = std::chrono::steady_clock::now();
  SeriesWriter writer(options.output);
  const bool ok = simulateSeries(reporter.times, source, options.write ? &writer : nullptr);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!ok || reporter.failed)
  {
    std::cerr << "clothsim: the simulation failed (see the error above)\n";
    return 1;
  }
  return report(options, source, { threads, wall, reporter.times.size(), reporter.peakStrain });
}

} // namespace clothsim
