#!/usr/bin/env bash
# Sets everything up and starts Teach Me - Show Me on the built-in robot house.
# The database lives in your data folder (~/.local/share/teachshow/teachshow.db); pass --db PATH to choose.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh --target teachshow
exec build/app/teachshow "$@"
