#!/usr/bin/env bash
# Static checks: clang-tidy (checks in .clang-tidy) over src/ and cli/ using
# the compile database of a build tree, and optionally a clang-format check.
# Exits non-zero when anything is reported. Not run by .ci/run (see there).
#
# usage: bash scripts/lint.sh [--format] [FILE...]
#   FILE...   sources to check (default: src/*.cpp cli/*.cpp)
#   --format  also check that the sources and headers are clang-format clean
# environment:
#   TERRAMOB_BUILD_DIR  build tree with compile_commands.json (default: build;
#                       configured here if it has none)
#   TERRAMOB_JOBS       parallel clang-tidy processes (default: nproc)
set -euo pipefail

repo_dir=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$repo_dir"

build_dir=${TERRAMOB_BUILD_DIR:-build}
jobs=${TERRAMOB_JOBS:-$(nproc)}
check_format=0
files=()
for arg in "$@"; do
  case "$arg" in
    --format) check_format=1 ;;
    -h | --help) sed -n '2,13p' "$0" | sed 's/^# \{0,1\}//'; exit 0 ;;
    *) files+=("$arg") ;;
  esac
done
if [[ ${#files[@]} -eq 0 ]]; then
  files=(src/*.cpp cli/*.cpp)
fi

status=0
if [[ $check_format -eq 1 ]]; then
  echo "lint: clang-format check"
  mapfile -t format_files < <(git ls-files '*.hpp' '*.cpp')
  clang-format --dry-run --Werror "${format_files[@]}" || status=1
fi

if [[ ! -f "$build_dir/compile_commands.json" ]]; then
  cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=Release >/dev/null
fi
echo "lint: clang-tidy on ${#files[@]} files ($build_dir/compile_commands.json)"
log=$(mktemp)
trap 'rm -f "$log"' EXIT
# One clang-tidy process per file, $jobs at a time; output kept per file.
# GCC 12 defaults to C++17, so CMake writes no -std flag into the compile
# database; clang (default C++14) needs it spelled out.
printf '%s\0' "${files[@]}" |
  xargs -0 -n 1 -P "$jobs" sh -c 'out=$(clang-tidy --quiet --extra-arg=-std=c++17 -p "$0" "$1" 2>&1) || true;
    case "$out" in *warning:* | *error:*) printf "%s\n" "$out";; esac' "$build_dir" |
  tee "$log"
if grep -qE '(warning|error):' "$log"; then
  echo "lint: clang-tidy reported the findings above" >&2
  status=1
else
  echo "lint: clang-tidy clean"
fi
exit $status
