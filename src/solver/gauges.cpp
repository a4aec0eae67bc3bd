/// @file gauges.cpp
/// Water-height gauges: the connected fluid column on a vertical line (gauges.hpp).
#include "mrmps/solver/gauges.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mrmps {
namespace {

const double kEmpty = -std::numeric_limits<double>::infinity();

std::vector<double> intervals(const std::vector<GaugeSpec>& s) {
  std::vector<double> v;
  for (const auto& x : s) v.push_back(x.interval);
  return v;
}

/// Squared horizontal distance of x to the vertical line through `point`.
double horizontal_distance2(const Vec3& x, const Vec3& point, int dim) {
  double d2 = 0;
  for (int d = 0; d < dim - 1; ++d) d2 += (x[d] - point[d]) * (x[d] - point[d]);
  return d2;
}

}  // namespace

GaugeBins GaugeBins::from_case(const CaseParams& p) {
  GaugeBins g;
  g.dim = p.dim;
  const int v = p.vertical();
  const double height = p.geometry.tank.max[v] - p.geometry.tank.min[v];
  g.width = p.finest();
  g.z0 = p.geometry.tank.min[v] - p.coarsest();
  g.count = static_cast<long>(std::ceil((2 * height + p.coarsest()) / g.width)) + 1;
  return g;
}

void gauge_bins(const Particles& P, const GaugeBins& g, const std::vector<Vec3>& points, std::vector<double>& bins) {
  bins.assign(2 * g.count * points.size(), kEmpty);
  const int v = g.dim - 1;
  for (std::size_t j = 0; j < P.n_owned; ++j) {
    if (P.kind[j] != kFluid) continue;
    const double L = P.size[j];
    const double reach = P.position[j][v] - L, top = P.position[j][v] + 0.5 * L;
    const long b = static_cast<long>(std::floor((reach - g.z0) / g.width));
    if (b < 0 || b >= g.count) continue;  // far above the tank (spray): never connected
    for (std::size_t k = 0; k < points.size(); ++k) {
      if (horizontal_distance2(P.position[j], points[k], g.dim) >= L * L) continue;
      double* bin = &bins[2 * (k * g.count + b)];
      bin[0] = std::max(bin[0], -reach);
      bin[1] = std::max(bin[1], top);
    }
  }
}

double gauge_level(const GaugeBins& g, const double* bins, double floor) {
  double h = floor;
  for (long b = 0; b < g.count; ++b) {
    if (bins[2 * b] == kEmpty) continue;
    if (-bins[2 * b] > h) break;  // the lowest reach of the bin is above the level: a gap
    h = std::max(h, bins[2 * b + 1]);
  }
  return h;
}

GaugeSet::GaugeSet(std::vector<GaugeSpec> specs, const CaseParams& p)
    : specs_(std::move(specs)), bins_(GaugeBins::from_case(p)), schedule_(intervals(specs_)) {
  const int v = p.vertical();
  tank_floor_ = p.geometry.tank.min[v];
  for (const auto& s : specs_) {
    double floor = tank_floor_;
    for (const Box& o : p.geometry.obstacles) {  // the line crosses an obstacle: the column starts on its top
      bool over = true;
      for (int d = 0; d < v; ++d) over = over && s.position[d] >= o.min[d] && s.position[d] <= o.max[d];
      if (over) floor = std::max(floor, o.max[v]);
    }
    floor_.push_back(floor);
  }
}

void GaugeSet::declare(SeriesWriter& w) {
  index_.clear();
  for (const auto& s : specs_) index_.push_back(w.add_gauge(s.name, s.position));
}

void GaugeSet::sample(MPI_Comm comm, const Particles& P, double t, SeriesWriter* w) {
  const std::vector<std::size_t> due = schedule_.due(t);
  if (due.empty()) return;  // the same on every rank: the schedule and t are replicated
  std::vector<Vec3> points;
  for (std::size_t k : due) points.push_back(specs_[k].position);
  std::vector<double> local, global;
  gauge_bins(P, bins_, points, local);
  global.assign(local.size(), kEmpty);
  MPI_Reduce(local.data(), global.data(), static_cast<int>(local.size()), MPI_DOUBLE, MPI_MAX, 0, comm);
  if (!w) return;
  for (std::size_t q = 0; q < due.size(); ++q) {
    const double h = gauge_level(bins_, &global[2 * q * bins_.count], floor_[due[q]]);
    w->append(index_.at(due[q]), t, {h - tank_floor_});
  }
}

}  // namespace mrmps
