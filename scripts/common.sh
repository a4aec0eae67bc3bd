#!/usr/bin/env bash
# Shared helpers for mrmps scripts. Source this file:  source "$(dirname "$0")/common.sh"
set -euo pipefail

mrmps_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export mrmps_root

MRMPS_DEBIAN_PACKAGES=(
  build-essential cmake ninja-build pkg-config
  petsc-dev libopenmpi-dev openmpi-bin libmetis-dev libhdf5-openmpi-dev
  libeigen3-dev libyaml-cpp-dev libgtest-dev
  python3-h5py python3-matplotlib python3-numpy
)

# Install any missing Debian packages (quick no-op when everything is present).
ensure_deps() {
  local missing=() p status
  for p in "${MRMPS_DEBIAN_PACKAGES[@]}"; do
    status="$(dpkg-query -W -f='${db:Status-Status}' "$p" 2>/dev/null || true)"
    [[ "$status" == "installed" ]] || missing+=("$p")
  done
  ((${#missing[@]} == 0)) && return 0
  echo "ensure_deps: installing missing Debian packages: ${missing[*]}"
  local sudo=()
  if [[ "$(id -u)" -ne 0 ]]; then sudo=(sudo); fi
  "${sudo[@]}" apt-get update
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive \
    apt-get install -y --no-install-recommends "${missing[@]}"
}

# Configure (if needed) and build the solver; the binary is $mrmps_root/build/mrmps.
ensure_build() {
  local root="$mrmps_root" build="$mrmps_root/build"
  if [[ ! -f "$build/build.ninja" ]] || ! grep -q '^CMAKE_GENERATOR:INTERNAL=Ninja' "$build/CMakeCache.txt" 2>/dev/null; then
    cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release
  fi
  cmake --build "$build" -j"$(nproc)"
}

# MPI environment suitable for containers / root / oversubscription.
mpi_env() {
  if [[ "$(id -u)" -eq 0 ]]; then
    export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  fi
  export OMPI_MCA_rmaps_base_oversubscribe=1
  export OMPI_MCA_btl_vader_single_copy_mechanism=none
}

# mrmps_mpirun NP cmd [args...]
mrmps_mpirun() {
  local np="$1"; shift
  mpirun -np "$np" --oversubscribe --bind-to none "$@"
}

# mrmps_validation_run NP CASE OUTDIR [key=value ...]: one validation run of CASE into OUTDIR,
# solver log in OUTDIR.log (the summary there gives steps, wall and CPU time), rank count in
# OUTDIR/ranks. Exits with the solver's code when it fails.
mrmps_validation_run() {
  local np="$1" case_file="$2" outdir="$3"; shift 3
  mkdir -p "$(dirname "$outdir")"
  echo "running $(basename "$(dirname "$case_file")")/$(basename "$case_file") on $np rank(s) -> $outdir (log: $outdir.log)"
  local rc=0
  (cd "$mrmps_root" && mrmps_mpirun "$np" "$mrmps_root/build/mrmps" "$case_file" output.dir="$outdir" "$@") \
    > "$outdir.log" 2>&1 || rc=$?
  if ((rc != 0)); then echo "run failed (exit $rc): see $outdir.log" >&2; tail -5 "$outdir.log" >&2; exit "$rc"; fi
  echo "$np" > "$outdir/ranks"
  grep -E "^steps|^CPU time" "$outdir.log" || true
}

# mrmps_validate_case ANALYSIS.py DEFAULT_CASE RUN_PREFIX [CASE.yaml] [--np N] [--out DIR]
#                     [--validation DIR] [--analyse-only] [key=value ...]
# The body of scripts/validate_dambreak_3d and validate_water_entry: run one case (default
# DEFAULT_CASE, 2 ranks, OUTDIR runs/RUN_PREFIX_<case stem>), then scripts/ANALYSIS.py OUTDIR.
mrmps_validate_case() {
  local analysis="$1" case_file="$2" prefix="$3"; shift 3
  local np=2 out="" analyse_only=0 extra=() vdir=()
  while (($# > 0)); do
    case "$1" in
      --np) np="$2"; shift 2 ;;
      --out) out="$2"; shift 2 ;;
      --validation) vdir=(--validation "$2"); shift 2 ;;
      --analyse-only) analyse_only=1; shift ;;
      *.yaml) case_file="$(realpath "$1")"; shift ;;
      *) extra+=("$1"); shift ;;
    esac
  done
  out="${out:-$mrmps_root/runs/${prefix}_$(basename "$case_file" .yaml)}"
  if ((analyse_only == 0)); then
    ensure_deps
    ensure_build
    mpi_env
    mrmps_validation_run "$np" "$case_file" "$out" "${extra[@]}"
  fi
  /usr/bin/python3 "$mrmps_root/scripts/$analysis" "$out" "${vdir[@]}"
}
