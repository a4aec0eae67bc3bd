/// @file read_series.cpp
/// Readers of what a run measures and moves: series.*, probes[], gauges[], body_force and bodies[].
#include <set>

#include "mrmps/case/read_case.hpp"

namespace mrmps {
namespace {

/// A name usable as an HDF5 group name and a CSV file name, unique among `seen`.
std::string read_name(Config& c, const std::string& path, std::set<std::string>& seen) {
  if (!c.has(path)) c.fail(path, "missing required key");
  const std::string name = c.get_string(path, "");
  if (name.empty() || name.find_first_of("/\\. \t") != std::string::npos)
    c.fail(path, "must be a non-empty name without '/', '\\', '.' or blanks, got '" + name + "'");
  if (!seen.insert(name).second) c.fail(path, "the name '" + name + "' is used twice");
  return name;
}

std::vector<ProbeSpec> read_probes(Config& c, int dim, const GeometrySettings& g, double series_interval) {
  std::vector<ProbeSpec> probes;
  std::set<std::string> names;
  const std::size_t n = c.count("probes");
  for (std::size_t k = 0; k < n; ++k) {
    const std::string path = "probes." + std::to_string(k);
    ProbeSpec s;
    s.name = read_name(c, path + ".name", names);
    s.position = c.require_vec(path + ".position", dim);
    // On the walls (a wall probe) or inside; up to the top of the domain (the headroom).
    for (int d = 0; d < dim; ++d) {
      const double hi = g.tank.max[d] + (d == dim - 1 ? g.headroom : 0.0);
      if (!(s.position[d] >= g.tank.min[d] && s.position[d] <= hi))
        c.fail(path + ".position", "the probe lies outside the tank (tank " + format_number(g.tank.min[d]) + " .. " +
                                       format_number(hi) + " along axis " + std::to_string(d) + ")");
    }
    s.interval = c.get_double(path + ".interval", series_interval);
    if (s.interval < 0) c.fail(path + ".interval", "must not be negative");
    probes.push_back(s);
  }
  return probes;
}

std::vector<GaugeSpec> read_gauges(Config& c, int dim, const Box& tank, double series_interval) {
  std::vector<GaugeSpec> gauges;
  std::set<std::string> names;
  const std::size_t n = c.count("gauges");
  const int H = dim - 1;  // horizontal components
  for (std::size_t k = 0; k < n; ++k) {
    const std::string path = "gauges." + std::to_string(k);
    GaugeSpec s;
    s.name = read_name(c, path + ".name", names);
    s.position = c.require_vec(path + ".position", H);  // the vertical component stays 0
    for (int d = 0; d < H; ++d)
      if (!(s.position[d] > tank.min[d] && s.position[d] < tank.max[d]))
        c.fail(path + ".position", "the gauge line lies outside the tank (tank " + format_number(tank.min[d]) +
                                       " .. " + format_number(tank.max[d]) + " along axis " + std::to_string(d) + ")");
    s.interval = c.get_double(path + ".interval", series_interval);
    if (s.interval < 0) c.fail(path + ".interval", "must not be negative");
    gauges.push_back(s);
  }
  return gauges;
}

/// The shape keys of body `path`: a box, or a cylinder / sphere with its bounding box.
void read_body_shape(Config& c, const std::string& path, int dim, const Box& tank, BodySpec& b) {
  b.shape = get_enum(c, path + ".shape", b.shape,
                     {{"box", BodyShape::kBox}, {"cylinder", BodyShape::kCylinder}, {"sphere", BodyShape::kSphere}});
  if (b.shape == BodyShape::kBox) {
    b.box = read_box(c, path, dim);
    return;
  }
  if (b.shape == BodyShape::kSphere && dim == 2)
    c.fail(path + ".shape", "a sphere needs dimension 3 (in 2D use shape: cylinder, a circle)");
  b.centre = c.require_vec(path + ".centre", dim);
  b.radius = c.require_double(path + ".radius");
  require_positive(c, path + ".radius", b.radius);
  if (b.shape == BodyShape::kCylinder && dim == 3) b.length = tank.max[1] - tank.min[1];
  // Bounding box, for the checks below and the particle generation.
  b.box.min = b.centre - Vec3::Constant(b.radius);
  b.box.max = b.centre + Vec3::Constant(b.radius);
  if (dim == 2) b.box.min[2] = b.box.max[2] = 0;
  if (b.shape == BodyShape::kCylinder && dim == 3) {
    b.box.min[1] = tank.min[1];
    b.box.max[1] = tank.max[1];
  }
}

/// The body's bounding box inside the tank and its headroom.
void check_body_place(Config& c, const std::string& path, int dim, const GeometrySettings& g, double spacing,
                      const BodySpec& b) {
  const double tol = 1e-9 * spacing;
  for (int d = 0; d < dim; ++d) {
    if (d == dim - 1) {
      if (b.box.min[d] < g.tank.min[d] - tol) c.fail(path, "the body reaches below the tank floor");
      if (b.box.max[d] > g.tank.max[d] + g.headroom + tol)
        c.fail(path, "the body reaches above the domain (tank top + geometry.headroom = " +
                         format_number(g.tank.max[d] + g.headroom) + ")");
    } else if (b.box.min[d] < g.tank.min[d] - tol || b.box.max[d] > g.tank.max[d] + tol) {
      c.fail(path, "the body lies outside the tank (tank " + format_number(g.tank.min[d]) + " .. " +
                       format_number(g.tank.max[d]) + " along axis " + std::to_string(d) + ")");
    }
  }
}

}  // namespace

SeriesSettings read_series(Config& c, int dim, const GeometrySettings& g) {
  SeriesSettings s;
  s.interval = c.get_double("series.interval", s.interval);
  if (s.interval < 0) c.fail("series.interval", "must not be negative");
  const int v = dim - 1;
  double H = 0;  // derived default: the deepest fluid box
  for (const auto& b : g.fluid) H = std::max(H, b.max[v] - g.tank.min[v]);
  s.reference_height = c.get_double("series.reference_height", H);
  require_positive(c, "series.reference_height", s.reference_height);
  s.probes = read_probes(c, dim, g, s.interval);
  s.gauges = read_gauges(c, dim, g.tank, s.interval);
  return s;
}

BodiesSettings read_bodies(Config& c, int dim, const GeometrySettings& g, double spacing) {
  BodiesSettings s;
  s.force_method = get_enum(c, "body_force.method", s.force_method,
                            {{"surface", BodyForceMethod::kSurface},
                             {"reaction", BodyForceMethod::kReaction},
                             {"reaction_symmetric", BodyForceMethod::kReactionSymmetric}});
  std::set<std::string> names;
  const std::size_t n = c.count("bodies");
  for (std::size_t k = 0; k < n; ++k) {
    const std::string path = "bodies." + std::to_string(k);
    BodySpec b;
    b.name = read_name(c, path + ".name", names);
    read_body_shape(c, path, dim, g.tank, b);
    check_body_place(c, path, dim, g, spacing, b);
    const bool has_density = c.has(path + ".density"), has_mass = c.has(path + ".mass");
    if (has_density == has_mass) c.fail(path, "give exactly one of 'density' and 'mass'");
    if (has_density) {
      b.density = c.get_double(path + ".density", 0);
      require_positive(c, path + ".density", b.density);
      b.mass = b.density * body_volume(b, dim);
    } else {
      b.mass = c.get_double(path + ".mass", 0);
      require_positive(c, path + ".mass", b.mass);
      b.density = b.mass / body_volume(b, dim);
    }
    b.velocity = c.get_double(path + ".velocity", b.velocity);
    b.motion = get_enum(c, path + ".motion", b.motion, {{"fixed", BodyMotion::kFixed}, {"vertical", BodyMotion::kVertical}});
    if (b.motion == BodyMotion::kFixed && b.velocity != 0) c.fail(path + ".velocity", "a fixed body has velocity 0");
    s.list.push_back(b);
  }
  return s;
}

}  // namespace mrmps
