#pragma once
/// @file refinement.hpp
/// Adaptive resolution (docs/numerics.md, "Adaptive resolution"): fluid particles split into
/// 2^D children of half their size where a refinement region asks for a finer spacing, and
/// 2^D particles of one size merge into one of twice the size where no region needs them.
/// A particle's mass is rho L^D (kernel.hpp), so a split or a merge conserves mass exactly;
/// children take their parent's velocity and merged particles the mean of their group's, so
/// momentum and the centre of mass are conserved to round-off.
///
/// This file decides and applies; it knows nothing of ranks. The solver numbers the new
/// particles (ids independent of the rank count) and moves them to their owners.
#include <array>
#include <cstdint>
#include <vector>

#include "mrmps/numerics/box.hpp"
#include "mrmps/numerics/cell_grid.hpp"
#include "mrmps/numerics/model.hpp"
#include "mrmps/numerics/neighbor_search.hpp"
#include "mrmps/numerics/particles.hpp"

namespace mrmps {

/// A refinement region (case key resolution.refinement[]): fluid inside `box` is refined to
/// `spacing` (particles.spacing / 2^k).
struct RefinementRegion {
  Box box;               ///< resolution.refinement[].min/max, or the body's box grown by margin (moved with it)
  double spacing = 0;    ///< resolution.refinement[].spacing
  bool merge = true;     ///< resolution.refinement[].merge: false keeps particles of this spacing fine for good
  int body = -1;         ///< the body it follows (resolution.refinement[].body; -1: fixed in space)
  double margin = 0;     ///< resolution.refinement[].margin around the body [m]
};

/// Case keys resolution.refinement, resolution.merge_margin and resolution.split_clearance.
struct RefinementSettings {
  std::vector<RefinementRegion> regions;  ///< resolution.refinement[]: none switches adaptivity off
  /// resolution.merge_margin: particles merge to 2L only farther than this many 2L from
  /// every region finer than 2L (hysteresis: a particle on a region's face does not chatter)
  double merge_margin = 2.0;
  /// resolution.split_clearance: a split waits while a child would come closer than this
  /// fraction of its size to another particle (or to another split's child)
  double split_clearance = 0.5;
  bool active() const { return !regions.empty(); }
};

/// The spacing the regions ask for at x: the finest of the regions containing x, else `base`
/// (particles.spacing).
double target_spacing(const std::vector<RefinementRegion>& regions, const Vec3& x, double base);

/// True when fluid particles of size L inside `bin` may merge into particles of size 2L:
/// 2L <= base, no region finer than 2L reaches within merge_margin x 2L of the bin, and no
/// region with merge: false has spacing L.
bool may_merge(const RefinementSettings& s, const Box& bin, double L, double base);

/// Children per split: 2^D.
inline int children_per_split(int dim) { return 1 << dim; }

/// The 2^D child positions of a particle of size L at x: x + (+-L/4, +-L/4[, +-L/4]), in the
/// order of the bits of the child index (bit d set: + along axis d). On a lattice of spacing
/// L the children lie on the lattice of spacing L/2.
std::array<Vec3, 8> child_positions(int dim, const Vec3& x, double L);

/// The merge bin of a particle of size L at x: the cube of side 2L of the lattice of 2L that
/// starts at `origin` (the tank's corner). On the lattice of L a bin holds exactly 2^D particles,
/// whose merged particle lies on the lattice of 2L.
std::array<long, 3> merge_bin(const Vec3& origin, int dim, const Vec3& x, double L);
Box merge_bin_box(const Vec3& origin, int dim, const std::array<long, 3>& bin, double L);

/// Groups of 2^D particles among `members` (local indices of one bin's candidates): the
/// lowest id not yet grouped leads, and takes the 2^D - 1 nearest ungrouped members within 2L
/// of it (ties: lower id). A leader without enough of them stays. The groups depend on the
/// members' ids and positions only, not on their order.
std::vector<std::vector<std::size_t>> merge_groups(const Particles& P, std::vector<std::size_t> members, int dim);

/// The particle a group merges into: size 2L, position and velocity the group's means (equal
/// masses: centre of mass and momentum kept), pressure the mean, id the group's lowest.
struct MergedParticle {
  Vec3 position = Vec3::Zero(), velocity = Vec3::Zero();
  double pressure = 0, size = 0;
  int64_t id = -1;
  double energy_lost = 0;  ///< kinetic energy before minus after, J (J/m in 2D); >= 0
};
MergedParticle merge_particles(const Particles& P, const std::vector<std::size_t>& group, double rho, int dim);

/// What one refinement pass does on a rank: owned particles to split (by local index, in
/// id order), groups to merge, and the splits that wait for room.
struct RefinementPlan {
  std::vector<std::size_t> split;
  std::vector<std::vector<std::size_t>> merge;
  long long postponed = 0;  ///< splits that wait (split_clearance)
  bool empty() const { return split.empty() && merge.empty(); }
};

/// Plan one pass over the owned fluid particles of P (ghosts current: the split clearance
/// looks at them). `origin` is the merge bins' corner (the tank's min); `grid` any cell grid
/// covering the particles (the neighbour search's); `cells` the partition's background
/// cells. A particle splits or merges by one level at most. Merges group the candidates of
/// each bin (merge_groups), then the candidates left over in each background cell. Every
/// owned particle of a background cell is on one rank, and bins lie inside one cell
/// (case_cell_grid makes sure of it), so the groups do not depend on the rank count.
RefinementPlan plan_refinement(const RefinementSettings& s, const Particles& P, int dim, double base,
                               const Vec3& origin, const CellGrid& grid, const CellGrid& cells);

/// Kinetic energy the merges lost and the particles they made.
struct RefinementApplied {
  long long splits = 0, merges = 0;
  double energy_lost = 0;
  /// Momentum after minus before, summed over the splits and merges (kg m/s; per metre in
  /// 2D): zero but for round-off.
  Vec3 momentum_change = Vec3::Zero();
};

/// Apply a plan to the owned particles (ghosts are dropped): parents and merged groups go,
/// children and merged particles are appended. Split k's first child keeps the parent's id,
/// the others take first_new_id[k], first_new_id[k] + 1, ... (2^D - 1 ids).
RefinementApplied apply_refinement(const RefinementPlan& plan, const std::vector<int64_t>& first_new_id, double rho,
                                   int dim, Particles& P);

/// p_i minus the kernel-weighted mean pressure of its fluid neighbours within kernel.re (0
/// without any): how far a particle's pressure stands from its neighbourhood's (the
/// pressure of new children in their first step, against the same for every particle).
double neighbour_pressure_deviation(const MpsModel& m, const Particles& P, const NeighborList& nl, std::size_t i);

}  // namespace mrmps
