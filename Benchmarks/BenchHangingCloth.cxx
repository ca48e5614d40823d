// Benchmark (not a test): explicit stepping of the hanging cloth, reported as
// particle-steps per second and wall seconds per simulated second, for 65^2,
// 129^2 and 257^2 particles on 1 and 2 threads, with the stretch model alone and
// with elastic bending and shear on (cotton-like B = 1e-5 N m, G = 56 N/m/rad,
// i.e. about 0.1 gf cm^2/cm and 1 gf/cm/degree). Each run starts from the
// default scene after a settling span (the first steps of a cloth at rest are
// cheap max-dt steps), then times a fixed simulated span.
#include "MaterialPresets.h"
#include "Simulation.h"

#include <benchmark/benchmark.h>
#include <omp.h>

using namespace cloth;

namespace
{

void runHangingCloth(benchmark::State& state, const ModelParameters& model)
{
  const int n = static_cast<int>(state.range(0));
  const int threads = static_cast<int>(state.range(1));
  omp_set_num_threads(threads);

  SceneParameters scene;
  scene.nx = scene.ny = n;
  scene.spacing = 1.0 / (n - 1); // always the 1 m x 1 m cloth
  Simulation sim(scene, model, StepControl{});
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
  state.counters["particle_steps_per_s"] =
    benchmark::Counter(particles * static_cast<double>(steps), benchmark::Counter::kIsRate);
  state.counters["steps_per_simulated_s"] = static_cast<double>(steps) / simulated;
  state.counters["particles"] = particles;
  state.counters["threads"] = threads;
  state.counters["wall_s_per_simulated_s"] = benchmark::Counter(
    simulated, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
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
  ModelParameters model;
  applyMaterial(materialPreset(MaterialPreset::Cotton), model);
  runHangingCloth(state, model);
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

BENCHMARK_MAIN();
