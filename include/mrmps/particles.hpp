#pragma once
/// @file particles.hpp
/// Particle storage: structure of arrays, owned particles first, ghosts after them.
#include <Eigen/Core>
#include <cstdint>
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

/// All particles a rank holds. Indices [0, n_owned) are owned; [n_owned, size()) ghosts.
struct Particles {
  std::vector<Vec3> position;
  std::vector<Vec3> velocity;
  std::vector<double> pressure;
  std::vector<double> number_density;  ///< <n>_i, Eq 4
  std::vector<int32_t> kind;
  std::vector<double> size;            ///< L_i: initial spacing of the particle's level
  std::vector<int64_t> id;             ///< global id, stable over the run
  std::vector<uint8_t> free_surface;   ///< 1 when detected as surface (Eqs 14-15)
  std::vector<int64_t> ppe_row;        ///< global PPE row, -1 when not an unknown
  std::size_t n_owned = 0;

  std::size_t size_all() const { return id.size(); }
  std::size_t n_ghost() const { return id.size() - n_owned; }

  /// Resize every field to n entries (new entries are zero).
  void resize(std::size_t n) {
    position.resize(n, Vec3::Zero());
    velocity.resize(n, Vec3::Zero());
    pressure.resize(n, 0.0);
    number_density.resize(n, 0.0);
    kind.resize(n, kFluid);
    size.resize(n, 0.0);
    id.resize(n, -1);
    free_surface.resize(n, 0);
    ppe_row.resize(n, -1);
  }

  /// Append one particle with its persistent state.
  void push_back(const Vec3& x, const Vec3& v, double p, int32_t k, double L, int64_t gid) {
    position.push_back(x);
    velocity.push_back(v);
    pressure.push_back(p);
    number_density.push_back(0.0);
    kind.push_back(k);
    size.push_back(L);
    id.push_back(gid);
    free_surface.push_back(0);
    ppe_row.push_back(-1);
  }

  /// Drop ghosts: keep the owned range only.
  void drop_ghosts() { resize(n_owned); }
};

/// The persistent per-particle state that travels with a particle between ranks.
struct ParticleRecord {
  double x[3], v[3], p, L;
  int64_t id;
  int32_t kind;
  int32_t pad = 0;
};

inline ParticleRecord pack_record(const Particles& P, std::size_t i) {
  ParticleRecord r;
  for (int d = 0; d < 3; ++d) { r.x[d] = P.position[i][d]; r.v[d] = P.velocity[i][d]; }
  r.p = P.pressure[i];
  r.L = P.size[i];
  r.id = P.id[i];
  r.kind = P.kind[i];
  return r;
}

inline void push_record(Particles& P, const ParticleRecord& r) {
  P.push_back(Vec3(r.x[0], r.x[1], r.x[2]), Vec3(r.v[0], r.v[1], r.v[2]), r.p, r.kind, r.L, r.id);
}

}  // namespace mrmps
