/// @file adaptive_resolution.cpp
/// Adaptive resolution over the ranks (adaptive_resolution.hpp).
#include "mrmps/solver/adaptive_resolution.hpp"

#include <algorithm>
#include <cmath>

#include "mrmps/parallel/collective.hpp"

namespace mrmps {

AdaptiveResolution::AdaptiveResolution(const CaseParams& p)
    : s_(p.resolution.refinement), dim_(p.dim), base_(p.resolution.spacing), rho_(p.fluid.density),
      origin_(p.geometry.tank.min) {
  for (const RefinementRegion& r : s_.regions) {
    box0_.push_back(r.box);
    Vec3 c = Vec3::Zero();
    if (r.body >= 0) {  // as RigidBodies counts the centre
      const BodySpec& b = p.bodies.list[r.body];
      c = b.shape == BodyShape::kBox ? Vec3(0.5 * (b.box.min + b.box.max)) : b.centre;
    }
    centre0_.push_back(c);
  }
}

void AdaptiveResolution::follow(const RigidBodies& bodies) {
  for (std::size_t k = 0; k < s_.regions.size(); ++k) {
    RefinementRegion& r = s_.regions[k];
    if (r.body < 0) continue;
    const Vec3 shift = bodies.state()[r.body].centre - centre0_[k];
    r.box.min = box0_[k].min + shift;
    r.box.max = box0_[k].max + shift;
  }
}

bool AdaptiveResolution::pass(MPI_Comm comm, Particles& P, const CellGrid& grid, const CellGrid& cells) {
  if (next_id_ < 0) {
    int64_t local = -1, global = -1;
    for (std::size_t i = 0; i < P.n_owned; ++i) local = std::max(local, P.id[i]);
    MPI_Allreduce(&local, &global, 1, MPI_INT64_T, MPI_MAX, comm);
    next_id_ = global + 1;
  }
  const RefinementPlan plan = plan_refinement(s_, P, dim_, base_, origin_, grid, cells);
  counts_.postponed += plan.postponed;
  // The splits and changes of all ranks; then the parents' ids of all splits, in id order:
  // split k of that order takes the ids next_id + k (2^D - 1) ... whatever the ranks.
  const long long mine[2] = {static_cast<long long>(plan.split.size()),
                             static_cast<long long>(plan.split.size() + plan.merge.size())};
  long long total[2] = {0, 0};
  MPI_Allreduce(mine, total, 2, MPI_LONG_LONG, MPI_SUM, comm);
  const long long splits = total[0], changes = total[1];
  if (changes == 0) return false;
  const int64_t per_split = children_per_split(dim_) - 1;
  std::vector<int64_t> first(plan.split.size());
  if (splits > 0) {
    std::vector<int64_t> parents(plan.split.size());
    for (std::size_t k = 0; k < plan.split.size(); ++k) parents[k] = P.id[plan.split[k]];
    std::vector<int64_t> every = all_gather_concat(comm, parents);
    std::sort(every.begin(), every.end());
    for (std::size_t k = 0; k < parents.size(); ++k) {
      const auto rank_in_all = std::lower_bound(every.begin(), every.end(), parents[k]) - every.begin();
      first[k] = next_id_ + rank_in_all * per_split;
    }
    born_begin_ = next_id_;
    next_id_ += splits * per_split;
    born_end_ = next_id_;
  }
  const RefinementApplied done = apply_refinement(plan, first, rho_, dim_, P);
  counts_.splits += done.splits;
  counts_.merges += done.merges;
  counts_.energy_lost += done.energy_lost;
  counts_.momentum_change += done.momentum_change;
  return true;
}

void AdaptiveResolution::measure_new_pressures(const MpsModel& m, const Particles& P, const NeighborList& nl) {
  if (born_end_ == born_begin_) return;
  for (std::size_t i = 0; i < P.n_owned; ++i) {
    if (P.kind[i] != kFluid || P.free_surface[i]) continue;
    const double dev = std::abs(neighbour_pressure_deviation(m, P, nl, i));
    ++counts_.reference;
    counts_.reference_sum += dev;
    if (P.id[i] < born_begin_ || P.id[i] >= born_end_) continue;
    ++counts_.born;
    counts_.born_sum += dev;
    counts_.born_max = std::max(counts_.born_max, dev);
  }
  born_begin_ = born_end_ = 0;
}

std::map<double, long long> fluid_count_by_size(MPI_Comm comm, const Particles& P) {
  std::map<double, long long> local;
  for (std::size_t i = 0; i < P.n_owned; ++i)
    if (P.kind[i] == kFluid) ++local[P.size[i]];
  // The sizes differ between ranks: gather every rank's (size, count) pairs.
  std::vector<double> mine;
  for (const auto& [L, n] : local) {
    mine.push_back(L);
    mine.push_back(static_cast<double>(n));
  }
  const std::vector<double> every = all_gather_concat(comm, mine);
  std::map<double, long long> total;
  for (std::size_t k = 0; k + 1 < every.size(); k += 2) total[every[k]] += static_cast<long long>(every[k + 1]);
  return total;
}

}  // namespace mrmps
