// Fuzz target of the KES material file reader (Material.h, parseMaterial):
// mutated Data/materials/*.kes files.
#include "MaterialChecks.h"
#include "ReaderTarget.h"
#include "TextMutator.h"

int main(int argc, char** argv)
{
  using namespace cloth;
  const fuzz::FuzzTarget target = fuzz::readerTarget("FuzzMaterialFile",
    fuzz::readCorpus({ CLOTH_DATA_DIR "/materials/cotton.kes", CLOTH_DATA_DIR "/materials/wool.kes",
      CLOTH_DATA_DIR "/materials/wool-polyester.kes" }),
    [](std::istream& in) { fuzz::requireValidMaterial(parseMaterial(in, "fuzzed.kes")); });
  return fuzz::runFuzzer(argc, argv, target);
}
