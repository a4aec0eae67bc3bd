/// @file preflight.cpp
/// Checks of a run before it touches its output directory.
#include "mrmps/solver/preflight.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "mrmps/case/config.hpp"
#include "mrmps/parallel/collective.hpp"
#include "mrmps/setup/geometry.hpp"
#include "mrmps/solver/ppe.hpp"
#include "mrmps/solver/time_step.hpp"

namespace mrmps {
namespace {

std::string gigabytes(double bytes) {
  char s[32];
  std::snprintf(s, sizeof s, "%.3g GB", bytes / 1e9);
  return s;
}

/// A fixed step larger than the adaptive one at rest runs unstably from the first step.
void check_fixed_step(const CaseParams& p) {
  if (!(p.time.dt > 0)) return;
  const double c_pressure = std::sqrt(reference_pressure(p) / p.fluid.density);
  const double limit = adaptive_dt(p.time, p.finest(), 0.0, c_pressure, p.fluid.viscosity, p.fluid.gravity.norm());
  if (p.time.dt > limit)
    p.fail("time.dt", "the fixed step " + format_number(p.time.dt) + " s is larger than the stable step at rest, " +
                          format_number(limit) + " s (time.pressure_courant, time.viscous_factor, time.dt_max); "
                          "give a smaller one, or 0 for the adaptive step");
}

/// Physical memory of the nodes of `comm`, summed over the nodes (collective).
double run_memory(MPI_Comm comm) {
  MPI_Comm node;
  MPI_Comm_split_type(comm, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node);
  int node_rank = 0;
  MPI_Comm_rank(node, &node_rank);
  MPI_Comm_free(&node);
  const double mine = node_rank == 0 ? double(sysconf(_SC_PHYS_PAGES)) * double(sysconf(_SC_PAGE_SIZE)) : 0.0;
  double total = 0;
  MPI_Allreduce(&mine, &total, 1, MPI_DOUBLE, MPI_SUM, comm);
  return total;
}

/// The key that sets the particle count: particles.spacing, or the finest zone's spacing.
std::string size_key(const CaseParams& p) {
  for (std::size_t k = 0; k < p.resolution.zones.size(); ++k)
    if (p.resolution.zones[k].spacing == p.finest() && p.finest() < p.resolution.spacing)
      return "resolution.zones." + std::to_string(k) + ".spacing";
  return "particles.spacing";
}

void check_memory(const CaseParams& p, double particles, double memory, const char* what) {
  const double need = particles * bytes_per_particle(p.dim);
  if (need <= memory) return;
  char n[32];
  std::snprintf(n, sizeof n, "%.3g", particles);
  p.fail(size_key(p), std::string("the case makes ") + what + " " + n + " particles, which need about " +
                          gigabytes(need) + ", more than the " + gigabytes(memory) +
                          " of memory of the run's nodes; give a larger spacing");
}

/// The generated particles, counted (not stored) on rank 0: every fluid box must hold some.
/// Returns the total count ("" error on the other ranks).
std::string count_particles(const CaseParams& p, double memory) {
  const auto& boxes = p.geometry.fluid;
  std::vector<long long> fluid(boxes.size(), 0);
  long long total = 0;
  generate_particles(p, [&](const Vec3& x, int32_t kind, int64_t) {
    ++total;
    if (kind == kFluid)
      for (std::size_t k = 0; k < boxes.size(); ++k)
        if (boxes[k].contains(x)) {
          ++fluid[k];
          break;
        }
    return false;
  });
  try {
    for (std::size_t k = 0; k < boxes.size(); ++k)
      if (fluid[k] == 0)
        p.fail("geometry.fluid." + std::to_string(k),
               "the box holds no fluid particle: no lattice point of its level (tank min + (i + 1/2) L) lies in it "
               "outside the obstacles and bodies");
    check_memory(p, double(total), memory, "");
  } catch (const CaseError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

void preflight(MPI_Comm comm, const CaseParams& p) {
  check_fixed_step(p);
  const double memory = run_memory(comm);
  check_memory(p, particle_count_bound(p), memory, "up to");
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  try {
    collective_error(comm, rank == 0 ? count_particles(p, memory) : "");
  } catch (const RunError& e) {
    throw CaseError(e.what());
  }
  check_pressure_options(comm);
}

}  // namespace mrmps
