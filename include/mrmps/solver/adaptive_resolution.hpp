#pragma once
/// @file adaptive_resolution.hpp
/// Adaptive resolution over the ranks (docs/numerics.md, "Adaptive resolution"): each rank
/// plans the splits and merges of its own particles (numerics/refinement.hpp), the new
/// particles get ids that do not depend on the rank count, and the regions that follow a body
/// move with it.
#include <mpi.h>

#include <cstdint>
#include <map>
#include <vector>

#include "mrmps/case/case_params.hpp"
#include "mrmps/numerics/neighbor_search.hpp"
#include "mrmps/numerics/refinement.hpp"
#include "mrmps/solver/rigid_bodies.hpp"

namespace mrmps {

/// Splits, merges and what they changed, this rank's owned particles since the start (or
/// the restart).
struct RefinementCounts {
  long long splits = 0, merges = 0, postponed = 0;
  double energy_lost = 0;  ///< kinetic energy the merges removed, J (J/m in 2D)
  Vec3 momentum_change = Vec3::Zero();  ///< momentum the splits and merges changed (round-off)
  /// New children in their first step after the PPE (neighbour_pressure_deviation), and for
  /// comparison every interior fluid particle in those steps: count, sum and max of |deviation| [Pa].
  long long born = 0, reference = 0;
  double born_sum = 0, born_max = 0, reference_sum = 0;
};

class AdaptiveResolution {
 public:
  explicit AdaptiveResolution(const CaseParams& p);
  /// False without refinement regions: then nothing here runs, and a run is what it was
  /// without the feature.
  bool active() const { return s_.active(); }
  /// The regions that follow a body take its displacement since t = 0.
  void follow(const RigidBodies& bodies);
  /// One pass over the owned particles (ghosts current): plan, number the new particles,
  /// apply (the ghosts are dropped). `grid`: the neighbour search's cells; `cells`: the
  /// partition's. Collective. Returns true when any rank changed a particle: the caller then
  /// migrates and rebuilds the halo.
  bool pass(MPI_Comm comm, Particles& P, const CellGrid& grid, const CellGrid& cells);
  /// The id the next new particle takes (the same on every rank); -1 before the first pass
  /// sets it from the particles (largest id + 1).
  int64_t next_id() const { return next_id_; }
  void set_next_id(int64_t id) { next_id_ = id; }
  /// After the PPE of the first step since a pass that split: the pressure deviation of its
  /// new children (ids of the pass; a split's first child keeps its parent's id and is left
  /// out) and of every interior fluid particle, added to counts(). Local to this rank.
  void measure_new_pressures(const MpsModel& m, const Particles& P, const NeighborList& nl);
  const RefinementCounts& counts() const { return counts_; }
  const std::vector<RefinementRegion>& regions() const { return s_.regions; }

 private:
  RefinementSettings s_;
  std::vector<Box> box0_;     ///< each region's box at t = 0
  std::vector<Vec3> centre0_; ///< per region following a body: the body's centre at t = 0
  int dim_;
  double base_, rho_;
  Vec3 origin_;  ///< corner of the merge bins: the tank's min (the lattices' origin)
  int64_t next_id_ = -1;
  int64_t born_begin_ = 0, born_end_ = 0;  ///< ids made by the last pass that split
  RefinementCounts counts_;
};

/// Owned fluid particles by size (collective): {size: count over all ranks}.
std::map<double, long long> fluid_count_by_size(MPI_Comm comm, const Particles& P);

}  // namespace mrmps
