/// @file case_config.cpp
/// Case reading: YAML tree, overrides, typed look-ups, validation (before any work).
#include "mrmps/case_config.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <fstream>
#include <sstream>

namespace mrmps {
namespace {

std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> parts;
  std::stringstream ss(path);
  std::string s;
  while (std::getline(ss, s, '.')) parts.push_back(s);
  return parts;
}

bool is_index(const std::string& s) {
  return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
}

std::string join(const std::string& a, const std::string& b) { return a.empty() ? b : a + "." + b; }

}  // namespace

Config::Config(const std::string& file, const std::vector<std::string>& overrides) : file_(file) {
  std::ifstream in(file);
  if (!in) throw CaseError("case file '" + file + "': cannot be opened (missing or unreadable)");
  std::stringstream buf;
  buf << in.rdbuf();
  text_ = buf.str();
  try {
    root_ = YAML::Load(text_);
  } catch (const YAML::Exception& e) {
    throw CaseError("case file '" + file + "', line " + std::to_string(e.mark.line + 1) +
                    ", column " + std::to_string(e.mark.column + 1) +
                    ": malformed YAML: " + e.msg);
  }
  if (!root_.IsMap()) throw CaseError("case file '" + file + "': the top level must be a map of keys");
  for (const auto& ov : overrides) {
    const auto eq = ov.find('=');
    if (eq == std::string::npos || eq == 0)
      throw CaseError("command line override '" + ov + "': expected key=value");
    const std::string key = ov.substr(0, eq), value = ov.substr(eq + 1);
    YAML::Node v;
    try {
      v = YAML::Load(value);
    } catch (const YAML::Exception& e) {
      throw CaseError("command line override of key '" + key + "': value '" + value +
                      "' is not valid YAML: " + e.msg);
    }
    // Walk down, creating maps as needed; numeric segments index sequences.
    const auto parts = split_path(key);
    YAML::Node parent;
    parent.reset(root_);
    for (std::size_t k = 0; k + 1 < parts.size(); ++k) {
      YAML::Node next;
      if (is_index(parts[k]) && parent.IsSequence()) {
        if (std::stoul(parts[k]) >= parent.size())
          throw CaseError("command line override of key '" + key + "': list index " + parts[k] +
                          " is out of range");
        next.reset(parent[std::stoul(parts[k])]);
      } else {
        YAML::Node child = parent[parts[k]];
        if (!child.IsDefined() || child.IsNull()) parent[parts[k]] = YAML::Node(YAML::NodeType::Map);
        else if (child.IsScalar())
          throw CaseError("command line override of key '" + key + "': '" + parts[k] + "' is a value, not a map");
        next.reset(parent[parts[k]]);
      }
      parent.reset(next);
    }
    if (is_index(parts.back()) && parent.IsSequence())
      parent[std::stoul(parts.back())] = v;
    else
      parent[parts.back()] = v;
    overridden_.insert(key);
  }
}

YAML::Node Config::lookup(const std::string& path) const {
  const YAML::Node undefined(YAML::NodeType::Undefined);
  YAML::Node cur;
  cur.reset(root_);
  for (const auto& part : split_path(path)) {
    const YAML::Node& c = cur;  // const access never creates entries
    if (!c.IsDefined() || !(c.IsMap() || c.IsSequence())) return undefined;
    if (c.IsSequence() && (!is_index(part) || std::stoul(part) >= c.size())) return undefined;
    const YAML::Node next = c.IsSequence() ? c[std::stoul(part)] : c[part];
    if (!next.IsDefined()) return undefined;  // also false for an invalid (missing) node
    cur.reset(next);
  }
  return cur;
}

bool Config::has(const std::string& path) const {
  const YAML::Node n = lookup(path);
  return n.IsDefined() && !n.IsNull();
}

std::string Config::where(const std::string& path) const {
  for (const auto& o : overridden_)
    if (path == o || path.rfind(o + ".", 0) == 0) return "command line override";
  const YAML::Node n = lookup(path);
  std::string s = "case file '" + file_ + "'";
  if (n.IsDefined() && n.Mark().line >= 0) s += ", line " + std::to_string(n.Mark().line + 1);
  return s;
}

void Config::fail(const std::string& path, const std::string& msg) const {
  throw CaseError(where(path) + ": key '" + path + "': " + msg);
}

void Config::record(const std::string& path, const std::string& value) {
  used_.insert(path);
  resolved_[path] = value;
}

YAML::Node Config::scalar(const std::string& path) const {
  const YAML::Node n = lookup(path);
  if (!n.IsScalar()) fail(path, "expected a single value");
  return n;
}

template <class T>
T Config::convert(const std::string& path, const char* type_name) const {
  const YAML::Node n = scalar(path);
  try {
    return n.as<T>();
  } catch (const YAML::Exception&) {
    fail(path, std::string("expected ") + type_name + ", got '" + n.Scalar() + "'");
  }
}

static std::string num(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

double Config::get_double(const std::string& path, double def) {
  const double v = has(path) ? convert<double>(path, "a number") : def;
  record(path, num(v));
  return v;
}

double Config::require_double(const std::string& path) {
  if (!has(path)) fail(path, "missing required key");
  return get_double(path, 0);
}

int Config::get_int(const std::string& path, int def) {
  const int v = has(path) ? convert<int>(path, "an integer") : def;
  record(path, std::to_string(v));
  return v;
}

bool Config::get_bool(const std::string& path, bool def) {
  const bool v = has(path) ? convert<bool>(path, "true or false") : def;
  record(path, v ? "true" : "false");
  return v;
}

std::string Config::get_string(const std::string& path, const std::string& def) {
  const std::string v = has(path) ? convert<std::string>(path, "a string") : def;
  record(path, "\"" + v + "\"");
  return v;
}

Vec3 Config::require_vec(const std::string& path, int dim) {
  const YAML::Node n = lookup(path);
  if (!n.IsDefined() || n.IsNull()) fail(path, "missing required key");
  if (!n.IsSequence() || static_cast<int>(n.size()) != dim)
    fail(path, "expected a list of " + std::to_string(dim) + " numbers");
  Vec3 v = Vec3::Zero();
  std::string s = "[";
  for (int d = 0; d < dim; ++d) {
    try {
      v[d] = n[d].as<double>();
    } catch (const YAML::Exception&) {
      fail(path, "expected numbers, got '" + n[d].as<std::string>("?") + "'");
    }
    s += (d ? ", " : "") + num(v[d]);
  }
  record(path, s + "]");
  return v;
}

Vec3 Config::get_vec(const std::string& path, int dim, const Vec3& def) {
  if (has(path)) return require_vec(path, dim);
  std::string s = "[";
  for (int d = 0; d < dim; ++d) s += (d ? ", " : "") + num(def[d]);
  record(path, s + "]");
  return def;
}

std::size_t Config::count(const std::string& path) {
  const YAML::Node n = lookup(path);
  if (!n.IsDefined() || n.IsNull()) return 0;
  if (!n.IsSequence()) fail(path, "expected a list");
  used_.insert(path);
  return n.size();
}

std::vector<std::pair<std::string, std::string>> Config::get_map(const std::string& path) {
  std::vector<std::pair<std::string, std::string>> out;
  const YAML::Node n = lookup(path);
  if (!n.IsDefined() || n.IsNull()) return out;
  if (!n.IsMap()) fail(path, "expected a map of key: value");
  for (const auto& kv : n) {
    const std::string key = kv.first.as<std::string>();
    const std::string sub = join(path, key);
    if (!kv.second.IsScalar() && !kv.second.IsNull()) fail(sub, "expected a single value");
    const std::string value = kv.second.IsNull() ? "" : kv.second.as<std::string>();
    out.emplace_back(key, value);
    record(sub, value.empty() ? "\"\"" : value);
  }
  used_.insert(path);
  return out;
}

void Config::walk_unknown(const YAML::Node& n, const std::string& path) const {
  if (!path.empty() && used_.count(path) && (n.IsScalar() || n.IsNull())) return;
  if (n.IsMap()) {
    for (const auto& kv : n) walk_unknown(kv.second, join(path, kv.first.as<std::string>()));
  } else if (n.IsSequence()) {
    if (used_.count(path) && n.size() > 0 && !n[0].IsMap()) return;  // a vector value
    if (!used_.count(path)) fail(path, "unknown key (not a parameter of mrmps; see docs/case-reference.md)");
    for (std::size_t i = 0; i < n.size(); ++i) walk_unknown(n[i], join(path, std::to_string(i)));
  } else if (!used_.count(path)) {
    fail(path, "unknown key (not a parameter of mrmps; see docs/case-reference.md)");
  }
}

void Config::check_unknown() const { walk_unknown(root_, ""); }

std::string Config::resolved_yaml() const {
  // Emit "a.b.c: value" entries as nested YAML; list entries keep their index as a key.
  YAML::Emitter out;
  YAML::Node tree(YAML::NodeType::Map);
  for (const auto& [path, value] : resolved_) {
    const auto parts = split_path(path);
    YAML::Node cur;
    cur.reset(tree);
    for (std::size_t k = 0; k + 1 < parts.size(); ++k) {
      if (!cur[parts[k]].IsMap()) cur[parts[k]] = YAML::Node(YAML::NodeType::Map);
      YAML::Node next;
      next.reset(cur[parts[k]]);
      cur.reset(next);
    }
    cur[parts.back()] = YAML::Load(value);
  }
  out << tree;
  return std::string("# resolved parameters (case file + overrides + defaults)\n") + out.c_str() + "\n";
}

// ---------------------------------------------------------------------------------------

namespace {

/// The value of a key that must be one of `choices` (in the order the error lists them).
std::string get_choice(Config& c, const std::string& key, const std::string& def,
                       const std::vector<std::string>& choices) {
  const std::string v = c.get_string(key, def);
  if (std::find(choices.begin(), choices.end(), v) != choices.end()) return v;
  std::string msg = "must be ";
  for (std::size_t k = 0; k < choices.size(); ++k)
    msg += (k == 0 ? "" : k + 1 == choices.size() ? " or " : ", ") + ("'" + choices[k] + "'");
  c.fail(key, msg);
}

Box read_box(Config& c, const std::string& path, int dim) {
  Box b;
  b.min = c.require_vec(path + ".min", dim);
  b.max = c.require_vec(path + ".max", dim);
  for (int d = 0; d < dim; ++d)
    if (!(b.max[d] > b.min[d])) c.fail(path + ".max", "every component of max must exceed min");
  return b;
}

void require_positive(Config& c, const std::string& path, double v) {
  if (!(v > 0)) c.fail(path, "must be positive, got " + num(v));
}

/// True when x / unit is an integer (to a relative 1e-6 of unit).
bool is_multiple(double x, double unit) { return std::abs(x / unit - std::round(x / unit)) < 1e-6; }

/// Resolution zones (method notes 6): every spacing a multiple of the finest and a divisor
/// of the coarsest, the tank a multiple of every spacing, zone faces on the coarsest lattice.
void read_zones(Config& c, CaseParams& p) {
  const std::size_t nz = c.count("resolution.zones");
  for (std::size_t i = 0; i < nz; ++i) {
    const std::string path = "resolution.zones." + std::to_string(i);
    Zone z;
    z.box = read_box(c, path, p.dim);
    z.spacing = c.require_double(path + ".spacing");
    require_positive(c, path + ".spacing", z.spacing);
    p.zones.push_back(z);
  }
  const std::vector<double> lv = p.levels();
  const double fine = lv.front(), coarse = lv.back();
  auto key_of = [&](double L) {
    for (std::size_t i = 0; i < p.zones.size(); ++i)
      if (p.zones[i].spacing == L) return "resolution.zones." + std::to_string(i) + ".spacing";
    return std::string("particles.spacing");
  };
  for (double L : lv)
    if (!is_multiple(L, fine))
      c.fail(key_of(L), "spacing " + num(L) + " is not an integer multiple of the finest spacing " + num(fine));
  for (double L : lv) {
    if (!is_multiple(coarse, L))
      c.fail(key_of(L), "spacing " + num(L) + " does not divide the coarsest spacing " + num(coarse));
    for (int d = 0; d < p.dim; ++d)
      if (!is_multiple(p.tank.max[d] - p.tank.min[d], L))
        c.fail("geometry.tank", "the tank size " + num(p.tank.max[d] - p.tank.min[d]) + " along axis " +
                                    std::to_string(d) + " is not a multiple of the spacing " + num(L) + " (" +
                                    key_of(L) + ")");
  }
  for (std::size_t i = 0; i < p.zones.size(); ++i)
    for (const char* face : {"min", "max"})
      for (int d = 0; d < p.dim; ++d) {
        const double x = (std::string(face) == "min" ? p.zones[i].box.min : p.zones[i].box.max)[d];
        if (!is_multiple(x - p.tank.min[d], coarse))
          c.fail("resolution.zones." + std::to_string(i) + "." + face,
                 "zone face " + num(x) + " along axis " + std::to_string(d) +
                     " does not lie on the coarsest lattice (tank min + k * " + num(coarse) + ")");
      }
}

/// A name usable as an HDF5 group name and a CSV file name, unique among `seen`.
std::string read_name(Config& c, const std::string& path, std::set<std::string>& seen) {
  if (!c.has(path)) c.fail(path, "missing required key");
  const std::string name = c.get_string(path, "");
  if (name.empty() || name.find_first_of("/\\. \t") != std::string::npos)
    c.fail(path, "must be a non-empty name without '/', '\\', '.' or blanks, got '" + name + "'");
  if (!seen.insert(name).second) c.fail(path, "the name '" + name + "' is used twice");
  return name;
}

void read_probes(Config& c, CaseParams& p) {
  p.series_interval = c.get_double("series.interval", 0.0);
  if (p.series_interval < 0) c.fail("series.interval", "must not be negative");
  double H = 0;
  for (const auto& b : p.fluid) H = std::max(H, b.max[p.vertical()] - p.tank.min[p.vertical()]);
  p.reference_height = c.get_double("series.reference_height", H);
  require_positive(c, "series.reference_height", p.reference_height);
  std::set<std::string> names;
  const std::size_t n = c.count("probes");
  for (std::size_t k = 0; k < n; ++k) {
    const std::string path = "probes." + std::to_string(k);
    ProbeSpec s;
    s.name = read_name(c, path + ".name", names);
    s.position = c.require_vec(path + ".position", p.dim);
    s.interval = c.get_double(path + ".interval", p.series_interval);
    if (s.interval < 0) c.fail(path + ".interval", "must not be negative");
    p.probes.push_back(s);
  }
}

void read_gauges(Config& c, CaseParams& p) {
  std::set<std::string> names;
  const std::size_t n = c.count("gauges");
  const int H = p.dim - 1;  // horizontal components
  for (std::size_t k = 0; k < n; ++k) {
    const std::string path = "gauges." + std::to_string(k);
    GaugeSpec s;
    s.name = read_name(c, path + ".name", names);
    s.position = c.require_vec(path + ".position", H);  // the vertical component stays 0
    for (int d = 0; d < H; ++d)
      if (!(s.position[d] > p.tank.min[d] && s.position[d] < p.tank.max[d]))
        c.fail(path + ".position", "the gauge line lies outside the tank (tank " + num(p.tank.min[d]) + " .. " +
                                       num(p.tank.max[d]) + " along axis " + std::to_string(d) + ")");
    s.interval = c.get_double(path + ".interval", p.series_interval);
    if (s.interval < 0) c.fail(path + ".interval", "must not be negative");
    p.gauges.push_back(s);
  }
}

/// The analytic volume of a body (area x 1 m in 2D; a 3D cylinder spans the tank width).
double body_volume(const BodySpec& b, int dim) {
  const double pi = 3.14159265358979323846;
  switch (b.shape) {
    case BodyShape::kBox: return (b.box.max - b.box.min).head(dim).prod();
    case BodyShape::kCylinder: return pi * b.radius * b.radius * b.length;
    case BodyShape::kSphere: return 4.0 / 3.0 * pi * b.radius * b.radius * b.radius;
  }
  return 0;
}

void read_bodies(Config& c, CaseParams& p) {
  const std::string method = get_choice(c, "body_force.method", "surface", {"surface", "reaction", "reaction_symmetric"});
  p.body_force = method == "surface"    ? BodyForceMethod::kSurface
                 : method == "reaction" ? BodyForceMethod::kReaction
                                        : BodyForceMethod::kReactionSymmetric;
  std::set<std::string> names;
  const std::size_t n = c.count("bodies");
  for (std::size_t k = 0; k < n; ++k) {
    const std::string path = "bodies." + std::to_string(k);
    BodySpec b;
    b.name = read_name(c, path + ".name", names);
    const std::string shape = c.get_string(path + ".shape", "box");
    if (shape == "box") {
      b.shape = BodyShape::kBox;
      b.box = read_box(c, path, p.dim);
    } else if (shape == "cylinder" || shape == "sphere") {
      b.shape = shape == "cylinder" ? BodyShape::kCylinder : BodyShape::kSphere;
      if (b.shape == BodyShape::kSphere && p.dim == 2)
        c.fail(path + ".shape", "a sphere needs dimension 3 (in 2D use shape: cylinder, a circle)");
      b.centre = c.require_vec(path + ".centre", p.dim);
      b.radius = c.require_double(path + ".radius");
      require_positive(c, path + ".radius", b.radius);
      if (b.shape == BodyShape::kCylinder && p.dim == 3) b.length = p.tank.max[1] - p.tank.min[1];
      // Bounding box, for the checks below and the particle generation.
      b.box.min = b.centre - Vec3::Constant(b.radius);
      b.box.max = b.centre + Vec3::Constant(b.radius);
      if (p.dim == 2) b.box.min[2] = b.box.max[2] = 0;
      if (b.shape == BodyShape::kCylinder && p.dim == 3) {
        b.box.min[1] = p.tank.min[1];
        b.box.max[1] = p.tank.max[1];
      }
    } else {
      c.fail(path + ".shape", "must be 'box', 'cylinder' or 'sphere', got '" + shape + "'");
    }
    const double tol = 1e-9 * p.spacing;
    for (int d = 0; d < p.dim; ++d) {
      if (d == p.vertical()) {
        if (b.box.min[d] < p.tank.min[d] - tol) c.fail(path, "the body reaches below the tank floor");
        if (b.box.max[d] > p.tank.max[d] + p.headroom + tol)
          c.fail(path, "the body reaches above the domain (tank top + geometry.headroom = " +
                           num(p.tank.max[d] + p.headroom) + ")");
      } else if (b.box.min[d] < p.tank.min[d] - tol || b.box.max[d] > p.tank.max[d] + tol) {
        c.fail(path, "the body lies outside the tank (tank " + num(p.tank.min[d]) + " .. " + num(p.tank.max[d]) +
                         " along axis " + std::to_string(d) + ")");
      }
    }
    const bool has_density = c.has(path + ".density"), has_mass = c.has(path + ".mass");
    if (has_density == has_mass) c.fail(path, "give exactly one of 'density' and 'mass'");
    if (has_density) {
      b.density = c.get_double(path + ".density", 0);
      require_positive(c, path + ".density", b.density);
      b.mass = b.density * body_volume(b, p.dim);
    } else {
      b.mass = c.get_double(path + ".mass", 0);
      require_positive(c, path + ".mass", b.mass);
      b.density = b.mass / body_volume(b, p.dim);
    }
    b.velocity = c.get_double(path + ".velocity", 0.0);
    const std::string motion = get_choice(c, path + ".motion", "vertical", {"fixed", "vertical"});
    b.motion = motion == "fixed" ? BodyMotion::kFixed : BodyMotion::kVertical;
    if (b.motion == BodyMotion::kFixed && b.velocity != 0)
      c.fail(path + ".velocity", "a fixed body has velocity 0");
    p.bodies.push_back(b);
  }
}

}  // namespace

std::vector<double> CaseParams::levels() const {
  std::vector<double> lv{spacing};
  for (const auto& z : zones) lv.push_back(z.spacing);
  std::sort(lv.begin(), lv.end());
  lv.erase(std::unique(lv.begin(), lv.end()), lv.end());
  return lv;
}

CaseParams read_case(const std::string& file, const std::vector<std::string>& overrides) {
  Config c(file, overrides);
  CaseParams p;
  p.case_file = file;
  p.name = std::filesystem::path(file).stem().string();
  p.case_text = c.text();

  p.dim = c.get_int("dimension", 2);
  if (p.dim != 2 && p.dim != 3) c.fail("dimension", "must be 2 or 3");
  const int D = p.dim;

  p.rho = c.get_double("fluid.density", 1000.0);
  require_positive(c, "fluid.density", p.rho);
  p.nu = c.get_double("fluid.viscosity", 1.0e-6);
  if (p.nu < 0) c.fail("fluid.viscosity", "must not be negative");
  Vec3 gdef = Vec3::Zero();
  gdef[D - 1] = -9.81;
  p.gravity = c.get_vec("fluid.gravity", D, gdef);

  p.spacing = c.require_double("particles.spacing");
  require_positive(c, "particles.spacing", p.spacing);
  p.re_lap_factor = c.get_double("kernel.re_lap", D == 2 ? 4.0 : 3.1);
  require_positive(c, "kernel.re_lap", p.re_lap_factor - 1.0);

  p.tank = read_box(c, "geometry.tank", D);
  p.wall_layers = c.get_int("geometry.tank.layers", 3);
  if (p.wall_layers < 1) c.fail("geometry.tank.layers", "must be at least 1");
  p.headroom = c.get_double("geometry.headroom", p.tank.max[p.vertical()] - p.tank.min[p.vertical()]);
  require_positive(c, "geometry.headroom", p.headroom);
  // geometry.periodic: horizontal axes whose two tank faces are one (no walls there): a slice
  // of a wide tank without side walls (docs/numerics.md, "Periodic axes").
  for (std::size_t k = 0, np = c.count("geometry.periodic"); k < np; ++k) {
    const std::string key = "geometry.periodic." + std::to_string(k);
    const std::string axis =
        D == 3 ? get_choice(c, key, "", {"x", "y"}) : get_choice(c, key, "", {"x"});
    p.periodic[axis == "x" ? 0 : 1] = true;
  }
  const std::size_t nf = c.count("geometry.fluid");
  if (nf == 0) c.fail("geometry.fluid", "missing required key: a list of fluid boxes {min, max}");
  for (std::size_t i = 0; i < nf; ++i) {
    const std::string path = "geometry.fluid." + std::to_string(i);
    Box b = read_box(c, path, D);
    const double tol = 1e-9 * p.spacing;
    for (int d = 0; d < D; ++d)
      if (b.min[d] < p.tank.min[d] - tol || b.max[d] > p.tank.max[d] + tol)
        c.fail(path, "fluid box lies outside the tank (tank " + num(p.tank.min[d]) + " .. " +
                         num(p.tank.max[d]) + " along axis " + std::to_string(d) + ")");
    p.fluid.push_back(b);
  }
  const std::size_t no = c.count("geometry.obstacles");
  for (std::size_t i = 0; i < no; ++i)
    p.obstacles.push_back(read_box(c, "geometry.obstacles." + std::to_string(i), D));
  read_zones(c, p);
  // kernel.re 2.4 (the paper's 2.1 gains 1.3% energy in the dam break and leaves the
  // multi-resolution tank moving with the default gradient; docs/numerics.md, "Dry walls").
  p.re_factor = c.get_double("kernel.re", 2.4);
  require_positive(c, "kernel.re", p.re_factor - 1.0);
  for (int d = 0; d < D; ++d) {
    if (!p.periodic[d]) continue;
    if (d == p.vertical()) c.fail("geometry.periodic", "the vertical axis cannot be periodic");
    const double period = p.tank.max[d] - p.tank.min[d], radius = p.re_lap_factor * p.coarsest();
    if (period < radius)
      c.fail("geometry.periodic", "the tank is " + num(period) + " long along axis " + std::to_string(d) +
                                      ", shorter than the largest pair radius kernel.re_lap x coarsest spacing = " +
                                      num(radius));
    for (const auto& b : p.obstacles)
      if (b.min[d] <= p.tank.min[d] || b.max[d] >= p.tank.max[d])
        c.fail("geometry.obstacles", "an obstacle touches a periodic face of the tank (axis " + std::to_string(d) + ")");
  }

  p.gamma = c.get_double("ppe.gamma", 0.01);
  if (p.gamma < 0 || p.gamma > 1) c.fail("ppe.gamma", "must lie in [0, 1]");
  p.gamma_interface = c.get_double("ppe.gamma_interface", 0.001);
  if (p.gamma_interface < 0 || p.gamma_interface > 1) c.fail("ppe.gamma_interface", "must lie in [0, 1]");
  p.clamp_negative = c.get_bool("ppe.clamp_negative", true);
  p.divergence_relaxation = c.get_double("ppe.divergence_relaxation", 0.5);
  if (!(p.divergence_relaxation > 0 && p.divergence_relaxation <= 1))
    c.fail("ppe.divergence_relaxation", "must lie in (0, 1]");
  // Default: the PND / gradient radius, at most 2.1 (docs/numerics.md, "Preconditioner on a
  // sparser matrix"; with kernel.re 2.4, 2.1 is 8% faster, measured in "Dry walls").
  const double pc_default = std::min(p.re_factor, 2.1);
  p.preconditioner_radius = c.get_double("ppe.preconditioner_radius", pc_default < p.re_lap_factor ? pc_default : 0.0);
  if (p.preconditioner_radius != 0 && !(p.preconditioner_radius > 1 && p.preconditioner_radius <= p.re_lap_factor))
    c.fail("ppe.preconditioner_radius", "must be 0 (off) or lie in (1, kernel.re_lap]");
  p.collision = c.get_bool("collision.enabled", true);
  p.collision_distance = c.get_double("collision.distance", 0.85);
  p.collision_restitution = c.get_double("collision.restitution", 0.2);
  p.wall_guard = c.get_bool("collision.wall_guard", true);
  if (p.collision_distance <= 0 || p.collision_distance >= 1) c.fail("collision.distance", "must lie in (0, 1)");
  if (p.collision_restitution < 0 || p.collision_restitution > 1) c.fail("collision.restitution", "must lie in [0, 1]");
  const std::string walls = get_choice(c, "ppe.walls", "extrapolated", {"extrapolated", "unknowns"});
  p.walls_unknown = walls == "unknowns";
  const std::string grad = get_choice(c, "ppe.gradient", "min", {"symmetric", "min", "difference"});
  p.gradient_form = grad == "symmetric" ? GradientForm::kSymmetric
                    : grad == "min"     ? GradientForm::kMin
                                        : GradientForm::kDifference;
  p.gradient_correction = c.get_bool("ppe.gradient_correction", true);
  p.gradient_hydrostatic_reference =
      get_choice(c, "ppe.gradient_reference", "hydrostatic", {"pressure", "hydrostatic"}) == "hydrostatic";
  p.gradient_dry_walls_hydrostatic =
      get_choice(c, "ppe.gradient_dry_walls", "hydrostatic", {"zero", "hydrostatic"}) == "hydrostatic";

  p.surface_pnd_low = c.get_double("free_surface.pnd_low", 0.80);
  p.surface_pnd_high = c.get_double("free_surface.pnd_high", 0.97);
  p.surface_alpha = c.get_double("free_surface.alpha", 0.9);
  p.surface_wall_pnd = c.get_double("free_surface.wall_pnd", 0.97);
  p.surface_hydrostatic =
      get_choice(c, "free_surface.pressure", "hydrostatic", {"zero", "hydrostatic"}) == "hydrostatic";
  p.surface_dry_walls_air = get_choice(c, "free_surface.dry_walls", "air", {"air", "solid"}) == "air";
  p.laplacian_hydrostatic_reference =
      get_choice(c, "ppe.laplacian_reference", "hydrostatic", {"pressure", "hydrostatic"}) == "hydrostatic";

  p.initial_hydrostatic = c.get_bool("initial.hydrostatic", true);
  p.t_end = c.require_double("time.end");
  require_positive(c, "time.end", p.t_end);
  p.dt_fixed = c.get_double("time.dt", 0.0);
  if (p.dt_fixed < 0) c.fail("time.dt", "must be positive (or 0 for the adaptive step)");
  p.courant = c.get_double("time.courant", 0.2);
  require_positive(c, "time.courant", p.courant);
  p.pressure_courant = c.get_double("time.pressure_courant", 0.2);
  require_positive(c, "time.pressure_courant", p.pressure_courant);
  p.dt_max = c.get_double("time.dt_max", 0.0);
  if (p.dt_max < 0) c.fail("time.dt_max", "must not be negative");
  p.viscous_factor = c.get_double("time.viscous_factor", 0.125);
  require_positive(c, "time.viscous_factor", p.viscous_factor);
  p.max_steps = c.get_int("time.max_steps", -1);

  p.out_dir = c.get_string("output.dir", "runs/" + p.name);
  if (p.out_dir.empty()) c.fail("output.dir", "must not be empty");
  p.out_interval = c.get_double("output.interval", p.t_end / 20);
  if (p.out_interval < 0) c.fail("output.interval", "must not be negative");
  p.out_every_steps = c.get_int("output.every_steps", 0);
  p.progress_seconds = c.get_double("output.progress_seconds", 5.0);

  read_probes(c, p);
  read_gauges(c, p);
  read_bodies(c, p);
  p.checkpoint_interval = c.get_double("checkpoint.interval", 0.0);
  if (p.checkpoint_interval < 0) c.fail("checkpoint.interval", "must not be negative (0: off)");
  p.checkpoint_wall_interval = c.get_double("checkpoint.wall_interval", 0.0);
  if (p.checkpoint_wall_interval < 0) c.fail("checkpoint.wall_interval", "must not be negative (0: off)");
  p.checkpoint_every_steps = c.get_int("checkpoint.every_steps", 0);
  if (p.checkpoint_every_steps < 0) c.fail("checkpoint.every_steps", "must not be negative (0: off)");
  p.restart = c.get_string("restart", "");

  p.balance_threshold = c.get_double("balance.threshold", 1.10);
  if (!(p.balance_threshold >= 1)) c.fail("balance.threshold", "must be at least 1 (max / mean work over ranks)");
  p.balance_check_every = c.get_int("balance.check_every", 1);
  if (p.balance_check_every < 0) c.fail("balance.check_every", "must not be negative (0: never rebalance)");
  p.balance_skewed = get_choice(c, "balance.initial", "metis", {"metis", "slabs_skewed"}) == "slabs_skewed";
  if (p.balance_skewed && (p.periodic[0] || p.periodic[1]))
    c.fail("balance.initial", "'slabs_skewed' cannot be combined with geometry.periodic");

  p.petsc = c.get_map("petsc");
  c.check_unknown();
  p.resolved_yaml = c.resolved_yaml();
  return p;
}

}  // namespace mrmps
