// Fabric tables: one material per row, read through the material file's own
// keys and units (Material.h), and the measured drape.
#include "FabricTable.h"

#include "TextParsing.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

namespace cloth
{

namespace
{

/// The columns that are not material-file keys, and the units they accept
/// (factor to SI: DC as a fraction, diameters in m).
const std::map<std::string, std::map<std::string, double>>& drapeColumns()
{
  static const std::map<std::string, std::map<std::string, double>> columns = {
    { "DC", { { "%", 0.01 }, { "1", 1.0 } } },
    { "nodes", { { "", 1.0 } } },
    { "specimen", { { "cm", 0.01 }, { "m", 1.0 } } },
    { "support", { { "cm", 0.01 }, { "m", 1.0 } } },
  };
  return columns;
}

struct Column
{
  std::string name, unit;
  bool ignored = false;
};

/// The header's columns; throws for an unknown column or unit, a repeated
/// column, or a missing required one.
std::vector<Column> readHeader(const std::string& line, const std::string& where, const std::vector<std::string>& ignored)
{
  std::vector<Column> columns;
  std::map<std::string, int> seen;
  for (const std::string& cell : splitCsv(line))
  {
    const auto [name, unit] = nameAndUnit(cell);
    if (std::find(ignored.begin(), ignored.end(), name) != ignored.end())
    {
      columns.push_back({ name, unit, true });
      continue;
    }
    const auto drape = drapeColumns().find(name);
    if (drape != drapeColumns().end() && !drape->second.count(unit))
    {
      throw std::invalid_argument(where + "unit '" + unit + "' is not a unit of " + name);
    }
    if (seen[name]++)
    {
      throw std::invalid_argument(where + "column '" + name + "' is given twice");
    }
    columns.push_back({ name, unit });
  }
  for (const char* required : { "fabric", "DC" })
  {
    if (!seen.count(required))
    {
      throw std::invalid_argument(where + "missing column '" + required + "'");
    }
  }
  return columns;
}

/// A measured number of a drape column in SI.
double drapeValue(const Column& c, const std::string& cell, const std::string& where)
{
  double value = 0.0;
  if (!parseWholeNumber(cell, value) || !std::isfinite(value) || value < 0.0)
  {
    throw std::invalid_argument(where + c.name + " must be a finite number >= 0, got '" + cell + "'");
  }
  return value * drapeColumns().at(c.name).at(c.unit);
}

/// One row: its material through parseMaterial (the material file's keys and
/// units), its drape columns directly.
MeasuredFabric readRow(const std::vector<Column>& columns, const std::vector<std::string>& cells,
  const std::string& source, const std::string& where)
{
  if (cells.size() != columns.size())
  {
    throw std::invalid_argument(where + "expected " + std::to_string(columns.size()) + " cells, got " +
      std::to_string(cells.size()));
  }
  MeasuredFabric fabric;
  fabric.specimenDiameter = parameterDefault(ParameterId::CusickSpecimenDiameter);
  fabric.supportDiameter = parameterDefault(ParameterId::CusickSupportDiameter);
  std::stringstream material;
  material << "source = " << source << "\n";
  for (std::size_t k = 0; k < columns.size(); ++k)
  {
    const Column& c = columns[k];
    if (c.ignored)
    {
      continue;
    }
    if (c.name == "fabric")
    {
      material << "name = " << cells[k] << "\n";
    }
    else if (c.name == "G")
    {
      material << "G_warp = " << cells[k] << " " << c.unit << "\nG_weft = " << cells[k] << " " << c.unit << "\n";
    }
    else if (drapeColumns().count(c.name))
    {
      const double value = drapeValue(c, cells[k], where);
      if (c.name == "nodes")
      {
        // Beyond an int the cast is undefined behaviour, not a large count.
        if (value > std::numeric_limits<int>::max())
        {
          throw std::invalid_argument(where + "nodes must be at most " +
            std::to_string(std::numeric_limits<int>::max()) + ", got '" + cells[k] + "'");
        }
        fabric.nodes = static_cast<int>(value);
      }
      else
      {
        (c.name == "DC" ? fabric.drapeCoefficient
                        : c.name == "specimen" ? fabric.specimenDiameter : fabric.supportDiameter) = value;
      }
    }
    else
    {
      material << c.name << " = " << cells[k] << " " << c.unit << "\n";
    }
  }
  try
  {
    fabric.material = parseMaterial(material, "row");
  }
  catch (const std::invalid_argument& e)
  {
    // "row:N: message" or "row: message": the file's line instead.
    std::string message = e.what();
    const std::size_t colon = message.find(": ");
    throw std::invalid_argument(where + (colon == std::string::npos ? message : message.substr(colon + 2)));
  }
  return fabric;
}

} // namespace

FabricTable readFabricTable(const std::string& path)
{
  std::ifstream in(path);
  if (!in)
  {
    throw std::invalid_argument(path + ": cannot open the fabric table");
  }
  return parseFabricTable(in, path);
}

FabricTable parseFabricTable(std::istream& in, const std::string& path)
{
  FabricTable table;
  table.path = path;
  std::vector<Column> columns;
  std::vector<std::string> ignored;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number)
  {
    const std::string where = path + ":" + std::to_string(number) + ": ";
    const std::string content = trim(line);
    if (content.rfind("#", 0) == 0)
    {
      const std::string comment = trim(content.substr(1));
      if (comment.rfind("source:", 0) == 0)
      {
        table.source = trim(comment.substr(7));
      }
      else if (comment.rfind("ignore:", 0) == 0)
      {
        ignored = splitCsv(comment.substr(7));
      }
      continue;
    }
    if (content.empty())
    {
      continue;
    }
    if (columns.empty())
    {
      columns = readHeader(content, where, ignored);
      continue;
    }
    if (table.source.empty())
    {
      throw std::invalid_argument(where + "the '# source: ...' line must come before the fabrics");
    }
    MeasuredFabric fabric = readRow(columns, splitCsv(content), table.source, where);
    fabric.line = number;
    table.fabrics.push_back(std::move(fabric));
  }
  if (table.source.empty())
  {
    throw std::invalid_argument(path + ": missing the '# source: ...' line (where the numbers come from)");
  }
  if (table.fabrics.empty())
  {
    throw std::invalid_argument(path + ": no fabric rows");
  }
  return table;
}

} // namespace cloth
