#!/usr/bin/env bash
# run_clean.sh DIR CMD...: empty DIR (a fresh output directory), then run CMD, its output also in DIR.log.
set -euo pipefail
dir="$1"; shift
rm -rf "$dir" "$dir.log"
mkdir -p "$(dirname "$dir")"
"$@" 2>&1 | tee "$dir.log"
exit "${PIPESTATUS[0]}"
