// Fuzz target of the KES material file reader (Material.h, parseMaterial):
// mutated Data/materials/*.kes files.
#include "FuzzDriver.h"
#include "MaterialChecks.h"
#include "TextMutator.h"

#include <sstream>

int main(int argc, char** argv)
{
  using namespace cloth;
  const std::vector<std::string> corpus = fuzz::readCorpus(
    { CLOTH_DATA_DIR "/materials/cotton.kes", CLOTH_DATA_DIR "/materials/wool.kes",
      CLOTH_DATA_DIR "/materials/wool-polyester.kes" });
  const fuzz::FuzzTarget target{ "FuzzMaterialFile",
    [&](std::mt19937_64& rng) { return fuzz::mutateText(corpus, rng); },
    [](const std::string& input) {
      return fuzz::acceptedOrRejected([&] {
        std::istringstream in(input);
        fuzz::requireValidMaterial(parseMaterial(in, "fuzzed.kes"));
      });
    } };
  return fuzz::runFuzzer(argc, argv, target);
}
