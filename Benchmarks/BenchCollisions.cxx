// Benchmark (not a test): the cost of the contact passes per particle as the
// grid grows, 65^2 to 257^2 particles on 1 and 2 threads.
// - SelfCollisionPass: the self-repulsion of SelfCollision.h (spatial hash
//   build, pair search, forces and stiffness) on a 1 m sheet folded in half
//   onto itself, the two layers 0.6 thickness apart (thickness = spacing), so
//   that every particle of the fold has partners: the nanoseconds per particle
//   should stay flat (the search is linear, not quadratic).
// - ObstacleContactPass: resolveObstacleContacts of ObstacleContact.h for a
//   sheet lying on a 1280-triangle sphere mesh.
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

void SelfCollisionPass(benchmark::State& state)
{
  const int n = static_cast<int>(state.range(0));
  cloth::setThreadCount(static_cast<int>(state.range(1)));
  const double sigma = 1.0 / (n - 1);
  ClothState s = restingState(ClothGrid{ n, n, sigma }, 0.2);
  ModelParameters model;
  model.contact.thickness = sigma;
  const int crease = n / 2;
  for (int i = 0; i < n; ++i)
  {
    for (int j = 0; j < n; ++j)
    {
      const std::size_t p = s.grid.index(i, j);
      const bool upper = j > crease;
      s.x[p] = (upper ? 2 * crease - j : j) * sigma;
      s.y[p] = i * sigma;
      s.z[p] = upper ? 0.6 * sigma : 0.0;
    }
  }
  SelfContacts contacts;
  std::vector<double> fx(s.size()), fy(s.size()), fz(s.size());
  for (auto _ : state)
  {
    const SelfRepulsion r = addSelfRepulsion(s, model, 0.0, 0.0, contacts, fx, fy, fz);
    benchmark::DoNotOptimize(r);
  }
  state.counters["pairs"] = contacts.pairs;
  reportPerParticle(state, s.size());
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
BENCHMARK(ObstacleContactPass)->ArgsProduct({ { 65, 129, 257 }, { 1, 2 } })->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
