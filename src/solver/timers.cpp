/// @file timers.cpp
/// Phase timers and the end-of-run table.
#include "mrmps/solver/timers.hpp"

#include <cstdio>

namespace mrmps {

const char* phase_name(Phase p) {
  static const char* names[] = {"Neighbour search", "Halo and migration", "Operators", "Refinement",
                                "PPE assembly",     "PPE solve",          "Output",    "Other"};
  return names[p];
}

const char* phase_key(Phase p) {
  static const char* keys[] = {"neighbours", "halo",      "operators", "refinement",
                                "ppe_assembly", "ppe_solve", "output",    "other"};
  return keys[p];
}

PhaseTimers::PhaseTimers() {
  for (int p = 0; p < kPhaseCount; ++p) PetscLogStageRegister(phase_name(Phase(p)), &stage_[p]);
}

void PhaseTimers::enter(Phase p) {
  const double now = MPI_Wtime();
  if (current_ >= 0) {
    total_[current_] += now - since_;
    PetscLogStagePop();
  }
  current_ = p;
  since_ = now;
  PetscLogStagePush(stage_[p]);
}

void PhaseTimers::stop() {
  if (current_ < 0) return;
  total_[current_] += MPI_Wtime() - since_;
  PetscLogStagePop();
  current_ = -1;
}

PhaseTimers::Spread PhaseTimers::spread(MPI_Comm comm) const {
  int size;
  MPI_Comm_size(comm, &size);
  Spread s;
  MPI_Allreduce(total_.data(), s.min.data(), kPhaseCount, MPI_DOUBLE, MPI_MIN, comm);
  MPI_Allreduce(total_.data(), s.max.data(), kPhaseCount, MPI_DOUBLE, MPI_MAX, comm);
  MPI_Allreduce(total_.data(), s.avg.data(), kPhaseCount, MPI_DOUBLE, MPI_SUM, comm);
  for (double& a : s.avg) a /= size;
  return s;
}

void PhaseTimers::report(const Spread& s, int nranks, std::ostream& out, long steps) {
  double all = 0;
  for (int p = 0; p < kPhaseCount; ++p) all += s.avg[p];
  char line[200];
  out << "\nWall time per phase over " << nranks << " rank(s), " << steps << " steps:\n";
  std::snprintf(line, sizeof line, "  %-20s %10s %10s %10s %8s %12s\n", "phase", "min [s]", "avg [s]",
                "max [s]", "share", "avg ms/step");
  out << line;
  for (int p = 0; p < kPhaseCount; ++p) {
    const double avg = s.avg[p];
    std::snprintf(line, sizeof line, "  %-20s %10.3f %10.3f %10.3f %7.1f%% %12.3f\n", phase_name(Phase(p)), s.min[p],
                  avg, s.max[p], all > 0 ? 100 * avg / all : 0.0, steps > 0 ? 1e3 * avg / steps : 0.0);
    out << line;
  }
  std::snprintf(line, sizeof line, "  %-20s %10s %10.3f\n", "total", "", all);
  out << line;
}

}  // namespace mrmps
