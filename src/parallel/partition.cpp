/// @file partition.cpp
/// METIS partition of background cells and the neighbour sets it makes.
#include "mrmps/parallel/partition.hpp"

#include <metis.h>

#include <algorithm>

#include "mrmps/errors.hpp"

namespace mrmps {

Partition::Partition(MPI_Comm comm, const CellGrid& grid, const std::array<bool, 3>& periodic)
    : comm_(comm), grid_(grid), periodic_(periodic) {
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &size_);
  owner_.assign(grid_.count(), 0);
}

void Partition::partition(const std::vector<long>& work, const std::vector<long>* rows) {
  assign(metis_parts(work, rows));
}

std::vector<int> Partition::metis_parts(const std::vector<long>& work, const std::vector<long>* rows) const {
  const long nc = grid_.count();
  std::vector<int> part(nc, 0);
  if (size_ == 1) return part;
  if (rank_ == 0) {
    // Graph vertices: the cells, or with periodic axes the columns along them, weights summed
    // over each column's cells; edges: face neighbours along the other axes.
    std::vector<long> vertex(nc, -1), cells;  // cell -> vertex; vertex -> its cell (a column's first)
    for (long c = 0; c < nc; ++c)
      if (column_of(c) == c) {
        vertex[c] = static_cast<long>(cells.size());
        cells.push_back(c);
      }
    for (long c = 0; c < nc; ++c) vertex[c] = vertex[column_of(c)];
    const long nv = static_cast<long>(cells.size());
    const idx_t nw = rows ? 2 : 1;
    std::vector<idx_t> xadj(nv + 1, 0), adjncy, vwgt(nv * nw, 0);
    adjncy.reserve(nv * 2 * grid_.dim);
    for (long v = 0; v < nv; ++v) {
      const auto a = grid_.coords(cells[v]);
      for (int d = 0; d < grid_.dim; ++d) {
        if (periodic_[d]) continue;
        for (int s : {-1, 1}) {
          auto b = a;
          b[d] += s;
          if (b[d] < 0 || b[d] >= grid_.n[d]) continue;
          adjncy.push_back(static_cast<idx_t>(vertex[grid_.index(b)]));
        }
      }
      xadj[v + 1] = static_cast<idx_t>(adjncy.size());
    }
    for (long c = 0; c < nc; ++c) {
      vwgt[nw * vertex[c]] += static_cast<idx_t>(work[c]);  // particle work of the cell
      if (rows) vwgt[nw * vertex[c] + 1] += static_cast<idx_t>((*rows)[c]);
    }
    idx_t nvtxs = static_cast<idx_t>(nv), ncon = nw, nparts = size_, objval = 0;
    idx_t options[METIS_NOPTIONS];
    METIS_SetDefaultOptions(options);
    options[METIS_OPTION_SEED] = 1;  // deterministic partitions
    options[METIS_OPTION_CONTIG] = 1;
    std::vector<idx_t> p(nv, 0);
    int status = METIS_PartGraphKway(&nvtxs, &ncon, xadj.data(), adjncy.data(), vwgt.data(), nullptr, nullptr,
                                     &nparts, nullptr, nullptr, options, &objval, p.data());
    if (status != METIS_OK) {
      // Contiguity can fail on disconnected weights; retry without it.
      options[METIS_OPTION_CONTIG] = 0;
      status = METIS_PartGraphKway(&nvtxs, &ncon, xadj.data(), adjncy.data(), vwgt.data(), nullptr, nullptr,
                                   &nparts, nullptr, nullptr, options, &objval, p.data());
    }
    if (status != METIS_OK) part.assign(nc, -1);
    else
      for (long c = 0; c < nc; ++c) part[c] = static_cast<int>(p[vertex[c]]);
  }
  MPI_Bcast(part.data(), static_cast<int>(nc), MPI_INT, 0, comm_);
  if (part[0] < 0) throw RunError("METIS_PartGraphKway failed to partition the cell graph");
  return part;
}

long Partition::column_of(long c) const {
  if (!(periodic_[0] || periodic_[1] || periodic_[2])) return c;
  auto a = grid_.coords(c);
  for (int d = 0; d < grid_.dim; ++d)
    if (periodic_[d]) a[d] = 0;
  return grid_.index(a);
}

void Partition::assign(std::vector<int> owners) {
  if (static_cast<long>(owners.size()) != grid_.count())
    throw RunError("Partition::assign: " + std::to_string(owners.size()) + " owners for " +
                   std::to_string(grid_.count()) + " cells");
  for (int o : owners)
    if (o < 0 || o >= size_) throw RunError("Partition::assign: owner rank " + std::to_string(o) + " out of range");
  owner_ = std::move(owners);
  build_neighbor_sets();
}

int Partition::slot_of(int r) const {
  const auto it = std::lower_bound(neighbor_ranks_.begin(), neighbor_ranks_.end(), r);
  return it == neighbor_ranks_.end() || *it != r ? -1 : static_cast<int>(it - neighbor_ranks_.begin());
}

void Partition::build_neighbor_sets() {
  const long nc = grid_.count();
  std::vector<char> is_neighbor(size_, 0);
  std::vector<long> st;
  for (long c = 0; c < nc; ++c) {
    if (owner_[c] != rank_) continue;
    grid_.stencil(c, st);
    for (long s : st)
      if (owner_[s] != rank_) is_neighbor[owner_[s]] = 1;
  }
  neighbor_ranks_.clear();
  std::vector<int> slot(size_, -1);
  for (int r = 0; r < size_; ++r)
    if (is_neighbor[r]) {
      slot[r] = static_cast<int>(neighbor_ranks_.size());
      neighbor_ranks_.push_back(r);
    }
  send_slots_.assign(nc, {});
  for (long c = 0; c < nc; ++c) {
    if (owner_[c] != rank_) continue;
    grid_.stencil(c, st);
    auto& slots = send_slots_[c];
    for (long s : st) {
      const int o = owner_[s];
      if (o == rank_) continue;
      if (std::find(slots.begin(), slots.end(), slot[o]) == slots.end()) slots.push_back(slot[o]);
    }
    std::sort(slots.begin(), slots.end());
  }
}

Particles Partition::select_owned(const Particles& all) const {
  Particles P;
  std::vector<char> rec(Particles::state_bytes());
  for (std::size_t i = 0; i < all.size_all(); ++i) {
    const long c = grid_.cell_of(all.position[i]);
    if (c < 0) throw RunError("initial particle id " + std::to_string(all.id[i]) + " lies outside the cell grid");
    if (owner_[c] != rank_) continue;
    all.pack_state(i, rec.data());
    P.push_state(rec.data());
  }
  P.n_owned = P.size_all();
  return P;
}

}  // namespace mrmps
