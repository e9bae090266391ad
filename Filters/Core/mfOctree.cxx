#include "mfOctree.h"

#include "mfError.h"
#include "mfRotationCoefficients.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace mf {
Octree::Octree(const std::array<double, 6>& box, int maxLevel) : Box(box), MaxLevel(maxLevel)
{
  if (maxLevel < 1 || maxLevel > 15) {
    throw InputError("octree: the finest level must be in [1, 15] (depth 0 .. 14), got " +
                     std::to_string(maxLevel));
  }
  for (int a = 0; a < 3; ++a) {
    const double e = box[2 * a + 1] - box[2 * a];
    if (!std::isfinite(box[2 * a]) || !std::isfinite(box[2 * a + 1]) || !(e > 0)) {
      std::ostringstream msg;
      msg << "octree: the box must be finite with a positive extent on every axis; axis " << a
          << " is [" << box[2 * a] << ", " << box[2 * a + 1] << "]";
      throw InputError(msg.str());
    }
  }
  this->Nodes.emplace_back();
}

VoxelGrid Octree::levelGrid(int level) const
{
  const int n = 1 << level;
  return voxelGridOverBox(this->Box, {{n, n, n}});
}

Eigen::Vector3d Octree::cellSize(int level) const
{
  const double n = static_cast<double>(1 << level);
  return Eigen::Vector3d((this->Box[1] - this->Box[0]) / n,
                         (this->Box[3] - this->Box[2]) / n,
                         (this->Box[5] - this->Box[4]) / n);
}

Eigen::Vector3d Octree::centre(int n) const
{
  const OctreeNode& d = this->node(n);
  return this->levelGrid(d.level).centre(d.ijk[0], d.ijk[1], d.ijk[2]);
}

void Octree::split(int n)
{
  if (n < 0 || n >= this->nodeCount() || !this->isLeaf(n) ||
      this->node(n).level >= this->MaxLevel) {
    throw InputError("octree: node " + std::to_string(n) +
                     " is not a leaf below the finest level and cannot be split");
  }
  const int first = static_cast<int>(this->Nodes.size());
  const OctreeNode parent = this->Nodes[static_cast<std::size_t>(n)];
  for (int o = 0; o < 8; ++o) {
    OctreeNode c;
    c.level = parent.level + 1;
    c.parent = n;
    for (int a = 0; a < 3; ++a)
      c.ijk[a] = 2 * parent.ijk[a] + ((o >> a) & 1);
    this->Nodes.push_back(c);
  }
  this->Nodes[static_cast<std::size_t>(n)].child = first;
}

void Octree::refine(const std::function<bool(int)>& wants, const ParallelFor& parallelFor)
{
  const ParallelFor pf = parallelFor ? parallelFor : threadParallelFor();
  std::vector<int> current;
  for (int n = 0; n < this->nodeCount(); ++n) {
    if (this->isLeaf(n) && this->node(n).level < this->MaxLevel)
      current.push_back(n);
  }
  // Leaves of all levels are tested together at first; their children form the next round.
  while (!current.empty()) {
    std::vector<unsigned char> want(current.size(), 0);
    BlockLoop blocks(pf, static_cast<long long>(current.size()));
    blocks.run([&](long long b, long long e) {
      for (long long i = b; i < e; ++i)
        want[static_cast<std::size_t>(i)] = wants(current[static_cast<std::size_t>(i)]) ? 1 : 0;
    });
    std::vector<int> next;
    for (std::size_t i = 0; i < current.size(); ++i) {
      if (!want[i])
        continue;
      this->split(current[i]);
      const int c = this->node(current[i]).child;
      if (this->node(c).level < this->MaxLevel) {
        for (int o = 0; o < 8; ++o)
          next.push_back(c + o);
      }
    }
    current.swap(next);
  }
}

int Octree::find(int level, const std::array<int, 3>& ijk, int cutLevel) const
{
  return this->findFrom(0, level, ijk, cutLevel);
}

int Octree::findFrom(int start, int level, const std::array<int, 3>& ijk, int cutLevel) const
{
  const int n = 1 << level;
  for (int a = 0; a < 3; ++a) {
    if (ijk[a] < 0 || ijk[a] >= n)
      return -1;
  }
  // Up to an ancestor no deeper than the cut that contains the target (the root contains every
  // valid one); below it the path is the one from the root.
  const int stop = std::max(0, std::min(level, cutLevel));
  int node = start;
  for (;;) {
    const OctreeNode& d = this->Nodes[static_cast<std::size_t>(node)];
    if (d.level <= stop) {
      const int shift = level - d.level;
      if ((ijk[0] >> shift) == d.ijk[0] && (ijk[1] >> shift) == d.ijk[1] &&
          (ijk[2] >> shift) == d.ijk[2])
        break;
    }
    node = d.parent;
  }
  while (true) {
    const OctreeNode& d = this->Nodes[static_cast<std::size_t>(node)];
    if (d.child < 0 || d.level >= stop)
      return node;
    const int shift = level - d.level - 1;
    const int o =
      ((ijk[0] >> shift) & 1) | (((ijk[1] >> shift) & 1) << 1) | (((ijk[2] >> shift) & 1) << 2);
    node = d.child + o;
  }
}

int Octree::locateCell(const std::array<int, 3>& cell, int cutLevel) const
{
  return this->find(this->MaxLevel, cell, cutLevel);
}

void Octree::balance()
{
  // A leaf of level l needs every face neighbour region of level l - 1 to be a node (not inside a
  // coarser leaf). Going from the finest level down, splits create leaves of lower levels only,
  // which their own level's sweep then checks.
  for (int l = this->MaxLevel; l >= 2; --l) {
    std::vector<int> atLevel;
    for (int n = 0; n < this->nodeCount(); ++n) {
      if (this->isLeaf(n) && this->node(n).level == l)
        atLevel.push_back(n);
    }
    for (const int n : atLevel) {
      for (int a = 0; a < 3; ++a)
        for (int s = -1; s <= 1; s += 2) {
          std::array<int, 3> nb = this->node(n).ijk;
          nb[a] += s;
          int m = this->find(l, nb, l);
          while (m >= 0 && this->node(m).level < l - 1) {
            this->split(m);
            m = this->find(l, nb, l);
          }
        }
    }
  }
}

OctreeLeaves octreeLeaves(const Octree& tree, int cutLevel)
{
  OctreeLeaves out;
  out.cutLevel = cutLevel;
  out.leafOfNode.assign(static_cast<std::size_t>(tree.nodeCount()), -1);
  std::vector<int> stack{0};
  while (!stack.empty()) {
    const int n = stack.back();
    stack.pop_back();
    const OctreeNode& d = tree.node(n);
    if (d.child < 0 || d.level >= cutLevel) {
      out.leafOfNode[static_cast<std::size_t>(n)] = static_cast<int>(out.nodes.size());
      out.nodes.push_back(n);
      out.finestLevel = std::max(out.finestLevel, d.level);
      continue;
    }
    for (int o = 7; o >= 0; --o)
      stack.push_back(d.child + o);
  }
  return out;
}

std::vector<OctreeFace> octreeFaces(const Octree& tree, const OctreeLeaves& leaves)
{
  std::vector<OctreeFace> faces;
  for (int leaf = 0; leaf < static_cast<int>(leaves.size()); ++leaf) {
    const OctreeNode& d = tree.node(leaves.nodes[static_cast<std::size_t>(leaf)]);
    const Eigen::Vector3d h = tree.cellSize(d.level);
    for (int a = 0; a < 3; ++a)
      for (int s = -1; s <= 1; s += 2) {
        std::array<int, 3> nb = d.ijk;
        nb[a] += s;
        const int m = tree.find(d.level, nb, leaves.cutLevel);
        if (m < 0)
          continue;
        const int other = leaves.leafOfNode[static_cast<std::size_t>(m)];
        if (other < 0)
          continue; // finer neighbours: they record the faces
        const int ml = tree.node(m).level;
        if (ml == d.level && s < 0)
          continue; // a same-level pair is recorded from its lower leaf
        OctreeFace f;
        f.axis = a;
        f.lower = s > 0 ? leaf : other;
        f.upper = s > 0 ? other : leaf;
        f.area = h[(a + 1) % 3] * h[(a + 2) % 3];
        f.distance = 0.5 * (h[a] + tree.cellSize(ml)[a]);
        faces.push_back(f);
      }
  }
  return faces;
}

int maxFaceLevelJump(const Octree& tree,
                     const OctreeLeaves& leaves,
                     const std::vector<OctreeFace>& faces)
{
  int worst = 0;
  for (const OctreeFace& f : faces) {
    const int a = tree.node(leaves.nodes[static_cast<std::size_t>(f.lower)]).level;
    const int b = tree.node(leaves.nodes[static_cast<std::size_t>(f.upper)]).level;
    worst = std::max(worst, std::abs(a - b));
  }
  return worst;
}

std::vector<int> resampleOctreeLeaves(const Octree& tree, const OctreeLeaves& leaves, int level)
{
  if (level < 0 || level > 15)
    throw InputError("octree: resampling level must be in [0, 15], got " + std::to_string(level));
  const int m = tree.maxLevel();
  const long long n = 1LL << level;
  std::vector<int> out(static_cast<std::size_t>(n * n * n), -1);
  for (long long k = 0; k < n; ++k)
    for (long long j = 0; j < n; ++j)
      for (long long i = 0; i < n; ++i) {
        std::array<int, 3> cell;
        const long long ijk[3] = {i, j, k};
        for (int a = 0; a < 3; ++a) {
          cell[a] = level <= m
                      ? static_cast<int>((ijk[a] << (m - level)) + ((1LL << (m - level)) >> 1))
                      : static_cast<int>(ijk[a] >> (level - m));
        }
        const int node = tree.locateCell(cell, leaves.cutLevel);
        out[static_cast<std::size_t>(i + n * (j + n * k))] =
          leaves.leafOfNode[static_cast<std::size_t>(node)];
      }
  return out;
}
} // namespace mf
