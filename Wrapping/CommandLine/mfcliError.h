#ifndef mfcliError_h
#define mfcliError_h
// The two errors of the `metricfields` tool (exit codes in mfcli.h), apart from mfcli.h so that
// VTK-free parts such as the segment-file reader (and its fuzz target) can throw them.
#include <stdexcept>

namespace mfcli {
/// A usage error: printed with the subcommand's usage, exit code 2.
class UsageError : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};

/// A data or processing error: printed as is, exit code 1.
class Failure : public std::runtime_error
{
public:
  using std::runtime_error::runtime_error;
};
} // namespace mfcli

#endif
