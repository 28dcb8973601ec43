#!/usr/bin/env bash
# Builds and runs the deck fuzzer (doc/fuzzing.md).
#   tools/fuzz-deck.sh build            configure build-fuzz with clang, build the fuzzer
#   tools/fuzz-deck.sh smoke            a short run with a fixed seed (CI): fails on any finding
#   tools/fuzz-deck.sh run [ARGS...]    a long run (add e.g. -max_total_time=36000); findings in build-fuzz/findings
# Skips cleanly (exit 0, with a message) when clang++ or its libFuzzer runtime is missing.
set -euo pipefail
cd "$(dirname "$0")/.."
SRC=$(pwd)
BUILD=${FUZZ_BUILD_DIR:-build-fuzz}
CLANGXX=${FUZZ_CXX:-$(command -v clang++ || command -v clang++-14 || true)}
mode=${1:-smoke}
shift || true

if [ -z "$CLANGXX" ]; then
  echo "fuzz-deck: clang++ not found; the deck fuzzer is skipped (install clang and libclang-rt-14-dev)"
  exit 0
fi

build() {
  mkdir -p "$BUILD"
  cmake -S . -B "$BUILD" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER="$CLANGXX" -DIMRA_FUZZ=ON \
        -DIMRA_WITH_FIGURES=OFF > "$BUILD/configure.log" 2>&1 || { cat "$BUILD/configure.log"; exit 1; }
  if ! grep -q "deck_fuzzer" "$BUILD/src/fuzz/Makefile" 2>/dev/null; then
    grep "IMRA_FUZZ" "$BUILD/configure.log" || true
    echo "fuzz-deck: the deck fuzzer is skipped (see the message above)"
    return 1
  fi
  cmake --build "$BUILD" -j "${JOBS:-2}" --target deck_fuzzer deck_fuzz_dictionary
}

# Seed corpus: every deck in the project; dictionary: the card registry's words.
seeds() {
  rm -rf "$BUILD/seeds" && mkdir -p "$BUILD/seeds" "$BUILD/corpus" "$BUILD/findings"
  find decks validation -name '*.deck' | while read -r f; do cp "$f" "$BUILD/seeds/$(echo "$f" | tr / _)"; done
  "$BUILD/bin/deck_fuzz_dictionary" > "$BUILD/deck.dict"
}

common=(-dict="$BUILD/deck.dict" -max_len=1024 -timeout=10 -rss_limit_mb=2048 -artifact_prefix="$BUILD/findings/"
        -print_final_stats=1)
case "$mode" in
  build) build || exit 0 ;;
  smoke)
    build || exit 0
    seeds
    # Fixed seed, bounded work; a fresh corpus so the run is the same every time.
    rm -rf "$BUILD/smoke-corpus" && mkdir -p "$BUILD/smoke-corpus"
    "$BUILD/bin/deck_fuzzer" "${common[@]}" -seed=1 -runs="${FUZZ_SMOKE_RUNS:-20000}" -max_total_time=300 \
      "$BUILD/smoke-corpus" "$BUILD/seeds" "$@"
    ;;
  run)
    build || exit 0
    seeds
    nice -n 10 "$BUILD/bin/deck_fuzzer" "${common[@]}" "$BUILD/corpus" "$BUILD/seeds" "$@"
    ;;
  *) echo "usage: tools/fuzz-deck.sh build|smoke|run [libFuzzer args]"; exit 2 ;;
esac
