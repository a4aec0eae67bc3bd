#pragma once
/// @file timers.hpp
/// Wall time per phase, with one PETSc log stage per phase so -log_view shows the same split.
#include <mpi.h>
#include <petscsys.h>

#include <array>
#include <ostream>

namespace mrmps {

/// The phases of a step: the neighbour search; halo exchanges, migration and the cell sort;
/// the particle operators (PND, free surface, viscosity, divergence, pressure gradient,
/// collisions, wall pressures); adaptive refinement (splits and merges, and the migration and
/// halo they need); the PPE's assembly and solve; output; the rest (time step, bodies,
/// balance checks).
enum Phase {
  kNeighborSearch = 0, kHalo, kOperators, kRefinement, kPpeAssembly, kPpeSolve, kOutput, kOther, kPhaseCount
};

/// Phase names as printed in the table and registered as PETSc stages.
const char* phase_name(Phase p);
/// Phase keys of OUTDIR/summary.json ("neighbours", "halo", "operators", ...).
const char* phase_key(Phase p);

class PhaseTimers {
 public:
  PhaseTimers();
  /// Switch the running phase (pops the previous PETSc stage, pushes the new one).
  void enter(Phase p);
  /// Stop timing (back to no phase).
  void stop();
  double seconds(Phase p) const { return total_[p]; }
  /// Min, average and max over ranks of each phase's seconds (collective; every rank gets them).
  struct Spread {
    std::array<double, kPhaseCount> min{}, avg{}, max{};
  };
  Spread spread(MPI_Comm comm) const;
  /// Print min / avg / max over ranks of each phase (rank 0 prints `s`, from spread()).
  static void report(const Spread& s, int nranks, std::ostream& out, long steps);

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
