#include "mfOctreeEstimate.h"

#include <algorithm>
#include <cmath>

namespace mf {
namespace {
constexpr int kCriteria = 5; // the bits of OctreeCriteria::Criterion, Base first

// One counted tree: built with the criteria up to level `level`, before and after the balance,
// and the splits the criteria ask for at its deepest level's nodes (those refine would test next).
struct Counted
{
  long long nodes = 0;                      ///< after the balance
  long long unbalancedLeaves = 0;           ///< before the balance
  long long leaves = 0;                     ///< after the balance
  std::vector<long long> splits;            ///< per level, before the balance
  long long deepestNodes = 0;               ///< nodes of `level`, before the balance
  std::array<long long, kCriteria> fired{}; ///< per criterion, at those nodes
  long long firedAny = 0;                   ///< nodes of `level` any criterion splits
  long long firedRefining = 0;              ///< ... any criterion but the base
  long long insideLeaves = 0;               ///< after the balance, centre in input.mesh
};

Counted countTree(const std::array<double, 6>& box,
                  int level,
                  const OctreeRefinementOptions& options,
                  const OctreeRefinementInput& input,
                  const ParallelFor& pf)
{
  // Levels above the tree's finest level are never tested, so the node geometry and the
  // criteria's answers are those of the tree at the finest level, down to `level`.
  Octree tree(box, std::max(1, level));
  const OctreeCriteria criteria(tree, options, input);
  tree.refine([&](int n) { return criteria.firing(n, false) != 0; }, pf);
  Counted c;
  c.splits.assign(static_cast<std::size_t>(level) + 1, 0);
  std::vector<int> deepest;
  for (int n = 0; n < tree.nodeCount(); ++n) {
    const int l = tree.node(n).level;
    if (!tree.isLeaf(n))
      ++c.splits[static_cast<std::size_t>(l)];
    else if (l == level)
      deepest.push_back(n);
  }
  c.unbalancedLeaves = tree.nodeCount() - (tree.nodeCount() - 1) / 8;
  c.deepestNodes = static_cast<long long>(deepest.size());
  std::vector<unsigned> fired(deepest.size(), 0);
  BlockLoop(pf ? pf : threadParallelFor(), c.deepestNodes).run([&](long long b, long long e) {
    for (long long i = b; i < e; ++i)
      fired[static_cast<std::size_t>(i)] =
        criteria.firing(deepest[static_cast<std::size_t>(i)], true);
  });
  for (const unsigned f : fired) {
    for (int k = 0; k < kCriteria; ++k)
      c.fired[static_cast<std::size_t>(k)] += (f >> k) & 1u;
    c.firedAny += f != 0;
    c.firedRefining += (f & ~static_cast<unsigned>(OctreeCriteria::Base)) != 0;
  }
  tree.balance();
  c.nodes = tree.nodeCount();
  c.leaves = c.nodes - (c.nodes - 1) / 8;
  if (input.mesh) {
    std::vector<int> leaves;
    for (int n = 0; n < tree.nodeCount(); ++n)
      if (tree.isLeaf(n))
        leaves.push_back(n);
    std::vector<unsigned char> inside(leaves.size(), 0);
    BlockLoop(pf ? pf : threadParallelFor(), c.leaves).run([&](long long b, long long e) {
      for (long long i = b; i < e; ++i)
        inside[static_cast<std::size_t>(i)] =
          input.mesh->findTet(tree.centre(leaves[static_cast<std::size_t>(i)])) >= 0;
    });
    c.insideLeaves = std::count(inside.begin(), inside.end(), 1);
  } else {
    c.insideLeaves = c.leaves;
  }
  return c;
}

// The level below which criterion k may split (the options' level; the base: minimumLevel).
int criterionLevel(int k, const OctreeRefinementOptions& o, bool singularPoints)
{
  switch (k) {
    case 0:
      return o.minimumLevel;
    case 1:
      return o.boundaryLevel;
    case 2:
      return o.metricLevel;
    case 3:
      return o.holonomyLevel;
    default:
      return singularPoints ? o.singularLevel : -1;
  }
}
} // namespace

OctreeLeafEstimate estimateOctreeLeaves(const std::array<double, 6>& box,
                                        int maxLevel,
                                        const OctreeRefinementOptions& options,
                                        const OctreeRefinementInput& input,
                                        long long nodeBudget,
                                        const ParallelFor& parallelFor)
{
  Octree(box, maxLevel); // validates the box and the level
  const ParallelFor pf = parallelFor ? parallelFor : threadParallelFor();
  // Count level by level while the next level's nodes (8 per split asked for) fit the budget.
  Counted previous, counted = countTree(box, 1, options, input, pf);
  int level = 1;
  while (level < maxLevel &&
         static_cast<double>(counted.nodes) + 8.0 * static_cast<double>(counted.firedAny) <=
           static_cast<double>(nodeBudget)) {
    previous = counted;
    counted = countTree(box, ++level, options, input, pf);
  }
  OctreeLeafEstimate out;
  out.countedLevel = level;
  out.countedLeaves = counted.leaves;
  out.insideShare = static_cast<double>(counted.insideLeaves) / static_cast<double>(counted.leaves);
  out.levelSplits.assign(static_cast<std::size_t>(maxLevel), 0.0);
  for (int l = 0; l < level; ++l)
    out.levelSplits[static_cast<std::size_t>(l)] =
      static_cast<double>(counted.splits[static_cast<std::size_t>(l)]);
  if (level == maxLevel) {
    out.leaves = static_cast<double>(counted.leaves);
    return out;
  }

  // Growth per level of each criterion's splits (see the header): the ratio at the last two
  // counted levels, or the factor of the set it refines where the level before had none.
  const bool points = !options.singularPoints.empty();
  std::array<double, kCriteria> growth{{8.0, 4.0, 8.0, 8.0, 2.0}};
  for (const int k : {1, 2, 3, 4}) {
    const double now = static_cast<double>(counted.fired[static_cast<std::size_t>(k)]);
    const double before = static_cast<double>(previous.fired[static_cast<std::size_t>(k)]);
    if (before > 0)
      growth[static_cast<std::size_t>(k)] = std::min(8.0, now / before);
  }
  // Nodes several refining criteria split count once: the share at the deepest counted level.
  double sumRefining = 0;
  for (int k = 1; k < kCriteria; ++k)
    sumRefining += static_cast<double>(counted.fired[static_cast<std::size_t>(k)]);
  const double overlap =
    sumRefining > 0 ? static_cast<double>(counted.firedRefining) / sumRefining : 1.0;

  std::array<double, kCriteria> split;
  for (int k = 0; k < kCriteria; ++k)
    split[static_cast<std::size_t>(k)] =
      static_cast<double>(counted.fired[static_cast<std::size_t>(k)]);
  double nodes = static_cast<double>(counted.deepestNodes);
  double added = 0; // splits at levels >= the counted level
  for (int l = level; l < maxLevel; ++l) {
    double s = static_cast<double>(counted.firedAny);
    if (l > level) {
      double refining = 0;
      for (int k = 1; k < kCriteria; ++k) {
        double& sk = split[static_cast<std::size_t>(k)];
        sk = l < criterionLevel(k, options, points) ? sk * growth[static_cast<std::size_t>(k)] : 0;
        refining += sk;
      }
      s = l < options.minimumLevel ? nodes : std::min(nodes, overlap * refining);
    }
    out.levelSplits[static_cast<std::size_t>(l)] = s;
    added += s;
    nodes = 8 * s;
  }
  // The balance adds splits in proportion, as in the counted tree.
  const double balance =
    counted.unbalancedLeaves > 1
      ? static_cast<double>(counted.leaves - 1) / static_cast<double>(counted.unbalancedLeaves - 1)
      : 1.0;
  out.leaves = static_cast<double>(counted.leaves) + 7.0 * balance * added;
  return out;
}
} // namespace mf
