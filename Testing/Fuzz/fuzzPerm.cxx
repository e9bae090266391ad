// libFuzzer target: mf::readPerm on arbitrary bytes. Either it throws mf::InputError, or every
// face names two tets inside [0, ntets) with a signed permutation of 1 2 3, and writePerm then
// readPerm reproduces the count and the faces exactly.
#include "mfFuzzInput.h"

#include "mfError.h"
#include "mfFrameFiles.h"

#include <algorithm>

namespace {
bool sameFaces(const std::vector<mf::FaceMatching>& a, const std::vector<mf::FaceMatching>& b)
{
  return std::equal(a.begin(), a.end(), b.begin(), b.end(), [](const auto& x, const auto& y) {
    return x.tetA == y.tetA && x.tetB == y.tetB && x.targetAxis == y.targetAxis;
  });
}
} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  int numberOfTets = -1;
  std::vector<mf::FaceMatching> faces;
  try {
    faces = mf::readPerm(mffuzz::writeInput(data, size, ".perm"), numberOfTets);
  } catch (const mf::InputError&) {
    return 0;
  }
  for (const mf::FaceMatching& f : faces) {
    if (f.tetA < 0 || f.tetA >= numberOfTets || f.tetB < 0 || f.tetB >= numberOfTets) {
      mffuzz::fail("face with a tet outside [0, ntets) accepted");
    }
    int seen = 0;
    for (int a : f.targetAxis) {
      const int j = a < 0 ? -a : a;
      if (j < 1 || j > 3) {
        mffuzz::fail("axis outside +-1..3 accepted");
      }
      seen |= 1 << (j - 1);
    }
    if (seen != 7) {
      mffuzz::fail("axes that are not a signed permutation accepted");
    }
  }
  const std::string copy = mffuzz::scratchPath(".perm") + ".copy.perm";
  mf::writePerm(copy, numberOfTets, faces);
  int againTets = -1;
  const std::vector<mf::FaceMatching> again = mf::readPerm(copy, againTets);
  std::remove(copy.c_str());
  if (againTets != numberOfTets || !sameFaces(again, faces)) {
    mffuzz::fail("writePerm + readPerm does not reproduce the file");
  }
  return 0;
}
