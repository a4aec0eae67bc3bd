#!/usr/bin/env bash
#SBATCH --job-name=mrmps-strong
#SBATCH --ntasks=4
#SBATCH --time=01:00:00
#SBATCH --output=mrmps-strong-%j.out
# Strong scaling of one case with scripts/scaling (slurm/README.md).
#   sbatch --ntasks=64 slurm/strong_scaling.sbatch            one job: ranks 1,2,4,...,64 in turn
#   RANKS=1,4,16,64 sbatch --ntasks=64 --array=0-3 slurm/strong_scaling.sbatch
#                                                             array: task i runs RANKS[i]
#   for n in 1 4 16; do sbatch --ntasks=$n slurm/strong_scaling.sbatch; done   one job per count
#   bash slurm/strong_scaling.sbatch                          locally (SLURM_NTASKS defaults to nproc)
# Environment (all optional): CASE (cases/dambreak_2d.yaml), RANKS (powers of 2 up to
# SLURM_NTASKS), STEPS (40), REPEAT (2), OVERRIDES ("key=value ..." and PETSc options),
# OUT (results/strong), NAME (case stem). Every job and array task writes its logs into
# OUT/NAME_logs and rewrites OUT/DATE_NAME_N<size>_r<ranks>.csv/.png from all logs there, so
# the last job to finish leaves the complete CSV. Ratios between separate jobs compare runs
# that may have run on different nodes at different times; one job gives ratios within one run.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
for root in "${MRMPS_ROOT:-}" "$here/.." "${SLURM_SUBMIT_DIR:-$PWD}" "${SLURM_SUBMIT_DIR:-$PWD}/.."; do
  [[ -n "$root" && -f "$root/scripts/common.sh" ]] && break
done
[[ -f "$root/scripts/common.sh" ]] || { echo "strong_scaling: cannot find the mrmps repository (set MRMPS_ROOT)" >&2; exit 2; }
root="$(cd "$root" && pwd)"
cd "$root"

ntasks="${SLURM_NTASKS:-$(nproc)}"
case_file="${CASE:-cases/dambreak_2d.yaml}"
name="${NAME:-$(basename "${case_file%.*}")}"
out="${OUT:-results/strong}"
if [[ -z "${RANKS:-}" ]]; then
  RANKS=1
  for ((n = 2; n <= ntasks; n *= 2)); do RANKS="$RANKS,$n"; done
fi
IFS=, read -r -a ranks <<< "$RANKS"
if [[ -n "${SLURM_ARRAY_TASK_ID:-}" ]]; then
  ((SLURM_ARRAY_TASK_ID < ${#ranks[@]})) || { echo "strong_scaling: array task $SLURM_ARRAY_TASK_ID but RANKS=$RANKS" >&2; exit 2; }
  ranks=("${ranks[$SLURM_ARRAY_TASK_ID]}")
fi
for r in "${ranks[@]}"; do
  ((r <= ntasks)) || echo "strong_scaling: warning: $r ranks but $ntasks task(s) allocated (oversubscribed)" >&2
done
read -r -a overrides <<< "${OVERRIDES:-}"
echo "strong_scaling: job ${SLURM_JOB_ID:-local} task ${SLURM_ARRAY_TASK_ID:--}: $case_file at ranks $(IFS=,; echo "${ranks[*]}") on $(hostname)"
exec scripts/scaling "$case_file" --ranks "$(IFS=,; echo "${ranks[*]}")" --steps "${STEPS:-40}" --repeat "${REPEAT:-2}" \
  --out "$out" --name "$name" --collect "$out/${name}_logs" --no-build "${overrides[@]}"
