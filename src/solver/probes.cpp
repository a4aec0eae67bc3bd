/// @file probes.cpp
/// Pressure probes: kernel-weighted mean pressure of nearby fluid (method notes section 8).
#include "mrmps/solver/probes.hpp"

#include <cmath>

namespace mrmps {

void probe_sums(const MpsModel& m, const Particles& P, const std::vector<Vec3>& points, std::vector<double>& sums) {
  sums.assign(2 * points.size(), 0.0);
  if (points.empty()) return;
  for (std::size_t j = 0; j < P.n_owned; ++j) {
    if (P.kind[j] != kFluid) continue;
    const double re = m.re(P.size[j]);  // kernel.re x the size of the particle's level
    for (std::size_t k = 0; k < points.size(); ++k) {
      const double d2 = (P.position[j] - points[k]).squaredNorm();
      if (d2 >= re * re) continue;
      const double w = kernel_weight(std::sqrt(d2), re);  // Eq 3
      sums[2 * k] += w;
      sums[2 * k + 1] += w * P.pressure[j];
    }
  }
}

void ProbeSet::declare(SeriesWriter& w, double reference_pressure, double reference_height) {
  index_.clear();
  for (const auto& s : specs_) index_.push_back(w.add_probe(s.name, s.position, reference_pressure, reference_height));
}

void ProbeSet::sample(MPI_Comm comm, const MpsModel& m, const Particles& P, double t, SeriesWriter* w) {
  const std::vector<std::size_t> due = schedule_.due(t);
  if (due.empty()) return;  // the same on every rank: the schedule and t are replicated
  std::vector<Vec3> points;
  for (std::size_t k : due) points.push_back(specs_[k].position);
  std::vector<double> local, global(2 * points.size(), 0.0);
  probe_sums(m, P, points, local);
  MPI_Reduce(local.data(), global.data(), static_cast<int>(local.size()), MPI_DOUBLE, MPI_SUM, 0, comm);
  if (!w) return;
  for (std::size_t q = 0; q < due.size(); ++q)
    w->append(index_.at(due[q]), t, {probe_pressure(global[2 * q], global[2 * q + 1])});
}

}  // namespace mrmps
