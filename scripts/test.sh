#!/usr/bin/env bash
# Sets everything up, checks that the C++ follows .clang-format (scripts/format.sh), builds, and runs
# every test headless: a short fuzzing run of the file parsers (scripts/fuzz.sh; longer runs by hand),
# then every test with ctest.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/format.sh --check
scripts/build.sh
scripts/fuzz.sh 15
export QT_QPA_PLATFORM=offscreen
ctest --test-dir build --output-on-failure -j2 "$@"
