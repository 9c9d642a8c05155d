#!/usr/bin/env bash
# Builds the libFuzzer targets with clang into build-fuzz/ and runs each for a while over its corpus
# (fuzz/corpus/<target>/, kept in the repository; new interesting inputs are added there).
#   scripts/fuzz.sh            30 s per target
#   scripts/fuzz.sh 600        10 minutes per target
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-30}
if [ ! -f build-fuzz/build.ninja ]; then
  CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DTEACHSHOW_FUZZ=ON -DTEACHSHOW_BUILD_TESTS=OFF -DTEACHSHOW_BUILD_BENCHMARKS=OFF \
    -DCMAKE_CXX_FLAGS="-fsanitize=address,undefined -fno-omit-frame-pointer" > /dev/null
fi
cmake --build build-fuzz -j2 --target fuzz_house fuzz_script fuzz_behaviour fuzz_activitylog
for target in house script behaviour activitylog; do
  echo "== fuzz_$target for ${seconds}s"
  mkdir -p "build-fuzz/findings/$target" "build-fuzz/corpus/$target"
  # New inputs go to build-fuzz/corpus; `-merge=1 fuzz/corpus/<target> build-fuzz/corpus/<target>` keeps the
  # ones that add coverage in the repository.
  QT_QPA_PLATFORM=offscreen build-fuzz/fuzz/fuzz_$target -max_total_time="$seconds" -max_len=65536 \
    -artifact_prefix="build-fuzz/findings/$target/" -print_final_stats=1 \
    "build-fuzz/corpus/$target" "fuzz/corpus/$target" 2>&1 | tail -4
done
echo "fuzz: no crash found"
