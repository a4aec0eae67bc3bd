#pragma once
/// @file timers.hpp
/// Wall time per phase, with one PETSc log stage per phase so -log_view shows the same split.
#include <mpi.h>
#include <petscsys.h>

#include <array>
#include <ostream>

namespace mrmps {

enum Phase { kNeighborSearch = 0, kHalo, kPpeAssembly, kPpeSolve, kOutput, kOther, kPhaseCount };

/// Phase names as printed in the table and registered as PETSc stages.
const char* phase_name(Phase p);

class PhaseTimers {
 public:
  PhaseTimers();
  /// Switch the running phase (pops the previous PETSc stage, pushes the new one).
  void enter(Phase p);
  /// Stop timing (back to no phase).
  void stop();
  double seconds(Phase p) const { return total_[p]; }
  /// Print min / avg / max over ranks of each phase (collective; rank 0 prints).
  void report(MPI_Comm comm, std::ostream& out, long steps) const;

 private:
  std::array<double, kPhaseCount> total_{};
  std::array<PetscLogStage, kPhaseCount> stage_{};
  int current_ = -1;
  double since_ = 0;
};

/// RAII: time a scope as one phase, then return to `kOther`.
class ScopedPhase {
 public:
  ScopedPhase(PhaseTimers& t, Phase p) : t_(t) { t_.enter(p); }
  ~ScopedPhase() { t_.enter(kOther); }

 private:
  PhaseTimers& t_;
};

}  // namespace mrmps
