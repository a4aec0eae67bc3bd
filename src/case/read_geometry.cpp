/// @file read_geometry.cpp
/// Readers of geometry.*, particles.spacing and resolution.zones (method notes 6).
#include <cmath>

#include "mrmps/case/read_case.hpp"

namespace mrmps {
namespace {

/// True when x / unit is an integer (to a relative 1e-6 of unit).
bool is_multiple(double x, double unit) { return std::abs(x / unit - std::round(x / unit)) < 1e-6; }

}  // namespace

GeometrySettings read_geometry(Config& c, int dim, double spacing) {
  GeometrySettings g;
  const int v = dim - 1;
  g.tank = read_box(c, "geometry.tank", dim);
  g.wall_layers = c.get_int("geometry.tank.layers", g.wall_layers);
  if (g.wall_layers < 1) c.fail("geometry.tank.layers", "must be at least 1");
  g.headroom = c.get_double("geometry.headroom", g.tank.max[v] - g.tank.min[v]);  // derived default
  require_positive(c, "geometry.headroom", g.headroom);
  // geometry.periodic: horizontal axes whose two tank faces are one (no walls there): a slice
  // of a wide tank without side walls (docs/numerics.md, "Periodic axes").
  g.periodic.lo = g.tank.min;
  g.periodic.hi = g.tank.max;
  for (std::size_t k = 0, n = c.count("geometry.periodic"); k < n; ++k) {
    const std::string key = "geometry.periodic." + std::to_string(k);
    const int axis = dim == 3 ? get_enum(c, key, 0, {{"x", 0}, {"y", 1}}) : get_enum(c, key, 0, {{"x", 0}});
    g.periodic.axis[axis] = true;
  }
  const std::size_t nf = c.count("geometry.fluid");
  if (nf == 0) c.fail("geometry.fluid", "missing required key: a list of fluid boxes {min, max}");
  for (std::size_t i = 0; i < nf; ++i) {
    const std::string path = "geometry.fluid." + std::to_string(i);
    Box b = read_box(c, path, dim);
    const double tol = 1e-9 * spacing;
    for (int d = 0; d < dim; ++d)
      if (b.min[d] < g.tank.min[d] - tol || b.max[d] > g.tank.max[d] + tol)
        c.fail(path, "fluid box lies outside the tank (tank " + format_number(g.tank.min[d]) + " .. " +
                         format_number(g.tank.max[d]) + " along axis " + std::to_string(d) + ")");
    g.fluid.push_back(b);
  }
  const std::size_t no = c.count("geometry.obstacles");
  for (std::size_t i = 0; i < no; ++i) g.obstacles.push_back(read_box(c, "geometry.obstacles." + std::to_string(i), dim));
  return g;
}

/// Every spacing a multiple of the finest and a divisor of the coarsest, the tank a multiple
/// of every spacing, zone faces on the coarsest lattice.
ResolutionSettings read_resolution(Config& c, int dim, double spacing, const GeometrySettings& g) {
  ResolutionSettings r;
  r.spacing = spacing;
  const std::size_t nz = c.count("resolution.zones");
  for (std::size_t i = 0; i < nz; ++i) {
    const std::string path = "resolution.zones." + std::to_string(i);
    Zone z;
    z.box = read_box(c, path, dim);
    z.spacing = c.require_double(path + ".spacing");
    require_positive(c, path + ".spacing", z.spacing);
    r.zones.push_back(z);
  }
  const std::vector<double> lv = r.levels();
  const double fine = lv.front(), coarse = lv.back();
  auto key_of = [&](double L) {
    for (std::size_t i = 0; i < r.zones.size(); ++i)
      if (r.zones[i].spacing == L) return "resolution.zones." + std::to_string(i) + ".spacing";
    return std::string("particles.spacing");
  };
  for (double L : lv)
    if (!is_multiple(L, fine))
      c.fail(key_of(L), "spacing " + format_number(L) + " is not an integer multiple of the finest spacing " +
                            format_number(fine));
  for (double L : lv) {
    if (!is_multiple(coarse, L))
      c.fail(key_of(L), "spacing " + format_number(L) + " does not divide the coarsest spacing " + format_number(coarse));
    for (int d = 0; d < dim; ++d)
      if (!is_multiple(g.tank.max[d] - g.tank.min[d], L))
        c.fail("geometry.tank", "the tank size " + format_number(g.tank.max[d] - g.tank.min[d]) + " along axis " +
                                    std::to_string(d) + " is not a multiple of the spacing " + format_number(L) +
                                    " (" + key_of(L) + ")");
  }
  for (std::size_t i = 0; i < r.zones.size(); ++i)
    for (const char* face : {"min", "max"})
      for (int d = 0; d < dim; ++d) {
        const double x = (std::string(face) == "min" ? r.zones[i].box.min : r.zones[i].box.max)[d];
        if (!is_multiple(x - g.tank.min[d], coarse))
          c.fail("resolution.zones." + std::to_string(i) + "." + face,
                 "zone face " + format_number(x) + " along axis " + std::to_string(d) +
                     " does not lie on the coarsest lattice (tank min + k * " + format_number(coarse) + ")");
      }
  return r;
}

void check_periodic(Config& c, int dim, const GeometrySettings& g, const KernelSettings& k,
                    const ResolutionSettings& r) {
  for (int d = 0; d < dim; ++d) {
    if (!g.periodic.axis[d]) continue;
    if (d == dim - 1) c.fail("geometry.periodic", "the vertical axis cannot be periodic");
    const double period = g.tank.max[d] - g.tank.min[d], radius = k.re_lap * r.coarsest();
    if (period < radius)
      c.fail("geometry.periodic", "the tank is " + format_number(period) + " long along axis " + std::to_string(d) +
                                      ", shorter than the largest pair radius kernel.re_lap x coarsest spacing = " +
                                      format_number(radius));
    for (const auto& b : g.obstacles)
      if (b.min[d] <= g.tank.min[d] || b.max[d] >= g.tank.max[d])
        c.fail("geometry.obstacles",
               "an obstacle touches a periodic face of the tank (axis " + std::to_string(d) + ")");
  }
}

}  // namespace mrmps
