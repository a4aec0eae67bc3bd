/// Particle shifting (shifting.hpp): no shift on a regular lattice, a displaced particle is
/// shifted back towards its place, a surface particle only along the surface, the cap holds.
#include <gtest/gtest.h>

#include "lattice.hpp"
#include "mrmps/numerics/free_surface.hpp"
#include "mrmps/numerics/shifting.hpp"

using namespace mrmps;

namespace {

const double l0 = 0.01, dt = 1e-3;

struct Block {
  MpsModel m;
  Particles P;
  NeighborList nl;
  Block(int dim, int n, double speed) : m(test::model(dim, 2.1, dim == 2 ? 4.0 : 3.1)), P(test::lattice(dim, n, l0)) {
    for (auto& v : P.velocity) v = Vec3(speed, 0, 0);
  }
  void refresh(int dim, int n) {
    build_neighbor_list(P, test::grid_for(dim, n, l0, m.re_lap(l0)), m.re_lap_factor, nl);
    number_density(m, P, nl, P.number_density);
    detect_free_surface(m, FreeSurfaceSettings{}, P, nl);
  }
  std::size_t at(int n, int i, int j, int k = 0) const { return (static_cast<std::size_t>(k) * n + j) * n + i; }
};

}  // namespace

TEST(Shifting, RegularLatticeInteriorIsNotShifted) {
  for (int dim : {2, 3}) {
    const int n = dim == 2 ? 16 : 9;
    Block b(dim, n, 1.0);
    b.refresh(dim, n);
    std::vector<Vec3> dr;
    shifting_displacements(b.m, ShiftingSettings{}, b.P, b.nl, dt, dr);
    const std::size_t mid = dim == 2 ? b.at(n, n / 2, n / 2) : b.at(n, n / 2, n / 2, n / 2);
    ASSERT_FALSE(b.P.free_surface[mid]);
    EXPECT_LT(dr[mid].norm(), 1e-12 * l0) << dim << "D";
  }
}

TEST(Shifting, DisplacedParticleMovesBackTowardsItsSite) {
  const int n = 16;
  Block b(2, n, 1.0);
  const std::size_t i = b.at(n, n / 2, n / 2);
  const Vec3 site = b.P.position[i];
  b.P.position[i] += Vec3(0.2 * l0, 0.1 * l0, 0);  // towards its upper-right neighbours
  b.refresh(2, n);
  std::vector<Vec3> dr;
  shifting_displacements(b.m, ShiftingSettings{}, b.P, b.nl, dt, dr);
  const Vec3 back = site - b.P.position[i];
  EXPECT_GT(dr[i].dot(back), 0.9 * dr[i].norm() * back.norm());  // within 26 degrees of the way back
  EXPECT_LT(dr[i].norm(), back.norm());  // and not past it
}

TEST(Shifting, DisplacementScalesWithSpeedAndIsCapped) {
  const int n = 16;
  ShiftingSettings s;
  double previous = 0;
  for (double speed : {0.5, 1.0}) {
    Block b(2, n, speed);
    const std::size_t i = b.at(n, n / 2, n / 2);
    b.P.position[i] += Vec3(0.2 * l0, 0, 0);
    b.refresh(2, n);
    std::vector<Vec3> dr;
    shifting_displacements(b.m, s, b.P, b.nl, dt, dr);
    if (previous > 0) {
      EXPECT_NEAR(dr[i].norm(), 2 * previous, 1e-12 * l0);  // D = A L |V| dt
    }
    previous = dr[i].norm();
  }
  Block fast(2, n, 1e4);
  const std::size_t i = fast.at(n, n / 2, n / 2);
  fast.P.position[i] += Vec3(0.2 * l0, 0, 0);
  fast.refresh(2, n);
  std::vector<Vec3> dr;
  const ShiftStats st = shifting_displacements(fast.m, s, fast.P, fast.nl, dt, dr);
  EXPECT_NEAR(dr[i].norm(), s.limit * l0, 1e-12 * l0);
  EXPECT_NEAR(st.max_ratio, s.limit, 1e-12);
}

TEST(Shifting, SurfaceParticlesMoveOnlyAlongTheSurface) {
  const int n = 16;
  Block b(2, n, 1.0);
  const std::size_t top = b.at(n, n / 2, n - 1);
  b.P.position[top] += Vec3(0.2 * l0, 0, 0);  // crowded on its right, on the top row
  b.refresh(2, n);
  ASSERT_TRUE(b.P.free_surface[top]);
  std::vector<Vec3> dr;
  shifting_displacements(b.m, ShiftingSettings{}, b.P, b.nl, dt, dr);
  const Vec3 F = surface_vector(b.m, b.P, b.nl, top);
  EXPECT_GT(dr[top].norm(), 0);
  EXPECT_LT(std::abs(dr[top].dot(F)) / F.norm(), 1e-12 * l0);  // no part along the normal
  EXPECT_LT(dr[top].x(), 0);  // away from the crowded side
  ShiftingSettings none;
  none.tangential = false;
  shifting_displacements(b.m, none, b.P, b.nl, dt, dr);
  EXPECT_EQ(dr[top].norm(), 0);
}

TEST(Shifting, SprayIsNotShifted) {
  // Four particles in a square, one pushed towards another: a drop of spray, PND far below
  // half n0. Its concentration gradient is that of the missing neighbours; below
  // shifting.min_density 0.5 it is left where the flow puts it. With min_density 0 it moves.
  const int n = 2;
  Block b(2, n, 1.0);
  b.P.position[0] += Vec3(0.2 * l0, 0, 0);
  b.refresh(2, n);
  ASSERT_LT(b.P.number_density[0], 0.5 * b.m.at_re.n0);
  std::vector<Vec3> dr;
  ShiftingSettings dense;
  dense.min_density = 0.5;
  const ShiftStats st = shifting_displacements(b.m, dense, b.P, b.nl, dt, dr);
  EXPECT_EQ(st.moved, 0u);
  ShiftingSettings all;
  all.min_density = 0;
  shifting_displacements(b.m, all, b.P, b.nl, dt, dr);
  EXPECT_GT(dr[0].norm(), 0);
}
