/// @file balance.cpp
/// Work per cell, imbalance, METIS repartition remapped to the old partition, skewed slabs.
#include "mrmps/parallel/balance.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <numeric>
#include <tuple>

#include "mrmps/errors.hpp"
#include "mrmps/parallel/migration.hpp"

namespace mrmps {

void add_cell_work(const CellGrid& g, const Vec3& x, int32_t kind, int64_t id, std::vector<long>& work,
                   std::vector<long>* rows) {
  const long c = g.cell_of(x);
  if (c < 0) throw RunError("particle id " + std::to_string(id) + " lies outside the cell grid");
  work[c] += particle_work(kind);
  if (rows) (*rows)[c] += row_work(kind);
}

std::vector<long> cell_work(const CellGrid& g, const Particles& P, std::size_t n, std::vector<long>* rows) {
  std::vector<long> w(g.count(), 0);
  if (rows) rows->assign(g.count(), 0);
  for (std::size_t i = 0; i < n; ++i) add_cell_work(g, P.position[i], P.kind[i], P.id[i], w, rows);
  return w;
}

long owned_work(const Particles& P) {
  long w = 0;
  for (std::size_t i = 0; i < P.n_owned; ++i) w += particle_work(P.kind[i]);
  return w;
}

namespace {

double max_over_mean(const std::vector<long>& per_part) {
  const long total = std::accumulate(per_part.begin(), per_part.end(), 0L);
  if (total <= 0) return 1.0;
  const long mx = *std::max_element(per_part.begin(), per_part.end());
  return double(mx) * double(per_part.size()) / double(total);
}

}  // namespace

double work_imbalance(MPI_Comm comm, long work) {
  int size;
  MPI_Comm_size(comm, &size);
  std::vector<long> all(size);
  MPI_Allgather(&work, 1, MPI_LONG, all.data(), 1, MPI_LONG, comm);
  return max_over_mean(all);
}

double partition_imbalance(const std::vector<int>& owner, const std::vector<long>& work, int nparts) {
  std::vector<long> per(nparts, 0);
  for (std::size_t c = 0; c < owner.size(); ++c) per[owner[c]] += work[c];
  return max_over_mean(per);
}

Overlap partition_overlap(const std::vector<int>& owner, const std::vector<int>& relabelled,
                          const std::vector<long>& work) {
  Overlap o;
  for (std::size_t c = 0; c < owner.size(); ++c)
    if (owner[c] == relabelled[c]) {
      o.work += work[c];
      ++o.cells;
    }
  return o;
}

std::vector<int> remap_to_overlap(const std::vector<int>& old_owner, const std::vector<int>& part,
                                  const std::vector<long>& work, int nparts) {
  // Overlap matrix: work and cells of new part p on old rank r.
  const std::size_t np = nparts;
  std::vector<Overlap> m(np * np);
  for (std::size_t c = 0; c < part.size(); ++c) {
    Overlap& o = m[part[c] * np + old_owner[c]];
    o.work += work[c];
    ++o.cells;
  }
  // Entries by decreasing (work, cells), ties by increasing (part, rank): deterministic.
  std::vector<std::size_t> order(np * np);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return std::tie(m[a].work, m[a].cells) > std::tie(m[b].work, m[b].cells);
  });
  std::vector<int> rank_of(np, -1);
  std::vector<char> rank_used(np, 0);
  for (std::size_t e : order) {
    const std::size_t p = e / np, r = e % np;
    if (rank_of[p] >= 0 || rank_used[r]) continue;
    rank_of[p] = static_cast<int>(r);
    rank_used[r] = 1;
  }
  std::vector<int> owner(part.size());
  for (std::size_t c = 0; c < part.size(); ++c) owner[c] = rank_of[part[c]];
  return owner;
}

std::vector<int> skewed_slab_owners(const CellGrid& g, const std::vector<long>& work, int nparts) {
  std::vector<long> column(g.n[0], 0);
  for (long c = 0; c < g.count(); ++c) column[g.coords(c)[0]] += work[c];
  const double total = double(std::accumulate(column.begin(), column.end(), 0L));
  const double share0 = 0.5 * (1.0 + 1.0 / nparts) * total;
  const double share_rest = nparts > 1 ? (total - share0) / (nparts - 1) : 0.0;
  // Column i goes to the rank whose share contains the work before it.
  std::vector<int> column_owner(g.n[0], 0);
  double before = 0;
  for (long i = 0; i < g.n[0]; ++i) {
    int r = 0;
    if (before >= share0 && share_rest > 0) r = 1 + static_cast<int>((before - share0) / share_rest);
    column_owner[i] = std::min(r, nparts - 1);
    before += double(column[i]);
  }
  std::vector<int> owner(g.count());
  for (long c = 0; c < g.count(); ++c) owner[c] = column_owner[g.coords(c)[0]];
  return owner;
}

RebalanceReport rebalance(Partition& partition, Particles& P) {
  RebalanceReport rep;
  if (partition.nranks() == 1) return rep;
  const double t0 = MPI_Wtime();
  const int n = partition.nranks();
  std::vector<long> rows;
  std::vector<long> work = cell_work(partition.grid(), P, P.n_owned, &rows);
  MPI_Allreduce(MPI_IN_PLACE, work.data(), static_cast<int>(work.size()), MPI_LONG, MPI_SUM, partition.comm());
  MPI_Allreduce(MPI_IN_PLACE, rows.data(), static_cast<int>(rows.size()), MPI_LONG, MPI_SUM, partition.comm());
  const std::vector<int>& old_owner = partition.owners();
  rep.before = rep.after = partition_imbalance(old_owner, work, n);
  const std::vector<int> part = partition.metis_parts(work, &rows);
  std::vector<int> owner = remap_to_overlap(old_owner, part, work, n);
  const double after = partition_imbalance(owner, work, n);
  if (after < rep.before) {
    long occupied = 0, cells_moved = 0, work_moved = 0, total = 0;
    for (std::size_t c = 0; c < owner.size(); ++c) {
      total += work[c];
      if (work[c] == 0) continue;
      ++occupied;
      if (owner[c] != old_owner[c]) {
        ++cells_moved;
        work_moved += work[c];
      }
    }
    rep.moved = true;
    rep.after = after;
    rep.cells_moved = occupied > 0 ? double(cells_moved) / occupied : 0.0;
    rep.work_moved = total > 0 ? double(work_moved) / total : 0.0;
    rep.work_moved_naive = total > 0 ? 1.0 - double(partition_overlap(old_owner, part, work).work) / total : 0.0;
    partition.assign(std::move(owner));
    P.drop_ghosts();
    MigrationPlan::to_owners(partition, P).apply(P);
  }
  const double ms = 1e3 * (MPI_Wtime() - t0);
  MPI_Allreduce(&ms, &rep.ms, 1, MPI_DOUBLE, MPI_MAX, partition.comm());
  return rep;
}

namespace {

const char* const kCsvHeader = "step,time,imbalance,rebalanced,imbalance_after,cells_moved,work_moved,work_moved_naive,ms,attempted";

/// The header and the rows of `path` whose step is at most `last_step` (a restart drops the
/// rows of the steps it repeats); nothing when the file is missing or has another header.
std::string csv_rows_up_to(const std::string& path, long last_step) {
  std::ifstream in(path);
  std::string line, kept;
  if (!std::getline(in, line)) return "";
  if (line != kCsvHeader) {  // another version's columns: kept aside, not lost
    in.close();
    std::rename(path.c_str(), (path + ".prev").c_str());
    return "";
  }
  kept = line + "\n";
  while (std::getline(in, line))
    if (!line.empty() && std::strtol(line.c_str(), nullptr, 10) <= last_step) kept += line + "\n";
  return kept;
}

}  // namespace

LoadBalancer::LoadBalancer(const Partition& part, const Particles& P, double threshold, long check_every,
                           const std::string& out_dir, long resume_step)
    : threshold_(threshold), check_every_(check_every), nranks_(part.nranks()) {
  imbalance_ = max_imbalance_ = last_checked_ = work_imbalance(part.comm(), owned_work(P));
  if (part.rank() == 0 && nranks_ > 1 && check_every_ > 0 && !out_dir.empty()) {
    const std::string path = out_dir + "/balance.csv";
    std::string kept = resume_step >= 0 ? csv_rows_up_to(path, resume_step) : "";
    if (kept.empty()) kept = std::string(kCsvHeader) + "\n";
    // Rewritten whole through a .tmp and a rename: a kill here leaves the old file. Rank 0
    // alone must not throw here (the other ranks would wait in the next collective): where
    // OUTDIR is not writable (unit tests without one) there is no balance.csv, as before.
    bool written = false;
    {
      std::ofstream tmp(path + ".tmp", std::ios::trunc);
      tmp << kept;
      written = static_cast<bool>(tmp);
    }
    if (written && std::rename((path + ".tmp").c_str(), path.c_str()) == 0) {
      csv_.open(path, std::ios::app);
      csv_.precision(9);
    }
  }
}

std::vector<double> LoadBalancer::history() const {
  std::vector<double> h = {last_checked_, unimproved_, max_imbalance_, total_ms_, static_cast<double>(checks_),
                           static_cast<double>(rebalances_)};
  h.insert(h.end(), drift_.begin(), drift_.end());
  return h;
}

void LoadBalancer::set_history(const std::vector<double>& h) {
  if (h.size() != 6 + kDriftWindow)
    throw RunError("balance history: " + std::to_string(h.size()) + " numbers, expected " +
                   std::to_string(6 + kDriftWindow));
  last_checked_ = h[0];
  unimproved_ = h[1];
  max_imbalance_ = std::max(max_imbalance_, h[2]);
  total_ms_ = h[3];
  checks_ = static_cast<std::size_t>(h[4]);
  rebalances_ = static_cast<long>(h[5]);
  std::copy(h.begin() + 6, h.end(), drift_.begin());
}

bool LoadBalancer::after_step(Partition& part, Particles& P, long step, double t, std::ostream& log) {
  imbalance_ = work_imbalance(part.comm(), owned_work(P));
  max_imbalance_ = std::max(max_imbalance_, imbalance_);
  if (nranks_ == 1 || check_every_ <= 0 || step % check_every_ != 0) return false;
  RebalanceReport r;
  r.before = r.after = imbalance_;
  // Rebalance before the threshold is crossed: when the imbalance plus a margin would exceed
  // it. The margin is twice the largest growth between two checks of the last kDriftWindow,
  // and at least kMinMargin: growth is lumpy, since particles migrate in groups (one step of
  // the 2D dam break at l0 = 0.002 grew by 0.00097 after steps of 0.0003; docs/performance.md).
  drift_[checks_++ % kDriftWindow] = std::max(0.0, imbalance_ - last_checked_);
  const double margin = std::max(kMinMargin, 2.0 * *std::max_element(drift_.begin(), drift_.end()));
  const double predicted = imbalance_ + margin;
  // After METIS found no better partition, the next attempt waits until the imbalance has
  // grown by kMinMargin over the one it could not improve (the cell grid limits the balance
  // a partition can reach; no attempt, log line and METIS call every step).
  const bool attempted = predicted > threshold_ && imbalance_ > unimproved_ + kMinMargin;
  if (attempted) {
    r = rebalance(part, P);
    imbalance_ = r.after;
    unimproved_ = r.moved ? 0.0 : r.before;
    if (r.moved) {
      ++rebalances_;
      total_ms_ += r.ms;
    }
    if (part.rank() == 0) {
      char line[256];
      if (r.moved)
        std::snprintf(line, sizeof line,
                      "step %7ld  rebalance: imbalance %.3f -> %.3f, %.1f%% of occupied cells (%.1f%% of work) "
                      "changed rank, %.1f ms\n",
                      step, r.before, r.after, 100 * r.cells_moved, 100 * r.work_moved, r.ms);
      else
        std::snprintf(line, sizeof line, "step %7ld  rebalance: imbalance %.3f, METIS found no better partition\n",
                      step, r.before);
      log << line << std::flush;
    }
  }
  last_checked_ = imbalance_;
  if (csv_.is_open())
    csv_ << step << ',' << t << ',' << r.before << ',' << (r.moved ? 1 : 0) << ',' << r.after << ','
         << r.cells_moved << ',' << r.work_moved << ',' << r.work_moved_naive << ',' << r.ms << ',' << (attempted ? 1 : 0)
         << '\n'
         << std::flush;
  return r.moved;
}

std::string LoadBalancer::summary() const {
  char line[160];
  std::snprintf(line, sizeof line, "load balance: max imbalance %.3f (max/mean work), %ld rebalance(s), %.1f ms each\n",
                max_imbalance_, rebalances_, rebalances_ > 0 ? total_ms_ / rebalances_ : 0.0);
  return line;
}

}  // namespace mrmps
