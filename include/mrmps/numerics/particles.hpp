#pragma once
/// @file particles.hpp
/// Particle storage: a structure of arrays, owned particles first, ghosts after them, and the
/// one list of its fields (Particles::fields) that every copy, move, checkpoint and output
/// goes through.
#include <Eigen/Core>
#include <cstdint>
#include <cstring>
#include <functional>
#include <vector>

namespace mrmps {

using Vec3 = Eigen::Vector3d;  ///< positions and vectors; z = 0 in 2D

/// Sees a generated particle (position, kind, id) and says whether to store it
/// (generate_particles, append_body_particles).
using ParticleFilter = std::function<bool(const Vec3& x, int32_t kind, int64_t id)>;

/// Particle kinds (output dataset `kind`). A rigid body has 3 layers like a wall: its outer
/// layer (kBody) acts as the first wall layer, its inner layers (kBodyDummy) as dummies.
enum Kind : int32_t { kFluid = 0, kWall = 1, kDummy = 2, kBody = 3, kBodyDummy = 4 };

/// Outer solid layer (tank wall or body surface): a PPE unknown with ppe.walls: unknowns.
inline bool is_wall_layer(int32_t kind) { return kind == kWall || kind == kBody; }
/// Inner solid layers (tank or body dummies): count in the PND, not in the PPE.
inline bool is_dummy(int32_t kind) { return kind == kDummy || kind == kBodyDummy; }
/// Body particles (either layer).
inline bool is_body(int32_t kind) { return kind == kBody || kind == kBodyDummy; }

/// What a particle field is (Particles::fields).
enum class FieldRole {
  kState,    ///< the particle's own state: moves with it between ranks and in the cell sort,
             ///< is copied to its ghosts, checkpointed and written to the field files
  kDerived,  ///< recomputed from the state (neighbours, PND, surface); written to field files
  kScratch   ///< work of a step; neither carried nor written
};

/// All particles a rank holds. Indices [0, n_owned) are owned; [n_owned, size_all()) ghosts.
struct Particles {
  std::vector<Vec3> position;
  std::vector<Vec3> velocity;
  std::vector<double> pressure;
  std::vector<int32_t> kind;
  std::vector<double> size;            ///< L_i: initial spacing of the particle's level
  std::vector<int64_t> id;             ///< global id, stable over the run
  std::vector<double> number_density;  ///< <n>_i, Eq 4
  std::vector<uint8_t> free_surface;   ///< 1 when detected as surface (Eqs 14-15)
  std::vector<int64_t> ppe_row;        ///< global PPE row, -1 when not an unknown
  std::size_t n_owned = 0;

  /// The list of per-particle fields: f(name, vector, role, value of a new entry), in this
  /// order, for Particles and const Particles. A new field is one line here; resizing,
  /// compaction, the cell sort, migration, ghosts, checkpoints and field files follow it.
  template <class P, class F>
  static void fields(P& p, F&& f) {
    f("position", p.position, FieldRole::kState, Vec3(Vec3::Zero()));
    f("velocity", p.velocity, FieldRole::kState, Vec3(Vec3::Zero()));
    f("pressure", p.pressure, FieldRole::kState, 0.0);
    f("kind", p.kind, FieldRole::kState, int32_t{kFluid});
    f("size", p.size, FieldRole::kState, 0.0);
    f("id", p.id, FieldRole::kState, int64_t{-1});
    f("number_density", p.number_density, FieldRole::kDerived, 0.0);
    f("free_surface", p.free_surface, FieldRole::kDerived, uint8_t{0});
    f("ppe_row", p.ppe_row, FieldRole::kScratch, int64_t{-1});
  }
  /// The fields of one role only: f(name, vector).
  template <class P, class F>
  static void fields(P& p, FieldRole role, F&& f) {
    fields(p, [&](const char* name, auto& v, FieldRole r, const auto&) {
      if (r == role) f(name, v);
    });
  }

  std::size_t size_all() const { return id.size(); }
  std::size_t n_ghost() const { return id.size() - n_owned; }

  /// Resize every field to n entries (new entries take the field's new-entry value).
  void resize(std::size_t n) {
    fields(*this, [n](const char*, auto& v, FieldRole, const auto& fill) { v.resize(n, fill); });
  }
  /// Room for n particles in every field (appending up to n then moves no memory).
  void reserve(std::size_t n) {
    fields(*this, [n](const char*, auto& v, FieldRole, const auto&) { v.reserve(n); });
  }
  /// Drop ghosts: keep the owned range only.
  void drop_ghosts() { resize(n_owned); }

  /// Append one particle with its state (its derived and scratch fields take their new-entry values).
  void push_back(const Vec3& x, const Vec3& v, double p, int32_t k, double L, int64_t gid) {
    const std::size_t i = size_all();
    resize(i + 1);
    position[i] = x;
    velocity[i] = v;
    pressure[i] = p;
    kind[i] = k;
    size[i] = L;
    id[i] = gid;
  }

  /// Reorder the state of the owned particles: entry k takes the state of particle order[k].
  void permute_owned(const std::vector<std::size_t>& order) {
    fields(*this, FieldRole::kState, [&](const char*, auto& v) {
      auto copy = v;
      for (std::size_t k = 0; k < order.size(); ++k) v[k] = copy[order[k]];
    });
  }
  /// Keep the owned particles with keep[i] (their order kept) and drop the rest and the ghosts.
  void keep_owned(const std::vector<char>& keep) {
    std::size_t w = 0;
    for (std::size_t i = 0; i < n_owned; ++i) {
      if (!keep[i]) continue;
      if (w != i) fields(*this, FieldRole::kState, [&](const char*, auto& v) { v[w] = v[i]; });
      ++w;
    }
    n_owned = w;
    resize(w);
  }

  /// Bytes of one particle's state (the kState fields, packed).
  static std::size_t state_bytes() {
    static const Particles none;
    std::size_t n = 0;
    fields(none, FieldRole::kState, [&](const char*, const auto& v) { n += sizeof(v[0]); });
    return n;
  }
  /// Copy the state of particle i to `out` (state_bytes() bytes).
  void pack_state(std::size_t i, char* out) const {
    fields(*this, FieldRole::kState, [&](const char*, const auto& v) {
      std::memcpy(out, &v[i], sizeof(v[i]));
      out += sizeof(v[i]);
    });
  }
  /// Append a particle whose state is `in` (as pack_state wrote it).
  void push_state(const char* in) {
    const std::size_t i = size_all();
    resize(i + 1);
    fields(*this, FieldRole::kState, [&](const char*, auto& v) {
      std::memcpy(static_cast<void*>(&v[i]), in, sizeof(v[i]));
      in += sizeof(v[i]);
    });
  }
  /// Append a copy of particle i of `other` (its state) to the end.
  void push_copy_from(const Particles& other, std::size_t i) {
    std::vector<char> buf(state_bytes());
    other.pack_state(i, buf.data());
    push_state(buf.data());
  }
  /// Append a copy of particle i (its state) to the end.
  void push_copy(std::size_t i) {
    const std::size_t k = size_all();
    resize(k + 1);
    fields(*this, FieldRole::kState, [&](const char*, auto& v) { v[k] = v[i]; });
  }
};

}  // namespace mrmps
