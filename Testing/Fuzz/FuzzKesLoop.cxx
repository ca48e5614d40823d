// Fuzz target of the measured KES loop reader and fit (KesLoopFit.h,
// fitKesLoop): mutated loops, the shipped bending loop, a shear loop as
// writeKesLoop writes it (what ParaView's KES Loop table saves) and a quoted
// loop in SI units.
#include "FuzzDriver.h"
#include "KesLoopFit.h"
#include "ReaderTarget.h"
#include "TextMutator.h"

#include <cmath>
#include <sstream>

namespace
{

/// A small shear loop, 0 -> 8 -> -8 -> 0 degrees, in writeKesLoop's format.
std::string shearLoopText()
{
  std::vector<cloth::KesLoopPoint> loop;
  const double degree = 3.14159265358979323846 / 180.0;
  for (int k = 0; k <= 8; ++k)
  {
    loop.push_back({ k * degree, 0.5 * k + 0.2, true });
  }
  for (int k = 7; k >= -8; --k)
  {
    loop.push_back({ k * degree, 0.5 * k - 0.2, false });
  }
  for (int k = -7; k <= 0; ++k)
  {
    loop.push_back({ k * degree, 0.5 * k + 0.2, true });
  }
  std::ostringstream text;
  cloth::writeKesLoop(text, loop, false, "shear loop\nfor the fuzz corpus");
  return text.str();
}

/// A bending loop in SI units with every cell quoted, as ParaView's CSV
/// writer saves the KES Loop table with its columns renamed.
const char* const QuotedSiLoop = "\"curvature [1/m]\",\"moment [N]\",\"branch\"\n"
                                 "\"0\",\"0.001\",\"loading\"\n"
                                 "\"100\",\"0.003\",\"loading\"\n"
                                 "\"250\",\"0.006\",\"loading\"\n"
                                 "\"100\",\"0.001\",\"unloading\"\n"
                                 "\"-250\",\"-0.006\",\"unloading\"\n"
                                 "\"0\",\"0.001\",\"loading\"\n";

/// What an accepted fit must be: finite numbers from at least 3 points.
void requireValidFit(const cloth::KesLoopFit& fit)
{
  using cloth::fuzz::require;
  require(fit.points >= 3, "accepted a loop of fewer than 3 points");
  require(std::isfinite(fit.rigidity) && std::isfinite(fit.width), "accepted a loop whose fit is not finite");
  require(std::isfinite(fit.rmsError) && fit.rmsError >= 0.0 && std::isfinite(fit.maxError) && fit.maxError >= 0.0,
    "accepted a loop whose residuals are not finite and >= 0");
}

} // namespace

int main(int argc, char** argv)
{
  using namespace cloth;
  std::vector<std::string> corpus = fuzz::readCorpus({ CLOTH_DATA_DIR "/materials/cotton-bending-loop.csv" });
  corpus.push_back(shearLoopText());
  corpus.push_back(QuotedSiLoop);
  const fuzz::FuzzTarget target = fuzz::readerTarget("FuzzKesLoop", std::move(corpus),
    [](std::istream& in) { requireValidFit(fitKesLoop(in, "fuzzed.csv")); });
  return fuzz::runFuzzer(argc, argv, target);
}
