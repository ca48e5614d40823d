// Least-squares fit of the two-line hysteresis model to a measured KES loop.
#include "KesLoopFit.h"

#include "KesUnits.h"
#include "TextParsing.h"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace cloth
{

namespace
{

double parseCell(const std::string& cell, const std::string& where, const char* what)
{
  double value = 0.0;
  if (!parseWholeNumber(cell, value) || !std::isfinite(value))
  {
    throw std::invalid_argument(where + what + " '" + cell + "' is not a finite number");
  }
  return value;
}

/// What the header says: bending or shear, the columns' names and their
/// factors to SI.
struct LoopHeader
{
  bool bending = true;
  std::string xName, yName;
  double xScale = 1.0, yScale = 1.0;
};

/// Reads up to the first line that is not blank or a comment and checks it
/// is a loop header; `number` counts the lines read.
LoopHeader readHeader(std::istream& in, const std::string& path, int& number)
{
  std::string line;
  std::vector<std::string> header;
  while (std::getline(in, line))
  {
    ++number;
    if (!trim(line).empty() && trim(line)[0] != '#')
    {
      header = splitCsv(line);
      break;
    }
  }
  if (header.empty())
  {
    throw std::invalid_argument(path + ": the KES loop file is empty");
  }
  const std::string where0 = path + ":" + std::to_string(number) + ": ";
  if (header.size() != 3 || header[2] != "branch")
  {
    throw std::invalid_argument(where0 + "expected the header 'curvature [unit], moment [unit], branch' "
                                         "or 'angle [unit], force [unit], branch'");
  }
  const auto [xName, xUnit] = nameAndUnit(header[0]);
  const auto [yName, yUnit] = nameAndUnit(header[1]);
  LoopHeader h;
  h.xName = xName;
  h.yName = yName;
  std::map<std::string, double> xUnits, yUnits;
  if (xName == "curvature" && yName == "moment")
  {
    h.bending = true;
    xUnits = { { "1/cm", kes::curvature(1.0) }, { "1/m", 1.0 } };
    yUnits = { { "gf*cm/cm", kes::bendingMoment(1.0) }, { "N", 1.0 } };
  }
  else if (xName == "angle" && yName == "force")
  {
    h.bending = false;
    xUnits = { { "deg", kes::degree }, { "rad", 1.0 } };
    yUnits = { { "gf/cm", kes::forcePerLength(1.0) }, { "N/m", 1.0 } };
  }
  else
  {
    throw std::invalid_argument(where0 + "unknown quantities '" + xName + "' and '" + yName +
      "' (use curvature/moment or angle/force)");
  }
  if (!xUnits.count(xUnit) || !yUnits.count(yUnit))
  {
    throw std::invalid_argument(where0 + "unknown unit '" + (xUnits.count(xUnit) ? yUnit : xUnit) + "' for " +
      (xUnits.count(xUnit) ? yName : xName));
  }
  h.xScale = xUnits[xUnit];
  h.yScale = yUnits[yUnit];
  return h;
}

/// The loop's rows in SI: deformation x, response y, branch +1 (loading) or
/// -1 (unloading).
struct LoopRows
{
  std::vector<double> xs, ys, branches;
};

int parseBranch(const std::string& cell, const std::string& where)
{
  if (cell == "loading")
  {
    return 1;
  }
  if (cell == "unloading")
  {
    return -1;
  }
  throw std::invalid_argument(where + "branch must be 'loading' or 'unloading', got '" + cell + "'");
}

/// Reads the rows after the header, checking each sweep is monotone.
LoopRows readRows(std::istream& in, const std::string& path, int& number, const LoopHeader& h)
{
  LoopRows rows;
  std::string line;
  double lastX = 0.0;
  int lastBranch = 0;
  while (std::getline(in, line))
  {
    ++number;
    const std::string content = trim(line);
    if (content.empty() || content[0] == '#')
    {
      continue;
    }
    const std::string where = path + ":" + std::to_string(number) + ": ";
    const std::vector<std::string> cells = splitCsv(content);
    if (cells.size() != 3)
    {
      throw std::invalid_argument(where + "expected 3 columns, got " + std::to_string(cells.size()));
    }
    const double x = parseCell(cells[0], where, h.xName.c_str()) * h.xScale;
    const double y = parseCell(cells[1], where, h.yName.c_str()) * h.yScale;
    const int branch = parseBranch(cells[2], where);
    // Within a sweep, x must move in the branch's direction.
    if (branch == lastBranch && (x - lastX) * branch <= 0.0)
    {
      throw std::invalid_argument(where + "not monotone: a" + (branch > 0 ? " loading" : "n unloading") +
        " row must " + (branch > 0 ? "increase" : "decrease") + " the " + h.xName);
    }
    rows.xs.push_back(x);
    rows.ys.push_back(y);
    rows.branches.push_back(branch);
    lastX = x;
    lastBranch = branch;
  }
  const bool bothBranches = std::count(rows.branches.begin(), rows.branches.end(), 1.0) > 0 &&
    std::count(rows.branches.begin(), rows.branches.end(), -1.0) > 0;
  if (rows.xs.size() < 3 || !bothBranches)
  {
    throw std::invalid_argument(path + ": a loop needs at least 3 points with both loading and unloading rows");
  }
  return rows;
}

/// y = slope x + half s by least squares in (slope, half): the rigidity, the
/// loop width 2 half and the residuals go into fit.
void fitTwoLines(const LoopRows& rows, KesLoopFit& fit)
{
  const std::size_t n = rows.xs.size();
  Eigen::MatrixXd a(n, 2);
  Eigen::VectorXd b(n);
  for (std::size_t k = 0; k < n; ++k)
  {
    a(static_cast<Eigen::Index>(k), 0) = rows.xs[k];
    a(static_cast<Eigen::Index>(k), 1) = rows.branches[k];
    b(static_cast<Eigen::Index>(k)) = rows.ys[k];
  }
  const Eigen::Vector2d solution = a.colPivHouseholderQr().solve(b);
  const Eigen::VectorXd residual = a * solution - b;
  fit.rigidity = solution(0);
  fit.width = 2.0 * solution(1);
  fit.rmsError = std::sqrt(residual.squaredNorm() / static_cast<double>(n));
  fit.maxError = residual.cwiseAbs().maxCoeff();
  fit.points = static_cast<int>(n);
}

} // namespace

KesLoopFit fitKesLoop(const std::string& path)
{
  std::ifstream in(path);
  if (!in)
  {
    throw std::invalid_argument(path + ": cannot open the KES loop file");
  }
  return fitKesLoop(in, path);
}

KesLoopFit fitKesLoop(std::istream& in, const std::string& path)
{
  int number = 0; // lines read, for the messages
  const LoopHeader header = readHeader(in, path, number);
  KesLoopFit fit;
  fit.bending = header.bending;
  fitTwoLines(readRows(in, path, number, header), fit);
  // Finite cells can still overflow in SI or in the sums of squares (1e308).
  if (!std::isfinite(fit.rigidity) || !std::isfinite(fit.width) || !std::isfinite(fit.rmsError) ||
    !std::isfinite(fit.maxError))
  {
    throw std::invalid_argument(path + ": the loop's numbers are too large to fit (the fit is not finite)");
  }
  return fit;
}

KesLoopColumns kesLoopColumns(bool bending)
{
  if (bending)
  {
    return { "curvature [1/cm]", "moment [gf*cm/cm]", kes::curvature(1.0), kes::bendingMoment(1.0),
      kes::bendingRigidity(1.0) };
  }
  return { "angle [deg]", "force [gf/cm]", kes::degree, kes::forcePerLength(1.0), kes::shearRigidity(1.0) };
}

void writeKesLoop(std::ostream& out, const std::vector<KesLoopPoint>& loop, bool bending, const std::string& comment)
{
  if (!comment.empty())
  {
    std::istringstream lines(comment);
    std::string line;
    while (std::getline(lines, line))
    {
      out << "# " << line << "\n";
    }
  }
  const KesLoopColumns columns = kesLoopColumns(bending);
  out << columns.deformation << ", " << columns.response << ", branch\n";
  const std::streamsize precision = out.precision(10);
  for (const KesLoopPoint& p : loop)
  {
    // + 0.0 turns a -0 into 0.
    out << p.deformation / columns.deformationUnit + 0.0 << ", " << p.response / columns.responseUnit + 0.0 << ", "
        << (p.loading ? "loading" : "unloading") << "\n";
  }
  out.precision(precision);
}

void applyLoopFit(const KesLoopFit& fit, ModelParameters& model)
{
  if (fit.bending)
  {
    model.bendingRigidityWeft = model.bendingRigidityWarp = fit.rigidity;
    model.bendingHysteresisWeft = model.bendingHysteresisWarp = fit.width;
  }
  else
  {
    model.shearRigidity = fit.rigidity;
    model.shearHysteresis = fit.width;
  }
}

} // namespace cloth
