#include "mfFrameGlyphs.h"

#include "mfError.h"

#include <Eigen/Dense>

#include <algorithm>
#include <utility>

namespace mf {
GlyphMesh frameGlyphs(const FrameGrid& frames,
                      int stride,
                      double scaleFactor,
                      const std::function<void(double)>& progress)
{
  const VoxelGrid& grid = frames.grid;
  double maxNorm = 0.0;
  for (std::size_t i = 0; i < frames.frames.size(); ++i) {
    if (frames.mask[i]) {
      maxNorm = std::max(maxNorm, frames.frames[i].colwise().norm().maxCoeff());
    }
  }
  if (maxNorm <= 0.0) {
    throw InputError("the frame field has no valid (unmasked, non-zero) frame");
  }
  const double sampleDistance = stride * grid.spacing.minCoeff();
  const double scale = scaleFactor * sampleDistance / maxNorm;

  // Corner c has bits (b0, b1, b2): centre + sum_i (b_i - 1/2) e_i. Faces as (axis, corners).
  // Each face is listed counter-clockwise seen from outside (outward normal for positive det F).
  static const int faces[6][5] = {{0, 0, 4, 6, 2},
                                  {0, 1, 3, 7, 5},
                                  {1, 0, 1, 5, 4},
                                  {1, 2, 6, 7, 3},
                                  {2, 0, 2, 3, 1},
                                  {2, 4, 5, 7, 6}};
  GlyphMesh mesh;
  for (int k = 0; k < grid.dims[2]; k += stride) {
    if (progress)
      progress(static_cast<double>(k) / grid.dims[2]);
    for (int j = 0; j < grid.dims[1]; j += stride) {
      for (int i = 0; i < grid.dims[0]; i += stride) {
        const long long id = voxelIndex(grid, i, j, k);
        if (!frames.mask[id]) {
          continue;
        }
        const Eigen::Matrix3d edges = scale * frames.frames[id];
        const Eigen::Vector3d centre = grid.centre(i, j, k);
        const long long base = static_cast<long long>(mesh.points.size());
        for (int c = 0; c < 8; ++c) {
          mesh.points.push_back(centre + edges * Eigen::Vector3d((c & 1) ? 0.5 : -0.5,
                                                                 (c & 2) ? 0.5 : -0.5,
                                                                 (c & 4) ? 0.5 : -0.5));
        }
        // Keep the faces outward-facing when F has negative determinant (a mirrored frame).
        const bool flip = edges.determinant() < 0.0;
        for (const auto& f : faces) {
          std::array<long long, 4> ids = {{base + f[1], base + f[2], base + f[3], base + f[4]}};
          if (flip) {
            std::swap(ids[1], ids[3]);
          }
          mesh.quads.push_back(ids);
          mesh.axis.push_back(static_cast<unsigned char>(f[0]));
        }
      }
    }
  }
  return mesh;
}
} // namespace mf
