#pragma once
/// @file time_step.hpp
/// The time step (method notes 5; docs/numerics.md): one global step for all levels, limited
/// by the finest particle size.
#include <algorithm>
#include <cmath>

#include "mrmps/solver/settings.hpp"

namespace mrmps {

/// The adaptive step: the smallest of time.dt_max (or C sqrt(L_min / |g|)), the Courant limit
/// C L_min / |v|max (with vmax > 0), the pressure-stiffness limit C_p L_min / c_p (with
/// c_p = sqrt(P_ref / rho) > 0) and the viscous limit f L_min^2 / nu (with nu > 0).
inline double adaptive_dt(const TimeSettings& ts, double l_min, double vmax, double c_pressure, double nu, double g) {
  double dt = ts.dt_max > 0 ? ts.dt_max : (g > 0 ? ts.courant * std::sqrt(l_min / g) : 1e-3);
  if (vmax > 0) dt = std::min(dt, ts.courant * l_min / vmax);
  if (c_pressure > 0) dt = std::min(dt, ts.pressure_courant * l_min / c_pressure);
  if (nu > 0) dt = std::min(dt, ts.viscous_factor * l_min * l_min / nu);
  return dt;
}

}  // namespace mrmps
