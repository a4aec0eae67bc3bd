/// The initial particles of a case: resolution zones and the warning on fluid tops off the lattice.
#include <gtest/gtest.h>

#include <algorithm>

#include "mrmps/case/read_case.hpp"
#include "mrmps/setup/geometry.hpp"

using namespace mrmps;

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
  // 0.02 m particles end at 0.30; with that layout the water-entry case's water flowed from
  // the coarse to the medium zone at 0.15 m/s before the impact.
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
