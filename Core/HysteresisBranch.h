// The branch rule of the hysteresis loops (sections 3.3, 4.2), shared by bending
// and shear: the state s in [-1, 1] follows ds/dx = (sign(dx) - s) / xt as the
// deformation x (a curvature, a shear angle) changes, so it approaches +1 while
// x grows and -1 while it shrinks, within a few transition widths xt.
#pragma once

#include <cmath>

namespace cloth
{

/// The branch s after the deformation changed by dK, transition width in the
/// same unit; the exact solution of the rule over the step.
inline double advanceBranch(double branch, double dK, double transition)
{
  if (dK > 0.0)
  {
    return 1.0 - (1.0 - branch) * std::exp(-dK / transition);
  }
  if (dK < 0.0)
  {
    return -1.0 + (1.0 + branch) * std::exp(dK / transition);
  }
  return branch;
}

} // namespace cloth
