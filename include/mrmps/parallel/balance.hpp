#pragma once
/// @file balance.hpp
/// Dynamic load balance: work per cell, imbalance over ranks, a METIS repartition
/// relabelled to keep cells on their rank, and a deliberately bad initial partition for tests.
///
/// Work of a particle: 1 for every owned particle (neighbour search, PND, operators) plus 1
/// for the kinds that can be PPE rows (fluid, the first wall layer, body surfaces), i.e.
/// fluid, wall and body-surface particles weigh 2, dummies 1.
/// Imbalance = max over ranks of owned work / mean.
#include <mpi.h>

#include <array>
#include <fstream>
#include <ostream>
#include <string>
#include <vector>

#include "mrmps/numerics/cell_grid.hpp"
#include "mrmps/numerics/particles.hpp"
#include "mrmps/parallel/partition.hpp"

namespace mrmps {

/// Work weight of one particle of `kind` (see the file comment).
inline long particle_work(int32_t kind) { return kind == kFluid || is_wall_layer(kind) ? 2 : 1; }

/// 1 for the kinds that can be PPE rows, 0 for dummies: METIS's second constraint, so that
/// the PPE rows are balanced as well as the particles (wall-heavy 3D tanks, docs/performance.md).
inline long row_work(int32_t kind) { return particle_work(kind) - 1; }

/// Add one particle (position x, kind, id) to the work per cell (and, with `rows`, to the
/// row_work per cell); throws RunError naming the id when x is outside the cell grid.
void add_cell_work(const CellGrid& g, const Vec3& x, int32_t kind, int64_t id, std::vector<long>& work,
                   std::vector<long>* rows);

/// Work per cell of particles [0, n) of P, on this rank only (callers reduce over ranks);
/// with `rows`, also the row_work per cell.
std::vector<long> cell_work(const CellGrid& g, const Particles& P, std::size_t n, std::vector<long>* rows = nullptr);
/// Work of the particles this rank owns.
long owned_work(const Particles& P);
/// max / mean over ranks of `work` (collective; 1 when the mean is 0).
double work_imbalance(MPI_Comm comm, long work);
/// max / mean over parts of the work of cells assigned by `owner` (serial).
double partition_imbalance(const std::vector<int>& owner, const std::vector<long>& work, int nparts);

/// Overlap of two partitions: work (then cell count) of the cells that `owner` and
/// `relabelled` give to the same rank.
struct Overlap {
  long work = 0, cells = 0;
};
Overlap partition_overlap(const std::vector<int>& owner, const std::vector<int>& relabelled,
                          const std::vector<long>& work);

/// Relabel the parts of `part` (0..nparts-1) as ranks so that the overlap with `old_owner`
/// is large: greedy assignment on the nparts x nparts overlap matrix (work, then cells,
/// then lowest labels), largest entry first, each part and rank used once. Returns the
/// owner of every cell. Not the optimum in general (a 1/2-approximation of it).
std::vector<int> remap_to_overlap(const std::vector<int>& old_owner, const std::vector<int>& part,
                                  const std::vector<long>& work, int nparts);

/// balance.initial: slabs_skewed. Slabs of whole cell columns along axis 0: rank 0 takes the
/// first columns up to (1 + 1/nparts)/2 of the work (half way between its fair share and
/// all of it: imbalance 1.5 at 2 ranks, 2.5 at 4), the other ranks split the rest evenly.
std::vector<int> skewed_slab_owners(const CellGrid& g, const std::vector<long>& work, int nparts);

/// What a rebalance did (on every rank).
struct RebalanceReport {
  bool moved = false;        ///< false: METIS found no partition better than the current one
  double before = 1, after = 1;  ///< imbalance before and after (after = before if !moved)
  double cells_moved = 0;    ///< fraction of occupied cells (work > 0) that changed rank
  double work_moved = 0;     ///< fraction of the work that changed rank
  double work_moved_naive = 0;  ///< the same had METIS's part numbers been used as ranks
  double ms = 0;             ///< wall time, max over ranks
};

/// Repartition the cells with METIS on the current work per cell, relabel to overlap the
/// current partition (remap_to_overlap), and when the imbalance improves assign it and move
/// the particles (MigrationPlan::to_owners; the ghosts are dropped: the caller sorts the
/// particles by cell and rebuilds the halo). Collective; 1 rank: no-op.
RebalanceReport rebalance(Partition& part, Particles& P);

/// The balance checks of a run (case keys balance.threshold, balance.check_every): the
/// imbalance after every step, a rebalance at checks where it could exceed the threshold by
/// the next check (the current imbalance plus twice its largest growth between two of the
/// last kDriftWindow checks, and at least kMinMargin; after an attempt that found no better
/// partition, only once the imbalance has grown by kMinMargin over the one it could not
/// improve), one log line per attempt, and OUTDIR/balance.csv (rank 0, one row per check).
class LoadBalancer {
 public:
  /// `out_dir` empty: no balance.csv. Collective (measures the initial imbalance).
  /// `resume_step` >= 0 (a restart from that step): balance.csv keeps its rows up to that
  /// step and goes on; otherwise a new balance.csv.
  LoadBalancer(const Partition& part, const Particles& P, double threshold, long check_every,
               const std::string& out_dir, long resume_step = -1);
  /// After the migration of step `step` (collective). Returns true when it moved particles to
  /// a new partition: the caller then sorts them by cell and rebuilds the halo.
  bool after_step(Partition& part, Particles& P, long step, double t, std::ostream& log);
  double imbalance() const { return imbalance_; }          ///< after the last step
  double max_imbalance() const { return max_imbalance_; }  ///< over the run, before rebalances
  long rebalances() const { return rebalances_; }
  /// "load balance: ..." summary line.
  std::string summary() const;
  /// The history the next checks depend on (last checked imbalance, the one METIS could not
  /// improve, the drift window and its position) and the run's summary counts, as numbers
  /// for a checkpoint (attribute balance_state, docs/output.md).
  std::vector<double> history() const;
  /// Continue from history() of a run on the same rank count (a restart): the checks then
  /// act at the same steps as in the uninterrupted run. Throws RunError on a wrong size.
  void set_history(const std::vector<double>& h);

 private:
  double threshold_;
  long check_every_;
  int nranks_;
  double imbalance_ = 1, max_imbalance_ = 1, total_ms_ = 0;
  double last_checked_ = 1;  ///< imbalance after the last check (after its rebalance, if any)
  double unimproved_ = 0;    ///< imbalance METIS could not improve at the last attempt (0: none)
  static constexpr std::size_t kDriftWindow = 8;
  static constexpr double kMinMargin = 0.002;  ///< smallest margin below the threshold
  std::array<double, kDriftWindow> drift_{};  ///< growth of the imbalance between checks
  std::size_t checks_ = 0;
  long rebalances_ = 0;
  std::ofstream csv_;
};

}  // namespace mrmps
