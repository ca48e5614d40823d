// Shared by the VTK-pipeline tests of vtkClothSimulation: a CHECK macro that
// counts failures, field-data lookup, and a log of the messages a source emits.
#pragma once

#include "vtkCallbackCommand.h"
#include "vtkClothSimulation.h"
#include "vtkDataArray.h"
#include "vtkFieldData.h"
#include "vtkNew.h"
#include "vtkPolyData.h"

#include <iostream>
#include <limits>
#include <string>
#include <vector>

namespace pipeline_test
{

inline int failures = 0;

#define CHECK(condition, message)                                                                  \
  do                                                                                               \
  {                                                                                                \
    if (!(condition))                                                                              \
    {                                                                                              \
      std::cerr << __FILE__ << ":" << __LINE__ << ": " << message << " [" #condition "]\n";       \
      ++pipeline_test::failures;                                                                   \
    }                                                                                              \
  } while (false)

inline double field(vtkClothSimulation* source, const char* name)
{
  vtkDataArray* a = source->GetOutput()->GetFieldData()->GetArray(name);
  return a ? a->GetTuple1(0) : std::numeric_limits<double>::quiet_NaN();
}

/// Collects the error (or warning) messages a source emits from the moment it
/// is attached.
class ErrorLog
{
public:
  explicit ErrorLog(vtkObject* source, unsigned long event = vtkCommand::ErrorEvent)
  {
    this->Observer->SetCallback(&ErrorLog::Callback);
    this->Observer->SetClientData(this);
    source->AddObserver(event, this->Observer);
  }

  bool contains(const std::string& text) const
  {
    for (const std::string& m : this->Messages)
    {
      if (m.find(text) != std::string::npos)
      {
        return true;
      }
    }
    return false;
  }
  std::size_t size() const { return this->Messages.size(); }
  /// The messages, one per line, for a failed check to show.
  std::string all() const
  {
    std::string text;
    for (const std::string& m : this->Messages)
    {
      text += "\n  " + m;
    }
    return text;
  }

private:
  static void Callback(vtkObject*, unsigned long, void* clientData, void* callData)
  {
    static_cast<ErrorLog*>(clientData)->Messages.emplace_back(static_cast<const char*>(callData));
  }

  std::vector<std::string> Messages;
  vtkNew<vtkCallbackCommand> Observer;
};

} // namespace pipeline_test
