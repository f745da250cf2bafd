#!/usr/bin/env bash
# Installs glissade's controllers package into a temporary prefix, builds the consumer project
# against it with find_package(glissade), and runs its 1 kHz loop: the README's example on a
# floor, then, tick for tick, on trials of the simulator's own tick recorded by RECORDER.
#   run_package_test.sh BUILD_DIR RECORDER [LINKER_FLAGS]
# LINKER_FLAGS: the build's (a sanitizer build's runtime), passed on to the consumer.
set -euo pipefail
build_dir=$1
recorder=$2
source_dir=$(cd "$(dirname "$0")" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build_dir" --prefix "$work/prefix" --component Unspecified > /dev/null
cmake -S "$source_dir" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" \
  -DCMAKE_EXE_LINKER_FLAGS="${3:-}" > /dev/null
cmake --build "$work/build" -j2 > /dev/null
"$work/build/one_khz_loop"
mkdir "$work/trials"
mapfile -t trials < <("$recorder" "$work/trials")
"$work/build/one_khz_loop" "${trials[@]}"
