/// PPE at 1, 2 and 4 ranks: the assembled MATMPIAIJ is symmetric and the solve converges.
#include <gtest/gtest.h>

#include <sstream>

#include "mrmps/solver.hpp"

using namespace mrmps;

namespace {

CaseParams small_case(const std::string& name, std::vector<std::string> extra) {
  extra.push_back("output.dir=/tmp/mrmps_test_ppe");
  return read_case(std::string(MRMPS_CASES) + "/" + name, extra);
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
}

}  // namespace

TEST(Ppe, SymmetricAndConverges2D) {
  check_step(small_case("dambreak_2d.yaml", {"particles.spacing=0.008"}));
}

TEST(Ppe, SymmetricAndConverges3D) {
  check_step(small_case("dambreak_3d_small.yaml", {"particles.spacing=0.02"}));
}

TEST(Ppe, SymmetricWithInterfacePairs) {
  // Three levels (0.002 / 0.004 / 0.008) in one matrix: the mass-scaled Eq 20 rows stay symmetric.
  check_step(small_case("dambreak_obstacle_2d/multi.yaml", {}));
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
