#!/bin/sh
# exitcode.sh CMD...: run CMD, then print its exit status as "exit: N" (lit goldens check it).
"$@"
echo "exit: $?"
