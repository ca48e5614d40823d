// Benchmark (not a test): the cost of the contact passes per particle as the
// grid grows, 65^2 to 257^2 particles on 1 and 2 threads.
// - SelfCollisionPass: the self-repulsion of SelfCollision.h (primitive boxes,
//   box hash, vertex-triangle and edge-edge candidates, closest points, forces
//   and stiffness) on a 1 m sheet folded in half onto itself, the two layers
//   0.6 thickness apart (thickness = 0.1 spacing, the thin-layer case), so
//   that every primitive of the fold has partners: the nanoseconds per
//   particle should stay flat (the search is linear, not quadratic).
// - LayerCrossingPass: the step check of LayerCrossing.h on that fold, the
//   upper layer moved 0.1 thickness down and the whole sheet 1 cm sideways.
// - ObstacleContactPass: resolveObstacleContacts of ObstacleContact.h for a
//   sheet lying on a 1280-triangle sphere mesh.
#include "LayerCrossing.h"
#include "ObstacleContact.h"
#include "Parallel.h"
#include "SelfCollision.h"
#include "TestMeshes.h"

#include <benchmark/benchmark.h>

#include <cmath>

using namespace cloth;

namespace
{

void reportPerParticle(benchmark::State& state, std::size_t particles)
{
  state.counters["ns_per_particle"] = benchmark::Counter(static_cast<double>(particles) * 1e-9,
    benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

/// A 1 m sheet of n x n particles folded in half onto itself, the upper layer
/// `gap` (m) above the lower.
ClothState foldedSheet(int n, double gap)
{
  const double sigma = 1.0 / (n - 1);
  ClothState s = restingState(ClothGrid{ n, n, sigma }, 0.2);
  const int crease = n / 2;
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < n; ++j)
    {
      const std::size_t p = s.grid.index(i, j);
      const bool upper = j > crease;
      s.x[p] = (upper ? 2 * crease - j : j) * sigma;
      s.y[p] = i * sigma;
      s.z[p] = upper ? gap : 0.0;
    }
  }
  return s;
}

void SelfCollisionPass(benchmark::State& state)
{
  const int n = static_cast<int>(state.range(0));
  cloth::setThreadCount(static_cast<int>(state.range(1)));
  ModelParameters model;
  model.contact.thickness = 0.1 / (n - 1);
  const ClothState s = foldedSheet(n, 0.6 * model.contact.thickness);
  SelfContacts contacts;
  std::vector<double> fx(s.size()), fy(s.size()), fz(s.size());
  // Once untimed: a simulation keeps the workspace from step to step, and
  // the first pass's allocations (150 MB of pair lists at 257 x 257) are not
  // what each step costs.
  addSelfRepulsion(s, model, 0.0, 0.0, contacts, fx, fy, fz);
  for (auto _ : state)
  {
    const SelfRepulsion r = addSelfRepulsion(s, model, 0.0, 0.0, contacts, fx, fy, fz);
    benchmark::DoNotOptimize(r);
  }
  state.counters["pairs"] = contacts.pairs;
  reportPerParticle(state, s.size());
}

void LayerCrossingPass(benchmark::State& state)
{
  const int n = static_cast<int>(state.range(0));
  cloth::setThreadCount(static_cast<int>(state.range(1)));
  const double thickness = 0.1 / (n - 1);
  const ClothState start = foldedSheet(n, 0.6 * thickness);
  ClothState end = start;
  for (std::size_t p = 0; p < end.size(); ++p)
  {
    end.x[p] += 0.01;
    end.z[p] -= end.z[p] > 0.0 ? 0.1 * thickness : 0.0;
  }
  SelfCollisionSearch search;
  LayerCrossingCheck check =
    checkLayerCrossing(end, start.x.data(), start.y.data(), start.z.data(), thickness, search); // warm, as above
  for (auto _ : state)
  {
    check = checkLayerCrossing(end, start.x.data(), start.y.data(), start.z.data(), thickness, search);
    benchmark::DoNotOptimize(check);
  }
  state.counters["candidates"] = static_cast<double>(check.candidates);
  reportPerParticle(state, end.size());
}

void ObstacleContactPass(benchmark::State& state)
{
  const int n = static_cast<int>(state.range(0));
  cloth::setThreadCount(static_cast<int>(state.range(1)));
  // A 1280-triangle icosphere of radius 0.3 under a 1 m sheet draped on it.
  ObstacleSet obstacles = { std::make_shared<TriangleMeshObstacle>(fixtures::icosphere(Vec3{}, 0.3, 3)) };
  const double sigma = 1.0 / (n - 1);
  ClothState s = restingState(ClothGrid{ n, n, sigma }, 0.2);
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < n; ++j)
    {
      const std::size_t p = s.grid.index(i, j);
      const double x = j * sigma - 0.5, y = i * sigma - 0.5;
      s.x[p] = x;
      s.y[p] = y;
      s.z[p] = std::sqrt(std::max(0.0, 0.3 * 0.3 - x * x - y * y)) + 0.004; // in contact where over the ball
    }
  }
  ContactParameters contact;
  ContactField field;
  for (auto _ : state)
  {
    ClothState copy = s;
    resolveObstacleContacts(copy, obstacles, contact, 1e-3, field);
    benchmark::DoNotOptimize(field.contacts);
  }
  state.counters["contacts"] = field.contacts;
  reportPerParticle(state, s.size());
}

} // namespace

BENCHMARK(SelfCollisionPass)->ArgsProduct({ { 65, 129, 257 }, { 1, 2 } })->Unit(benchmark::kMillisecond);
BENCHMARK(LayerCrossingPass)->ArgsProduct({ { 65, 129, 257 }, { 1, 2 } })->Unit(benchmark::kMillisecond);
BENCHMARK(ObstacleContactPass)->ArgsProduct({ { 65, 129, 257 }, { 1, 2 } })->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
