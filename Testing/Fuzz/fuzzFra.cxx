// libFuzzer target: mf::readFra on arbitrary bytes. Either it throws mf::InputError, or every
// frame is finite and writeFra then readFra reproduces the frames exactly.
#include "mfFuzzInput.h"

#include "mfError.h"
#include "mfFrameFiles.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  std::vector<Eigen::Matrix3d> frames;
  try {
    frames = mf::readFra(mffuzz::writeInput(data, size, ".fra"));
  } catch (const mf::InputError&) {
    return 0;
  }
  for (const Eigen::Matrix3d& F : frames) {
    if (!F.allFinite()) {
      mffuzz::fail("non-finite frame accepted");
    }
  }
  const std::string copy = mffuzz::scratchPath(".fra") + ".copy.fra";
  mf::writeFra(copy, frames);
  const std::vector<Eigen::Matrix3d> again = mf::readFra(copy);
  std::remove(copy.c_str());
  if (again != frames) {
    mffuzz::fail("writeFra + readFra does not reproduce the frames");
  }
  return 0;
}
