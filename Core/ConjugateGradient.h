// Preconditioned conjugate gradients for the symmetric positive definite systems
// of the implicit steps, on any matrix and preconditioner given as operations:
// the semi-implicit step's Jacobi-preconditioned solve (LinearSolve.h) and the
// Newton step's multigrid-preconditioned one (Multigrid.h). Vector operations
// are serial, in a fixed order (deterministic whatever the thread count); the
// matrix products and the preconditioner parallelise themselves.
#pragma once

#include <Eigen/Core>

#include <cmath>

namespace cloth
{

struct SolveReport
{
  int iterations = 0;     // CG iterations or Gauss-Seidel sweeps used
  double residual = 0.0;  // |b - A x| / |b| at the end (0 when b = 0)
  bool converged = false; // residual <= tolerance
};

/// Solves A x = b from the guess in x, stopping at |b - A x| <= tolerance |b| or
/// after maxIterations. multiply(p, out) sets out = A p; precondition(r, out)
/// sets out = M^-1 r for a symmetric positive definite M.
template <class Multiply, class Precondition>
SolveReport preconditionedConjugateGradient(Multiply&& multiply, Precondition&& precondition,
  const Eigen::VectorXd& b, Eigen::VectorXd& x, double tolerance, int maxIterations)
{
  SolveReport report;
  const double bNorm2 = b.squaredNorm();
  if (bNorm2 == 0.0)
  {
    x.setZero();
    report.converged = true;
    return report;
  }
  const double threshold = tolerance * tolerance * bNorm2;
  // Zero-filled: a product may leave entries it does not own (a padded grid's
  // halo, BlockStencilMatrix.h) as they are.
  Eigen::VectorXd r = Eigen::VectorXd::Zero(b.size()), z = r, p = r, ap = r;
  multiply(x, ap);
  r = b - ap;
  double rNorm2 = r.squaredNorm();
  if (rNorm2 > threshold)
  {
    precondition(r, z);
    p = z;
    double rz = r.dot(z);
    while (report.iterations < maxIterations)
    {
      multiply(p, ap);
      const double curvature = p.dot(ap);
      if (!(curvature > 0.0))
      {
        break; // not positive definite along p (or NaN): report, do not divide
      }
      const double alpha = rz / curvature;
      x += alpha * p;
      r -= alpha * ap;
      ++report.iterations;
      rNorm2 = r.squaredNorm();
      if (rNorm2 <= threshold)
      {
        break;
      }
      precondition(r, z);
      const double rzNext = r.dot(z);
      p = z + (rzNext / rz) * p;
      rz = rzNext;
    }
  }
  report.residual = std::sqrt(rNorm2 / bNorm2);
  report.converged = rNorm2 <= threshold;
  return report;
}

} // namespace cloth
