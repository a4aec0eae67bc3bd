/// Multi-resolution particles (Eqs 16-20, method notes 2 and 6): conservation at interfaces,
/// the per-level neighbour search (zone generation: test_geometry.cpp).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "lattice.hpp"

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
