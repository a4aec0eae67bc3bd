/// @file lagged_preconditioner.cpp
/// The preconditioner of one step applied to the PPE of the next steps (lagged_preconditioner.hpp).
#include "mrmps/solver/lagged_preconditioner.hpp"

#include <algorithm>
#include <string>

#include "mrmps/errors.hpp"

namespace mrmps {
namespace {

void check(PetscErrorCode ierr, const char* what) {
  if (ierr) throw RunError(std::string("PETSc error in ") + what + " (code " + std::to_string(ierr) + ")");
}

}  // namespace

LaggedPreconditioner::LaggedPreconditioner(KSP ksp) {
  check(KSPGetPC(ksp, &pc_), "KSPGetPC");
  check(PetscObjectReference(reinterpret_cast<PetscObject>(pc_)), "PetscObjectReference");
  MPI_Comm comm;
  check(PetscObjectGetComm(reinterpret_cast<PetscObject>(ksp), &comm), "PetscObjectGetComm");
  PC shell;
  check(PCCreate(comm, &shell), "PCCreate");
  check(PCSetType(shell, PCSHELL), "PCSetType");
  check(PCShellSetContext(shell, this), "PCShellSetContext");
  check(PCShellSetApply(shell, apply_shell), "PCShellSetApply");
  check(PCShellSetName(shell, "lagged preconditioner (ppe.preconditioner_lag)"), "PCShellSetName");
  check(KSPSetPC(ksp, shell), "KSPSetPC");
  check(PCDestroy(&shell), "PCDestroy");  // the KSP holds it
}

LaggedPreconditioner::~LaggedPreconditioner() {
  if (x_built_) VecDestroy(&x_built_);
  if (y_built_) VecDestroy(&y_built_);
  if (pc_) PCDestroy(&pc_);
}

void LaggedPreconditioner::reset() {
  if (!built_) return;
  check(PCReset(pc_), "PCReset");
  check(VecDestroy(&x_built_), "VecDestroy");
  check(VecDestroy(&y_built_), "VecDestroy");
  built_ = false;
}

void LaggedPreconditioner::build(Mat pmat, const std::vector<int64_t>& row_ids) {
  reset();
  check(PCSetOperators(pc_, pmat, pmat), "PCSetOperators");
  check(PCSetUp(pc_), "PCSetUp");
  check(MatCreateVecs(pmat, &x_built_, &y_built_), "MatCreateVecs");
  built_ids_.resize(row_ids.size());
  for (std::size_t k = 0; k < row_ids.size(); ++k) built_ids_[k] = {row_ids[k], static_cast<PetscInt>(k)};
  std::sort(built_ids_.begin(), built_ids_.end());
  built_ = true;
  identity_ = true;
}

std::size_t LaggedPreconditioner::match(const std::vector<int64_t>& row_ids, const std::vector<double>& diag) {
  identity_ = false;
  to_built_.resize(row_ids.size());
  inv_diag_.resize(row_ids.size());
  std::size_t unmatched = 0;
  for (std::size_t k = 0; k < row_ids.size(); ++k) {
    const auto it = std::lower_bound(built_ids_.begin(), built_ids_.end(), std::make_pair(row_ids[k], PetscInt{-1}));
    const bool found = it != built_ids_.end() && it->first == row_ids[k];
    to_built_[k] = found ? it->second : -1;
    inv_diag_[k] = 1.0 / diag[k];
    unmatched += !found;
  }
  return unmatched;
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
  const PetscInt n = static_cast<PetscInt>(to_built_.size());
  const PetscScalar* xa;
  PetscScalar* xb;
  PetscCall(VecSet(x_built_, 0.0));  // build rows no row of this step matches
  PetscCall(VecGetArrayRead(x, &xa));
  PetscCall(VecGetArray(x_built_, &xb));
  for (PetscInt k = 0; k < n; ++k)
    if (to_built_[k] >= 0) xb[to_built_[k]] = xa[k];
  PetscCall(VecRestoreArray(x_built_, &xb));
  PetscCall(PCApply(pc_, x_built_, y_built_));
  const PetscScalar* yb;
  PetscScalar* ya;
  PetscCall(VecGetArrayRead(y_built_, &yb));
  PetscCall(VecGetArray(y, &ya));
  for (PetscInt k = 0; k < n; ++k) ya[k] = to_built_[k] >= 0 ? yb[to_built_[k]] : inv_diag_[k] * xa[k];
  PetscCall(VecRestoreArray(y, &ya));
  PetscCall(VecRestoreArrayRead(y_built_, &yb));
  PetscCall(VecRestoreArrayRead(x, &xa));
  PetscFunctionReturn(0);
}

}  // namespace mrmps
