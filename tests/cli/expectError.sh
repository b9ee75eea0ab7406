#!/bin/bash
# expectError.sh REGEX COMMAND [ARGS...]
# Passes when COMMAND exits with status 1 and prints exactly one line on stderr matching REGEX
# (the project's rule for bad input: one clear message, non-zero exit).
regex="$1"; shift
err=$("$@" 2>&1 >/dev/null); status=$?
lines=$(printf '%s\n' "$err" | grep -c .)
if [ "$status" -ne 1 ]; then echo "expected exit status 1, got $status; stderr: $err"; exit 1; fi
if [ "$lines" -ne 1 ]; then echo "expected one line on stderr, got $lines: $err"; exit 1; fi
if ! printf '%s' "$err" | grep -Eq -- "$regex"; then echo "stderr '$err' does not match '$regex'"; exit 1; fi
echo "ok: $err"
