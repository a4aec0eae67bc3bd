#pragma once
/// @file io.hpp
/// Output: particle fields with parallel HDF5 (collective writes) and an XDMF index
/// (docs/output.md). Files are written under a temporary name and renamed when complete,
/// so a partly written file never replaces a complete one.
#include <mpi.h>

#include <string>
#include <vector>

#include "mrmps/particles.hpp"

namespace mrmps {

/// Write the owned particles of every rank into one HDF5 file at `path` (collective).
/// Datasets: position, velocity (N x 3), pressure, number_density, kind, size, id (N);
/// root attributes `time` and `step`.
void write_fields(MPI_Comm comm, const std::string& path, double time, long step, const Particles& P);

/// The list of field outputs of a run and its XDMF file.
class FieldSeries {
 public:
  /// One field output: its time and particle count.
  struct Entry {
    double time;
    long long n;
  };
  explicit FieldSeries(std::string out_dir) : dir_(std::move(out_dir)) {}
  /// Write fields/NNNNNN.h5 for the current state and rewrite fields.xmf (collective).
  void write(MPI_Comm comm, double time, long step, const Particles& P);
  /// Path of output number k.
  std::string file_name(std::size_t k) const;
  std::size_t count() const { return entries_.size(); }
  const std::vector<Entry>& entries() const { return entries_; }
  /// Continue the series after a restart: the outputs `kept` (fields/000000.h5 on) are those
  /// before the checkpoint; rewrites fields.xmf from them (collective; rank 0 writes).
  void resume(MPI_Comm comm, std::vector<Entry> kept);

 private:
  void write_xdmf() const;
  std::string dir_;
  std::vector<Entry> entries_;
};

/// Rename `tmp` to `path` atomically (same file system); throws on failure.
void commit_file(const std::string& tmp, const std::string& path);

}  // namespace mrmps
