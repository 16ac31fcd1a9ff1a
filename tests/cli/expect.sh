#!/usr/bin/env bash
# expect.sh STATUS REGEX (no ";" in it: CMake splits lists there) -- COMMAND...: runs COMMAND, passes when it exits with STATUS and
# its standard error (or output) matches REGEX; a crash (signal) always fails.
set -u
expected_status=$1
pattern=$2
shift 3
output=$("$@" 2>&1)
status=$?
if ((status >= 128)); then
  echo "crashed with signal $((status - 128)): $*"; echo "$output"; exit 1
fi
if ((status != expected_status)); then
  echo "exit status $status, expected $expected_status: $*"; echo "$output"; exit 1
fi
if ! grep -Eq -- "$pattern" <<<"$output"; then
  echo "output does not match /$pattern/: $*"; echo "$output"; exit 1
fi
echo "ok: exit $status, matched /$pattern/"
