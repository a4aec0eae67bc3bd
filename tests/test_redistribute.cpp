/// MigrationPlan::to_owners (MPI): particles reach owners that are not neighbour ranks.
#include <gtest/gtest.h>

#include <algorithm>

#include "mrmps/parallel/balance.hpp"
#include "mrmps/case/read_case.hpp"
#include "mrmps/parallel/halo.hpp"
#include "mrmps/parallel/migration.hpp"
#include "mrmps/setup/geometry.hpp"

using namespace mrmps;

// Cells dealt to ranks in a scrambled order (most owners are not neighbours of the old
// ones): after redistribute every particle is owned by its cell's rank, and the particle
// ids are those before (each once).
TEST(Redistribute, ScrambledOwnersReachEveryRank) {
  const CaseParams p = read_case(std::string(MRMPS_CASES) + "/dambreak_2d.yaml",
                                 {"particles.spacing=0.008", "output.dir=/tmp/mrmps_test_redistribute"});
  const CellGrid grid = case_cell_grid(p);
  Particles all = generate_particles(p);
  Partition dom(MPI_COMM_WORLD, grid);
  HaloPlan halo;
  dom.partition(cell_work(grid, all, all.size_all()));
  Particles P = dom.select_owned(all);
  halo.build(dom, P);
  std::vector<int> owners(grid.count());
  for (long c = 0; c < grid.count(); ++c) owners[c] = static_cast<int>((c * 7919) % 13) % dom.nranks();
  dom.assign(owners);
  EXPECT_EQ(dom.owners(), owners);
  MigrationPlan::to_owners(dom, P).apply(P);
  EXPECT_EQ(P.n_ghost(), 0u);
  for (std::size_t i = 0; i < P.n_owned; ++i) ASSERT_EQ(owners[grid.cell_of(P.position[i])], dom.rank());
  // Gather the ids on rank 0: the same set as generated.
  int n = static_cast<int>(P.n_owned), size = dom.nranks();
  std::vector<int> counts(size), displ(size + 1, 0);
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, dom.comm());
  for (int r = 0; r < size; ++r) displ[r + 1] = displ[r] + counts[r];
  std::vector<int64_t> ids(displ[size]);
  MPI_Allgatherv(P.id.data(), n, MPI_INT64_T, ids.data(), counts.data(), displ.data(), MPI_INT64_T, dom.comm());
  std::sort(ids.begin(), ids.end());
  std::vector<int64_t> expect = all.id;
  std::sort(expect.begin(), expect.end());
  EXPECT_EQ(ids, expect);
  // The new partition's halo is consistent: ghosts come only from cells next to owned cells.
  halo.build(dom, P);
  std::vector<long> st;
  for (std::size_t i = P.n_owned; i < P.size_all(); ++i) {
    grid.stencil(grid.cell_of(P.position[i]), st);
    EXPECT_TRUE(std::any_of(st.begin(), st.end(), [&](long s) { return owners[s] == dom.rank(); }));
  }
}
