// Fitting the paper's piecewise-linear loop (section 4.2, Figure 12: the two
// lines f = kx - d and f = kx + d) to a measured KES loop given as CSV. The
// model is y = slope x + half s, s = +1 on the loading rows (x increasing) and
// -1 on the unloading rows (x decreasing): a linear least-squares fit in (slope,
// half), giving the KES rigidity (B or G) and hysteresis width (2HB or 2HG =
// 2 half), with the fit's rms and largest residual.
//
// CSV format: a header naming the two quantities with their units in brackets
// and a branch column, then one row per point:
//   curvature [1/cm], moment [gf*cm/cm], branch      (bending; or [1/m], [N])
//   angle [deg], force [gf/cm], branch               (shear; or [rad], [N/m])
// with branch "loading" or "unloading". Cells may be in double quotes, so the
// KES Loop table of the virtual KES scenes saved from ParaView as CSV reads back. Rows of one branch must move in its
// direction (a loading row's x above the previous loading row's, unless it starts
// a new sweep after an unloading row).
#pragma once

#include "SimulationParameters.h"

#include <istream>
#include <ostream>
#include <string>
#include <vector>

namespace cloth
{

/// One sample of a loop, SI: curvature (1/m) and moment per width (N m/m = N),
/// or shear angle (rad) and force per length (N/m). `loading` is true on the
/// rows where the deformation grows (the "loading" branch of the CSV).
struct KesLoopPoint
{
  double deformation;
  double response;
  bool loading;
};

struct KesLoopFit
{
  bool bending = true;   // curvature/moment (bending) or angle/force (shear)
  double rigidity = 0.0; // B in N m, or G in N/m per rad
  double width = 0.0;    // 2HB in N, or 2HG in N/m
  double rmsError = 0.0; // rms residual, N (bending) or N/m (shear)
  double maxError = 0.0; // largest residual, same unit
  int points = 0;
};

/// Reads and fits a loop file; throws std::invalid_argument naming the file and
/// line for a malformed, empty or non-monotone file or an unknown unit.
KesLoopFit fitKesLoop(const std::string& path);

/// The same from a stream; `origin` names it in the messages.
KesLoopFit fitKesLoop(std::istream& in, const std::string& origin);

/// The columns of a loop in KES units, as the CSV header names them, with the
/// size of each unit in SI (curvature [1/cm] and moment [gf*cm/cm], or angle
/// [deg] and force [gf/cm]): what a loop table or file written here contains.
struct KesLoopColumns
{
  const char* deformation;
  const char* response;
  double deformationUnit; // 1/m per 1/cm, or rad per degree
  double responseUnit;    // N per gf*cm/cm, or N/m per gf/cm (also the loop width's)
  double rigidityUnit;    // the loop's slope: N m per gf*cm^2/cm, or N/m/rad per gf/cm/deg
};
KesLoopColumns kesLoopColumns(bool bending);

/// Writes a loop in this format, in KES units (curvature [1/cm], moment
/// [gf*cm/cm], or angle [deg], force [gf/cm]), after a '#' comment line each of
/// `comment` (may be empty); fitKesLoop reads it back.
void writeKesLoop(std::ostream& out, const std::vector<KesLoopPoint>& loop, bool bending, const std::string& comment);

/// Uses a fitted loop as the fabric's: a bending fit sets B and 2HB of both the
/// weft and the warp yarns (one loop is one measurement), a shear fit G and 2HG.
void applyLoopFit(const KesLoopFit& fit, ModelParameters& model);

} // namespace cloth
