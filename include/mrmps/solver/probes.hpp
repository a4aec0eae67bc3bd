#pragma once
/// @file probes.hpp
/// Pressure probes (method notes section 8): the kernel-weighted mean pressure of the fluid
/// particles within re of a point, P(x) = sum_j W(|x - r_j|, re_j) P_j / sum_j W(...),
/// j fluid, re_j = kernel.re * L_j (the radius of the particle's level). Only fluid
/// particles carry weight, so a probe on a wall face reads the fluid next to it.
#include <mpi.h>

#include <vector>

#include "mrmps/solver/settings.hpp"
#include "mrmps/numerics/operators.hpp"
#include "mrmps/io/series.hpp"

namespace mrmps {

/// Local sums over the owned fluid particles: sums[2k] = sum W, sums[2k+1] = sum W P,
/// for points[k] (sums are resized to 2 * points.size()).
void probe_sums(const MpsModel& m, const Particles& P, const std::vector<Vec3>& points, std::vector<double>& sums);

/// Pressure from the global sums of one point: sum W P / sum W, 0 when no fluid is in range
/// (a dry probe reads the air pressure, 0).
inline double probe_pressure(double sum_w, double sum_wp) { return sum_w > 0 ? sum_wp / sum_w : 0.0; }

/// The probes of a case with their sampling times.
class ProbeSet {
 public:
  explicit ProbeSet(std::vector<ProbeSpec> specs) : specs_(std::move(specs)), schedule_(intervals(specs_)) {}

  /// Declare every probe in `w` (rank 0): attributes position, rho g H and H.
  void declare(SeriesWriter& w, double reference_pressure, double reference_height);
  /// Sample the probes due at time t (every probe on the first call; interval 0: every
  /// call). Collective: one MPI_Reduce for all due probes; rank 0 appends the rows to `w`
  /// (w may be null on other ranks).
  void sample(MPI_Comm comm, const MpsModel& m, const Particles& P, double t, SeriesWriter* w);
  std::size_t size() const { return specs_.size(); }
  /// After a restart at time t: the next samples at the first multiples of the intervals
  /// after t (the rows up to t are already in series.h5).
  void resume(double t) { schedule_.resume(t); }

 private:
  static std::vector<double> intervals(const std::vector<ProbeSpec>& s) {
    std::vector<double> v;
    for (const auto& x : s) v.push_back(x.interval);
    return v;
  }
  std::vector<ProbeSpec> specs_;
  SampleSchedule schedule_;         ///< sampling times of the probes
  std::vector<std::size_t> index_;  ///< series index of each probe in the writer
};

}  // namespace mrmps
