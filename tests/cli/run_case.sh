#!/usr/bin/env bash
# run_case.sh EXPECTED_RC REGEX [--file FILE REGEX2] -- COMMAND...
# Runs COMMAND, passes if it exits with EXPECTED_RC (so a crash, abort or hang-kill fails)
# and its output matches the extended regex REGEX (and FILE, if given, matches REGEX2).
set -u
expected_rc=$1; regex=$2; shift 2
file=""; file_regex=""
if [ "${1:-}" = "--file" ]; then file=$2; file_regex=$3; shift 3; fi
[ "${1:-}" = "--" ] && shift
out=$("$@" 2>&1); rc=$?
status=0
if [ "$rc" != "$expected_rc" ]; then
  echo "FAIL: exit code $rc, expected $expected_rc"; status=1
fi
if ! grep -Eq -- "$regex" <<<"$out"; then
  echo "FAIL: output does not match: $regex"; status=1
fi
if [ -n "$file" ] && ! grep -Eq -- "$file_regex" "$file" 2>/dev/null; then
  echo "FAIL: $file does not match: $file_regex"; status=1
fi
if [ $status != 0 ]; then echo "---- output of: $*"; echo "$out" | tail -n 30; fi
exit $status
