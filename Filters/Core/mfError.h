#ifndef mfError_h
#define mfError_h
// Kernel functions report bad input by throwing mf::InputError with a message that names the
// offending point, cell or parameter. The VTK filters catch it, report it with vtkErrorMacro and
// return 0 from RequestData; the CLI prints it and exits non-zero.
#include <stdexcept>
#include <string>

namespace mf {
class InputError : public std::runtime_error
{
public:
  explicit InputError(const std::string& message) : std::runtime_error(message) {}
};
} // namespace mf

#endif
