#include "mfFrameFiles.h"

#include "mfError.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace mf {
namespace {
struct File
{
  explicit File(const std::string& path) : Path(path), Handle(std::fopen(path.c_str(), "w"))
  {
    if (!Handle) {
      throw InputError("cannot write '" + path + "'");
    }
  }
  ~File()
  {
    if (Handle) {
      std::fclose(Handle);
    }
  }
  void close()
  {
    const bool ok = std::ferror(Handle) == 0;
    const int rc = std::fclose(Handle);
    Handle = nullptr;
    if (!ok || rc != 0) {
      throw InputError("error while writing '" + Path + "'");
    }
  }
  std::string Path;
  FILE* Handle;
};

std::ifstream openForReading(const std::string& path)
{
  std::ifstream in(path);
  if (!in) {
    throw InputError("cannot open '" + path + "'");
  }
  return in;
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

void writeFra(const std::string& path, const std::vector<Eigen::Matrix3d>& frames)
{
  File file(path);
  std::fprintf(file.Handle, "FRA 1\n%zu 3 1\n", frames.size());
  for (const Eigen::Matrix3d& F : frames) {
    for (int i = 0; i < 3; ++i) {
      std::fprintf(file.Handle, "%.17g %.17g %.17g\n", F(0, i), F(1, i), F(2, i));
    }
  }
  file.close();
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
  std::vector<Eigen::Matrix3d> frames(static_cast<std::size_t>(count));
  for (long long t = 0; t < count; ++t) {
    for (int i = 0; i < 3; ++i) {
      for (int k = 0; k < 3; ++k) {
        if (!(in >> frames[t](k, i)) || !std::isfinite(frames[t](k, i))) {
          throw InputError("'" + path + "': bad or missing value for tet " + std::to_string(t));
        }
      }
    }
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

void writePerm(const std::string& path, int numberOfTets, const std::vector<FaceMatching>& faces)
{
  File file(path);
  std::fprintf(file.Handle, "PERM 1\n%d %zu 3\n", numberOfTets, faces.size());
  for (const FaceMatching& f : faces) {
    std::fprintf(file.Handle,
                 "%d %d %d %d %d\n",
                 f.tetA,
                 f.tetB,
                 f.targetAxis[0],
                 f.targetAxis[1],
                 f.targetAxis[2]);
  }
  file.close();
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
  std::vector<FaceMatching> result(static_cast<std::size_t>(faces));
  for (long long f = 0; f < faces; ++f) {
    FaceMatching& m = result[f];
    if (!(in >> m.tetA >> m.tetB >> m.targetAxis[0] >> m.targetAxis[1] >> m.targetAxis[2])) {
      throw InputError("'" + path + "': truncated at face " + std::to_string(f));
    }
    for (int a : m.targetAxis) {
      if (a == 0 || a < -3 || a > 3) {
        throw InputError("'" + path + "': face " + std::to_string(f) + " has axis " +
                         std::to_string(a) + " outside +-1..3");
      }
    }
    if (m.tetA < 0 || m.tetA >= numberOfTets || m.tetB < 0 || m.tetB >= numberOfTets) {
      throw InputError("'" + path + "': face " + std::to_string(f) + " names a tet outside [0, " +
                       std::to_string(numberOfTets) + ")");
    }
  }
  return result;
}
} // namespace mf
