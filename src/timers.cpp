/// @file timers.cpp
/// Phase timers and the end-of-run table.
#include "mrmps/timers.hpp"

#include <cstdio>

namespace mrmps {

const char* phase_name(Phase p) {
  static const char* names[] = {"Neighbour search", "Halo and migration", "PPE assembly", "PPE solve",
                                "Output", "Other"};
  return names[p];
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

void PhaseTimers::report(MPI_Comm comm, std::ostream& out, long steps) const {
  int size, rank;
  MPI_Comm_size(comm, &size);
  MPI_Comm_rank(comm, &rank);
  std::array<double, kPhaseCount> mn{}, mx{}, sum{};
  MPI_Reduce(total_.data(), mn.data(), kPhaseCount, MPI_DOUBLE, MPI_MIN, 0, comm);
  MPI_Reduce(total_.data(), mx.data(), kPhaseCount, MPI_DOUBLE, MPI_MAX, 0, comm);
  MPI_Reduce(total_.data(), sum.data(), kPhaseCount, MPI_DOUBLE, MPI_SUM, 0, comm);
  if (rank != 0) return;
  double all = 0;
  for (int p = 0; p < kPhaseCount; ++p) all += sum[p] / size;
  char line[200];
  out << "\nWall time per phase over " << size << " rank(s), " << steps << " steps:\n";
  std::snprintf(line, sizeof line, "  %-20s %10s %10s %10s %8s %12s\n", "phase", "min [s]", "avg [s]",
                "max [s]", "share", "avg ms/step");
  out << line;
  for (int p = 0; p < kPhaseCount; ++p) {
    const double avg = sum[p] / size;
    std::snprintf(line, sizeof line, "  %-20s %10.3f %10.3f %10.3f %7.1f%% %12.3f\n", phase_name(Phase(p)), mn[p],
                  avg, mx[p], all > 0 ? 100 * avg / all : 0.0, steps > 0 ? 1e3 * avg / steps : 0.0);
    out << line;
  }
  std::snprintf(line, sizeof line, "  %-20s %10s %10.3f\n", "total", "", all);
  out << line;
}

}  // namespace mrmps
