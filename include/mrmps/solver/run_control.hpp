#pragma once
/// @file run_control.hpp
/// Control of a running job: stop signals (SIGTERM from the batch system, SIGINT, SIGUSR1),
/// when checkpoints are due, and the one-line run status file OUTDIR/status (docs/output.md).
#include <mpi.h>

#include <string>

namespace mrmps {

/// Install handlers for SIGTERM, SIGINT and SIGUSR1 that only record the signal; the time
/// loop stops after the current step. Call after PetscInitialize (it installs its own).
void install_stop_handlers();
/// The last stop signal this rank received (0: none).
int stop_signal();
/// "SIGTERM", "SIGINT", "SIGUSR1" or "signal N".
std::string signal_name(int sig);

/// What all ranks agreed on after a step.
struct RunControl {
  bool checkpoint = false;  ///< a checkpoint is due on some rank
  int signal = 0;           ///< a stop signal some rank received (0: none)
};
/// One MPI_Allreduce (MPI_MAX of two ints) per step: a signal or a wall-clock deadline seen
/// by any rank is acted on by all ranks after the same step.
RunControl agree_run_control(MPI_Comm comm, bool checkpoint_due);

/// When checkpoints are due: every `interval` simulated seconds (checkpoint.interval),
/// `wall_interval` wall seconds (checkpoint.wall_interval) or `every_steps` steps
/// (checkpoint.every_steps); 0 turns each off. A checkpoint due by simulated or wall time is
/// written after the first step whose number is a multiple of `align_steps`
/// (ppe.preconditioner_lag: the steps that build the pressure preconditioner afresh, so that a
/// restart repeats the straight run); `every_steps` are written at the steps asked for.
class CheckpointSchedule {
 public:
  CheckpointSchedule() = default;
  CheckpointSchedule(double interval, double wall_interval, long every_steps, long align_steps = 1);
  /// Start counting from simulated time t (a fresh run: 0; a restart: the checkpoint's time)
  /// and wall time `wall`.
  void start(double t, double wall);
  /// True when a checkpoint is due after the step that reached time t, step `step` (one due by
  /// time at an unaligned step stays pending until an aligned one).
  bool due(double t, long step, double wall);
  /// A checkpoint was written at time t, wall time `wall`.
  void written(double t, double wall);

 private:
  double interval_ = 0, wall_interval_ = 0;
  long every_steps_ = 0, align_steps_ = 1;
  double next_t_ = 0, last_wall_ = 0;
  bool pending_ = false;
};

/// Write `status` ("running", "finished", "interrupted", "failed") as the one line of
/// OUTDIR/status, atomically (.tmp + fsync + rename; on a full disk in place). Call on one rank.
void write_status(const std::string& out_dir, const std::string& status);

}  // namespace mrmps
