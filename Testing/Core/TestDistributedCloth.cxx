// The distributed cloth (HaloExchange.h) against one process: the rows split
// over 1, 2 and 3 ranks (threads of this process, InProcessRanks.h) must give
// the serial run's positions and velocities bit for bit, its steps, its step
// bounds exactly and its energies within round-off, for the three explicit
// integrators, on the hanging cloth (every force term, with hysteresis) and on
// a sheet draped over a sphere (obstacle contacts). A run that misses one halo
// exchange must be told apart.
#include "HaloExchange.h"
#include "InProcessRanks.h"
#include "Simulation.h"
#include "TestUtilities.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <mutex>
#include <string>

using namespace cloth;

namespace
{

/// What a run ends with: the whole cloth's motion and what every rank reported.
struct RunResult
{
  std::vector<double> x, y, z, vx, vy, vz;
  std::vector<double> fx, strain; // the output's per-particle results, N and dimensionless
  double time = 0.0;
  long long steps = 0;
  ForceSummary summary;
  int contacts = 0;
  StartPlacement placement; // of the obstacles added at the start
  long long bytesSent = 0;  // rank 0's halo traffic
};

struct Case
{
  SceneParameters scene;
  ModelParameters model;
  StepControl control;
  std::vector<double> outputTimes; // s, advanced to in turn
  // Obstacles added at the start (Simulation::setObstacles), made anew for
  // each rank (their state is not shared between threads).
  std::function<ObstacleSet()> addedObstacles;
};

/// The case's simulation at t = 0, on one process or with a halo, with the
/// case's added obstacles and where placing them moved the cloth.
Simulation startRun(const Case& c, StartPlacement& placement, std::shared_ptr<HaloExchange> halo = nullptr)
{
  Simulation sim(c.scene, c.model, c.control, std::move(halo));
  if (c.addedObstacles)
  {
    placement = sim.setObstacles(c.addedObstacles());
  }
  return sim;
}

/// Cotton with every force term on: hysteresis of bending and shear (the
/// preset's), the cells' twist, air with wind, viscous damping.
ModelParameters everyTerm()
{
  ModelParameters model = fixtures::cotton();
  model.biasBendingRatio = 0.5;
  model.c3 = 0.6;
  model.wind = Vec3{ 0.5, 1.0, 0.0 };
  model.viscousDamping = 0.1;
  return model;
}

Case hangingCase(Integrator integrator)
{
  Case c;
  c.scene = fixtures::hanging(13);
  c.model = everyTerm();
  c.control.integrator = integrator;
  c.outputTimes = { 0.01, 0.02 };
  return c;
}

/// A 13 x 13 sheet falling on a sphere that it reaches within the run.
Case drapeCase(Integrator integrator)
{
  Case c;
  c.scene.kind = SceneKind::SphereDrape;
  c.scene.nx = c.scene.ny = 13;
  c.scene.spacing = 0.5 / 12;
  c.model = everyTerm();
  c.model.c0 = 50.0; // a softer yarn: longer explicit steps, the sheet reaches the sphere sooner
  c.control.integrator = integrator;
  c.outputTimes = { 0.05, 0.1 };
  return c;
}

/// Particles [from, from + count) of `s` and `f` into [to, to + count) of r.
void copyMotion(const ClothState& s, const ForceField& f, std::size_t from, std::size_t to, std::size_t count, RunResult& r)
{
  auto put = [&](const std::vector<double>& src, std::vector<double>& dst) {
    std::copy(src.begin() + static_cast<std::ptrdiff_t>(from), src.begin() + static_cast<std::ptrdiff_t>(from + count),
      dst.begin() + static_cast<std::ptrdiff_t>(to));
  };
  put(s.x, r.x);
  put(s.y, r.y);
  put(s.z, r.z);
  put(s.vx, r.vx);
  put(s.vy, r.vy);
  put(s.vz, r.vz);
  put(f.fx, r.fx);
  put(f.strain, r.strain);
}

RunResult serialRun(const Case& c)
{
  RunResult r;
  Simulation sim = startRun(c, r.placement);
  for (double t : c.outputTimes)
  {
    sim.advanceTo(t);
  }
  const std::size_t n = sim.state().size();
  for (auto* v : { &r.x, &r.y, &r.z, &r.vx, &r.vy, &r.vz, &r.fx, &r.strain })
  {
    v->resize(n);
  }
  copyMotion(sim.state(), sim.forces(), 0, 0, n, r);
  r.time = sim.state().time;
  r.steps = sim.state().stepCount;
  r.summary = sim.summary();
  r.contacts = sim.contacts().contacts;
  return r;
}

/// The maxima and the contact count must be the same bit for bit on every rank
/// (and as a single process's); the energies within round-off.
void expectSameSummary(const RunResult& a, const RunResult& b, const std::string& what)
{
  EXPECT_EQ(a.summary.omegaSquaredMax, b.summary.omegaSquaredMax) << what;
  EXPECT_EQ(a.summary.speedMax, b.summary.speedMax) << what;
  EXPECT_EQ(a.summary.accelerationMax, b.summary.accelerationMax) << what;
  EXPECT_EQ(a.summary.dampingRateMax, b.summary.dampingRateMax) << what;
  EXPECT_EQ(a.summary.strainMax, b.summary.strainMax) << what;
  EXPECT_EQ(a.summary.finite, b.summary.finite) << what;
  EXPECT_EQ(a.contacts, b.contacts) << what;
  const double scale = std::abs(a.summary.potentialEnergy()) + std::abs(a.summary.kineticEnergy) + 1e-300;
  EXPECT_NEAR(a.summary.potentialEnergy(), b.summary.potentialEnergy(), 1e-12 * scale) << what;
  EXPECT_NEAR(a.summary.kineticEnergy, b.summary.kineticEnergy, 1e-12 * scale) << what;
  EXPECT_NEAR(a.summary.bendingEnergy, b.summary.bendingEnergy, 1e-12 * scale) << what;
  EXPECT_NEAR(a.summary.shearEnergy, b.summary.shearEnergy, 1e-12 * scale) << what;
}

using Wrap = std::function<std::shared_ptr<RankCommunicator>(std::shared_ptr<RankCommunicator>)>;

/// The run on `ranks` threads, each simulating its rows; the owned rows put
/// together into the whole cloth, and with `halos`, each rank's local rows
/// (owned and halo) put into a whole cloth of their own. Every rank's summary
/// must be rank 0's.
RunResult distributedRun(const Case& c, int ranks, const Wrap& wrap = {}, std::vector<RunResult>* halos = nullptr)
{
  RunResult whole;
  const std::size_t n = static_cast<std::size_t>(c.scene.nx) * static_cast<std::size_t>(c.scene.ny);
  auto blank = [&](RunResult& r) {
    for (auto* v : { &r.x, &r.y, &r.z, &r.vx, &r.vy, &r.vz, &r.fx, &r.strain })
    {
      v->assign(n, std::nan(""));
    }
  };
  blank(whole);
  if (halos)
  {
    halos->assign(static_cast<std::size_t>(ranks), RunResult{});
    std::for_each(halos->begin(), halos->end(), blank);
  }
  std::vector<RunResult> perRank(static_cast<std::size_t>(ranks));
  std::mutex mutex;
  fixtures::runOnRanks(ranks, [&](std::shared_ptr<RankCommunicator> communicator) {
    auto halo = std::make_shared<HaloExchange>(communicator, c.scene.nx, c.scene.ny);
    StartPlacement placement;
    Simulation sim = startRun(c, placement, halo);
    for (double t : c.outputTimes)
    {
      sim.advanceTo(t);
    }
    const ClothState& s = sim.state();
    const ClothPiece& piece = halo->piece();
    const std::size_t nx = static_cast<std::size_t>(piece.nx);
    std::lock_guard<std::mutex> lock(mutex);
    copyMotion(s, sim.forces(), s.ownedBegin(), static_cast<std::size_t>(piece.owned.first) * nx,
      s.ownedEnd() - s.ownedBegin(), whole);
    if (halos)
    {
      copyMotion(s, sim.forces(), 0, static_cast<std::size_t>(piece.local.first) * nx, s.size(),
        (*halos)[static_cast<std::size_t>(piece.piece)]);
    }
    RunResult& mine = perRank[static_cast<std::size_t>(piece.piece)];
    mine.time = s.time;
    mine.steps = s.stepCount;
    mine.summary = sim.summary();
    mine.contacts = sim.contacts().contacts;
    mine.bytesSent = halo->traffic().bytesSent;
    mine.placement = placement;
  }, wrap);
  for (int r = 1; r < ranks; ++r)
  {
    const RunResult& other = perRank[static_cast<std::size_t>(r)];
    EXPECT_EQ(other.time, perRank[0].time);
    EXPECT_EQ(other.steps, perRank[0].steps);
    expectSameSummary(perRank[0], other, "rank " + std::to_string(r) + " against rank 0");
    EXPECT_EQ(other.placement.moved, perRank[0].placement.moved);
    EXPECT_EQ(other.placement.deepest, perRank[0].placement.deepest);
  }
  whole.time = perRank[0].time;
  whole.steps = perRank[0].steps;
  whole.summary = perRank[0].summary;
  whole.contacts = perRank[0].contacts;
  whole.placement = perRank[0].placement;
  whole.bytesSent = perRank[0].bytesSent;
  return whole;
}

/// The particles whose position or velocity differs in any bit, and the
/// largest position difference, m.
struct Difference
{
  std::size_t particles = 0;
  double largest = 0.0;
};

/// Over the particles b holds (not NaN: a rank's local rows).
Difference difference(const RunResult& a, const RunResult& b)
{
  Difference d;
  for (std::size_t p = 0; p < a.x.size(); ++p)
  {
    if (std::isnan(b.x[p]))
    {
      continue;
    }
    const double pa[] = { a.x[p], a.y[p], a.z[p], a.vx[p], a.vy[p], a.vz[p], a.fx[p], a.strain[p] };
    const double pb[] = { b.x[p], b.y[p], b.z[p], b.vx[p], b.vy[p], b.vz[p], b.fx[p], b.strain[p] };
    if (std::memcmp(pa, pb, sizeof pa) != 0)
    {
      ++d.particles;
      d.largest = std::max(d.largest, std::hypot(pa[0] - pb[0], pa[1] - pb[1], pa[2] - pb[2]));
    }
  }
  return d;
}

void expectBitIdenticalOnRanks(const Case& c)
{
  const RunResult serial = serialRun(c);
  ASSERT_GT(serial.steps, 50) << "the run is too short to test anything";
  for (int ranks : { 1, 2, 3 })
  {
    std::vector<RunResult> halos;
    const RunResult split = distributedRun(c, ranks, {}, &halos);
    ASSERT_FALSE(std::any_of(split.x.begin(), split.x.end(), [](double x) { return std::isnan(x); }))
      << ranks << " ranks: a row is owned by no rank";
    const Difference d = difference(serial, split);
    EXPECT_EQ(d.particles, 0u) << ranks << " ranks: " << d.particles << " particles differ, by up to " << d.largest
                               << " m";
    // What a rank outputs of its halo rows (the pieces' shared and ghost rows)
    // must be their owners' too.
    for (int r = 0; r < ranks; ++r)
    {
      EXPECT_EQ(difference(serial, halos[static_cast<std::size_t>(r)]).particles, 0u)
        << ranks << " ranks: rank " << r << "'s halo rows differ from their owners'";
    }
    EXPECT_EQ(split.time, serial.time) << ranks << " ranks";
    EXPECT_EQ(split.steps, serial.steps) << ranks << " ranks";
    EXPECT_EQ(split.placement.moved, serial.placement.moved) << ranks << " ranks";
    EXPECT_EQ(split.placement.deepest, serial.placement.deepest) << ranks << " ranks";
    expectSameSummary(serial, split, std::to_string(ranks) + " ranks against one process");
    if (ranks > 1)
    {
      // At least two rows of x, y, z, vx, vy, vz to rank 0's one neighbour
      // every step (RK4: at every stage).
      const long long perExchange = 2LL * c.scene.nx * 6 * static_cast<long long>(sizeof(double));
      const long long exchangesPerStep = c.control.integrator == Integrator::RungeKutta4 ? 4 : 1;
      EXPECT_GE(split.bytesSent, split.steps * exchangesPerStep * perExchange) << ranks << " ranks";
    }
  }
}

class DistributedCloth : public ::testing::TestWithParam<Integrator>
{
};

std::string integratorLabel(const ::testing::TestParamInfo<Integrator>& info)
{
  switch (info.param)
  {
    case Integrator::ExplicitEuler:
      return "ExplicitEuler";
    case Integrator::Leapfrog:
      return "Leapfrog";
    default:
      return "RungeKutta4";
  }
}

} // namespace

TEST_P(DistributedCloth, HangingClothIsBitIdenticalToOneProcess)
{
  expectBitIdenticalOnRanks(hangingCase(GetParam()));
}

TEST_P(DistributedCloth, SphereDrapeIsBitIdenticalToOneProcess)
{
  const Case c = drapeCase(GetParam());
  ASSERT_GT(serialRun(c).contacts, 0) << "the sheet must touch the sphere by the end";
  expectBitIdenticalOnRanks(c);
}

TEST_P(DistributedCloth, ObstacleAddedUnderTheSheetIsPlacedAsOnOneProcess)
{
  // Spheres under the middle of a flat sheet, whose particles over them are
  // moved out at the start on the middle rank's rows (of 3) alone: one pokes
  // 5 cm through the sheet, one's top is 2 mm below it (within the 5 mm
  // Thickness): the deepest is then outside, which the other ranks' "none
  // here" must not replace.
  for (const double top : { 0.05, -0.002 })
  {
    Case c = drapeCase(GetParam());
    c.scene.kind = SceneKind::Sheet;
    c.outputTimes = { 0.05 };
    c.addedObstacles = [top] {
      return ObstacleSet{ std::make_shared<SphereObstacle>(Vec3{ 0.0, 0.0, top - 0.15 }, 0.15) };
    };
    const RunResult serial = serialRun(c);
    ASSERT_GT(serial.placement.moved, 0) << "top " << top;
    ASSERT_EQ(serial.placement.deepest < 0.0, top > 0.0) << "top " << top;
    SCOPED_TRACE("sphere top " + std::to_string(top) + " m");
    expectBitIdenticalOnRanks(c);
  }
}

INSTANTIATE_TEST_SUITE_P(Explicit, DistributedCloth,
  ::testing::Values(Integrator::ExplicitEuler, Integrator::Leapfrog, Integrator::RungeKutta4), integratorLabel);

namespace
{
/// Rank 1's communicator, which throws away what it receives in its
/// `skipped`-th exchange (counting from 0): the halo on that side keeps its
/// old rows for one force evaluation.
class SkippingCommunicator : public RankCommunicator
{
public:
  SkippingCommunicator(std::shared_ptr<RankCommunicator> inner, long long skipped)
    : Inner(std::move(inner))
    , Skipped(skipped)
  {
  }
  int rank() const override { return Inner->rank(); }
  int size() const override { return Inner->size(); }
  void exchange(int peer, const std::vector<double>& send, std::vector<double>& receive) override
  {
    const std::vector<double> before = receive;
    Inner->exchange(peer, send, receive);
    if (rank() == 1 && Count++ == Skipped)
    {
      receive = before;
    }
  }
  void allReduceMax(double* values, int count) override { Inner->allReduceMax(values, count); }
  void allReduceSum(double* values, int count) override { Inner->allReduceSum(values, count); }

private:
  std::shared_ptr<RankCommunicator> Inner;
  long long Skipped;
  long long Count = 0;
};
} // namespace

TEST_P(DistributedCloth, MissingOneHaloExchangeIsSeen)
{
  const Case c = hangingCase(GetParam());
  const RunResult serial = serialRun(c);
  // One exchange halfway through the run (RK4 exchanges four times a step).
  const long long skipped = serial.steps / 2;
  const RunResult broken = distributedRun(c, 2, [&](std::shared_ptr<RankCommunicator> inner) {
    return std::make_shared<SkippingCommunicator>(inner, skipped);
  });
  EXPECT_GT(difference(serial, broken).particles, 0u);
}

TEST(DistributedClothRefusal, ImplicitIntegratorsAndSelfCollisionNameTheProperty)
{
  Case c = hangingCase(Integrator::ImplicitEulerNewton);
  auto expectRefused = [](const Case& c, const std::string& property) {
    try
    {
      fixtures::runOnRanks(2, [&](std::shared_ptr<RankCommunicator> communicator) {
        Simulation(c.scene, c.model, c.control, std::make_shared<HaloExchange>(communicator, c.scene.nx, c.scene.ny));
      });
      ADD_FAILURE() << property << " was not refused";
    }
    catch (const std::invalid_argument& e)
    {
      EXPECT_NE(std::string(e.what()).find(property), std::string::npos) << e.what();
    }
  };
  expectRefused(c, "Integrator Implicit Euler (Newton)");
  c.control.integrator = Integrator::SemiImplicitEuler;
  expectRefused(c, "Integrator Semi-Implicit Euler");
  c = hangingCase(Integrator::Leapfrog);
  c.model.contact.selfCollision = true;
  c.model.contact.thickness = 0.5 * c.scene.spacing;
  expectRefused(c, "SelfCollision");
}

TEST(DistributedClothRefusal, TooFewRowsPerRankAndCheckpointsAreRefused)
{
  // 7 rows give 3 ranks two rows each; 4 ranks would own one or two.
  EXPECT_NO_THROW(clothPiece(2, 3, 7, 7));
  try
  {
    clothPiece(0, 4, 7, 7);
    ADD_FAILURE() << "4 ranks on 7 rows were accepted";
  }
  catch (const std::invalid_argument& e)
  {
    EXPECT_NE(std::string(e.what()).find("Resolution[1]"), std::string::npos) << e.what();
  }
  const Case c = hangingCase(Integrator::ExplicitEuler);
  EXPECT_THROW(fixtures::runOnRanks(2,
                 [&](std::shared_ptr<RankCommunicator> communicator) {
                   Simulation sim(
                     c.scene, c.model, c.control, std::make_shared<HaloExchange>(communicator, c.scene.nx, c.scene.ny));
                   BinaryArchive archive;
                   sim.save(archive);
                 }),
    std::invalid_argument);
}

TEST(RowPartition, OwnedRowsCoverTheGridOnceAndFollowTheCellBands)
{
  for (int ny : { 2, 7, 13, 65 })
  {
    for (int pieces = 1; pieces <= 9; ++pieces)
    {
      int next = 0;
      for (int k = 0; k < pieces; ++k)
      {
        const RowRange cells = cellRowBand(k, pieces, ny);
        const RowRange owned = ownedPointRows(k, pieces, ny);
        EXPECT_EQ(owned.first, next) << ny << " rows, piece " << k << " of " << pieces;
        EXPECT_EQ(owned.first, cells.first);
        EXPECT_EQ(owned.last, k == pieces - 1 ? ny : cells.last);
        next = owned.last;
      }
      EXPECT_EQ(next, ny);
    }
  }
}
