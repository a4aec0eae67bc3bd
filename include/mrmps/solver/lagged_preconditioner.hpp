#pragma once
/// @file lagged_preconditioner.hpp
/// A preconditioner (BoomerAMG by default) built on the PPE matrix of one step and applied to
/// the matrices of the next steps (ppe.preconditioner_lag). The rows change between steps
/// (particles join and leave the free surface, cross ranks, split and merge), so a row of a
/// later step is matched to the row of the build step by its particle's id and size (a split
/// or merged particle keeps one of the old ids at another size: not a match), on whichever
/// rank that row lives: with S the selection of the matched rows and D the diagonal of the others,
///   M^-1 = S^T B^-1 S + D^-1 on the unmatched rows,
/// which is symmetric positive definite whenever B^-1 is, as CG needs.
#include <petscksp.h>

#include <cstdint>
#include <utility>
#include <vector>

namespace mrmps {

class LaggedPreconditioner {
 public:
  /// Takes over the configured preconditioner of `ksp` and gives the KSP a shell that applies it.
  explicit LaggedPreconditioner(KSP ksp);
  ~LaggedPreconditioner();
  LaggedPreconditioner(const LaggedPreconditioner&) = delete;
  LaggedPreconditioner& operator=(const LaggedPreconditioner&) = delete;

  /// Free the hierarchy (before a rebuild step assembles its matrices).
  void reset();
  /// Build on `pmat`, whose local row k is the particle with id `row_ids[k]` and size
  /// `row_sizes[k]` (collective).
  void build(Mat pmat, const std::vector<int64_t>& row_ids, const std::vector<double>& row_sizes);
  /// Match this step's rows (global rows from `row_begin`, local row k: particle `row_ids[k]`
  /// of size `row_sizes[k]`) with the rows of the build step on any rank (collective); returns
  /// the number of rows without a match on all ranks. When more than `give_up` rows are not on
  /// their build rank (a rebalance moved them), returns that count at once, without the search
  /// across ranks: the caller builds afresh.
  long long match(MPI_Comm comm, PetscInt row_begin, const std::vector<int64_t>& row_ids,
                  const std::vector<double>& row_sizes, long long give_up);
  /// The diagonal of this step's matrix (local rows), the preconditioner of the unmatched rows.
  void set_diagonal(const std::vector<double>& diag);
  bool built() const { return built_; }

 private:
  static PetscErrorCode apply_shell(PC shell, Vec x, Vec y);
  PetscErrorCode apply(Vec x, Vec y);
  void drop_scatter();

  PC pc_ = nullptr;                            ///< the configured preconditioner (hypre)
  bool built_ = false, identity_ = true;       ///< identity_: this step's rows are the build's
  Vec x_built_ = nullptr, y_built_ = nullptr;  ///< vectors of the build step's layout
  PetscInt built_begin_ = 0;                   ///< first global row of this rank at the build
  std::vector<std::pair<int64_t, PetscInt>> built_ids_;  ///< (id, local row) of the build, by id
  std::vector<double> built_sizes_;                      ///< particle size of each local build row
  std::vector<PetscInt> from_, to_;  ///< matched rows: this step's global row -> the build's
  VecScatter scatter_ = nullptr;     ///< from_ -> to_, made at the first application of a step
  std::vector<double> inv_diag_;     ///< 1 / diagonal of this step's rows
};

}  // namespace mrmps
