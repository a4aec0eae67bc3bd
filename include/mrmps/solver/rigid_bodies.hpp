#pragma once
/// @file rigid_bodies.hpp
/// Rigid bodies in vertical motion (method notes section 7, Eqs 21-22): identification of a
/// body's particles, the force on the body from the pressure, and the motion
/// M z'' = -M g + F_z. Their shapes and particles are setup/bodies.hpp.
#include <mpi.h>

#include <cmath>
#include <functional>
#include <vector>

#include "mrmps/numerics/operators.hpp"
#include "mrmps/numerics/particles.hpp"
#include "mrmps/io/series.hpp"
#include "mrmps/setup/bodies.hpp"

namespace mrmps {

/// State of a body: centre (box centre, or circle / sphere centre), velocity, the force of
/// the last step (Eq 22), all as 3-vectors; motion is vertical only.
struct BodyState {
  Vec3 centre = Vec3::Zero(), velocity = Vec3::Zero(), force = Vec3::Zero();
};

/// The bodies of a run. The state is replicated on every rank.
class RigidBodies {
 public:
  RigidBodies(const std::vector<BodySpec>& specs, int dim, BodyForceMethod method = BodyForceMethod::kSurface);

  bool empty() const { return specs_.empty(); }
  /// Find each body's particles (kind body, inside its shape) in the initial particles.
  void identify(const Particles& all);
  /// Before the pressure gradient of a step: map local particles to bodies and clear the
  /// reactions. Returns the reaction to pass to pressure_gradient (null without bodies, or
  /// with body_force.method: surface).
  BodyReaction* begin_step(const Particles& P);
  /// Eq 22 with body_force.method: surface, local sums over the owned surface particles:
  /// F = -sum_j sum_faces P_f L^(D-1) n_f over the lattice faces of surface particle j that
  /// do not touch another point of the body (the staircase surface of the lattice body),
  /// P_f = P_j + rho g.(x_f - x_j) continued hydrostatically to the face centre x_f (as the
  /// dummies are; 0 when P_j = 0).
  void surface_force(const MpsModel& m, const Particles& P);
  /// Eq 21 with the force of Eq 22 (local sums added over the ranks, one MPI_Allreduce),
  /// semi-implicit Euler like the fluid: v^{k+1} = v^k + dt (g + F^{k+1}/M) (vertical
  /// component), z^{k+1} = z^k + dt v^{k+1}. Owned body particles move rigidly with it.
  /// A fixed body keeps velocity 0; its force is still measured.
  void advance(MPI_Comm comm, const MpsModel& m, double dt, Particles& P);

  /// Declare the body series in `w` (rank 0) and set the sampling interval.
  void declare(SeriesWriter& w, double interval);
  /// Append the rows due at time t (interval 0: every call) to w (rank 0; null elsewhere).
  void sample(double t, SeriesWriter* w);

  /// After a restart at time t: the next row at the first multiple of the interval after t.
  void resume(double t) { next_ = interval_ > 0 ? interval_ * (std::floor(t / interval_ + 1e-9) + 1) : 0; }
  const std::vector<BodyState>& state() const { return state_; }
  /// Restore the state (restart); the particles carry their own positions and velocities.
  void set_state(const std::vector<BodyState>& s) { state_ = s; }
  const BodySpec& spec(std::size_t b) const { return specs_[b]; }

 private:
  std::vector<BodySpec> specs_;
  int dim_;
  BodyForceMethod method_;
  std::vector<Vec3> centre0_;    ///< centre at t = 0 (the body frame of the shape)
  std::vector<BodyState> state_;
  std::vector<int64_t> ids_;     ///< sorted ids of all body particles
  std::vector<int32_t> owner_;   ///< body of ids_[k]
  std::vector<int32_t> body_of_; ///< per local particle, for the current step
  std::vector<Vec3> reaction_;   ///< per body, local sums
  BodyReaction reaction_args_;
  std::vector<std::size_t> index_;  ///< series index of each body
  double interval_ = 0, next_ = 0;
};

}  // namespace mrmps
