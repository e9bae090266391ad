#include "mfPredicates.h"

#include <mutex>

#ifndef TETLIBRARY
#define TETLIBRARY
#endif
#include <tetgen.h>

namespace mf {
namespace {
std::once_flag predicatesInitialized;
}

void initializePredicates()
{
  // noexact = 0 (exact arithmetic), nofilter = 1: no static filter, so the result is exact for
  // any coordinate range (the static filter would need the bounding box of every input).
  std::call_once(predicatesInitialized, [] { exactinit(0, 0, 1, 1.0, 1.0, 1.0); });
}

double orient3d(const Eigen::Vector3d& a,
                const Eigen::Vector3d& b,
                const Eigen::Vector3d& c,
                const Eigen::Vector3d& d)
{
  initializePredicates();
  // TetGen's orient3d takes non-const pointers but does not write through them.
  double pa[3] = {a.x(), a.y(), a.z()};
  double pb[3] = {b.x(), b.y(), b.z()};
  double pc[3] = {c.x(), c.y(), c.z()};
  double pd[3] = {d.x(), d.y(), d.z()};
  // Shewchuk: positive when d lies below the plane of a, b, c (seen counter-clockwise from above).
  return -::orient3d(pa, pb, pc, pd);
}

int orient3dSign(const Eigen::Vector3d& a,
                 const Eigen::Vector3d& b,
                 const Eigen::Vector3d& c,
                 const Eigen::Vector3d& d)
{
  const double o = orient3d(a, b, c, d);
  return (o > 0.0) - (o < 0.0);
}
} // namespace mf
