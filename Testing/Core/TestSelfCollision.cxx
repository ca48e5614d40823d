// Self-collision (eq. 2 and 6, section 3.4, with the primitives of
// SelfCollisionSearch.h): the closest points and the box hash against brute
// force, the candidate search against every vertex-triangle and edge-edge
// pair, the repulsion force as minus the gradient of R, the crossing check of
// a step, and a strip of thickness 0.1 Spacing folding over onto itself on a
// floor, with every integrator, with and without self-collision.
#include "BoxHash.h"
#include "ClosestPoints.h"
#include "LayerCrossing.h"
#include "ObstacleContact.h"
#include "SelfCollision.h"
#include "Simulation.h"
#include "TestUtilities.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <random>
#include <set>

using namespace cloth;

namespace
{
/// The cloth's primitives, listed here independently of the search.
struct Primitives
{
  std::vector<std::array<std::size_t, 3>> triangles;
  std::vector<std::array<std::size_t, 2>> edges;
};

Primitives primitivesOf(const ClothState& s)
{
  Primitives out;
  const ClothGrid& g = s.grid;
  for (int i = 0; i < g.ny; ++i)
  {
    for (int j = 0; j < g.nx; ++j)
    {
      const std::size_t p = g.index(i, j);
      if (j + 1 < g.nx)
      {
        out.edges.push_back({ p, p + 1 });
      }
      if (i + 1 < g.ny)
      {
        out.edges.push_back({ p, p + g.nx });
      }
      if (i + 1 < g.ny && j + 1 < g.nx)
      {
        out.triangles.push_back({ p, p + 1, p + g.nx + 1 });
        out.triangles.push_back({ p, p + g.nx + 1, p + g.nx });
        out.edges.push_back({ p, p + g.nx + 1 });
      }
    }
  }
  return out;
}

Vec3 at(const ClothState& s, std::size_t p) { return { s.x[p], s.y[p], s.z[p] }; }

template <std::size_t N, std::size_t M>
bool neighbouring(const ClothGrid& g, const std::array<std::size_t, N>& a, const std::array<std::size_t, M>& b)
{
  for (std::size_t p : a)
  {
    for (std::size_t q : b)
    {
      if (gridNeighbours(g, p, q))
      {
        return true;
      }
    }
  }
  return false;
}

/// An edge-edge pair's key: the two edges in increasing order.
std::array<std::size_t, 4> edgePairKey(std::size_t a0, std::size_t a1, std::size_t b0, std::size_t b1)
{
  return std::min(std::array<std::size_t, 4>{ a0, a1, b0, b1 }, std::array<std::size_t, 4>{ b0, b1, a0, a1 });
}

/// Every vertex-triangle and edge-edge pair outside the bending stencil and
/// its distance, by trying them all: visit(vertices as a sorted key, d).
template <class Visit>
void forEveryPair(const ClothState& s, Visit&& visit)
{
  const Primitives prim = primitivesOf(s);
  for (std::size_t v = 0; v < s.size(); ++v)
  {
    for (const auto& t : prim.triangles)
    {
      if (!neighbouring(s.grid, std::array<std::size_t, 1>{ v }, t))
      {
        const TrianglePoint c = closestPointOnTriangle(at(s, v), at(s, t[0]), at(s, t[1]), at(s, t[2]));
        visit(std::array<std::size_t, 4>{ v, t[0], t[1], t[2] }, norm(at(s, v) - c.point));
      }
    }
  }
  for (std::size_t k = 0; k < prim.edges.size(); ++k)
  {
    for (std::size_t l = k + 1; l < prim.edges.size(); ++l)
    {
      const auto& a = prim.edges[k];
      const auto& b = prim.edges[l];
      if (!neighbouring(s.grid, a, b))
      {
        const SegmentPoints c = closestPointsOfSegments(at(s, a[0]), at(s, a[1]), at(s, b[0]), at(s, b[1]));
        visit(edgePairKey(a[0], a[1], b[0], b[1]), norm(c.onP - c.onQ));
      }
    }
  }
}

/// The smallest distance between two primitives that are not grid
/// neighbours, by trying every pair.
double closestLayers(const ClothState& s)
{
  double closest = std::numeric_limits<double>::infinity();
  forEveryPair(s, [&](const std::array<std::size_t, 4>&, double d) { closest = std::min(closest, d); });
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

TEST(SelfCollision, ClosestPointsAreNoFartherThanAnySampledPair)
{
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> d(-1.0, 1.0);
  auto random = [&]() { return Vec3{ d(rng), d(rng), d(rng) }; };
  for (int trial = 0; trial < 200; ++trial)
  {
    const Vec3 p = random(), a = random(), b = random(), c = random();
    const TrianglePoint t = closestPointOnTriangle(p, a, b, c);
    EXPECT_NEAR(t.weight[0] + t.weight[1] + t.weight[2], 1.0, 1e-12);
    EXPECT_LT(norm(t.point - (t.weight[0] * a + t.weight[1] * b + t.weight[2] * c)), 1e-12);
    const Vec3 q0 = random(), q1 = random();
    const SegmentPoints e = closestPointsOfSegments(a, b, q0, q1);
    ASSERT_GE(e.s, 0.0);
    ASSERT_LE(e.s, 1.0);
    ASSERT_GE(e.t, 0.0);
    ASSERT_LE(e.t, 1.0);
    double sampledTriangle = 1e300, sampledSegments = 1e300;
    const int n = 60;
    for (int i = 0; i <= n; ++i)
    {
      for (int j = 0; i + j <= n; ++j)
      {
        const double u = double(i) / n, v = double(j) / n;
        sampledTriangle = std::min(sampledTriangle, norm(p - (a + u * (b - a) + v * (c - a))));
      }
      for (int j = 0; j <= n; ++j)
      {
        sampledSegments = std::min(
          sampledSegments, norm((a + (double(i) / n) * (b - a)) - (q0 + (double(j) / n) * (q1 - q0))));
      }
    }
    // No sample nearer than the answer; the answer within the samples' spacing.
    EXPECT_LE(norm(p - t.point), sampledTriangle + 1e-12);
    EXPECT_GT(norm(p - t.point), sampledTriangle - 0.05);
    EXPECT_LE(norm(e.onP - e.onQ), sampledSegments + 1e-12);
    EXPECT_GT(norm(e.onP - e.onQ), sampledSegments - 0.05);
  }
}

TEST(SelfCollision, BoxHashFindsEachOverlapOfABruteForceSearchOnce)
{
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> where(0.0, 1.0), size(0.0, 0.12);
  std::vector<Bounds> boxes;
  std::vector<std::uint8_t> groups;
  for (int k = 0; k < 600; ++k)
  {
    const Vec3 low{ where(rng), where(rng), where(rng) };
    // A few long boxes, as a fast vertex's sweep makes.
    const double stretch = k % 97 == 0 ? 10.0 : 1.0;
    boxes.push_back({ low, low + Vec3{ stretch * size(rng), size(rng), size(rng) } });
    groups.push_back(static_cast<std::uint8_t>(k % 2));
  }
  for (bool across : { false, true })
  {
    BoxHash hash;
    hash.boxes() = boxes;
    hash.groups() = groups;
    hash.build(0.05);
    std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
    hash.overlappingPairs(across, [](std::uint32_t, std::uint32_t) { return true; }, pairs);
    const std::set<std::pair<std::uint32_t, std::uint32_t>> found(pairs.begin(), pairs.end());
    EXPECT_EQ(found.size(), pairs.size()) << "a pair reported twice";
    std::set<std::pair<std::uint32_t, std::uint32_t>> expected;
    for (std::uint32_t k = 0; k < boxes.size(); ++k)
    {
      for (std::uint32_t l = k + 1; l < boxes.size(); ++l)
      {
        const Bounds& p = boxes[k];
        const Bounds& q = boxes[l];
        const bool overlap = p.low.x <= q.high.x && q.low.x <= p.high.x && p.low.y <= q.high.y &&
          q.low.y <= p.high.y && p.low.z <= q.high.z && q.low.z <= p.high.z;
        if (overlap && (!across || groups[k] != groups[l]))
        {
          expected.insert({ k, l });
        }
      }
    }
    EXPECT_GT(expected.size(), 100u);
    EXPECT_EQ(found, expected);
  }
}

TEST(SelfCollision, SearchFindsEveryPairWithinReachAndTheRepulsionListsThoseWithinThickness)
{
  const ClothState s = crumpled();
  const double thickness = 0.006;
  std::set<std::array<std::size_t, 4>> within, touching;
  forEveryPair(s, [&](const std::array<std::size_t, 4>& key, double d) {
    if (d < 2.0 * thickness)
    {
      within.insert(key);
    }
    if (d < thickness)
    {
      touching.insert(key);
    }
  });
  ASSERT_GT(touching.size(), 20u);

  SelfCollisionSearch search;
  search.findNear(s, thickness);
  std::set<std::array<std::size_t, 4>> candidates;
  for (std::size_t k = 0; k < search.candidates(); ++k)
  {
    const auto v = search.vertices(k);
    candidates.insert(k < search.pointTriangles() ? std::array<std::size_t, 4>{ v[0], v[1], v[2], v[3] }
                                                  : edgePairKey(v[0], v[1], v[2], v[3]));
  }
  for (const auto& key : within)
  {
    EXPECT_EQ(candidates.count(key), 1u) << "pair " << key[0] << " " << key[1] << " " << key[2] << " " << key[3];
  }
  EXPECT_LT(search.candidates(), 20 * within.size()); // the boxes do prune

  ModelParameters model;
  model.contact.thickness = thickness;
  SelfContacts contacts;
  std::vector<double> fx(s.size()), fy(s.size()), fz(s.size());
  addSelfRepulsion(s, model, 0.0, 0.0, contacts, fx, fy, fz);
  std::set<std::array<std::size_t, 4>> listed;
  for (const TouchingPair& t : contacts.touching)
  {
    const auto& v = t.at.vertex;
    listed.insert(t.at.edgeEdge ? edgePairKey(v[0], v[1], v[2], v[3])
                                : std::array<std::size_t, 4>{ v[0], v[1], v[2], v[3] });
    EXPECT_LT(t.at.distance, thickness);
  }
  EXPECT_EQ(listed, touching);
  EXPECT_EQ(contacts.pairs, static_cast<int>(touching.size()));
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
  model.contact.thickness = 0.008;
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
  const double delta = 1e-9;
  for (std::size_t p = 0; p < s.size(); p += 5)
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
/// A 9 x 3 strip folded flat onto itself about column 4: the east part lies
/// `gap` (m) above the west part.
ClothState foldedFlat(double gap)
{
  const int nx = 9, ny = 3, crease = 4;
  const double sigma = 0.01;
  ClothState s = restingState(ClothGrid{ nx, ny, sigma }, 0.2);
  for (int i = 0; i < ny; ++i)
  {
    for (int j = 0; j < nx; ++j)
    {
      const std::size_t p = s.grid.index(i, j);
      s.x[p] = (j <= crease ? j : 2 * crease - j) * sigma;
      s.y[p] = i * sigma;
      s.z[p] = j <= crease ? 0.0 : gap;
    }
  }
  return s;
}

/// The check of moving the upper layer (the columns past the crease) by `down`
/// (m) and everything by `common`.
double safeFractionOfMove(double gap, double down, const Vec3& common, bool limitDepth = true)
{
  const ClothState start = foldedFlat(gap);
  ClothState end = start;
  for (std::size_t p = 0; p < end.size(); ++p)
  {
    const bool upper = static_cast<int>(p % 9) > 4;
    end.x[p] += common.x;
    end.y[p] += common.y;
    end.z[p] += common.z - (upper ? down : 0.0);
  }
  SelfCollisionSearch search;
  return checkLayerCrossing(end, start.x.data(), start.y.data(), start.z.data(), 0.001, search, limitDepth)
    .safeFraction;
}
} // namespace

TEST(LayerCrossing, AStepThroughALayerIsRefusedAndAShortOrCommonOneAccepted)
{
  const double gap = 0.0008; // inside the 1 mm thickness
  // Through the lower layer (to 0.8 mm below it): the pair closing most closes
  // 1.6 mm against a 0.4 mm allowance.
  const double through = safeFractionOfMove(gap, 2.0 * gap, {}, false);
  EXPECT_NEAR(through, 0.25, 0.01);
  EXPECT_LE(safeFractionOfMove(gap, 2.0 * gap, {}), through);
  // A third of the gap: no crossing, but 33 % deeper where 2 % are allowed.
  EXPECT_EQ(safeFractionOfMove(gap, gap / 3.0, {}, false), 1.0);
  EXPECT_NEAR(safeFractionOfMove(gap, gap / 3.0, {}), 0.06, 0.001);
  // 1 % of the gap: safe, also with the whole cloth falling 5 cm meanwhile.
  EXPECT_EQ(safeFractionOfMove(gap, gap / 100.0, {}), 1.0);
  EXPECT_EQ(safeFractionOfMove(gap, gap / 100.0, { 0.0, 0.0, -0.05 }), 1.0);
  // From 2 mm apart to just outside the thickness: safe; to 1.2 mm inside it
  // (20 % in): not.
  EXPECT_EQ(safeFractionOfMove(0.002, 0.00099, {}), 1.0);
  EXPECT_LT(safeFractionOfMove(0.002, 0.0012, {}), 1.0);
  // Far apart layers moving together through 10 cm: nothing to check.
  EXPECT_EQ(safeFractionOfMove(0.02, 0.0, { 0.1, -0.1, 0.1 }), 1.0);
}

TEST(LayerCrossing, ExplicitStepsThatWouldCarryALayerThroughAreRetriedShorter)
{
  // A soft strip (C0 = 1 J: explicit steps of about a millisecond) folded
  // flat, its upper layer 2 mm above the lower one and thrown down at 2 m/s:
  // a stable step would carry it through the 1 mm thickness.
  for (Integrator integrator : { Integrator::ExplicitEuler, Integrator::Leapfrog })
  {
    ModelParameters model;
    model.c0 = 1.0;
    model.contact.thickness = 0.001;
    model.contact.selfCollision = true;
    model.gravity = {};
    ClothState s = foldedFlat(0.002);
    for (std::size_t p = 0; p < s.size(); ++p)
    {
      s.vz[p] = s.z[p] > 0.0 ? -2.0 : 0.0;
    }
    StepControl control;
    control.integrator = integrator;
    Simulation sim(s, model, control);
    double closest = std::numeric_limits<double>::infinity();
    for (int k = 1; k <= 20; ++k)
    {
      sim.advanceTo(0.0005 * k);
      closest = std::min(closest, closestLayers(sim.state()));
    }
    EXPECT_GT(sim.solverStatistics().rejectedSteps, 0) << integratorName(integrator);
    EXPECT_GE(closest, 0.5 * model.contact.thickness) << integratorName(integrator);
  }
}

namespace
{
/// A 21 x 5 strip on a floor (z = 0), its east half lifted about the middle
/// column to 120 degrees so that it falls back over the west half; the run
/// returns the smallest distance between non-neighbouring primitives over the
/// output times.
struct Fold
{
  double closest; // m
  int over;       // particles of the folded half over the lower half at the end
  int through;    // those of them less than 0.5 thickness above it
};

Fold foldOntoItself(Integrator integrator, bool selfCollision, double thickness)
{
  Fold result{};
  const int nx = 21, ny = 5, crease = 10;
  const double sigma = 0.02;
  ModelParameters model;
  model.contact.thickness = thickness;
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
  StepControl control;
  control.integrator = integrator;
  Simulation sim(s, model, control);
  sim.setObstacles({ std::make_shared<PlaneObstacle>(Vec3{}, Vec3{ 0.0, 0.0, 1.0 }) });
  double closest = std::numeric_limits<double>::infinity();
  for (int frame = 1; frame <= 30; ++frame)
  {
    sim.advanceTo(0.05 * frame);
    closest = std::min(closest, closestLayers(sim.state()));
  }
  result.closest = closest;
  // Where the folded-over half came to rest: of its particles over a triangle
  // of the lower half (seen from above), those less than half a thickness
  // above it (through it, on the floor).
  const ClothState& end = sim.state();
  result.over = result.through = 0;
  const Primitives lower = primitivesOf(end);
  for (int i = 0; i < ny; ++i)
  {
    for (int j = crease + 2; j < nx; ++j)
    {
      const Vec3 p = at(end, end.grid.index(i, j));
      for (const auto& t : lower.triangles)
      {
        const std::size_t east = std::max({ t[0] % nx, t[1] % nx, t[2] % nx });
        if (static_cast<int>(east) >= crease)
        {
          continue; // not in the lower half (the crease curls up)
        }
        const Vec3 a = at(end, t[0]), b = at(end, t[1]), c = at(end, t[2]);
        // Barycentric coordinates of p in the triangle's projection on z = 0.
        const double area = (b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y);
        const double u = ((b.x - p.x) * (c.y - p.y) - (c.x - p.x) * (b.y - p.y)) / area;
        const double v = ((c.x - p.x) * (a.y - p.y) - (a.x - p.x) * (c.y - p.y)) / area;
        const double w = 1.0 - u - v;
        if (u >= 0.0 && v >= 0.0 && w >= 0.0)
        {
          ++result.over;
          result.through += p.z < u * a.z + v * b.z + w * c.z + 0.5 * thickness ? 1 : 0;
          break;
        }
      }
    }
  }
  return result;
}

class ThinFold : public ::testing::TestWithParam<Integrator>
{
};
} // namespace

TEST_P(ThinFold, StripFoldingOntoItselfStaysAHalfThicknessApartAtATenthOfTheSpacing)
{
  const double thickness = 0.1 * 0.02;
  const Fold with = foldOntoItself(GetParam(), true, thickness);
  EXPECT_GE(with.closest, 0.5 * thickness);
  EXPECT_GE(with.over, 10); // the fold is over the lower half
  EXPECT_EQ(with.through, 0);
}

INSTANTIATE_TEST_SUITE_P(EveryIntegrator, ThinFold, fixtures::everyIntegrator(), fixtures::integratorTestName);

TEST(SelfCollision, WithoutItTheThinFoldPassesThroughItself)
{
  const double thickness = 0.1 * 0.02;
  const Fold without = foldOntoItself(Integrator::SemiImplicitEuler, false, thickness);
  EXPECT_LT(without.closest, 0.5 * thickness); // the layers pass through each other
  EXPECT_GE(without.over, 10);
  EXPECT_EQ(without.through, without.over); // down on the floor
}
