#ifndef mfFilterTesting_h
#define mfFilterTesting_h
// Helpers for filter tests: run a pipeline update and capture the error messages a filter (and
// its executive) report, so that bad-input tests can assert on them without console noise.
#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkNew.h"

#include <string>
#include <vector>

namespace mftest {
struct UpdateResult
{
  bool succeeded = false;
  std::vector<std::string> errors; ///< messages of the filter's vtkErrorMacro calls

  /// True if some error message contains the fragment.
  bool mentions(const std::string& fragment) const
  {
    for (const auto& e : errors)
      if (e.find(fragment) != std::string::npos)
        return true;
    return false;
  }
  std::string all() const
  {
    std::string s;
    for (const auto& e : errors)
      s += e + "\n";
    return s;
  }
};

/// Updates the algorithm; returns whether the executive reported success and the errors.
inline UpdateResult update(vtkAlgorithm* algorithm)
{
  UpdateResult result;
  vtkNew<vtkCallbackCommand> capture;
  capture->SetClientData(&result);
  capture->SetCallback([](vtkObject*, unsigned long, void* clientData, void* callData) {
    static_cast<UpdateResult*>(clientData)->errors.emplace_back(static_cast<const char*>(callData));
  });
  vtkNew<vtkCallbackCommand> swallow; // the executive's "returned failure" follow-up
  swallow->SetCallback([](vtkObject*, unsigned long, void*, void*) {});
  const unsigned long t1 = algorithm->AddObserver(vtkCommand::ErrorEvent, capture);
  const unsigned long t2 = algorithm->GetExecutive()->AddObserver(vtkCommand::ErrorEvent, swallow);
  algorithm->Modified();
  result.succeeded = algorithm->GetExecutive()->Update() != 0 && result.errors.empty();
  algorithm->RemoveObserver(t1);
  algorithm->GetExecutive()->RemoveObserver(t2);
  return result;
}
} // namespace mftest

#endif
