#pragma once
/// @file case_config.hpp
/// Case files (YAML) with `key=value` overrides, and the resolved parameters of a run.
#include <yaml-cpp/yaml.h>

#include <map>
#include <set>
#include <stdexcept>
#include <array>
#include <string>
#include <utility>
#include <vector>

#include "mrmps/particles.hpp"

namespace mrmps {

/// Bad input: the message names the key and where it came from (file and line).
struct CaseError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// A YAML tree with typed look-ups. Every key read is recorded, so keys never read are
/// reported as unknown (check_unknown) and the resolved tree can be written back.
class Config {
 public:
  /// Load `file` and apply `overrides` ("a.b.c=value", value parsed as YAML).
  Config(const std::string& file, const std::vector<std::string>& overrides);

  bool has(const std::string& path) const;
  double get_double(const std::string& path, double def);
  double require_double(const std::string& path);
  int get_int(const std::string& path, int def);
  bool get_bool(const std::string& path, bool def);
  std::string get_string(const std::string& path, const std::string& def);
  /// A vector of `dim` numbers; missing components are an error.
  Vec3 require_vec(const std::string& path, int dim);
  Vec3 get_vec(const std::string& path, int dim, const Vec3& def);
  /// Number of entries of a sequence (0 when absent).
  std::size_t count(const std::string& path);
  /// A map of scalars (the `petsc:` block); all its keys count as known.
  std::vector<std::pair<std::string, std::string>> get_map(const std::string& path);

  /// Throw CaseError for the first key present in the file that nothing read.
  void check_unknown() const;
  /// "file F, line L" or "command line override".
  std::string where(const std::string& path) const;
  /// The tree with every key that was read, defaults included.
  std::string resolved_yaml() const;
  const std::string& file() const { return file_; }
  const std::string& text() const { return text_; }

  [[noreturn]] void fail(const std::string& path, const std::string& msg) const;

 private:
  YAML::Node lookup(const std::string& path) const;
  YAML::Node scalar(const std::string& path) const;
  template <class T>
  T convert(const std::string& path, const char* type_name) const;
  void record(const std::string& path, const std::string& value);
  void walk_unknown(const YAML::Node& n, const std::string& path) const;

  std::string file_, text_;
  YAML::Node root_;
  std::set<std::string> overridden_;
  std::set<std::string> used_;
  std::map<std::string, std::string> resolved_;
};

/// Pair pressure of the gradient (case key ppe.gradient): Eq 5's P_i + P_j, Koshizuka et
/// al. (1998)'s P_j - P^_i, or P_j - P_i (consistent for linear fields with the correction).
enum class GradientForm { kSymmetric, kMin, kDifference };

/// An axis-aligned box.
struct Box {
  Vec3 min = Vec3::Zero(), max = Vec3::Zero();
  bool contains(const Vec3& x) const {
    return (x.array() >= min.array()).all() && (x.array() <= max.array()).all();
  }
};

/// A resolution zone (case key resolution.zones[]): particles generated inside `box` take
/// `spacing` as their size L (method notes section 6).
struct Zone {
  Box box;
  double spacing = 0;
};

/// A pressure probe (case key probes[]; method notes section 8).
struct ProbeSpec {
  std::string name;              ///< probes[].name: the group /probes/<name> of series.h5
  Vec3 position = Vec3::Zero();  ///< probes[].position
  double interval = 0;           ///< probes[].interval (simulated s; default series.interval; 0: every step)
};

/// A water-height gauge (case key gauges[]; docs/case-reference.md "Gauges"): the water
/// level on the vertical line through a horizontal point.
struct GaugeSpec {
  std::string name;              ///< gauges[].name: the group /gauges/<name> of series.h5
  Vec3 position = Vec3::Zero();  ///< gauges[].position: (x, y) in 3D, (x) in 2D; the vertical component is 0
  double interval = 0;           ///< gauges[].interval (simulated s; default series.interval; 0: every step)
};

/// Shape and motion of a rigid body (case keys bodies[].shape, bodies[].motion).
enum class BodyShape { kBox, kCylinder, kSphere };
enum class BodyMotion { kFixed, kVertical };

/// How the force of Eq 22 is discretised (case key body_force.method, docs/numerics.md).
enum class BodyForceMethod { kSurface, kReaction, kReactionSymmetric };

/// A rigid body (case key bodies[]; method notes section 7, Eqs 21-22).
struct BodySpec {
  std::string name;                 ///< bodies[].name: the group /bodies/<name> of series.h5
  BodyShape shape = BodyShape::kBox;///< bodies[].shape: box | cylinder | sphere
  Box box;                          ///< bodies[].min/max (box)
  Vec3 centre = Vec3::Zero();       ///< bodies[].centre (cylinder, sphere)
  double radius = 0;                ///< bodies[].radius (cylinder, sphere)
  double length = 1;                ///< cylinder length along y in 3D: the tank width; 1 in 2D
  double density = 0;               ///< bodies[].density (mass = density x analytic volume)
  double mass = 0;                  ///< bodies[].mass (given, or from density); per metre of depth in 2D
  double velocity = 0;              ///< bodies[].velocity: initial vertical velocity
  BodyMotion motion = BodyMotion::kVertical;  ///< bodies[].motion: fixed | vertical
};

/// All parameters of a run, resolved from the case file and overrides.
/// Each field names its case key; docs/case-reference.md documents them.
struct CaseParams {
  std::string case_file, name;
  int dim = 2;                     ///< dimension
  double rho = 1000;               ///< fluid.density
  double nu = 1e-6;                ///< fluid.viscosity (kinematic)
  Vec3 gravity{0, -9.81, 0};       ///< fluid.gravity
  double spacing = 0;              ///< particles.spacing (l0 outside every resolution zone)
  std::vector<Zone> zones;         ///< resolution.zones[] {min, max, spacing}: first match wins
  double re_factor = 2.4;          ///< kernel.re (re / l0): PND, gradient, divergence, surface
  double re_lap_factor = 4.0;      ///< kernel.re_lap (re_lap / l0): Laplacian
  Box tank;                        ///< geometry.tank.min/max: inner faces of the walls
  int wall_layers = 3;             ///< geometry.tank.layers (1 wall + dummies)
  double headroom = 0;             ///< geometry.headroom: domain above the tank top [m] (default: tank height)
  std::array<bool, 3> periodic{false, false, false};  ///< geometry.periodic: axes without walls, wrapped
  std::vector<Box> fluid;          ///< geometry.fluid[].min/max
  std::vector<Box> obstacles;      ///< geometry.obstacles[].min/max
  double gamma = 0.01;             ///< ppe.gamma of Eq 9
  double gamma_interface = 0.001;  ///< ppe.gamma_interface: gamma of particles with a neighbour of another size
  bool collision = true;           ///< collision.enabled
  double collision_distance = 0.85;///< collision.distance (fraction of l0)
  double collision_restitution = 0.2; ///< collision.restitution
  bool wall_guard = true;          ///< collision.wall_guard: fluid that crossed a solid face is put back
  bool clamp_negative = true;      ///< ppe.clamp_negative
  double divergence_relaxation = 0.5; ///< ppe.divergence_relaxation (beta on the div V* term)
  double preconditioner_radius = 0;   ///< ppe.preconditioner_radius: pairs the preconditioner sees (factor of l0; 0: all)
  bool walls_unknown = false;      ///< ppe.walls: "unknowns" (first layer in the PPE) or "extrapolated"
  GradientForm gradient_form = GradientForm::kMin;  ///< ppe.gradient: symmetric | min | difference
  bool gradient_correction = true; ///< ppe.gradient_correction: corrective matrix on the gradient
  bool gradient_hydrostatic_reference = true;  ///< ppe.gradient_reference: "pressure" or "hydrostatic"
  bool gradient_dry_walls_hydrostatic = true;  ///< ppe.gradient_dry_walls: "zero" or "hydrostatic"
  double surface_pnd_low = 0.80;   ///< free_surface.pnd_low (n < low n0: surface)
  double surface_pnd_high = 0.97;  ///< free_surface.pnd_high (n >= high n0: interior)
  double surface_alpha = 0.9;      ///< free_surface.alpha (|F| > alpha |F|0)
  double surface_wall_pnd = 0.97;  ///< free_surface.wall_pnd (walls: n < wall_pnd n0)
  bool surface_hydrostatic = true; ///< free_surface.pressure: "zero" (Dirichlet P = 0) or "hydrostatic" (half layer)
  bool surface_dry_walls_air = true;  ///< free_surface.dry_walls: "air" or "solid" (Eq 14's F)
  bool laplacian_hydrostatic_reference = true;  ///< ppe.laplacian_reference: "pressure" or "hydrostatic"
  bool initial_hydrostatic = true; ///< initial.hydrostatic: fluid boxes start at rho g depth
  double t_end = 0;                ///< time.end
  double dt_fixed = 0;             ///< time.dt (0: adaptive)
  double courant = 0.2;            ///< time.courant
  double pressure_courant = 0.2;   ///< time.pressure_courant (dt <= C_p l0 / sqrt(Pmax/rho))
  double dt_max = 0;               ///< time.dt_max (0: C sqrt(l0/|g|))
  double viscous_factor = 0.125;   ///< time.viscous_factor
  long max_steps = -1;             ///< time.max_steps (-1: no limit)
  std::string out_dir;             ///< output.dir
  double out_interval = 0;         ///< output.interval (simulated seconds)
  long out_every_steps = 0;        ///< output.every_steps (0: off)
  double progress_seconds = 5;     ///< output.progress_seconds (wall clock)
  std::vector<ProbeSpec> probes;   ///< probes[]
  std::vector<GaugeSpec> gauges;   ///< gauges[]
  std::vector<BodySpec> bodies;    ///< bodies[]
  BodyForceMethod body_force = BodyForceMethod::kSurface;  ///< body_force.method: surface | reaction | reaction_symmetric
  double series_interval = 0;      ///< series.interval (simulated s; 0: every step)
  double reference_height = 0;     ///< series.reference_height H of P/(rho g H) (default: deepest fluid box)
  double checkpoint_interval = 0;  ///< checkpoint.interval (simulated seconds; 0: off)
  double checkpoint_wall_interval = 0; ///< checkpoint.wall_interval (wall-clock seconds; 0: off)
  long checkpoint_every_steps = 0; ///< checkpoint.every_steps (0: off)
  std::string restart;             ///< restart: checkpoint file to continue from ("" : fresh run)
  double balance_threshold = 1.10; ///< balance.threshold (repartition when max/mean work exceeds it)
  long balance_check_every = 1;    ///< balance.check_every (steps between checks; 0: never rebalance)
  bool balance_skewed = false;     ///< balance.initial: "metis" | "slabs_skewed" (a bad start, for tests)
  std::vector<std::pair<std::string, std::string>> petsc;  ///< petsc: block
  std::string resolved_yaml;       ///< the resolved tree, for the output directory
  std::string case_text;           ///< the case file as given

  int vertical() const { return dim - 1; }
  /// Particle size L at a point: the spacing of the first zone containing x, else particles.spacing.
  double spacing_at(const Vec3& x) const {
    for (const auto& z : zones)
      if (z.box.contains(x)) return z.spacing;
    return spacing;
  }
  /// The distinct particle sizes of the case (resolution levels), finest first.
  std::vector<double> levels() const;
  double finest() const { return levels().front(); }
  double coarsest() const { return levels().back(); }
};

/// Read and validate a case; throws CaseError naming key, file and line.
CaseParams read_case(const std::string& file, const std::vector<std::string>& overrides);

}  // namespace mrmps
