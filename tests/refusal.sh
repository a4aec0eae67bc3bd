#!/usr/bin/env bash
# refusal.sh OUTDIR REGEX CMD...: CMD, a run into OUTDIR (which holds an earlier run), must be
# refused as bad input (exit 2, a message matching REGEX, no time step: expect_error.sh) and
# leave every file of OUTDIR as it was (names and contents).
dir=$1; regex=$2; shift 2
[ -d "$dir" ] || { echo "FAIL: no earlier run in $dir"; exit 1; }
snapshot() { (cd "$dir" && find . -type f -print0 | sort -z | xargs -0 md5sum); }
before=$(snapshot)
EXPECT_STATUS=2 bash "$(dirname "$0")/expect_error.sh" "$regex" "$@" || exit 1
after=$(snapshot)
if [ "$before" != "$after" ]; then
  echo "FAIL: the refused run changed $dir:"; diff <(echo "$before") <(echo "$after"); exit 1
fi
echo "PASS: $dir unchanged ($(echo "$before" | wc -l) files)"
