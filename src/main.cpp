/// @file main.cpp
/// mrmps: multi-resolution improved MPS on MPI + PETSc.
///
/// Usage: mrmps CASE.yaml [key=value ...] [PETSc options]
/// Exit codes: 0 finished or interrupted by a signal (checkpoint written), 2 bad input,
/// 3 the run failed (docs/output.md).
/// Sample runs:
///   mpirun -np 2 build/mrmps cases/dambreak_2d.yaml
///   mpirun -np 2 build/mrmps cases/dambreak_2d.yaml restart=runs/dambreak_2d/checkpoints/latest
///   mpirun -np 4 build/mrmps cases/hydrostatic_2d.yaml time.end=0.2 output.dir=runs/h -pressure_pc_type gamg
#include <petscsys.h>

#include <cstdlib>
#include <iostream>
#include <new>
#include <string>
#include <vector>

#include "mrmps/case/read_case.hpp"
#include "mrmps/io/hdf5_util.hpp"
#include "mrmps/io/output_dir.hpp"
#include "mrmps/parallel/collective.hpp"
#include "mrmps/setup/geometry.hpp"
#include "mrmps/solver/preflight.hpp"
#include "mrmps/solver/simulation.hpp"

namespace {

const char* kUsage =
    "usage: mrmps CASE.yaml [key=value ...] [PETSc options]\n"
    "  key=value   override any case key, e.g. time.end=0.1 output.dir=runs/x\n"
    "  restart=OUTDIR/checkpoints/latest   continue a run from its newest checkpoint (or NNNNNN.h5)\n"
    "  -option v   PETSc options (win over the case file's petsc: block), e.g.\n"
    "              -pressure_ksp_rtol 1e-10 -pressure_pc_type gamg -log_view\n";

/// The command line split into the case file, key=value overrides and PETSc's arguments. A
/// word that is none of them (`time.end 0.05`) is an error: only a PETSc option takes a value
/// in the next word.
struct Arguments {
  std::string case_file;
  std::vector<std::string> overrides;
  std::vector<char*> petsc;
  std::string error;
};

Arguments split_arguments(int argc, char** argv) {
  Arguments a;
  a.petsc.push_back(argv[0]);
  bool value_may_follow = false;  // the previous word was a PETSc option name
  for (int k = 1; k < argc; ++k) {
    const std::string w = argv[k];
    const bool option = w.size() > 1 && w[0] == '-';
    if (k == 1 && !option) {
      a.case_file = w;
    } else if (!option && w.find('=') != std::string::npos) {
      a.overrides.push_back(w);
      value_may_follow = false;
      continue;
    } else if (option || value_may_follow) {
      a.petsc.push_back(argv[k]);
    } else if (a.error.empty()) {
      a.error = "argument '" + w + "' is neither key=value (an override, e.g. time.end=0.05) nor a PETSc option "
                "(-name [value])";
    }
    value_may_follow = option;
  }
  return a;
}

/// The run, from reading the case to the end: every check before the output directory is
/// touched (read_case, PETSc options, preflight, the restart checkpoint), then the run.
int run_case(const Arguments& args, std::string& out_dir) {
  int rank = 0;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  mrmps::CaseParams p = mrmps::read_case(args.case_file, args.overrides);
  // Case-file PETSc options, unless given on the command line.
  for (const auto& [key, value] : p.petsc) {
    const std::string name = "-" + key;
    PetscBool set = PETSC_FALSE;
    PetscCall(PetscOptionsHasName(nullptr, nullptr, name.c_str(), &set));
    if (!set) PetscCall(PetscOptionsSetValue(nullptr, name.c_str(), value.empty() ? nullptr : value.c_str()));
  }
  mrmps::preflight(PETSC_COMM_WORLD, p);
  std::size_t keep_fields = 0;  // field outputs before the checkpoint
  long restart_step = -1;
  if (!p.restart.empty()) {
    const std::string named = p.restart;
    p.restart = mrmps::resolve_restart(named);
    if (rank == 0 && p.restart != named) std::cout << "restart: " << named << " names " << p.restart << std::endl;
    const mrmps::CheckpointInfo c = mrmps::inspect_checkpoint(PETSC_COMM_WORLD, p.restart, p, mrmps::case_cell_grid(p));
    keep_fields = c.fields.size();
    restart_step = c.run.step;
  }
  // Every check has passed: only now the output directory changes.
  std::string error;
  if (rank == 0) {
    try {
      const auto removed = mrmps::prepare_output_dir(p, keep_fields, restart_step);
      std::cout << "output directory: " << p.output.dir << std::endl;
      if (!removed.empty()) {
        std::cout << "output directory: removed the earlier run's";
        for (const auto& r : removed) std::cout << " " << r;
        std::cout << std::endl;
      }
    } catch (const std::exception& e) {
      error = e.what();
    }
  }
  try {
    mrmps::collective_error(PETSC_COMM_WORLD, error);
  } catch (const mrmps::RunError& e) {
    throw mrmps::CaseError(e.what());  // the output directory is bad input: exit 2 like the others
  }
  out_dir = p.output.dir;
  mrmps::Simulation sim(PETSC_COMM_WORLD, p, std::cout);
  if (rank == 0) mrmps::write_status(out_dir, "running");
  const int status = sim.run();
  if (rank == 0) mrmps::write_status(out_dir, status != 0 ? "failed" : sim.interrupted() ? "interrupted" : "finished");
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  // Open MPI 4.1's `lockedfile` component of shared file pointers overflows a fixed buffer on
  // output paths of more than about 200 characters ("buffer overflow detected" at the first
  // field file); HDF5 uses no shared file pointers, so the component is left out unless the
  // user chose the components. Set before MPI starts (PetscInitialize).
  setenv("OMPI_MCA_sharedfp", "^lockedfile", 0);
  Arguments args = split_arguments(argc, argv);
  int pargc = static_cast<int>(args.petsc.size());
  args.petsc.push_back(nullptr);
  char** pargv = args.petsc.data();
  PetscCall(PetscInitialize(&pargc, &pargv, nullptr, "mrmps: multi-resolution improved MPS (Tang, Wan et al. 2016)\n"));
  mrmps::install_stop_handlers();  // after PETSc's: SIGTERM / SIGINT / SIGUSR1 stop after a step
  mrmps::quiet_hdf5_errors();      // mrmps names the file and the reason itself
  int rank = 0;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  const bool help = argc > 1 && (std::string(argv[1]) == "-h" || std::string(argv[1]) == "--help");
  if (args.case_file.empty() || !args.error.empty()) {  // no case, -h / --help first, or a stray word
    if (rank == 0 && !args.error.empty()) std::cerr << "mrmps: error: " << args.error << "\n";
    if (rank == 0) (help ? std::cout : std::cerr) << kUsage;
    PetscFinalize();
    return help ? 0 : 2;
  }
  int status = 0;
  std::string out_dir;  // set once the output directory is prepared (for OUTDIR/status)
  try {
    status = run_case(args, out_dir);
  } catch (const mrmps::CaseError& e) {
    if (rank == 0) std::cerr << "mrmps: error: " << e.what() << "\n";
    status = 2;
  } catch (const mrmps::RunError& e) {
    if (rank == 0) std::cerr << "mrmps: error: " << e.what() << "\n";
    if (rank == 0 && !out_dir.empty()) {
      try {
        mrmps::write_status(out_dir, "failed");
      } catch (const mrmps::RunError&) {
      }
    }
    status = 3;
  } catch (const std::bad_alloc&) {
    // Not collective: the other ranks may wait in a collective call, so the whole job ends.
    std::cerr << "mrmps: error: out of memory on rank " << rank << " (a larger particles.spacing, or more ranks)\n";
    MPI_Abort(PETSC_COMM_WORLD, 3);
  } catch (const std::exception& e) {
    std::cerr << "mrmps: error on rank " << rank << ": " << e.what() << "\n";
    MPI_Abort(PETSC_COMM_WORLD, 3);
  }
  if (!mrmps::close_hdf5()) {  // a file the disk filled during could not be closed (hdf5_util.hpp)
    std::cout << std::flush;
    std::cerr << std::flush;
    MPI_Abort(PETSC_COMM_WORLD, status);
  }
  PetscFinalize();
  return status;
}
