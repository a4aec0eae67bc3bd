#pragma once
/// @file shifting.hpp
/// Particle shifting (Lind et al. 2012, J. Comput. Phys. 231:1499), with the free-surface
/// treatment of the optimised shifting of Khayyer et al. (2017, J. Comput. Phys. 332:236):
/// a small displacement down the gradient of the particle concentration keeps the particles
/// evenly spaced where the flow stretches or compresses them. Not in the paper; off by
/// default (docs/numerics.md, "Particle shifting", has the measurements).
#include <algorithm>
#include <vector>

#include "mrmps/numerics/operators.hpp"

namespace mrmps {

/// Case section `shifting`.
struct ShiftingSettings {
  bool enabled = false;      ///< shifting.enabled
  double coefficient = 2.0;  ///< shifting.coefficient: A of D = A L_i |V_i| dt (Lind et al.: 1-6, 2 typical)
  double limit = 0.1;        ///< shifting.limit: largest |dr| as a fraction of L_i
  bool tangential = true;    ///< shifting.surface: tangential (Khayyer et al.) | none (no shift near the surface)
  /// shifting.min_density: particles whose PND is below this fraction of n0 (spray, a sheet a
  /// particle or two thick) are not shifted: their concentration gradient is that of the
  /// missing neighbours. 0: every fluid particle (Lind et al., Khayyer et al.).
  double min_density = 0.0;
};

/// What shifting did to the owned fluid in one call: particles moved and the sum and largest
/// |dr| / L_i over them.
struct ShiftStats {
  std::size_t moved = 0;
  double sum_ratio = 0;
  double max_ratio = 0;
  /// Add another call's (counts and sums add, the largest is the larger).
  void add(const ShiftStats& o) {
    moved += o.moved;
    sum_ratio += o.sum_ratio;
    max_ratio = std::max(max_ratio, o.max_ratio);
  }
};

/// The concentration gradient of particle i, the MPS form of Lind's grad C:
/// (D / n0) sum_j A_ij (r_j - r_i) W_ij / |r_ij|^2 at the PND radius, with the size factor
/// A_ij of Eq 19; 0 on a full, regular lattice, pointing towards the denser side elsewhere.
Vec3 concentration_gradient(const MpsModel& m, const Particles& P, const NeighborList& nl, std::size_t i);

/// Shifting displacements dr_i = -A L_i |V_i| dt grad C_i of the owned fluid particles into
/// `dr` (0 for the others), capped at s.limit L_i. A particle near the free surface (flagged
/// itself, or with a flagged neighbour: needs P.free_surface of the ghosts) keeps only the part
/// tangent to the surface, whose normal is F_i of Eq 14, or no shift with s.tangential false.
/// Reads the state of this step only, so the result does not depend on the partition.
ShiftStats shifting_displacements(const MpsModel& m, const ShiftingSettings& s, const Particles& P,
                                  const NeighborList& nl, double dt, std::vector<Vec3>& dr);

}  // namespace mrmps
