#!/usr/bin/env bash
# README's first command: installs what is missing, builds caliber and runs the main job on
# the built-in example design, then says where the report is. Extra arguments go to the
# command (e.g. scripts/example.sh my-rocket.yaml).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup-debian.sh
echo "example.sh: configuring and building caliber in build/ (the first build takes a few minutes)" >&2
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null
# Only the progress lines of the build ("[ 42%] Building CXX object ...") and any error.
progress() {
  while IFS= read -r line; do
    case "$line" in
      \[*%\]*) printf '%s\n' "${line:0:100}" >&2 ;;
      *rror*) printf '%s\n' "$line" >&2 ;;
    esac
  done
}
if ! cmake --build build --target caliber -j "$(nproc)" 2>&1 | progress; then
  echo "example.sh: the build failed (see the lines above; rerun: cmake --build build)" >&2
  exit 1
fi
out=caliber-out/design
build/caliber design --out "$out" "$@"
echo "example.sh: the report is $(pwd)/$out/report.html (open it in a browser; report.md beside it)" >&2
