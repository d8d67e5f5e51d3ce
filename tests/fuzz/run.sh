#!/bin/sh
# Runs the libFuzzer programs of a `fuzz` build (make fuzz; docs/development.md, "Fuzzing").
#   tests/fuzz/run.sh BUILD_DIR [TARGET...]     (default: every target of BUILD_DIR)
# FUZZ_SECONDS (default 600): how long each target runs. Each target's seeds are linked
# (not copied) into BUILD_DIR/fuzz-corpus/<target>/seeds from the folders its CMake entry
# names (BUILD_DIR/fuzz-targets.txt); what the fuzzer adds goes to .../found, crash inputs
# to .../crash-* (the run goes on after a crash: -fork=1 -ignore_crashes=1), its output to
# .../log. Exits 1 if any target crashed.
set -u
build=$1
shift
src=$(cd "$(dirname "$0")/../.." && pwd)
seconds=${FUZZ_SECONDS:-600}
status=0
tab=$(printf '\t')
while IFS="$tab" read -r name ext dirs; do
  if [ $# -gt 0 ]; then
    case " $* " in *" $name "*) ;; *) continue ;; esac
  fi
  out=$build/fuzz-corpus/$name
  rm -rf "$out/seeds" "$out"/crash-*
  mkdir -p "$out/seeds" "$out/found"
  for dir in $dirs; do
    for e in $(echo "$ext" | tr ',' ' '); do
      find "$dir" -type f -name "*$e" | while read -r f; do
        ln -sf "$f" "$out/seeds/$(echo "${f#"$src"/}" | tr '/' '_')"
      done
    done
  done
  stored=
  [ -d "$src/tests/fuzz/$name" ] && stored=$src/tests/fuzz/$name
  echo "fuzz-$name: $seconds s, $(ls "$out/seeds" | wc -l) seed files${stored:+ + $stored}"
  # Leak reports are off: the readers' static tables live until exit by design.
  "$build/bin/fuzz-$name" -fork=1 -ignore_crashes=1 -max_total_time="$seconds" -timeout=10 \
    -rss_limit_mb=2048 -detect_leaks=0 -artifact_prefix="$out/" \
    "$out/found" "$out/seeds" $stored >"$out/log" 2>&1
  grep -E '^#[0-9]+: cov' "$out/log" | tail -1
  crashes=$(find "$out" -maxdepth 1 -name 'crash-*' | wc -l)
  if [ "$crashes" -gt 0 ]; then
    echo "fuzz-$name: $crashes crash input(s): $out/crash-*, log $out/log"
    status=1
  fi
done <"$build/fuzz-targets.txt"
exit $status
