#pragma once
/// @file series.hpp
/// Time series of probes and bodies in OUTDIR/series.h5 (docs/output.md): one group per
/// series (/probes/<name>, /bodies/<name>), extendable chunked datasets whose first is
/// `time`. Rows are buffered and appended by flush(), which opens, extends, writes and closes
/// the file: between flushes the file on disk is complete and closed, so a crash keeps
/// everything up to the last flush. Serial HDF5, used by one rank (rank 0) only.
#include <hdf5.h>

#include <string>
#include <utility>
#include <vector>

#include "mrmps/numerics/particles.hpp"

namespace mrmps {

/// Sampling times of series with their own intervals (probes, gauges): a series is due at
/// its first call, then at the first call at or after each multiple of its interval
/// (interval 0: every call). Replicated on every rank (t is the same everywhere).
class SampleSchedule {
 public:
  explicit SampleSchedule(std::vector<double> intervals)
      : interval_(std::move(intervals)), next_(interval_.size(), 0.0) {}
  /// The indices due at time t, in order; their next times move past t.
  std::vector<std::size_t> due(double t);
  /// After a restart at time t: the next samples at the first multiples of the intervals
  /// after t (the rows up to t are already in series.h5).
  void resume(double t);

 private:
  std::vector<double> interval_, next_;
};

class SeriesWriter {
 public:
  /// A writer for `path`; the file is not touched before create() or resume().
  explicit SeriesWriter(std::string path) : path_(std::move(path)) {}

  /// Start a new file with the empty groups /probes, /gauges and /bodies (an old file is replaced).
  void create();
  /// Open the existing file and drop, in every group under /probes, /gauges and /bodies, the rows
  /// with time > t (a restart at time t). Throws RunError when the file cannot be opened.
  void resume(double t);

  /// Declare the probe series /probes/<name> (datasets time, pressure) with attributes
  /// `position` (3), `reference_pressure` (rho g H) and `reference_height` (H). After
  /// resume() an existing group is reused and its rows are kept. Returns the series index.
  std::size_t add_probe(const std::string& name, const Vec3& position, double reference_pressure,
                        double reference_height);
  /// Declare the gauge series /gauges/<name> (datasets time, height) with the attribute
  /// `position` (3: the horizontal point, vertical component 0). Returns the series index.
  std::size_t add_gauge(const std::string& name, const Vec3& position);
  /// Declare /bodies/<name> (time; position, velocity, force as n x 3) with attribute `mass`.
  std::size_t add_body(const std::string& name, double mass);

  /// Buffer one row: values are the columns after `time`, in declaration order
  /// (probe: pressure; gauge: height; body: position, velocity, force).
  void append(std::size_t series, double time, const std::vector<double>& values);
  /// Append the buffered rows to the file and close it.
  void flush();

  /// Rows of a series, on disk and buffered.
  std::size_t rows(std::size_t series) const;
  const std::string& path() const { return path_; }

 private:
  struct Column {
    std::string name;
    hsize_t width;  ///< 1: a 1-D dataset; 3: n x 3
  };
  struct Series {
    std::string group;
    std::vector<Column> columns;  ///< time first
    hsize_t on_disk = 0;
    std::vector<double> buffer;  ///< row-major rows not yet written
  };
  std::size_t declare(const std::string& group, std::vector<Column> columns,
                      const std::vector<std::pair<std::string, std::vector<double>>>& attributes);
  std::string path_;
  std::vector<Series> series_;
};

}  // namespace mrmps
