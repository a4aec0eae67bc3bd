/// @file solver.cpp
/// Time loop: one step reads top to bottom (see Simulation::advance).
#include "mrmps/solver.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include <hdf5.h>

#include "mrmps/geometry.hpp"

namespace mrmps {

double cpu_seconds() {
  struct rusage u;
  getrusage(RUSAGE_SELF, &u);
  return u.ru_utime.tv_sec + 1e-6 * u.ru_utime.tv_usec + u.ru_stime.tv_sec + 1e-6 * u.ru_stime.tv_usec;
}

double peak_rss_kb() {
  struct rusage u;
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss);
}

CellGrid case_cell_grid(const CaseParams& p) {
  CellGrid g;
  g.dim = p.dim;
  g.h = p.re_lap_factor * p.coarsest();  // largest pair radius: halo of one cell is enough
  const double pad = (p.wall_layers + 1) * p.coarsest();
  for (int d = 0; d < p.dim; ++d) {
    // Along a periodic axis the pad holds the image ghosts, within a pair radius of the faces.
    const double pad_d = p.periodic[d] ? std::max(pad, g.h + p.coarsest()) : pad;
    const double lo = p.tank.min[d] - pad_d;
    double hi = p.tank.max[d] + pad_d;
    if (d == p.vertical()) hi = p.tank.max[d] + p.headroom;  // splash headroom (geometry.headroom)
    g.origin[d] = lo;
    g.n[d] = std::max<long>(1, static_cast<long>(std::ceil((hi - lo) / g.h)));
  }
  return g;
}

CellGrid search_grid(const CellGrid& domain_grid, double h) {
  CellGrid g = domain_grid;
  g.h = h;
  for (int d = 0; d < g.dim; ++d)
    g.n[d] = std::max<long>(1, static_cast<long>(std::ceil(domain_grid.n[d] * domain_grid.h / h - 1e-9)));
  return g;
}

Simulation::Simulation(MPI_Comm comm, const CaseParams& p, std::ostream& log)
    : comm_(comm), p_(p), log_(log), model_(MpsModel::from_case(p)), ppe_(comm), series_(p.out_dir),
      probes_(p.probes), gauges_(p.gauges, p), bodies_(p.bodies, p.dim, p.body_force) {
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &nranks_);
  check_petsc_options();
  // Start-up ends here: MPI, PETSc, hypre (loaded by the options check) and HDF5 are
  // initialised, no particle exists yet. The summary's memory per particle is the peak RSS
  // above this (docs/performance.md, "Session 7: memory").
  H5open();
  baseline_rss_kb_ = peak_rss_kb();
  surface_ = SurfaceRule{p.surface_pnd_low, p.surface_pnd_high, p.surface_alpha, p.surface_wall_pnd};
  ppe_settings_ = PpeSettings{p.gamma, p.clamp_negative, p.walls_unknown, p.divergence_relaxation,
                              p.gamma_interface, p.preconditioner_radius, p.surface_hydrostatic,
                              p.laplacian_hydrostatic_reference, p.periodic[0] || p.periodic[1] || p.periodic[2]};
  collision_ = CollisionSettings{p.collision, p.collision_distance, p.collision_restitution};
  wall_guard_ = WallGuard{p.wall_guard, p.dim, p.tank, p.obstacles, p.collision_restitution, p.periodic};
  l_min_ = p.finest();
  for (const auto& b : p.fluid)
    p_ref_ = std::max(p_ref_, p.rho * p.gravity.norm() * (b.max[p.vertical()] - p.tank.min[p.vertical()]));

  timers_.enter(kOther);
  const CellGrid grid = case_cell_grid(p);
  // Cells of half the finest pair radius: a particle scans 5^D cells instead of 3^D, 0.69
  // (2D) / 0.58 (3D) of the area. Candidates visited per particle: 121 -> 86 (2D dam break),
  // 387 -> 252 (3D); the search 31% / 13% faster (docs/performance.md, "Session 11").
  search_grid_ = search_grid(grid, model_.re_lap(l_min_) / 2.0);
  std::vector<double> balance_history;
  if (p.restart.empty()) initial_state(grid);
  else balance_history = restore(grid);  // src/solver_checkpoint.cpp
  balancer_ = std::make_unique<LoadBalancer>(*dom_, P_, p.balance_threshold, p.balance_check_every, p.out_dir,
                                             p.restart.empty() ? -1 : step_);
  if (!balance_history.empty()) balancer_->set_history(balance_history);  // bitwise restarts
  checkpoints_ = CheckpointSchedule(p.checkpoint_interval, p.checkpoint_wall_interval, p.checkpoint_every_steps);
}

void Simulation::check_petsc_options() {
  // Before any work: an option no solver reads is bad input (issue 2), reported like
  // PETSc's -options_left. The check is collective and gives the same list on every rank.
  const auto unused = ppe_.check_options();
  if (unused.empty()) return;
  std::string msg = "unknown PETSc option(s), not used by any solver:";
  for (const auto& u : unused) msg += " " + u;
  throw CaseError(msg + " (PETSc options of the pressure solver take the prefix -pressure_)");
}

void Simulation::make_domain(const CellGrid& grid) {
  dom_ = std::make_unique<Domain>(comm_, grid);
  dom_->set_order_grid(search_grid_);
  dom_->set_periodic(p_.periodic, p_.tank.min, p_.tank.max, p_.re_lap_factor * p_.coarsest());
  dom_->set_halo_radius_factor(model_.re_lap_factor);  // ghosts within a pair radius only
}

void Simulation::initial_state(const CellGrid& grid) {
  // Particles of the case geometry, METIS partition, halo, PND, initial pressure and dt.
  // Two passes over the generated particles, so that no rank holds them all: the first
  // stores only body particles and sums the work and the PPE-row kinds per cell for the
  // partition (two METIS constraints), the second stores the particles of this rank's cells
  // (ids are the same in both).
  const CaseParams& p = p_;
  std::vector<long> work(grid.count(), 0), rows(grid.count(), 0);
  const Particles body_particles = generate_particles(p, [&](const Vec3& x, int32_t kind, int64_t id) {
    add_cell_work(grid, x, kind, id, work, &rows);
    return is_body(kind);
  });
  make_domain(grid);
  if (p.balance_skewed) dom_->set_cell_owners(skewed_slab_owners(grid, work, nranks_));
  else dom_->partition(work, &rows);
  bodies_.identify(body_particles);
  P_ = generate_particles(p, [&](const Vec3& x, int32_t, int64_t) { return dom_->owner(grid.cell_of(x)) == rank_; });
  timers_.enter(kHalo);
  dom_->sort_by_cell(P_);
  dom_->build_halo(P_);
  timers_.enter(kOther);
  refresh_neighbors();
  number_density(model_, P_, nl_, P_.number_density);
  if (p.initial_hydrostatic) initial_hydrostatic_pressure();
  dt_ = next_dt();
  setup_series();
}

bool Simulation::has_series() const { return !p_.probes.empty() || !p_.gauges.empty() || !p_.bodies.empty(); }

void Simulation::setup_series() {
  // series.h5 exists when the case has probes, gauges or bodies; rank 0 writes it.
  if (rank_ != 0 || !has_series()) return;
  writer_ = std::make_unique<SeriesWriter>(p_.out_dir + "/series.h5");
  writer_->create();
  declare_series();
}

void Simulation::declare_series() {
  const double H = p_.reference_height;
  probes_.declare(*writer_, model_.rho * model_.gravity.norm() * H, H);
  gauges_.declare(*writer_);
  bodies_.declare(*writer_, p_.series_interval);
}

void Simulation::record_series() {
  // Probes and gauges (collective: one MPI_Reduce each) and bodies (replicated state) at the
  // current time.
  ScopedPhase s(timers_, kOutput);
  probes_.sample(comm_, model_, P_, t_, writer_.get());
  gauges_.sample(comm_, P_, t_, writer_.get());
  bodies_.sample(t_, writer_.get());
}

void Simulation::flush_series() {
  if (writer_) writer_->flush();
}

void Simulation::initial_hydrostatic_pressure() {
  // Fluid boxes start at rest with p = rho |g| (top of the box - height); solids extrapolate.
  const int v = p_.vertical();
  const double g = model_.gravity.norm();
  for (std::size_t i = 0; i < P_.n_owned; ++i) {
    if (P_.kind[i] != kFluid) continue;
    for (const auto& b : p_.fluid)
      if (b.contains(P_.position[i])) {
        P_.pressure[i] = model_.rho * g * (b.max[v] - P_.position[i][v]);
        break;
      }
  }
  dom_->exchange(P_.pressure);
  extrapolate_wall_pressures();
}

void Simulation::extrapolate_wall_pressures() {
  // ppe.walls: extrapolated: all solids from the fluid (Dirichlet values of the next PPE);
  // unknowns: dummies from their nearest wall particle.
  if (ppe_settings_.walls_unknown) extrapolate_dummy_pressure(model_, P_, nl_);
  else extrapolate_solid_pressure(model_, P_, nl_);
  dom_->exchange(P_.pressure);
}

std::string Simulation::kind_counts() const {
  // fluid, wall layer (walls and body surfaces), dummy (walls' and bodies' inner layers)
  long long n[3] = {0, 0, 0};
  for (std::size_t i = 0; i < P_.n_owned; ++i)
    ++n[P_.kind[i] == kFluid ? 0 : is_wall_layer(P_.kind[i]) ? 1 : 2];
  MPI_Allreduce(MPI_IN_PLACE, n, 3, MPI_LONG_LONG, MPI_SUM, comm_);
  return std::to_string(n[0]) + " fluid, " + std::to_string(n[1]) + " wall layer, " + std::to_string(n[2]) +
         " dummy";
}

long long Simulation::global_count() const {
  long long n = static_cast<long long>(P_.n_owned), total = 0;
  MPI_Allreduce(&n, &total, 1, MPI_LONG_LONG, MPI_SUM, comm_);
  return total;
}

void Simulation::refresh_neighbors(bool for_step) {
  // A step reads a dummy's fluid neighbours only, with ppe.walls: extrapolated (operators.hpp,
  // At; extrapolate_solid_pressure); output and start-up take the full lists.
  ScopedPhase s(timers_, kNeighborSearch);
  build_neighbor_list(P_, search_grid_, model_.re_lap_factor, nl_, model_.re_factor,
                      for_step && !ppe_settings_.walls_unknown);
}

double Simulation::next_dt() {
  // Courant (C L_min / |v|max), viscous (0.125 L_min^2 / nu) and maximum step (section 5).
  // Pressure stiffness: Eq 5 with P_i + P_j pushes neighbours apart with a force that grows
  // with P; a particle oscillates at omega ~ sqrt(P/rho)/l0, so dt <= C_p l0 / sqrt(P_ref/rho)
  // (docs/numerics.md: without it the hydrostatic tank goes unstable at dt > 0.4 l0/sqrt(P/rho)).
  // P_ref is the hydrostatic pressure of the deepest fluid at t = 0, not the instantaneous
  // maximum: a pressure spike would shrink dt, which raises the 1/dt^2 PND term of Eq 9 and
  // the next spike, a feedback that collapses the step (measured on the 2D dam break).
  double vmax = 0;
  for (std::size_t i = 0; i < P_.n_owned; ++i) {
    const double v = P_.velocity[i].norm();
    vmax = std::isfinite(v) ? std::max(vmax, v) : std::numeric_limits<double>::infinity();
  }
  double global = 0;
  MPI_Allreduce(&vmax, &global, 1, MPI_DOUBLE, MPI_MAX, comm_);
  const double c_pressure = std::sqrt(p_ref_ / model_.rho);
  if (!std::isfinite(global))
    throw RunError("step " + std::to_string(step_) + ": velocity is not finite (NaN or Inf): the run blew up");
  if (p_.dt_fixed > 0) return p_.dt_fixed;
  const double g = model_.gravity.norm();
  double dt = p_.dt_max > 0 ? p_.dt_max : (g > 0 ? p_.courant * std::sqrt(l_min_ / g) : 1e-3);
  if (global > 0) dt = std::min(dt, p_.courant * l_min_ / global);
  if (c_pressure > 0) dt = std::min(dt, p_.pressure_courant * l_min_ / c_pressure);
  if (model_.nu > 0) dt = std::min(dt, p_.viscous_factor * l_min_ * l_min_ / model_.nu);
  if (dt_start_ == 0) dt_start_ = dt;
  if (dt < 1e-4 * dt_start_)
    throw RunError("step " + std::to_string(step_) + ": the time step collapsed to " + std::to_string(dt) +
                   " s (largest speed " + std::to_string(global) + " m/s): the run blew up");
  return dt;
}

void Simulation::advance() {
  Particles& P = P_;
  const double dt = dt_;
  // 1. Neighbours at r^k, PND <n^k> (Eq 4), free surface (Eqs 14-15).
  refresh_neighbors(true);
  number_density(model_, P, nl_, P.number_density, At::kNotDummy);  // output evaluates all
  detect_free_surface(model_, surface_, P, nl_);
  if (ppe_settings_.surface_hydrostatic) {
    set_surface_pressures(model_, P, nl_);  // Dirichlet values of the PPE rows next to the surface
    ScopedPhase s(timers_, kHalo);
    dom_->exchange(P.pressure);
  }

  // 2. Prediction, Eqs 10-11: V* = V^k + dt (nu lap V^k + g), fluid only.
  laplacian_vector(model_, P, nl_, P.velocity, work3_, At::kFluid);
  for (std::size_t i = 0; i < P.n_owned; ++i)
    if (P.kind[i] == kFluid) P.velocity[i] += dt * (model_.nu * work3_[i] + model_.gravity);
  {
    ScopedPhase s(timers_, kHalo);
    dom_->exchange(P.velocity);
  }

  // 3. PPE, Eq 9, with div V* (Eq 6). Solid particles enter with their own velocity (0 for
  // walls, the body velocity V_b^k for bodies), plus dt g with ppe.walls: extrapolated, the
  // velocity of water held at rest: there their Dirichlet pressure carries the hydrostatic support.
  work3_ = P.velocity;
  if (!ppe_settings_.walls_unknown)
    for (std::size_t j = 0; j < P.size_all(); ++j)
      if (is_solid(P.kind[j])) work3_[j] += dt * model_.gravity;
  {
    ScopedPhase s(timers_, kPpeAssembly);
    ppe_.number_unknowns(P, *dom_, ppe_settings_.walls_unknown);
  }
  divergence(model_, P, nl_, work3_, work1_, At::kPpeUnknowns);  // read by the rows only
  {
    ScopedPhase s(timers_, kPpeAssembly);
    ppe_.assemble(model_, ppe_settings_, P, nl_, work1_, dt);
  }
  {
    ScopedPhase s(timers_, kPpeSolve);
    ppe_stats_ = ppe_.solve(ppe_settings_, P, step_);
  }
  ppe_iterations_ += ppe_stats_.iterations;
  {
    ScopedPhase s(timers_, kHalo);
    dom_->exchange(P.pressure);
    extrapolate_wall_pressures();
  }

  // 4. Correction, Eqs 12-13: V^{k+1} = V* - dt/rho grad P^{k+1}; r^{k+1} = r^k + dt V^{k+1}.
  // The same gradient gives the reactions on the bodies (Eq 22, body.hpp).
  pressure_gradient(model_, P, nl_, P.pressure, work3_, bodies_.begin_step(P), At::kFluid);
  for (std::size_t i = 0; i < P.n_owned; ++i)
    if (P.kind[i] == kFluid) P.velocity[i] -= dt / model_.rho * work3_[i];
  if (collision_.enabled) {
    {
      ScopedPhase s(timers_, kHalo);
      dom_->exchange(P.velocity);
    }
    collision_count_ += apply_collisions(model_, collision_, P, nl_, work3_, &collision_energy_);
  }
  for (std::size_t i = 0; i < P.n_owned; ++i)
    if (P.kind[i] == kFluid) P.position[i] += dt * P.velocity[i];
  wall_guard_count_ += apply_wall_guard(wall_guard_, P);
  // 5. Rigid bodies, Eqs 21-22: force summed over the ranks, vertical motion, particles moved.
  bodies_.advance(comm_, model_, dt, P);
  t_ += dt;
  ++step_;
  dt_ = next_dt();

  // 6. Particles that changed owner migrate; ghosts are rebuilt.
  ScopedPhase s(timers_, kHalo);
  dom_->migrate(P, step_);
  dom_->sort_by_cell(P);
  dom_->build_halo(P);
  balancer_->after_step(*dom_, P, step_, t_, log_);
}

void Simulation::write_output() {
  // number_density and free_surface are per-step work fields that migration and the sort
  // by cell do not carry: recompute them for the positions being written (the next step
  // recomputes them anyway, so the run is unchanged).
  refresh_neighbors();
  number_density(model_, P_, nl_, P_.number_density);
  detect_free_surface(model_, surface_, P_, nl_);
  ScopedPhase s(timers_, kOutput);
  series_.write(comm_, t_, step_, P_);
  flush_series();
  last_out_step_ = step_;
}

void Simulation::progress(bool force) {
  // Rank 0's clock decides for all ranks: global_count() is collective, and ranks whose
  // clocks cross progress_seconds in different steps would deadlock in it.
  const double now = MPI_Wtime();
  int due = force || now - last_progress_ >= p_.progress_seconds;
  MPI_Bcast(&due, 1, MPI_INT, 0, comm_);
  if (!due) return;
  last_progress_ = now;
  const long long n = global_count();
  if (rank_ != 0) return;
  const double wall = now - wall_start_;
  const double run = t_ - first_time_;  // simulated by this process (after a restart: since it)
  const double eta = run > 0 ? wall / run * std::max(0.0, p_.t_end - t_) : 0;
  char line[256];
  std::snprintf(line, sizeof line,
                "step %7ld  t %.5f s  dt %.3e s  particles %lld  imbalance %.3f  PPE %3d it (res %.2e, %lld rows)  "
                "wall %.1f s  ETA %.1f s\n",
                step_, t_, dt_, n, balancer_->imbalance(), static_cast<int>(ppe_stats_.iterations),
                static_cast<double>(ppe_stats_.residual), static_cast<long long>(ppe_stats_.rows), wall, eta);
  log_ << line << std::flush;
}

int Simulation::run() {
  wall_start_ = MPI_Wtime();
  last_progress_ = wall_start_;
  const long long n = global_count();
  const std::string kinds = kind_counts();  // collective
  if (rank_ == 0)
    log_ << "mrmps " << MRMPS_VERSION << ": case " << p_.case_file << ", " << p_.dim << "D, " << n
         << " particles on " << nranks_ << " rank(s), l0 " << level_list() << " m, n0 " << model_.at_re.n0
         << ", end time " << p_.t_end << " s\n"
         << "particles by kind: " << kinds << "\n"
         << std::flush;
  if (rank_ == 0 && !restart_note_.empty()) log_ << restart_note_ << std::flush;
  if (rank_ == 0)
    for (const std::string& w : surface_offsets(p_))
      log_ << "warning: case file '" << p_.case_file << "': " << w << "\n";
  checkpoints_.start(t_, wall_start_);
  int status = 0;
  try {
    if (p_.restart.empty()) {
      record_series();
      write_output();
      next_out_ = p_.out_interval;
    }
    const double eps = 1e-12 * std::max(1.0, p_.t_end);
    while (t_ < p_.t_end - eps && (p_.max_steps < 0 || step_ < p_.max_steps)) {
      advance();
      record_series();
      const bool by_time = p_.out_interval > 0 && t_ >= next_out_ - eps;
      const bool by_step = p_.out_every_steps > 0 && step_ % p_.out_every_steps == 0;
      if (by_time || by_step) {
        write_output();
        while (p_.out_interval > 0 && next_out_ <= t_ + eps) next_out_ += p_.out_interval;
      }
      if (checkpoint_or_stop()) break;  // a stop signal: checkpoint written (solver_checkpoint.cpp)
      progress(false);
    }
    if (!interrupted_ && last_out_step_ != step_) write_output();  // the final state, unless just written
    flush_series();
  } catch (const RunError& e) {
    timers_.enter(kOther);
    if (rank_ == 0) log_ << "\nerror: " << e.what() << "\n";
    try {
      flush_series();  // the probe and body rows up to the failure
    } catch (const std::exception& e2) {
      if (rank_ == 0) log_ << "could not write series.h5: " << e2.what() << "\n";
    }
    try {
      P_.n_owned = std::min(P_.n_owned, P_.size_all());
      write_fields(comm_, p_.out_dir + "/crash.h5", t_, step_, P_);
      if (rank_ == 0) log_ << "the state at the failure was written to " << p_.out_dir << "/crash.h5\n";
    } catch (const std::exception& e2) {
      if (rank_ == 0) log_ << "could not write the failure state: " << e2.what() << "\n";
    }
    status = 3;
  }
  progress(true);
  summary();
  return status;
}

std::string Simulation::level_list() const {
  std::string s;
  for (double L : p_.levels()) s += (s.empty() ? "" : "/") + std::to_string(L).substr(0, 8);
  return s;
}

void Simulation::summary() {
  timers_.stop();
  const double wall = MPI_Wtime() - wall_start_;
  const long long n = global_count();
  double rss[2] = {peak_rss_kb(), peak_rss_kb() - baseline_rss_kb_}, sum[2] = {0, 0}, mx = 0;
  MPI_Reduce(rss, sum, 2, MPI_DOUBLE, MPI_SUM, 0, comm_);
  MPI_Reduce(&rss[0], &mx, 1, MPI_DOUBLE, MPI_MAX, 0, comm_);
  const long long sent = static_cast<long long>(dom_->halo_sent());  // halo volume, for scripts/scaling
  long long sent_sum = 0, sent_max = 0;
  MPI_Reduce(&sent, &sent_sum, 1, MPI_LONG_LONG, MPI_SUM, 0, comm_);
  MPI_Reduce(&sent, &sent_max, 1, MPI_LONG_LONG, MPI_MAX, 0, comm_);
  timers_.report(comm_, log_, step_ - first_step_);
  // Neighbour search cost of the last step: pairs found and candidates visited per particle.
  double nb[3] = {double(nl_.index.size()), double(nl_.visited), double(P_.n_owned)}, nb_sum[3] = {0, 0, 0};
  MPI_Reduce(nb, nb_sum, 3, MPI_DOUBLE, MPI_SUM, 0, comm_);
  double cpu = cpu_seconds(), cpu_sum = 0;
  MPI_Reduce(&cpu, &cpu_sum, 1, MPI_DOUBLE, MPI_SUM, 0, comm_);
  if (rank_ == 0)
    log_ << "CPU time: " << cpu_sum << " core-seconds (user + system, all ranks, start-up included)\n";
  long long guard = wall_guard_count_, guard_sum = 0;
  MPI_Reduce(&guard, &guard_sum, 1, MPI_LONG_LONG, MPI_SUM, 0, comm_);
  if (rank_ == 0 && guard_sum > 0)
    log_ << "wall guard: " << guard_sum << " fluid particle-steps put back across a solid face\n";
  double coll[3] = {double(collision_count_), collision_energy_.total, collision_energy_.solid};
  double coll_sum[3] = {0, 0, 0};
  MPI_Reduce(coll, coll_sum, 3, MPI_DOUBLE, MPI_SUM, 0, comm_);
  if (rank_ == 0 && coll_sum[0] > 0) {
    const char* unit = p_.dim == 2 ? " J/m" : " J";
    log_ << "collisions: " << static_cast<long long>(coll_sum[0]) << " fluid particle-steps corrected, kinetic energy "
         << coll_sum[1] << unit << ", of it contacts with solids " << coll_sum[2] << unit
         << " (scripts/energy gives the fluid's total)\n";
  }
  if (rank_ == 0 && nb_sum[2] > 0)
    log_ << "neighbour search: " << nb_sum[0] / nb_sum[2] << " neighbours, " << nb_sum[1] / nb_sum[2]
         << " candidates visited per particle\n";
  long long images = static_cast<long long>(dom_->image_count()), images_sum = 0;  // collective
  MPI_Reduce(&images, &images_sum, 1, MPI_LONG_LONG, MPI_SUM, 0, comm_);
  if (rank_ == 0 && images_sum > 0) log_ << "periodic images of the last step: " << images_sum << " (all ranks)\n";
  if (rank_ != 0) return;
  char line[512];
  const double rate = wall > 0 ? double(n) * (step_ - first_step_) / wall / nranks_ : 0;
  std::snprintf(line, sizeof line,
                "\nsteps %ld, simulated %.5f s, wall %.2f s\n"
                "particle-steps per second per core: %.4g\n"
                "PPE iterations per step: %.2f\n"
                "peak memory: %.1f MB max per rank; %.0f B per particle (all ranks), %.0f B per particle above "
                "start-up\n",
                step_, t_, wall, rate, step_ > 0 ? double(ppe_iterations_) / step_ : 0.0, mx / 1024,
                n > 0 ? sum[0] * 1024 / n : 0.0, n > 0 ? sum[1] * 1024 / n : 0.0);
  log_ << line << balancer_->summary();
  std::snprintf(line, sizeof line, "halo of the last step: %lld ghost particles sent (all ranks), %lld max per rank\n",
                sent_sum, sent_max);
  log_ << line;
  if (first_step_ > 0)
    log_ << "restarted at step " << first_step_ << ": " << step_ - first_step_
         << " steps in this run (the times and rates above are over these)\n";
  log_ << "output: " << p_.out_dir << " (" << series_.count() << " field files; open "
       << p_.out_dir << "/fields.xmf in ParaView)\n"
       << std::flush;
}

}  // namespace mrmps
