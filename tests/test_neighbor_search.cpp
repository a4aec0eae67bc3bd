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

TEST(NeighborSearch, NearListHoldsThePairsWithinItsRadius) {
  const double l0 = 0.01, k = 4.0, k_near = 2.1;
  const Particles P = test::lattice(2, 20, l0, 0.1);
  NeighborList nl;
  build_neighbor_list(P, test::grid_for(2, 20, l0, k * l0), k, nl, k_near);
  std::size_t near_pairs = 0;
  for (std::size_t i = 0; i < P.n_owned; ++i) {
    EXPECT_EQ(std::vector<int32_t>(nl.begin(i), nl.end(i)), brute_force(P, i, k * l0)) << "particle " << i;
    EXPECT_EQ(std::vector<int32_t>(nl.begin(i, k_near), nl.end(i, k_near)), brute_force(P, i, k_near * l0))
        << "particle " << i;
    EXPECT_EQ(nl.begin(i, k), nl.begin(i)) << "a radius beyond the near list takes the full list";
    near_pairs += nl.end(i, k_near) - nl.begin(i, k_near);
  }
  EXPECT_LT(near_pairs, nl.index.size() / 2) << "the near list should be the smaller one";
}

TEST(NeighborSearch, OperatorsGiveTheSameSumsWithTheNearList) {
  // for_each_neighbor at kernel.re walks the near list: the same pairs in the same order, so
  // the PND is bitwise that of the full list.
  const double l0 = 0.01;
  const Particles P = test::lattice(2, 20, l0, 0.1);
  const MpsModel m = test::model(2, 2.1, 4.0);
  NeighborList full, with_near;
  const CellGrid g = test::grid_for(2, 20, l0, m.re_lap(l0));
  build_neighbor_list(P, g, m.re_lap_factor, full);
  build_neighbor_list(P, g, m.re_lap_factor, with_near, m.re_factor);
  std::vector<double> n_full, n_near;
  number_density(m, P, full, n_full);
  number_density(m, P, with_near, n_near);
  for (std::size_t i = 0; i < P.n_owned; ++i) EXPECT_EQ(n_full[i], n_near[i]) << "particle " << i;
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
