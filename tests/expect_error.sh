#!/usr/bin/env bash
# expect_error.sh REGEX CMD...: pass when CMD exits non-zero, prints a line matching REGEX,
# and ran no time step (no "step" progress line, no field output). With EXPECT_STATUS set,
# the exit status must be that value.
regex=$1; shift
out=$("$@" 2>&1); status=$?
echo "$out"
if [ $status -eq 0 ]; then echo "FAIL: exit status 0, expected non-zero"; exit 1; fi
if [ -n "${EXPECT_STATUS:-}" ] && [ $status -ne "$EXPECT_STATUS" ]; then
  echo "FAIL: exit status $status, expected $EXPECT_STATUS"; exit 1
fi
if ! grep -Eq -- "$regex" <<<"$out"; then echo "FAIL: no line matches: $regex"; exit 1; fi
if grep -Eq -- "^step +[0-9]+ " <<<"$out"; then echo "FAIL: the run started before the error"; exit 1; fi
echo "PASS: exit $status, message matches"
