// The inputs and text outputs shared by `walk` and `transport`.
#include "mfcliSegments.h"

#include "mfAtomicFile.h"
#include "mfError.h"

#include "vtkUnstructuredGrid.h"

#include <cstdio>

namespace mfcli {
SegmentInput readSegmentInput(const Arguments& args)
{
  SegmentInput input;
  input.grid = readMesh(args.positional.at(0));
  input.segments = readSegments(args.required("--segments"));
  return input;
}

TextOutput::TextOutput(const std::string& path)
{
  try {
    this->File = std::make_unique<mf::AtomicFile>(path);
  } catch (const mf::InputError& e) {
    throw Failure(e.what());
  }
}

TextOutput::~TextOutput() = default;

std::FILE* TextOutput::get() const
{
  return this->File->file();
}

void TextOutput::close()
{
  try {
    this->File->commit();
  } catch (const mf::InputError& e) {
    throw Failure(e.what());
  }
}
} // namespace mfcli
