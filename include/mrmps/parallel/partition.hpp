#pragma once
/// @file partition.hpp
/// Ownership of the background cells by ranks (method notes section 9): a METIS partition
/// of the cell graph, the neighbour ranks it makes, and which of them each owned cell
/// touches. Migration (migration.hpp) and the halo (halo.hpp) are planned from it; the load
/// balancer (balance.hpp) replaces it.
#include <mpi.h>

#include <array>
#include <vector>

#include "mrmps/numerics/cell_grid.hpp"
#include "mrmps/numerics/particles.hpp"

namespace mrmps {

class Partition {
 public:
  /// All cells on rank 0 until partition() or assign(). Along the `periodic` axes whole
  /// columns of cells go to one rank, so that every periodic image a rank needs is of a
  /// particle it holds (halo.hpp).
  Partition(MPI_Comm comm, const CellGrid& grid, const std::array<bool, 3>& periodic = {false, false, false});

  /// METIS_PartGraphKway parts (0 .. nranks-1) of the cell graph (face neighbours; with
  /// periodic axes, of the columns along them) with vertex weights `work` and, when given,
  /// `rows` as a second constraint (ncon = 2; global, per cell). Computed on rank 0 and
  /// broadcast (collective, deterministic). Throws RunError when METIS fails. 1 rank: all zeros.
  std::vector<int> metis_parts(const std::vector<long>& work, const std::vector<long>* rows = nullptr) const;
  /// assign(metis_parts(work, rows)).
  void partition(const std::vector<long>& work, const std::vector<long>* rows = nullptr);
  /// Replace the owner of every cell (the same on all ranks) and rebuild the neighbour sets;
  /// the caller then moves the particles (MigrationPlan::to_owners) and rebuilds the halo.
  void assign(std::vector<int> owners);

  /// Keep the particles of `all` that lie in this rank's cells (all ranks hold `all`).
  Particles select_owned(const Particles& all) const;

  const CellGrid& grid() const { return grid_; }
  MPI_Comm comm() const { return comm_; }
  int rank() const { return rank_; }
  int nranks() const { return size_; }
  /// Owner rank of every cell.
  const std::vector<int>& owners() const { return owner_; }
  int owner(long cell) const { return owner_[cell]; }
  /// Ranks owning a cell of the 3^D stencil of one of this rank's cells, sorted.
  const std::vector<int>& neighbor_ranks() const { return neighbor_ranks_; }
  /// Index of rank r in neighbor_ranks(), or -1.
  int slot_of(int r) const;
  /// For an owned cell: the slots (indices into neighbor_ranks()) of the other ranks whose
  /// cells touch it, sorted; empty for other cells.
  const std::vector<int>& send_slots(long cell) const { return send_slots_[cell]; }

 private:
  void build_neighbor_sets();
  /// Cell index -> column index: the cell with its periodic coordinates set to 0.
  long column_of(long c) const;

  MPI_Comm comm_;
  int rank_ = 0, size_ = 1;
  CellGrid grid_;
  std::array<bool, 3> periodic_;
  std::vector<int> owner_;
  std::vector<int> neighbor_ranks_;
  std::vector<std::vector<int>> send_slots_;
};

}  // namespace mrmps
