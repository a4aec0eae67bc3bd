#pragma once
/// @file bodies.hpp
/// Rigid bodies as a case describes them (case key bodies[]; method notes section 7): shape,
/// mass and motion, and their particles on a lattice. Their motion is solver/rigid_bodies.hpp.
#include <functional>
#include <string>
#include <vector>

#include "mrmps/numerics/box.hpp"
#include "mrmps/numerics/particles.hpp"

namespace mrmps {

/// Shape and motion of a rigid body (case keys bodies[].shape, bodies[].motion).
enum class BodyShape { kBox, kCylinder, kSphere };
enum class BodyMotion { kFixed, kVertical };

/// How the force of Eq 22 is discretised (case key body_force.method, docs/numerics.md).
enum class BodyForceMethod { kSurface, kReaction, kReactionSymmetric };

/// A rigid body (case key bodies[]; method notes section 7, Eqs 21-22).
struct BodySpec {
  std::string name;                 ///< bodies[].name: the group /bodies/<name> of series.h5
  BodyShape shape = BodyShape::kBox;///< bodies[].shape: box | cylinder | sphere
  Box box;                          ///< bodies[].min/max (box); the bounding box of the others
  Vec3 centre = Vec3::Zero();       ///< bodies[].centre (cylinder, sphere)
  double radius = 0;                ///< bodies[].radius (cylinder, sphere)
  double length = 1;                ///< cylinder length along y in 3D: the tank width; 1 in 2D
  double density = 0;               ///< bodies[].density (mass = density x analytic volume)
  double mass = 0;                  ///< bodies[].mass (given, or from density); per metre of depth in 2D
  double velocity = 0;              ///< bodies[].velocity: initial vertical velocity
  BodyMotion motion = BodyMotion::kVertical;  ///< bodies[].motion: fixed | vertical
};

/// The list bodies[] and the section body_force.
struct BodiesSettings {
  BodyForceMethod force_method = BodyForceMethod::kSurface;  ///< body_force.method: surface | reaction | reaction_symmetric
  std::vector<BodySpec> list;                                ///< bodies[]
};

/// Signed depth of x below the body's surface (> 0 inside). A 3D cylinder has its axis
/// along y (the tank width) and no end faces.
double body_depth(const BodySpec& b, int dim, const Vec3& x);
inline bool inside_body(const BodySpec& b, int dim, const Vec3& x) { return body_depth(b, dim, x) > 0; }
/// The analytic volume of a body (area x 1 m in 2D; a 3D cylinder spans its length).
double body_volume(const BodySpec& b, int dim);

/// Append the particles of body b: the lattice points origin + (i + 1/2) L (i integer)
/// inside `region` whose depth d satisfies 0 < d <= layers L; layer ceil(d / L) = 1 is the
/// surface (kBody, a PPE unknown like the first wall layer), deeper layers kBodyDummy.
/// Ids are next_id, next_id + 1, ... (next_id is advanced). `keep` selects the points of
/// this lattice (a resolution level keeps the points of its zones); `store`, when given,
/// decides which of them are appended (ids count them all, as in generate_particles).
void append_body_particles(const BodySpec& b, int dim, const Vec3& origin, double L, int layers, const Box& region,
                           Particles& P, int64_t& next_id,
                           const std::function<bool(const Vec3&)>& keep = [](const Vec3&) { return true; },
                           const ParticleFilter& store = nullptr);

}  // namespace mrmps
