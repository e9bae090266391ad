// Segment files shared by `walk` and `transport`.
#include "mfcliSegmentFile.h"

#include "mfcliError.h"

#include "mfAtomicFile.h"
#include "mfError.h"
#include "mfInputFile.h"

#include <fstream>
#include <sstream>

namespace mfcli {
/// SEGS.txt: one segment per line, "x0 y0 z0 x1 y1 z1"; blank lines and lines starting with '#'
/// are skipped. Anything else is an error naming the line.
std::vector<Segment> readSegments(const std::string& path)
{
  try {
    mf::requireRegularFile(path);
  } catch (const mf::InputError& e) {
    throw mfcli::Failure(e.what());
  }
  std::ifstream in(path);
  mf::protectInput(path);
  std::vector<Segment> segments;
  std::string line;
  int lineNumber = 0;
  while (std::getline(in, line)) {
    ++lineNumber;
    const std::size_t first = line.find_first_not_of(" \t\r");
    if (first == std::string::npos || line[first] == '#') {
      continue;
    }
    std::istringstream fields(line);
    double v[6];
    int count = 0;
    while (count < 6 && fields >> v[count]) {
      ++count;
    }
    std::string rest;
    if (count != 6 || (fields >> rest)) {
      std::ostringstream msg;
      msg << path << ":" << lineNumber << ": expected 6 numbers \"x0 y0 z0 x1 y1 z1\", got '"
          << line << "'";
      throw mfcli::Failure(msg.str());
    }
    Segment s{Eigen::Vector3d(v[0], v[1], v[2]), Eigen::Vector3d(v[3], v[4], v[5])};
    if (!s.q.allFinite() || !s.p.allFinite()) {
      std::ostringstream msg;
      msg << path << ":" << lineNumber << ": non-finite coordinate";
      throw mfcli::Failure(msg.str());
    }
    segments.push_back(s);
  }
  if (segments.empty()) {
    throw mfcli::Failure("'" + path + "' holds no segments (one \"x0 y0 z0 x1 y1 z1\" per line)");
  }
  return segments;
}
} // namespace mfcli
