#!/bin/sh
# Pictures of the main window and of every Teach Me page, made headlessly into docs/screenshots/
# (linked from README.md), on the smallest screen the window is made for (1366x768), in English and,
# in out-dir/fr, in French. Usage: scripts/screenshots.sh [build-dir] [out-dir]
set -eu
cd "$(dirname "$0")/.."
build="${1:-build}"
out="${2:-docs/screenshots}"
cmake --build "$build" --target teachshow >/dev/null
QT_QPA_PLATFORM=offscreen "$build/app/teachshow" screenshots --out "$out" --screen 1366x768
QT_QPA_PLATFORM=offscreen "$build/app/teachshow" screenshots --out "$out/fr" --screen 1366x768 --language fr
