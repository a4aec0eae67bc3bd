#pragma once
/// @file geometry.hpp
/// Initial particles from the case's primitives: a tank with wall layers, obstacles, fluid boxes.
#include "mrmps/case_config.hpp"
#include "mrmps/particles.hpp"

namespace mrmps {

/// All initial particles of the case, in a deterministic order: solid (wall, dummy) first,
/// then fluid (none inside a body), then the bodies' particles (body.cpp); `id` is the index in that order. Every rank generates the same list.
/// Solid lattice points take their layer from the Chebyshev distance (in lattice steps)
/// to the nearest open point: layer 1 is `wall` (in the PPE), deeper layers are `dummy`,
/// points deeper than geometry.tank.layers are not generated.
Particles generate_particles(const CaseParams& p);

}  // namespace mrmps
