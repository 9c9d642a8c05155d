#!/usr/bin/env bash
# Builds the libFuzzer targets with clang into build-fuzz/ and runs each for a while over its corpus
# (fuzz/corpus/<target>/, kept in the repository) with its dictionary (fuzz/<target>.dict). The
# libraries are instrumented for coverage (-fsanitize=fuzzer-no-link, see CMakeLists.txt), so the
# "cov:" figure printed at the end of each run is the edges reached in the code under test.
#   scripts/fuzz.sh            30 s per target
#   scripts/fuzz.sh 600        10 minutes per target
#   FUZZ_MERGE=1 scripts/fuzz.sh 300   ... and keep the inputs that add coverage in fuzz/corpus/
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-30}
launcher=()
command -v ccache >/dev/null 2>&1 && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
# Configured every time (a second configure is quick), so a build-fuzz/ made before the libraries were
# instrumented picks the flags up.
CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DTEACHSHOW_FUZZ=ON -DTEACHSHOW_BUILD_TESTS=OFF -DTEACHSHOW_BUILD_BENCHMARKS=OFF "${launcher[@]}" > /dev/null
cmake --build build-fuzz -j2 --target fuzz_house fuzz_script fuzz_behaviour
for target in house script behaviour; do
  echo "== fuzz_$target for ${seconds}s"
  rm -rf "build-fuzz/findings/$target"
  mkdir -p "build-fuzz/findings/$target" "build-fuzz/corpus/$target"
  # New inputs go to build-fuzz/corpus; with FUZZ_MERGE=1 the ones that add coverage are kept in fuzz/corpus.
  QT_QPA_PLATFORM=offscreen build-fuzz/fuzz/fuzz_$target -max_total_time="$seconds" -max_len=65536 \
    -timeout=10 -rss_limit_mb=2048 -dict="fuzz/$target.dict" \
    -artifact_prefix="build-fuzz/findings/$target/" -print_final_stats=1 \
    "build-fuzz/corpus/$target" "fuzz/corpus/$target" 2>&1 | grep -E "^#[0-9]+ *(INITED|DONE)|^stat::|ERROR|SUMMARY|Test unit written" | head -12
  if [ "${FUZZ_MERGE:-0}" = 1 ]; then
    QT_QPA_PLATFORM=offscreen build-fuzz/fuzz/fuzz_$target -merge=1 -max_len=65536 "fuzz/corpus/$target" \
      "build-fuzz/corpus/$target" > /dev/null 2>&1
  fi
done
if compgen -G "build-fuzz/findings/*/crash-*" > /dev/null || compgen -G "build-fuzz/findings/*/timeout-*" > /dev/null \
   || compgen -G "build-fuzz/findings/*/oom-*" > /dev/null; then
  echo "fuzz: found a failing input (build-fuzz/findings/)"
  exit 1
fi
echo "fuzz: no crash found"
