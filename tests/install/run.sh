#!/usr/bin/env bash
# Installs the build into a temporary prefix and builds and runs a consumer project that
# finds it with find_package(Tandem). Usage: run.sh <build-dir> <source-dir> [link flags]
set -euo pipefail
build=$1
src=$2
link_flags=${3:-}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" > /dev/null
cmake -S "$src/tests/install/consumer" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" \
  -DTASK_FILE="$src/model/tasks/button_press/task.yaml" -DCMAKE_EXE_LINKER_FLAGS="$link_flags" > /dev/null
cmake --build "$work/build" -j 2 > /dev/null
"$work/build/consumer"
