// The shipped materials, parsed from their embedded text.
#include "MaterialPresets.h"

#include <sstream>
#include <stdexcept>

namespace cloth
{
namespace presettext
{
extern const char* const cotton;
extern const char* const wool;
extern const char* const woolPolyester;
} // namespace presettext

namespace
{
const char* presetText(MaterialPreset preset)
{
  switch (preset)
  {
    case MaterialPreset::Cotton:
      return presettext::cotton;
    case MaterialPreset::Wool:
      return presettext::wool;
    case MaterialPreset::WoolPolyester:
      return presettext::woolPolyester;
    case MaterialPreset::Custom:
      break;
  }
  return nullptr;
}
} // namespace

std::string materialPresetName(MaterialPreset preset)
{
  switch (preset)
  {
    case MaterialPreset::Custom:
      return "custom";
    case MaterialPreset::Cotton:
      return "cotton";
    case MaterialPreset::Wool:
      return "wool";
    case MaterialPreset::WoolPolyester:
      return "wool-polyester";
  }
  return "preset " + std::to_string(static_cast<int>(preset));
}

Material materialPreset(MaterialPreset preset)
{
  const char* text = presetText(preset);
  if (!text)
  {
    throw std::invalid_argument("Material: " + materialPresetName(preset) +
      " is not a shipped material (choose 1 Cotton, 2 Wool or 3 Wool/Polyester)");
  }
  std::istringstream in(text);
  return parseMaterial(in, "Material preset " + materialPresetName(preset));
}

} // namespace cloth
