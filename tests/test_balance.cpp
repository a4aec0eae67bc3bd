/// Load balance (serial parts): the remap of new METIS parts to ranks, the skewed slabs.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>

#include "mrmps/parallel/balance.hpp"

using namespace mrmps;

namespace {

/// A 40 x 30 cell grid; work grows with x and y so that parts differ in work.
struct Fixture {
  CellGrid g;
  std::vector<long> work;
  Fixture() {
    g.n = {40, 30, 1};
    work.resize(g.count());
    for (long c = 0; c < g.count(); ++c) work[c] = 1 + g.coords(c)[0] % 7 + g.coords(c)[1] % 5;
  }
  /// Four vertical slabs of `width` columns starting at `shift` (columns before it: slab 0).
  std::vector<int> slabs(long width, long shift, const std::vector<int>& label) const {
    std::vector<int> o(g.count());
    for (long c = 0; c < g.count(); ++c) {
      const long s = std::clamp((g.coords(c)[0] - shift) / width, 0L, 3L);
      o[c] = label[s];
    }
    return o;
  }
};

}  // namespace

// The same partition with its labels permuted maps back to the old labels: every cell stays.
TEST(Balance, RemapOfPermutedLabelsIsIdentity) {
  Fixture f;
  const std::vector<int> old = f.slabs(10, 0, {0, 1, 2, 3});
  std::vector<int> perm{0, 1, 2, 3};
  int tried = 0;
  do {
    std::vector<int> part(old.size());
    for (std::size_t c = 0; c < old.size(); ++c) part[c] = perm[old[c]];
    EXPECT_EQ(remap_to_overlap(old, part, f.work, 4), old) << "permutation " << tried;
    ++tried;
  } while (std::next_permutation(perm.begin(), perm.end()));
  EXPECT_EQ(tried, 24);
}

// Shifted slabs with reversed labels: the remap keeps as much work as the best of all 24
// relabellings (the optimum here), and more than keeping METIS's labels as they are.
TEST(Balance, RemapKeepsAtLeastTheNaiveMapping) {
  Fixture f;
  const std::vector<int> old = f.slabs(10, 0, {0, 1, 2, 3});
  const std::vector<int> part = f.slabs(10, 3, {3, 2, 1, 0});
  const std::vector<int> owner = remap_to_overlap(old, part, f.work, 4);
  const Overlap kept = partition_overlap(old, owner, f.work), naive = partition_overlap(old, part, f.work);
  long best = 0;
  std::vector<int> perm{0, 1, 2, 3};
  do {
    std::vector<int> o(part.size());
    for (std::size_t c = 0; c < part.size(); ++c) o[c] = perm[part[c]];
    best = std::max(best, partition_overlap(old, o, f.work).work);
  } while (std::next_permutation(perm.begin(), perm.end()));
  EXPECT_GE(kept.work, naive.work);
  EXPECT_GE(kept.cells, naive.cells);
  EXPECT_EQ(kept.work, best);
  // Each new slab is the old one shifted by 3 of its 10 columns: at least 70% of the cells stay.
  EXPECT_GE(kept.cells, long(0.7 * f.g.count()));
  // The remap only relabels: the work per rank (hence the imbalance) is that of the new parts.
  EXPECT_DOUBLE_EQ(partition_imbalance(owner, f.work, 4), partition_imbalance(part, f.work, 4));
}

// slabs_skewed: rank 0 holds (1 + 1/n)/2 of the work, up to one column of work.
TEST(Balance, SkewedSlabsPutMostWorkOnRankZero) {
  CellGrid g;
  g.n = {200, 10, 1};
  const std::vector<long> work(g.count(), 3);
  for (int n : {2, 4}) {
    const std::vector<int> owner = skewed_slab_owners(g, work, n);
    std::vector<long> per(n, 0);
    for (long c = 0; c < g.count(); ++c) per[owner[c]] += work[c];
    const double total = std::accumulate(per.begin(), per.end(), 0.0), column = 3.0 * 10;
    EXPECT_NEAR(per[0], 0.5 * (1 + 1.0 / n) * total, column) << n << " ranks";
    for (int r = 1; r < n; ++r) EXPECT_GT(per[r], 0) << n << " ranks";
    EXPECT_NEAR(partition_imbalance(owner, work, n), 0.5 * (n + 1), n * column / total);
  }
}
