#!/usr/bin/env bash
#SBATCH --job-name=mrmps-sweep
#SBATCH --ntasks=2
#SBATCH --time=01:00:00
#SBATCH --output=mrmps-sweep-%A_%a.out
# Parameter sweep over case keys as a job array: the cartesian product of SWEEP's value lists,
# task i runs combination i in its own directory OUT/task_NNN (slurm/README.md).
#   export CASE=cases/dambreak_2d.yaml SWEEP="particles.spacing=0.004,0.002 ppe.gamma=0.01,0.001"
#   sbatch --array=0-$(( $(bash slurm/sweep.sbatch --count) - 1 )) slurm/sweep.sbatch
#   sbatch --dependency=afterany:JOBID slurm/sweep.sbatch --collect     CSV of all tasks
#   bash slurm/sweep.sbatch             locally, without SLURM_ARRAY_TASK_ID: every task in turn, then --collect
#   SLURM_ARRAY_TASK_ID=3 bash slurm/sweep.sbatch                      locally, one task
# Environment: CASE (cases/dambreak_2d.yaml), SWEEP (required: "key=v1,v2 key2=a,b"; PETSc
# options as case keys, e.g. petsc.pressure_pc_type=hypre,gamg), EXTRA (overrides for every
# task, e.g. "time.max_steps=20"), NP (ranks per task: SLURM_NTASKS, else 1), OUT
# (results/sweep/NAME), NAME (case stem). Each task directory holds its inputs, case.yaml (a
# copy of CASE, the file that runs) and overrides.txt (one key=value per line: the combination
# then EXTRA), sweep.txt (the combination), command.txt, and its outputs: run.log, rc (exit
# code), out/ (the solver's output.dir). --collect writes OUT/sweep.csv (scripts/sweep.py).
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
for root in "${MRMPS_ROOT:-}" "$here/.." "${SLURM_SUBMIT_DIR:-$PWD}" "${SLURM_SUBMIT_DIR:-$PWD}/.."; do
  [[ -n "$root" && -f "$root/scripts/common.sh" ]] && break
done
[[ -f "$root/scripts/common.sh" ]] || { echo "sweep: cannot find the mrmps repository (set MRMPS_ROOT)" >&2; exit 2; }
root="$(cd "$root" && pwd)"
source "$root/scripts/common.sh"
cd "$root"
mpi_env

case_file="${CASE:-cases/dambreak_2d.yaml}"
[[ -f "$case_file" ]] || { echo "sweep: case file not found: $case_file" >&2; exit 2; }
[[ -n "${SWEEP:-}" ]] || { echo "sweep: set SWEEP, e.g. SWEEP=\"particles.spacing=0.004,0.002 ppe.gamma=0.01,0.001\"" >&2; exit 2; }
name="${NAME:-$(basename "${case_file%.*}")}"
out="$(realpath -m "${OUT:-results/sweep/$name}")"
np="${NP:-${SLURM_NTASKS:-1}}"
mapfile -t combos < <(/usr/bin/python3 scripts/sweep.py combos "$SWEEP")
read -r -a extra <<< "${EXTRA:-}"

run_task() {  # index
  local i="$1" dir
  dir="$out/$(printf 'task_%03d' "$i")"
  read -r -a combo <<< "${combos[$i]}"
  rm -rf "$dir"
  mkdir -p "$dir"
  cp "$case_file" "$dir/case.yaml"
  printf '%s\n' "${combo[@]}" > "$dir/sweep.txt"
  printf '%s\n' "${combo[@]}" "${extra[@]}" > "$dir/overrides.txt"
  local cmd=("$mrmps_build/mrmps" "$dir/case.yaml" $(cat "$dir/overrides.txt") output.dir="$dir/out")
  echo "mpirun -np $np ${cmd[*]}" > "$dir/command.txt"
  echo "sweep: task $i/${#combos[@]}: ${combos[$i]} ($np rank(s), load $(mrmps_load)) in $dir"
  local rc=0
  { echo "# command: $(cat "$dir/command.txt")"; echo "# load: $(mrmps_load)"; } > "$dir/run.log"
  mrmps_mpirun "$np" "${cmd[@]}" >> "$dir/run.log" 2>&1 || rc=$?
  echo "$rc" > "$dir/rc"
  ((rc == 0)) || echo "sweep: task $i failed with exit code $rc (log: $dir/run.log)" >&2
  return "$rc"
}

case "${1:-}" in
  --count) echo "${#combos[@]}"; exit 0 ;;
  --list) printf '%s\n' "${combos[@]}"; exit 0 ;;
  --collect) /usr/bin/python3 scripts/sweep.py collect "$out"; exit 0 ;;
  "") ;;
  *) echo "usage: [SLURM_ARRAY_TASK_ID=i] bash slurm/sweep.sbatch [--count|--list|--collect]" >&2; exit 2 ;;
esac
[[ -x "$mrmps_build/mrmps" ]] || { echo "sweep: $mrmps_build/mrmps not built (cmake --build build)" >&2; exit 2; }
if [[ -n "${SLURM_ARRAY_TASK_ID:-}" ]]; then
  ((SLURM_ARRAY_TASK_ID < ${#combos[@]})) || { echo "sweep: task $SLURM_ARRAY_TASK_ID of ${#combos[@]} combinations" >&2; exit 2; }
  run_task "$SLURM_ARRAY_TASK_ID"
else
  status=0
  for ((i = 0; i < ${#combos[@]}; ++i)); do run_task "$i" || status=1; done
  /usr/bin/python3 scripts/sweep.py collect "$out"
  exit "$status"
fi
