// The properties of vtkClothSimulation by their entry in Core's parameter table
// (ParameterTable.h): the constructor's defaults, PrintSelf and clothsim's
// options all go through here, so a property's default, unit and name live in
// the table alone. Each property's Set/Get pair appears once, in the accessor
// list of vtkClothProperties.cxx, which must cover the table (checked).
#ifndef vtkClothProperties_h
#define vtkClothProperties_h

#include "ParameterTable.h"
#include "vtkClothSimulationModule.h" // for export macro

#include "vtkIndent.h"

#include <ostream>
#include <string>
#include <utility>
#include <vector>

class vtkClothSimulation;

namespace cloth
{

/// The value of property `p` of `source`, one entry per component (a menu's
/// value; a boolean as 0 or 1). Not for ParameterType::File (GetMaterialFile).
VTKCLOTHSIMULATION_EXPORT std::vector<double> propertyValues(vtkClothSimulation* source, const Parameter& p);

/// Sets property `p` of `source` from one value per component (integers and
/// menus are whole numbers; the caller checks that). Not for
/// ParameterType::File.
VTKCLOTHSIMULATION_EXPORT void setPropertyValues(
  vtkClothSimulation* source, const Parameter& p, const std::vector<double>& values);

/// A ParameterType::File property's path ("" for none), and setting it
/// (empty: none).
VTKCLOTHSIMULATION_EXPORT std::string propertyText(vtkClothSimulation* source, const Parameter& p);
VTKCLOTHSIMULATION_EXPORT void setPropertyText(vtkClothSimulation* source, const Parameter& p, const std::string& text);

/// Every property that shapes the run, "Name" = "values" (full precision), for
/// a checkpoint to be resumed only into the same configuration: all but
/// Duration, OutputInterval and the checkpoint properties themselves.
VTKCLOTHSIMULATION_EXPORT std::vector<std::pair<std::string, std::string>> checkpointConfiguration(
  vtkClothSimulation* source);

/// Every property at the table's default (MaterialFile: none). Throws
/// std::logic_error when a table entry has no accessor here.
VTKCLOTHSIMULATION_EXPORT void setDefaultProperties(vtkClothSimulation* source);

/// One line "Name: values unit" per property, in the table's order.
VTKCLOTHSIMULATION_EXPORT void printProperties(vtkClothSimulation* source, std::ostream& os, vtkIndent indent);

} // namespace cloth

#endif
