#!/usr/bin/env bash
# The rough-segregation claim measured: the sweep of smooth and rough disks in
# the paper's r = 0.90 scene (tools/rough/segregation_sweep.toml, 12 runs) and
# tools/rough/claims.py on it. About a minute of runs on two cores.
#   rough_claims.sh GRANMOVIE SOURCE_DIR OUT_DIR
set -euo pipefail
granmovie=$1 source=$2 out=$3
cd "$source"
"$granmovie" sweep tools/rough/segregation_sweep.toml -o "$out/sweep" --quiet
/usr/bin/python3 tools/rough/claims.py "$out/sweep" "$out/claims.md"
