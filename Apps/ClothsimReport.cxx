// clothsim's JSON figures and the KES loop it writes.
#include "ClothsimReport.h"

#include "ClothsimSeries.h"

#include "Parameterization.h"
#include "SimulationParameters.h"
#include "vtkClothFieldNames.h"
#include "vtkClothSimulation.h"
#include "vtkClothSimulationParameters.h"

#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTable.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <vector>

namespace clothsim
{

namespace fields = cloth::fields;

namespace
{
/// The integrator the source runs, as the panel names it.
const char* integratorOf(vtkClothSimulation* source)
{
  return cloth::integratorName(static_cast<cloth::Integrator>(source->GetIntegrator()));
}
} // namespace

Json number(double value)
{
  if (!std::isfinite(value))
  {
    return nullptr;
  }
  // Ten significant digits: what the figures are worth, and a line that
  // scripts and people can read.
  char text[32];
  std::snprintf(text, sizeof text, "%.10g", value);
  return std::strtod(text, nullptr);
}

Json count(double value)
{
  return std::isfinite(value) ? Json(static_cast<long long>(value)) : Json(nullptr);
}

std::string jsonLine(const Json& value)
{
  // json::dump(-1) leaves no space after ':' and ','; this line keeps one, as
  // people and the tests read it.
  const bool object = value.is_object();
  if (!object && !value.is_array())
  {
    return value.dump(-1, ' ', false, Json::error_handler_t::replace);
  }
  std::string line;
  for (auto item = value.begin(); item != value.end(); ++item)
  {
    line += line.empty() ? "" : ", ";
    line += object ? Json(item.key()).dump(-1, ' ', false, Json::error_handler_t::replace) + ": " : "";
    line += jsonLine(item.value());
  }
  return object ? "{" + line + "}" : "[" + line + "]";
}

double fieldValue(vtkPolyData* data, const char* name)
{
  vtkDataArray* a = data ? data->GetFieldData()->GetArray(name) : nullptr;
  return a ? a->GetTuple1(0) : std::numeric_limits<double>::quiet_NaN();
}

Json fabricFigures(const cloth::ModelParameters& model, const std::string& material)
{
  const cloth::Parameterization loops = cloth::parameterizationOf(model);
  Json figures;
  figures["material"] = material;
  figures["W_kg_per_m2"] = number(model.arealDensity);
  figures["B_gf_cm2_per_cm"] = Json::array({ number(loops.bendingK[0]), number(loops.bendingK[1]) });
  // 2H = -2 d with d <= 0 (validated), written so that 0 is not -0.
  figures["2HB_gf_cm_per_cm"] =
    Json::array({ number(2.0 * std::abs(loops.bendingD[0])), number(2.0 * std::abs(loops.bendingD[1])) });
  figures["G_gf_per_cm_deg"] = number(loops.shearK);
  figures["2HG_gf_per_cm"] = number(2.0 * std::abs(loops.shearD));
  figures["C0_J"] = number(model.c0);
  return figures;
}

Json fitFigures(const std::string& path, const cloth::KesLoopFit& fit)
{
  const cloth::KesLoopColumns kes = cloth::kesLoopColumns(fit.bending);
  const double rigidityKes = fit.rigidity / kes.rigidityUnit;
  const double widthKes = fit.width / kes.responseUnit;
  Json figures;
  figures["loop"] = path;
  figures["kind"] = fit.bending ? "bending" : "shear";
  figures["points"] = fit.points;
  figures[fit.bending ? "B_N_m" : "G_N_per_m_rad"] = number(fit.rigidity);
  figures[fit.bending ? "B_gf_cm2_per_cm" : "G_gf_per_cm_deg"] = number(rigidityKes);
  figures[fit.bending ? "2HB_N" : "2HG_N_per_m"] = number(fit.width);
  figures[fit.bending ? "2HB_gf_cm_per_cm" : "2HG_gf_per_cm"] = number(widthKes);
  figures["rms_error"] = number(fit.rmsError);
  figures["max_error"] = number(fit.maxError);
  return figures;
}

Json cantileverFigures(
  const cloth::CantileverParameters& test, const cloth::CantileverResult& r, int threads, double wall)
{
  Json figures;
  figures["scene"] = "cantilever";
  figures["overhang_m"] = number(test.overhang);
  figures["segments"] = test.segments;
  figures["threads"] = threads;
  figures["steps"] = r.steps;
  figures["simulated_s"] = number(r.simulatedTime);
  figures["wall_s"] = number(wall);
  figures["tip_angle_deg"] = number(r.tipAngle * 180.0 / cloth::Pi);
  figures["bending_length_m"] = number(r.bendingLength);
  figures["expected_bending_length_m"] = number(r.expectedBendingLength);
  figures["converged"] = r.converged;
  return figures;
}

Json settledCusickFigures(vtkClothSimulation* source, const cloth::CusickResult& r, int threads, double wall)
{
  Json figures;
  figures["scene"] = "cusick";
  figures["resolution"] = source->GetResolution()[0];
  figures["specimen_diameter_m"] = number(source->GetCusickSpecimenDiameter());
  figures["support_diameter_m"] = number(source->GetCusickSupportDiameter());
  figures["threads"] = threads;
  figures["integrator"] = integratorOf(source);
  figures["steps"] = r.steps;
  figures["settled"] = r.settled;
  figures["settled_s"] = number(r.settledTime);
  figures["wall_s"] = number(wall);
  figures["drape_coefficient"] = number(r.reading.coefficient);
  figures["drape_nodes"] = r.reading.nodes;
  figures["projected_area_m2"] = number(r.reading.projectedArea);
  figures["rms_speed_m_per_s"] = number(r.rmsSpeed);
  figures["dc_change_last_interval"] = number(r.lastChange);
  figures["fabric"] = fabricFigures(cloth::modelParameters(source), cloth::materialSource(source));
  return figures;
}

Json validationFigures(const std::vector<std::string>& paths, const cloth::ValidationRun& run,
  const cloth::ValidationSummary& summary, vtkClothSimulation* source, int threads, double wall)
{
  Json fabrics = Json::array();
  int settled = 0;
  for (const cloth::FabricValidation& v : summary.fabrics)
  {
    Json f;
    f["table"] = v.table;
    f["fabric"] = v.fabric;
    f["measured_dc"] = number(v.measured);
    f["simulated_dc"] = number(v.simulated);
    f["check_dc"] = number(v.checked);
    const bool band = run.inputBand > 0.0;
    f["softer_stiffer_dc"] = band ? Json::array({ number(v.softer), number(v.stiffer) }) : Json(nullptr);
    f["band_dc"] = band ? Json::array({ number(v.bandLow()), number(v.bandHigh()) }) : Json(nullptr);
    f["inside_band"] = band ? Json(v.insideBand()) : Json(nullptr);
    f["measured_nodes"] = v.measuredNodes >= 0 ? Json(v.measuredNodes) : Json(nullptr);
    f["nodes"] = v.nodes;
    f["settled"] = v.settled;
    f["settled_s"] = number(v.settledTime);
    fabrics.push_back(f);
    settled += v.settled ? 1 : 0;
  }
  Json figures;
  figures["validate"] = paths;
  figures["resolution"] = run.resolution;
  figures["check_resolution"] = run.checkResolution > 0 ? Json(run.checkResolution) : Json(nullptr);
  figures["integrator"] = integratorOf(source);
  figures["threads"] = threads;
  figures["fabric_count"] = summary.fabrics.size();
  figures["settled_count"] = settled;
  figures["mean_absolute_error"] = number(summary.all.meanAbsoluteError);
  figures["rank_correlation"] = number(summary.all.rankCorrelation);
  figures["input_band"] = run.inputBand > 0.0 ? Json(run.inputBand) : Json(nullptr);
  figures["inside_band_count"] = run.inputBand > 0.0 ? Json(summary.all.insideBand) : Json(nullptr);
  Json tables = Json::array();
  for (const cloth::ValidationFigures& t : summary.tables)
  {
    Json table;
    table["table"] = t.table;
    table["fabric_count"] = t.fabricCount;
    table["mean_absolute_error"] = number(t.meanAbsoluteError);
    table["rank_correlation"] = number(t.rankCorrelation);
    table["inside_band_count"] = run.inputBand > 0.0 ? Json(t.insideBand) : Json(nullptr);
    tables.push_back(table);
  }
  figures["tables"] = tables;
  figures["wall_s"] = number(wall);
  figures["fabrics"] = fabrics;
  return figures;
}

namespace
{

/// The loop of the output's second port, in SI units.
std::vector<cloth::KesLoopPoint> loopOf(vtkTable* table, bool bending)
{
  const cloth::KesLoopColumns columns = cloth::kesLoopColumns(bending);
  std::vector<cloth::KesLoopPoint> loop;
  vtkDataArray* x = vtkDataArray::SafeDownCast(table->GetColumn(0));
  vtkDataArray* y = vtkDataArray::SafeDownCast(table->GetColumn(1));
  vtkStringArray* branch = vtkStringArray::SafeDownCast(table->GetColumn(2));
  for (vtkIdType k = 0; k < table->GetNumberOfRows(); ++k)
  {
    loop.push_back({ x->GetTuple1(k) * columns.deformationUnit, y->GetTuple1(k) * columns.responseUnit,
      branch->GetValue(k) == "loading" });
  }
  return loop;
}

/// Writes a KES scene's loop as <output>-loop.csv beside the .pvd; its path,
/// or empty (with a message) when it cannot be written.
std::string writeLoop(const Options& options, vtkTable* table, bool bending)
{
  const std::string path = besideOutput(options, "-loop.csv");
  std::ofstream out(path);
  cloth::writeKesLoop(out, loopOf(table, bending), bending, "virtual KES " + options.scene.substr(4) + " test (clothsim)");
  if (!out)
  {
    std::cerr << "clothsim: cannot write " << path << "\n";
    return "";
  }
  return path;
}

/// Writes the scene's own obstacles (the source's third port) as
/// <output>-obstacles.vtp beside the .pvd, once: the scenes' obstacles do not
/// move. Its path, or empty (with a message) when it cannot be written.
std::string writeObstacles(const Options& options, vtkPolyData* obstacles)
{
  const std::string path = besideOutput(options, "-obstacles.vtp");
  return writePolyData(obstacles, path) ? path : std::string();
}

/// The KES reading of the last output, in KES units.
void addKesReading(vtkPolyData* last, bool bending, Json& figures)
{
  if (bending)
  {
    figures["B_gf_cm2_per_cm"] = number(fieldValue(last, fields::B));
    figures["2HB_gf_cm_per_cm"] = number(fieldValue(last, fields::BendingHysteresisWidth));
  }
  else
  {
    figures["G_gf_per_cm_deg"] = number(fieldValue(last, fields::G));
    figures["2HG_gf_per_cm"] = number(fieldValue(last, fields::ShearHysteresisWidth));
    figures["2HG5_gf_per_cm"] = number(fieldValue(last, fields::ShearHysteresisWidth5));
  }
}

/// The figures every time series reports.
void addRunFigures(const Options& options, vtkClothSimulation* source, const SeriesRun& run, Json& figures)
{
  vtkPolyData* last = source->GetOutput();
  const double particles = static_cast<double>(last->GetNumberOfPoints());
  const double steps = fieldValue(last, fields::StepCount);
  const double simulated = fieldValue(last, fields::SimulationTime);
  figures["scene"] = options.scene;
  figures["resolution"] = { source->GetResolution()[0], source->GetResolution()[1] };
  figures["particles"] = static_cast<long long>(particles);
  figures["threads"] = run.threads;
  figures["integrator"] = integratorOf(source);
  figures["steps"] = static_cast<long long>(steps);
  figures["solver_iterations"] = count(fieldValue(last, fields::SolverIterationsTotal));
  figures["newton_iterations"] = count(fieldValue(last, fields::NewtonIterationsTotal));
  figures["rejected_steps"] = count(fieldValue(last, fields::RejectedSteps));
  figures["frames"] = run.frames;
  figures["simulated_s"] = number(simulated);
  figures["wall_s"] = number(run.wall);
  figures["particle_steps_per_s"] = number(particles * steps / run.wall);
  figures["wall_s_per_simulated_s"] = number(run.wall / simulated);
  // The properties the run was built from give the same model again.
  figures["fabric"] = fabricFigures(cloth::modelParameters(source), cloth::materialSource(source));
}

/// The state's and the scene's readings.
void addStateFigures(vtkPolyData* last, const SeriesRun& run, Json& figures)
{
  double bounds[6];
  last->GetBounds(bounds);
  figures["max_strain"] = number(fieldValue(last, fields::MaxStrain));
  figures["flatness_deviation_m"] = number(fieldValue(last, fields::FlatnessDeviation));
  figures["peak_strain"] = number(run.peakStrain);
  figures["min_z"] = number(bounds[4]);
  figures["kinetic_energy_J"] = number(fieldValue(last, fields::KineticEnergy));
  figures["contact_count"] = count(fieldValue(last, fields::ContactCount));
  figures["min_obstacle_distance_m"] = number(fieldValue(last, fields::MinObstacleDistance));
  figures["drape_coefficient"] = number(fieldValue(last, fields::DrapeCoefficient));
  figures["drape_nodes"] = number(fieldValue(last, fields::DrapeNodes));
}

} // namespace

bool seriesFigures(const Options& options, vtkClothSimulation* source, const SeriesRun& run, Json& figures)
{
  vtkPolyData* last = source->GetOutput();
  addRunFigures(options, source, run, figures);
  addStateFigures(last, run, figures);
  if (options.scene.rfind("kes-", 0) == 0)
  {
    const bool bending = options.scene != "kes-shear";
    vtkTable* table = vtkTable::SafeDownCast(source->GetOutputDataObject(1));
    if (options.write && table && table->GetNumberOfColumns() == 3)
    {
      const std::string path = writeLoop(options, table, bending);
      if (path.empty())
      {
        return false;
      }
      figures["loop"] = path;
    }
    addKesReading(last, bending, figures);
  }
  vtkPolyData* obstacles = vtkPolyData::SafeDownCast(source->GetOutputDataObject(2));
  if (options.write && obstacles && obstacles->GetNumberOfPoints() > 0)
  {
    const std::string path = writeObstacles(options, obstacles);
    if (path.empty())
    {
      return false;
    }
    figures["obstacles"] = path;
  }
  figures["output"] = options.write ? Json(options.output) : Json(nullptr);
  const char* checkpoint = source->GetCheckpointFile();
  figures["checkpoint"] = checkpoint && source->GetCheckpointInterval() > 0.0 ? Json(checkpoint) : Json(nullptr);
  figures["checkpoints_written"] = static_cast<long long>(source->GetCheckpointsWritten());
  figures["resumed_from"] = source->GetResumeFrom() ? Json(source->GetResumeFrom()) : Json(nullptr);
  return true;
}

void printCusickLine(double coefficient, double nodes, double projectedArea, double time, const char* state)
{
  std::cout << "Cusick drape coefficient DC = " << coefficient << ", " << nodes << " nodes, projected area "
            << projectedArea * 1e4 << " cm^2" << (*state ? ", " : "") << state << " at t = " << time << " s\n";
}

} // namespace clothsim
