// Shared fixtures for the Core tests: small free sheets with reproducible random
// perturbations, and model parameters with the external forces switched off.
#pragma once

#include "ClothState.h"
#include "ForceAssembly.h"
#include "HangingScene.h"
#include "SimulationParameters.h"

#include <cmath>
#include <random>
#include <vector>

namespace cloth
{
namespace fixtures
{

/// A free (unpinned) nx x ny sheet of spacing sigma, every coordinate moved by a
/// uniform random amount of up to `amplitude` sigma, at rest.
inline ClothState perturbedSheet(int nx, int ny, double sigma, double amplitude, unsigned seed)
{
  SceneParameters scene;
  scene.nx = nx;
  scene.ny = ny;
  scene.spacing = sigma;
  scene.pinning = Pinning::None;
  ClothState s = makeHangingCloth(scene, ModelParameters{});
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(-amplitude * sigma, amplitude * sigma);
  for (std::size_t p = 0; p < s.size(); ++p)
  {
    s.x[p] += d(rng);
    s.y[p] += d(rng);
    s.z[p] += d(rng);
  }
  return s;
}

/// Gives every particle a velocity with uniform random components in
/// [-amplitude, amplitude] m/s.
inline void randomizeVelocities(ClothState& s, double amplitude, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> speed(-amplitude, amplitude);
  for (std::size_t p = 0; p < s.size(); ++p)
  {
    s.vx[p] = speed(rng);
    s.vy[p] = speed(rng);
    s.vz[p] = speed(rng);
  }
}

/// Only internal forces: no gravity.
inline ModelParameters internalOnly(double c0)
{
  ModelParameters model;
  model.c0 = c0;
  model.gravity = Vec3{ 0.0, 0.0, 0.0 };
  return model;
}

/// A point of a virtual test's loop: the deformation parameter and the
/// generalized force per area conjugate to it.
struct LoopPoint
{
  double x;
  double force;
};

/// The KES-style cycle 0 -> +max -> -max -> 0 in steps of `step`.
inline std::vector<double> kesCycle(double max, double step)
{
  std::vector<double> path;
  for (double x = 0.0; x < max; x += step) path.push_back(x);
  for (double x = max; x > -max; x -= step) path.push_back(x);
  for (double x = -max; x <= 1e-12 * max; x += step) path.push_back(x);
  return path;
}

/// A virtual test: `place(state, x)` deforms the sheet kinematically by the
/// parameter x; along `path` the hysteresis is advanced and the assembled forces
/// give, by virtual work, -sum F . dx/dparam / area (a moment per width for a
/// curvature, a force per length for a shear angle).
template <class Place>
std::vector<LoopPoint> virtualWorkLoop(
  ClothState s, const ModelParameters& model, Place place, const std::vector<double>& path, double area, double h)
{
  place(s, 0.0);
  ForceField f;
  advanceHysteresisAndComputeForces(s, model, 0.0, f, true);
  std::vector<LoopPoint> loop;
  for (double x : path)
  {
    place(s, x);
    advanceHysteresisAndComputeForces(s, model, 0.0, f, false);
    ClothState ahead = s, behind = s;
    place(ahead, x + h);
    place(behind, x - h);
    double work = 0.0;
    for (std::size_t p = 0; p < s.size(); ++p)
    {
      work += f.fx[p] * (ahead.x[p] - behind.x[p]) + f.fy[p] * (ahead.y[p] - behind.y[p]) +
        f.fz[p] * (ahead.z[p] - behind.z[p]);
    }
    loop.push_back({ x, -work / (2.0 * h) / area });
  }
  return loop;
}

/// The loop's force at x on the first rising (loading) or falling (unloading)
/// pass; NaN when the path does not pass there.
inline double loopValueAt(const std::vector<LoopPoint>& loop, double x, bool loading, double step)
{
  for (std::size_t n = 1; n < loop.size(); ++n)
  {
    const bool rising = loop[n].x > loop[n - 1].x;
    if (rising == loading && std::abs(loop[n].x - x) < 0.5 * step)
    {
      return loop[n].force;
    }
  }
  return NAN;
}

/// Work done on the material over the loop (trapezoid rule): > 0 is dissipated.
inline double loopWork(const std::vector<LoopPoint>& loop)
{
  double work = 0.0;
  for (std::size_t n = 1; n < loop.size(); ++n)
  {
    work += 0.5 * (loop[n].force + loop[n - 1].force) * (loop[n].x - loop[n - 1].x);
  }
  return work;
}

} // namespace fixtures
} // namespace cloth
