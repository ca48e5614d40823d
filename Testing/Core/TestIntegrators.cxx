// The four integrators of section 3.5 through Simulation: convergence orders on
// a problem with a closed-form solution, energy behaviour without dissipation,
// the semi-implicit step against the explicit one on stiff cotton, the two
// linear solvers against each other, and a solve that does not converge.
#include "ForceJacobian.h"
#include "MaterialPresets.h"
#include "SemiImplicitEuler.h"
#include "Simulation.h"
#include "TestUtilities.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

using namespace cloth;
using fixtures::cotton;
using fixtures::hanging;

namespace
{
constexpr Integrator AllIntegrators[] = { Integrator::ExplicitEuler, Integrator::SemiImplicitEuler,
  Integrator::Leapfrog, Integrator::RungeKutta4 };

StepControl controlFor(Integrator integrator, double maxStep)
{
  StepControl c;
  c.integrator = integrator;
  c.maxStep = maxStep;
  c.minStep = 1e-9;
  return c;
}

// A horizontal free sheet falling in still air: every particle has the same
// normal (z), the same acceleration -g + (C3 / w) vz^2 (the air force is
// C3 (m / w) |n.v| v), so the sheet stays flat at rest length and each particle
// follows the closed form of quadratic drag with terminal speed vt:
//   vz = -vt tanh(g t / vt),  z = -(vt^2 / g) ln cosh(g t / vt).
struct FallingSheet
{
  static constexpr double TerminalSpeed = 5.0; // m/s
  ModelParameters model;

  FallingSheet()
  {
    model.gravity = Vec3{ 0.0, 0.0, -9.81 };
    model.c3 = 9.81 * model.arealDensity / (TerminalSpeed * TerminalSpeed);
  }
  ClothState initial() const
  {
    ClothState s = restingState(ClothGrid{ 3, 3, 1.0 }, model.arealDensity);
    for (int i = 0; i < 3; ++i)
    {
      for (int j = 0; j < 3; ++j)
      {
        s.x[s.grid.index(i, j)] = j;
        s.y[s.grid.index(i, j)] = i;
      }
    }
    return s;
  }
  /// |z - exact| + |vz - exact| (m, m/s) of the centre particle at time t.
  double error(const Simulation& sim, double t) const
  {
    const double g = 9.81, vt = TerminalSpeed;
    const double z = -(vt * vt / g) * std::log(std::cosh(g * t / vt));
    const double vz = -vt * std::tanh(g * t / vt);
    return std::abs(sim.state().z[4] - z) + std::abs(sim.state().vz[4] - vz);
  }
};

double totalEnergy(const Simulation& sim)
{
  return sim.summary().kineticEnergy + sim.summary().potentialEnergy();
}

} // namespace

TEST(Integrators, ConvergenceOrdersOnQuadraticDragFall)
{
  const FallingSheet problem;
  const double t = 1.0;
  const double expected[] = { 1.0, 1.0, 2.0, 4.0 }; // Euler, semi-implicit Euler, leapfrog, RK4
  for (int k = 0; k < 4; ++k)
  {
    std::vector<double> errors;
    for (double h : { 0.1, 0.05, 0.025, 0.0125 })
    {
      StepControl control = controlFor(AllIntegrators[k], h);
      control.cfl = 1.0;
      Simulation sim(problem.initial(), problem.model, control);
      sim.advanceTo(t);
      ASSERT_EQ(sim.state().stepCount, std::lround(t / h)) << integratorName(AllIntegrators[k]);
      EXPECT_LT(sim.summary().strainMax, 1e-12); // the sheet stayed flat and unstretched
      errors.push_back(problem.error(sim, t));
    }
    for (std::size_t e = 1; e < errors.size(); ++e)
    {
      const double order = std::log2(errors[e - 1] / errors[e]);
      EXPECT_NEAR(order, expected[k], 0.25)
        << integratorName(AllIntegrators[k]) << " from h = " << 0.1 / (1 << (e - 1)) << ": errors "
        << errors[e - 1] << " -> " << errors[e];
    }
  }
}

TEST(Integrators, EnergyWithoutDissipationOver10000Steps)
{
  // Elastic cotton (no hysteresis, no damping, no air) swinging from its corners.
  ModelParameters model = cotton();
  model.stretchDamping = 0.0;
  model.bendingHysteresisWeft = model.bendingHysteresisWarp = 0.0;
  model.shearHysteresis = 0.0;
  model.c3 = 0.0;
  struct Run
  {
    double largestError = 0.0; // J, max |E - E0| over the run
    double finalError = 0.0;   // J, E_end - E0
    double largestKinetic = 0.0;
  };
  auto run = [&](Integrator integrator) {
    Simulation sim(hanging(9), model, controlFor(integrator, 2e-4));
    const double e0 = totalEnergy(sim);
    Run r;
    for (int step = 0; step < 10000; ++step)
    {
      sim.step(1e9);
      r.largestError = std::max(r.largestError, std::abs(totalEnergy(sim) - e0));
      r.largestKinetic = std::max(r.largestKinetic, sim.summary().kineticEnergy);
    }
    r.finalError = totalEnergy(sim) - e0;
    return r;
  };
  const Run leapfrog = run(Integrator::Leapfrog);
  const Run euler = run(Integrator::ExplicitEuler);
  const Run backward = run(Integrator::SemiImplicitEuler);
  ASSERT_GT(leapfrog.largestKinetic, 0.01); // J: the cloth swings
  // Leapfrog: bounded, a small fraction of the energy exchanged.
  EXPECT_LT(leapfrog.largestError, 0.005 * leapfrog.largestKinetic);
  // The paper's explicit Euler updates the positions with the new velocities
  // (eq. 25, symplectic Euler): its energy error is bounded too, not growing,
  // but first order, so larger than leapfrog's.
  EXPECT_LT(euler.largestError, 0.05 * euler.largestKinetic);
  EXPECT_GT(euler.largestError, 2.0 * leapfrog.largestError);
  // Backward Euler dissipates: the energy ends well below where it started and
  // never rises above it.
  EXPECT_LT(backward.finalError, -0.1 * backward.largestKinetic);
  EXPECT_LT(backward.largestError, 1.0001 * std::abs(backward.finalError) + 1e-9 * backward.largestKinetic);
}

TEST(Integrators, SemiImplicitRunsStiffCottonWithSteps20TimesTheExplicitLimit)
{
  const SceneParameters scene = hanging(17);
  const ModelParameters model = cotton();
  Simulation explicitSim(scene, model, controlFor(Integrator::ExplicitEuler, 1e-3));
  StepControl implicitControl = controlFor(Integrator::SemiImplicitEuler, 0.01);
  Simulation implicitSim(scene, model, implicitControl);
  const std::vector<double> x0 = implicitSim.state().x, z0 = implicitSim.state().z;
  explicitSim.advanceTo(1.0);
  implicitSim.advanceTo(1.0);

  const double explicitStep = 1.0 / static_cast<double>(explicitSim.state().stepCount);
  const double implicitStep = 1.0 / static_cast<double>(implicitSim.state().stepCount);
  EXPECT_GT(implicitStep, 20.0 * explicitStep)
    << explicitSim.state().stepCount << " explicit steps, " << implicitSim.state().stepCount << " semi-implicit";

  // The same drape: every particle within 2 % of the cloth's 1 m size.
  const ClothState& b = implicitSim.state();
  const double largest = fixtures::largestDistance(explicitSim.state(), b);
  for (std::size_t p = 0; p < b.size(); ++p)
  {
    if (b.pinned[p])
    {
      EXPECT_EQ(b.x[p], x0[p]);
      EXPECT_EQ(b.z[p], z0[p]);
    }
  }
  EXPECT_LT(largest, 0.02);
  EXPECT_GT(implicitSim.solverStatistics().iterations, 0);
  EXPECT_LE(implicitSim.solverStatistics().last.residual, implicitControl.solverTolerance);
}

TEST(Integrators, ConjugateGradientAndGaussSeidelGiveTheSameVelocityChange)
{
  Simulation sim(hanging(17), cotton(), controlFor(Integrator::ExplicitEuler, 1e-3));
  sim.advanceTo(0.1); // a moving, strained, partly bent cloth
  StepControl control = controlFor(Integrator::SemiImplicitEuler, 1e-3);
  control.solverTolerance = 1e-10;
  control.solverMaxIterations = 100000;
  SemiImplicitWorkspace ws;
  assembleForceJacobian(sim.state(), sim.model(), sim.forces(), JacobianForm::Definite, ws.jacobian);
  std::vector<Eigen::VectorXd> dv;
  for (LinearSolver solver : { LinearSolver::ConjugateGradient, LinearSolver::GaussSeidel })
  {
    control.solver = solver;
    const SolveReport report = solveVelocityChange(sim.state(), sim.forces(), 2e-3, control, ws);
    ASSERT_TRUE(report.converged) << linearSolverName(solver) << ": residual " << report.residual;
    EXPECT_GT(report.iterations, 1);
    dv.push_back(ws.dv);
  }
  ASSERT_GT(dv[0].norm(), 0.0);
  // Residuals of 1e-10 each; the system's conditioning turns that into at
  // most about 1e-7 of the solution here.
  EXPECT_LT((dv[0] - dv[1]).norm(), 1e-7 * dv[0].norm());
  // Pinned particles are filtered: exactly no velocity change.
  for (std::size_t p = 0; p < sim.state().size(); ++p)
  {
    if (sim.state().pinned[p])
    {
      EXPECT_EQ(dv[1].segment<3>(static_cast<Eigen::Index>(3 * p)).norm(), 0.0);
      EXPECT_EQ(dv[0].segment<3>(static_cast<Eigen::Index>(3 * p)).norm(), 0.0);
    }
  }
}

TEST(Integrators, NonConvergingSolveIsReportedAndTheStateKept)
{
  StepControl control = controlFor(Integrator::SemiImplicitEuler, 1e-3);
  control.solverMaxIterations = 0;
  EXPECT_THROW(
    {
      try
      {
        Simulation(hanging(9), cotton(), control);
      }
      catch (const std::invalid_argument& e)
      {
        EXPECT_NE(std::string(e.what()).find("SolverMaxIterations"), std::string::npos) << e.what();
        throw;
      }
    },
    std::invalid_argument);

  for (LinearSolver solver : { LinearSolver::ConjugateGradient, LinearSolver::GaussSeidel })
  {
    control.solver = solver;
    control.solverMaxIterations = 1;
    control.solverTolerance = 1e-14;
    control.minStep = 1e-4;
    Simulation sim(hanging(9), cotton(), control);
    sim.advanceTo(0.0); // nothing to do
    const ClothState before = sim.state();
    try
    {
      sim.advanceTo(0.05);
      FAIL() << "a one-iteration solve to 1e-14 cannot converge";
    }
    catch (const SimulationError& e)
    {
      const std::string what = e.what();
      EXPECT_NE(what.find("did not converge"), std::string::npos) << what;
      EXPECT_NE(what.find(linearSolverName(solver)), std::string::npos) << what;
    }
    EXPECT_EQ(sim.state().time, before.time);
    EXPECT_EQ(sim.state().x, before.x);
    EXPECT_EQ(sim.state().vz, before.vz);
    EXPECT_EQ(sim.state().quadrantBranch, before.quadrantBranch);
  }
}

TEST(Integrators, EveryIntegratorKeepsPinsAndLandsOnOutputTimes)
{
  for (Integrator integrator : AllIntegrators)
  {
    Simulation sim(hanging(9), cotton(), controlFor(integrator, 1e-3));
    const ClothState start = sim.state();
    sim.advanceTo(0.0123);
    EXPECT_EQ(sim.state().time, 0.0123) << integratorName(integrator);
    for (std::size_t p = 0; p < start.size(); ++p)
    {
      if (start.pinned[p])
      {
        EXPECT_EQ(sim.state().x[p], start.x[p]);
        EXPECT_EQ(sim.state().z[p], start.z[p]);
        EXPECT_EQ(sim.state().vz[p], 0.0);
      }
    }
    EXPECT_LT(sim.state().z[sim.state().grid.index(0, 4)], start.z[sim.state().grid.index(0, 4)])
      << integratorName(integrator) << ": the free bottom edge falls";
  }
}

TEST(Integrators, SemiImplicitResultDoesNotDependOnThreadCount)
{
  // The Jacobian is assembled in row colours and CG's products split by rows,
  // so the step is bit-identical for any number of threads.
  fixtures::expectSameOnOneAndTwoThreads([] {
    Simulation sim(hanging(17), cotton(), controlFor(Integrator::SemiImplicitEuler, 0.01));
    sim.advanceTo(0.1);
    return sim.state();
  });
}
