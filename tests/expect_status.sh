#!/usr/bin/env bash
# expect_status.sh STATUS CMD...: pass when CMD exits with exactly STATUS (e.g. 3, a failed run).
want=$1; shift
"$@"; status=$?
if [ "$status" -ne "$want" ]; then echo "FAIL: exit status $status, expected $want"; exit 1; fi
echo "PASS: exit status $status"
