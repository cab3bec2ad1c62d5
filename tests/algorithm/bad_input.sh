#!/usr/bin/env bash
# bad_input.sh VS_SIM: unknown flags and values give the usage and exit status 2.
set -uo pipefail
sim=$1
fail=0
for args in "--bogus" "--case 30arcmin" "--noise maybe" "--estimator sparse" "--runs 0" \
            "--runs x" "--seed" "--duration 5"; do
  out=$("$sim" $args 2>&1); rc=$?
  if [ $rc -ne 2 ] || ! grep -q "usage: vs-sim" <<<"$out"; then
    echo "FAIL: vs-sim $args -> exit $rc"; echo "$out"; fail=1
  fi
done
exit $fail
