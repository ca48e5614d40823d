// The semi-implicit (linearised backward) Euler step of section 3.5, eq. 24:
//   (M - h dF/dv - h^2 dF/dx) dv = h (F0 + h dF/dx v0),   dx = h (v0 + dv),
// with the Definite Jacobians of ForceJacobian.h, so that the matrix is
// symmetric positive definite. Pinned particles are filtered out of the system
// (Baraff and Witkin's filter for a fully constrained particle): their rows and
// columns are replaced by the identity and their right-hand side by zero, so
// dv = 0 there exactly and the rest of the system is the free particles' own,
// still symmetric positive definite. One linearisation per step (one Newton
// iteration of backward Euler); SemiImplicitStepper adapts the step on the
// solver's convergence and on the change of strain.
#pragma once

#include "ClothState.h"
#include "ForceAssembly.h"
#include "ForceJacobian.h"
#include "LinearSolve.h"
#include "SimulationParameters.h"
#include "Stepper.h"

#include <Eigen/Core>

namespace cloth
{

struct SemiImplicitWorkspace
{
  ForceJacobian jacobian; // at the step's start state, Definite form
  SparseMatrix system;    // M - h dF/dv - h^2 dF/dx, pinned rows filtered
  Eigen::VectorXd rhs;    // h (F0 + h dF/dx v0), N s
  Eigen::VectorXd dv;     // the solution, m/s
  // The last accepted step's dv and h (s), the next solve's starting guess;
  // set by the caller when it accepts a step.
  Eigen::VectorXd lastDv;
  double lastStep = 0.0;
};

/// Solves eq. 24 for a step of h (s) from `state`, whose forces and Definite
/// Jacobian (in ws.jacobian) are given; the velocity change goes to ws.dv.
SolveReport solveVelocityChange(const ClothState& state, const ForceField& forces, double h,
  const StepControl& control, SemiImplicitWorkspace& ws);

/// v += dv and x += h v for the free particles (pinned ones stay at rest).
void applyVelocityChange(ClothState& state, const Eigen::VectorXd& dv, double h);

/// The semi-implicit Euler integrator (Integrator::SemiImplicitEuler): one
/// Jacobian per step at its start; a step whose solve fails, or that changes a
/// segment's strain by more than MaxStrainChange, is retried shorter; an easy
/// step lets the next grow by MaxGrowth.
class SemiImplicitStepper final : public ImplicitStepper
{
public:
  StepResult advance(StepContext& c, double target) override;
  void save(BinaryArchive& archive) const override;
  void restore(const BinaryArchive& archive) override;

private:
  SemiImplicitWorkspace Implicit;
};

} // namespace cloth
