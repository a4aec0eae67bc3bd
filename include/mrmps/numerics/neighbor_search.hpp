#pragma once
/// @file neighbor_search.hpp
/// Cell-list neighbour search over owned + ghost particles. Lists are sorted by local index:
/// a deterministic order for a given particle order (restarts on the same rank count are
/// bitwise), and, since owned particles are sorted by cell, increasing PPE rows.
#include <cstdint>
#include <vector>

#include "mrmps/numerics/cell_grid.hpp"
#include "mrmps/numerics/particles.hpp"

namespace mrmps {

/// Neighbour lists of the owned particles in CSR form: the neighbours of owned particle i
/// are index[offset[i] .. offset[i+1]), local indices into owned + ghosts.
///
/// The near list is the subset within the pair radius of `near_factor` (kernel.re): the
/// list is built at kernel.re_lap for the Laplacian, which in 2D holds three times the pairs
/// of kernel.re, so the operators at kernel.re (PND, divergence, gradient, free surface,
/// collisions) walk the near list instead (for_each_neighbor picks it). Both are sorted by
/// index, so a sum over the near list visits the pairs within kernel.re in the order the
/// full list does: results do not change. Valid while the positions are those of the build
/// (within a time step, advance() moves particles only after its last neighbour query).
struct NeighborList {
  std::vector<std::size_t> offset;
  std::vector<int32_t> index;
  std::vector<std::size_t> near_offset;  ///< empty without a near list (near_factor 0)
  std::vector<int32_t> near_index;
  double near_factor = 0;   ///< radius factor of the near list; 0: none
  std::size_t visited = 0;  ///< candidate pairs examined by the last build (search cost)

  std::size_t count(std::size_t i) const { return offset[i + 1] - offset[i]; }
  const int32_t* begin(std::size_t i) const { return index.data() + offset[i]; }
  const int32_t* end(std::size_t i) const { return index.data() + offset[i + 1]; }
  /// The neighbours within the pair radius of factor k (and possibly more): the near list
  /// when k <= near_factor, else the full list.
  const int32_t* begin(std::size_t i, double k) const {
    return k <= near_factor ? near_index.data() + near_offset[i] : begin(i);
  }
  const int32_t* end(std::size_t i, double k) const {
    return k <= near_factor ? near_index.data() + near_offset[i + 1] : end(i);
  }
};

/// Build neighbour lists of the owned particles: every j != i with |r_j - r_i| < the pair
/// radius of (i, j) for `radius_factor` (the largest radius used: re_lap), sorted by index.
/// Any cell side works: each pair of levels scans the cells its pair radius reaches, so a
/// grid with half the finest pair radius as side keeps fine particles off the coarse radius.
/// With near_factor > 0 (at most radius_factor), also the near list of that factor.
/// With `dummies_fluid_only`, a dummy's lists hold only its fluid neighbours, and it visits
/// only the cells that hold fluid: all that a time step reads of a dummy's neighbours with
/// ppe.walls: extrapolated (its pressure, extrapolate_solid_pressure). Most dummies of a dam
/// break are dry, so they cost nothing. Output needs the full lists (the PND of the dummies).
void build_neighbor_list(const Particles& P, const CellGrid& grid, double radius_factor,
                         NeighborList& out, double near_factor = 0, bool dummies_fluid_only = false);

}  // namespace mrmps
