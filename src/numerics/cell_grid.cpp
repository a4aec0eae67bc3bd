/// @file cell_grid.cpp
/// Background cells, the cell order of particles, periodic wrapping.
#include "mrmps/numerics/cell_grid.hpp"

#include <algorithm>
#include <cmath>

namespace mrmps {

void CellGrid::stencil(long c, std::vector<long>& out) const {
  out.clear();
  const auto a = coords(c);
  const int kz = dim == 3 ? 1 : 0;
  for (long k = -kz; k <= kz; ++k)
    for (long j = -1; j <= 1; ++j)
      for (long i = -1; i <= 1; ++i) {
        const std::array<long, 3> b{a[0] + i, a[1] + j, a[2] + k};
        if (b[0] < 0 || b[1] < 0 || b[2] < 0 || b[0] >= n[0] || b[1] >= n[1] || b[2] >= n[2]) continue;
        out.push_back(index(b));
      }
}

CellGrid with_cell_side(const CellGrid& g, double h) {
  CellGrid out = g;
  out.h = h;
  for (int d = 0; d < g.dim; ++d)
    out.n[d] = std::max<long>(1, static_cast<long>(std::ceil(g.n[d] * g.h / h - 1e-9)));
  return out;
}

std::vector<std::size_t> cell_order(const CellGrid& grid, const Particles& P) {
  const std::size_t n = P.n_owned;
  const long nc = grid.count();
  std::vector<long> cell(n);
  std::vector<std::size_t> start(nc + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    cell[i] = grid.cell_of(P.position[i]);
    ++start[cell[i] + 1];
  }
  for (long c = 0; c < nc; ++c) start[c + 1] += start[c];
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[start[cell[i]]++] = i;
  return order;
}

void Periodicity::wrap(Particles& P) const {
  for (int d = 0; d < 3; ++d) {
    if (!axis[d]) continue;
    const double period = hi[d] - lo[d];
    for (std::size_t i = 0; i < P.n_owned; ++i) {
      double& x = P.position[i][d];
      if (x < lo[d]) x += period;
      else if (x >= hi[d]) x -= period;
    }
  }
}

}  // namespace mrmps
