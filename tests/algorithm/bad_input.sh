#!/usr/bin/env bash
# bad_input.sh VS_SIM: unknown flags and values give the usage and exit status 2.
set -uo pipefail
sim=$1
fail=0
for args in "--bogus" "--case 30arcmin" "--noise maybe" "--estimator sparse" "--runs 0" \
            "--runs x" "--seed" "--duration 5" "--intervals 300-100" "--intervals 0-700" \
            "--intervals 0-300,200-400" "--intervals x" "--intervals 5-"; do
  out=$("$sim" $args 2>&1); rc=$?
  if [ $rc -ne 2 ] || ! grep -q "usage: vs-sim" <<<"$out"; then
    echo "FAIL: vs-sim $args -> exit $rc"; echo "$out"; fail=1
  fi
done
# --json: an empty name, a directory, a missing directory: exit 2 before any work, nothing
# created (the scratch folder is this test's own, under the build tree's working folder).
tmp=$(mktemp -d "$PWD/vs-sim-json.XXXXXX")
out=$("$sim" --runs 1 --json '' 2>&1); rc=$?
if [ $rc -ne 2 ] || ! grep -q "needs a file name" <<<"$out"; then echo "FAIL: --json '' -> exit $rc"; echo "$out"; fail=1; fi
for path in "$tmp" "$tmp/no-such-dir/out.json"; do
  out=$("$sim" --runs 1 --quiet --json "$path" 2>&1); rc=$?
  if [ $rc -ne 2 ] || ! grep -q "cannot write there" <<<"$out" || grep -q "VS Monte Carlo" <<<"$out"; then
    echo "FAIL: --json $path -> exit $rc"; echo "$out"; fail=1
  fi
done
if [ -e "$tmp/no-such-dir" ]; then echo "FAIL: --json created a directory"; fail=1; fi
rm -rf "$tmp"
exit $fail
