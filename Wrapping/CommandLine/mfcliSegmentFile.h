#ifndef mfcliSegmentFile_h
#define mfcliSegmentFile_h
// The segment files of `walk` and `transport` (VTK-free, so that it can be fuzzed alone).
#include <Eigen/Core>

#include <string>
#include <vector>

namespace mfcli {
struct Segment
{
  Eigen::Vector3d q, p;
};

/// SEGS.txt: one segment per line, "x0 y0 z0 x1 y1 z1"; blank lines and lines starting with '#'
/// are skipped. Anything else (or a non-finite coordinate) is a Failure naming the line; so are
/// a path that is not a regular file and a file without any segment.
std::vector<Segment> readSegments(const std::string& path);
} // namespace mfcli

#endif
