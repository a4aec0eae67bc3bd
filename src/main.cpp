/// @file main.cpp
/// mrmps: multi-resolution improved MPS on MPI + PETSc.
///
/// Usage: mrmps CASE.yaml [key=value ...] [PETSc options]
/// Sample runs:
///   mpirun -np 2 build/mrmps cases/dambreak_2d.yaml
///   mpirun -np 4 build/mrmps cases/hydrostatic_2d.yaml time.end=0.2 output.dir=runs/h -pressure_pc_type gamg
#include <petscsys.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "mrmps/case_config.hpp"
#include "mrmps/solver.hpp"

namespace {

const char* kUsage =
    "usage: mrmps CASE.yaml [key=value ...] [PETSc options]\n"
    "  key=value   override any case key, e.g. time.end=0.1 output.dir=runs/x\n"
    "  -option v   PETSc options (win over the case file's petsc: block), e.g.\n"
    "              -pressure_ksp_rtol 1e-10 -pressure_pc_type gamg -log_view\n";

/// Prepare the output directory on rank 0: create it, write the case and the resolved
/// parameters. Returns an error message, empty on success.
std::string prepare_output(const mrmps::CaseParams& p) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(fs::path(p.out_dir) / "fields", ec);
  if (ec) return "key 'output.dir': cannot create output directory '" + p.out_dir + "': " + ec.message();
  for (const auto& [name, text] : {std::pair<std::string, std::string>{"case.yaml", p.case_text},
                                   {"resolved.yaml", p.resolved_yaml}}) {
    const std::string path = p.out_dir + "/" + name;
    std::ofstream f(path);
    f << text;
    if (!f) return "key 'output.dir': output directory '" + p.out_dir + "' is not writable (" + path + ")";
  }
  for (const auto& e : fs::directory_iterator(fs::path(p.out_dir) / "fields", ec))
    if (e.path().extension() == ".h5" || e.path().extension() == ".tmp") fs::remove(e.path(), ec);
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
  int rank = 0;
  MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
  int status = 0;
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
    std::string err = rank == 0 ? prepare_output(p) : "";
    mrmps::collective_error(PETSC_COMM_WORLD, err);
    if (rank == 0) std::cout << "output directory: " << p.out_dir << std::endl;
    mrmps::Simulation sim(PETSC_COMM_WORLD, p, std::cout);
    const auto unused = sim.pressure_solver().check_options();
    if (!unused.empty()) {
      std::string msg = "unknown PETSc option(s), not used by any solver:";
      for (const auto& u : unused) msg += " " + u;
      throw mrmps::CaseError(msg + " (PETSc options of the pressure solver take the prefix -pressure_)");
    }
    status = sim.run();
  } catch (const mrmps::CaseError& e) {
    if (rank == 0) std::cerr << "mrmps: error: " << e.what() << "\n";
    status = 2;
  } catch (const mrmps::RunError& e) {
    if (rank == 0) std::cerr << "mrmps: error: " << e.what() << "\n";
    status = 3;
  }
  PetscFinalize();
  return status;
}
