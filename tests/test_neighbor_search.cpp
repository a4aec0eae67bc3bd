/// Neighbour lists (neighbor_search.hpp): the same pairs as a brute-force search, and storage
/// that survives a rebuild with a few more particles (each reallocation raised the peak RSS:
/// docs/performance.md, "Session 7: memory").
#include <gtest/gtest.h>

#include <algorithm>

#include "lattice.hpp"

namespace mrmps {
namespace {

/// Every j != i within the pair radius, by brute force, sorted by index.
std::vector<int32_t> brute_force(const Particles& P, std::size_t i, double re) {
  std::vector<int32_t> out;
  for (std::size_t j = 0; j < P.size_all(); ++j)
    if (j != i && (P.position[j] - P.position[i]).squaredNorm() < re * re) out.push_back(static_cast<int32_t>(j));
  return out;
}

TEST(NeighborSearch, SamePairsAsBruteForceOnAPerturbedLattice) {
  const double l0 = 0.01, k = 4.0;
  const Particles P = test::lattice(2, 20, l0, 0.1);
  NeighborList nl;
  build_neighbor_list(P, test::grid_for(2, 20, l0, k * l0), k, nl);
  for (std::size_t i = 0; i < P.n_owned; ++i)
    EXPECT_EQ(std::vector<int32_t>(nl.begin(i), nl.end(i)), brute_force(P, i, k * l0)) << "particle " << i;
}

TEST(NeighborSearch, RebuildWithMoreParticlesKeepsTheStorage) {
  // 900 particles, then a row of 30 more (3%): the second build must fit the first's room.
  const double l0 = 0.01, k = 4.0;
  const CellGrid g = test::grid_for(2, 31, l0, k * l0);
  Particles P = test::lattice(2, 30, l0);
  NeighborList nl;
  build_neighbor_list(P, g, k, nl);
  const int32_t* storage = nl.index.data();
  for (int i = 0; i < 30; ++i) P.push_back(Vec3(i * l0, 30 * l0, 0), Vec3::Zero(), 0.0, kFluid, l0, 900 + i);
  P.n_owned = P.size_all();
  build_neighbor_list(P, g, k, nl);
  EXPECT_EQ(nl.index.data(), storage) << "the list was reallocated for 3% more particles";
  NeighborList fresh;
  build_neighbor_list(P, g, k, fresh);
  EXPECT_EQ(nl.offset, fresh.offset);
  EXPECT_EQ(nl.index, fresh.index);
}

}  // namespace
}  // namespace mrmps
