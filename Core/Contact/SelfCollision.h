// Self-collision (section 3.3, eq. 2 and 6; section 3.4): two primitives of the
// cloth that are not grid neighbours - a vertex and a triangle, or two edges
// (SelfCollisionSearch.h) - repel with the energy R of eq. 6 once they are
// closer than the cloth thickness h (the rest distance sigma replaced by h):
//   R(d) = C0 ((h - d) / d)^5   for d < h,   0 beyond,
// d the distance between their closest points. Its gradient with respect to a
// vertex is R'(d) times the vertex's weight at the closest point times the
// unit vector between them (the closest points are a minimum over the weights,
// whose own change does not move d to first order), so the forces are exact
// and their sum is zero. Thin layers hold at any thickness because the
// repulsion sees a fold wherever it crosses a cell, not only at the particles;
// that no step jumps over the repulsion is LayerCrossing.h's part.
// Friction between the layers is an impulse after the step, like the obstacle
// friction (ObstacleContact.h): the pair's relative tangential velocity stops
// when it is within mu_s times the repulsion's impulse, else loses mu_k times it.
#pragma once

#include "ClothState.h"
#include "SelfCollisionSearch.h"
#include "SimulationParameters.h"

#include <array>
#include <cstdint>
#include <limits>
#include <vector>

namespace cloth
{

/// A pair closer than the thickness and its repulsion.
struct TouchingPair
{
  PrimitivePair at; // closest points at the force evaluation
  double force;     // -dR/dd, N (> 0 pushes apart)
};

/// The pairs closer than the thickness at the last force evaluation.
struct SelfContacts
{
  std::vector<TouchingPair> touching;
  // Per particle, sum over its pairs of w^2 R''(d) n n^T (N/m; xx, yy, zz, xy,
  // xz, yz): the diagonal blocks the semi-implicit step's Jacobian adds
  // (ForceJacobian.h).
  std::vector<std::array<double, 6>> stiffness;
  std::vector<std::uint32_t> count; // per particle: the touching pairs it is part of
  int pairs = 0;                    // touching.size()
  double closest = std::numeric_limits<double>::infinity(); // their smallest distance, m
  SelfCollisionSearch search;       // workspace, rebuilt by every search
  std::vector<std::vector<TouchingPair>> chunkPairs; // workspace: per chunk of candidates
};

/// What the repulsion adds to the force summary.
struct SelfRepulsion
{
  double energy = 0.0;          // sum of R over the pairs, J
  double omegaSquaredMax = 0.0; // its share of the stiffness bound, rad^2/s^2
};

/// The largest Thickness self-collision takes, in Spacings (Simulation
/// refuses more): the nearest primitives of the flat cloth that repel each
/// other are 3 Spacings apart.
constexpr double MaxThicknessInSpacings = 2.0;

/// R(d) (J), -dR/dd (N, > 0 pushes apart) and d2R/dd2 (N/m) of eq. 6 with the
/// thickness h (m) for the rest distance; 0 for d >= h.
double repulsionEnergy(double d, double h, double c0);
double repulsionForce(double d, double h, double c0);
double repulsionStiffness(double d, double h, double c0);

/// Adds the repulsion forces to f (N) and records the touching pairs. The
/// search looks ahead by what the pairs could close within predictionStep (s)
/// at speedMax (m/s), up to one more thickness, so that the stiffness bound
/// sees a pair before it touches.
SelfRepulsion addSelfRepulsion(const ClothState& state, const ModelParameters& model, double predictionStep,
  double speedMax, SelfContacts& contacts, std::vector<double>& fx, std::vector<double>& fy,
  std::vector<double>& fz);

/// The friction impulses of the recorded pairs after a step of h (s), at the
/// step's end velocities; positions get the matching h dv.
void applySelfFriction(ClothState& state, const ContactParameters& contact, const SelfContacts& contacts, double h);

} // namespace cloth
