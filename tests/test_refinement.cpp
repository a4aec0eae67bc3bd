/// Adaptive resolution (refinement.hpp): splits and merges conserve mass, momentum and the
/// centre of mass; the groups and the plan depend on the particles, not on their order; the
/// hysteresis and the split clearance.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "lattice.hpp"
#include "mrmps/numerics/kernel.hpp"
#include "mrmps/numerics/refinement.hpp"

using namespace mrmps;

namespace {

struct Totals {
  double mass = 0;
  Vec3 momentum = Vec3::Zero(), centre = Vec3::Zero();
  double energy = 0;
};

Totals totals(const Particles& P, int dim, double rho = 1000) {
  Totals t;
  for (std::size_t i = 0; i < P.n_owned; ++i) {
    const double m = particle_mass(rho, P.size[i], dim);
    t.mass += m;
    t.momentum += m * P.velocity[i];
    t.centre += m * P.position[i];
    t.energy += 0.5 * m * P.velocity[i].squaredNorm();
  }
  t.centre /= t.mass;
  return t;
}

/// Fluid particles of size L on the lattice (i + 1/2) L of an n^D block from the origin, with
/// random velocities; ids in lattice order.
Particles block(int dim, int n, double L, unsigned seed = 3) {
  Particles P;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  int64_t id = 0;
  for (int k = 0; k < (dim == 3 ? n : 1); ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const Vec3 x((i + 0.5) * L, (j + 0.5) * L, dim == 3 ? (k + 0.5) * L : 0.0);
        Vec3 v(u(rng), u(rng), dim == 3 ? u(rng) : 0.0);
        P.push_back(x, v, 1000 * u(rng), kFluid, L, id++);
      }
  P.n_owned = P.size_all();
  return P;
}

CellGrid grid(int dim, double h, double lo, double hi) {
  CellGrid g;
  g.dim = dim;
  g.h = h;
  for (int d = 0; d < dim; ++d) {
    g.origin[d] = lo;
    g.n[d] = static_cast<long>((hi - lo) / h) + 1;
  }
  return g;
}

RefinementSettings region_settings(const Box& box, double spacing, bool merge = true) {
  RefinementSettings s;
  RefinementRegion r;
  r.box = box;
  r.spacing = spacing;
  r.merge = merge;
  s.regions.push_back(r);
  return s;
}

Box box(const Vec3& lo, const Vec3& hi) { return Box{lo, hi}; }

std::vector<int64_t> sorted_ids(const Particles& P) {
  std::vector<int64_t> ids(P.id.begin(), P.id.begin() + static_cast<long>(P.n_owned));
  std::sort(ids.begin(), ids.end());
  return ids;
}

}  // namespace

TEST(Refinement, ChildrenOfALatticeParticleLieOnTheFinerLattice) {
  for (int dim : {2, 3}) {
    const double L = 0.02;
    const Vec3 x(3.5 * L, 1.5 * L, dim == 3 ? 2.5 * L : 0.0);
    const auto c = child_positions(dim, x, L);
    for (int k = 0; k < children_per_split(dim); ++k)
      for (int d = 0; d < dim; ++d) {
        const double s = c[k][d] / (L / 2) - 0.5;  // (j + 1/2) L/2 for an integer j
        EXPECT_NEAR(s, std::round(s), 1e-12) << "dim " << dim << " child " << k;
      }
  }
}

TEST(Refinement, SplitThenMergeGivesBackMassMomentumAndCentre) {
  for (int dim : {2, 3}) {
    const double L = 0.01;
    Particles P = block(dim, 4, L);
    const Totals before = totals(P, dim);
    const std::vector<int64_t> ids = sorted_ids(P);
    // Split everything: a region finer than every particle.
    RefinementSettings s = region_settings(box(Vec3::Constant(-1), Vec3::Constant(1)), L / 2);
    const CellGrid g = grid(dim, 3.1 * L / 2, -L, 5 * L);
    RefinementPlan plan = plan_refinement(s, P, dim, L, Vec3::Zero(), g, g);
    ASSERT_EQ(plan.split.size(), P.n_owned);
    EXPECT_TRUE(plan.merge.empty());
    std::vector<int64_t> first(plan.split.size());
    for (std::size_t k = 0; k < first.size(); ++k) first[k] = 1000 + 7 * static_cast<int64_t>(k);
    apply_refinement(plan, first, 1000, dim, P);
    ASSERT_EQ(P.n_owned, ids.size() * children_per_split(dim));
    const Totals split = totals(P, dim);
    EXPECT_NEAR(split.mass, before.mass, 1e-12 * before.mass);
    EXPECT_LT((split.momentum - before.momentum).norm(), 1e-12 * before.mass);
    EXPECT_LT((split.centre - before.centre).norm(), 1e-12 * L);
    EXPECT_NEAR(split.energy, before.energy, 1e-12 * before.energy);  // children keep the parent's velocity
    // Merge everything back: no region; every bin holds one parent's children.
    s.regions.clear();
    plan = plan_refinement(s, P, dim, L, Vec3::Zero(), g, g);
    EXPECT_TRUE(plan.split.empty());
    ASSERT_EQ(plan.merge.size(), ids.size());
    const RefinementApplied done = apply_refinement(plan, {}, 1000, dim, P);
    const Totals merged = totals(P, dim);
    EXPECT_EQ(sorted_ids(P), ids);  // a merged particle takes its group's lowest id: the parent's
    EXPECT_NEAR(merged.mass, before.mass, 1e-12 * before.mass);
    EXPECT_LT((merged.momentum - before.momentum).norm(), 1e-12 * before.mass);
    EXPECT_LT((merged.centre - before.centre).norm(), 1e-12 * L);
    EXPECT_NEAR(done.energy_lost, 0.0, 1e-12 * before.energy);  // equal velocities lose nothing
    for (std::size_t i = 0; i < P.n_owned; ++i) EXPECT_EQ(P.size[i], L);
  }
}

TEST(Refinement, AMergeLosesTheKineticEnergyOfTheVelocitiesAboutTheirMean) {
  const int dim = 2;
  const double L = 0.01, rho = 1000;
  Particles P = block(dim, 2, L, 11);  // one bin of 4 with random velocities
  const std::vector<std::size_t> group{0, 1, 2, 3};
  const MergedParticle m = merge_particles(P, group, rho, dim);
  Vec3 mean = Vec3::Zero();
  for (std::size_t i : group) mean += P.velocity[i] / 4;
  double spread = 0;  // sum of m |v - V|^2 / 2
  for (std::size_t i : group) spread += 0.5 * particle_mass(rho, L, dim) * (P.velocity[i] - mean).squaredNorm();
  EXPECT_GT(m.energy_lost, 0);
  EXPECT_NEAR(m.energy_lost, spread, 1e-12 * spread);
  EXPECT_EQ(m.size, 2 * L);
  EXPECT_EQ(m.id, 0);
  EXPECT_LT((m.position - Vec3(L, L, 0)).norm(), 1e-15);
}

TEST(Refinement, GroupsDependOnIdsAndPositionsNotOnOrder) {
  const int dim = 2;
  const double L = 0.01;
  Particles P = test::lattice(dim, 6, L, 0.2, 5);  // disordered
  std::vector<std::size_t> members(P.n_owned);
  std::iota(members.begin(), members.end(), 0);
  const auto groups = merge_groups(P, members, dim);
  ASSERT_FALSE(groups.empty());
  std::vector<char> seen(P.n_owned, 0);
  for (const auto& g : groups) {
    ASSERT_EQ(g.size(), 4u);
    for (std::size_t i : g) {
      EXPECT_FALSE(seen[i]) << "particle " << i << " in two groups";
      seen[i] = 1;
      EXPECT_LE((P.position[i] - P.position[g.front()]).norm(), 2 * L);
    }
  }
  std::mt19937 rng(9);
  std::shuffle(members.begin(), members.end(), rng);
  const auto again = merge_groups(P, members, dim);
  ASSERT_EQ(again.size(), groups.size());
  for (std::size_t k = 0; k < groups.size(); ++k) EXPECT_EQ(again[k], groups[k]);
}

TEST(Refinement, ThePlanDoesNotDependOnTheParticleOrder) {
  const int dim = 2;
  const double L = 0.01;
  Particles P = test::lattice(dim, 12, L / 2, 0.1, 2);  // fine particles, some bins ragged
  RefinementSettings s = region_settings(box(Vec3(-1, 0.04, -1), Vec3(1, 1, 1)), L / 2);
  s.merge_margin = 0;
  const CellGrid g = grid(dim, 0.004, -0.02, 0.08);
  auto describe = [&](const Particles& Q) {
    const RefinementPlan plan = plan_refinement(s, Q, dim, L, Vec3::Zero(), g, g);
    std::vector<std::vector<int64_t>> out;
    for (const auto& group : plan.merge) {
      std::vector<int64_t> ids;
      for (std::size_t i : group) ids.push_back(Q.id[i]);
      std::sort(ids.begin(), ids.end());
      out.push_back(ids);
    }
    std::sort(out.begin(), out.end());
    return out;
  };
  const auto a = describe(P);
  ASSERT_FALSE(a.empty());
  std::vector<std::size_t> order(P.n_owned);
  std::iota(order.begin(), order.end(), 0);
  std::mt19937 rng(4);
  std::shuffle(order.begin(), order.end(), rng);
  Particles Q = P;
  Q.permute_owned(order);
  EXPECT_EQ(describe(Q), a);
}

TEST(Refinement, TargetIsTheFinestRegionAndMergesWaitForTheMargin) {
  RefinementSettings s = region_settings(box(Vec3(0, 0, 0), Vec3(0.1, 0.1, 0)), 0.005);
  s.regions.push_back(s.regions.front());
  s.regions.back().box = box(Vec3(0.05, 0, 0), Vec3(0.2, 0.1, 0));
  s.regions.back().spacing = 0.0025;
  const double base = 0.01;
  EXPECT_EQ(target_spacing(s.regions, Vec3(0.02, 0.05, 0), base), 0.005);
  EXPECT_EQ(target_spacing(s.regions, Vec3(0.07, 0.05, 0), base), 0.0025);
  EXPECT_EQ(target_spacing(s.regions, Vec3(0.5, 0.05, 0), base), base);
  // Particles of 0.005 m merge to 0.01 m only 2 x 0.01 m from both regions (merge_margin 2).
  s.merge_margin = 2;
  const Box near = box(Vec3(0.215, 0, 0), Vec3(0.225, 0.01, 0)), far = box(Vec3(0.225, 0, 0), Vec3(0.235, 0.01, 0));
  EXPECT_FALSE(may_merge(s, near, 0.005, base));
  EXPECT_TRUE(may_merge(s, far, 0.005, base));
  EXPECT_FALSE(may_merge(s, far, 0.01, base));  // never coarser than particles.spacing
  s.regions.front().merge = false;              // particles of 0.005 m then stay
  EXPECT_FALSE(may_merge(s, far, 0.005, base));
  EXPECT_TRUE(may_merge(s, far, 0.0025, base));
}

TEST(Refinement, ASplitWaitsWhileAChildWouldOverlapAnotherParticle) {
  const int dim = 2;
  const double L = 0.01;
  Particles P = block(dim, 1, L);  // one particle at (L/2, L/2)
  const CellGrid g = grid(dim, 0.005, -0.02, 0.04);
  const RefinementSettings s = region_settings(box(Vec3::Constant(-1), Vec3::Constant(1)), L / 2);
  // A wall particle 0.3 L/2 from the child at (3L/4, 3L/4): closer than split_clearance 0.5.
  P.push_back(Vec3(0.75 * L + 0.15 * L, 0.75 * L, 0), Vec3::Zero(), 0, kWall, L / 2, 7);
  P.n_owned = 1;  // the wall particle as a ghost
  RefinementPlan plan = plan_refinement(s, P, dim, L, Vec3::Zero(), g, g);
  EXPECT_TRUE(plan.split.empty());
  EXPECT_EQ(plan.postponed, 1);
  // One child size away, as on the finer lattice: it splits.
  P.position[1] = Vec3(0.75 * L + 0.5 * L, 0.75 * L, 0);
  plan = plan_refinement(s, P, dim, L, Vec3::Zero(), g, g);
  EXPECT_EQ(plan.split.size(), 1u);
  EXPECT_EQ(plan.postponed, 0);
}

TEST(Refinement, TwoSplitsWaitWhenTheirChildrenWouldOverlap) {
  const int dim = 2;
  const double L = 0.01;
  Particles P = block(dim, 1, L);
  P.push_copy(0);
  P.id[1] = 1;
  P.position[1] += Vec3(0.6 * L, 0, 0);  // children 0.1 L apart
  P.n_owned = 2;
  const CellGrid g = grid(dim, 0.005, -0.02, 0.04);
  const RefinementSettings s = region_settings(box(Vec3::Constant(-1), Vec3::Constant(1)), L / 2);
  const RefinementPlan plan = plan_refinement(s, P, dim, L, Vec3::Zero(), g, g);
  EXPECT_TRUE(plan.split.empty());
  EXPECT_EQ(plan.postponed, 2);
}
