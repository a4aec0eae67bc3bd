/// Neighbour lists (neighbor_search.hpp): the same pairs as a brute-force search, and storage
/// that survives a rebuild with a few more particles (each reallocation raised the peak RSS:
/// docs/performance.md, "Memory").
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

TEST(NeighborSearch, DummiesFluidOnlyKeepTheirFluidNeighboursAndNothingElseChanges) {
  // A perturbed 2D lattice whose left 6 columns are solids (dummies, then a wall column) and
  // whose top rows are empty of fluid: with dummies_fluid_only a dummy's lists are its full
  // lists without the solids (order kept), dry dummies' are empty, and every other list is
  // the full one.
  const double l0 = 0.01, k = 4.0, k_near = 2.1;
  Particles P = test::lattice(2, 20, l0, 0.1);
  for (std::size_t i = 0; i < P.n_owned; ++i) {
    const double x = P.position[i][0], y = P.position[i][1];
    if (x < 4.5 * l0) P.kind[i] = kDummy;
    else if (x < 5.5 * l0) P.kind[i] = kWall;
    else if (y > 14.5 * l0) P.kind[i] = kDummy;  // a solid lid: dummies far from any fluid
  }
  const CellGrid g = test::grid_for(2, 20, l0, k * l0 / 2);
  NeighborList full, step;
  build_neighbor_list(P, g, k, full, k_near);
  build_neighbor_list(P, g, k, step, k_near, true);
  auto fluid_of = [&](const int32_t* b, const int32_t* e) {
    std::vector<int32_t> v;
    for (const int32_t* it = b; it != e; ++it)
      if (P.kind[*it] == kFluid) v.push_back(*it);
    return v;
  };
  int dry = 0, wet = 0;
  for (std::size_t i = 0; i < P.n_owned; ++i) {
    const std::vector<int32_t> s(step.begin(i), step.end(i)), sn(step.begin(i, k_near), step.end(i, k_near));
    if (is_dummy(P.kind[i])) {
      EXPECT_EQ(s, fluid_of(full.begin(i), full.end(i))) << "dummy " << i;
      EXPECT_EQ(sn, fluid_of(full.begin(i, k_near), full.end(i, k_near))) << "dummy " << i;
      dry += s.empty();
      wet += !s.empty();
    } else {
      EXPECT_EQ(s, std::vector<int32_t>(full.begin(i), full.end(i))) << "particle " << i;
      EXPECT_EQ(sn, std::vector<int32_t>(full.begin(i, k_near), full.end(i, k_near))) << "particle " << i;
    }
  }
  EXPECT_GT(dry, 0);
  EXPECT_GT(wet, 0);
  EXPECT_LT(step.visited, full.visited) << "dry cells should not be visited";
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
