// Benchmark (not a test): stepping of the hanging cloth, reported as
// particle-steps per second and wall seconds per simulated second, for 65^2,
// 129^2 and 257^2 particles on 1 and 2 threads.
// - HangingClothExplicit*: the explicit step with the stretch model alone, with
//   elastic bending and shear on (cotton-like B = 1e-5 N m, G = 56 N/m/rad,
//   i.e. about 0.1 gf cm^2/cm and 1 gf/cm/degree), and with the full cotton
//   model; each run starts from the default scene after a settling span (the
//   first steps of a cloth at rest are cheap max-dt steps), then times a fixed
//   simulated span.
// - HangingClothCotton: the full cotton model from t = 0 over a simulated span
//   (1 s, the whole drape, or its first 20 or 5 ms) with each integrator, the
//   default step control (MaxTimeStep 1 ms) and MaxTimeStep 10 ms for the
//   semi-implicit step. One iteration is one run; the 1 s explicit runs of the
//   finer grids take from minutes to hours.
#include "MaterialPresets.h"
#include "Parallel.h"
#include "Simulation.h"

#include <benchmark/benchmark.h>

using namespace cloth;

namespace
{

/// The hanging scene with n x n particles, always the 1 m x 1 m cloth.
SceneParameters hangingScene(int n)
{
  SceneParameters scene;
  scene.kind = SceneKind::Hanging;
  scene.nx = scene.ny = n;
  scene.spacing = 1.0 / (n - 1);
  return scene;
}

/// The shipped cotton (the Cotton preset, Data/materials/cotton.kes).
ModelParameters cotton()
{
  ModelParameters model;
  applyMaterial(materialPreset(MaterialPreset::Cotton), model);
  return model;
}

/// The rates every case reports for `steps` steps of `particles` particles
/// over `simulated` seconds of simulated time.
void reportStepRates(benchmark::State& state, double particles, long long steps, double simulated)
{
  state.counters["particle_steps_per_s"] =
    benchmark::Counter(particles * static_cast<double>(steps), benchmark::Counter::kIsRate);
  state.counters["steps_per_simulated_s"] = static_cast<double>(steps) / simulated;
  state.counters["wall_s_per_simulated_s"] = benchmark::Counter(
    simulated, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

void runHangingCloth(benchmark::State& state, const ModelParameters& model)
{
  const int n = static_cast<int>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  cloth::setThreadCount(threads);

  Simulation sim(hangingScene(n), model, StepControl{});
  sim.advanceTo(0.05);

  const double span = 0.002; // simulated seconds per iteration
  long long steps = 0;
  double simulated = 0.0;
  for (auto _ : state)
  {
    const long long before = sim.state().stepCount;
    sim.advanceTo(sim.state().time + span);
    steps += sim.state().stepCount - before;
    simulated += span;
  }
  const double particles = static_cast<double>(sim.state().size());
  reportStepRates(state, particles, steps, simulated);
  state.counters["particles"] = particles;
  state.counters["threads"] = threads;
}

void HangingClothExplicit(benchmark::State& state)
{
  runHangingCloth(state, ModelParameters{});
}

void HangingClothExplicitElastic(benchmark::State& state)
{
  ModelParameters model;
  model.bendingRigidityWeft = model.bendingRigidityWarp = 1e-5;
  model.shearRigidity = 56.0;
  runHangingCloth(state, model);
}

// The full model of issue 3 with the shipped cotton (the Cotton preset,
// Data/materials/cotton.kes): bending and shear with their hysteresis loops.
void HangingClothExplicitCotton(benchmark::State& state)
{
  runHangingCloth(state, cotton());
}

// The full cotton model from t = 0 to span_ms with one integrator (its number in
// Integrator) and MaxTimeStep max_step_ms.
void HangingClothCotton(benchmark::State& state)
{
  const int n = static_cast<int>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  cloth::setThreadCount(threads);
  const SceneParameters scene = hangingScene(n);
  const ModelParameters model = cotton();
  StepControl control;
  control.integrator = static_cast<Integrator>(state.range(2));
  control.maxStep = 1e-3 * static_cast<double>(state.range(3));
  const double span = 1e-3 * static_cast<double>(state.range(4));
  long long steps = 0, iterations = 0;
  double simulated = 0.0;
  for (auto _ : state)
  {
    state.PauseTiming();
    Simulation sim(scene, model, control);
    state.ResumeTiming();
    sim.advanceTo(span);
    steps += sim.state().stepCount;
    iterations += sim.solverStatistics().iterations;
    simulated += span;
  }
  const double particles = static_cast<double>(n) * n;
  state.SetLabel(integratorName(control.integrator));
  reportStepRates(state, particles, steps, simulated);
  state.counters["solver_iterations_per_step"] =
    steps > 0 ? static_cast<double>(iterations) / static_cast<double>(steps) : 0.0;
}

void cottonIntegratorCases(benchmark::internal::Benchmark* b)
{
  b->ArgNames({ "n", "threads", "integrator", "max_step_ms", "span_ms" });
  for (int span : { 5, 20, 1000 })
  {
    for (int n : { 65, 129, 257 })
    {
      for (int threads : { 1, 2 })
      {
        for (int integrator = 0; integrator < 4; ++integrator)
        {
          b->Args({ n, threads, integrator, 1, span });
        }
        b->Args({ n, threads, 1, 10, span });
      }
    }
  }
  b->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);
}

// Every variant on the same grids and thread counts.
void hangingClothCases(benchmark::internal::Benchmark* b)
{
  b->ArgNames({ "n", "threads" })
    ->ArgsProduct({ { 65, 129, 257 }, { 1, 2 } })
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);
}

} // namespace

BENCHMARK(HangingClothExplicit)->Apply(hangingClothCases);
BENCHMARK(HangingClothExplicitElastic)->Apply(hangingClothCases);
BENCHMARK(HangingClothExplicitCotton)->Apply(hangingClothCases);
BENCHMARK(HangingClothCotton)->Apply(cottonIntegratorCases);

BENCHMARK_MAIN();
