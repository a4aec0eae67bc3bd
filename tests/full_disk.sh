#!/usr/bin/env bash
# full_disk.sh MRMPS CASE_DIR: a run whose output fills a small file system (a 3 MB tmpfs) must
# stop with exit 3 and a message naming the step, the file and "No space left on device", and
# leave every file it wrote before valid: the field files and checkpoints open and read whole,
# fields.xmf is well-formed XML listing them, status says failed. Needs root (mount); exit 77
# (skipped) otherwise.
set -u
mrmps=$1; cases=$2
here=$(dirname "$0")
mnt=$(mktemp -d /tmp/mrmps_full_disk.XXXXXX)
if [ "$(id -u)" -ne 0 ] || ! mount -t tmpfs -o size=3m tmpfs "$mnt" 2>/dev/null; then
  echo "SKIP: mounting a tmpfs needs root"; rmdir "$mnt"; exit 77
fi
trap 'umount "$mnt"; rmdir "$mnt"' EXIT
out=$(mpirun -np 2 --oversubscribe --bind-to none "$mrmps" "$cases/hydrostatic_2d.yaml" time.max_steps=40 \
      output.interval=0 output.every_steps=2 checkpoint.every_steps=4 "probes=[{name: a, position: [0.2, 0.1]}]" \
      output.dir="$mnt/run" 2>&1); status=$?
echo "$out" | grep -v '^mca_fbtl'
fail() { echo "FAIL: $*"; exit 1; }
[ $status -eq 3 ] || fail "exit status $status, expected 3"
grep -Eq "mrmps: error: step [0-9]+: cannot write $mnt/run/[^ ]+: No space left on device" <<<"$out" ||
  fail "no message naming the step, the file and the system's reason"
/usr/bin/python3 "$here/check_run_dir.py" "$mnt/run" --status failed --min-fields 2 || fail "invalid files left"
/usr/bin/python3 -c "import xml.dom.minidom, sys; xml.dom.minidom.parse(sys.argv[1])" "$mnt/run/fields.xmf" ||
  fail "fields.xmf is not well-formed"
echo "PASS: exit 3 on the full disk, every file written before is valid"
