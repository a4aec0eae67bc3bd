/// Series file (SeriesWriter: append, flush, resume) and probe weights.
#include <gtest/gtest.h>
#include <hdf5.h>
#include <unistd.h>

#include "lattice.hpp"
#include "mrmps/case/read_case.hpp"
#include "mrmps/solver/gauges.hpp"
#include "mrmps/solver/probes.hpp"
#include "mrmps/io/series.hpp"

using namespace mrmps;

namespace {

std::vector<double> read_dataset(const std::string& file, const std::string& name) {
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  const hid_t d = H5Dopen2(f, name.c_str(), H5P_DEFAULT);
  const hid_t s = H5Dget_space(d);
  const hssize_t n = H5Sget_simple_extent_npoints(s);
  std::vector<double> v(n);
  if (n > 0) H5Dread(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data());
  H5Sclose(s);
  H5Dclose(d);
  H5Fclose(f);
  return v;
}

std::string temp_file(const char* tag) {
  return "/tmp/mrmps_test_series_" + std::string(tag) + "_" + std::to_string(getpid()) + ".h5";
}

}  // namespace

TEST(Series, RowsAppearOnlyAfterFlushAndResumeDropsLaterRows) {
  const std::string path = temp_file("resume");
  {
    SeriesWriter w(path);
    w.create();
    const std::size_t p = w.add_probe("P1", Vec3(0.1, 0.2, 0), 2943.0, 0.3);
    const std::size_t b = w.add_body("B", 5.0);
    for (int k = 0; k < 5; ++k) {
      w.append(p, 0.1 * k, {100.0 + k});
      w.append(b, 0.1 * k, {0, 1.0 - k, 0, 0, -1.0 * k, 0, 0, 9.81 * k, 0});
      if (k == 1) w.flush();
    }
    EXPECT_EQ(read_dataset(path, "/probes/P1/time").size(), 2u);  // rows 2..4 only buffered
    w.flush();
    EXPECT_EQ(read_dataset(path, "/probes/P1/pressure"), (std::vector<double>{100, 101, 102, 103, 104}));
    EXPECT_EQ(read_dataset(path, "/bodies/B/force").size(), 15u);
  }
  // Restart at t = 0.2 (rows at 0.3 and 0.4 go), then the run goes on from there.
  SeriesWriter w(path);
  w.resume(0.2 + 1e-12);
  const std::size_t p = w.add_probe("P1", Vec3(0.1, 0.2, 0), 2943.0, 0.3);
  const std::size_t b = w.add_body("B", 5.0);
  EXPECT_EQ(w.rows(p), 3u);
  EXPECT_EQ(read_dataset(path, "/bodies/B/position").size(), 9u);
  w.append(p, 0.25, {200.0});
  w.append(b, 0.25, {0, 7, 0, 0, 8, 0, 0, 9, 0});
  w.flush();
  EXPECT_EQ(read_dataset(path, "/probes/P1/time"), (std::vector<double>{0.0, 0.1, 0.2, 0.25}));
  EXPECT_EQ(read_dataset(path, "/probes/P1/pressure"), (std::vector<double>{100, 101, 102, 200}));
  const auto v = read_dataset(path, "/bodies/B/velocity");
  ASSERT_EQ(v.size(), 12u);
  EXPECT_EQ(v[3 * 2 + 1], -2.0);
  EXPECT_EQ(v[3 * 3 + 1], 8.0);
  EXPECT_EQ(read_dataset(path, "/bodies/B/time").size(), 4u);
  std::remove(path.c_str());
}

TEST(Series, ResumeWithoutFileIsAnError) {
  SeriesWriter w("/tmp/mrmps_no_such_dir/series.h5");
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // the expected HDF5 error stack is noise here
  EXPECT_THROW(w.resume(1.0), RunError);
}

TEST(Probes, UniformPressureIsReadExactlyAndOnlyFluidCounts) {
  // 12 x 12 lattice, P = 1234 in the fluid; the bottom three rows are walls with P = 9999.
  const double l0 = 0.01;
  const MpsModel m = test::model(2, 2.1, 4.0);
  Particles P = test::lattice(2, 12, l0);
  for (std::size_t i = 0; i < P.n_owned; ++i) {
    const bool wall = P.position[i][1] < 2.5 * l0;
    P.kind[i] = wall ? kWall : kFluid;
    P.pressure[i] = wall ? 9999.0 : 1234.0;
  }
  // Inside the fluid, on the wall face (y = 2.5 l0), and far away (no fluid within re).
  std::vector<Vec3> points{Vec3(6 * l0, 7 * l0, 0), Vec3(6 * l0, 2.5 * l0, 0), Vec3(1.0, 1.0, 0)};
  std::vector<double> s;
  probe_sums(m, P, points, s);
  ASSERT_EQ(s.size(), 6u);
  EXPECT_NEAR(probe_pressure(s[0], s[1]), 1234.0, 1e-9);
  EXPECT_NEAR(probe_pressure(s[2], s[3]), 1234.0, 1e-9);
  EXPECT_GT(s[2], 0.0);
  EXPECT_EQ(probe_pressure(s[4], s[5]), 0.0);
  // A linear field p = 1000 y read at a lattice-symmetric point is exact (symmetric weights).
  for (std::size_t i = 0; i < P.n_owned; ++i) P.pressure[i] = 1000.0 * P.position[i][1];
  probe_sums(m, P, {Vec3(6 * l0, 7 * l0, 0)}, s);
  EXPECT_NEAR(probe_pressure(s[0], s[1]), 1000.0 * 7 * l0, 1e-9);
}

namespace {

/// A 3D case of tank 0.2 x 0.1 x 0.15 at l0 = 0.01 for the gauge bins.
CaseParams gauge_case() {
  return read_case(std::string(MRMPS_CASES) + "/hydrostatic_3d.yaml",
                   {"output.dir=/tmp/x", "gauges=[{name: G, position: [0.1, 0.05]}]"});
}

double level_of(const Particles& P, const GaugeBins& g, const Vec3& point, double floor) {
  std::vector<double> bins;
  gauge_bins(P, g, {point}, bins);
  return gauge_level(g, bins.data(), floor);
}

}  // namespace

TEST(Gauges, ConnectedColumnIgnoresSprayAboveAGap) {
  // A 3D column of 8 layers of l0 = 0.01 on the floor z = 0 (centres at (k + 1/2) l0): the
  // level is its top, 0.08. A droplet 1.5 l0 above the top (gap l0 > l0/2) is not counted;
  // one touching the top (gap 0.3 l0) is, and lifts the level by its size.
  const CaseParams p = gauge_case();
  const GaugeBins g = GaugeBins::from_case(p);
  EXPECT_EQ(g.width, 0.01);
  const double l0 = 0.01;
  const Vec3 line(0.1, 0.05, 0);
  Particles P;
  int64_t id = 0;
  for (int k = 0; k < 8; ++k)
    for (int i = -2; i <= 2; ++i)
      for (int j = -2; j <= 2; ++j)
        P.push_back(Vec3(0.1 + i * l0, 0.05 + j * l0, (k + 0.5) * l0), Vec3::Zero(), 0, kFluid, l0, id++);
  P.push_back(Vec3(0.1, 0.05, -0.5 * l0), Vec3::Zero(), 0, kWall, l0, id++);  // solids never count
  P.n_owned = P.size_all();
  EXPECT_NEAR(level_of(P, g, line, 0.0), 0.08, 1e-12);
  P.push_back(Vec3(0.1, 0.05, 0.08 + 1.5 * l0), Vec3::Zero(), 0, kFluid, l0, id++);  // above a gap
  P.n_owned = P.size_all();
  EXPECT_NEAR(level_of(P, g, line, 0.0), 0.08, 1e-12);
  P.push_back(Vec3(0.1 + 0.5 * l0, 0.05, 0.08 + 0.8 * l0), Vec3::Zero(), 0, kFluid, l0, id++);  // touching
  P.n_owned = P.size_all();
  // The touching droplet lifts the level to its top, 0.08 + 1.3 l0; the first one, now within
  // l0 of that level, is connected too: top 0.08 + 2 l0.
  EXPECT_NEAR(level_of(P, g, line, 0.0), 0.08 + 2 * l0, 1e-12);
  // A line 2 l0 beside the column edge (outside every particle's radius L) is dry: the floor.
  EXPECT_EQ(level_of(P, g, Vec3(0.1 + 4 * l0, 0.05, 0), 0.0), 0.0);
  // Split over two "ranks" (owned halves), bins combined by max: the same level.
  std::vector<double> a, b;
  Particles lo = P, hi = P;
  for (std::size_t i = 0; i < P.n_owned; ++i) (i % 2 ? lo : hi).kind[i] = kDummy;
  gauge_bins(lo, g, {line}, a);
  gauge_bins(hi, g, {line}, b);
  for (std::size_t i = 0; i < a.size(); ++i) a[i] = std::max(a[i], b[i]);
  EXPECT_NEAR(gauge_level(g, a.data(), 0.0), 0.08 + 2 * l0, 1e-12);
}

TEST(Series, GaugeRowsAreWrittenAndResumeDropsLaterRows) {
  const std::string path = temp_file("gauge");
  {
    SeriesWriter w(path);
    w.create();
    const std::size_t k = w.add_gauge("H1", Vec3(0.5, 0.25, 0));
    for (int i = 0; i < 4; ++i) w.append(k, 0.1 * i, {0.3 - 0.01 * i});
    w.flush();
  }
  SeriesWriter w(path);
  w.resume(0.1 + 1e-12);
  const std::size_t k = w.add_gauge("H1", Vec3(0.5, 0.25, 0));
  EXPECT_EQ(w.rows(k), 2u);
  w.append(k, 0.15, {0.2});
  w.flush();
  EXPECT_EQ(read_dataset(path, "/gauges/H1/time"), (std::vector<double>{0.0, 0.1, 0.15}));
  EXPECT_EQ(read_dataset(path, "/gauges/H1/height"), (std::vector<double>{0.3, 0.29, 0.2}));
  std::remove(path.c_str());
}
