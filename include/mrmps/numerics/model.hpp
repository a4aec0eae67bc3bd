#pragma once
/// @file model.hpp
/// The settings of the numerical model and the model constants every operator reads: fluid
/// properties, kernel radii, the form of the pressure gradient, the free-surface rule.
/// Each settings struct holds the defaults of its case keys (docs/case-reference.md) in its
/// member initialisers; the case reader only overrides them.
#include "mrmps/numerics/kernel.hpp"
#include "mrmps/numerics/particles.hpp"

namespace mrmps {

/// Case section `fluid`.
struct FluidSettings {
  double density = 1000;       ///< fluid.density rho [kg/m^3]
  double viscosity = 1.0e-6;   ///< fluid.viscosity: kinematic nu [m^2/s]
  Vec3 gravity{0, -9.81, 0};   ///< fluid.gravity [m/s^2]: -9.81 along the vertical axis (for_dimension)
  /// The defaults of a case of dimension `dim`: gravity along its vertical axis (z in 3D).
  static FluidSettings for_dimension(int dim) {
    FluidSettings f;
    if (dim == 3) f.gravity = Vec3(0, 0, -9.81);
    return f;
  }
};

/// Case section `kernel`: radii in units of the particle size L (Eqs 3, 16-17).
struct KernelSettings {
  /// kernel.re: PND, gradient, divergence, surface (the paper's 2.1 gains 1.3% energy in the dam
  /// break and leaves the multi-resolution tank moving with the default gradient; docs/numerics.md)
  double re = 2.4;
  double re_lap = 4.0;  ///< kernel.re_lap: the Laplacian (viscosity and PPE); 3.1 in 3D (for_dimension)
  static KernelSettings for_dimension(int dim) {
    KernelSettings k;
    if (dim == 3) k.re_lap = 3.1;
    return k;
  }
};

/// Pair pressure of the gradient (case key ppe.gradient): Eq 5's P_i + P_j, Koshizuka et
/// al. (1998)'s P_j - P^_i, or P_j - P_i (consistent for linear fields with the correction).
enum class GradientForm { kSymmetric, kMin, kDifference };

/// The pressure gradient of Eqs 5 and 18 (case keys ppe.gradient*; docs/numerics.md).
struct GradientSettings {
  GradientForm form = GradientForm::kMin;  ///< ppe.gradient: symmetric | min | difference
  bool correction = true;             ///< ppe.gradient_correction: corrective matrix [D/n0 sum r r^T W / r^2]^-1
  bool hydrostatic_reference = true;  ///< ppe.gradient_reference: hydrostatic (pair terms on P - rho g.r) | pressure
  bool dry_walls_hydrostatic = true;  ///< ppe.gradient_dry_walls: hydrostatic | zero
};

/// Free-surface detection and pressure (case section free_surface; Eqs 14-15, method notes 4).
struct FreeSurfaceSettings {
  double pnd_low = 0.80;    ///< free_surface.pnd_low: n < pnd_low n0 is surface
  double pnd_high = 0.97;   ///< free_surface.pnd_high: n >= pnd_high n0 is interior
  double alpha = 0.9;       ///< free_surface.alpha: in between, surface if |F| > alpha |F|0 (Eq 15)
  double wall_pnd = 0.97;   ///< free_surface.wall_pnd: wall particles are surface if n < wall_pnd n0
  bool hydrostatic_pressure = true;  ///< free_surface.pressure: hydrostatic (half layer) | zero (Dirichlet P = 0)
  bool dry_walls_air = true;         ///< free_surface.dry_walls: air (dry walls above left out of F) | solid
};

/// Model constants of a run: radii factors, lattice constants, fluid properties, the choices
/// of the gradient and the surface. Built from the settings above; its members are theirs.
struct MpsModel {
  MpsModel() : MpsModel(2, FluidSettings{}, KernelSettings{}, GradientSettings{}, FreeSurfaceSettings{}) {}
  MpsModel(int dim, const FluidSettings& fluid, const KernelSettings& kernel, const GradientSettings& gradient,
           const FreeSurfaceSettings& surface);

  int dim;
  double rho, nu;
  Vec3 gravity;
  double re_factor, re_lap_factor;
  GradientForm gradient_form;  ///< pair pressure of pressure_gradient
  bool gradient_correction;    ///< multiply the gradient by [D/n0 sum r r^T W / r^2]^-1
  bool hydrostatic_reference;  ///< ppe.gradient_reference: hydrostatic (pressure_gradient)
  bool dry_walls_hydrostatic;  ///< ppe.gradient_dry_walls: hydrostatic (pressure_gradient)
  bool surface_difference;     ///< free_surface.pressure: hydrostatic: difference form on surface particles
  bool dry_walls_air;          ///< free_surface.dry_walls: air (surface_vector, Eq 14)
  LatticeConstants at_re;      ///< n0, |F|0 for PND, gradient, divergence, surface
  LatticeConstants at_lap;     ///< n0 and lambda0/l0^2 for the Laplacian

  double re(double L) const { return re_factor * L; }
  double re_lap(double L) const { return re_lap_factor * L; }
  double mass(double L) const { return particle_mass(rho, L, dim); }
  double lambda0(double L) const { return at_lap.lambda0 * L * L; }  ///< lambda0 of a level
};

}  // namespace mrmps
