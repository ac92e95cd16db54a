#!/bin/sh
# Usage: rejects_absurd.sh <tandem-codegen> <task file> <scratch folder>
# Passes if the generator rejects the task, its message names the demonstration's file, line
# and column, and it wrote nothing into the (empty) output folder.
set -u
codegen=$1 task=$2 out=$3
rm -rf "$out" && mkdir -p "$out/generated" || exit 1
if "$codegen" --task "$task" --name absurd --out "$out/generated" 2> "$out/stderr.txt"; then
  echo "tandem-codegen accepted the task" >&2
  exit 1
fi
cat "$out/stderr.txt"
grep -q "absurd_demonstration.csv:4: column 'x': outside the workspace: |coordinate| 1e+308 m" "$out/stderr.txt" ||
  { echo "the message does not name the file, line and column" >&2; exit 1; }
if [ -n "$(ls -A "$out/generated")" ]; then
  echo "files were written:" >&2
  ls -A "$out/generated" >&2
  exit 1
fi
