/// @file refinement.cpp
/// Splitting and merging of fluid particles (refinement.hpp).
#include "mrmps/numerics/refinement.hpp"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "mrmps/numerics/kernel.hpp"
#include "mrmps/numerics/operators.hpp"

namespace mrmps {

double target_spacing(const std::vector<RefinementRegion>& regions, const Vec3& x, double base) {
  double t = base;
  for (const RefinementRegion& r : regions)
    if (r.spacing < t && r.box.contains(x)) t = r.spacing;
  return t;
}

namespace {

bool overlaps(const Box& a, const Box& b) {
  return (a.min.array() <= b.max.array()).all() && (b.min.array() <= a.max.array()).all();
}

Box grown(const Box& b, double t) { return Box{b.min - Vec3::Constant(t), b.max + Vec3::Constant(t)}; }

/// Sizes compare exactly: every size is particles.spacing / 2^k, and a split halves, a merge
/// doubles, both exact in floating point.
bool same_size(double a, double b) { return a == b; }

/// Particles of size L have a coarser level to merge into: 2L <= particles.spacing.
bool has_coarser_level(double L, double base) { return 2 * L <= base * (1 + 1e-12); }

/// Sort (size, key, particle) entries by size, key and id, and call f(size, key, members) for
/// each run of equal size and key (members in id order).
template <class Key, class F>
void for_each_run(std::vector<std::tuple<double, Key, std::size_t>>& v, const Particles& P, F f) {
  std::sort(v.begin(), v.end(), [&](const auto& a, const auto& b) {
    return std::tie(std::get<0>(a), std::get<1>(a), P.id[std::get<2>(a)]) <
           std::tie(std::get<0>(b), std::get<1>(b), P.id[std::get<2>(b)]);
  });
  std::vector<std::size_t> members;
  for (std::size_t a = 0; a < v.size();) {
    std::size_t b = a;
    members.clear();
    for (; b < v.size() && std::get<0>(v[b]) == std::get<0>(v[a]) && std::get<1>(v[b]) == std::get<1>(v[a]); ++b)
      members.push_back(std::get<2>(v[b]));
    f(std::get<0>(v[a]), std::get<1>(v[a]), members);
    a = b;
  }
}

}  // namespace

bool may_merge(const RefinementSettings& s, const Box& bin, double L, double base) {
  const double coarse = 2 * L;
  if (!has_coarser_level(L, base)) return false;
  for (const RefinementRegion& r : s.regions) {
    if (!r.merge && same_size(r.spacing, L)) return false;
    if (r.spacing < coarse && overlaps(bin, grown(r.box, s.merge_margin * coarse))) return false;
  }
  return true;
}

std::array<Vec3, 8> child_positions(int dim, const Vec3& x, double L) {
  std::array<Vec3, 8> out;
  for (int c = 0; c < children_per_split(dim); ++c) {
    Vec3 y = x;
    for (int d = 0; d < dim; ++d) y[d] += (c >> d & 1 ? 0.25 : -0.25) * L;
    out[c] = y;
  }
  return out;
}

std::array<long, 3> merge_bin(const Vec3& origin, int dim, const Vec3& x, double L) {
  std::array<long, 3> b{0, 0, 0};
  for (int d = 0; d < dim; ++d) b[d] = static_cast<long>(std::floor((x[d] - origin[d]) / (2 * L)));
  return b;
}

Box merge_bin_box(const Vec3& origin, int dim, const std::array<long, 3>& bin, double L) {
  Box b;
  for (int d = 0; d < dim; ++d) {
    b.min[d] = origin[d] + bin[d] * 2 * L;
    b.max[d] = b.min[d] + 2 * L;
  }
  return b;
}

std::vector<std::vector<std::size_t>> merge_groups(const Particles& P, std::vector<std::size_t> members, int dim) {
  const std::size_t g = static_cast<std::size_t>(children_per_split(dim));
  std::sort(members.begin(), members.end(), [&](std::size_t a, std::size_t b) { return P.id[a] < P.id[b]; });
  std::vector<char> used(members.size(), 0);
  std::vector<std::vector<std::size_t>> groups;
  for (std::size_t a = 0; a < members.size(); ++a) {
    if (used[a]) continue;
    const std::size_t lead = members[a];
    const double reach = 2 * P.size[lead];
    // Ungrouped members within reach, nearest first (ties: lower id, the order of `members`).
    std::vector<std::pair<double, std::size_t>> near;
    for (std::size_t b = a + 1; b < members.size(); ++b) {
      if (used[b]) continue;
      const double d2 = (P.position[members[b]] - P.position[lead]).squaredNorm();
      if (d2 <= reach * reach) near.emplace_back(d2, b);
    }
    if (near.size() + 1 < g) continue;  // the leader stays; a later leader may still group
    std::stable_sort(near.begin(), near.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
    std::vector<std::size_t> group{lead};
    used[a] = 1;
    for (std::size_t k = 0; k + 1 < g; ++k) {
      used[near[k].second] = 1;
      group.push_back(members[near[k].second]);
    }
    groups.push_back(std::move(group));
  }
  return groups;
}

MergedParticle merge_particles(const Particles& P, const std::vector<std::size_t>& group, double rho, int dim) {
  MergedParticle m;
  const double n = static_cast<double>(group.size());
  double ke = 0;
  for (std::size_t i : group) {
    m.position += P.position[i];
    m.velocity += P.velocity[i];
    m.pressure += P.pressure[i];
    m.id = m.id < 0 ? P.id[i] : std::min(m.id, P.id[i]);
    ke += 0.5 * particle_mass(rho, P.size[i], dim) * P.velocity[i].squaredNorm();
  }
  m.position /= n;
  m.velocity /= n;
  m.pressure /= n;
  m.size = 2 * P.size[group.front()];
  m.energy_lost = ke - 0.5 * particle_mass(rho, m.size, dim) * m.velocity.squaredNorm();
  return m;
}

namespace {

/// Particles by cell of a grid (owned and ghosts): the split clearance's search.
struct Buckets {
  const CellGrid& grid;
  std::vector<std::size_t> start;
  std::vector<std::size_t> items;
  Buckets(const CellGrid& g, const Particles& P) : grid(g), start(g.count() + 1, 0) {
    std::vector<long> cell(P.size_all());
    for (std::size_t i = 0; i < P.size_all(); ++i) {
      cell[i] = g.cell_of(P.position[i]);
      if (cell[i] >= 0) ++start[cell[i] + 1];
    }
    for (long c = 0; c < g.count(); ++c) start[c + 1] += start[c];
    items.resize(start.back());
    std::vector<std::size_t> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < P.size_all(); ++i)
      if (cell[i] >= 0) items[fill[cell[i]]++] = i;
  }
  /// f(j) for every particle j in the cells within distance R of x (and possibly a few more).
  template <class F>
  void near(const Vec3& x, double R, F f) const {
    std::array<long, 3> lo{0, 0, 0}, hi{0, 0, 0};
    for (int d = 0; d < grid.dim; ++d) {
      lo[d] = std::max(0L, static_cast<long>(std::floor((x[d] - R - grid.origin[d]) / grid.h)));
      hi[d] = std::min(grid.n[d] - 1, static_cast<long>(std::floor((x[d] + R - grid.origin[d]) / grid.h)));
    }
    for (long k = lo[2]; k <= hi[2]; ++k)
      for (long j = lo[1]; j <= hi[1]; ++j)
        for (long i = lo[0]; i <= hi[0]; ++i) {
          const long c = grid.index({i, j, k});
          for (std::size_t q = start[c]; q < start[c + 1]; ++q) f(items[q]);
        }
  }
};

/// True when the children of candidate i keep split_clearance from every other particle and
/// from the children of every other candidate (owned or ghost: a ghost's candidacy is a
/// function of its own state, so every rank count decides alike).
bool has_room(const RefinementSettings& s, const Particles& P, int dim, std::size_t i, const std::vector<char>& candidate,
              const Buckets& buckets, double L_max) {
  const double Li = P.size[i];
  const std::array<Vec3, 8> ci = child_positions(dim, P.position[i], Li);
  const int nc = children_per_split(dim);
  const double R = std::sqrt(double(dim)) * (Li + L_max) / 4 + s.split_clearance * Li / 2;
  bool room = true;
  buckets.near(P.position[i], R, [&](std::size_t j) {
    if (!room || j == i) return;
    const double Lj = P.size[j];
    if (candidate[j]) {
      const std::array<Vec3, 8> cj = child_positions(dim, P.position[j], Lj);
      const double c = s.split_clearance * std::min(Li, Lj) / 2;
      for (int a = 0; a < nc && room; ++a)
        for (int b = 0; b < nc && room; ++b) room = (ci[a] - cj[b]).squaredNorm() >= c * c;
    } else {
      const double c = s.split_clearance * Li / 2;
      for (int a = 0; a < nc && room; ++a) room = (ci[a] - P.position[j]).squaredNorm() >= c * c;
    }
  });
  return room;
}

}  // namespace

RefinementPlan plan_refinement(const RefinementSettings& s, const Particles& P, int dim, double base,
                               const Vec3& origin, const CellGrid& grid, const CellGrid& cells) {
  RefinementPlan plan;
  // Split candidates, owned and ghosts (a ghost's children count in the clearance).
  std::vector<char> candidate(P.size_all(), 0);
  bool any = false;
  double L_max = 0;
  for (std::size_t i = 0; i < P.size_all(); ++i) {
    L_max = std::max(L_max, P.size[i]);
    candidate[i] = P.kind[i] == kFluid && target_spacing(s.regions, P.position[i], base) < P.size[i];
    any = any || (candidate[i] && i < P.n_owned);
  }
  if (any) {
    const Buckets buckets(grid, P);
    for (std::size_t i = 0; i < P.n_owned; ++i) {
      if (!candidate[i]) continue;
      if (has_room(s, P, dim, i, candidate, buckets, L_max)) plan.split.push_back(i);
      else ++plan.postponed;
    }
    std::sort(plan.split.begin(), plan.split.end(), [&](std::size_t a, std::size_t b) { return P.id[a] < P.id[b]; });
  }
  // Merge candidates by (size, bin); a bin is judged as a whole.
  std::vector<std::tuple<double, std::array<long, 3>, std::size_t>> by_bin;
  for (std::size_t i = 0; i < P.n_owned; ++i)
    if (P.kind[i] == kFluid && !candidate[i] && has_coarser_level(P.size[i], base))
      by_bin.emplace_back(P.size[i], merge_bin(origin, dim, P.position[i], P.size[i]), i);
  // First the bins: on a lattice their groups are the blocks of the coarser lattice. Then
  // the candidates no bin grouped, by background cell: a group may then span bins, so that a
  // bin boundary strands nobody (a cell boundary still may, and a sparse spray does).
  std::vector<char> grouped(P.n_owned, 0);
  std::vector<std::tuple<double, long, std::size_t>> by_cell;
  for_each_run(by_bin, P, [&](double L, const std::array<long, 3>& bin, const std::vector<std::size_t>& members) {
    if (!may_merge(s, merge_bin_box(origin, dim, bin, L), L, base)) return;
    for (auto& group : merge_groups(P, members, dim)) {
      for (std::size_t i : group) grouped[i] = 1;
      plan.merge.push_back(std::move(group));
    }
    for (std::size_t i : members)
      if (!grouped[i]) by_cell.emplace_back(L, cells.cell_of(P.position[i]), i);
  });
  for_each_run(by_cell, P, [&](double, long, const std::vector<std::size_t>& members) {
    for (auto& group : merge_groups(P, members, dim)) plan.merge.push_back(std::move(group));
  });
  return plan;
}

RefinementApplied apply_refinement(const RefinementPlan& plan, const std::vector<int64_t>& first_new_id, double rho,
                                   int dim, Particles& P) {
  RefinementApplied out;
  const int nc = children_per_split(dim);
  P.drop_ghosts();
  // The new particles' state, computed before any particle moves.
  Particles add;
  auto momentum = [&](const Particles& Q, std::size_t i) { return particle_mass(rho, Q.size[i], dim) * Q.velocity[i]; };
  for (std::size_t k = 0; k < plan.split.size(); ++k) {
    const std::size_t i = plan.split[k];
    const std::array<Vec3, 8> x = child_positions(dim, P.position[i], P.size[i]);
    for (int c = 0; c < nc; ++c) {
      add.push_back(x[c], P.velocity[i], P.pressure[i], kFluid, P.size[i] / 2, c == 0 ? P.id[i] : first_new_id[k] + c - 1);
      out.momentum_change += momentum(add, add.size_all() - 1);
    }
    out.momentum_change -= momentum(P, i);
  }
  for (const auto& group : plan.merge) {
    const MergedParticle m = merge_particles(P, group, rho, dim);
    add.push_back(m.position, m.velocity, m.pressure, kFluid, m.size, m.id);
    out.energy_lost += m.energy_lost;
    out.momentum_change += momentum(add, add.size_all() - 1);
    for (std::size_t i : group) out.momentum_change -= momentum(P, i);
  }
  std::vector<char> keep(P.n_owned, 1);
  for (std::size_t i : plan.split) keep[i] = 0;
  for (const auto& group : plan.merge)
    for (std::size_t i : group) keep[i] = 0;
  P.keep_owned(keep);
  P.reserve(P.n_owned + add.size_all());
  for (std::size_t i = 0; i < add.size_all(); ++i) P.push_copy_from(add, i);
  P.n_owned = P.size_all();
  out.splits = static_cast<long long>(plan.split.size());
  out.merges = static_cast<long long>(plan.merge.size());
  return out;
}

double neighbour_pressure_deviation(const MpsModel& m, const Particles& P, const NeighborList& nl, std::size_t i) {
  double sw = 0, swp = 0;
  for_each_neighbor(m, P, nl, i, m.re_factor, [&](int32_t j, const Pair&, double w, double) {
    if (P.kind[j] != kFluid) return;
    sw += w;
    swp += w * P.pressure[j];
  });
  return sw > 0 ? P.pressure[i] - swp / sw : 0.0;
}

}  // namespace mrmps
