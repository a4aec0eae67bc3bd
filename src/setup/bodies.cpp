/// @file bodies.cpp
/// Rigid bodies of a case: shape, volume and particles.
#include "mrmps/setup/bodies.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace mrmps {

double body_depth(const BodySpec& b, int dim, const Vec3& x) {
  switch (b.shape) {
    case BodyShape::kBox: {
      double d = std::numeric_limits<double>::infinity();
      for (int a = 0; a < dim; ++a) d = std::min({d, x[a] - b.box.min[a], b.box.max[a] - x[a]});
      return d;
    }
    case BodyShape::kCylinder: {
      Vec3 r = x - b.centre;
      if (dim == 3) r[1] = 0;  // axis along y, the tank width
      return b.radius - r.norm();
    }
    case BodyShape::kSphere: return b.radius - (x - b.centre).norm();
  }
  return -1;
}

double body_volume(const BodySpec& b, int dim) {
  const double pi = 3.14159265358979323846;
  switch (b.shape) {
    case BodyShape::kBox: return (b.box.max - b.box.min).head(dim).prod();
    case BodyShape::kCylinder: return pi * b.radius * b.radius * b.length;
    case BodyShape::kSphere: return 4.0 / 3.0 * pi * b.radius * b.radius * b.radius;
  }
  return 0;
}

void append_body_particles(const BodySpec& b, int dim, const Vec3& origin, double L, int layers, const Box& region,
                           Particles& P, int64_t& next_id, const std::function<bool(const Vec3&)>& keep,
                           const ParticleFilter& store) {
  // Lattice index range of the body's bounding box, clipped to the region.
  std::array<long, 3> lo{0, 0, 0}, hi{0, 0, 0};
  for (int a = 0; a < dim; ++a) {
    const double from = std::max(b.box.min[a], region.min[a]), to = std::min(b.box.max[a], region.max[a]);
    lo[a] = static_cast<long>(std::floor((from - origin[a]) / L - 0.5));
    hi[a] = static_cast<long>(std::ceil((to - origin[a]) / L - 0.5));
  }
  const double tol = 1e-9 * L;
  Vec3 v0 = Vec3::Zero();
  v0[dim - 1] = b.velocity;
  for (long i = lo[0]; i <= hi[0]; ++i)
    for (long j = lo[1]; j <= hi[1]; ++j)
      for (long k = lo[2]; k <= hi[2]; ++k) {
        const std::array<long, 3> n{i, j, k};
        Vec3 x = Vec3::Zero();
        for (int a = 0; a < dim; ++a) x[a] = origin[a] + (n[a] + 0.5) * L;
        if (!region.contains(x) || !keep(x)) continue;
        const double d = body_depth(b, dim, x);
        if (d <= tol || d > layers * L + tol) continue;
        const int layer = static_cast<int>(std::ceil(d / L - 1e-9));
        const int32_t kind = layer <= 1 ? kBody : kBodyDummy;
        const int64_t id = next_id++;
        if (!store || store(x, kind, id)) P.push_back(x, v0, 0.0, kind, L, id);
      }
}

}  // namespace mrmps
