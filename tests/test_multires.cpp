/// Multi-resolution particles (Eqs 16-20, method notes 2 and 6): conservation at interfaces,
/// the per-level neighbour search, and zone generation.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "lattice.hpp"
#include "mrmps/geometry.hpp"
#include "mrmps/solver.hpp"

using namespace mrmps;

namespace {

/// A closed block of three levels side by side along x: strips of spacing l, 2l, 4l, each
/// on its own lattice (faces on the 4l lattice), shifted at random by up to 5% of the size.
Particles three_level_block(int dim, double l, unsigned seed) {
  Particles P;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.05, 0.05);
  const double width = 16 * l, height = 16 * l;  // each strip 16 l wide
  int64_t id = 0;
  for (int level = 0; level < 3; ++level) {
    const double L = l * (1 << level), x0 = level * width;
    const int nx = static_cast<int>(width / L + 0.5), ny = static_cast<int>(height / L + 0.5);
    const int nz = dim == 3 ? ny : 1;
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
          Vec3 x(x0 + (i + 0.5) * L, (j + 0.5) * L, dim == 3 ? (k + 0.5) * L : 0.0);
          for (int d = 0; d < dim; ++d) x[d] += u(rng) * L;
          P.push_back(x, Vec3::Zero(), 0.0, kFluid, L, id++);
        }
  }
  P.n_owned = P.size_all();
  return P;
}

CellGrid block_grid(int dim, double h, double extent) {
  CellGrid g;
  g.dim = dim;
  g.h = h;
  for (int d = 0; d < dim; ++d) {
    g.origin[d] = -h;
    g.n[d] = static_cast<long>(extent / h) + 3;
  }
  return g;
}

}  // namespace

TEST(MultiResolution, PairwisePressureForcesCancel) {
  // Eq 18 with P_i + P_j: sum_i m_i <grad P>_i = 0 over a closed set, at every interface.
  for (int dim : {2, 3}) {
    const double l = 0.01;
    MpsModel m = test::model(dim, 2.1, dim == 2 ? 4.0 : 3.1);
    m.gradient_form = GradientForm::kSymmetric;
    Particles P = three_level_block(dim, l, 11);
    NeighborList nl;
    build_neighbor_list(P, block_grid(dim, m.re_lap(l), 48 * l), m.re_lap_factor, nl);
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> u(0, 5000);
    std::vector<double> p(P.size_all());
    for (auto& x : p) x = u(rng);
    std::vector<Vec3> grad;
    pressure_gradient(m, P, nl, p, grad);
    Vec3 sum = Vec3::Zero();
    double scale = 0;
    int interface_pairs = 0;
    for (std::size_t i = 0; i < P.n_owned; ++i) {
      sum += m.mass(P.size[i]) * grad[i];
      scale += m.mass(P.size[i]) * grad[i].norm();
      for (const int32_t* j = nl.begin(i); j != nl.end(i); ++j) interface_pairs += P.size[*j] != P.size[i];
    }
    EXPECT_GT(interface_pairs, 100) << dim << "D: the block must have interface pairs";
    EXPECT_LT(sum.norm() / scale, 1e-12) << dim << "D: sum of pressure forces " << sum.transpose();
  }
}

TEST(MultiResolution, PndInteractionSymmetric) {
  // m_i A_{j->i} W_ij = m_j A_{i->j} W_ji for every pair of levels 1:2:4 (Eqs 16, 19).
  const MpsModel m = test::model(2, 2.1, 4.0);
  for (double Li : {0.002, 0.004, 0.008})
    for (double Lj : {0.002, 0.004, 0.008}) {
      const double mi = m.mass(Li), mj = m.mass(Lj);
      const double r = 0.5 * pair_radius(m.re(Li), m.re(Lj));
      const double a = mi * size_factor(mi, Li, mj, Lj) * kernel_weight(r, pair_radius(m.re(Li), m.re(Lj)));
      const double b = mj * size_factor(mj, Lj, mi, Li) * kernel_weight(r, pair_radius(m.re(Lj), m.re(Li)));
      EXPECT_NEAR(a, b, 1e-12 * std::abs(a)) << Li << " " << Lj;
      EXPECT_NEAR(mi * laplacian_pair_factor(mi, Li, m.lambda0(Li), mj, Lj, m.lambda0(Lj)),
                  mj * laplacian_pair_factor(mj, Lj, m.lambda0(Lj), mi, Li, m.lambda0(Li)),
                  1e-12 * mi / m.lambda0(Li));
    }
}

TEST(MultiResolution, NeighbourSearchMatchesBruteForceAndVisitsLess) {
  for (int dim : {2, 3}) {
    const double l = 0.01, k = dim == 2 ? 4.0 : 3.1;
    Particles P = three_level_block(dim, l, 5);
    NeighborList fine, coarse;
    build_neighbor_list(P, block_grid(dim, k * l, 48 * l), k, fine);
    build_neighbor_list(P, block_grid(dim, k * 4 * l, 48 * l), k, coarse);
    ASSERT_EQ(fine.index, coarse.index) << dim << "D";
    std::size_t pairs = 0;
    for (std::size_t i = 0; i < P.n_owned; ++i) {
      std::vector<int64_t> brute;
      for (std::size_t j = 0; j < P.size_all(); ++j) {
        const double re = pair_radius(k * P.size[i], k * P.size[j]);
        if (j != i && (P.position[j] - P.position[i]).squaredNorm() < re * re) brute.push_back(P.id[j]);
      }
      std::vector<int64_t> got;
      for (const int32_t* j = fine.begin(i); j != fine.end(i); ++j) got.push_back(P.id[*j]);
      ASSERT_EQ(got, brute) << dim << "D particle " << i;
      pairs += got.size();
    }
    std::printf("%dD 3-level block, %zu particles: %.1f neighbours, visited %.1f (fine cells per level) "
                "vs %.1f (cells of the coarsest radius) per particle\n",
                dim, P.n_owned, double(pairs) / P.n_owned, double(fine.visited) / P.n_owned,
                double(coarse.visited) / P.n_owned);
    EXPECT_LT(fine.visited, coarse.visited);
  }
}

TEST(MultiResolution, ZonesGenerateNonOverlappingLevels) {
  const CaseParams p = read_case(std::string(MRMPS_CASES) + "/hydrostatic_multires_2d.yaml", {"output.dir=/tmp/x"});
  const Particles P = generate_particles(p);
  std::size_t fine = 0, coarse = 0;
  for (std::size_t i = 0; i < P.size_all(); ++i) {
    if (P.kind[i] != kFluid) continue;
    const double y = P.position[i][1];
    (P.size[i] == 0.005 ? fine : coarse)++;
    EXPECT_EQ(P.size[i], y < 0.15 ? 0.005 : 0.01) << "fluid particle at y " << y;
  }
  EXPECT_EQ(fine, 80u * 30u);    // 0.4 x 0.15 at 0.005
  EXPECT_EQ(coarse, 40u * 15u);  // 0.4 x 0.15 at 0.01
  // No two particles closer than 0.9 of their mean size (walls of two sizes included).
  double worst = 1e9;
  for (std::size_t i = 0; i < P.size_all(); ++i)
    for (std::size_t j = i + 1; j < P.size_all(); ++j) {
      const double mean = 0.5 * (P.size[i] + P.size[j]);
      const double d = (P.position[i] - P.position[j]).norm();
      if (d < 2 * mean) worst = std::min(worst, d / mean);
    }
  EXPECT_GT(worst, 0.9);
  // Walls take the size of the zone beside them.
  for (std::size_t i = 0; i < P.size_all(); ++i) {
    if (P.kind[i] == kWall && P.position[i][0] < 0 && P.position[i][1] > 0) {
      EXPECT_EQ(P.size[i], P.position[i][1] < 0.15 ? 0.005 : 0.01);
    }
  }
}

TEST(MultiResolution, SurfaceOffsetsNameTheLevelWhoseTopSticksOut) {
  // Water 0.3 m deep with the surface in a 0.04 m zone: the top row of 0.04 m particles is
  // centred on 0.30 (0.02 + 7 x 0.04) and reaches 0.32, 0.02 m above the water, while the
  // 0.02 m particles end at 0.30; the water-entry case had that layout until session 10 and
  // its water flowed from the coarse to the medium zone at 0.15 m/s before the impact.
  const std::string c = std::string(MRMPS_CASES) + "/water_entry_3d/coarse.yaml";
  const auto old_zones =
      surface_offsets(read_case(c, {"output.dir=/tmp/x", "resolution.zones.1.min=[0.2, 0.0, 0.12]",
                                    "resolution.zones.1.max=[0.8, 0.12, 0.92]"}));
  ASSERT_EQ(old_zones.size(), 1u);
  EXPECT_NE(old_zones[0].find("geometry.fluid.0"), std::string::npos) << old_zones[0];
  EXPECT_NE(old_zones[0].find("0.04 m particles"), std::string::npos) << old_zones[0];
  EXPECT_NE(old_zones[0].find("0.02 m above"), std::string::npos) << old_zones[0];
  EXPECT_TRUE(surface_offsets(read_case(c, {"output.dir=/tmp/x"})).empty());  // the case as shipped
  EXPECT_TRUE(surface_offsets(read_case(std::string(MRMPS_CASES) + "/hydrostatic_multires_2d.yaml",
                                        {"output.dir=/tmp/x"}))
                  .empty());
}
