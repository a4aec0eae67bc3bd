#!/usr/bin/env bash
#SBATCH --job-name=mrmps-chain
#SBATCH --ntasks=2
#SBATCH --time=04:00:00
#SBATCH --signal=B:TERM@120
#SBATCH --output=mrmps-chain-%j.out
# A long run as a chain of jobs (slurm/README.md): 120 s before the time limit SLURM sends
# SIGTERM to this script (--signal=B:TERM@120), which passes it to mrmps; mrmps writes a
# checkpoint, OUTDIR/status = interrupted, exit 0 (under mpirun the script sends SIGUSR1, which
# mpirun passes on at once); the script then submits itself again with
# restart=$(cat OUTDIR/checkpoints/latest). The chain ends when OUTDIR/status is finished (or
# failed, or after MAX_LINKS jobs). Checkpoints every WALL_INTERVAL wall seconds as well
# (checkpoint.wall_interval), so a node failure loses at most that much.
#   CASE=cases/dambreak_2d.yaml OUTDIR=results/chain sbatch slurm/restart_chain.sbatch
#   bash slurm/restart_chain.sbatch            locally; without sbatch it prints the next submission,
#   CHAIN_LOCAL=1 bash slurm/restart_chain.sbatch      or runs the next link itself
# Environment: CASE (cases/dambreak_2d.yaml), OUTDIR (results/chain/NAME), OVERRIDES ("key=value
# ..." and PETSc options), NP (SLURM_NTASKS, else 2), WALL_INTERVAL (600 s; 0 = off), MAX_LINKS
# (20), RESTART (checkpoint to start from; set by the chain for links after the first),
# CHAIN_LINK (0, 1, ...: set by the chain), CHAIN_TERM_AFTER (seconds: SIGTERM after that long
# in the first link; a local stand-in for the time limit, used by the test),
# CHAIN_SBATCH_FLAGS (more sbatch options for the next links, e.g. "--time=02:00:00
# --partition=p"; --ntasks=NP is passed), CHAIN_LOCAL (1: run the next link in this process instead of submitting it), MRMPS_BIN
# (MRMPS_BUILD/mrmps; MRMPS_BUILD defaults to build).
# Exit code: 0 finished or resubmitted, 3 the solver failed, 4 an interrupted run left no
# checkpoint, 5 MAX_LINKS reached.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
for root in "${MRMPS_ROOT:-}" "$here/.." "${SLURM_SUBMIT_DIR:-$PWD}" "${SLURM_SUBMIT_DIR:-$PWD}/.."; do
  [[ -n "$root" && -f "$root/scripts/common.sh" ]] && break
done
[[ -f "$root/scripts/common.sh" ]] || { echo "restart_chain: cannot find the mrmps repository (set MRMPS_ROOT)" >&2; exit 2; }
root="$(cd "$root" && pwd)"
source "$root/scripts/common.sh"
cd "$root"
mpi_env

case_file="${CASE:-cases/dambreak_2d.yaml}"
name="$(basename "${case_file%.*}")"
outdir="$(realpath -m "${OUTDIR:-results/chain/$name}")"
np="${NP:-${SLURM_NTASKS:-2}}"
link="${CHAIN_LINK:-0}"
max_links="${MAX_LINKS:-20}"
read -r -a overrides <<< "${OVERRIDES:-}"
args=("$case_file" output.dir="$outdir" checkpoint.wall_interval="${WALL_INTERVAL:-600}" "${overrides[@]}")
[[ -n "${RESTART:-}" ]] && args+=(restart="$RESTART")
solver_bin="${MRMPS_BIN:-$mrmps_build/mrmps}"
[[ -x "$solver_bin" ]] || { echo "restart_chain: $solver_bin not built (cmake --build build)" >&2; exit 2; }

echo "restart_chain: link $link (job ${SLURM_JOB_ID:-local}) on $(hostname), load $(mrmps_load):"
echo "  mpirun -np $np $solver_bin ${args[*]}"
# The solver runs in the background so that this shell can take SLURM's SIGTERM and pass it on.
# (The launcher itself, not a subshell, is the background job: the signal must reach it.)
mrmps_launch_prefix "$np"
"${MRMPS_LAUNCH[@]}" "$solver_bin" "${args[@]}" &
solver=$!
# srun passes SIGTERM on to its tasks at once; Open MPI's mpirun (4.1) would give its ranks
# only odls_base_sigkill_timeout (1 s) before SIGKILL, but passes SIGUSR1 on at once, which
# mrmps treats like SIGTERM (docs/output.md, "Stop signals").
stop_signal=TERM
[[ "${MRMPS_LAUNCH[0]}" == mpirun ]] && stop_signal=USR1
forward_term() {
  echo "restart_chain: SIGTERM: passing SIG$stop_signal to the solver (pid $solver)"
  kill -"$stop_signal" "$solver" 2>/dev/null || true
}
trap forward_term TERM INT
timer=""
if [[ -n "${CHAIN_TERM_AFTER:-}" ]]; then
  (sleep "$CHAIN_TERM_AFTER" && kill -TERM "$$" 2>/dev/null) &
  timer=$!
fi
rc=0
while :; do  # wait returns early (>128) when a trapped signal arrives: wait again for the solver
  wait "$solver" && rc=0 || rc=$?
  kill -0 "$solver" 2>/dev/null || break
done
trap - TERM INT
[[ -n "$timer" ]] && { kill "$timer" 2>/dev/null || true; wait "$timer" 2>/dev/null || true; }

status="$(cat "$outdir/status" 2>/dev/null || echo missing)"
echo "restart_chain: link $link ended: exit code $rc, status $status"
case "$status" in
  finished) echo "restart_chain: the run is complete after $((link + 1)) link(s): $outdir"; exit 0 ;;
  interrupted) ;;
  *) echo "restart_chain: not continuing (status '$status', exit code $rc; see the solver output above)" >&2; exit 3 ;;
esac
latest="$(cat "$outdir/checkpoints/latest" 2>/dev/null || true)"
[[ -n "$latest" && -f "$latest" ]] || { echo "restart_chain: interrupted but no checkpoint in $outdir/checkpoints/latest" >&2; exit 4; }
next=$((link + 1))
if ((next >= max_links)); then echo "restart_chain: MAX_LINKS=$max_links reached; continue with RESTART=$latest" >&2; exit 5; fi

script="$root/slurm/restart_chain.sbatch"
export CASE="$case_file" OUTDIR="$outdir" NP="$np" RESTART="$latest" CHAIN_LINK="$next" MAX_LINKS="$max_links"
unset CHAIN_TERM_AFTER  # the stand-in time limit ends the first link only
if command -v sbatch > /dev/null && [[ "${CHAIN_LOCAL:-0}" != 1 ]]; then
  echo "restart_chain: submitting link $next from $latest"
  cd "${SLURM_SUBMIT_DIR:-$root}"
  read -r -a flags <<< "${CHAIN_SBATCH_FLAGS:-}"
  exec sbatch --export=ALL --ntasks="$np" --job-name="${SLURM_JOB_NAME:-mrmps-chain}" "${flags[@]}" "$script"
elif [[ "${CHAIN_LOCAL:-0}" == 1 ]]; then
  echo "restart_chain: running link $next from $latest here (CHAIN_LOCAL=1)"
  exec bash "$script"
else
  echo "restart_chain: no sbatch here; the next link would be:"
  echo "  CASE=$case_file OUTDIR=$outdir NP=$np RESTART=$latest CHAIN_LINK=$next sbatch --export=ALL --ntasks=$np ${CHAIN_SBATCH_FLAGS:+$CHAIN_SBATCH_FLAGS }$script"
  exit 0
fi
