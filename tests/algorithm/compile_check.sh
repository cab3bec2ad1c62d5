#!/usr/bin/env bash
# compile_check.sh CXX SRCDIR: every VS algorithm source compiles with -Werror under CXX.
set -euo pipefail
cxx=$1 src=$2
status=0
for f in "$src"/algorithm/vs/*.cpp; do
  if ! "$cxx" -std=c++17 -fsyntax-only -Wall -Wextra -Wshadow -Wconversion -pedantic -Werror \
      -I"$src/annotations" "$f"; then
    echo "FAIL: $cxx $f"
    status=1
  fi
done
exit $status
