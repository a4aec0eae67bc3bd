/// Momentum balance of fluid, free body and walls in a closed box (docs/numerics.md
/// "Rigid bodies"): with ppe.gradient: symmetric (Eq 5 / Eq 18, pair pressure P_i + P_j) and
/// body_force.method: reaction, the pressure and viscous pair terms cancel between fluid,
/// body and walls to round-off; with the default `min` gradient they do not.
#include <gtest/gtest.h>

#include <cmath>
#include <array>
#include <cstdio>
#include <random>

#include "lattice.hpp"
#include "mrmps/solver/rigid_bodies.hpp"

using namespace mrmps;

namespace {

constexpr int kBodyGroup = 0, kWallGroup = 1;  // solid groups of the reaction sums

/// A closed box [0, N l]^D: fluid on a lattice jittered by up to 5% of its size (with
/// `multires`, spacing l below mid height and 2l above it), a box body of spacing l
/// (append_body_particles) in the lower part, and 3 wall layers (kWall, then kDummy) on
/// every side, top included, of spacing 2l (multires) or l.
struct ClosedBox {
  Particles P;
  BodySpec body;
  double l = 0.01, coarse = 0.01;
  int N = 24;
};

ClosedBox closed_box(int dim, bool multires, unsigned seed) {
  ClosedBox c;
  const double l = c.l, H = c.N * l;
  c.coarse = multires ? 2 * l : l;
  const int v = dim - 1;
  c.body.name = "B";
  for (int a = 0; a < dim; ++a) {
    c.body.box.min[a] = 8 * l;
    c.body.box.max[a] = 16 * l;
  }
  c.body.box.min[v] = 3 * l;
  c.body.box.max[v] = 9 * l;
  c.body.density = 800;
  c.body.mass = c.body.density * 8 * 6 * l * l * (dim == 3 ? 8 * l : 1.0);
  c.body.velocity = -0.05;
  c.body.motion = BodyMotion::kVertical;

  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> jitter(-0.05, 0.05);
  int64_t id = 0;
  const int nz = dim == 3 ? 1 : 0;
  // Fluid: level L fills its half of the box (the whole box without multires).
  for (const double L : multires ? std::vector<double>{l, 2 * l} : std::vector<double>{l}) {
    const int n = static_cast<int>(H / L + 0.5);
    for (int k = 0; k < (nz ? n : 1); ++k)
      for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
          Vec3 x((i + 0.5) * L, (j + 0.5) * L, nz ? (k + 0.5) * L : 0.0);
          if (multires && (x[v] < 0.5 * H) != (L == l)) continue;
          if (inside_body(c.body, dim, x)) continue;
          for (int a = 0; a < dim; ++a) x[a] += jitter(rng) * L;
          c.P.push_back(x, Vec3::Zero(), 0.0, kFluid, L, id++);
        }
  }
  Box region;
  for (int a = 0; a < dim; ++a) region.max[a] = H;
  append_body_particles(c.body, dim, Vec3::Zero(), l, 3, region, c.P, id);
  // Walls: 3 layers outside the box on every side; the layer is the largest cell distance out.
  const double Lw = c.coarse;
  const int n = static_cast<int>(H / Lw + 0.5);
  for (int k = nz ? -3 : 0; k < (nz ? n + 3 : 1); ++k)
    for (int j = -3; j < n + 3; ++j)
      for (int i = -3; i < n + 3; ++i) {
        const int idx[3] = {i, j, k};
        int layer = 0;
        for (int a = 0; a < dim; ++a) layer = std::max({layer, -idx[a], idx[a] - (n - 1)});
        if (layer == 0) continue;
        const Vec3 x((i + 0.5) * Lw, (j + 0.5) * Lw, nz ? (k + 0.5) * Lw : 0.0);
        c.P.push_back(x, Vec3::Zero(), 0.0, layer == 1 ? kWall : kDummy, Lw, id++);
      }
  c.P.n_owned = c.P.size_all();
  // Random pressures everywhere, random fluid velocities; body particles move with the body.
  std::uniform_real_distribution<double> pressure(0, 5000), speed(-0.1, 0.1);
  for (std::size_t i = 0; i < c.P.size_all(); ++i) {
    c.P.pressure[i] = pressure(rng);
    if (c.P.kind[i] == kFluid)
      for (int a = 0; a < dim; ++a) c.P.velocity[i][a] = speed(rng);
  }
  return c;
}

NeighborList neighbours(const MpsModel& m, const ClosedBox& c, int dim) {
  CellGrid g;
  g.dim = dim;
  g.h = m.re_lap(c.coarse);
  for (int a = 0; a < dim; ++a) {
    g.origin[a] = -4 * c.coarse - g.h;
    g.n[a] = static_cast<long>((c.N * c.l + 8 * c.coarse + 2 * g.h) / g.h) + 1;
  }
  NeighborList nl;
  build_neighbor_list(c.P, g, m.re_lap_factor, nl);
  return nl;
}

/// Solid groups: body particles -> kBodyGroup, tank wall and dummies -> kWallGroup.
std::vector<int32_t> solid_groups(const Particles& P) {
  std::vector<int32_t> g(P.size_all(), -1);
  for (std::size_t i = 0; i < P.size_all(); ++i)
    g[i] = is_body(P.kind[i]) ? kBodyGroup : P.kind[i] == kFluid ? -1 : kWallGroup;
  return g;
}

/// Pressure forces of one gradient: the fluid's sum -(m_i/rho) <grad P>_i, the reactions on
/// the body and the walls (BodyReaction with the groups above; `symmetric` false: the terms of
/// the gradient itself, as body_force.method: reaction), and the sum of |pair forces|.
struct PressureForces {
  Vec3 fluid = Vec3::Zero(), body = Vec3::Zero(), walls = Vec3::Zero();
  double scale = 0;
};

PressureForces pressure_forces(const MpsModel& m, const Particles& P, const NeighborList& nl) {
  PressureForces f;
  std::vector<int32_t> groups = solid_groups(P);
  std::vector<Vec3> reaction(2, Vec3::Zero()), grad;
  BodyReaction r{&groups, &reaction, false};
  pressure_gradient(m, P, nl, P.pressure, grad, &r);
  const double c = m.dim / m.at_re.n0;
  for (std::size_t i = 0; i < P.n_owned; ++i) {
    if (P.kind[i] != kFluid) continue;
    const double volume = m.mass(P.size[i]) / m.rho;
    f.fluid -= volume * grad[i];
    double p_hat = P.pressure[i];
    for_each_neighbor(m, P, nl, i, m.re_factor,
                      [&](int32_t j, const Pair&, double, double) { p_hat = std::min(p_hat, P.pressure[j]); });
    for_each_neighbor(m, P, nl, i, m.re_factor, [&](int32_t j, const Pair& q, double W, double A) {
      const double pair = m.gradient_form == GradientForm::kSymmetric ? P.pressure[i] + P.pressure[j]
                                                                       : P.pressure[j] - p_hat;
      f.scale += volume * c * std::abs(pair) / q.dist * W * A;
    });
  }
  f.body = reaction[kBodyGroup];
  f.walls = reaction[kWallGroup];
  return f;
}

/// The pressure forces on the closed box (seed 17) with the gradient `form`.
PressureForces box_forces(int dim, bool multires, GradientForm form) {
  MpsModel m = test::model(dim, 2.1, dim == 2 ? 4.0 : 3.1);
  m.gradient_form = form;
  const ClosedBox c = closed_box(dim, multires, 17);
  return pressure_forces(m, c.P, neighbours(m, c, dim));
}

}  // namespace

TEST(Momentum, SymmetricGradientBalancesFluidBodyAndWalls) {
  // Eq 18 with P_i + P_j: m_i A_{j->i} W_ij is symmetric (Eq 19), so the pair forces are
  // antisymmetric: sum_fluid F_i + F_body + F_walls = 0 up to the round-off of the sums
  // (some 1e3-1e5 terms of relative error 1.1e-16 each: 1e-12 of the sum of |pair forces|).
  for (int dim : {2, 3})
    for (bool multires : {false, true}) {
      const PressureForces f = box_forces(dim, multires, GradientForm::kSymmetric);
      const Vec3 sum = f.fluid + f.body + f.walls;
      std::printf("%dD%s symmetric: |sum| / sum|pair| = %.2e (|F_body| %.3g N, |F_walls| %.3g N, sum|pair| %.3g N)\n",
                  dim, multires ? " multires" : "", sum.norm() / f.scale, f.body.norm(), f.walls.norm(), f.scale);
      EXPECT_GT(f.body.norm(), 1e-6 * f.scale) << "the body must take part (far above the tolerance)";
      EXPECT_LT(sum.norm(), 1e-12 * f.scale) << dim << "D multires " << multires << ": " << sum.transpose();
    }
}

TEST(Momentum, MinGradientDoesNotBalance) {
  // The default ppe.gradient: min (P_j - P^_i, docs/numerics.md Departures 1) is not
  // antisymmetric: P^_i and P^_j differ. Measured on the multires box (seed 17): |sum| /
  // sum|pair| = 2.1e-3 (2D, 31 N against |F_body| 45 N) and 3.5e-4 (3D, 2.0 N against 0.65 N),
  // against 1e-17 with `symmetric`; the bound 1e-6 is a million times the tolerance above.
  for (int dim : {2, 3}) {
    const PressureForces f = box_forces(dim, true, GradientForm::kMin);
    const Vec3 sum = f.fluid + f.body + f.walls;
    std::printf("%dD multires min: |sum| / sum|pair| = %.3e, |sum| = %.3g N, |F_body| = %.3g N\n", dim,
                sum.norm() / f.scale, sum.norm(), f.body.norm());
    EXPECT_GT(sum.norm(), 1e-6 * f.scale) << dim << "D";
  }
}

TEST(Momentum, ViscousTermsBalanceFluidAndSolids) {
  // Eq 7 / Eq 20: m_i c_ij is symmetric, so sum_fluid m_i nu <lap V>_i + the viscous
  // reactions on body and walls (viscous_reaction) = 0 to round-off.
  for (int dim : {2, 3})
    for (bool multires : {false, true}) {
      MpsModel m = test::model(dim, 2.1, dim == 2 ? 4.0 : 3.1);
      m.nu = 1e-3;
      const ClosedBox c = closed_box(dim, multires, 23);
      const Particles& P = c.P;
      const NeighborList nl = neighbours(m, c, dim);
      std::vector<Vec3> lap;
      laplacian_vector(m, P, nl, P.velocity, lap);
      std::vector<int32_t> groups = solid_groups(P);
      std::vector<Vec3> reaction(2, Vec3::Zero());
      BodyReaction r{&groups, &reaction, false};
      viscous_reaction(m, P, nl, P.velocity, r);
      Vec3 fluid = Vec3::Zero();
      double scale = 0;
      for (std::size_t i = 0; i < P.n_owned; ++i) {
        if (P.kind[i] != kFluid) continue;
        const double mi = m.mass(P.size[i]);
        fluid += mi * m.nu * lap[i];
        for_each_neighbor(m, P, nl, i, m.re_lap_factor, [&](int32_t j, const Pair&, double W, double) {
          scale += mi * m.nu * laplacian_coefficient(m, P.size[i], P.size[j], W) * (P.velocity[j] - P.velocity[i]).norm();
        });
      }
      const Vec3 sum = fluid + reaction[kBodyGroup] + reaction[kWallGroup];
      std::printf("%dD%s viscous: |sum| / sum|pair| = %.2e (body share %.3g N of sum|pair| %.3g N)\n", dim,
                  multires ? " multires" : "", sum.norm() / scale, reaction[kBodyGroup].norm(), scale);
      EXPECT_GT(reaction[kBodyGroup].norm(), 1e-6 * scale) << "the body must take part (far above the tolerance)";
      EXPECT_LT(sum.norm(), 1e-12 * scale) << dim << "D multires " << multires << ": " << sum.transpose();
    }
}

TEST(Momentum, OneStepWithFreeBodyBalancesGravityAndWallReaction) {
  // One step as Simulation::advance does it (prediction Eq 10 with viscosity and gravity,
  // correction Eq 12 with the symmetric gradient, body_force.method: reaction through
  // RigidBodies, Eq 21 for the body): the vertical momentum change of fluid + body over dt
  // equals gravity on both, minus the pressure and viscous forces the fluid exerts on the walls
  // (their reaction on the fluid), minus the viscous share of the body, which Eq 22 does not
  // give to the body (reported). Horizontally the body is guided (vertical motion only).
  for (int dim : {2, 3}) {
    MpsModel m = test::model(dim, 2.1, dim == 2 ? 4.0 : 3.1);
    m.gradient_form = GradientForm::kSymmetric;
    m.nu = 1e-3;
    m.gravity[dim - 1] = -9.81;
    const int v = dim - 1;
    const double dt = 1e-4;
    ClosedBox c = closed_box(dim, true, 29);
    Particles& P = c.P;
    const NeighborList nl = neighbours(m, c, dim);
    RigidBodies bodies({c.body}, dim, BodyForceMethod::kReaction);
    bodies.identify(P);
    auto momentum = [&] {
      double p = c.body.mass * bodies.state()[0].velocity[v], mass = c.body.mass, sum_abs = std::abs(p);
      for (std::size_t i = 0; i < P.n_owned; ++i)
        if (P.kind[i] == kFluid) {
          p += m.mass(P.size[i]) * P.velocity[i][v];
          sum_abs += m.mass(P.size[i]) * std::abs(P.velocity[i][v]);
          mass += m.mass(P.size[i]);
        }
      return std::array<double, 3>{p, mass, sum_abs};
    };
    const auto before = momentum();
    // Reactions on the solids from the state of the step (velocities V^k, pressures P^{k+1}).
    std::vector<int32_t> groups = solid_groups(P);
    std::vector<Vec3> visc(2, Vec3::Zero());
    BodyReaction vr{&groups, &visc, false};
    viscous_reaction(m, P, nl, P.velocity, vr);
    const PressureForces f = pressure_forces(m, P, nl);
    // The step.
    std::vector<Vec3> work;
    laplacian_vector(m, P, nl, P.velocity, work);
    for (std::size_t i = 0; i < P.n_owned; ++i)
      if (P.kind[i] == kFluid) P.velocity[i] += dt * (m.nu * work[i] + m.gravity);
    pressure_gradient(m, P, nl, P.pressure, work, bodies.begin_step(P));
    for (std::size_t i = 0; i < P.n_owned; ++i)
      if (P.kind[i] == kFluid) P.velocity[i] -= dt / m.rho * work[i];
    bodies.advance(MPI_COMM_SELF, m, dt, P);
    const auto after = momentum();
    EXPECT_NEAR(bodies.state()[0].force[v], f.body[v], 1e-13 * f.scale) << "RigidBodies gives the reaction";
    const double rate = (after[0] - before[0]) / dt;
    const double external = before[1] * m.gravity[v] - f.walls[v] - visc[kWallGroup][v];
    const double residual = rate - external + visc[kBodyGroup][v];
    // Round-off: the momentum sums (|m v| summed, divided by dt) and the force sums.
    const double tol = 1e-12 * (before[2] / dt + f.scale);
    std::printf("%dD multires step: dP/dt %.6g N, gravity %.6g N, wall reaction %.6g N (pressure) %.3g N "
                "(viscous), body viscous share %.3g N not counted; residual %.2e N (tolerance %.2e N)\n",
                dim, rate, before[1] * m.gravity[v], -f.walls[v], -visc[kWallGroup][v], visc[kBodyGroup][v],
                residual, tol);
    EXPECT_LT(std::abs(residual), tol) << dim << "D";
  }
}
