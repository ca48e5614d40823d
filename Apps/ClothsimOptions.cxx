// clothsim's options: one per entry of the parameter table, plus the run's own.
#include "ClothsimOptions.h"

#include "Material.h"
#include "MaterialPresets.h"
#include "ParameterTable.h"
#include "TextParsing.h"
#include "vtkClothProperties.h"
#include "vtkClothSimulation.h"
#include "vtkClothSimulationParameters.h"

#include <vtk_cli11.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <sstream>
#include <vector>

namespace clothsim
{

namespace
{

const char* const Description = R"(Simulates a scene headless. sphere-drape (the default: a 1 m cotton sheet
dropped onto a ball), table-drape, double-tray (the paper's gallery: a sheet
falling across two trays), hanging and wave (a free sheet released from a sine
wave, Figures 11/14; use --gravity 0 0 0) write a ParaView .pvd time series, and
the scene's own obstacles beside it (<output>-obstacles.vtp); cantilever runs
the virtual cantilever bending test (Peirce, ASTM D1388) on a strip clamped at
one end and reports its bending length.
kes-bending-weft, kes-bending-warp and kes-shear run the virtual KES bending
(0, 2.5, -2.5, 0 /cm) and shear (0, 8, -8, 0 degrees) tests on a specimen of
--resolution particles (quasi-static, over --duration), write the specimen's
.pvd and the loop as a KES loop CSV beside it (<output>-loop.csv, readable by
--fit-loop and --material), and report the KES reading (B and 2HB, or G, 2HG
and 2HG5, KES units). cusick runs the Cusick drape test (a 30 cm specimen
cut from --resolution NX particles across, on an 18 cm support disc) and
prints its drape coefficient DC and the number of nodes (folds).

The simulation's options are the ParaView source's properties (README,
"Properties"): the same names, units, defaults and checks.)";

const char* const Footer = R"(A fabric option (--areal-density, --c0, --k-bending, --d-bending, --k-shear,
--d-shear) with a preset, the default cotton included, runs the custom fabric
from the preset's values with the options given (--preset custom starts from
the custom defaults); beside a .kes --material it is refused.
Progress goes to stderr; the last line on stdout is one JSON object with
particles, integrator, steps, solver_iterations (implicit steps: CG iterations
or Gauss-Seidel sweeps in all), newton_iterations, rejected_steps, simulated_s,
wall_s, particle_steps_per_s, fabric (the fabric that ran: material, W, B and
2HB weft and warp, G, 2HG, C0, in the units of the properties), max_strain,
min_z, contact_count, min_obstacle_distance_m (drapes), drape_coefficient and
drape_nodes (cusick).)";

double parseNumber(const std::string& option, const std::string& text)
{
  double value = 0.0;
  if (!cloth::parseWholeNumber(text, value))
  {
    throw UsageError(option + " expects a number, got '" + text + "'");
  }
  return value;
}

int parseInteger(const std::string& option, const std::string& text)
{
  double value = 0.0;
  if (!cloth::parseWholeNumber(text, value))
  {
    value = 0.5; // not a number: not an integer either
  }
  if (value != std::floor(value) || std::abs(value) > std::numeric_limits<int>::max())
  {
    throw UsageError(option + " expects an integer, got '" + text + "'");
  }
  return static_cast<int>(value);
}

/// The value of the menu entry named `key`; a usage error listing the names.
int choiceValue(const cloth::Parameter& p, const std::string& key)
{
  std::string available;
  for (std::size_t c = 0; c < p.choiceCount; ++c)
  {
    if (key == p.choices[c].key)
    {
      return p.choices[c].value;
    }
    available += (c ? ", " : "") + std::string(p.choices[c].key);
  }
  throw UsageError("unknown " + std::string(p.flag).substr(2) + " '" + key + "' (available: " + available + ")");
}

/// The menu key of a value ("implicit-euler-newton").
std::string choiceKey(const cloth::Parameter& p, int value)
{
  const cloth::ParameterChoice* choice = cloth::findChoice(p, value);
  return choice ? choice->key : "";
}

/// --help's line for a table entry: its doc, the unit, the choices, the default.
std::string describe(const cloth::Parameter& p)
{
  std::ostringstream text;
  text << p.doc << " [" << p.name;
  if (*p.unit)
  {
    text << ", " << p.unit;
  }
  text << "]";
  if (p.type == cloth::ParameterType::Choice)
  {
    text << ": ";
    for (std::size_t c = 0; c < p.choiceCount; ++c)
    {
      text << (c ? " | " : "") << p.choices[c].key;
    }
    text << " (default " << choiceKey(p, static_cast<int>(p.defaults[0])) << ")";
  }
  else if (p.type == cloth::ParameterType::Real || p.type == cloth::ParameterType::Integer)
  {
    text << " (default";
    for (int k = 0; k < p.components; ++k)
    {
      text << " " << p.defaults[k];
    }
    text << ")";
  }
  return text.str();
}

/// What the command line gave for one table entry, applied once parsed.
struct PropertyOption
{
  const cloth::Parameter* parameter = nullptr;
  CLI::Option* option = nullptr;
  std::vector<std::string> values;
};

/// The table's options on `app`, their values collected into `properties`.
void addPropertyOptions(CLI::App& app, std::vector<std::unique_ptr<PropertyOption>>& properties)
{
  for (std::size_t k = 0; k < cloth::ParameterCount; ++k)
  {
    const cloth::Parameter& p = cloth::parameterTable()[k];
    auto property = std::make_unique<PropertyOption>();
    property->parameter = &p;
    const std::string group = std::string(p.group) + " (the ParaView properties)";
    const std::string doc = describe(p);
    if (p.type == cloth::ParameterType::Boolean)
    {
      property->option = app.add_flag(p.flag, doc)->group(group);
    }
    else
    {
      property->option = app.add_option(p.flag, property->values, doc)
                           ->expected(p.components)
                           ->type_name(p.metavar)
                           ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast)
                           ->group(group);
    }
    properties.push_back(std::move(property));
  }
}

/// One table entry's values from its option's text.
std::vector<double> propertyValues(const PropertyOption& property)
{
  const cloth::Parameter& p = *property.parameter;
  if (p.type == cloth::ParameterType::Boolean)
  {
    return { 1.0 };
  }
  if (property.values.size() != static_cast<std::size_t>(p.components))
  {
    throw UsageError(std::string(p.flag) + " expects " + std::to_string(p.components) + " values (" + p.metavar +
      "), got " + std::to_string(property.values.size()));
  }
  std::vector<double> values;
  for (const std::string& text : property.values)
  {
    if (p.type == cloth::ParameterType::Choice)
    {
      values.push_back(choiceValue(p, text));
    }
    else if (p.type == cloth::ParameterType::Integer)
    {
      values.push_back(parseInteger(p.flag, text));
    }
    else
    {
      values.push_back(parseNumber(p.flag, text));
    }
  }
  return values;
}

/// Sets each property given on the command line.
void applyProperties(const std::vector<std::unique_ptr<PropertyOption>>& properties, vtkClothSimulation* source)
{
  for (const auto& property : properties)
  {
    if (property->option->count() == 0)
    {
      continue;
    }
    if (property->parameter->type == cloth::ParameterType::File)
    {
      cloth::setPropertyText(source, *property->parameter, property->values.back());
      continue;
    }
    cloth::setPropertyValues(source, *property->parameter, propertyValues(*property));
  }
}

/// The fabric options given (those a preset replaces, MaterialPresets.h).
std::vector<const cloth::Parameter*> fabricOptionsGiven(const std::vector<std::unique_ptr<PropertyOption>>& properties)
{
  std::vector<const cloth::Parameter*> given;
  for (const auto& property : properties)
  {
    const auto id = static_cast<cloth::ParameterId>(property->parameter - cloth::parameterTable());
    if (property->option->count() > 0 && cloth::isPresetFabricProperty(id))
    {
      given.push_back(property->parameter);
    }
  }
  return given;
}

/// A .kes --material replaces the whole fabric: a fabric option beside it
/// (but --c0, where the file states no C0) would be ignored, so it is refused.
void refuseFabricOptionsBesideMaterialFile(const std::vector<const cloth::Parameter*>& given, const std::string& file)
{
  double fileC0 = 0.0;
  try
  {
    fileC0 = cloth::readMaterialFile(file).c0;
  }
  catch (const std::exception&)
  {
    // The run reports the file's own error, with its line.
  }
  for (const cloth::Parameter* p : given)
  {
    if (p != &cloth::parameter(cloth::ParameterId::C0) || fileC0 > 0.0)
    {
      throw UsageError(std::string(p->flag) + " would be ignored: the .kes --material " + file +
        " replaces the whole fabric (W, B, 2HB, G, 2HG, and C0 when it states one); drop " + p->flag +
        " or the file");
    }
  }
}

/// A fabric option with a preset (the default cotton, or --preset) makes the
/// fabric Custom, starting from the preset's values: what is given is what
/// runs, as the ParaView proxy does (vtkSMClothSimulationProxy.h). A value
/// equal to the preset's changes nothing (--c0 with a preset that states no
/// C0 is the C0 it runs with).
void settleFabricOptions(
  const std::vector<std::unique_ptr<PropertyOption>>& properties, vtkClothSimulation* source, bool quiet)
{
  const std::vector<const cloth::Parameter*> given = fabricOptionsGiven(properties);
  const std::string file = source->GetMaterialFile() ? source->GetMaterialFile() : "";
  if (given.empty())
  {
    return;
  }
  if (!file.empty() && !cloth::isLoopFile(file))
  {
    refuseFabricOptionsBesideMaterialFile(given, file);
    return;
  }
  const auto preset = static_cast<cloth::MaterialPreset>(source->GetMaterial());
  if (preset == cloth::MaterialPreset::Custom)
  {
    return;
  }
  const cloth::PresetFabric fabric = cloth::presetFabric(preset, source->GetC0());
  std::string changed;
  for (cloth::ParameterId id : cloth::PresetFabricProperties)
  {
    const cloth::Parameter& p = cloth::parameter(id);
    const std::vector<double> presetValues = cloth::presetFabricValues(fabric, id);
    if (std::find(given.begin(), given.end(), &p) == given.end())
    {
      cloth::setPropertyValues(source, p, presetValues);
    }
    else if (!cloth::samePresetValues(cloth::propertyValues(source, p), presetValues))
    {
      changed += (changed.empty() ? "" : ", ") + std::string(p.flag);
    }
  }
  if (changed.empty())
  {
    return; // the preset's own values
  }
  source->SetMaterial(static_cast<int>(cloth::MaterialPreset::Custom));
  if (!quiet)
  {
    const std::string name = cloth::materialPresetName(preset);
    const bool several = changed.find(',') != std::string::npos;
    std::cerr << "clothsim: " << changed << (several ? " change" : " changes") << " the " << name
              << " preset's fabric: running the custom fabric, "
              << "from " << name << "'s values with " << changed << " (--preset custom starts from the custom "
              << "fabric's defaults instead)\n";
  }
}

/// The run's own numeric options as given, checked once parsed.
struct RunText
{
  std::string threads, overhang, segments, checkResolution, inputBand;
};

/// The run's own options (not properties of the source).
void addRunOptions(CLI::App& app, Options& options, RunText& text)
{
  const std::string group = "Run";
  app.add_option("--threads", text.threads, "threads (default: OMP_NUM_THREADS, else all cores)")
    ->type_name("N")
    ->group(group);
  app.add_option("--output", options.output, "where to write (default results/<scene>.pvd)")
    ->type_name("FILE.pvd")
    ->group(group);
  app.add_flag("--no-output", "simulate without writing files")->group(group);
  app.add_flag("--quiet", options.quiet, "no progress lines on stderr")->group(group);
  app.add_option("--fit-loop", options.fitLoop,
       "fit the two-line hysteresis model to a measured KES loop (format in "
       "Core/Materials/KesLoopFit.h) and print B and 2HB (or G and 2HG) with the fit error; no simulation")
    ->type_name("FILE.csv")
    ->group(group);
  app.add_flag("--settle", options.settle,
       "cusick: read DC and nodes once the drape has stopped moving (DC change below 0.002 per 0.1 s and "
       "rms speed below 1 mm/s), at most --duration of drape; writes no files")
    ->group(group);
  app.add_option("--validate", options.validate,
       "run the settled Cusick test (--settle) of every fabric of one or more measured tables (Data/validation/, "
       "format in Core/Materials/FabricTable.h) at --resolution NX, with the other options for what the tables do "
       "not give; prints measured and simulated DC, the mean absolute error and the rank correlation (over all "
       "the fabrics and per table) as JSON")
    ->type_name("FILE.csv ...")
    ->group(group);
  app.add_option("--check-resolution", text.checkResolution, "--validate: each fabric again at this resolution (convergence)")
    ->type_name("N")
    ->group(group);
  app.add_option("--input-band", text.inputBand,
       "--validate: each fabric again with its bending and shear rigidity (B, 2HB, G, 2HG) times 1 - F and "
       "1 + F, at --resolution, for the DC band its input uncertainty spans (0.1: the 10 % used where a table "
       "gives no repeatability); reports band_dc and whether the measured DC lies inside it")
    ->type_name("F")
    ->group(group);
  const std::string strip = "Cantilever scene (uses the weft bending k, --areal-density, --c0, the step "
                            "options and --threads; writes no files)";
  app.add_option("--overhang", text.overhang,
       "free length of the strip, m (default 2 (B/(W g))^(1/3) with W the areal density and g the gravity "
       "in use, where the tip droops to about 41.5 degrees)")
    ->type_name("M")
    ->group(strip);
  app.add_option("--segments", text.segments, "particle spacings along the overhang (default 24)")
    ->type_name("N")
    ->group(strip);
}

/// The run options' values from their text, and what the whole command line
/// decides: the cantilever writes nothing, and a series written without
/// --output goes to results/<scene>.pvd.
void settleRunOptions(const CLI::App& app, const RunText& text, Options& options)
{
  if (app.count("--threads"))
  {
    options.threads = parseInteger("--threads", text.threads);
    if (options.threads < 1)
    {
      throw UsageError("--threads must be at least 1");
    }
  }
  if (app.count("--overhang"))
  {
    options.overhang = parseNumber("--overhang", text.overhang);
  }
  if (app.count("--segments"))
  {
    options.segments = parseInteger("--segments", text.segments);
  }
  if (app.count("--check-resolution"))
  {
    options.checkResolution = parseInteger("--check-resolution", text.checkResolution);
    if (options.validate.empty())
    {
      throw UsageError("--check-resolution reruns the drape validation: give it with --validate FILE.csv");
    }
  }
  if (app.count("--input-band"))
  {
    options.inputBand = parseNumber("--input-band", text.inputBand);
    if (!(options.inputBand >= 0.0 && options.inputBand < 1.0))
    {
      throw UsageError("--input-band must be a fraction in [0, 1) (0.1: B and G 10 % down and up)");
    }
    if (options.validate.empty())
    {
      throw UsageError("--input-band widens the drape validation: give it with --validate FILE.csv");
    }
  }
  options.write = app.count("--no-output") == 0 || app.count("--output") > 0;
  if (options.scene == "cantilever")
  {
    if (app.count("--output"))
    {
      throw UsageError("the cantilever scene reports figures and writes no time series: drop --output");
    }
    options.write = false;
  }
  if (options.settle)
  {
    if (options.scene != "cusick")
    {
      throw UsageError("--settle reads the Cusick drape: use it with --scene cusick");
    }
    if (app.count("--output"))
    {
      throw UsageError("--settle reports the settled drape and writes no time series: drop --output");
    }
    options.write = false;
  }
  if (!options.validate.empty())
  {
    options.write = false;
  }
  if (options.write && options.output.empty())
  {
    options.output = "results/" + options.scene + ".pvd";
  }
}

/// Checkpoints belong to the time series of Simulation: --checkpoint-interval
/// writes beside the .pvd unless --checkpoint says where; the instruments
/// (cantilever, KES, --settle, --validate) have none.
void settleCheckpointOptions(const Options& options, vtkClothSimulation* source)
{
  const bool checkpointing = source->GetCheckpointInterval() > 0.0;
  const bool resuming = source->GetResumeFrom() != nullptr;
  if (!checkpointing && !resuming)
  {
    return;
  }
  if (options.scene == "cantilever" || options.scene.rfind("kes-", 0) == 0 || options.settle ||
    !options.validate.empty())
  {
    throw UsageError("--checkpoint-interval and --resume are for the time series; the cantilever, KES, --settle "
                     "and --validate runs have no checkpoints");
  }
  if (checkpointing && !source->GetCheckpointFile())
  {
    if (!options.write)
    {
      throw UsageError("--checkpoint-interval needs --checkpoint FILE, or an --output to write it beside");
    }
    source->SetCheckpointFile(besideOutput(options, ".ckp").c_str());
  }
}

} // namespace

std::string besideOutput(const Options& options, const char* suffix)
{
  std::string path = options.output;
  if (path.size() > 4 && path.compare(path.size() - 4, 4, ".pvd") == 0)
  {
    path.resize(path.size() - 4);
  }
  return path + suffix;
}

Options parseCommandLine(int argc, char* argv[], vtkClothSimulation* source)
{
  CLI::App app(Description, "clothsim");
  app.footer(Footer);
  app.get_formatter()->column_width(36);
  Options options;
  std::vector<std::unique_ptr<PropertyOption>> properties;
  RunText runText;
  addPropertyOptions(app, properties);
  addRunOptions(app, options, runText);
  try
  {
    app.parse(argc, argv);
  }
  catch (const CLI::CallForHelp&)
  {
    options.help = true;
    options.helpText = app.help();
    return options;
  }
  catch (const CLI::ParseError& e)
  {
    throw UsageError(std::string(e.what()) + " (see --help)");
  }
  applyProperties(properties, source);
  settleFabricOptions(properties, source, options.quiet);
  const cloth::Parameter& scene = cloth::parameter(cloth::ParameterId::Scene);
  options.scene = choiceKey(scene, source->GetScene());
  settleRunOptions(app, runText, options);
  settleCheckpointOptions(options, source);
  return options;
}

} // namespace clothsim
