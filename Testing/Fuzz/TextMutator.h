// Byte and line mutations of text files, for the reader fuzz targets: a real
// file (the corpus: Data/materials, Data/validation) with a few edits of the
// kinds that break readers: flipped bits, inserted and deleted bytes, repeated,
// dropped and swapped lines, numbers replaced by extreme ones (1e308, nan, -0,
// denormals, integers past 64 bits), very long lines, lines of other files.
#pragma once

#include <random>
#include <string>
#include <vector>

namespace cloth
{
namespace fuzz
{

/// The files' texts; throws std::runtime_error for a file that cannot be read.
std::vector<std::string> readCorpus(const std::vector<std::string>& paths);

/// One of the corpus texts with 1 to 8 random edits (now and then none, so the
/// unmutated files are fed too).
std::string mutateText(const std::vector<std::string>& corpus, std::mt19937_64& rng);

} // namespace fuzz
} // namespace cloth
