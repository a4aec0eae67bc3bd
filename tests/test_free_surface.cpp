/// Free-surface detection (Eqs 14-15 with the PND rule): a lattice block flags exactly
/// its outer layer, corners included.
#include <gtest/gtest.h>

#include "lattice.hpp"
#include "mrmps/numerics/free_surface.hpp"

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
  const std::size_t count = detect_free_surface(m, FreeSurfaceSettings{}, P, nl);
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
  const MpsModel m(2, FluidSettings{}, KernelSettings{2.1, 4.0}, GradientSettings{}, FreeSurfaceSettings{});
  Particles P = test::lattice(2, n, l0);
  NeighborList nl;
  build_neighbor_list(P, test::grid_for(2, n, l0, m.re_lap(l0)), m.re_lap_factor, nl);
  number_density(m, P, nl, P.number_density);
  detect_free_surface(m, FreeSurfaceSettings{}, P, nl);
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

namespace {

/// 3D water at rest in the corner of two walls (x < 0 and y < 0: 1 wall + 2 dummy layers each,
/// rising 4 l0 above the water), l0 = 0.01, surface row at k = 6: flags and surface pressure of
/// the fluid particle at the top of the vertical edge, next to both walls.
struct EdgeCorner {
  bool flagged;
  double pressure;
};

EdgeCorner edge_corner(bool dry_walls_air) {
  const double l0 = 0.01, rho = 1000, g = 9.81;
  FreeSurfaceSettings rule;
  rule.dry_walls_air = dry_walls_air;
  const MpsModel m(3, FluidSettings::for_dimension(3), KernelSettings{2.4, 3.1}, GradientSettings{}, rule);
  const int n = 10, surface = 6, top = surface + 4;
  const double zs = (surface + 0.5) * l0;  // the water's surface, half a layer above the top row
  Particles P;
  int64_t id = 0;
  std::size_t corner = 0;
  for (int k = 0; k <= top; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const int layer = 3 - std::min(std::min(i, j), 3);  // 3, 2: dummy; 1: wall; 0: fluid
        const int32_t kind = layer >= 2 ? kDummy : layer == 1 ? kWall : kFluid;
        if (kind == kFluid && k > surface) continue;  // air above the water
        const Vec3 x(i * l0, j * l0, k * l0);
        if (kind == kFluid && i == 3 && j == 3 && k == surface) corner = P.size_all();
        P.push_back(x, Vec3::Zero(), std::max(0.0, rho * g * (zs - x[2])), kind, l0, id++);
      }
  P.n_owned = P.size_all();
  NeighborList nl;
  build_neighbor_list(P, test::grid_for(3, top + 1, l0, m.re_lap(l0)), m.re_lap_factor, nl);
  number_density(m, P, nl, P.number_density);
  detect_free_surface(m, FreeSurfaceSettings{}, P, nl);
  set_surface_pressures(m, P, nl);
  return {P.free_surface[corner] != 0, P.pressure[corner]};
}

}  // namespace

TEST(FreeSurface, DryWallsAsAirFlagTheTopOfAWallEdge) {
  // free_surface.dry_walls: air (docs/numerics.md, "Surface level"). At the top of a vertical
  // edge, the dry walls above on two sides fill enough of the particle's upper half that |F|
  // stays under alpha |F|0 (n = 0.84 n0, between pnd_low and pnd_high): not flagged, it was a
  // PPE unknown with a 15% PND deficit and rose off the water. Seen as air, they leave the
  // particle's neighbourhood complete below and empty above: flagged, F straight up, so it
  // takes the full half layer rho g L / 2.
  const EdgeCorner air = edge_corner(true), solid = edge_corner(false);
  const double half_layer = 1000.0 * 9.81 * 0.01 / 2;
  EXPECT_TRUE(air.flagged);
  EXPECT_NEAR(air.pressure, half_layer, 1e-9 * half_layer);
  EXPECT_FALSE(solid.flagged);
}
