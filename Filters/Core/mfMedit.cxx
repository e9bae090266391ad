#include "mfMedit.h"

#include "mfAtomicFile.h"
#include "mfError.h"
#include "mfInputFile.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace mf {
namespace {
// Whitespace tokenizer that skips '#' comments and tracks line numbers for error messages.
class Tokenizer
{
public:
  Tokenizer(std::istream& in, const std::string& path, double fileSize)
    : In(in), Path(path), FileSize(fileSize)
  {
  }

  bool next(std::string& token)
  {
    token.clear();
    int c;
    while ((c = In.get()) != EOF) {
      if (c == '\n') {
        ++Line;
      }
      if (c == '#') {
        while ((c = In.get()) != EOF && c != '\n') {
        }
        ++Line;
        continue;
      }
      if (!std::isspace(c)) {
        break;
      }
    }
    if (c == EOF) {
      return false;
    }
    token.push_back(static_cast<char>(c));
    while ((c = In.peek()) != EOF && !std::isspace(c) && c != '#') {
      token.push_back(static_cast<char>(In.get()));
    }
    return true;
  }

  [[noreturn]] void fail(const std::string& what) const
  {
    std::ostringstream msg;
    // The text may quote binary garbage: never print it raw.
    msg << Path << ":" << Line << ": " << printable(what, 300);
    throw InputError(msg.str());
  }

  std::string expectToken(const char* what)
  {
    std::string token;
    if (!next(token)) {
      fail(std::string("unexpected end of file, expected ") + what);
    }
    return token;
  }

  long long integer(const char* what)
  {
    const std::string token = expectToken(what);
    char* end = nullptr;
    const long long value = std::strtoll(token.c_str(), &end, 10);
    if (end == token.c_str() || *end != '\0') {
      fail(std::string("expected ") + what + ", found '" + token + "'");
    }
    return value;
  }

  double real(const char* what)
  {
    const std::string token = expectToken(what);
    char* end = nullptr;
    const double value = std::strtod(token.c_str(), &end);
    if (end == token.c_str() || *end != '\0') {
      fail(std::string("expected ") + what + ", found '" + token + "'");
    }
    if (!std::isfinite(value)) {
      fail("non-finite value '" + token + "' for " + what);
    }
    return value;
  }

  // The element count of a section whose elements have `tokens` numbers each: each takes two
  // bytes at least (a digit and a separator), so a count the file cannot hold is refused here.
  long long count(const char* section, int tokens)
  {
    const long long n = integer("an element count");
    if (n < 0 || n > (1LL << 31) - 1) {
      fail(std::string("invalid count ") + std::to_string(n) + " for section " + section);
    }
    if (2.0 * tokens * static_cast<double>(n) > FileSize) {
      fail(std::string("section ") + section + " declares " + std::to_string(n) +
           " elements, more than the " + std::to_string(static_cast<long long>(FileSize)) +
           "-byte file can hold (truncated or corrupt)");
    }
    return n;
  }

  // 1-based index in [1, limit] -> 0-based.
  int index(long long limit, const char* what)
  {
    const long long i = integer(what);
    if (i < 1 || i > limit) {
      fail(std::string(what) + " " + std::to_string(i) + " is outside [1, " +
           std::to_string(limit) + "]");
    }
    return static_cast<int>(i - 1);
  }

private:
  std::istream& In;
  std::string Path;
  double FileSize;
  long long Line = 1;
};

// Elements reserved up front at most (the rest grows as read): 2^20 vertices are 24 MiB.
constexpr long long kReserveLimit = 1LL << 20;

// Number of integers per element (excluding the reference) of sections we skip.
int skippedSectionWidth(const std::string& keyword)
{
  if (keyword == "Edges")
    return 2;
  if (keyword == "Corners" || keyword == "RequiredVertices" || keyword == "Ridges")
    return 1;
  if (keyword == "Quadrilaterals")
    return 4;
  if (keyword == "Hexahedra")
    return 8;
  if (keyword == "RequiredEdges")
    return 1;
  return -1;
}

bool sectionHasReference(const std::string& keyword)
{
  return keyword == "Edges" || keyword == "Quadrilaterals" || keyword == "Hexahedra";
}
} // namespace

MeditMesh readMedit(const std::string& path)
{
  requireRegularFile(path);
  std::ifstream in(path);
  if (!in) {
    throw InputError("cannot open Medit file '" + path + "'");
  }
  in.seekg(0, std::ios::end);
  const double fileSize = static_cast<double>(in.tellg());
  in.seekg(0, std::ios::beg);
  Tokenizer tok(in, path, fileSize);
  MeditMesh mesh;
  std::string keyword;
  bool sawVertices = false;
  while (tok.next(keyword)) {
    if (keyword == "MeshVersionFormatted") {
      tok.integer("a version number");
    } else if (keyword == "Dimension") {
      const long long dim = tok.integer("a dimension");
      if (dim != 3) {
        tok.fail("only 3D meshes are supported (Dimension " + std::to_string(dim) + ")");
      }
    } else if (keyword == "Vertices") {
      // A second Vertices section would replace the points that earlier Triangles and Tetrahedra
      // index into (a tet could then name a vertex that no longer exists).
      if (sawVertices) {
        tok.fail("a second Vertices section");
      }
      const long long n = tok.count("Vertices", 4);
      // The count is only a claim of the file: grow with what is actually read, so that a
      // corrupt count ends in "unexpected end of file" instead of a multi-gigabyte allocation.
      mesh.vertices.reserve(static_cast<std::size_t>(std::min(n, kReserveLimit)));
      mesh.vertexRefs.reserve(static_cast<std::size_t>(std::min(n, kReserveLimit)));
      for (long long i = 0; i < n; ++i) {
        Eigen::Vector3d x;
        for (int k = 0; k < 3; ++k) {
          x[k] = tok.real("a vertex coordinate");
        }
        mesh.vertices.push_back(x);
        mesh.vertexRefs.push_back(static_cast<int>(tok.integer("a vertex reference")));
      }
      sawVertices = true;
    } else if (keyword == "Triangles" || keyword == "Tetrahedra") {
      if (!sawVertices) {
        tok.fail("section " + keyword + " before Vertices");
      }
      const long long n = tok.count(keyword.c_str(), keyword == "Triangles" ? 4 : 5);
      const long long nv = static_cast<long long>(mesh.vertices.size());
      for (long long i = 0; i < n; ++i) {
        if (keyword == "Triangles") {
          std::array<int, 3> t;
          for (int& v : t)
            v = tok.index(nv, "triangle vertex index");
          mesh.triangles.push_back(t);
          mesh.triangleRefs.push_back(static_cast<int>(tok.integer("a triangle reference")));
        } else {
          std::array<int, 4> t;
          for (int& v : t)
            v = tok.index(nv, "tetrahedron vertex index");
          mesh.tetrahedra.push_back(t);
          mesh.tetrahedronRefs.push_back(static_cast<int>(tok.integer("a tetrahedron reference")));
        }
      }
    } else if (keyword == "End") {
      break;
    } else {
      const int width = skippedSectionWidth(keyword);
      if (width < 0) {
        tok.fail("unsupported Medit keyword '" + keyword + "'");
      }
      const int perElement = width + (sectionHasReference(keyword) ? 1 : 0);
      const long long n = tok.count(keyword.c_str(), perElement);
      for (long long i = 0; i < n * perElement; ++i) {
        tok.integer("an integer");
      }
    }
  }
  if (!sawVertices) {
    throw InputError("Medit file '" + path + "' has no Vertices section");
  }
  return mesh;
}

void writeMedit(const std::string& path, const MeditMesh& mesh)
{
  AtomicFile file(path);
  writeMedit(file, mesh);
  file.commit();
}

void writeMedit(AtomicFile& file, const MeditMesh& mesh)
{
  std::FILE* out = file.file();
  std::fprintf(out, "MeshVersionFormatted 2\nDimension 3\nVertices\n%zu\n", mesh.vertices.size());
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i) {
    const int ref = i < mesh.vertexRefs.size() ? mesh.vertexRefs[i] : 0;
    std::fprintf(out,
                 "%.17g %.17g %.17g %d\n",
                 mesh.vertices[i].x(),
                 mesh.vertices[i].y(),
                 mesh.vertices[i].z(),
                 ref);
  }
  if (!mesh.triangles.empty()) {
    std::fprintf(out, "Triangles\n%zu\n", mesh.triangles.size());
    for (std::size_t i = 0; i < mesh.triangles.size(); ++i) {
      const auto& t = mesh.triangles[i];
      const int ref = i < mesh.triangleRefs.size() ? mesh.triangleRefs[i] : 0;
      std::fprintf(out, "%d %d %d %d\n", t[0] + 1, t[1] + 1, t[2] + 1, ref);
    }
  }
  std::fprintf(out, "Tetrahedra\n%zu\n", mesh.tetrahedra.size());
  for (std::size_t i = 0; i < mesh.tetrahedra.size(); ++i) {
    const auto& t = mesh.tetrahedra[i];
    const int ref = i < mesh.tetrahedronRefs.size() ? mesh.tetrahedronRefs[i] : 0;
    std::fprintf(out, "%d %d %d %d %d\n", t[0] + 1, t[1] + 1, t[2] + 1, t[3] + 1, ref);
  }
  std::fprintf(out, "End\n");
}
} // namespace mf
