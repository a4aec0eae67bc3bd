#!/usr/bin/env bash
# Shared helpers for mrmps scripts. Source this file:  source "$(dirname "$0")/common.sh"
set -euo pipefail

mrmps_root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export mrmps_root
# Build directory (tests point it at their CMake build): the solver is $mrmps_build/mrmps.
mrmps_build="$(realpath -m "${MRMPS_BUILD:-$mrmps_root/build}")"
export mrmps_build

MRMPS_DEBIAN_PACKAGES=(
  build-essential cmake ninja-build pkg-config
  petsc-dev libopenmpi-dev openmpi-bin libmetis-dev libhdf5-openmpi-dev
  libeigen3-dev libyaml-cpp-dev libgtest-dev
  python3-h5py python3-matplotlib python3-numpy python3-yaml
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

# Configure (if needed) and build the solver; the binary is $mrmps_build/mrmps.
ensure_build() {
  local root="$mrmps_root" build="$mrmps_build"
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

# mrmps_launch_prefix NP: sets the array MRMPS_LAUNCH to the command that starts NP ranks.
# Inside a SLURM job (SLURM_JOB_ID set and srun present) that is srun, unless
# MRMPS_LAUNCHER=mpirun; elsewhere mpirun, oversubscribed and unbound (shared machines).
mrmps_launch_prefix() {
  local np="$1" launcher="${MRMPS_LAUNCHER:-}"
  if [[ -z "$launcher" ]]; then
    launcher=mpirun
    [[ -n "${SLURM_JOB_ID:-}" ]] && command -v srun > /dev/null && launcher=srun
  fi
  if [[ "$launcher" == srun ]]; then
    read -r -a MRMPS_LAUNCH <<< "srun --ntasks=$np ${MRMPS_SRUN_FLAGS:-}"
  else
    MRMPS_LAUNCH=(mpirun -np "$np" --oversubscribe --bind-to none)
  fi
}

# mrmps_mpirun NP cmd [args...]
mrmps_mpirun() {
  local np="$1"; shift
  mrmps_launch_prefix "$np"
  "${MRMPS_LAUNCH[@]}" "$@"
}

# Load averages (1, 5, 15 min) as uptime prints them: recorded next to every timing.
mrmps_load() { cut -d' ' -f1-3 /proc/loadavg; }

# mrmps_bench_run NP STEPS OUTDIR LOG CASE [key=value ...] [-petsc_option value ...]
# One timing run: STEPS steps (time.max_steps), no field output between the first and the last
# state, solver output in LOG with '# command:', '# load:', '# host:' and '# output: OUTDIR' lines
# first (mrmps_post.solver_log reads them; the numbers come from OUTDIR/summary.json, found
# through the '# output:' line, or from LOG for a solver that writes none). Returns the
# solver's exit code. Used by scripts/bench, scripts/scaling, slurm/.
mrmps_bench_run() {
  local np="$1" steps="$2" outdir log case_file
  outdir="$(realpath -m "$3")"; log="$(realpath -m "$4")"; case_file="$(realpath -m "$5")"; shift 5
  case "$case_file" in "$mrmps_root"/*) case_file="${case_file#"$mrmps_root"/}" ;; esac  # short in the log
  local bin="$mrmps_build/mrmps"
  case "$bin" in "$mrmps_root"/*) bin="${bin#"$mrmps_root"/}" ;; esac
  # No progress lines (output.progress_seconds): only the summary is read, and on main at
  # a213d89 the progress line's collective count can deadlock when rank clocks disagree.
  local cmd=("$bin" "$case_file" time.max_steps="$steps" output.interval=0 output.every_steps=0
             output.progress_seconds=1e9 output.dir="$outdir" "$@")
  mkdir -p "$(dirname "$log")"
  local env_note=""
  [[ -n "${OMPI_MCA_mpi_yield_when_idle:-}" ]] && env_note="OMPI_MCA_mpi_yield_when_idle=$OMPI_MCA_mpi_yield_when_idle "
  { echo "# command: ${env_note}mpirun -np $np ${cmd[*]}"; echo "# load: $(mrmps_load)"; echo "# host: $(hostname), $(nproc) cores"
    echo "# output: $outdir"; } > "$log"
  local rc=0
  (cd "$mrmps_root" && mrmps_mpirun "$np" "${cmd[@]}") >> "$log" 2>&1 || rc=$?
  return "$rc"
}

# mrmps_validation_run NP CASE OUTDIR [key=value ...]: one validation run of CASE into OUTDIR,
# solver log in OUTDIR.log (steps, wall and CPU time are in OUTDIR/summary.json, or at the end
# of the log), rank count in OUTDIR/ranks. Exits with the solver's code when it fails.
mrmps_validation_run() {
  local np="$1" case_file="$2" outdir="$3"; shift 3
  mkdir -p "$(dirname "$outdir")"
  echo "running $(basename "$(dirname "$case_file")")/$(basename "$case_file") on $np rank(s) -> $outdir (log: $outdir.log)"
  local rc=0
  (cd "$mrmps_root" && mrmps_mpirun "$np" "$mrmps_build/mrmps" "$case_file" output.dir="$outdir" "$@") \
    > "$outdir.log" 2>&1 || rc=$?
  if ((rc != 0)); then echo "run failed (exit $rc): see $outdir.log" >&2; tail -5 "$outdir.log" >&2; exit "$rc"; fi
  echo "$np" > "$outdir/ranks"
  grep -E "^steps|^CPU time" "$outdir.log" || true
}

# mrmps_validate_case ANALYSIS.py DEFAULT_CASE RUN_PREFIX [CASE.yaml] [--np N] [--out DIR]
#                     [--validation|--data DIR] [--figures DIR] [--analyse-only] [key=value ...]
# The body of scripts/validate_dambreak_3d, validate_dambreak_obstacle_3d and
# validate_water_entry: run one case (default DEFAULT_CASE, 2 ranks, OUTDIR
# runs/RUN_PREFIX_<case stem>), then scripts/ANALYSIS.py OUTDIR; with --figures DIR the
# analysis writes DIR/RUN_PREFIX_<case stem>_* (its --out-prefix) instead of OUTDIR/RUN_PREFIX*.
mrmps_validate_case() {
  local analysis="$1" case_file="$2" prefix="$3"; shift 3
  local np=2 out="" analyse_only=0 extra=() vdir=() figures=""
  while (($# > 0)); do
    case "$1" in
      --np) np="$2"; shift 2 ;;
      --out) out="$2"; shift 2 ;;
      --validation|--data) vdir=(--validation "$2"); shift 2 ;;
      --figures) figures="$(realpath -m "$2")"; mkdir -p "$figures"; shift 2 ;;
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
  local fig=()
  [[ -n "$figures" ]] && fig=(--out-prefix "$figures/${prefix}_$(basename "$case_file" .yaml)")
  /usr/bin/python3 "$mrmps_root/scripts/$analysis" "$out" "${vdir[@]}" "${fig[@]}"
}
