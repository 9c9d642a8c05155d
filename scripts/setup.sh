#!/usr/bin/env bash
# Installs what Teach Me - Show Me needs to build, test and run, from Debian 12 packages.
# Safe to run again: it installs only what is missing (and needs no network when nothing is).
set -euo pipefail

packages=(
  cmake ninja-build g++ pkg-config ccache
  qt6-base-dev libqt6sql6-sqlite qt6-tools-dev qt6-tools-dev-tools qt6-l10n-tools linguist-qt6
  libbox2d-dev libeigen3-dev libgtest-dev libgmock-dev libbenchmark-dev
  libgl-dev fonts-dejavu-core xvfb xauth
  clang-14 libclang-rt-14-dev clang-format-14
  # the robot speaks aloud; QtTextToSpeech's headers need QtQmlIntegration, from qt6-declarative-dev
  qt6-speech-dev qt6-speech-flite-plugin qt6-declarative-dev
  # the real-home bridge (mqtt/): the client library; the broker and its tools for the tests
  libmosquitto-dev mosquitto mosquitto-clients openssl
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
