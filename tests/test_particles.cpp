/// The list of particle fields (Particles::fields): every operation that copies, moves or
/// drops particles carries every state field, and only those.
#include <gtest/gtest.h>

#include <numeric>

#include "mrmps/numerics/cell_grid.hpp"
#include "mrmps/numerics/particles.hpp"

using namespace mrmps;

namespace {

/// n particles whose every field holds values that tell them apart (state and the rest).
Particles distinct(std::size_t n) {
  Particles P;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = static_cast<double>(i);
    P.push_back(Vec3(x, 2 * x, 3 * x), Vec3(-x, 0.5, x), 10 + x, static_cast<int32_t>(i % 5), 0.01 * (1 + i % 3),
                static_cast<int64_t>(100 + i));
    P.number_density.back() = 7 + x;
    P.free_surface.back() = static_cast<uint8_t>(i % 2);
    P.ppe_row.back() = static_cast<int64_t>(i);
  }
  P.n_owned = n;
  return P;
}

/// True when particle a of A and b of B agree in every field of `role`.
bool same_fields(const Particles& A, std::size_t a, const Particles& B, std::size_t b, FieldRole role) {
  bool same = true;
  Particles::fields(A, role, [&](const char* name, const auto& va) {
    Particles::fields(B, role, [&](const char* other, const auto& vb) {
      if constexpr (std::is_same_v<decltype(va), decltype(vb)>)
        if (std::string(name) == other) same = same && va[a] == vb[b];
    });
  });
  return same;
}

}  // namespace

TEST(Particles, StateBytesIsTheSumOfTheStateFields) {
  // position, velocity (3 doubles each), pressure, size (double), kind (int32), id (int64).
  EXPECT_EQ(Particles::state_bytes(), 2 * 24u + 2 * 8u + 4u + 8u);
}

TEST(Particles, PackAndPushCarryEveryStateFieldAndResetTheRest) {
  const Particles A = distinct(6);
  Particles B;
  std::vector<char> rec(Particles::state_bytes());
  for (std::size_t i : {4u, 1u}) {
    A.pack_state(i, rec.data());
    B.push_state(rec.data());
  }
  ASSERT_EQ(B.size_all(), 2u);
  EXPECT_TRUE(same_fields(A, 4, B, 0, FieldRole::kState));
  EXPECT_TRUE(same_fields(A, 1, B, 1, FieldRole::kState));
  // Derived and scratch fields are not carried: they take their new-entry values.
  EXPECT_EQ(B.number_density[0], 0.0);
  EXPECT_EQ(B.free_surface[1], 0);
  EXPECT_EQ(B.ppe_row[0], -1);
}

TEST(Particles, PermuteAndKeepMoveTheStateTogether) {
  const Particles A = distinct(7);
  Particles B = A;
  std::vector<std::size_t> order(7);
  std::iota(order.rbegin(), order.rend(), 0);  // reversed
  B.permute_owned(order);
  for (std::size_t k = 0; k < 7; ++k) EXPECT_TRUE(same_fields(B, k, A, 6 - k, FieldRole::kState)) << k;
  std::vector<char> keep{1, 0, 0, 1, 1, 0, 1};
  B.keep_owned(keep);
  ASSERT_EQ(B.n_owned, 4u);
  ASSERT_EQ(B.size_all(), 4u);
  const std::size_t kept[] = {0, 3, 4, 6};
  for (std::size_t k = 0; k < 4; ++k) EXPECT_TRUE(same_fields(B, k, A, 6 - kept[k], FieldRole::kState)) << k;
}

TEST(Particles, PushCopyDuplicatesTheState) {
  Particles A = distinct(3);
  A.push_copy(1);
  ASSERT_EQ(A.size_all(), 4u);
  EXPECT_TRUE(same_fields(A, 3, A, 1, FieldRole::kState));
  EXPECT_EQ(A.ppe_row[3], -1);
}

TEST(Particles, CellOrderSortsByCellStably) {
  CellGrid g;
  g.dim = 2;
  g.h = 1;
  g.n = {3, 2, 1};
  Particles P;
  const double xs[][2] = {{2.5, 0.5}, {0.5, 0.5}, {0.5, 1.5}, {0.2, 0.2}, {2.5, 1.5}};
  for (int i = 0; i < 5; ++i) P.push_back(Vec3(xs[i][0], xs[i][1], 0), Vec3::Zero(), 0, kFluid, 0.1, i);
  P.n_owned = 5;
  // Cells: 2, 0, 3, 0, 5 -> order 1, 3 (cell 0, stable), 0 (cell 2), 2 (cell 3), 4 (cell 5).
  EXPECT_EQ(cell_order(g, P), (std::vector<std::size_t>{1, 3, 0, 2, 4}));
}
