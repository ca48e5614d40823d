// The fuzz target of a text reader: mutated texts of its corpus (TextMutator.h),
// each read from a stream by the reader, whose result the target checks.
#pragma once

#include "FuzzDriver.h"

#include <functional>
#include <istream>
#include <string>
#include <vector>

namespace cloth
{
namespace fuzz
{

/// `read` reads one input from the stream and throws FuzzFailure when the
/// result is not valid; its std::invalid_argument is the documented refusal.
FuzzTarget readerTarget(
  const char* name, std::vector<std::string> corpus, std::function<void(std::istream& in)> read);

} // namespace fuzz
} // namespace cloth
