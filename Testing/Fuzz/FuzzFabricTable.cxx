// Fuzz target of the fabric table reader (FabricTable.h, parseFabricTable):
// mutated Data/validation/*.csv tables.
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

} // namespace

int main(int argc, char** argv)
{
  using namespace cloth;
  const fuzz::FuzzTarget target = fuzz::readerTarget("FuzzFabricTable",
    fuzz::readCorpus(
      { CLOTH_DATA_DIR "/validation/petrak-2021.csv", CLOTH_DATA_DIR "/validation/buyukaslan-2018.csv" }),
    [](std::istream& in) { requireValidTable(parseFabricTable(in, "fuzzed.csv")); });
  return fuzz::runFuzzer(argc, argv, target);
}
