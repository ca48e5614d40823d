// Self-collision (eq. 2 and 6, section 3.4): the spatial hash against a
// brute-force pair search, the repulsion force as minus the gradient of R, and
// a strip folding over onto itself on a floor, with and without it.
#include "ForceAssembly.h"
#include "ObstacleContact.h"
#include "SelfCollision.h"
#include "Simulation.h"
#include "TestUtilities.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>

using namespace cloth;

namespace
{

/// The smallest distance between two particles that are not grid neighbours
/// (SelfCollision.h), by trying every pair.
double closestNonNeighbours(const ClothState& s)
{
  double closest = std::numeric_limits<double>::infinity();
  for (std::size_t p = 0; p < s.size(); ++p)
  {
    for (std::size_t q = p + 1; q < s.size(); ++q)
    {
      if (!gridNeighbours(s.grid, p, q))
      {
        closest = std::min(closest, std::hypot(s.x[p] - s.x[q], s.y[p] - s.y[q], s.z[p] - s.z[q]));
      }
    }
  }
  return closest;
}

/// A crumpled 12 x 10 sheet: every particle somewhere in a 6 cm box.
ClothState crumpled()
{
  ClothState s = restingState(ClothGrid{ 12, 10, 0.01 }, 0.2);
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> d(0.0, 0.06);
  for (std::size_t p = 0; p < s.size(); ++p)
  {
    s.x[p] = d(rng);
    s.y[p] = d(rng);
    s.z[p] = d(rng);
  }
  return s;
}
} // namespace

TEST(SelfCollision, SpatialHashFindsExactlyThePairsOfABruteForceSearch)
{
  const ClothState s = crumpled();
  const double radius = 0.012;
  SpatialHash hash;
  hash.build(s.x.data(), s.y.data(), s.z.data(), s.size(), radius);
  std::set<std::pair<std::size_t, std::size_t>> found, expected;
  for (std::size_t p = 0; p < s.size(); ++p)
  {
    int visits = 0;
    hash.forEachNear({ s.x[p], s.y[p], s.z[p] }, [&](std::size_t q) {
      ++visits;
      if (q != p && std::hypot(s.x[p] - s.x[q], s.y[p] - s.y[q], s.z[p] - s.z[q]) < radius)
      {
        EXPECT_TRUE(found.insert({ std::min(p, q), std::max(p, q) }).second || p > q) << "pair seen twice";
      }
    });
    EXPECT_LT(visits, static_cast<int>(s.size())); // the hash does prune
    for (std::size_t q = p + 1; q < s.size(); ++q)
    {
      if (std::hypot(s.x[p] - s.x[q], s.y[p] - s.y[q], s.z[p] - s.z[q]) < radius)
      {
        expected.insert({ p, q });
      }
    }
  }
  EXPECT_GT(expected.size(), 50u);
  EXPECT_EQ(found, expected);

  // The repulsion's pair list: the non-neighbour pairs closer than the thickness.
  ModelParameters model;
  model.contact.thickness = radius;
  SelfContacts contacts;
  std::vector<double> fx(s.size()), fy(s.size()), fz(s.size());
  addSelfRepulsion(s, model, 0.0, 0.0, contacts, fx, fy, fz);
  std::set<std::pair<std::size_t, std::size_t>> listed;
  for (std::size_t p = 0; p < s.size(); ++p)
  {
    for (std::uint32_t e = contacts.start[p]; e < contacts.start[p + 1]; ++e)
    {
      listed.insert({ std::min<std::size_t>(p, contacts.partner[e]), std::max<std::size_t>(p, contacts.partner[e]) });
    }
  }
  std::set<std::pair<std::size_t, std::size_t>> nonNeighbours;
  for (const auto& pair : expected)
  {
    if (!gridNeighbours(s.grid, pair.first, pair.second))
    {
      nonNeighbours.insert(pair);
    }
  }
  EXPECT_EQ(listed, nonNeighbours);
  EXPECT_EQ(contacts.pairs, static_cast<int>(nonNeighbours.size()));
}

TEST(SelfCollision, RepulsionIsMinusTheGradientOfRAndConservesMomentum)
{
  // R's derivatives against central differences.
  const double h = 0.01, c0 = 1000.0;
  for (double r : { 0.5 * h, 0.8 * h, 0.97 * h })
  {
    const double dr = 1e-7 * h;
    EXPECT_NEAR(repulsionForce(r, h, c0),
      -(repulsionEnergy(r + dr, h, c0) - repulsionEnergy(r - dr, h, c0)) / (2 * dr),
      1e-6 * repulsionForce(r, h, c0));
    EXPECT_NEAR(repulsionStiffness(r, h, c0),
      -(repulsionForce(r + dr, h, c0) - repulsionForce(r - dr, h, c0)) / (2 * dr),
      1e-6 * repulsionStiffness(r, h, c0));
  }
  EXPECT_EQ(repulsionEnergy(h, h, c0), 0.0);
  EXPECT_EQ(repulsionForce(1.5 * h, h, c0), 0.0);

  // The assembled forces of a crumpled sheet: minus the gradient of the total.
  ClothState s = crumpled();
  ModelParameters model;
  model.c0 = 0.05; // J: forces of the same size as the finite-difference scale
  model.contact.thickness = 0.012;
  auto total = [&](const ClothState& at, std::vector<double>& fx, std::vector<double>& fy, std::vector<double>& fz) {
    SelfContacts contacts;
    fx.assign(at.size(), 0.0);
    fy.assign(at.size(), 0.0);
    fz.assign(at.size(), 0.0);
    return addSelfRepulsion(at, model, 0.0, 0.0, contacts, fx, fy, fz).energy;
  };
  std::vector<double> fx, fy, fz, sx, sy, sz;
  total(s, fx, fy, fz);
  Vec3 net;
  double largest = 0.0;
  for (std::size_t p = 0; p < s.size(); ++p)
  {
    net += Vec3{ fx[p], fy[p], fz[p] };
    largest = std::max({ largest, std::abs(fx[p]), std::abs(fy[p]), std::abs(fz[p]) });
  }
  ASSERT_GT(largest, 1e-3);
  EXPECT_LT(norm(net), 1e-12 * largest * s.size());
  const double delta = 1e-8;
  for (std::size_t p = 0; p < s.size(); p += 7)
  {
    std::vector<double>* coordinate[3] = { &s.x, &s.y, &s.z };
    const double force[3] = { fx[p], fy[p], fz[p] };
    for (int axis = 0; axis < 3; ++axis)
    {
      (*coordinate[axis])[p] += delta;
      const double up = total(s, sx, sy, sz);
      (*coordinate[axis])[p] -= 2 * delta;
      const double down = total(s, sx, sy, sz);
      (*coordinate[axis])[p] += delta;
      EXPECT_NEAR(force[axis], -(up - down) / (2 * delta), 1e-5 * largest) << "particle " << p << " axis " << axis;
    }
  }
}

namespace
{
/// A 21 x 5 strip on a floor (z = 0), its east half lifted about the middle
/// column to 120 degrees so that it falls back over the west half; the run
/// returns the smallest distance between non-neighbours over the output times.
double foldOntoItself(bool selfCollision, double& restingHeight)
{
  const int nx = 21, ny = 5, crease = 10;
  const double sigma = 0.02;
  ModelParameters model;
  model.contact.thickness = 0.016;
  model.contact.selfCollision = selfCollision;
  model.viscousDamping = 2.0;
  ClothState s = restingState(ClothGrid{ nx, ny, sigma }, model.arealDensity);
  const double lift = 120.0 * Pi / 180.0;
  for (int i = 0; i < ny; ++i)
  {
    for (int j = 0; j < nx; ++j)
    {
      const std::size_t p = s.grid.index(i, j);
      const double along = (j - crease) * sigma;
      s.x[p] = j <= crease ? along : along * std::cos(lift);
      s.y[p] = i * sigma;
      s.z[p] = model.contact.thickness + (j <= crease ? 0.0 : along * std::sin(lift));
    }
  }
  Simulation sim(s, model, StepControl{});
  sim.setObstacles({ std::make_shared<PlaneObstacle>(Vec3{}, Vec3{ 0.0, 0.0, 1.0 }) });
  double closest = std::numeric_limits<double>::infinity();
  for (int frame = 1; frame <= 30; ++frame)
  {
    sim.advanceTo(0.05 * frame);
    closest = std::min(closest, closestNonNeighbours(sim.state()));
  }
  // Where the far end came to rest: on the lower layer, or through it.
  restingHeight = sim.state().z[sim.state().grid.index(2, nx - 1)];
  return closest;
}
} // namespace

TEST(SelfCollision, StripFoldingOntoItselfStaysAHalfThicknessApartOnlyWithSelfCollision)
{
  const double thickness = 0.016;
  double onTop = 0.0, through = 0.0;
  const double with = foldOntoItself(true, onTop);
  EXPECT_GE(with, 0.5 * thickness);
  EXPECT_GT(onTop, 1.5 * thickness); // resting on the lower layer
  const double without = foldOntoItself(false, through);
  EXPECT_LT(without, 0.5 * thickness); // the layers pass through each other
  EXPECT_NEAR(through, thickness, 0.2 * thickness); // down on the floor
}
