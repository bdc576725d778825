#!/usr/bin/env bash
# Shared by scripts/sanitize and scripts/fuzz: configures (once) and builds a sanitizer build of airclay
# with clang. Usage: scripts/sanitizer-build.sh address|thread TARGET...; prints nothing but the build's
# own output. "address" is AddressSanitizer + UndefinedBehaviorSanitizer with libFuzzer's coverage, so
# one build serves the fuzz harnesses and the tests (build-asan/); "thread" is ThreadSanitizer
# (build-tsan/). Both -O1 with line tables: fast enough to run the tests, and reports name lines.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
kind="$1"
shift
case "$kind" in
  address) build="${AIRCLAY_ASAN_DIR:-$root/build-asan}" sanitize=address,undefined fuzz=ON ;;
  thread) build="${AIRCLAY_TSAN_DIR:-$root/build-tsan}" sanitize=thread fuzz=OFF ;;
  *) echo "scripts/sanitizer-build.sh: address or thread, not '$kind'" >&2; exit 2 ;;
esac
if [ ! -f "$build/build.ninja" ]; then
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Release \
        -DCMAKE_CXX_FLAGS_RELEASE="-O1 -gline-tables-only -DNDEBUG" \
        -DAIRCLAY_SANITIZE="$sanitize" -DAIRCLAY_FUZZ="$fuzz" >/dev/null
fi
cmake --build "$build" -j "$(nproc)" --target "$@"
