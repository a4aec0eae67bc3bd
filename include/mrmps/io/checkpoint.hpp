#pragma once
/// @file checkpoint.hpp
/// Checkpoints: the full state of a run in one parallel HDF5 file, so that a restart
/// continues exactly (bitwise on the same rank count). Layout in docs/output.md.
#include <mpi.h>

#include <string>
#include <vector>

#include "mrmps/case/case_params.hpp"
#include "mrmps/io/fields.hpp"
#include "mrmps/numerics/cell_grid.hpp"
#include "mrmps/numerics/particles.hpp"

namespace mrmps {

/// The scalars of the time loop that the next step depends on (besides the particles).
struct RunState {
  long step = 0;
  double time = 0;
  double dt = 0;                 ///< step about to be taken (already computed from the state)
  double next_output = 0;        ///< simulated time of the next field output
  double p_ref = 0;              ///< reference pressure of the stiffness limit of dt
  double dt_start = 0;           ///< first step (the collapse test compares with it)
  long long ppe_iterations = 0;  ///< PPE iterations summed over all steps so far
  long last_output_step = -1;    ///< step of the last field output
  std::vector<double> bodies;    ///< per body: centre, velocity, force (9 numbers; attribute body_state)
  std::vector<double> balance;   ///< LoadBalancer::history() (attribute balance_state; empty: none saved)
  long long next_id = -1;        ///< id of the next particle a split makes (attribute next_id; -1: no refinement)
};

/// The header of a checkpoint: what a restart needs to check and to prepare OUTDIR.
struct CheckpointInfo {
  RunState run;
  int dim = 0;
  int nranks = 0;  ///< rank count that wrote it
  std::vector<FieldSeries::Entry> fields;  ///< field outputs written before it
};

/// A checkpoint as read on one rank.
struct CheckpointData {
  CheckpointInfo info;
  /// True when the rank count matches: `particles` is this rank's saved block in its saved
  /// order and `cell_owners` the saved partition. Otherwise `particles` holds all particles
  /// (to be repartitioned) and `cell_owners` is empty.
  bool own_block = false;
  std::vector<int> cell_owners;
  Particles particles;
};

/// Write OUTDIR/checkpoints/NNNNNN.h5 (NNNNNN = step) collectively via a .tmp file and a
/// rename, then OUTDIR/checkpoints/latest (its path, atomically). Returns the path.
std::string write_checkpoint(MPI_Comm comm, const CaseParams& p, const CellGrid& grid, const RunState& run,
                             const std::vector<FieldSeries::Entry>& fields, const std::vector<int>& cell_owners,
                             const Particles& P);

/// The checkpoint a restart= value names: a checkpoint file as it is; OUTDIR/checkpoints/latest
/// (or any small text file whose first line names a file) the checkpoint it names; a run
/// directory OUTDIR or OUTDIR/checkpoints its `latest`. Anything else is returned unchanged
/// (inspect_checkpoint then says what is wrong with it).
std::string resolve_restart(const std::string& given);

/// Check that `path` (key 'restart') is a checkpoint this case can continue from: readable,
/// of this dimension and cell grid, its data matching its checksum, and of the same physics
/// (the resolved parameters it records against this case's, but for the keys a restart may
/// change and those of restart_allow). Collective; throws CaseError on every rank otherwise.
CheckpointInfo inspect_checkpoint(MPI_Comm comm, const std::string& path, const CaseParams& p,
                                  const CellGrid& grid);

/// Read a checkpoint (collective; inspect_checkpoint first).
CheckpointData read_checkpoint(MPI_Comm comm, const std::string& path);

}  // namespace mrmps
