#pragma once
/// @file preflight.hpp
/// Checks of a run before it touches its output directory: what the case reader cannot see
/// alone. Each failure is bad input (CaseError, exit 2) naming the key, file and line.
#include <mpi.h>

#include "mrmps/case/case_params.hpp"

namespace mrmps {

/// Bytes a particle needs, for the memory check: about 30% above the peak measured over a
/// benchmark run (1.9 KB in 2D, 3.3 KB in 3D above start-up; docs/performance.md, "Memory").
inline double bytes_per_particle(int dim) { return dim == 2 ? 2500.0 : 5000.0; }

/// Collective. In order: a fixed time.dt no larger than the stable step at rest; the particle
/// count (first an upper bound, then the count of the generated particles, rank 0) within the
/// memory of the run's nodes; every fluid box holding particles; the PETSc options of the
/// pressure solver (check_pressure_options).
void preflight(MPI_Comm comm, const CaseParams& p);

}  // namespace mrmps
