#!/usr/bin/env bash
# The 30-day soak on the Box2D house (bench/soak.cpp): every taught behaviour, a busy resident, daily checks,
# memory, database and log sizes. `scripts/soak.sh 7` runs a week.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/build.sh --target soak
QT_QPA_PLATFORM=offscreen build/bench/soak --days "${1:-30}"
