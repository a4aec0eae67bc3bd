#pragma once
/// @file neighbor_search.hpp
/// Cell-list neighbour search over owned + ghost particles. Lists are sorted by local index:
/// a deterministic order for a given particle order (restarts on the same rank count are
/// bitwise), and, since owned particles are sorted by cell, increasing PPE rows.
#include <cstdint>
#include <vector>

#include "mrmps/domain.hpp"
#include "mrmps/particles.hpp"

namespace mrmps {

/// Neighbour lists of the owned particles in CSR form: the neighbours of owned particle i
/// are index[offset[i] .. offset[i+1]), local indices into owned + ghosts.
struct NeighborList {
  std::vector<std::size_t> offset;
  std::vector<int32_t> index;
  std::size_t visited = 0;  ///< candidate pairs examined by the last build (search cost)

  std::size_t count(std::size_t i) const { return offset[i + 1] - offset[i]; }
  const int32_t* begin(std::size_t i) const { return index.data() + offset[i]; }
  const int32_t* end(std::size_t i) const { return index.data() + offset[i + 1]; }
};

/// Build neighbour lists of the owned particles: every j != i with |r_j - r_i| < the pair
/// radius of (i, j) for `radius_factor` (the largest radius used: re_lap), sorted by index.
/// Any cell side works: each pair of levels scans the cells its pair radius reaches, so a
/// grid with the finest pair radius as side keeps fine particles off the coarse radius.
void build_neighbor_list(const Particles& P, const CellGrid& grid, double radius_factor,
                         NeighborList& out);

}  // namespace mrmps
