#!/usr/bin/env bash
# Runs clang-tidy (the checks of .clang-tidy) on the C++ sources changed since BASE.
#
# Usage: scripts/clang-tidy-changed.sh [BASE]
#   BASE  a commit; default: the merge-base with origin/main if that exists, else HEAD~1.
# Files: the .cc files that differ between BASE and the work tree (added or modified, not
# deleted) and that the build compiles (build/compile_commands.json; BUILD_DIR overrides
# the folder). JOBS (default 2) files are checked at a time.
# Exit status: 0 when no file has a finding, 1 when one has, 2 on a usage error.
set -euo pipefail
cd "$(git rev-parse --show-toplevel)"
build_dir=${BUILD_DIR:-build}
jobs=${JOBS:-2}
tidy=${CLANG_TIDY:-$(command -v clang-tidy || true)}

if [[ -z "$tidy" ]]; then
  echo "clang-tidy-changed: clang-tidy not found (Debian package clang-tidy)" >&2
  exit 2
fi
if [[ ! -f "$build_dir/compile_commands.json" ]]; then
  echo "clang-tidy-changed: $build_dir/compile_commands.json missing: configure first (cmake --preset release)" >&2
  exit 2
fi
if [[ $# -ge 1 ]]; then
  base=$1
elif git rev-parse --verify -q origin/main >/dev/null; then
  base=$(git merge-base HEAD origin/main)
elif git rev-parse --verify -q 'HEAD~1^{commit}' >/dev/null; then
  base=HEAD~1
else
  echo "clang-tidy-changed: no origin/main and no parent commit to compare with; nothing to check"
  exit 0
fi
git rev-parse --verify -q "$base^{commit}" >/dev/null ||
  { echo "clang-tidy-changed: $base is not a commit" >&2; exit 2; }

# Changed .cc files the build compiles; the others (a program the build leaves out for a
# missing optional dependency) are named and skipped.
mapfile -t changed < <(git diff --name-only --diff-filter=d "$base" -- '*.cc')
mapfile -t files < <(python3 - "$build_dir/compile_commands.json" "${changed[@]}" <<'PY'
import json, os, sys
compiled = {os.path.realpath(e["file"]) for e in json.load(open(sys.argv[1]))}
for f in sys.argv[2:]:
    if os.path.realpath(f) in compiled:
        print(f)
    else:
        print(f"clang-tidy-changed: {f}: not in the compilation database, skipped", file=sys.stderr)
PY
)
if [[ ${#files[@]} -eq 0 ]]; then
  echo "clang-tidy-changed: no compiled .cc file changed since $base"
  exit 0
fi
echo "clang-tidy-changed: ${#files[@]} file(s) changed since $(git rev-parse --short "$base")"
# Each file's findings are printed together; xargs exits non-zero if any run failed.
if printf '%s\0' "${files[@]}" |
    xargs -0 -n 1 -P "$jobs" sh -c 'out=$("$0" -p "$1" --quiet "$2" 2>&1) && exit 0; printf "%s\n" "$out"; exit 1' \
      "$tidy" "$build_dir"; then
  echo "clang-tidy-changed: no findings"
else
  echo "clang-tidy-changed: findings above" >&2
  exit 1
fi
