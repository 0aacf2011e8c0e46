#!/usr/bin/env bash
# in_temp_dir.sh COMMAND ARGS...: runs COMMAND with every argument "@TMP@"
# replaced by a fresh folder (mktemp -d) that is removed afterwards, so that
# ctest -j, repeated runs and two checkouts never share an output folder.
# GRANMOVIE_KEEP_TEMP=1 keeps it.
set -u
tmp=$(mktemp -d "${TMPDIR:-/tmp}/granmovie-ctest-XXXXXX") || exit 2
[ "${GRANMOVIE_KEEP_TEMP:-0}" = 1 ] || trap 'rm -rf "$tmp"' EXIT
args=()
for a in "$@"; do args+=("${a//@TMP@/$tmp}"); done
"${args[@]}"
