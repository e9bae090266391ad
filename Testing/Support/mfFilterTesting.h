#ifndef mfFilterTesting_h
#define mfFilterTesting_h
// Helpers for filter tests: run a pipeline update and capture the error messages a filter (and
// its executive) report, so that bad-input tests can assert on them without console noise; run
// the CLI built with the tests and check its exit code and messages.
#include "vtkAlgorithm.h"
#include "vtkCallbackCommand.h"
#include "vtkCommand.h"
#include "vtkExecutive.h"
#include "vtkNew.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <sys/wait.h>
#include <unistd.h>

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

/// Updates the algorithm and expects it to fail with an error message containing `fragment`.
inline UpdateResult expectFailure(vtkAlgorithm* algorithm, const std::string& fragment)
{
  UpdateResult result = update(algorithm);
  EXPECT_FALSE(result.succeeded);
  EXPECT_TRUE(result.mentions(fragment)) << result.all();
  return result;
}

/// Exit code and output of one `metricfields` run.
struct CliResult
{
  int code = -1;      ///< exit status, -1 if the program did not exit normally (crash, signal)
  std::string output; ///< stdout and stderr together
};

#ifdef METRICFIELDS_CLI
/// Runs the CLI built with the tests: `metricfields <arguments>` through the shell.
inline CliResult runCli(const std::string& arguments)
{
  CliResult result;
  const std::string command = std::string("\"") + METRICFIELDS_CLI + "\" " + arguments + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe)
    return result;
  char buffer[4096];
  std::size_t n;
  while ((n = fread(buffer, 1, sizeof buffer, pipe)) > 0)
    result.output.append(buffer, n);
  const int status = pclose(pipe);
  result.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

/// Runs `metricfields <arguments>` and expects exit code `code` and an output that contains
/// `fragment` (each reported with the output and the command); returns the result for more checks.
inline CliResult expectCli(const std::string& arguments, int code, const std::string& fragment)
{
  SCOPED_TRACE("metricfields " + arguments);
  CliResult result = runCli(arguments);
  EXPECT_EQ(result.code, code) << result.output;
  EXPECT_NE(result.output.find(fragment), std::string::npos) << result.output;
  return result;
}
#endif

/// A fresh directory under the system temp folder, unique per process (ctest runs test cases in
/// parallel processes, and several build trees may share /tmp). The caller removes it.
inline std::string workDir(const std::string& prefix)
{
  const auto dir = std::filesystem::temp_directory_path() /
                   (prefix + "-" + std::to_string(static_cast<long>(getpid())));
  std::filesystem::create_directories(dir);
  return dir.string();
}
} // namespace mftest

#endif
