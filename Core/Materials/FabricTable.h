// Tables of measured fabrics for validation (Data/validation/*.csv): per fabric
// its KES quantities and its measured Cusick drape, as a published source
// prints them.
//
// File format: '#' lines are comments; one of them must be
// "# source: <authors, title, journal, year, table>", and one may be
// "# ignore: <column>, <column>, ..." naming the columns of the printed table
// the model does not use (kept so that the file is the table as printed).
// The first other line is the header, "name [unit]" per column; every
// following line is one fabric.
// Columns:
//   fabric                     the source's name for it (required)
//   W, B_warp, B_weft, 2HB_warp, 2HB_weft, G_warp, G_weft, 2HG, 2HG5
//                              as in a material file (Material.h), the unit in
//                              the header ("B_warp [gf*cm^2/cm]"); W, B_warp,
//                              B_weft and G (or G_warp and G_weft) required;
//                              FAST's units (B in uN*m, G in N/m) included
//   G                          one shear rigidity for both directions
//   DC [%] or DC [1]           the measured drape coefficient (required)
//   nodes                      the measured number of folds (optional)
//   specimen [cm|m], support [cm|m]
//                              the drapemeter's diameters (optional: 30 / 18 cm)
// The units are converted in code (KesUnits.h), never by hand in the file.
#pragma once

#include "Material.h"

#include <istream>
#include <string>
#include <vector>

namespace cloth
{

struct MeasuredFabric
{
  Material material;             // SI
  double drapeCoefficient = 0.0; // measured DC, as a fraction
  int nodes = -1;                // measured folds; -1 when not given
  double specimenDiameter = 0.0; // m
  double supportDiameter = 0.0;  // m
  int line = 0;                  // where in the file
};

struct FabricTable
{
  std::string path;   // the file it was read from
  std::string source;
  std::vector<MeasuredFabric> fabrics;
};

/// Reads a fabric table; throws std::invalid_argument naming the file and
/// line (and the column) for anything malformed, unknown or missing.
FabricTable readFabricTable(const std::string& path);

/// The same from a stream; `origin` names it in the messages and is the
/// table's path.
FabricTable parseFabricTable(std::istream& in, const std::string& origin);

} // namespace cloth
