/// @file rigid_bodies.cpp
/// Rigid bodies in vertical motion: force (Eq 22), motion (Eq 21), series.
#include "mrmps/solver/rigid_bodies.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace mrmps {

RigidBodies::RigidBodies(const std::vector<BodySpec>& specs, int dim, BodyForceMethod method)
    : specs_(specs), dim_(dim), method_(method), state_(specs.size()), reaction_(specs.size()) {
  for (std::size_t b = 0; b < specs_.size(); ++b) {
    const BodySpec& s = specs_[b];
    state_[b].centre = s.shape == BodyShape::kBox ? Vec3(0.5 * (s.box.min + s.box.max)) : s.centre;
    state_[b].velocity[dim - 1] = s.velocity;
  }
  reaction_args_.body_of = &body_of_;
  reaction_args_.reaction = &reaction_;
  reaction_args_.symmetric = method == BodyForceMethod::kReactionSymmetric;
  for (const auto& s : state_) centre0_.push_back(s.centre);
}

void RigidBodies::identify(const Particles& all) {
  std::vector<std::pair<int64_t, int32_t>> found;
  for (std::size_t i = 0; i < all.size_all(); ++i) {
    if (!is_body(all.kind[i])) continue;
    for (std::size_t b = 0; b < specs_.size(); ++b)
      if (inside_body(specs_[b], dim_, all.position[i])) {
        found.emplace_back(all.id[i], static_cast<int32_t>(b));
        break;
      }
  }
  std::sort(found.begin(), found.end());
  ids_.clear();
  owner_.clear();
  for (const auto& [id, b] : found) {
    ids_.push_back(id);
    owner_.push_back(b);
  }
}

BodyReaction* RigidBodies::begin_step(const Particles& P) {
  if (specs_.empty()) return nullptr;
  body_of_.assign(P.size_all(), -1);
  for (std::size_t i = 0; i < P.size_all(); ++i) {
    if (!is_body(P.kind[i])) continue;
    const auto it = std::lower_bound(ids_.begin(), ids_.end(), P.id[i]);
    if (it != ids_.end() && *it == P.id[i]) body_of_[i] = owner_[it - ids_.begin()];
  }
  std::fill(reaction_.begin(), reaction_.end(), Vec3::Zero());
  return method_ == BodyForceMethod::kSurface ? nullptr : &reaction_args_;
}

void RigidBodies::surface_force(const MpsModel& m, const Particles& P) {
  for (std::size_t j = 0; j < P.n_owned; ++j) {
    const int32_t b = body_of_[j];
    if (b < 0 || P.kind[j] != kBody || !(P.pressure[j] > 0)) continue;
    const double L = P.size[j], area = dim_ == 2 ? L : L * L;
    const Vec3 x0 = P.position[j] - (state_[b].centre - centre0_[b]);  // in the body frame at t = 0
    for (int a = 0; a < dim_; ++a)
      for (const double sign : {-1.0, 1.0}) {
        Vec3 n = Vec3::Zero();
        n[a] = sign;
        if (inside_body(specs_[b], dim_, x0 + L * n)) continue;  // an inner face
        const double pf = std::max(0.0, P.pressure[j] + m.rho * m.gravity.dot(0.5 * L * n));
        reaction_[b] -= pf * area * n;  // Eq 22: -P dS
      }
  }
}

void RigidBodies::advance(MPI_Comm comm, const MpsModel& m, double dt, Particles& P) {
  if (specs_.empty()) return;
  if (method_ == BodyForceMethod::kSurface) surface_force(m, P);
  const int v = dim_ - 1;
  const Vec3& gravity = m.gravity;
  const int n = static_cast<int>(3 * specs_.size());
  std::vector<double> local(n), global(n);
  for (std::size_t b = 0; b < specs_.size(); ++b)
    for (int a = 0; a < 3; ++a) local[3 * b + a] = reaction_[b][a];
  MPI_Allreduce(local.data(), global.data(), n, MPI_DOUBLE, MPI_SUM, comm);  // Eq 22
  std::vector<double> dz(specs_.size(), 0.0);
  for (std::size_t b = 0; b < specs_.size(); ++b) {
    BodyState& s = state_[b];
    s.force = Vec3(global[3 * b], global[3 * b + 1], global[3 * b + 2]);
    if (specs_[b].motion == BodyMotion::kFixed) continue;
    s.velocity[v] += dt * (gravity[v] + s.force[v] / specs_[b].mass);  // Eq 21, vertical
    dz[b] = dt * s.velocity[v];
    s.centre[v] += dz[b];
  }
  for (std::size_t i = 0; i < P.n_owned; ++i) {
    const int32_t b = body_of_[i];
    if (b < 0) continue;
    P.velocity[i] = state_[b].velocity;
    P.position[i][v] += dz[b];
  }
}

void RigidBodies::declare(SeriesWriter& w, double interval) {
  index_.clear();
  for (const auto& s : specs_) index_.push_back(w.add_body(s.name, s.mass));
  interval_ = interval;
}

void RigidBodies::sample(double t, SeriesWriter* w) {
  if (specs_.empty()) return;
  const double eps = 1e-12 * std::max(1.0, std::abs(t));
  if (interval_ > 0 && t < next_ - eps) return;
  while (interval_ > 0 && next_ <= t + eps) next_ += interval_;
  if (!w) return;
  for (std::size_t b = 0; b < specs_.size(); ++b) {
    const BodyState& s = state_[b];
    std::vector<double> row;
    for (const Vec3* x : {&s.centre, &s.velocity, &s.force}) row.insert(row.end(), x->data(), x->data() + 3);
    w->append(index_.at(b), t, row);
  }
}

}  // namespace mrmps
