#pragma once
/// @file cell_grid.hpp
/// Background cells: the unit of the neighbour search, of ownership between ranks and of the
/// memory order of the particles; and the periodic axes of the domain.
#include <array>
#include <cstddef>
#include <vector>

#include "mrmps/numerics/particles.hpp"

namespace mrmps {

/// A uniform grid of background cells covering the region particles may occupy.
struct CellGrid {
  Vec3 origin = Vec3::Zero();
  double h = 1;                    ///< cell side
  std::array<long, 3> n{1, 1, 1};  ///< cells per axis (n[2] = 1 in 2D)
  int dim = 2;

  long count() const { return n[0] * n[1] * n[2]; }
  /// Cell of a point, or -1 outside the grid (also for NaN).
  long cell_of(const Vec3& x) const {
    std::array<long, 3> a{0, 0, 0};
    for (int d = 0; d < dim; ++d) {
      const double s = (x[d] - origin[d]) / h;
      if (!(s >= 0) || s >= double(n[d])) return -1;
      a[d] = static_cast<long>(s);
    }
    return index(a);
  }
  std::array<long, 3> coords(long c) const { return {c % n[0], (c / n[0]) % n[1], c / (n[0] * n[1])}; }
  long index(const std::array<long, 3>& a) const { return a[0] + n[0] * (a[1] + n[1] * a[2]); }
  /// Cells of the 3^D stencil around c (c included), inside the grid.
  void stencil(long c, std::vector<long>& out) const;
};

/// A grid over the extent of `g` with cells of side h (the neighbour search's: half the finest
/// pair radius, so fine particles do not scan the coarse radius).
CellGrid with_cell_side(const CellGrid& g, double h);

/// The order of the owned particles sorted by cell of `grid` (a stable counting sort): the
/// permutation Particles::permute_owned applies. Every owned particle must lie in the grid.
std::vector<std::size_t> cell_order(const CellGrid& grid, const Particles& P);

/// Periodic axes of the domain (case key geometry.periodic): along an axis d with axis[d],
/// the faces lo[d] and hi[d] are one.
struct Periodicity {
  std::array<bool, 3> axis{false, false, false};
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
  bool any() const { return axis[0] || axis[1] || axis[2]; }
  /// Wrap the owned positions into [lo, hi) along the periodic axes.
  void wrap(Particles& P) const;
};

}  // namespace mrmps
