#!/usr/bin/env bash
# fixed_envelope.sh VS_SIM: the fixed-point simulation refuses a configuration outside the
# envelope its code was scaled for (exit 2, naming it) instead of running with overflows and
# exiting 0; inside the envelope it runs without overflows (exit 0).
set -uo pipefail
sim=$1
fail=0
out=$("$sim" --impl fixed --noise off --runs 1 --quiet 2>&1); rc=$?
if [ $rc -ne 2 ] || ! grep -q "outside the fixed-point envelope" <<<"$out"; then
  echo "FAIL: --impl fixed --noise off -> exit $rc"; echo "$out"; fail=1
fi
out=$("$sim" --impl fixed --noise off --meas-sigma 2.5e-6 --runs 1 --quiet 2>&1); rc=$?
if [ $rc -ne 0 ] || ! grep -q " 0 overflows, 0 fx::range violations" <<<"$out"; then
  echo "FAIL: --impl fixed --noise off --meas-sigma 2.5e-6 -> exit $rc"; echo "$out"; fail=1
fi
exit $fail
