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

/// The internal energy (stretch, bending and shear), J, of s with particle p
/// moved by delta (m) along axis 0, 1 or 2 (x, y, z): for the force-gradient
/// tests.
inline double internalEnergyMoved(
  const ClothState& s, const ModelParameters& model, std::size_t p, int axis, double delta)
{
  ClothState moved = s;
  std::vector<double>* coordinate[3] = { &moved.x, &moved.y, &moved.z };
  (*coordinate[axis])[p] += delta;
  ForceField scratch;
  const ForceSummary e = computeForces(moved, model, 0.0, scratch);
  return e.stretchEnergy + e.bendingEnergy + e.shearEnergy;
}

/// Only internal forces: no gravity.
inline ModelParameters internalOnly(double c0)
{
  ModelParameters model;
  model.c0 = c0;
  model.gravity = Vec3{ 0.0, 0.0, 0.0 };
  return model;
}

} // namespace fixtures
} // namespace cloth
