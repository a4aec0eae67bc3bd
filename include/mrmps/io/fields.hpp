#pragma once
/// @file fields.hpp
/// Output: particle fields with parallel HDF5 (collective writes) and an XDMF index
/// (docs/output.md). Files are written under a temporary name and renamed when complete.
#include <mpi.h>

#include <string>
#include <vector>

#include "mrmps/numerics/particles.hpp"

namespace mrmps {

/// Write the owned particles of every rank into one HDF5 file at `path` (collective): a
/// dataset per state and derived field of Particles::fields (position and velocity N x 3),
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
  /// Path of output number k, relative to the output directory.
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

}  // namespace mrmps
