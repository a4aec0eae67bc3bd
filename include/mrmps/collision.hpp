#pragma once
/// @file collision.hpp
/// Particle collision model (Koshizuka et al. 1998; Lee et al. 2011): pairs closer than
/// `distance_ratio` times their mean size that approach each other lose the approaching
/// part of their relative normal velocity, scaled by (1 + restitution). Off by default in
/// the paper; the method notes allow it when a measurement shows it is needed
/// (docs/numerics.md has the measurement).
#include "mrmps/neighbor_search.hpp"
#include "mrmps/operators.hpp"

namespace mrmps {

struct CollisionSettings {
  bool enabled = false;         ///< collision.enabled
  double distance_ratio = 0.85; ///< collision.distance (fraction of the pair's mean size)
  double restitution = 0.2;     ///< collision.restitution
};

/// Correct the velocities of owned fluid particles (Jacobi: every pair from the velocities
/// before the call, so the result does not depend on the order or the partition; pairwise
/// momentum-conserving between fluid particles; solids are immovable).
/// Returns the number of owned particles corrected.
std::size_t apply_collisions(const MpsModel& m, const CollisionSettings& c, Particles& P, const NeighborList& nl,
                             std::vector<Vec3>& work);

}  // namespace mrmps
