// A text reader as a fuzz target.
#include "ReaderTarget.h"

#include "TextMutator.h"

#include <memory>
#include <sstream>

namespace cloth
{
namespace fuzz
{

FuzzTarget readerTarget(
  const char* name, std::vector<std::string> corpus, std::function<void(std::istream& in)> read)
{
  // Shared by the two functions, which outlive this call.
  const auto texts = std::make_shared<const std::vector<std::string>>(std::move(corpus));
  return { name, [texts](std::mt19937_64& rng) { return mutateText(*texts, rng); },
    [read](const std::string& input) {
      return acceptedOrRejected([&] {
        std::istringstream in(input);
        read(in);
      });
    } };
}

} // namespace fuzz
} // namespace cloth
