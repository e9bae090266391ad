#ifndef mfcliSegments_h
#define mfcliSegments_h
// Segment files of the `walk` and `transport` subcommands.
#include "mfcli.h"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace mfcli {
struct Segment
{
  Eigen::Vector3d q, p;
};

/// SEGS.txt: one segment per line, "x0 y0 z0 x1 y1 z1"; blank lines and lines starting with '#'
/// are skipped. Anything else (or a non-finite coordinate) is a Failure naming the line.
std::vector<Segment> readSegments(const std::string& path);
} // namespace mfcli

#endif
