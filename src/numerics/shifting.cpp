/// @file shifting.cpp
/// Particle shifting with the optimised free-surface treatment (shifting.hpp).
#include "mrmps/numerics/shifting.hpp"

#include <algorithm>
#include <cmath>

#include "mrmps/numerics/free_surface.hpp"

namespace mrmps {

namespace {

/// The concentration gradient of i, and in the same pass over its neighbours whether it is
/// near the surface: flagged itself, or a fluid neighbour within the PND radius is.
Vec3 gradient_and_surface(const MpsModel& m, const Particles& P, const NeighborList& nl, std::size_t i, bool& near) {
  Vec3 g = Vec3::Zero();
  near = P.free_surface[i];
  for_each_neighbor(m, P, nl, i, m.re_factor, [&](int32_t j, const Pair& q, double W, double A) {
    if (q.dist > 0) g += q.r * (W * A / (q.dist * q.dist));
    near = near || (P.kind[j] == kFluid && P.free_surface[j]);
  });
  return m.dim / m.at_re.n0 * g;
}

}  // namespace

Vec3 concentration_gradient(const MpsModel& m, const Particles& P, const NeighborList& nl, std::size_t i) {
  bool near = false;
  return gradient_and_surface(m, P, nl, i, near);
}

ShiftStats shifting_displacements(const MpsModel& m, const ShiftingSettings& s, const Particles& P,
                                  const NeighborList& nl, double dt, std::vector<Vec3>& dr) {
  dr.assign(P.n_owned, Vec3::Zero());
  ShiftStats stats;
  for (std::size_t i = 0; i < P.n_owned; ++i) {
    if (P.kind[i] != kFluid || P.number_density[i] < s.min_density * m.at_re.n0) continue;
    const double L = P.size[i];
    bool near = false;
    Vec3 d = -s.coefficient * L * P.velocity[i].norm() * dt * gradient_and_surface(m, P, nl, i, near);
    if (near) {
      if (!s.tangential) continue;
      const Vec3 F = surface_vector(m, P, nl, i);  // Eq 14: points out of the water
      const double f = F.norm();
      if (f > 0) {
        const Vec3 n = F / f;
        d -= n * n.dot(d);
      }
    }
    const double ratio = d.norm() / L;
    if (ratio > s.limit) d *= s.limit / ratio;
    if (!(ratio > 0)) continue;
    dr[i] = d;
    ++stats.moved;
    const double r = std::min(ratio, s.limit);
    stats.sum_ratio += r;
    stats.max_ratio = std::max(stats.max_ratio, r);
  }
  return stats;
}

}  // namespace mrmps
