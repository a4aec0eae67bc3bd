/// @file neighbor_search.cpp
/// Cell-list neighbour search (counting sort of all particles into background cells).
#include "mrmps/neighbor_search.hpp"

#include <algorithm>

#include "mrmps/kernel.hpp"

namespace mrmps {

void build_neighbor_list(const Particles& P, const CellGrid& grid, double radius_factor,
                         NeighborList& out) {
  const std::size_t n_all = P.size_all(), n = P.n_owned;
  const long nc = grid.count();
  // Bucket every particle (owned and ghost) by cell.
  std::vector<long> cell(n_all);
  std::vector<std::size_t> start(nc + 1, 0);
  for (std::size_t i = 0; i < n_all; ++i) {
    cell[i] = grid.cell_of(P.position[i]);
    if (cell[i] >= 0) ++start[cell[i] + 1];
  }
  for (long c = 0; c < nc; ++c) start[c + 1] += start[c];
  std::vector<int32_t> bucket(start[nc]);
  {
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < n_all; ++i)
      if (cell[i] >= 0) bucket[fill[cell[i]]++] = static_cast<int32_t>(i);
  }
  out.offset.assign(n + 1, 0);
  out.index.clear();
  out.index.reserve(n * 48);
  std::vector<long> st;
  std::vector<int32_t> found;
  for (std::size_t i = 0; i < n; ++i) {
    found.clear();
    const double re_i = radius_factor * P.size[i];
    grid.stencil(cell[i], st);
    for (long c : st)
      for (std::size_t k = start[c]; k < start[c + 1]; ++k) {
        const int32_t j = bucket[k];
        if (static_cast<std::size_t>(j) == i) continue;
        const double re = pair_radius(re_i, radius_factor * P.size[j]);
        if ((P.position[j] - P.position[i]).squaredNorm() < re * re) found.push_back(j);
      }
    std::sort(found.begin(), found.end(), [&](int32_t a, int32_t b) { return P.id[a] < P.id[b]; });
    out.index.insert(out.index.end(), found.begin(), found.end());
    out.offset[i + 1] = out.index.size();
  }
}

}  // namespace mrmps
