/// @file run_control.cpp
/// Stop signals, the checkpoint schedule and the run status file.
#include "mrmps/solver/run_control.hpp"

#include <csignal>
#include <cmath>

#include "mrmps/errors.hpp"
#include "mrmps/io/files.hpp"

namespace mrmps {
namespace {

volatile std::sig_atomic_t g_stop_signal = 0;

extern "C" void record_stop_signal(int sig) { g_stop_signal = sig; }  // async-signal-safe: one store

}  // namespace

void install_stop_handlers() {
  // No SA_RESETHAND: mpirun sends SIGTERM again during its own shutdown (docs/output.md),
  // and a second signal must not kill a rank in the middle of the checkpoint.
  struct sigaction sa = {};
  sa.sa_handler = record_stop_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  for (int sig : {SIGTERM, SIGINT, SIGUSR1}) sigaction(sig, &sa, nullptr);
  // A rank must not die writing its checkpoint because mpirun, ending, closed its stdout.
  std::signal(SIGPIPE, SIG_IGN);
}

int stop_signal() { return g_stop_signal; }

std::string signal_name(int sig) {
  switch (sig) {
    case SIGTERM: return "SIGTERM";
    case SIGINT: return "SIGINT";
    case SIGUSR1: return "SIGUSR1";
    default: return "signal " + std::to_string(sig);
  }
}

RunControl agree_run_control(MPI_Comm comm, bool checkpoint_due) {
  int local[2] = {checkpoint_due ? 1 : 0, stop_signal()}, global[2] = {0, 0};
  MPI_Allreduce(local, global, 2, MPI_INT, MPI_MAX, comm);
  return RunControl{global[0] != 0, global[1]};
}

CheckpointSchedule::CheckpointSchedule(double interval, double wall_interval, long every_steps, long align_steps)
    : interval_(interval), wall_interval_(wall_interval), every_steps_(every_steps),
      align_steps_(align_steps > 0 ? align_steps : 1) {}

void CheckpointSchedule::start(double t, double wall) {
  // The first multiple of the interval after t (the same rule as the field outputs).
  next_t_ = interval_ > 0 ? interval_ * (std::floor(t / interval_ * (1 + 1e-12)) + 1) : 0;
  last_wall_ = wall;
  pending_ = false;
}

bool CheckpointSchedule::due(double t, long step, double wall) {
  const double eps = 1e-12 * std::max(1.0, std::abs(t));
  pending_ = pending_ || (interval_ > 0 && t >= next_t_ - eps) || (wall_interval_ > 0 && wall - last_wall_ >= wall_interval_);
  return (pending_ && step % align_steps_ == 0) || (every_steps_ > 0 && step % every_steps_ == 0);
}

void CheckpointSchedule::written(double t, double wall) {
  const double eps = 1e-12 * std::max(1.0, std::abs(t));
  while (interval_ > 0 && next_t_ <= t + eps) next_t_ += interval_;
  last_wall_ = wall;
  pending_ = false;
}

void write_status(const std::string& out_dir, const std::string& status) {
  const std::string path = out_dir + "/status";
  try {
    write_text_file(path, status + "\n");
  } catch (const RunError&) {
    // A full disk has no block for the new file: the old one is rewritten in place (a few
    // bytes), so that `failed` still reaches it. Without an old file the error stands.
    overwrite_small_file(path, status + "\n");
  }
}

}  // namespace mrmps
