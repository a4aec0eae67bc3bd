#pragma once
/// @file free_surface.hpp
/// Free-surface detection, Eqs 14-15 combined with a PND rule (method notes section 4).
#include <vector>

#include "mrmps/numerics/operators.hpp"

namespace mrmps {

/// The asymmetry vector F_i of Eq 14 (with the size factor of Eq 19).
Vec3 surface_vector(const MpsModel& m, const Particles& P, const NeighborList& nl, std::size_t i);

/// Pressure of the free-surface fluid particles (free_surface.pressure: hydrostatic): the
/// Dirichlet value rho |g| (L_i / 2) max(0, F^_i . up), the hydrostatic pressure of the half
/// layer between a particle's centre and the surface above it, with the surface's direction
/// from F_i of Eq 14 (0 on side and downward faces). Owned particles; others keep theirs.
void set_surface_pressures(const MpsModel& m, Particles& P, const NeighborList& nl);

/// Flag owned fluid, wall and body particles as free surface (P.free_surface), from their
/// number density P.number_density and Eq 14. Wall particles use the PND rule alone
/// (n < wall_pnd n0). Dummies are never surface (not in the PPE).
/// Returns the number of owned surface particles.
std::size_t detect_free_surface(const MpsModel& m, const FreeSurfaceSettings& rule, Particles& P,
                                const NeighborList& nl);

}  // namespace mrmps
