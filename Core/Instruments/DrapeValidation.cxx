// Each fabric's settled Cusick drape against its measured DC.
#include "DrapeValidation.h"

#include "Simulation.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace cloth
{

namespace
{
/// Ranks from 1, ties sharing their mean rank.
std::vector<double> ranks(const std::vector<double>& v)
{
  std::vector<std::size_t> order(v.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
  std::vector<double> rank(v.size());
  for (std::size_t first = 0; first < order.size();)
  {
    std::size_t last = first;
    while (last + 1 < order.size() && v[order[last + 1]] == v[order[first]])
    {
      ++last;
    }
    for (std::size_t k = first; k <= last; ++k)
    {
      rank[order[k]] = 0.5 * static_cast<double>(first + last) + 1.0;
    }
    first = last + 1;
  }
  return rank;
}

/// The settled Cusick DC of one fabric at a resolution, its bending and
/// shear rigidity further times `rigidityFactor` (the input band).
CusickResult settledDrape(
  const MeasuredFabric& fabric, const ValidationRun& run, int resolution, double rigidityFactor = 1.0)
{
  SceneParameters scene;
  scene.kind = SceneKind::Cusick;
  scene.nx = scene.ny = resolution;
  scene.cusickSpecimenDiameter = fabric.specimenDiameter;
  scene.cusickSupportDiameter = fabric.supportDiameter;
  ModelParameters model = run.model;
  applyMaterial(fabric.material, model);
  FabricScales scales = run.scales;
  scales.M *= rigidityFactor;
  scales.F *= rigidityFactor;
  applyScales(scales, model);
  try
  {
    return runCusickTest(scene, model, run.control, run.settling);
  }
  catch (const SimulationError& e)
  {
    throw SimulationError(fabric.material.name + ": " + e.what());
  }
}
/// One fabric's settled drape at the run's resolution (and its check resolution).
FabricValidation validateFabric(const MeasuredFabric& fabric, const std::string& table, const ValidationRun& run)
{
  const CusickResult reading = settledDrape(fabric, run, run.resolution);
  FabricValidation v;
  v.table = table;
  v.fabric = fabric.material.name;
  v.measured = fabric.drapeCoefficient;
  v.simulated = reading.reading.coefficient;
  v.checked = run.checkResolution > 0 ? settledDrape(fabric, run, run.checkResolution).reading.coefficient
                                      : std::numeric_limits<double>::quiet_NaN();
  const double none = std::numeric_limits<double>::quiet_NaN();
  const double band = run.inputBand;
  v.softer = band > 0.0 ? settledDrape(fabric, run, run.resolution, 1.0 - band).reading.coefficient : none;
  v.stiffer = band > 0.0 ? settledDrape(fabric, run, run.resolution, 1.0 + band).reading.coefficient : none;
  v.measuredNodes = fabric.nodes;
  v.nodes = reading.reading.nodes;
  v.settled = reading.settled;
  v.settledTime = reading.settledTime;
  return v;
}
} // namespace

double rankCorrelation(const std::vector<double>& a, const std::vector<double>& b)
{
  if (a.size() != b.size() || a.size() < 2)
  {
    return std::numeric_limits<double>::quiet_NaN();
  }
  const std::vector<double> ra = ranks(a), rb = ranks(b);
  const double mean = 0.5 * static_cast<double>(a.size() + 1);
  double sab = 0.0, saa = 0.0, sbb = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k)
  {
    sab += (ra[k] - mean) * (rb[k] - mean);
    saa += (ra[k] - mean) * (ra[k] - mean);
    sbb += (rb[k] - mean) * (rb[k] - mean);
  }
  return (saa > 0.0 && sbb > 0.0) ? sab / std::sqrt(saa * sbb) : std::numeric_limits<double>::quiet_NaN();
}

ValidationFigures validationFigures(const std::vector<FabricValidation>& fabrics, const std::string& table)
{
  ValidationFigures figures;
  figures.table = table;
  std::vector<double> measured, simulated;
  double errorSum = 0.0;
  for (const FabricValidation& v : fabrics)
  {
    measured.push_back(v.measured);
    simulated.push_back(v.simulated);
    errorSum += std::abs(v.simulated - v.measured);
    figures.insideBand += v.insideBand() ? 1 : 0;
  }
  figures.fabricCount = static_cast<int>(measured.size());
  figures.meanAbsoluteError = measured.empty() ? std::numeric_limits<double>::quiet_NaN()
                                               : errorSum / static_cast<double>(measured.size());
  figures.rankCorrelation = rankCorrelation(simulated, measured);
  return figures;
}

ValidationSummary validateDrape(const std::vector<FabricTable>& tables, const ValidationRun& run,
  const std::function<void(const FabricValidation&)>& progress)
{
  if (!(run.inputBand >= 0.0 && run.inputBand < 1.0))
  {
    throw std::invalid_argument("the input band must be a fraction in [0, 1) of B and G");
  }
  ValidationSummary summary;
  for (const FabricTable& table : tables)
  {
    std::vector<FabricValidation> rows;
    for (const MeasuredFabric& fabric : table.fabrics)
    {
      rows.push_back(validateFabric(fabric, table.path, run));
      if (progress)
      {
        progress(rows.back());
      }
    }
    summary.tables.push_back(validationFigures(rows, table.path));
    summary.fabrics.insert(summary.fabrics.end(), rows.begin(), rows.end());
  }
  summary.all = validationFigures(summary.fabrics);
  return summary;
}

} // namespace cloth
