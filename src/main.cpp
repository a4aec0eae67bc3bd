/// @file main.cpp
/// mrmps: multi-resolution improved MPS on MPI + PETSc.
///
/// Usage: mrmps CASE.yaml [key=value ...] [PETSc options]
/// Exit codes: 0 finished or interrupted by a signal (checkpoint written), 2 bad input,
/// 3 the run failed (docs/output.md).
/// Sample runs:
///   mpirun -np 2 build/mrmps cases/dambreak_2d.yaml
///   mpirun -np 2 build/mrmps cases/dambreak_2d.yaml restart=runs/dambreak_2d/checkpoints/000400.h5
///   mpirun -np 4 build/mrmps cases/hydrostatic_2d.yaml time.end=0.2 output.dir=runs/h -pressure_pc_type gamg
#include <petscsys.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "mrmps/case/read_case.hpp"
#include "mrmps/parallel/collective.hpp"
#include "mrmps/setup/geometry.hpp"
#include "mrmps/solver/simulation.hpp"

namespace {

const char* kUsage =
    "usage: mrmps CASE.yaml [key=value ...] [PETSc options]\n"
    "  key=value   override any case key, e.g. time.end=0.1 output.dir=runs/x\n"
    "  restart=OUTDIR/checkpoints/NNNNNN.h5   continue a run from its checkpoint\n"
    "  -option v   PETSc options (win over the case file's petsc: block), e.g.\n"
    "              -pressure_ksp_rtol 1e-10 -pressure_pc_type gamg -log_view\n";

/// Prepare the output directory on rank 0: create it, write the case and the resolved
/// parameters, remove field files from output number `keep_fields` on (a fresh run: all;
/// a restart: those after its checkpoint) and partial (.tmp) files; a fresh run also removes
/// old checkpoints and status. Returns an error message, empty on success.
std::string prepare_output(const mrmps::CaseParams& p, std::size_t keep_fields) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(fs::path(p.output.dir) / "fields", ec);
  if (ec) return "key 'output.dir': cannot create output directory '" + p.output.dir + "': " + ec.message();
  for (const auto& [name, text] : {std::pair<std::string, std::string>{"case.yaml", p.case_text},
                                   {"resolved.yaml", p.resolved_yaml}}) {
    const std::string path = p.output.dir + "/" + name;
    std::ofstream f(path);
    f << text;
    if (!f) return "key 'output.dir': output directory '" + p.output.dir + "' is not writable (" + path + ")";
  }
  std::size_t kept = 0;
  for (const auto& e : fs::directory_iterator(fs::path(p.output.dir) / "fields", ec)) {
    const std::string stem = e.path().stem().string();
    const bool numbered = !stem.empty() && stem.find_first_not_of("0123456789") == std::string::npos;
    if (e.path().extension() == ".tmp" ||
        (e.path().extension() == ".h5" && !(numbered && std::stoull(stem) < keep_fields)))
      fs::remove(e.path(), ec);
    else if (e.path().extension() == ".h5")
      ++kept;
  }
  if (kept < keep_fields)
    std::cout << "restart: " << keep_fields - kept << " of the " << keep_fields << " field files written before "
              << "the checkpoint are not in " << p.output.dir << "/fields (another output.dir?); fields.xmf lists "
              << "them all\n";
  const fs::path ckpt = fs::path(p.output.dir) / "checkpoints";
  for (const auto& e : fs::directory_iterator(ckpt, ec))
    if (e.path().extension() == ".tmp" || (p.restart.empty() && (e.path().extension() == ".h5" ||
                                                                  e.path().filename() == "latest")))
      fs::remove(e.path(), ec);
  if (p.restart.empty()) fs::remove(fs::path(p.output.dir) / "status", ec);
  return "";
}

}  // namespace

int main(int argc, char** argv) {
  // Our arguments: the case file (first) and key=value overrides; the rest goes to PETSc.
  std::string case_file;
  std::vector<std::string> overrides;
  std::vector<char*> petsc_argv{argv[0]};
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    if (k == 1 && a[0] != '-') case_file = a;
    else if (a[0] != '-' && a.find('=') != std::string::npos) overrides.push_back(a);  // key=value
    else
      petsc_argv.push_back(argv[k]);
  }
  int pargc = static_cast<int>(petsc_argv.size());
  petsc_argv.push_back(nullptr);
  char** pargv = petsc_argv.data();
  PetscCall(PetscInitialize(&pargc, &pargv, nullptr,
                            "mrmps: multi-resolution improved MPS (Tang, Wan et al. 2016)\n"));
  mrmps::install_stop_handlers();  // after PETSc's: SIGTERM / SIGINT / SIGUSR1 stop after a step
  int rank = 0;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  int status = 0;
  std::string out_dir;  // set once the output directory is prepared (for OUTDIR/status)
  if (case_file.empty()) {  // no case, or -h / --help first
    const bool help = argc > 1 && (std::string(argv[1]) == "-h" || std::string(argv[1]) == "--help");
    if (rank == 0) (help ? std::cout : std::cerr) << kUsage;
    PetscFinalize();
    return help ? 0 : 2;
  }
  try {
    const mrmps::CaseParams p = mrmps::read_case(case_file, overrides);
    // Case-file PETSc options, unless given on the command line.
    for (const auto& [key, value] : p.petsc) {
      const std::string name = "-" + key;
      PetscBool set = PETSC_FALSE;
      PetscCall(PetscOptionsHasName(nullptr, nullptr, name.c_str(), &set));
      if (!set) PetscCall(PetscOptionsSetValue(nullptr, name.c_str(), value.empty() ? nullptr : value.c_str()));
    }
    std::size_t keep_fields = 0;  // field outputs before the checkpoint (rank 0)
    if (!p.restart.empty())
      keep_fields = mrmps::inspect_checkpoint(PETSC_COMM_WORLD, p.restart, p, mrmps::case_cell_grid(p)).fields.size();
    try {
      mrmps::collective_error(PETSC_COMM_WORLD, rank == 0 ? prepare_output(p, keep_fields) : "");
    } catch (const mrmps::RunError& e) {
      throw mrmps::CaseError(e.what());  // bad input (output.dir): exit 2 like the others
    }
    out_dir = p.output.dir;
    if (rank == 0) std::cout << "output directory: " << p.output.dir << std::endl;
    mrmps::Simulation sim(PETSC_COMM_WORLD, p, std::cout);  // checks the PETSc options first
    if (rank == 0) mrmps::write_status(out_dir, "running");
    status = sim.run();
    if (rank == 0) mrmps::write_status(out_dir, status != 0 ? "failed" : sim.interrupted() ? "interrupted" : "finished");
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
  }
  PetscFinalize();
  return status;
}
