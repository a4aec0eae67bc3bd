#pragma once
/// @file petsc_check.hpp
/// A PETSc error code turned into RunError, naming the call (the pressure solver's files).
#include <petscsys.h>

#include <string>

#include "mrmps/errors.hpp"

namespace mrmps {

/// Throws RunError "PETSc error in WHAT (code N)" for a non-zero `ierr`.
inline void check_petsc(PetscErrorCode ierr, const char* what) {
  if (ierr) throw RunError(std::string("PETSc error in ") + what + " (code " + std::to_string(ierr) + ")");
}

}  // namespace mrmps
