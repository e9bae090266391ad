#ifndef mfFrameGlyphs_h
#define mfFrameGlyphs_h
// Box glyphs of a frame field: one parallelepiped per sampled node with edges along the frame
// vectors, scaled so that the longest frame vector of the field spans scaleFactor of the sample
// distance (stride times the smallest spacing). Relative sizes, the metric's hex sizes, stay
// visible. Nodes outside the mask get no glyph.
#include "mfFrameGrid.h"

#include <Eigen/Core>

#include <array>
#include <functional>
#include <vector>

namespace mf {
/// Quadrilaterals with shared corner points.
struct GlyphMesh
{
  std::vector<Eigen::Vector3d> points;
  std::vector<std::array<long long, 4>> quads; ///< counter-clockwise seen from outside
  std::vector<unsigned char> axis;             ///< per quad: the frame vector (0, 1, 2) it faces
};

/// Glyphs of every stride-th node along each axis (stride >= 1), 8 corners and 6 quads each.
/// progress(fraction) is called once per sampled layer of the grid. Throws mf::InputError when
/// no node holds a non-zero frame.
GlyphMesh frameGlyphs(const FrameGrid& frames,
                      int stride,
                      double scaleFactor,
                      const std::function<void(double)>& progress = nullptr);
} // namespace mf

#endif
