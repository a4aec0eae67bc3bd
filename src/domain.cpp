/// @file domain.cpp
/// METIS partition of background cells, migration, halo (ghost) construction and exchange.
#include "mrmps/domain.hpp"
#include "mrmps/kernel.hpp"

#include <metis.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numeric>
#include <sstream>

namespace mrmps {

long CellGrid::cell_of(const Vec3& x) const {
  std::array<long, 3> a{0, 0, 0};
  for (int d = 0; d < dim; ++d) {
    const double s = (x[d] - origin[d]) / h;
    if (!(s >= 0) || s >= double(n[d])) return -1;  // also rejects NaN
    a[d] = static_cast<long>(s);
  }
  return index(a);
}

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

void collective_error(MPI_Comm comm, const std::string& local_error) {
  int rank, size;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  int mine = local_error.empty() ? size : rank, first = size;
  MPI_Allreduce(&mine, &first, 1, MPI_INT, MPI_MIN, comm);
  if (first == size) return;
  int len = static_cast<int>(local_error.size());
  MPI_Bcast(&len, 1, MPI_INT, first, comm);
  std::string msg = rank == first ? local_error : std::string(len, ' ');
  MPI_Bcast(msg.data(), len, MPI_CHAR, first, comm);
  throw RunError(msg);
}

Domain::Domain(MPI_Comm comm, const CellGrid& grid) : comm_(comm), grid_(grid), order_grid_(grid) {
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &size_);
  cell_owner_.assign(grid_.count(), 0);
}

void Domain::partition(const std::vector<long>& work, const std::vector<long>* rows) { set_cell_owners(metis_parts(work, rows)); }

std::vector<int> Domain::metis_parts(const std::vector<long>& work, const std::vector<long>* rows) const {
  const long nc = grid_.count();
  std::vector<int> part(nc, 0);
  if (size_ == 1) return part;
  if (rank_ == 0) {
    // Graph vertices: the cells, or with periodic axes the columns along them (set_periodic),
    // weights summed over each column's cells; edges: face neighbours along the other axes.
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

long Domain::column_of(long c) const {
  if (!any_periodic()) return c;
  auto a = grid_.coords(c);
  for (int d = 0; d < grid_.dim; ++d)
    if (periodic_[d]) a[d] = 0;
  return grid_.index(a);
}

void Domain::set_periodic(const std::array<bool, 3>& axes, const Vec3& lo, const Vec3& hi, double radius) {
  periodic_ = axes;
  period_lo_ = lo;
  period_hi_ = hi;
  image_radius_ = radius;
}

void Domain::wrap_positions(Particles& P) const {
  for (int d = 0; d < grid_.dim; ++d) {
    if (!periodic_[d]) continue;
    const double lo = period_lo_[d], hi = period_hi_[d], period = hi - lo;
    for (std::size_t i = 0; i < P.n_owned; ++i) {
      double& x = P.position[i][d];
      if (x < lo) x += period;
      else if (x >= hi) x -= period;
    }
  }
}

void Domain::add_images(Particles& P) {
  image_source_.clear();
  for (int d = 0; d < grid_.dim; ++d) {
    if (!periodic_[d]) continue;
    const double lo = period_lo_[d], hi = period_hi_[d], period = hi - lo;
    // Owned, ghosts and the images of earlier axes (their corners need images too).
    const std::size_t n = P.size_all();
    for (std::size_t i = 0; i < n; ++i) {
      const double x = P.position[i][d];
      for (const double shift : {period, -period}) {
        if (shift > 0 ? !(x < lo + image_radius_) : !(x >= hi - image_radius_)) continue;
        ParticleRecord r = pack_record(P, i);
        r.x[d] += shift;
        push_record(P, r);
        image_source_.push_back(static_cast<int32_t>(i));
      }
    }
  }
}

void Domain::set_cell_owners(std::vector<int> owners) {
  if (static_cast<long>(owners.size()) != grid_.count())
    throw RunError("set_cell_owners: " + std::to_string(owners.size()) + " owners for " +
                   std::to_string(grid_.count()) + " cells");
  for (int o : owners)
    if (o < 0 || o >= size_) throw RunError("set_cell_owners: owner rank " + std::to_string(o) + " out of range");
  cell_owner_ = std::move(owners);
  build_neighbor_sets();
}

void Domain::build_neighbor_sets() {
  const long nc = grid_.count();
  std::vector<char> is_neighbor(size_, 0);
  std::vector<long> st;
  for (long c = 0; c < nc; ++c) {
    if (cell_owner_[c] != rank_) continue;
    grid_.stencil(c, st);
    for (long s : st)
      if (cell_owner_[s] != rank_) is_neighbor[cell_owner_[s]] = 1;
  }
  neighbor_ranks_.clear();
  std::vector<int> slot_of(size_, -1);
  for (int r = 0; r < size_; ++r)
    if (is_neighbor[r]) {
      slot_of[r] = static_cast<int>(neighbor_ranks_.size());
      neighbor_ranks_.push_back(r);
    }
  cell_send_slots_.assign(nc, {});
  for (long c = 0; c < nc; ++c) {
    if (cell_owner_[c] != rank_) continue;
    grid_.stencil(c, st);
    auto& slots = cell_send_slots_[c];
    for (long s : st) {
      const int o = cell_owner_[s];
      if (o == rank_) continue;
      if (std::find(slots.begin(), slots.end(), slot_of[o]) == slots.end()) slots.push_back(slot_of[o]);
    }
    std::sort(slots.begin(), slots.end());
  }
}

Particles Domain::select_owned(const Particles& all) const {
  Particles P;
  for (std::size_t i = 0; i < all.size_all(); ++i) {
    const long c = grid_.cell_of(all.position[i]);
    if (c < 0) throw RunError("initial particle id " + std::to_string(all.id[i]) + " lies outside the cell grid");
    if (cell_owner_[c] == rank_) push_record(P, pack_record(all, i));
  }
  P.n_owned = P.size_all();
  return P;
}

namespace {

/// Exchange variable-length buffers of records with the neighbour ranks.
template <class T>
std::vector<T> neighbor_exchange(MPI_Comm comm, const std::vector<int>& ranks,
                                 const std::vector<std::vector<T>>& send, std::vector<int>* counts_out) {
  const std::size_t nn = ranks.size();
  std::vector<int> scount(nn), rcount(nn, 0);
  std::vector<MPI_Request> req;
  req.reserve(2 * nn);
  for (std::size_t s = 0; s < nn; ++s) {
    scount[s] = static_cast<int>(send[s].size());
    req.emplace_back();
    MPI_Irecv(&rcount[s], 1, MPI_INT, ranks[s], 71, comm, &req.back());
    req.emplace_back();
    MPI_Isend(&scount[s], 1, MPI_INT, ranks[s], 71, comm, &req.back());
  }
  MPI_Waitall(static_cast<int>(req.size()), req.data(), MPI_STATUSES_IGNORE);
  req.clear();
  std::size_t total = 0;
  std::vector<std::size_t> offset(nn + 1, 0);
  for (std::size_t s = 0; s < nn; ++s) offset[s + 1] = offset[s] + rcount[s];
  total = offset[nn];
  std::vector<T> recv(total);
  for (std::size_t s = 0; s < nn; ++s) {
    req.emplace_back();
    MPI_Irecv(recv.data() + offset[s], static_cast<int>(rcount[s] * sizeof(T)), MPI_BYTE, ranks[s], 72,
              comm, &req.back());
    req.emplace_back();
    MPI_Isend(send[s].data(), static_cast<int>(send[s].size() * sizeof(T)), MPI_BYTE, ranks[s], 72, comm,
              &req.back());
  }
  MPI_Waitall(static_cast<int>(req.size()), req.data(), MPI_STATUSES_IGNORE);
  if (counts_out) *counts_out = rcount;
  return recv;
}

/// Pack the owned particles with dest[i] >= 0 into send[dest[i]] and compact the others in
/// place (their order kept); ghosts must have been dropped.
std::vector<std::vector<ParticleRecord>> take_leavers(Particles& P, const std::vector<int>& dest,
                                                      std::size_t nslots) {
  std::vector<std::vector<ParticleRecord>> send(nslots);
  std::size_t w = 0;
  for (std::size_t i = 0; i < P.n_owned; ++i) {
    if (dest[i] >= 0) {
      send[dest[i]].push_back(pack_record(P, i));
      continue;
    }
    if (w != i) {
      P.position[w] = P.position[i];
      P.velocity[w] = P.velocity[i];
      P.pressure[w] = P.pressure[i];
      P.kind[w] = P.kind[i];
      P.size[w] = P.size[i];
      P.id[w] = P.id[i];
    }
    ++w;
  }
  P.resize(w);
  P.n_owned = w;
  return send;
}

}  // namespace

void Domain::migrate(Particles& P, long step) {
  P.drop_ghosts();
  wrap_positions(P);
  const std::size_t nn = neighbor_ranks_.size();
  // First pass: destination slot of every owned particle (-1 stays here), and errors.
  std::vector<int> dest(P.n_owned, -1);
  std::string error;
  for (std::size_t i = 0; i < P.n_owned && error.empty(); ++i) {
    const long c = grid_.cell_of(P.position[i]);
    if (c < 0) {
      std::ostringstream s;  // only here: one per particle and step cost 1% of the run
      s << "step " << step << ": particle id " << P.id[i] << " (kind " << P.kind[i] << ") left the domain at ("
        << P.position[i].transpose() << ")";
      error = s.str();
      break;
    }
    const int o = cell_owner_[c];
    if (o == rank_) continue;
    const auto it = std::lower_bound(neighbor_ranks_.begin(), neighbor_ranks_.end(), o);
    if (it == neighbor_ranks_.end() || *it != o) {
      std::ostringstream s;
      s << "step " << step << ": particle id " << P.id[i] << " moved more than one cell in a step (to rank "
        << o << "); the time step is too large";
      error = s.str();
      break;
    }
    dest[i] = static_cast<int>(it - neighbor_ranks_.begin());
  }
  collective_error(comm_, error);  // nothing has changed when this throws
  auto send = take_leavers(P, dest, nn);
  if (size_ == 1) return;
  const auto recv = neighbor_exchange(comm_, neighbor_ranks_, send, nullptr);
  for (const auto& r : recv) push_record(P, r);
  P.n_owned = P.size_all();
}

void Domain::redistribute(Particles& P) {
  P.drop_ghosts();
  // Destination rank of every owned particle (-1 stays here).
  std::vector<int> dest(P.n_owned, -1);
  std::string error;
  for (std::size_t i = 0; i < P.n_owned; ++i) {
    const long c = grid_.cell_of(P.position[i]);
    if (c < 0) {
      error = "redistribute: particle id " + std::to_string(P.id[i]) + " lies outside the cell grid";
      break;
    }
    if (cell_owner_[c] != rank_) dest[i] = cell_owner_[c];
  }
  collective_error(comm_, error);
  auto send = take_leavers(P, dest, size_);
  if (size_ == 1) return;
  // Counts, then records, from every rank to every rank (in bytes).
  const int rec = static_cast<int>(sizeof(ParticleRecord));
  std::vector<int> scount(size_), rcount(size_), sdispl(size_ + 1, 0), rdispl(size_ + 1, 0);
  for (int r = 0; r < size_; ++r) scount[r] = static_cast<int>(send[r].size()) * rec;
  MPI_Alltoall(scount.data(), 1, MPI_INT, rcount.data(), 1, MPI_INT, comm_);
  for (int r = 0; r < size_; ++r) {
    sdispl[r + 1] = sdispl[r] + scount[r];
    rdispl[r + 1] = rdispl[r] + rcount[r];
  }
  std::vector<char> sbuf(sdispl[size_]), rbuf(rdispl[size_]);
  for (int r = 0; r < size_; ++r)
    if (!send[r].empty()) std::memcpy(sbuf.data() + sdispl[r], send[r].data(), scount[r]);
  MPI_Alltoallv(sbuf.data(), scount.data(), sdispl.data(), MPI_BYTE, rbuf.data(), rcount.data(), rdispl.data(),
                MPI_BYTE, comm_);
  const std::size_t nrecv = rbuf.size() / sizeof(ParticleRecord);
  for (std::size_t k = 0; k < nrecv; ++k) {
    ParticleRecord r;
    std::memcpy(&r, rbuf.data() + k * sizeof(ParticleRecord), sizeof r);
    push_record(P, r);
  }
  P.n_owned = P.size_all();
}

void Domain::sort_by_cell(Particles& P) const {
  const std::size_t n = P.n_owned;
  const long nc = order_grid_.count();
  std::vector<long> cell(n);
  std::vector<std::size_t> start(nc + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    cell[i] = order_grid_.cell_of(P.position[i]);
    ++start[cell[i] + 1];
  }
  for (long c = 0; c < nc; ++c) start[c + 1] += start[c];
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[start[cell[i]]++] = i;
  auto permute = [&](auto& v) {
    auto copy = v;
    for (std::size_t k = 0; k < n; ++k) v[k] = copy[order[k]];
  };
  permute(P.position);
  permute(P.velocity);
  permute(P.pressure);
  permute(P.kind);
  permute(P.size);
  permute(P.id);
}

void Domain::exchange_cell_sizes(const Particles& P) {
  for (long c : foreign_cells_) foreign_lmax_[c] = 0;
  foreign_cells_.clear();
  foreign_lmax_.resize(grid_.count(), 0.0);
  std::vector<double> lmax(grid_.count(), 0.0);  // owned cells
  for (std::size_t i = 0; i < P.n_owned; ++i) {
    const long c = grid_.cell_of(P.position[i]);
    lmax[c] = std::max(lmax[c], P.size[i]);
  }
  struct CellSize {
    long cell;
    double lmax;
  };
  std::vector<std::vector<CellSize>> send(neighbor_ranks_.size());
  for (long c = 0; c < grid_.count(); ++c)
    if (cell_owner_[c] == rank_ && lmax[c] > 0)
      for (int slot : cell_send_slots_[c]) send[slot].push_back({c, lmax[c]});
  for (const CellSize& r : neighbor_exchange(comm_, neighbor_ranks_, send, nullptr)) {
    foreign_lmax_[r.cell] = r.lmax;
    foreign_cells_.push_back(r.cell);
  }
}

bool Domain::needed_by(const Particles& P, std::size_t i, int slot, const std::vector<long>& stencil) const {
  const Vec3& x = P.position[i];
  for (long s : stencil) {
    if (cell_owner_[s] != neighbor_ranks_[slot] || !(foreign_lmax_[s] > 0)) continue;
    const auto a = grid_.coords(s);
    double d2 = 0;  // squared distance from x to the box of cell s
    for (int d = 0; d < grid_.dim; ++d) {
      const double lo = grid_.origin[d] + a[d] * grid_.h, hi = lo + grid_.h;
      const double e = std::max({0.0, lo - x[d], x[d] - hi});
      d2 += e * e;
    }
    const double re = pair_radius(halo_k_ * P.size[i], halo_k_ * foreign_lmax_[s]);  // Eqs 16-17
    if (d2 < re * re * (1 + 1e-9)) return true;
  }
  return false;
}

void Domain::build_halo(Particles& P) {
  P.drop_ghosts();
  const std::size_t nn = neighbor_ranks_.size();
  send_index_.assign(nn, {});
  std::vector<std::vector<ParticleRecord>> send(nn);
  if (halo_k_ > 0 && nn > 0) exchange_cell_sizes(P);
  std::vector<long> stencil;  // of cell c_st: owned particles are sorted by cell
  long c_st = -1;
  for (std::size_t i = 0; i < P.n_owned; ++i) {
    const long c = grid_.cell_of(P.position[i]);
    if (halo_k_ > 0 && !cell_send_slots_[c].empty() && c != c_st) {
      grid_.stencil(c, stencil);
      c_st = c;
    }
    for (int slot : cell_send_slots_[c]) {
      if (halo_k_ > 0 && !needed_by(P, i, slot, stencil)) continue;
      send_index_[slot].push_back(static_cast<int32_t>(i));
      send[slot].push_back(pack_record(P, i));
    }
  }
  ghost_begin_ = P.n_owned;
  recv_count_.clear();
  if (nn > 0)
    for (const auto& r : neighbor_exchange(comm_, neighbor_ranks_, send, &recv_count_)) push_record(P, r);
  add_images(P);
}

std::size_t Domain::halo_sent() const {
  std::size_t s = 0;
  for (const auto& v : send_index_) s += v.size();
  return s;
}

void Domain::exchange_bytes(char* data, std::size_t elem) const {
  exchange_ghosts(data, elem);
  // Image ghosts after the MPI ghosts, in creation order (an image may copy an earlier one).
  std::size_t image = ghost_begin_;
  for (int c : recv_count_) image += static_cast<std::size_t>(c);
  for (const int32_t src : image_source_) {
    std::memcpy(data + image * elem, data + static_cast<std::size_t>(src) * elem, elem);
    ++image;
  }
}

void Domain::exchange_ghosts(char* data, std::size_t elem) const {
  const std::size_t nn = neighbor_ranks_.size();
  if (nn == 0) return;
  std::vector<std::vector<char>> sbuf(nn);
  std::vector<MPI_Request> req;
  req.reserve(2 * nn);
  std::size_t offset = ghost_begin_;
  for (std::size_t s = 0; s < nn; ++s) {
    req.emplace_back();
    MPI_Irecv(data + offset * elem, static_cast<int>(recv_count_[s] * elem), MPI_BYTE, neighbor_ranks_[s], 73,
              comm_, &req.back());
    offset += recv_count_[s];
  }
  for (std::size_t s = 0; s < nn; ++s) {
    sbuf[s].resize(send_index_[s].size() * elem);
    for (std::size_t k = 0; k < send_index_[s].size(); ++k)
      std::copy(data + send_index_[s][k] * elem, data + (send_index_[s][k] + 1) * elem, sbuf[s].data() + k * elem);
    req.emplace_back();
    MPI_Isend(sbuf[s].data(), static_cast<int>(sbuf[s].size()), MPI_BYTE, neighbor_ranks_[s], 73, comm_,
              &req.back());
  }
  MPI_Waitall(static_cast<int>(req.size()), req.data(), MPI_STATUSES_IGNORE);
}

}  // namespace mrmps
