#!/bin/sh
# Pictures of the main window and of every Teach Me page, made headlessly into docs/screenshots/
# (linked from README.md). Usage: scripts/screenshots.sh [build-dir] [out-dir]
set -eu
cd "$(dirname "$0")/.."
build="${1:-build}"
out="${2:-docs/screenshots}"
cmake --build "$build" --target teachshow >/dev/null
QT_QPA_PLATFORM=offscreen "$build/app/teachshow" screenshots --out "$out"
