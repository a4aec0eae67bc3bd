#!/usr/bin/env bash
# kill_run.sh MPIRUN MRMPS CASE OUTBASE PYTHON CHECK [key=value ...]: runs the solver under
# mpirun (2 ranks) and kills it mid-run.
#  1. SIGTERM to mpirun and its ranks at once, as SLURM signals every process of a job step
#     at its time limit (and a terminal's Ctrl-C, SIGINT, the whole process group): the ranks
#     finish their step, write a checkpoint and status 'interrupted' and print where it is;
#     earlier field files stay valid; the checkpoint restarts (3 more steps, exit 0).
#     Open MPI's mpirun (4.1) answers SIGTERM by SIGCONT, odls_base_sigkill_timeout seconds
#     (default 1), SIGTERM, as long again, SIGKILL, and exits 1 itself: 5 s here, so that the
#     ranks have 10 s on a loaded test machine (docs/output.md, "Stop signals").
#  2. SIGKILL to mpirun and its ranks while they write a field file every step and a
#     checkpoint every 3: every completed file stays valid (check_run_dir.py --killed).
set -u
mpirun=$1 mrmps=$2 case=$3 base=$4 py=$5 check=$6
shift 6
export OMPI_MCA_odls_base_sigkill_timeout=5
run=("$mpirun" -np 2 --oversubscribe --bind-to none "$mrmps" "$case" "$@")
fail() { echo "FAIL: $*"; exit 1; }

# start OUTDIR FILE [key=value ...]: run in the background until OUTDIR/FILE exists.
start() {
  local dir=$1 file=$2
  shift 2
  rm -rf "$dir"
  mkdir -p "$(dirname "$dir")"
  "${run[@]}" output.dir="$dir" "$@" >"$dir.log" 2>&1 &
  pid=$!
  for _ in $(seq 3000); do
    [[ -f "$dir/$file" ]] && return 0
    kill -0 "$pid" 2>/dev/null || { cat "$dir.log"; fail "the run ended before $file appeared"; }
    sleep 0.1
  done
  kill -KILL "$pid"
  fail "no $file after 300 s"
}

# 1. SIGTERM
term=$base/term
start "$term" fields/000002.h5 time.end=1 output.interval=0 output.every_steps=5
kill -TERM "$pid" $(pgrep -P "$pid")
wait "$pid"
echo "mpirun exit status after SIGTERM: $? (mpirun reports 1 for a job it was told to end)"
cat "$term.log"
grep -q "SIGTERM received: stopped after step" "$term.log" || fail "no stop message in the log"
"$py" "$check" "$term" --status interrupted --checkpoint --min-fields 3 || fail "invalid outputs after SIGTERM"
ckpt=$(cat "$term/checkpoints/latest")
step=$((10#$(basename "$ckpt" .h5)))
"${run[@]}" output.dir="$term" restart="$ckpt" time.end=1 output.interval=0 output.every_steps=5 \
  time.max_steps=$((step + 3)) >"$term.restart.log" 2>&1
status=$?
cat "$term.restart.log"
((status == 0)) || fail "the restart exited with $status"
grep -q "restart: from $ckpt, step $step" "$term.restart.log" || fail "the restart does not report its checkpoint"
grep -q "steps $((step + 3))," "$term.restart.log" || fail "the restart did not end at step $((step + 3))"
"$py" "$check" "$term" --status finished --checkpoint --min-fields 3 || fail "invalid outputs after the restart"

# 2. SIGKILL (mpirun and its ranks, as a node failure or a job killed without notice)
kill9=$base/kill
start "$kill9" fields/000005.h5 time.end=1 output.interval=0 output.every_steps=1 checkpoint.every_steps=3
ranks=$(pgrep -P "$pid")
kill -KILL "$pid" $ranks
wait "$pid" 2>/dev/null
sleep 0.5
"$py" "$check" "$kill9" --status running --killed --checkpoint --min-fields 5 || fail "invalid outputs after SIGKILL"
echo "PASS"
