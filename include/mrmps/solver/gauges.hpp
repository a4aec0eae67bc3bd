#pragma once
/// @file gauges.hpp
/// Water-height gauges (case key gauges[], docs/case-reference.md "Gauges"): the water level
/// on the vertical line through a horizontal point.
///
/// The column of a gauge is the fluid particles j whose horizontal distance to the line is
/// less than their own size L_j (about pi particles per layer in 3D, 2 in 2D). Each is the
/// vertical segment [z_j - L_j/2, z_j + L_j/2]. The level h starts at the floor under the
/// line (the tank floor, or the top of an obstacle the line crosses) and climbs through the
/// particles in order of their reach z_j - L_j: a particle whose centre lies at most L_j above
/// the current level (a gap under it of at most L_j/2) is connected and lifts h to
/// z_j + L_j/2; the first particle that is not connected ends the column. A droplet or a
/// sheet of spray above a gap is not counted; a wet column reads within about +-L/2 of the
/// surface of the particles. The height written is h minus the tank floor.
///
/// In parallel each rank bins its owned column particles by reach (bins of the finest
/// spacing L_min, from floor - L_max to twice the tank height) and keeps, per bin, the
/// lowest reach and the highest top; one MPI_Reduce(MPI_MAX) of (-reach, top) per sample
/// combines them. With bins no wider than L_min, the first particle of a connected bin lifts
/// h above the bin's end (top - reach = 1.5 L_j), so the walk over bins is the walk over
/// particles: the result is exact and does not depend on the rank count.
#include <mpi.h>

#include <vector>

#include "mrmps/case/case_params.hpp"
#include "mrmps/numerics/particles.hpp"
#include "mrmps/io/series.hpp"

namespace mrmps {

/// The vertical bins shared by all gauges of a case.
struct GaugeBins {
  int dim = 3;
  double z0 = 0;    ///< lower end of bin 0 (tank floor - coarsest spacing)
  double width = 0; ///< bin width: the finest spacing
  long count = 0;   ///< bins per gauge (up to twice the tank height above the floor)
  static GaugeBins from_case(const CaseParams& p);
};

/// Local bins of the owned fluid particles in the columns of `points` (their vertical
/// component is ignored): bins[2 (k count + b)] = -(lowest reach), bins[... + 1] = highest
/// top, both -infinity in an empty bin (resized to 2 count points.size()).
void gauge_bins(const Particles& P, const GaugeBins& g, const std::vector<Vec3>& points, std::vector<double>& bins);

/// The water level of one column from its reduced bins (2 count values), starting at `floor`.
double gauge_level(const GaugeBins& g, const double* bins, double floor);

/// The gauges of a case with their sampling times.
class GaugeSet {
 public:
  GaugeSet(std::vector<GaugeSpec> specs, const CaseParams& p);

  /// Declare every gauge in `w` (rank 0).
  void declare(SeriesWriter& w);
  /// Sample the gauges due at time t (as ProbeSet::sample). Collective: one MPI_Reduce;
  /// rank 0 appends the heights to `w` (w may be null on other ranks).
  void sample(MPI_Comm comm, const Particles& P, double t, SeriesWriter* w);
  std::size_t size() const { return specs_.size(); }
  void resume(double t) { schedule_.resume(t); }

 private:
  std::vector<GaugeSpec> specs_;
  std::vector<double> floor_;  ///< level under each line where the column starts
  double tank_floor_ = 0;
  GaugeBins bins_;
  SampleSchedule schedule_;
  std::vector<std::size_t> index_;  ///< series index of each gauge in the writer
};

}  // namespace mrmps
