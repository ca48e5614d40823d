// Fuzz target of the fabric table reader (FabricTable.h, parseFabricTable):
// mutated Data/validation/*.csv tables and a table of every column.
#include "FabricTable.h"
#include "FuzzDriver.h"
#include "MaterialChecks.h"
#include "ReaderTarget.h"
#include "TextMutator.h"

#include <cmath>

namespace
{

/// What an accepted table must be: its source, at least one fabric, and each
/// fabric a valid material with a finite measured drape.
void requireValidTable(const cloth::FabricTable& table)
{
  using cloth::fuzz::require;
  require(!table.source.empty(), "accepted a table without its source");
  require(!table.fabrics.empty(), "accepted a table without fabrics");
  for (const cloth::MeasuredFabric& f : table.fabrics)
  {
    cloth::fuzz::requireValidMaterial(f.material);
    require(std::isfinite(f.drapeCoefficient) && f.drapeCoefficient >= 0.0,
      "accepted a DC that is not finite and >= 0");
    require(f.nodes >= -1, "accepted a negative number of nodes");
    require(std::isfinite(f.specimenDiameter) && f.specimenDiameter >= 0.0 && std::isfinite(f.supportDiameter) &&
        f.supportDiameter >= 0.0,
      "accepted a drapemeter diameter that is not finite and >= 0");
    require(f.line > 0, "a fabric without its line");
  }
}

/// A table with the columns the shipped ones lack (KES units, hysteresis,
/// G per direction, DC in %, nodes, diameters in m, an ignored column, a
/// quoted cell), so that the mutations reach their code too.
const char* const EveryColumnTable =
  "# source: a synthetic table for the fuzz corpus\n"
  "# ignore: note\n"
  "fabric,W [mg/cm^2],B_warp [gf*cm^2/cm],B_weft [gf*cm^2/cm],2HB_warp [gf*cm/cm],2HB_weft [gf*cm/cm],"
  "G_warp [gf/cm/deg],G_weft [gf/cm/deg],2HG [gf/cm],2HG5 [gf/cm],DC [%],nodes,specimen [m],support [m],note\n"
  "\"A\",12,0.2,0.1,0.2,0.1,1.5,1.2,2.0,4.0,55,7,0.3,0.18,plain\n"
  "B,20,0.05,0.04,0.03,0.02,0.5,0.6,1.0,2.0,30.5,9,0.36,0.18,twill\n";

} // namespace

int main(int argc, char** argv)
{
  using namespace cloth;
  std::vector<std::string> corpus = fuzz::readCorpus(
    { CLOTH_DATA_DIR "/validation/petrak-2021.csv", CLOTH_DATA_DIR "/validation/buyukaslan-2018.csv" });
  corpus.push_back(EveryColumnTable);
  const fuzz::FuzzTarget target = fuzz::readerTarget("FuzzFabricTable", std::move(corpus),
    [](std::istream& in) { requireValidTable(parseFabricTable(in, "fuzzed.csv")); });
  return fuzz::runFuzzer(argc, argv, target);
}
