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

#include "mrmps/particles.hpp"

namespace mrmps {

class SeriesWriter {
 public:
  /// A writer for `path`; the file is not touched before create() or resume().
  explicit SeriesWriter(std::string path) : path_(std::move(path)) {}

  /// Start a new file with the empty groups /probes and /bodies (an old file is replaced).
  void create();
  /// Open the existing file and drop, in every group under /probes and /bodies, the rows
  /// with time > t (a restart at time t). Throws RunError when the file cannot be opened.
  void resume(double t);

  /// Declare the probe series /probes/<name> (datasets time, pressure) with attributes
  /// `position` (3), `reference_pressure` (rho g H) and `reference_height` (H). After
  /// resume() an existing group is reused and its rows are kept. Returns the series index.
  std::size_t add_probe(const std::string& name, const Vec3& position, double reference_pressure,
                        double reference_height);
  /// Declare /bodies/<name> (time; position, velocity, force as n x 3) with attribute `mass`.
  std::size_t add_body(const std::string& name, double mass);

  /// Buffer one row: values are the columns after `time`, in declaration order
  /// (probe: pressure; body: position, velocity, force).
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
