/// @file lagged_preconditioner.cpp
/// The preconditioner of one step applied to the PPE of the next steps (lagged_preconditioner.hpp).
#include "mrmps/solver/lagged_preconditioner.hpp"

#include <algorithm>
#include "mrmps/parallel/collective.hpp"
#include "mrmps/solver/petsc_check.hpp"

namespace mrmps {

LaggedPreconditioner::LaggedPreconditioner(KSP ksp) {
  check_petsc(KSPGetPC(ksp, &pc_), "KSPGetPC");
  check_petsc(PetscObjectReference(reinterpret_cast<PetscObject>(pc_)), "PetscObjectReference");
  MPI_Comm comm;
  check_petsc(PetscObjectGetComm(reinterpret_cast<PetscObject>(ksp), &comm), "PetscObjectGetComm");
  PC shell;
  check_petsc(PCCreate(comm, &shell), "PCCreate");
  check_petsc(PCSetType(shell, PCSHELL), "PCSetType");
  check_petsc(PCShellSetContext(shell, this), "PCShellSetContext");
  check_petsc(PCShellSetApply(shell, apply_shell), "PCShellSetApply");
  check_petsc(PCShellSetName(shell, "lagged preconditioner (ppe.preconditioner_lag)"), "PCShellSetName");
  check_petsc(KSPSetPC(ksp, shell), "KSPSetPC");
  check_petsc(PCDestroy(&shell), "PCDestroy");  // the KSP holds it
}

LaggedPreconditioner::~LaggedPreconditioner() {
  if (scatter_) VecScatterDestroy(&scatter_);
  if (x_built_) VecDestroy(&x_built_);
  if (y_built_) VecDestroy(&y_built_);
  if (pc_) PCDestroy(&pc_);
}

void LaggedPreconditioner::drop_scatter() {
  if (scatter_) check_petsc(VecScatterDestroy(&scatter_), "VecScatterDestroy");
}

void LaggedPreconditioner::reset() {
  drop_scatter();
  if (!built_) return;
  check_petsc(PCReset(pc_), "PCReset");
  check_petsc(VecDestroy(&x_built_), "VecDestroy");
  check_petsc(VecDestroy(&y_built_), "VecDestroy");
  built_ = false;
}

void LaggedPreconditioner::build(Mat pmat, const std::vector<int64_t>& row_ids, const std::vector<double>& row_sizes) {
  reset();
  check_petsc(PCSetOperators(pc_, pmat, pmat), "PCSetOperators");
  check_petsc(PCSetUp(pc_), "PCSetUp");
  check_petsc(MatCreateVecs(pmat, &x_built_, &y_built_), "MatCreateVecs");
  check_petsc(VecGetOwnershipRange(x_built_, &built_begin_, nullptr), "VecGetOwnershipRange");
  built_ids_.resize(row_ids.size());
  for (std::size_t k = 0; k < row_ids.size(); ++k) built_ids_[k] = {row_ids[k], static_cast<PetscInt>(k)};
  std::sort(built_ids_.begin(), built_ids_.end());
  built_sizes_ = row_sizes;
  built_ = true;
  identity_ = true;
}

namespace {

/// A row looked for on the other ranks: its particle's id and size.
struct RowKey {
  int64_t id;
  double size;
};

}  // namespace

long long LaggedPreconditioner::match(MPI_Comm comm, PetscInt row_begin, const std::vector<int64_t>& row_ids,
                                      const std::vector<double>& row_sizes, long long give_up) {
  identity_ = false;
  drop_scatter();
  from_.clear();
  to_.clear();
  // The build row of particle `id` at size `size` on this rank (global), or -1.
  auto built_row = [&](int64_t id, double size) -> long long {
    const auto it = std::lower_bound(built_ids_.begin(), built_ids_.end(), std::make_pair(id, PetscInt{-1}));
    if (it == built_ids_.end() || it->first != id || built_sizes_[it->second] != size) return -1;
    return built_begin_ + it->second;
  };
  std::vector<RowKey> missing;
  std::vector<PetscInt> missing_row;
  for (std::size_t k = 0; k < row_ids.size(); ++k) {
    const long long g = built_row(row_ids[k], row_sizes[k]);
    if (g >= 0) {
      from_.push_back(row_begin + static_cast<PetscInt>(k));
      to_.push_back(static_cast<PetscInt>(g));
    } else {
      missing.push_back({row_ids[k], row_sizes[k]});
      missing_row.push_back(row_begin + static_cast<PetscInt>(k));
    }
  }
  long long n_missing = static_cast<long long>(missing.size()), all_missing = 0;
  MPI_Allreduce(&n_missing, &all_missing, 1, MPI_LONG_LONG, MPI_SUM, comm);
  if (all_missing > give_up) return all_missing;
  // Particles that crossed a rank since the build have their build row on another rank: every
  // rank answers for the ids it held (an id is on one rank at a time).
  const std::vector<RowKey> asked = all_gather_concat(comm, missing);
  std::vector<long long> answer(asked.size());
  for (std::size_t a = 0; a < asked.size(); ++a) answer[a] = built_row(asked[a].id, asked[a].size);
  MPI_Allreduce(MPI_IN_PLACE, answer.data(), static_cast<int>(answer.size()), MPI_LONG_LONG, MPI_MAX, comm);
  long long first = 0;
  MPI_Exscan(&n_missing, &first, 1, MPI_LONG_LONG, MPI_SUM, comm);
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  if (rank == 0) first = 0;
  long long unmatched = 0;
  for (std::size_t m = 0; m < missing.size(); ++m) {
    const long long g = answer[static_cast<std::size_t>(first) + m];
    if (g < 0) {
      ++unmatched;
      continue;
    }
    from_.push_back(missing_row[m]);
    to_.push_back(static_cast<PetscInt>(g));
  }
  MPI_Allreduce(MPI_IN_PLACE, &unmatched, 1, MPI_LONG_LONG, MPI_SUM, comm);
  return unmatched;
}

void LaggedPreconditioner::set_diagonal(const std::vector<double>& diag) {
  inv_diag_.resize(diag.size());
  for (std::size_t k = 0; k < diag.size(); ++k) inv_diag_[k] = 1.0 / diag[k];
}

PetscErrorCode LaggedPreconditioner::apply_shell(PC shell, Vec x, Vec y) {
  void* self = nullptr;
  PetscCall(PCShellGetContext(shell, &self));
  return static_cast<LaggedPreconditioner*>(self)->apply(x, y);
}

PetscErrorCode LaggedPreconditioner::apply(Vec x, Vec y) {
  PetscFunctionBeginUser;
  if (identity_) {  // the build step: its own rows
    PetscCall(PCApply(pc_, x, y));
    PetscFunctionReturn(0);
  }
  if (!scatter_) {  // this step's layout is x's: the plan of the matched rows
    MPI_Comm comm;
    PetscCall(PetscObjectGetComm(reinterpret_cast<PetscObject>(x), &comm));
    IS from, to;
    PetscCall(ISCreateGeneral(comm, static_cast<PetscInt>(from_.size()), from_.data(), PETSC_USE_POINTER, &from));
    PetscCall(ISCreateGeneral(comm, static_cast<PetscInt>(to_.size()), to_.data(), PETSC_USE_POINTER, &to));
    PetscCall(VecScatterCreate(x, from, x_built_, to, &scatter_));
    PetscCall(ISDestroy(&from));
    PetscCall(ISDestroy(&to));
  }
  PetscCall(VecSet(x_built_, 0.0));  // build rows no row of this step matches
  PetscCall(VecScatterBegin(scatter_, x, x_built_, INSERT_VALUES, SCATTER_FORWARD));
  PetscCall(VecScatterEnd(scatter_, x, x_built_, INSERT_VALUES, SCATTER_FORWARD));
  PetscCall(PCApply(pc_, x_built_, y_built_));
  // Jacobi everywhere, then the matched rows overwritten with the V-cycle's result.
  const PetscScalar* xa;
  PetscScalar* ya;
  PetscInt n;
  PetscCall(VecGetLocalSize(y, &n));
  PetscCall(VecGetArrayRead(x, &xa));
  PetscCall(VecGetArray(y, &ya));
  for (PetscInt k = 0; k < n; ++k) ya[k] = inv_diag_[k] * xa[k];
  PetscCall(VecRestoreArray(y, &ya));
  PetscCall(VecRestoreArrayRead(x, &xa));
  PetscCall(VecScatterBegin(scatter_, y_built_, y, INSERT_VALUES, SCATTER_REVERSE));
  PetscCall(VecScatterEnd(scatter_, y_built_, y, INSERT_VALUES, SCATTER_REVERSE));
  PetscFunctionReturn(0);
}

}  // namespace mrmps
