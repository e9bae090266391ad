#include "mfFrameFiles.h"

#include "mfAtomicFile.h"
#include "mfError.h"
#include "mfInputFile.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

namespace mf {
namespace {
std::ifstream openForReading(const std::string& path)
{
  requireRegularFile(path);
  std::ifstream in(path);
  if (!in) {
    throw InputError("cannot open '" + path + "'");
  }
  return in;
}

// Counts come from the file: reserve at most this many elements up front and grow with what is
// actually read, so that a corrupt count fails as a truncated file, not as a huge allocation.
constexpr long long kReserveLimit = 1LL << 20;

// True if axes is a signed permutation: every |axis| in 1..3 and each of them exactly once.
bool isSignedPermutation(const std::array<int, 3>& axes)
{
  bool seen[3] = {false, false, false};
  for (int a : axes) {
    const int j = a < 0 ? -a : a;
    if (j < 1 || j > 3 || seen[j - 1]) {
      return false;
    }
    seen[j - 1] = true;
  }
  return true;
}

std::string axesText(const std::array<int, 3>& axes)
{
  return std::to_string(axes[0]) + " " + std::to_string(axes[1]) + " " + std::to_string(axes[2]);
}

void expectHeader(std::istream& in, const std::string& path, const char* keyword)
{
  std::string word;
  int version = 0;
  if (!(in >> word >> version) || word != keyword || version != 1) {
    throw InputError("'" + path + "' does not start with '" + keyword + " 1'");
  }
}
} // namespace

void writeFra(AtomicFile& file, const std::vector<Eigen::Matrix3d>& frames)
{
  // readFra rejects non-finite values; refuse to write a file that could not be read back.
  for (std::size_t t = 0; t < frames.size(); ++t) {
    if (!frames[t].allFinite()) {
      throw InputError("'" + file.path() + "': the frame of tet " + std::to_string(t) +
                       " has a non-finite value");
    }
  }
  std::FILE* out = file.file();
  std::fprintf(out, "FRA 1\n%zu 3 1\n", frames.size());
  for (const Eigen::Matrix3d& F : frames) {
    for (int i = 0; i < 3; ++i) {
      std::fprintf(out, "%.17g %.17g %.17g\n", F(0, i), F(1, i), F(2, i));
    }
  }
}

void writeFra(const std::string& path, const std::vector<Eigen::Matrix3d>& frames)
{
  AtomicFile file(path);
  writeFra(file, frames);
  file.commit();
}

std::vector<Eigen::Matrix3d> readFra(const std::string& path)
{
  std::ifstream in = openForReading(path);
  expectHeader(in, path, "FRA");
  long long count = -1;
  int vectors = 0, one = 0;
  if (!(in >> count >> vectors >> one) || count < 0 || vectors != 3 || one != 1) {
    throw InputError("'" + path + "': expected 'ntets 3 1' after the header");
  }
  std::vector<Eigen::Matrix3d> frames;
  frames.reserve(static_cast<std::size_t>(std::min(count, kReserveLimit)));
  for (long long t = 0; t < count; ++t) {
    Eigen::Matrix3d F;
    for (int i = 0; i < 3; ++i) {
      for (int k = 0; k < 3; ++k) {
        if (!(in >> F(k, i)) || !std::isfinite(F(k, i))) {
          throw InputError("'" + path + "': bad or missing value for tet " + std::to_string(t));
        }
      }
    }
    frames.push_back(F);
  }
  return frames;
}

std::array<int, 3> signedAxes(const Eigen::Matrix3d& G)
{
  std::array<int, 3> axes{};
  for (int i = 0; i < 3; ++i) {
    int found = 0;
    for (int j = 0; j < 3; ++j) {
      const double v = G(j, i);
      if (v == 1.0 || v == -1.0) {
        axes[i] = (v > 0 ? 1 : -1) * (j + 1);
        ++found;
      } else if (v != 0.0) {
        found = 99;
      }
    }
    if (found != 1) {
      throw InputError("matching matrix is not a signed permutation");
    }
  }
  return axes;
}

namespace {
// Before the file is created, so that a bad matching leaves no half-written file.
void checkMatchings(const std::string& path,
                    int numberOfTets,
                    const std::vector<FaceMatching>& faces)
{
  for (std::size_t f = 0; f < faces.size(); ++f) {
    if (!isSignedPermutation(faces[f].targetAxis)) {
      throw InputError("'" + path + "': face " + std::to_string(f) + " has axes " +
                       axesText(faces[f].targetAxis) + ", not a signed permutation of 1 2 3");
    }
    if (faces[f].tetA < 0 || faces[f].tetA >= numberOfTets || faces[f].tetB < 0 ||
        faces[f].tetB >= numberOfTets) {
      throw InputError("'" + path + "': face " + std::to_string(f) + " names a tet outside [0, " +
                       std::to_string(numberOfTets) + ")");
    }
  }
}
} // namespace

void writePerm(AtomicFile& file, int numberOfTets, const std::vector<FaceMatching>& faces)
{
  checkMatchings(file.path(), numberOfTets, faces);
  std::FILE* out = file.file();
  std::fprintf(out, "PERM 1\n%d %zu 3\n", numberOfTets, faces.size());
  for (const FaceMatching& f : faces) {
    std::fprintf(
      out, "%d %d %d %d %d\n", f.tetA, f.tetB, f.targetAxis[0], f.targetAxis[1], f.targetAxis[2]);
  }
}

void writePerm(const std::string& path, int numberOfTets, const std::vector<FaceMatching>& faces)
{
  checkMatchings(path, numberOfTets, faces);
  AtomicFile file(path);
  writePerm(file, numberOfTets, faces);
  file.commit();
}

std::vector<FaceMatching> readPerm(const std::string& path, int& numberOfTets)
{
  std::ifstream in = openForReading(path);
  expectHeader(in, path, "PERM");
  long long faces = -1;
  int three = 0;
  if (!(in >> numberOfTets >> faces >> three) || numberOfTets < 0 || faces < 0 || three != 3) {
    throw InputError("'" + path + "': expected 'ntets nfaces 3' after the header");
  }
  std::vector<FaceMatching> result;
  result.reserve(static_cast<std::size_t>(std::min(faces, kReserveLimit)));
  for (long long f = 0; f < faces; ++f) {
    FaceMatching m;
    if (!(in >> m.tetA >> m.tetB >> m.targetAxis[0] >> m.targetAxis[1] >> m.targetAxis[2])) {
      throw InputError("'" + path + "': truncated at face " + std::to_string(f));
    }
    for (int a : m.targetAxis) {
      if (a == 0 || a < -3 || a > 3) {
        throw InputError("'" + path + "': face " + std::to_string(f) + " has axis " +
                         std::to_string(a) + " outside +-1..3");
      }
    }
    // "1 1 2" passes the range test but maps two vectors onto one: not a frame matching.
    if (!isSignedPermutation(m.targetAxis)) {
      throw InputError("'" + path + "': face " + std::to_string(f) + " has axes " +
                       axesText(m.targetAxis) + ", not a signed permutation of 1 2 3");
    }
    if (m.tetA < 0 || m.tetA >= numberOfTets || m.tetB < 0 || m.tetB >= numberOfTets) {
      throw InputError("'" + path + "': face " + std::to_string(f) + " names a tet outside [0, " +
                       std::to_string(numberOfTets) + ")");
    }
    result.push_back(m);
  }
  return result;
}
} // namespace mf
