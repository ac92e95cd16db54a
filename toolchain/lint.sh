#!/usr/bin/env bash
# Lint, as the test command runs it: clang-format (.clang-format) on every tracked C++ file,
# then clang-tidy (.clang-tidy) on the core's sources and on a host file that instantiates
# the tick, reporting the core's headers too (HeaderFilterRegex). Any finding fails.
# Usage: toolchain/lint.sh BUILD_DIR    (a configured and built host build: its
#        compile_commands.json and generated headers)
set -euo pipefail
[ $# -eq 1 ] || { echo "usage: $0 BUILD_DIR" >&2; exit 2; }
cd "$(dirname "$0")/.."
build=$1
[ -f "$build/compile_commands.json" ] || { echo "lint: $build/compile_commands.json missing (configure it first)" >&2; exit 2; }

echo "lint: clang-format --dry-run --Werror on the tracked C++ files (clang-format -i FILE to fix)"
if git rev-parse --is-inside-work-tree > /dev/null 2>&1; then
  git ls-files -z '*.cpp' '*.hpp' | xargs -0 clang-format --dry-run --Werror
else
  find . -path ./build -prune -o -path '*/node_modules' -prune -o \( -name '*.cpp' -o -name '*.hpp' \) -print0 |
    xargs -0 clang-format --dry-run --Werror
fi

sources=(firmware/core/src/*.cpp tests/support/in_process_board.cpp)
# Each needs its own compile command (a file compiled in a unity batch has none).
for f in "${sources[@]}"; do
  grep -q "\"file\": \"$PWD/$f\"" "$build/compile_commands.json" ||
    { echo "lint: $f has no compile command of its own in $build/compile_commands.json" >&2; exit 2; }
done
echo "lint: clang-tidy on ${#sources[@]} files (the core's sources and headers)"
log=$(mktemp)
trap 'rm -f "$log"' EXIT
status=0
printf '%s\0' "${sources[@]}" |
  xargs -0 -P "$(nproc)" -n 4 clang-tidy -p "$build" --quiet --warnings-as-errors='*' > "$log" 2>&1 || status=$?
grep -v '^[0-9]* warnings\? generated\.$' "$log" || true
[ "$status" -eq 0 ] && echo "lint: no findings"
exit "$status"
