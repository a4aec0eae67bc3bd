#pragma once
/// @file geometry.hpp
/// Initial particles from the case's primitives: a tank with wall layers, obstacles, fluid boxes.
#include "mrmps/case_config.hpp"
#include "mrmps/particles.hpp"

namespace mrmps {

/// All initial particles of the case, in a deterministic order: solid (wall, dummy) first,
/// then fluid (none inside a body), then the bodies' particles (body.cpp); `id` is the index in that order.
/// Solid lattice points take their layer from the Chebyshev distance (in lattice steps)
/// to the nearest open point: layer 1 is `wall` (in the PPE), deeper layers are `dummy`,
/// points deeper than geometry.tank.layers are not generated.
Particles generate_particles(const CaseParams& p);

/// The same particles, same order and same ids, keeping only those `store` accepts: a rank
/// builds its own cells without holding the whole set, and a filter that stores nothing
/// visits them all (the work per cell, the body particles).
Particles generate_particles(const CaseParams& p, const ParticleFilter& store);

/// Fluid boxes whose top face is not on the lattice of a level that fills their top row: the
/// top particles of that level reach above the face (by up to L), so its free surface sits
/// higher than the box says, and higher than that of a level whose lattice has the face
/// (water then flows from one level to the other, docs/case-reference.md). One message per
/// box and level, naming the key; empty when every top face is on its levels' lattices.
std::vector<std::string> surface_offsets(const CaseParams& p);

}  // namespace mrmps
