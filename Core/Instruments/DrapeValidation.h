// Drape validation: the Cusick test of every fabric of one or more measured
// tables (FabricTable.h), read once settled (runCusickTest), against the
// measured drape coefficient: the mean absolute error and the rank
// correlation over all the fabrics and per table, and each fabric's DC at a
// second resolution for its convergence.
#pragma once

#include "CusickInstrument.h"
#include "FabricTable.h"
#include "Parameterization.h"
#include "SimulationParameters.h"

#include <algorithm>
#include <functional>
#include <string>
#include <vector>

namespace cloth
{

struct ValidationRun
{
  int resolution = 41;      // particles across the specimen
  int checkResolution = 0;  // a second resolution for each fabric (0: none)
  StepControl control;      // the integrator and its step
  CusickSettling settling;  // when a drape is read
  ModelParameters model;    // what the table does not give (C0, contact, air, ...)
  FabricScales scales;      // M and F, applied to each table's fabric as to any fabric in use
  // The input band: each fabric again with its bending and shear rigidity
  // (B and 2HB, G and 2HG) times 1 - inputBand and 1 + inputBand, at the
  // run's resolution, for the DC band its input uncertainty spans (0: none;
  // in [0, 1)). A fabric is reproduced when its measured DC lies in its band.
  // The band is the range of the three DCs: the drape is not monotonic in B
  // and G where the number of folds changes.
  double inputBand = 0.0;
};

struct FabricValidation
{
  std::string table; // the file it came from (FabricTable::path)
  std::string fabric;
  double measured = 0.0;  // DC
  double simulated = 0.0; // DC, settled
  double checked = 0.0;   // DC at the check resolution (NaN: none)
  double softer = 0.0;    // DC with B and G times 1 - inputBand (NaN: no band)
  double stiffer = 0.0;   // DC with B and G times 1 + inputBand (NaN: no band)
  /// The band: the lowest and highest of the simulated, softer and stiffer DC.
  double bandLow() const { return std::min({ simulated, softer, stiffer }); }
  double bandHigh() const { return std::max({ simulated, softer, stiffer }); }
  /// The measured DC lies in the band (false without one: NaN compares false).
  bool insideBand() const { return measured >= bandLow() && measured <= bandHigh(); }
  int measuredNodes = -1;
  int nodes = 0;
  bool settled = false;
  double settledTime = 0.0; // s
};

/// The error figures of a set of fabrics.
struct ValidationFigures
{
  std::string table;              // the file (empty: all the tables together)
  int fabricCount = 0;
  double meanAbsoluteError = 0.0; // |simulated - measured| over the fabrics
  double rankCorrelation = 0.0;   // Spearman's, simulated against measured
  int insideBand = 0;             // fabrics whose measured DC lies in their input band
};

struct ValidationSummary
{
  std::vector<FabricValidation> fabrics; // table by table, in their order
  ValidationFigures all;                 // over every fabric
  std::vector<ValidationFigures> tables; // each table's own
};

/// Spearman's rank correlation of a and b (the Pearson correlation of their
/// ranks, ties given their mean rank); NaN for fewer than two values or a
/// constant one.
double rankCorrelation(const std::vector<double>& a, const std::vector<double>& b);

/// The mean absolute error and rank correlation of the fabrics, labelled with
/// `table` (empty: all the tables together).
ValidationFigures validationFigures(const std::vector<FabricValidation>& fabrics, const std::string& table = "");

/// Runs every fabric of the tables; `progress` (may be empty) hears of each
/// one done. Throws std::invalid_argument for bad parameters, SimulationError
/// when a drape diverges (naming the fabric).
ValidationSummary validateDrape(const std::vector<FabricTable>& tables, const ValidationRun& run,
  const std::function<void(const FabricValidation&)>& progress = {});

} // namespace cloth
