#!/usr/bin/env bash
# restart_chain_test.sh MRMPS SOURCE_DIR OUT END: slurm/restart_chain.sbatch locally (CHAIN_LOCAL=1):
# the first link gets SIGTERM after 2 s (CHAIN_TERM_AFTER, a stand-in for the time limit), the
# chain restarts from OUT/checkpoints/latest and runs to END; tests/check_slurm_runs.py chain
# checks it. Exit 77 (ctest: skipped) while mrmps does not accept restart= (branch 'restart').
set -uo pipefail
mrmps="$1" src="$2" out="$3" end="$4"
probe="$("$mrmps" "$src/cases/dambreak_2d.yaml" restart="$out.none.h5" output.dir="$out.probe" 2>&1)"
rm -rf "$out.probe"
if grep -q "key 'restart': unknown key" <<< "$probe"; then
  echo "SKIP: mrmps does not accept restart= yet"
  exit 77
fi
rm -rf "$out" "$out.log"
mkdir -p "$(dirname "$out")"
CASE="$src/cases/dambreak_2d.yaml" OUTDIR="$out" NP=2 WALL_INTERVAL=0 MAX_LINKS=5 CHAIN_LOCAL=1 CHAIN_TERM_AFTER=2 \
  OVERRIDES="particles.spacing=0.008 time.end=$end output.interval=0.01 output.progress_seconds=1e9" \
  bash "$src/slurm/restart_chain.sbatch" 2>&1 | tee "$out.log"
rc=${PIPESTATUS[0]}
((rc == 0)) || { echo "FAIL: the chain exited with $rc"; exit 1; }
exec /usr/bin/python3 "$src/tests/check_slurm_runs.py" chain "$out" "$out.log" --end "$end"
