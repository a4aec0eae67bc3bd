/// Case reading: overrides, defaults, unknown keys, errors naming key, file and line.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "mrmps/case/read_case.hpp"

using namespace mrmps;

namespace {

std::string write_case(const std::string& name, const std::string& text) {
  const std::string path = "/tmp/mrmps_test_" + name + ".yaml";
  std::ofstream(path) << text;
  return path;
}

const char* kCase =
    "dimension: 2\n"
    "particles:\n"
    "  spacing: 0.01\n"
    "geometry:\n"
    "  tank: {min: [0, 0], max: [0.4, 0.4]}\n"
    "  fluid:\n"
    "    - {min: [0, 0], max: [0.2, 0.3]}\n"
    "time:\n"
    "  end: 0.5\n"
    "petsc:\n"
    "  pressure_ksp_rtol: 1e-9\n";

}  // namespace

TEST(CaseConfig, DefaultsAndOverrides) {
  const auto file = write_case("ok", kCase);
  const CaseParams p = read_case(file, {"time.end=0.25", "ppe.gamma=0.02", "geometry.fluid.0.max=[0.1, 0.2]"});
  EXPECT_EQ(p.dim, 2);
  EXPECT_DOUBLE_EQ(p.resolution.spacing, 0.01);
  EXPECT_DOUBLE_EQ(p.time.end, 0.25);
  EXPECT_DOUBLE_EQ(p.ppe.gamma, 0.02);
  EXPECT_DOUBLE_EQ(p.geometry.fluid.at(0).max[0], 0.1);
  EXPECT_DOUBLE_EQ(p.kernel.re_lap, 4.0);
  EXPECT_DOUBLE_EQ(p.fluid.gravity[1], -9.81);
  ASSERT_EQ(p.petsc.size(), 1u);
  EXPECT_EQ(p.petsc[0].first, "pressure_ksp_rtol");
  EXPECT_NE(p.resolved_yaml.find("gamma: 0.02"), std::string::npos);
}

TEST(CaseConfig, UnknownKeyNamesKeyAndLine) {
  const auto file = write_case("unknown", std::string(kCase) + "output:\n  intervall: 0.1\n");
  try {
    read_case(file, {});
    FAIL() << "no error";
  } catch (const CaseError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("output.intervall"), std::string::npos) << msg;
    EXPECT_NE(msg.find("line 13"), std::string::npos) << msg;
  }
}

TEST(CaseConfig, BadValueNamesKey) {
  const auto file = write_case("badvalue", kCase);
  try {
    read_case(file, {"time.end=soon"});
    FAIL() << "no error";
  } catch (const CaseError& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("time.end"), std::string::npos) << msg;
    EXPECT_NE(msg.find("command line override"), std::string::npos) << msg;
  }
  EXPECT_THROW(read_case(file, {"dimension=4"}), CaseError);
  EXPECT_THROW(read_case(file, {"noequals"}), CaseError);
}

TEST(CaseConfig, EveryCaseFileReads) {
  // Every case under cases/ (the validation cases included) reads without error, so a
  // renamed key or a bad value in a case file that no quick test runs is caught here.
  int n = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(MRMPS_CASES)) {
    if (e.path().extension() != ".yaml") continue;
    SCOPED_TRACE(e.path().string());
    EXPECT_NO_THROW(read_case(e.path().string(), {"output.dir=/tmp/mrmps_test_every_case"}));
    ++n;
  }
  EXPECT_GE(n, 14);
}

TEST(CaseConfig, GaugesAreRead) {
  const auto file = write_case("gauges", kCase);
  const CaseParams p = read_case(file, {"series.interval=0.01", "gauges=[{name: H1, position: [0.1]}, "
                                                                "{name: H2, position: [0.3], interval: 0.002}]"});
  ASSERT_EQ(p.series.gauges.size(), 2u);
  EXPECT_EQ(p.series.gauges[0].position, Vec3(0.1, 0, 0));
  EXPECT_EQ(p.series.gauges[0].interval, 0.01);
  EXPECT_EQ(p.series.gauges[1].interval, 0.002);
}
