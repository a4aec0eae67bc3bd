/// PPE at 1, 2 and 4 ranks: the assembled MATMPIAIJ is symmetric and the solve converges.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "mrmps/case/read_case.hpp"
#include "mrmps/solver/simulation.hpp"

using namespace mrmps;

namespace {

CaseParams small_case(const std::string& name, std::vector<std::string> extra) {
  extra.push_back("output.dir=/tmp/mrmps_test_ppe");
  return read_case(std::string(MRMPS_CASES) + "/" + name, extra);
}

/// CG needs a symmetric preconditioner M: v.(M u) = u.(M v) for any u, v. BoomerAMG's V-cycle
/// is symmetric when the sweep up the cycle is the adjoint of the sweep down it (mrmps' default:
/// forward Gauss-Seidel down, backward up). Measured: 2e-16 to 6e-16 relative at 1 to 4 ranks;
/// checked at 1e-10, while forward sweeps both ways miss it by 1e-3 (measured).
void expect_symmetric_preconditioner(KSP ksp, Mat A) {
  PC pc;
  KSPGetPC(ksp, &pc);
  Vec u, v, Mu, Mv;
  MatCreateVecs(A, &u, &v);
  VecDuplicate(u, &Mu);
  VecDuplicate(u, &Mv);
  PetscRandom rnd;
  PetscRandomCreate(PETSC_COMM_WORLD, &rnd);
  VecSetRandom(u, rnd);
  VecSetRandom(v, rnd);
  ASSERT_EQ(PCApply(pc, u, Mu), 0);
  ASSERT_EQ(PCApply(pc, v, Mv), 0);
  PetscScalar vMu, uMv;
  PetscReal nv, nMu;
  VecDot(v, Mu, &vMu);
  VecDot(u, Mv, &uMv);
  VecNorm(v, NORM_2, &nv);
  VecNorm(Mu, NORM_2, &nMu);
  EXPECT_LT(std::abs(vMu - uMv), 1e-10 * nv * nMu) << "v.Mu " << vMu << ", u.Mv " << uMv;
  PetscRandomDestroy(&rnd);
  VecDestroy(&u);
  VecDestroy(&v);
  VecDestroy(&Mu);
  VecDestroy(&Mv);
}

void check_step(const CaseParams& p) {
  std::ostringstream log;
  Simulation sim(PETSC_COMM_WORLD, p, log);
  for (int k = 0; k < 3; ++k) sim.advance();
  Mat A = sim.pressure_solver().matrix();
  PetscBool symmetric = PETSC_FALSE;
  ASSERT_EQ(MatIsSymmetric(A, 1e-12, &symmetric), 0);
  EXPECT_TRUE(symmetric) << "PPE matrix not symmetric";
  PetscReal norm;
  MatNorm(A, NORM_INFINITY, &norm);
  EXPECT_GT(norm, 0);
  EXPECT_GT(sim.last_ppe().reason, 0) << "KSP did not converge";
  EXPECT_GT(sim.last_ppe().rows, 100);
  EXPECT_LT(sim.last_ppe().iterations, 50);
  MatType type;
  MatGetType(A, &type);
  EXPECT_STREQ(type, MATMPIAIJ);
  // The sparser matrix BoomerAMG is built on (ppe.preconditioner_radius, default kernel.re):
  // symmetric too, and with fewer entries than A.
  Mat Ap = sim.pressure_solver().preconditioner_matrix();
  ASSERT_NE(Ap, A) << "default ppe.preconditioner_radius should give a separate matrix";
  ASSERT_EQ(MatIsSymmetric(Ap, 1e-12, &symmetric), 0);
  EXPECT_TRUE(symmetric) << "preconditioner matrix not symmetric";
  MatInfo ia, ip;
  MatGetInfo(A, MAT_GLOBAL_SUM, &ia);
  MatGetInfo(Ap, MAT_GLOBAL_SUM, &ip);
  EXPECT_LT(ip.nz_used, 0.7 * ia.nz_used);
  expect_symmetric_preconditioner(sim.pressure_solver().ksp(), A);
}

/// Relative L2 difference of two pressure fields by particle id (all ranks).
double relative_difference(const std::map<int64_t, double>& a, const std::map<int64_t, double>& b) {
  EXPECT_EQ(a.size(), b.size());
  double sums[2] = {0, 0};
  for (const auto& [id, p] : a) {
    const auto it = b.find(id);
    const double q = it == b.end() ? 0.0 : it->second;
    sums[0] += (p - q) * (p - q);
    sums[1] += p * p;
  }
  MPI_Allreduce(MPI_IN_PLACE, sums, 2, MPI_DOUBLE, MPI_SUM, PETSC_COMM_WORLD);
  return sums[1] > 0 ? std::sqrt(sums[0] / sums[1]) : 1.0;
}

/// Owned pressures by particle id after `steps` steps.
std::map<int64_t, double> pressures_after(const CaseParams& p, int steps) {
  std::ostringstream log;
  Simulation sim(PETSC_COMM_WORLD, p, log);
  for (int k = 0; k < steps; ++k) sim.advance();
  const Particles& P = sim.particles();
  std::map<int64_t, double> out;
  for (std::size_t i = 0; i < P.n_owned; ++i) out[P.id[i]] = P.pressure[i];
  return out;
}

}  // namespace

TEST(Ppe, SymmetricAndConverges2D) {
  check_step(small_case("dambreak_2d.yaml", {"particles.spacing=0.008", "ppe.preconditioner_lag=1"}));
}

TEST(Ppe, SymmetricAndConverges3D) {
  check_step(small_case("dambreak_3d_small.yaml", {"particles.spacing=0.02", "ppe.preconditioner_lag=1"}));
}

TEST(Ppe, SymmetricWithInterfacePairs) {
  // Three levels (0.002 / 0.004 / 0.008) in one matrix: the mass-scaled Eq 20 rows stay symmetric.
  check_step(small_case("dambreak_obstacle_2d/multi.yaml", {"ppe.preconditioner_lag=1"}));
}

TEST(Ppe, GamgAlsoConverges) {
  PetscOptionsSetValue(nullptr, "-pressure_pc_type", "gamg");
  const CaseParams p = small_case("dambreak_2d.yaml", {"particles.spacing=0.008"});
  std::ostringstream log;
  Simulation sim(PETSC_COMM_WORLD, p, log);
  for (int k = 0; k < 3; ++k) {  // the system size changes between steps
    sim.advance();
    EXPECT_GT(sim.last_ppe().reason, 0);
  }
  PC pc;
  KSPGetPC(sim.pressure_solver().ksp(), &pc);
  PCType type;
  PCGetType(pc, &type);
  EXPECT_STREQ(type, PCGAMG);
  PetscOptionsClearValue(nullptr, "-pressure_pc_type");
}

TEST(Ppe, SparsePreconditionerSolvesTheSameSystem) {
  // The preconditioner only steers the Krylov iteration on A: at rtol 1e-12 the pressures of
  // the first step agree with those of a preconditioner built on A itself to kappa * rtol
  // (kappa of this 2,000-row PPE is below 1e4: 1e-8; checked at 1e-7).
  PetscOptionsSetValue(nullptr, "-pressure_ksp_rtol", "1e-12");
  const auto full = pressures_after(small_case("dambreak_2d.yaml", {"particles.spacing=0.008",
                                                                    "ppe.preconditioner_radius=0"}), 1);
  const auto sparse = pressures_after(small_case("dambreak_2d.yaml", {"particles.spacing=0.008"}), 1);
  PetscOptionsClearValue(nullptr, "-pressure_ksp_rtol");
  ASSERT_EQ(full.size(), sparse.size());
  EXPECT_LT(relative_difference(full, sparse), 1e-7);
}

TEST(Ppe, LaggedPreconditionerIsSymmetric) {
  // Steps 1-4 apply the hierarchy of step 0 to their own rows, matched by particle id (at 2
  // and 4 ranks some to their build row on another rank; rows without a match take Jacobi):
  // still a symmetric preconditioner, as CG needs (the check of expect_symmetric_preconditioner).
  const CaseParams p = small_case("dambreak_2d.yaml", {"particles.spacing=0.008", "ppe.preconditioner_lag=10"});
  std::ostringstream log;
  Simulation sim(PETSC_COMM_WORLD, p, log);
  sim.advance();
  EXPECT_TRUE(sim.last_ppe().preconditioner_built);
  for (int k = 0; k < 4; ++k) sim.advance();
  EXPECT_FALSE(sim.last_ppe().preconditioner_built) << "step 5 should use the hierarchy of step 0";
  EXPECT_GT(sim.last_ppe().reason, 0);
  EXPECT_EQ(sim.pressure_solver().preconditioner_builds(), 1);
  expect_symmetric_preconditioner(sim.pressure_solver().ksp(), sim.pressure_solver().matrix());
}

TEST(Ppe, LaggedPreconditionerSolvesTheSameSystem) {
  // The preconditioner only steers CG: at rtol 1e-12, five steps with the hierarchy of step 0
  // give the pressures of five steps that build it every step, to kappa * rtol (1e-8, as in
  // SparsePreconditionerSolvesTheSameSystem; checked at 1e-7).
  PetscOptionsSetValue(nullptr, "-pressure_ksp_rtol", "1e-12");
  const auto every = pressures_after(small_case("dambreak_2d.yaml", {"particles.spacing=0.008",
                                                                     "ppe.preconditioner_lag=1"}), 5);
  const auto lagged = pressures_after(small_case("dambreak_2d.yaml", {"particles.spacing=0.008",
                                                                      "ppe.preconditioner_lag=10"}), 5);
  PetscOptionsClearValue(nullptr, "-pressure_ksp_rtol");
  EXPECT_LT(relative_difference(every, lagged), 1e-7);
}

TEST(Ppe, KspReusedAcrossSteps) {
  const CaseParams p = small_case("dambreak_2d.yaml", {"particles.spacing=0.008"});
  std::ostringstream log;
  Simulation sim(PETSC_COMM_WORLD, p, log);
  sim.advance();
  const KSP first = sim.pressure_solver().ksp();
  for (int k = 0; k < 3; ++k) sim.advance();
  EXPECT_EQ(sim.pressure_solver().ksp(), first);
  EXPECT_GT(sim.last_ppe().reason, 0);
}

namespace {

/// Largest |P - rho g (H - z)| / (rho g H) over the fluid after the first step of the periodic
/// 3D layer at rest (hydrostatic_3d.yaml, H = 0.1 m, no side walls), with the PND term off
/// (ppe.gamma=0): the PPE's source is then 0 and its Dirichlet values hydrostatic, so its
/// solution is the hydrostatic field wherever the discrete Laplacian of that field is 0.
double layer_pressure_error(const std::string& laplacian_reference, PetscInt* iterations) {
  PetscOptionsSetValue(nullptr, "-pressure_ksp_rtol", "1e-12");
  const CaseParams p = small_case("hydrostatic_3d.yaml", {"geometry.periodic=[x, y]", "ppe.gamma=0",
                                                          "ppe.laplacian_reference=" + laplacian_reference});
  std::ostringstream log;
  Simulation sim(PETSC_COMM_WORLD, p, log);
  std::map<int64_t, double> z0;
  const Particles& P = sim.particles();
  for (std::size_t i = 0; i < P.n_owned; ++i) z0[P.id[i]] = P.position[i][2];
  sim.advance();
  PetscOptionsClearValue(nullptr, "-pressure_ksp_rtol");
  *iterations = sim.last_ppe().iterations;
  const double rho_g = p.fluid.density * 9.81, H = 0.1;
  double err = 0;
  for (std::size_t i = 0; i < P.n_owned; ++i)
    if (P.kind[i] == kFluid) err = std::max(err, std::abs(P.pressure[i] - rho_g * (H - z0.at(P.id[i]))) / (rho_g * H));
  MPI_Allreduce(MPI_IN_PLACE, &err, 1, MPI_DOUBLE, MPI_MAX, PETSC_COMM_WORLD);
  return err;
}

}  // namespace

TEST(Ppe, HydrostaticLaplacianReferenceKeepsALayerHydrostatic) {
  // ppe.laplacian_reference: hydrostatic (docs/numerics.md, "Surface level"). Next to the free
  // surface the stencil is cut and Eq 8 of the linear field rho g (H - z) is not 0, so the PPE
  // moves the pressure off it (measured 4.4% of rho g H, the second row raised); acting on
  // P - rho g.r, the Laplacian of the hydrostatic field is 0 on any stencil, and the initial
  // (hydrostatic) pressure is already the discrete solution: 0 iterations, error at round-off.
  PetscInt it_ref = 0, it_plain = 0;
  const double with = layer_pressure_error("hydrostatic", &it_ref);
  const double without = layer_pressure_error("pressure", &it_plain);
  EXPECT_LT(with, 1e-10);
  EXPECT_EQ(it_ref, 0);
  EXPECT_GT(without, 0.01);
  EXPECT_GT(it_plain, 0);
}
