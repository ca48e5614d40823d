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

/// The cells of a line, trimmed; a cell in double quotes (as ParaView's CSV
/// writer quotes its header and string columns) loses its quotes.
std::vector<std::string> splitCsv(const std::string& line)
{
  std::vector<std::string> cells;
  std::stringstream in(line);
  std::string cell;
  while (std::getline(in, cell, ','))
  {
    cell = trim(cell);
    if (cell.size() >= 2 && cell.front() == '"' && cell.back() == '"')
    {
      cell = cell.substr(1, cell.size() - 2);
    }
    cells.push_back(cell);
  }
  return cells;
}

/// "name [unit]" -> (name, unit).
std::pair<std::string, std::string> nameAndUnit(const std::string& cell)
{
  const std::size_t open = cell.find('['), close = cell.find(']');
  if (open == std::string::npos || close == std::string::npos || close < open)
  {
    return { trim(cell), "" };
  }
  return { trim(cell.substr(0, open)), trim(cell.substr(open + 1, close - open - 1)) };
}

double parseCell(const std::string& cell, const std::string& where, const char* what)
{
  double value = 0.0;
  if (!parseWholeNumber(cell, value) || !std::isfinite(value))
  {
    throw std::invalid_argument(where + what + " '" + cell + "' is not a finite number");
  }
  return value;
}

} // namespace

KesLoopFit fitKesLoop(const std::string& path)
{
  std::ifstream in(path);
  if (!in)
  {
    throw std::invalid_argument(path + ": cannot open the KES loop file");
  }
  std::string line;
  int number = 0;
  // Header.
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
  KesLoopFit fit;
  std::map<std::string, double> xUnits, yUnits;
  if (xName == "curvature" && yName == "moment")
  {
    fit.bending = true;
    xUnits = { { "1/cm", kes::curvature(1.0) }, { "1/m", 1.0 } };
    yUnits = { { "gf*cm/cm", kes::bendingMoment(1.0) }, { "N", 1.0 } };
  }
  else if (xName == "angle" && yName == "force")
  {
    fit.bending = false;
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
  const double xScale = xUnits[xUnit], yScale = yUnits[yUnit];

  std::vector<double> xs, ys, branches;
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
    const double x = parseCell(cells[0], where, xName.c_str()) * xScale;
    const double y = parseCell(cells[1], where, yName.c_str()) * yScale;
    int branch = 0;
    if (cells[2] == "loading")
    {
      branch = 1;
    }
    else if (cells[2] == "unloading")
    {
      branch = -1;
    }
    else
    {
      throw std::invalid_argument(where + "branch must be 'loading' or 'unloading', got '" + cells[2] + "'");
    }
    // Within a sweep, x must move in the branch's direction.
    if (branch == lastBranch && (x - lastX) * branch <= 0.0)
    {
      throw std::invalid_argument(where + "not monotone: a" + (branch > 0 ? " loading" : "n unloading") +
        " row must " + (branch > 0 ? "increase" : "decrease") + " the " + xName);
    }
    xs.push_back(x);
    ys.push_back(y);
    branches.push_back(branch);
    lastX = x;
    lastBranch = branch;
  }
  const bool bothBranches = std::count(branches.begin(), branches.end(), 1.0) > 0 &&
    std::count(branches.begin(), branches.end(), -1.0) > 0;
  if (xs.size() < 3 || !bothBranches)
  {
    throw std::invalid_argument(path + ": a loop needs at least 3 points with both loading and unloading rows");
  }

  // y = slope x + half s: least squares in (slope, half).
  Eigen::MatrixXd a(xs.size(), 2);
  Eigen::VectorXd b(xs.size());
  for (std::size_t k = 0; k < xs.size(); ++k)
  {
    a(static_cast<Eigen::Index>(k), 0) = xs[k];
    a(static_cast<Eigen::Index>(k), 1) = branches[k];
    b(static_cast<Eigen::Index>(k)) = ys[k];
  }
  const Eigen::Vector2d solution = a.colPivHouseholderQr().solve(b);
  const Eigen::VectorXd residual = a * solution - b;
  fit.rigidity = solution(0);
  fit.width = 2.0 * solution(1);
  fit.rmsError = std::sqrt(residual.squaredNorm() / static_cast<double>(xs.size()));
  fit.maxError = residual.cwiseAbs().maxCoeff();
  fit.points = static_cast<int>(xs.size());
  return fit;
}

KesLoopColumns kesLoopColumns(bool bending)
{
  if (bending)
  {
    return { "curvature [1/cm]", "moment [gf*cm/cm]", kes::curvature(1.0), kes::bendingMoment(1.0) };
  }
  return { "angle [deg]", "force [gf/cm]", kes::degree, kes::forcePerLength(1.0) };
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
