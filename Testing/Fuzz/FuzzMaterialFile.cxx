// Fuzz target of the KES material file reader (Material.h, parseMaterial):
// mutated Data/materials/*.kes files and a material in SI units.
#include "MaterialChecks.h"
#include "ReaderTarget.h"
#include "TextMutator.h"

namespace
{
/// A material in the SI and FAST units and with C0, which the shipped files
/// (all in KES units) do not use, so that the mutations reach them too.
const char* const SiMaterial = "# SI and FAST units, for the fuzz corpus\n"
                               "name = SI\n"
                               "source = a synthetic material\n"
                               "W = 150 g/m^2\n"
                               "B_warp = 5 uN*m\n"
                               "B_weft = 4e-6 N*m\n"
                               "2HB_warp = 0.001 N\n"
                               "G_warp = 30 N/m\n"
                               "G_weft = 0.5 N/m/rad\n"
                               "2HG = 0.1 N/m\n"
                               "2HG5 = 0.2 N/m\n"
                               "C0 = 500 J\n";
} // namespace

int main(int argc, char** argv)
{
  using namespace cloth;
  std::vector<std::string> corpus = fuzz::readCorpus({ CLOTH_DATA_DIR "/materials/cotton.kes",
    CLOTH_DATA_DIR "/materials/wool.kes", CLOTH_DATA_DIR "/materials/wool-polyester.kes" });
  corpus.push_back(SiMaterial);
  const fuzz::FuzzTarget target = fuzz::readerTarget("FuzzMaterialFile", std::move(corpus),
    [](std::istream& in) { fuzz::requireValidMaterial(parseMaterial(in, "fuzzed.kes")); });
  return fuzz::runFuzzer(argc, argv, target);
}
