/// @file halo.cpp
/// Ghost construction (pair-radius filter, periodic images) and the gather of ghost fields.
#include "mrmps/parallel/halo.hpp"

#include <algorithm>

#include "mrmps/numerics/kernel.hpp"
#include "mrmps/parallel/collective.hpp"

namespace mrmps {

void HaloPlan::set_periodic(const Periodicity& periodic, double radius) {
  periodic_ = periodic;
  image_radius_ = radius;
}

void HaloPlan::exchange_cell_sizes(const Partition& part, const Particles& P) {
  const CellGrid& grid = part.grid();
  for (long c : foreign_cells_) foreign_lmax_[c] = 0;
  foreign_cells_.clear();
  foreign_lmax_.resize(grid.count(), 0.0);
  std::vector<double> lmax(grid.count(), 0.0);  // owned cells
  for (std::size_t i = 0; i < P.n_owned; ++i) {
    const long c = grid.cell_of(P.position[i]);
    lmax[c] = std::max(lmax[c], P.size[i]);
  }
  struct CellSize {
    long cell;
    double lmax;
  };
  std::vector<std::vector<CellSize>> send(part.neighbor_ranks().size());
  for (long c = 0; c < grid.count(); ++c)
    if (part.owner(c) == part.rank() && lmax[c] > 0)
      for (int slot : part.send_slots(c)) send[slot].push_back({c, lmax[c]});
  for (const CellSize& r : neighbor_exchange(part.comm(), part.neighbor_ranks(), send, nullptr)) {
    foreign_lmax_[r.cell] = r.lmax;
    foreign_cells_.push_back(r.cell);
  }
}

bool HaloPlan::needed_by(const Partition& part, const Particles& P, std::size_t i, int slot,
                         const std::vector<long>& stencil) const {
  const CellGrid& grid = part.grid();
  const Vec3& x = P.position[i];
  for (long s : stencil) {
    if (part.owner(s) != part.neighbor_ranks()[slot] || !(foreign_lmax_[s] > 0)) continue;
    const auto a = grid.coords(s);
    double d2 = 0;  // squared distance from x to the box of cell s
    for (int d = 0; d < grid.dim; ++d) {
      const double lo = grid.origin[d] + a[d] * grid.h, hi = lo + grid.h;
      const double e = std::max({0.0, lo - x[d], x[d] - hi});
      d2 += e * e;
    }
    const double re = pair_radius(radius_factor_ * P.size[i], radius_factor_ * foreign_lmax_[s]);  // Eqs 16-17
    if (d2 < re * re * (1 + 1e-9)) return true;
  }
  return false;
}

void HaloPlan::add_images(Particles& P) {
  image_source_.clear();
  for (int d = 0; d < 3; ++d) {
    if (!periodic_.axis[d]) continue;
    const double lo = periodic_.lo[d], hi = periodic_.hi[d], period = hi - lo;
    // Owned, ghosts and the images of earlier axes (their corners need images too).
    const std::size_t n = P.size_all();
    for (std::size_t i = 0; i < n; ++i) {
      const double x = P.position[i][d];
      for (const double shift : {period, -period}) {
        if (shift > 0 ? !(x < lo + image_radius_) : !(x >= hi - image_radius_)) continue;
        P.push_copy(i);
        P.position.back()[d] += shift;
        image_source_.push_back(static_cast<int32_t>(i));
      }
    }
  }
}

void HaloPlan::build(const Partition& part, Particles& P) {
  P.drop_ghosts();
  comm_ = part.comm();
  ranks_ = part.neighbor_ranks();
  const std::size_t nn = ranks_.size(), rec = Particles::state_bytes();
  send_index_.assign(nn, {});
  std::vector<std::vector<char>> send(nn);
  if (radius_factor_ > 0 && nn > 0) exchange_cell_sizes(part, P);
  std::vector<long> stencil;  // of cell c_st: owned particles are sorted by cell
  long c_st = -1;
  for (std::size_t i = 0; i < P.n_owned; ++i) {
    const long c = part.grid().cell_of(P.position[i]);
    const std::vector<int>& slots = part.send_slots(c);
    if (radius_factor_ > 0 && !slots.empty() && c != c_st) {
      part.grid().stencil(c, stencil);
      c_st = c;
    }
    for (int slot : slots) {
      if (radius_factor_ > 0 && !needed_by(part, P, i, slot, stencil)) continue;
      send_index_[slot].push_back(static_cast<int32_t>(i));
      send[slot].resize(send[slot].size() + rec);
      P.pack_state(i, send[slot].data() + send[slot].size() - rec);
    }
  }
  ghost_begin_ = P.n_owned;
  recv_count_.assign(nn, 0);
  if (nn > 0) {
    std::vector<int> bytes;
    const std::vector<char> recv = neighbor_exchange(comm_, ranks_, send, &bytes);
    for (std::size_t s = 0; s < nn; ++s) recv_count_[s] = bytes[s] / static_cast<int>(rec);
    P.reserve(P.size_all() + recv.size() / rec);
    for (std::size_t k = 0; k < recv.size(); k += rec) P.push_state(recv.data() + k);
  }
  add_images(P);
}

std::size_t HaloPlan::sent() const {
  std::size_t s = 0;
  for (const auto& v : send_index_) s += v.size();
  return s;
}

void HaloPlan::gather_bytes(char* data, std::size_t elem) const {
  exchange_ghosts(data, elem);
  // Image ghosts after the MPI ghosts, in creation order (an image may copy an earlier one).
  std::size_t image = ghost_begin_;
  for (int c : recv_count_) image += static_cast<std::size_t>(c);
  for (const int32_t src : image_source_) {
    std::memcpy(data + image * elem, data + static_cast<std::size_t>(src) * elem, elem);
    ++image;
  }
}

void HaloPlan::exchange_ghosts(char* data, std::size_t elem) const {
  const std::size_t nn = ranks_.size();
  if (nn == 0) return;
  std::vector<std::vector<char>> sbuf(nn);
  std::vector<MPI_Request> req;
  req.reserve(2 * nn);
  std::size_t offset = ghost_begin_;
  for (std::size_t s = 0; s < nn; ++s) {
    req.emplace_back();
    MPI_Irecv(data + offset * elem, static_cast<int>(recv_count_[s] * elem), MPI_BYTE, ranks_[s], 73, comm_,
              &req.back());
    offset += recv_count_[s];
  }
  for (std::size_t s = 0; s < nn; ++s) {
    sbuf[s].resize(send_index_[s].size() * elem);
    for (std::size_t k = 0; k < send_index_[s].size(); ++k)
      std::copy(data + send_index_[s][k] * elem, data + (send_index_[s][k] + 1) * elem, sbuf[s].data() + k * elem);
    req.emplace_back();
    MPI_Isend(sbuf[s].data(), static_cast<int>(sbuf[s].size()), MPI_BYTE, ranks_[s], 73, comm_, &req.back());
  }
  MPI_Waitall(static_cast<int>(req.size()), req.data(), MPI_STATUSES_IGNORE);
}

}  // namespace mrmps
