#pragma once
/// @file output_dir.hpp
/// The output directory of a run (docs/output.md, "The output directory"): prepared only after
/// every check of the run has passed, so that a run that refuses to start changes nothing.
#include <string>
#include <vector>

#include "mrmps/case/case_params.hpp"

namespace mrmps {

/// Prepare OUTDIR on rank 0: create it; on a fresh run remove every file an earlier run of
/// mrmps wrote there (so the directory never mixes two runs; files mrmps does not write are
/// kept); on a restart from step S remove the field files after the checkpoint's `keep_fields`,
/// the checkpoints after step S and the earlier run's crash.h5 and summary.json. A restart into
/// another directory than its checkpoint's run clears that directory as a fresh run does and
/// copies the run's series.h5 and balance.csv there, so the series go on. Then write case.yaml
/// and resolved.yaml. Returns the names removed (relative to OUTDIR, a folder's
/// files summed as "fields/ (21 files)"). Throws CaseError naming output.dir when OUTDIR cannot
/// be created or written, RunError when a file cannot be removed.
std::vector<std::string> prepare_output_dir(const CaseParams& p, std::size_t keep_fields, long restart_step);

}  // namespace mrmps
