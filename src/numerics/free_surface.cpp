/// @file free_surface.cpp
/// Free-surface detection (Zhang & Wan 2012), Eqs 14-15.
#include "mrmps/numerics/free_surface.hpp"

#include <algorithm>

namespace mrmps {

Vec3 surface_vector(const MpsModel& m, const Particles& P, const NeighborList& nl, std::size_t i) {
  Vec3 F = Vec3::Zero();
  // free_surface.dry_walls: air. A dry wall above i (dry_wall_above) is left out, as the air it
  // stands in: a particle at the corner of the water surface and a wall is then flagged like
  // the rest of the surface row, and its F points up (docs/numerics.md, "Surface level").
  for_each_neighbor(m, P, nl, i, m.re_factor, [&](int32_t j, const Pair& q, double W, double A) {
    if (m.dry_walls_air && dry_wall_above(m, P, P.pressure, i, j, q)) return;
    F -= q.r / q.dist * W * A;  // (r_i - r_j) / |r_i - r_j| W, Eq 14
  });
  return m.dim / m.at_re.n0 * F;
}

void set_surface_pressures(const MpsModel& m, Particles& P, const NeighborList& nl) {
  const double g = m.gravity.norm();
  const Vec3 up = g > 0 ? Vec3(-m.gravity / g) : Vec3::Zero();
  for (std::size_t i = 0; i < P.n_owned; ++i) {
    if (P.kind[i] != kFluid || !P.free_surface[i]) continue;
    const Vec3 F = surface_vector(m, P, nl, i);
    const double f = F.norm();
    const double facing_up = f > 0 ? std::max(0.0, F.dot(up) / f) : 0.0;
    P.pressure[i] = m.rho * g * 0.5 * P.size[i] * facing_up;
  }
}

std::size_t detect_free_surface(const MpsModel& m, const FreeSurfaceSettings& rule, Particles& P,
                                const NeighborList& nl) {
  const double n0 = m.at_re.n0, F0 = m.at_re.surface_F0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < P.n_owned; ++i) {
    uint8_t surface = 0;
    if (!is_dummy(P.kind[i])) {
      const double n = P.number_density[i];
      // Wall particles: |F| is dominated by the dummies behind them, so the PND rule alone
      // decides (a partly covered wall particle is a Dirichlet P = 0 row, docs/numerics.md).
      if (n < rule.pnd_low * n0 || (is_wall_layer(P.kind[i]) && n < rule.wall_pnd * n0))
        surface = 1;
      else if (n < rule.pnd_high * n0)
        surface = surface_vector(m, P, nl, i).norm() > rule.alpha * F0;  // Eq 15
    }
    P.free_surface[i] = surface;
    count += surface;
  }
  return count;
}

}  // namespace mrmps
