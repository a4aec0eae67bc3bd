#pragma once
/// Test helpers: particles on a square / cubic lattice.
#include <random>

#include "mrmps/numerics/cell_grid.hpp"
#include "mrmps/numerics/neighbor_search.hpp"
#include "mrmps/numerics/operators.hpp"

namespace mrmps::test {

/// n^D fluid particles of spacing l0 from the origin, optionally shifted at random by
/// up to `jitter` l0 per axis; ids in lattice order.
inline Particles lattice(int dim, int n, double l0, double jitter = 0, unsigned seed = 7) {
  Particles P;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-jitter, jitter);
  const int nz = dim == 3 ? n : 1;
  int64_t id = 0;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        Vec3 x(i * l0, j * l0, dim == 3 ? k * l0 : 0.0);
        for (int d = 0; d < dim; ++d) x[d] += u(rng) * l0;
        P.push_back(x, Vec3::Zero(), 0.0, kFluid, l0, id++);
      }
  P.n_owned = P.size_all();
  return P;
}

/// A cell grid around the lattice with cells of side h.
inline CellGrid grid_for(int dim, int n, double l0, double h) {
  CellGrid g;
  g.dim = dim;
  g.h = h;
  for (int d = 0; d < dim; ++d) {
    g.origin[d] = -2 * h;
    g.n[d] = static_cast<long>((n * l0 + 4 * h) / h) + 1;
  }
  return g;
}

/// A model with the given radii factors (uniform fluid, rho 1000) and the gradient of the
/// paper, Eq 18 as written: no corrective matrix, no hydrostatic reference, no dry-wall
/// continuation (the case defaults add those; tests of them set them).
inline MpsModel model(int dim, double re, double re_lap) {
  FluidSettings fluid;
  fluid.gravity = Vec3::Zero();
  GradientSettings gradient;
  gradient.correction = false;
  gradient.hydrostatic_reference = false;
  gradient.dry_walls_hydrostatic = false;
  return MpsModel(dim, fluid, KernelSettings{re, re_lap}, gradient, FreeSurfaceSettings{});
}

}  // namespace mrmps::test
