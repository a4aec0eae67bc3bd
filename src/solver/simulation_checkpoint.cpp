/// @file simulation_checkpoint.cpp
/// The time loop's side of checkpoints (checkpoint.hpp) and stop signals (run_control.hpp):
/// restore a run from a checkpoint, write one when due, stop cleanly on a signal.
#include <cstdio>

#include "mrmps/solver/simulation.hpp"
#include "mrmps/parallel/balance.hpp"
#include "mrmps/setup/geometry.hpp"

namespace mrmps {

RunState Simulation::run_state() const {
  RunState r;
  r.step = step_;
  r.time = t_;
  r.dt = dt_;
  r.next_output = next_out_;
  r.p_ref = p_ref_;
  r.dt_start = dt_start_;
  r.ppe_iterations = ppe_iterations_;
  r.last_output_step = last_out_step_;
  for (const BodyState& b : bodies_.state())
    for (const Vec3* v : {&b.centre, &b.velocity, &b.force}) r.bodies.insert(r.bodies.end(), v->data(), v->data() + 3);
  r.balance = balancer_->history();
  r.next_id = adaptive_.active() ? adaptive_.next_id() : -1;
  return r;
}

std::vector<double> Simulation::restore(const CellGrid& grid) {
  // The state after the last step before the checkpoint: owned particles (same rank count:
  // the saved blocks in their saved order, with the saved partition, so that the run goes on
  // bitwise as it would have; otherwise a METIS partition of the saved particles), then the
  // halo as at the end of Simulation::advance. No step is repeated.
  const double wall0 = MPI_Wtime();
  CheckpointData c = read_checkpoint(comm_, p_.restart);
  make_domain(grid);  // as in Simulation::initial_state
  if (c.own_block) {
    part_->assign(std::move(c.cell_owners));
    P_ = std::move(c.particles);
  } else {
    std::vector<long> rows;
    const std::vector<long> work = cell_work(grid, c.particles, c.particles.size_all(), &rows);
    part_->partition(work, &rows);  // work and row weights, as at start
    P_ = part_->select_owned(c.particles);
  }
  c.particles = Particles();
  timers_.enter(kHalo);
  rebuild_halo();  // the sort is a no-op on a saved block: it was saved sorted
  timers_.enter(kOther);
  refresh_neighbors();
  number_density(model_, P_, nl_, P_.number_density);

  const RunState& r = c.info.run;
  step_ = first_step_ = r.step;
  t_ = first_time_ = r.time;
  dt_ = r.dt;
  next_out_ = r.next_output;
  p_ref_ = r.p_ref;
  dt_start_ = r.dt_start;
  ppe_iterations_ = r.ppe_iterations;
  last_out_step_ = r.last_output_step;
  if (adaptive_.active() && r.next_id >= 0) adaptive_.set_next_id(r.next_id);  // else: the largest id + 1
  series_.resume(comm_, c.info.fields);  // fields.xmf from the outputs before the checkpoint
  // Bodies: the id -> body map from the case geometry (ids are stable), the state from the
  // checkpoint (inspect_checkpoint checked its size).
  if (!p_.bodies.list.empty()) {
    bodies_.identify(generate_particles(p_, [](const Vec3&, int32_t kind, int64_t) { return is_body(kind); }));
    std::vector<BodyState> s(p_.bodies.list.size());
    for (std::size_t b = 0; b < s.size(); ++b)
      for (int d = 0; d < 3; ++d) {
        s[b].centre[d] = r.bodies[9 * b + d];
        s[b].velocity[d] = r.bodies[9 * b + 3 + d];
        s[b].force[d] = r.bodies[9 * b + 6 + d];
      }
    bodies_.set_state(s);
  }
  // series.h5 (rank 0) keeps its rows with time <= t_; the next samples follow the schedule.
  if (rank_ == 0 && has_series()) {
    writer_ = std::make_unique<SeriesWriter>(p_.output.dir + "/series.h5");
    writer_->resume(t_);
    declare_series();
  }
  probes_.resume(t_);
  gauges_.resume(t_);
  bodies_.resume(t_);

  char line[512];
  std::snprintf(line, sizeof line,
                "restart: from %s, step %ld, t %.6f s, dt %.3e s (written by %d rank(s), %s); "
                "%zu field outputs kept; read in %.3f s\n",
                p_.restart.c_str(), step_, t_, dt_, c.info.nranks,
                c.own_block ? "same partition and particle order" : "repartitioned with METIS",
                c.info.fields.size(), MPI_Wtime() - wall0);
  restart_note_ = line;
  // The balancer's history applies to the saved partition only (same rank count); the
  // Simulation constructor hands it to the LoadBalancer it builds after this.
  return c.own_block ? r.balance : std::vector<double>();
}

bool Simulation::checkpoint_or_stop() {
  // One small allreduce per step: all ranks act on a signal or a wall-clock deadline together.
  const RunControl c = agree_run_control(comm_, checkpoints_.due(t_, step_, MPI_Wtime()));
  if (!c.checkpoint && c.signal == 0) return false;
  {
    ScopedPhase s(timers_, kOutput);
    const double wall0 = MPI_Wtime();
    last_checkpoint_ = write_checkpoint(comm_, p_, part_->grid(), run_state(), series_.entries(), part_->owners(), P_);
    checkpoints_.written(t_, MPI_Wtime());
    if (rank_ == 0) {
      char line[512];
      std::snprintf(line, sizeof line, "checkpoint: step %ld, t %.6f s -> %s (%.3f s)\n", step_, t_,
                    last_checkpoint_.c_str(), MPI_Wtime() - wall0);
      log_ << line << std::flush;
    }
  }
  if (c.signal == 0) return false;
  interrupted_ = true;
  if (rank_ == 0)
    log_ << "\nmrmps: " << signal_name(c.signal) << " received: stopped after step " << step_ << " (t " << t_
         << " s) with checkpoint " << last_checkpoint_ << "\n  continue with: mrmps " << p_.case_file
         << " restart=" << last_checkpoint_ << " (and the same key=value overrides)\n"
         << std::flush;
  return true;
}

}  // namespace mrmps
