/// @file geometry.cpp
/// Lattice generation of tank walls (1 wall + dummy layers), obstacles and fluid.
#include "mrmps/setup/geometry.hpp"

#include <algorithm>
#include "mrmps/case/case_params.hpp"
#include "mrmps/errors.hpp"
#include "mrmps/setup/bodies.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace mrmps {

std::vector<double> ResolutionSettings::levels() const {
  std::vector<double> lv{spacing};
  for (const auto& z : zones) lv.push_back(z.spacing);
  for (const auto& r : refinement.regions) lv.push_back(r.spacing);
  std::sort(lv.begin(), lv.end());
  lv.erase(std::unique(lv.begin(), lv.end()), lv.end());
  return lv;
}

namespace {

/// The particle lattice of one resolution level: points at tank.min + (i + 1/2) L.
struct Lattice {
  const CaseParams& p;
  double L;                        ///< spacing of this level
  std::array<long, 3> n{1, 1, 1};  ///< interior points per axis

  Vec3 position(const std::array<long, 3>& i) const {
    Vec3 x = Vec3::Zero();
    for (int d = 0; d < p.dim; ++d) x[d] = p.geometry.tank.min[d] + (i[d] + 0.5) * L;
    return x;
  }
  /// True when the point belongs to this level: the zone of the point (a wall point: of its
  /// projection on the tank interior, so walls take the size of the zone beside them). A
  /// solid point takes the solid size there (ResolutionSettings::solid_spacing_at).
  bool owns(const Vec3& x, bool solid = false) const {
    Vec3 key = x;
    const double eps = 1e-9 * L;
    for (int d = 0; d < p.dim; ++d) key[d] = std::clamp(x[d], p.geometry.tank.min[d] + eps, p.geometry.tank.max[d] - eps);
    return (solid ? p.resolution.solid_spacing_at(key) : p.resolution.spacing_at(key)) == L;
  }
  bool in_obstacle(const Vec3& x) const {
    for (const auto& b : p.geometry.obstacles)
      if (b.contains(x)) return true;
    return false;
  }
  /// Open: the fluid domain (inside the tank, outside obstacles) and the air above the tank.
  bool open(std::array<long, 3> i) const {
    for (int d = 0; d < p.dim; ++d) {
      if (p.geometry.periodic.axis[d]) i[d] = ((i[d] % n[d]) + n[d]) % n[d];  // the faces of a periodic axis are one
      if (i[d] < 0) return false;
      if (d != p.vertical() && i[d] >= n[d]) return false;
    }
    return !in_obstacle(position(i));
  }
  /// Chebyshev distance in lattice steps to the nearest open point (0 when open).
  int layer(const std::array<long, 3>& i) const {
    if (open(i)) return 0;
    const int L = p.geometry.wall_layers;
    int best = L + 1;
    std::array<long, 3> j{0, 0, 0};
    const int kz = p.dim == 3 ? L : 0;
    for (long a = -L; a <= L; ++a)
      for (long b = -L; b <= L; ++b)
        for (long c = -kz; c <= kz; ++c) {
          const int dist = static_cast<int>(std::max({std::labs(a), std::labs(b), std::labs(c)}));
          if (dist >= best) continue;
          j = {i[0] + a, i[1] + b, i[2] + c};
          if (open(j)) best = dist;
        }
    return best;
  }
};

template <class F>
void for_each_point(const std::array<long, 3>& lo, const std::array<long, 3>& hi, F f) {
  for (long i = lo[0]; i <= hi[0]; ++i)
    for (long j = lo[1]; j <= hi[1]; ++j)
      for (long k = lo[2]; k <= hi[2]; ++k) f(std::array<long, 3>{i, j, k});
}

Lattice make_lattice(const CaseParams& p, double L) {
  Lattice lat{p, L};
  for (int d = 0; d < p.dim; ++d) {
    const double cells = (p.geometry.tank.max[d] - p.geometry.tank.min[d]) / L;
    lat.n[d] = std::lround(cells);
    if (std::abs(cells - lat.n[d]) > 1e-6 || lat.n[d] < 1)
      throw CaseError("case file '" + p.case_file + "': key 'geometry.tank': the tank size " +
                      std::to_string(p.geometry.tank.max[d] - p.geometry.tank.min[d]) + " along axis " + std::to_string(d) +
                      " is not a multiple of the spacing " + std::to_string(L));
  }
  return lat;
}

/// Wall and dummy particles of one level: Chebyshev layers 1..wall_layers around the open
/// points of its lattice (tank walls and obstacles), where the level owns the point.
void add_solids(const Lattice& lat, Particles& P, int64_t& next_id, const ParticleFilter& store) {
  const CaseParams& p = lat.p;
  const long nl = p.geometry.wall_layers;
  std::array<long, 3> lo{0, 0, 0}, hi{0, 0, 0};
  for (int d = 0; d < p.dim; ++d) {
    lo[d] = p.geometry.periodic.axis[d] ? 0 : -nl;  // no walls across a periodic axis
    hi[d] = d == p.vertical() || p.geometry.periodic.axis[d] ? lat.n[d] - 1 : lat.n[d] + nl - 1;
  }
  // Obstacles lie inside the tank, so their points are inside the generated range.
  for_each_point(lo, hi, [&](const std::array<long, 3>& i) {
    const int layer = lat.layer(i);
    if (layer == 0 || layer > nl) return;
    const Vec3 x = lat.position(i);
    if (!lat.owns(x, true)) return;
    const int32_t kind = layer == 1 ? kWall : kDummy;
    const int64_t id = next_id++;
    if (store(x, kind, id)) P.push_back(x, Vec3::Zero(), 0.0, kind, lat.L, id);
  });
}

/// Fluid particles of one level: open lattice points inside a fluid box and the level's zones.
void add_fluid(const Lattice& lat, Particles& P, int64_t& next_id, const ParticleFilter& store) {
  const CaseParams& p = lat.p;
  for_each_point({0, 0, 0}, {lat.n[0] - 1, lat.n[1] - 1, p.dim == 3 ? lat.n[2] - 1 : 0},
                 [&](const std::array<long, 3>& i) {
                   if (!lat.open(i)) return;
                   const Vec3 x = lat.position(i);
                   if (!lat.owns(x)) return;
                   for (const auto& body : p.bodies.list)
                     if (inside_body(body, p.dim, x)) return;
                   for (const auto& b : p.geometry.fluid)
                     if (b.contains(x)) {
                       const int64_t id = next_id++;
                       if (store(x, kFluid, id)) P.push_back(x, Vec3::Zero(), 0.0, kFluid, lat.L, id);
                       return;
                     }
                 });
}

}  // namespace

double reference_pressure(const CaseParams& p) {
  const int v = p.vertical();
  double p_ref = 0;
  for (const auto& b : p.geometry.fluid)
    p_ref = std::max(p_ref, p.fluid.density * p.fluid.gravity.norm() * (b.max[v] - p.geometry.tank.min[v]));
  return p_ref;
}

namespace {

/// Lattice points of spacing L in box b: an upper bound (rounded up along every axis) with
/// `round_up`, else the box's volume in lattice cells; 0 for an empty box.
double lattice_points(const Box& b, double L, int dim, bool round_up) {
  double n = 1;
  for (int d = 0; d < dim; ++d) {
    const double e = b.max[d] - b.min[d];
    if (!(e >= 0)) return 0;
    n *= e / L + (round_up ? 1 : 0);
  }
  return n;
}

Box overlap(const Box& a, const Box& b) { return Box{a.min.cwiseMax(b.min), a.max.cwiseMin(b.max)}; }

Box grown(const Box& b, double t) { return Box{b.min - Vec3::Constant(t), b.max + Vec3::Constant(t)}; }

}  // namespace

double particle_count_bound(const CaseParams& p) {
  const GeometrySettings& geo = p.geometry;
  const int D = p.dim, v = p.vertical();
  double n = 0;
  for (const double L : p.levels()) {
    // Where this level can have particles: everywhere (the background spacing) or its zones.
    std::vector<Box> regions;
    if (L == p.resolution.spacing) regions.push_back(grown(geo.tank, 1e9));
    for (const Zone& z : p.resolution.zones)
      if (z.spacing == L) regions.push_back(grown(z.box, (geo.wall_layers + 1) * L));
    for (const RefinementRegion& r : p.resolution.refinement.regions) {
      if (r.spacing != L) continue;
      Box b = grown(r.box, (geo.wall_layers + 1) * L);
      if (r.body >= 0) {  // it moves with its body: anywhere up and down the tank
        b.min[v] = geo.tank.min[v] - geo.wall_layers * L;
        b.max[v] = geo.tank.max[v] + geo.headroom;
      }
      regions.push_back(b);
    }
    Box shell = grown(geo.tank, geo.wall_layers * L);  // the tank and its wall layers; the top is open
    shell.max[v] = geo.tank.max[v];
    for (const Box& r : regions) {
      for (const Box& b : geo.fluid) n += lattice_points(overlap(b, r), L, D, true);
      n += lattice_points(overlap(shell, r), L, D, false) - lattice_points(overlap(geo.tank, r), L, D, false);
    }
  }
  return n;
}

CellGrid case_cell_grid(const CaseParams& p) {
  const GeometrySettings& geo = p.geometry;
  CellGrid g;
  g.dim = p.dim;
  g.h = p.kernel.re_lap * p.coarsest();  // largest pair radius: halo of one cell is enough
  // Adaptive resolution: cells of a whole number of coarsest spacings, so that every merge bin
  // (a cube of the lattice of 2L, refinement.hpp) lies inside one cell, on one rank.
  if (p.resolution.refinement.active()) g.h = std::ceil(p.kernel.re_lap - 1e-9) * p.coarsest();
  const double pad = (geo.wall_layers + 1) * p.coarsest();
  for (int d = 0; d < p.dim; ++d) {
    // Along a periodic axis the pad holds the image ghosts, within a pair radius of the faces.
    const double pad_d = geo.periodic.axis[d] ? std::max(pad, g.h + p.coarsest()) : pad;
    const double lo = geo.tank.min[d] - pad_d;
    double hi = geo.tank.max[d] + pad_d;
    if (d == p.vertical()) hi = geo.tank.max[d] + geo.headroom;  // splash headroom (geometry.headroom)
    g.origin[d] = lo;
    g.n[d] = std::max<long>(1, static_cast<long>(std::ceil((hi - lo) / g.h)));
  }
  return g;
}

Particles generate_particles(const CaseParams& p) {
  return generate_particles(p, [](const Vec3&, int32_t, int64_t) { return true; });
}

std::vector<std::string> surface_offsets(const CaseParams& p) {
  std::vector<std::string> out;
  const int v = p.vertical();
  for (double L : p.levels()) {
    const Lattice lat = make_lattice(p, L);
    for (std::size_t k = 0; k < p.geometry.fluid.size(); ++k) {
      const Box& b = p.geometry.fluid[k];
      // The highest lattice row with its centre in the box, and how far its cells reach above.
      const long top = static_cast<long>(std::floor((b.max[v] - p.geometry.tank.min[v]) / L - 0.5 + 1e-9));
      const double above = p.geometry.tank.min[v] + (top + 1) * L - b.max[v];
      if (top < 0 || above < 1e-9 * L) continue;
      std::array<long, 3> lo{0, 0, 0}, hi{lat.n[0] - 1, lat.n[1] - 1, p.dim == 3 ? lat.n[2] - 1 : 0};
      lo[v] = hi[v] = top;
      bool filled = false;
      for_each_point(lo, hi, [&](const std::array<long, 3>& i) {
        const Vec3 x = lat.position(i);
        filled = filled || (lat.open(i) && lat.owns(x) && b.contains(x));
      });
      if (!filled) continue;
      char msg[320];
      std::snprintf(msg, sizeof msg,
                    "key 'geometry.fluid.%zu': its top %g m is not on the lattice of the %g m particles that "
                    "fill its top row; their cells reach %g m above it, and so does their free surface",
                    k, b.max[v], L, above);
      out.emplace_back(msg);
    }
  }
  return out;
}

Particles generate_particles(const CaseParams& p, const ParticleFilter& store) {
  // One lattice per resolution level (method notes 6); ids: all solids first, then fluid.
  std::vector<Lattice> lattices;
  for (double L : p.levels()) lattices.push_back(make_lattice(p, L));
  Particles P;
  int64_t next_id = 0;
  for (const auto& lat : lattices) add_solids(lat, P, next_id, store);
  for (const auto& lat : lattices) add_fluid(lat, P, next_id, store);
  // Rigid bodies (body.cpp) on each level's lattice, at the points the level owns, in the
  // tank and the headroom above it.
  Box region = p.geometry.tank;
  region.max[p.vertical()] += p.geometry.headroom;
  for (const auto& lat : lattices)
    for (const auto& body : p.bodies.list)
      append_body_particles(body, p.dim, p.geometry.tank.min, lat.L, p.geometry.wall_layers, region, P, next_id,
                            [&](const Vec3& x) { return lat.owns(x, true); }, store);
  P.n_owned = P.size_all();
  return P;
}

}  // namespace mrmps
