/// Free-surface detection (Eqs 14-15 with the PND rule): a lattice block flags exactly
/// its outer layer, corners included.
#include <gtest/gtest.h>

#include "lattice.hpp"
#include "mrmps/free_surface.hpp"

#include <algorithm>
#include <cmath>

using namespace mrmps;

namespace {

void check_block(int dim, int n) {
  const double l0 = 0.01;
  const MpsModel m = test::model(dim, 2.1, dim == 2 ? 4.0 : 3.1);
  Particles P = test::lattice(dim, n, l0);
  NeighborList nl;
  build_neighbor_list(P, test::grid_for(dim, n, l0, m.re_lap(l0)), m.re_lap_factor, nl);
  number_density(m, P, nl, P.number_density);
  const std::size_t count = detect_free_surface(m, SurfaceRule{}, P, nl);
  std::size_t outer = 0;
  for (std::size_t i = 0; i < P.n_owned; ++i) {
    bool on_edge = false;
    for (int d = 0; d < dim; ++d) {
      const long k = std::lround(P.position[i][d] / l0);
      on_edge = on_edge || k == 0 || k == n - 1;
    }
    outer += on_edge;
    EXPECT_EQ(static_cast<bool>(P.free_surface[i]), on_edge)
        << dim << "D particle at " << P.position[i].transpose() << " n/n0 " << P.number_density[i] / m.at_re.n0;
  }
  EXPECT_EQ(count, outer);
}

}  // namespace

TEST(FreeSurface, Block2DFlagsExactlyOuterLayer) { check_block(2, 16); }
TEST(FreeSurface, Block3DFlagsExactlyOuterLayer) { check_block(3, 9); }

TEST(FreeSurface, FlatSurfaceParticleHasF0) {
  // |F| of Eq 14 on a flat lattice surface equals |F|0 of the lattice constants.
  const double l0 = 0.01;
  const int n = 16;
  const MpsModel m = test::model(2, 2.1, 4.0);
  Particles P = test::lattice(2, n, l0);
  NeighborList nl;
  build_neighbor_list(P, test::grid_for(2, n, l0, m.re_lap(l0)), m.re_lap_factor, nl);
  const std::size_t top_middle = (n - 1) * n + n / 2;
  EXPECT_NEAR(surface_vector(m, P, nl, top_middle).norm(), m.at_re.surface_F0, 1e-12);
}

TEST(FreeSurface, HydrostaticSurfacePressureFollowsTheFaceDirection) {
  // free_surface.pressure: hydrostatic. On a lattice block under gravity -y, a particle of
  // the top face gets rho |g| L / 2 (its F of Eq 14 points up by symmetry), one of a side or
  // the bottom face 0, the top corners rho |g| L / 2 cos 45 deg; interior particles keep theirs.
  const double l0 = 0.01;
  const int n = 16;
  CaseParams c;
  c.dim = 2;
  c.re_factor = 2.1;
  c.re_lap_factor = 4.0;
  c.gravity = Vec3(0, -9.81, 0);
  const MpsModel m = MpsModel::from_case(c);
  Particles P = test::lattice(2, n, l0);
  NeighborList nl;
  build_neighbor_list(P, test::grid_for(2, n, l0, m.re_lap(l0)), m.re_lap_factor, nl);
  number_density(m, P, nl, P.number_density);
  detect_free_surface(m, SurfaceRule{}, P, nl);
  std::fill(P.pressure.begin(), P.pressure.end(), 123.0);
  set_surface_pressures(m, P, nl);
  const double half_layer = 1000.0 * 9.81 * l0 / 2;
  const auto at = [&](int i, int j) { return P.pressure[j * n + i]; };
  EXPECT_NEAR(at(n / 2, n - 1), half_layer, 1e-12 * half_layer);           // top face
  EXPECT_NEAR(at(0, n - 1), half_layer / std::sqrt(2.0), 1e-12 * half_layer);  // top corners
  EXPECT_NEAR(at(n - 1, n - 1), half_layer / std::sqrt(2.0), 1e-12 * half_layer);
  EXPECT_NEAR(at(0, n / 2), 0.0, 1e-12 * half_layer);  // side faces (F up to round-off horizontal)
  EXPECT_NEAR(at(n - 1, n / 2), 0.0, 1e-12 * half_layer);
  EXPECT_EQ(at(n / 2, 0), 0.0);  // bottom face: F points down
  EXPECT_EQ(at(n / 2, n / 2), 123.0);  // interior: not a surface particle
}
