/// @file collision.cpp
/// Particle collision model for particles that come too close (docs/numerics.md).
#include "mrmps/numerics/collision.hpp"

namespace mrmps {

std::size_t apply_collisions(const MpsModel& m, const CollisionSettings& c, Particles& P, const NeighborList& nl,
                             std::vector<Vec3>& work, CollisionEnergy* energy) {
  work.assign(P.velocity.begin(), P.velocity.begin() + P.n_owned);
  std::size_t corrected = 0;
  for (std::size_t i = 0; i < P.n_owned; ++i) {
    if (P.kind[i] != kFluid) continue;
    const double mi = m.mass(P.size[i]);
    Vec3 dv = Vec3::Zero(), dv_solid = Vec3::Zero();
    // limit = distance_ratio (L_i + L_j)/2 is within the pair radius of factor distance_ratio.
    for (const int32_t *it = nl.begin(i, c.distance_ratio), *end = nl.end(i, c.distance_ratio); it != end; ++it) {
      const int32_t j = *it;
      const double limit = c.distance_ratio * 0.5 * (P.size[i] + P.size[j]);
      const Vec3 r = P.position[j] - P.position[i];
      const double d2 = r.squaredNorm();
      if (d2 >= limit * limit || d2 == 0) continue;
      const Vec3 n = r / std::sqrt(d2);
      const double approach = (P.velocity[i] - P.velocity[j]).dot(n);  // > 0: closing in
      if (approach <= 0) continue;
      // Share of the momentum exchange taken by i: m_j/(m_i+m_j); a solid j does not move.
      const bool fluid_j = P.kind[j] == kFluid;
      const double share = fluid_j ? m.mass(P.size[j]) / (mi + m.mass(P.size[j])) : 1.0;
      const Vec3 d = -(1.0 + c.restitution) * share * approach * n;
      dv += d;
      if (!fluid_j) dv_solid += d;
    }
    if (dv.squaredNorm() > 0) {
      work[i] = P.velocity[i] + dv;
      ++corrected;
      if (energy) {
        const double ke = P.velocity[i].squaredNorm();
        energy->total += 0.5 * mi * (work[i].squaredNorm() - ke);
        energy->solid += 0.5 * mi * ((P.velocity[i] + dv_solid).squaredNorm() - ke);
      }
    }
  }
  std::copy(work.begin(), work.end(), P.velocity.begin());
  return corrected;
}

namespace {

/// Mirror coordinate d of particle i back across a face at `face`; `outward` is the sign
/// of the direction out of the solid.
void mirror(Particles& P, std::size_t i, int d, double face, double outward, double restitution) {
  P.position[i][d] = 2 * face - P.position[i][d];
  if (P.velocity[i][d] * outward < 0) P.velocity[i][d] *= -restitution;
}

}  // namespace

std::size_t apply_wall_guard(const WallGuard& g, Particles& P) {
  if (!g.enabled) return 0;
  const int v = g.dim - 1;
  std::size_t count = 0;
  for (std::size_t i = 0; i < P.n_owned; ++i) {
    if (P.kind[i] != kFluid) continue;
    bool moved = false;
    Vec3& x = P.position[i];
    for (int d = 0; d < g.dim; ++d) {
      if (g.periodic[d]) continue;
      if (x[d] < g.tank.min[d]) mirror(P, i, d, g.tank.min[d], +1, g.restitution), moved = true;
      if (d != v && x[d] > g.tank.max[d]) mirror(P, i, d, g.tank.max[d], -1, g.restitution), moved = true;
    }
    for (const Box& b : g.obstacles) {
      bool inside = true;
      for (int d = 0; d < g.dim; ++d) inside = inside && x[d] > b.min[d] && x[d] < b.max[d];
      if (!inside) continue;
      // Out through the nearest face.
      int best_d = 0;
      double best = 1e300, face = 0, outward = 0;
      for (int d = 0; d < g.dim; ++d) {
        if (x[d] - b.min[d] < best) best = x[d] - b.min[d], best_d = d, face = b.min[d], outward = -1;
        if (b.max[d] - x[d] < best) best = b.max[d] - x[d], best_d = d, face = b.max[d], outward = +1;
      }
      mirror(P, i, best_d, face, outward, g.restitution);
      moved = true;
    }
    count += moved;
  }
  return count;
}

}  // namespace mrmps
