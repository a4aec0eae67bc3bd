/// @file model.cpp
/// Model constants from the model's settings.
#include "mrmps/numerics/model.hpp"

namespace mrmps {

MpsModel::MpsModel(int d, const FluidSettings& fluid, const KernelSettings& kernel, const GradientSettings& gradient,
                   const FreeSurfaceSettings& surface)
    : dim(d), rho(fluid.density), nu(fluid.viscosity), gravity(fluid.gravity), re_factor(kernel.re),
      re_lap_factor(kernel.re_lap), gradient_form(gradient.form), gradient_correction(gradient.correction),
      hydrostatic_reference(gradient.hydrostatic_reference), dry_walls_hydrostatic(gradient.dry_walls_hydrostatic),
      surface_difference(surface.hydrostatic_pressure), dry_walls_air(surface.dry_walls_air),
      at_re(lattice_constants(d, kernel.re)), at_lap(lattice_constants(d, kernel.re_lap)) {}

}  // namespace mrmps
