#pragma once
/// @file domain.hpp
/// Domain decomposition: background cells partitioned with METIS, migration of particles
/// between ranks, and ghost layers by halo exchange (method notes section 9).
#include <mpi.h>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "mrmps/particles.hpp"

namespace mrmps {

/// A uniform grid of background cells covering the region particles may occupy.
struct CellGrid {
  Vec3 origin = Vec3::Zero();
  double h = 1;                    ///< cell side: the largest pair radius
  std::array<long, 3> n{1, 1, 1};  ///< cells per axis (n[2] = 1 in 2D)
  int dim = 2;

  long count() const { return n[0] * n[1] * n[2]; }
  /// Cell of a point, or -1 outside the grid.
  long cell_of(const Vec3& x) const;
  std::array<long, 3> coords(long c) const { return {c % n[0], (c / n[0]) % n[1], c / (n[0] * n[1])}; }
  long index(const std::array<long, 3>& a) const { return a[0] + n[0] * (a[1] + n[1] * a[2]); }
  /// Cells of the 3^D stencil around c (c included), inside the grid.
  void stencil(long c, std::vector<long>& out) const;
};

/// A run stops with this when the state cannot go on (particle left the domain, ...).
struct RunError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// Collective error check: when any rank has a non-empty `local_error`, every rank throws
/// RunError with the message of the lowest such rank. Keeps all ranks in step on failure.
void collective_error(MPI_Comm comm, const std::string& local_error);

/// Ownership of cells by ranks, and the communication plans built from it.
class Domain {
 public:
  Domain(MPI_Comm comm, const CellGrid& grid);

  /// Partition the cells with METIS_PartGraphKway on the cell graph (face neighbours),
  /// vertex weights = `work` (global, per cell; balance.hpp), and with `rows` a second
  /// constraint (the PPE-row kinds per cell), balanced too. 1 rank: all cells own.
  void partition(const std::vector<long>& work, const std::vector<long>* rows = nullptr);
  /// METIS_PartGraphKway parts (0 .. nranks-1) of the cell graph with vertex weights `work`
  /// and, when given, `rows` (ncon = 2; global, per cell); computed on rank 0 and broadcast
  /// (collective, deterministic).
  /// Throws RunError when METIS fails. 1 rank: all zeros.
  std::vector<int> metis_parts(const std::vector<long>& work, const std::vector<long>* rows = nullptr) const;
  /// Owner rank of every cell.
  const std::vector<int>& cell_owners() const { return cell_owner_; }
  /// Replace the owner of every cell (same on all ranks) and rebuild the neighbour sets;
  /// the caller then moves the particles (redistribute) and rebuilds the halo.
  void set_cell_owners(std::vector<int> owners);
  /// Keep the particles of `all` that lie in this rank's cells (all ranks hold `all`).
  Particles select_owned(const Particles& all) const;

  /// Send owned particles whose cell belongs to another rank to that rank; drops ghosts.
  /// Neighbour ranks only: throws RunError for a particle outside the grid or moved past a
  /// neighbour rank (a too large time step). After a new partition use redistribute.
  void migrate(Particles& P, long step);
  /// Send every owned particle to the owner of its cell, whichever rank that is (all-to-all,
  /// for a new partition: set_cell_owners); drops ghosts. Collective.
  void redistribute(Particles& P);
  /// Order owned particles by cell of the order grid (counting sort): memory locality for
  /// every loop.
  void sort_by_cell(Particles& P) const;
  /// The grid sort_by_cell orders by (default: the partition's grid). The solver gives the
  /// neighbour search's grid, whose cells are half the finest pair radius: the search then finds
  /// candidates in index order, and fine particles of one search cell sit together (with
  /// several sizes the partition's cells are the coarsest pair radius).
  void set_order_grid(const CellGrid& g) { order_grid_ = g; }
  /// Periodic axes (geometry.periodic): the faces lo[d] and hi[d] are one. migrate() wraps
  /// owned positions into [lo, hi); build_halo() adds image ghosts, copies shifted by the
  /// period of every owned or ghost particle within `radius` (the largest pair radius) of a
  /// periodic face, which exchange() refreshes from their sources; and the partition gives
  /// whole columns along the periodic axes to one rank, so that every image a rank needs is
  /// of a particle it holds. The period must be at least `radius`.
  void set_periodic(const std::array<bool, 3>& axes, const Vec3& lo, const Vec3& hi, double radius);
  /// Number of image ghosts of the last halo (the last ghosts of P).
  std::size_t image_count() const { return image_source_.size(); }
  /// Create ghosts: copies of owned particles in cells next to other ranks' cells.
  void build_halo(Particles& P);

  /// Refresh the ghost entries of one field from their owners (after build_halo).
  template <class T>
  void exchange(std::vector<T>& field) const {
    exchange_bytes(reinterpret_cast<char*>(field.data()), sizeof(T));
  }

  const CellGrid& grid() const { return grid_; }
  int rank() const { return rank_; }
  int nranks() const { return size_; }
  MPI_Comm comm() const { return comm_; }
  int owner(long cell) const { return cell_owner_[cell]; }
  const std::vector<int>& neighbor_ranks() const { return neighbor_ranks_; }
  /// Ghost particles sent in the last halo (summed over neighbours).
  std::size_t halo_sent() const;
  /// Halo by pair radius (issue 3): with k > 0 (the Laplacian radius factor, the largest
  /// radius of any operator), particle i goes to rank r only when it lies closer than
  /// k (L_i + L_max(c))/2 to a cell c of r, L_max(c) the largest particle in c (Eqs 16-17).
  /// With k = 0 every particle of a cell next to r goes (one whole cell of ghosts).
  void set_halo_radius_factor(double k) { halo_k_ = k; }

 private:
  void build_neighbor_sets();
  void exchange_bytes(char* data, std::size_t elem) const;
  void exchange_ghosts(char* data, std::size_t elem) const;  ///< the MPI part of exchange_bytes
  /// Largest particle size of every owned cell next to another rank, sent to that rank;
  /// fills foreign_lmax_ for the cells of other ranks next to this one.
  void exchange_cell_sizes(const Particles& P);
  /// True when owned particle i is within a pair radius of a cell of the rank of `slot`
  /// among `stencil`, the 3^D cells around i's cell (see set_halo_radius_factor).
  bool needed_by(const Particles& P, std::size_t i, int slot, const std::vector<long>& stencil) const;

  MPI_Comm comm_;
  int rank_ = 0, size_ = 1;
  CellGrid grid_;
  CellGrid order_grid_;  ///< set_order_grid
  std::vector<int> cell_owner_;
  std::vector<int> neighbor_ranks_;                 ///< sorted
  std::vector<std::vector<int>> cell_send_slots_;  ///< per cell: indices into neighbor_ranks_
  // Halo plan: for each neighbour slot, local indices sent; ghosts received per slot.
  std::vector<std::vector<int32_t>> send_index_;
  std::vector<int> recv_count_;
  std::size_t ghost_begin_ = 0;
  double halo_k_ = 0;                ///< set_halo_radius_factor
  std::vector<double> foreign_lmax_;  ///< per cell: largest size in a neighbour rank's cell (0: none)
  std::array<bool, 3> periodic_{false, false, false};  ///< set_periodic
  Vec3 period_lo_ = Vec3::Zero(), period_hi_ = Vec3::Zero();
  double image_radius_ = 0;
  std::vector<int32_t> image_source_;  ///< per image ghost (after the MPI ghosts): local index copied
  bool any_periodic() const { return periodic_[0] || periodic_[1] || periodic_[2]; }
  void wrap_positions(Particles& P) const;
  void add_images(Particles& P);
  /// Cell index -> column index: the cell with its periodic coordinates set to 0.
  long column_of(long c) const;
  std::vector<long> foreign_cells_;   ///< cells set in foreign_lmax_ (to reset them)
};

}  // namespace mrmps
