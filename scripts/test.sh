#!/usr/bin/env bash
# The whole test suite, on a fresh machine: installs what the tests need when it is missing
# (headless Chromium and its WebDriver, from Debian's packages, and numpy from PyPI), then runs
# every test.
set -euo pipefail
cd "$(dirname "$0")/.."

if ! command -v cargo >/dev/null 2>&1; then
  echo "cargo is missing: install a Rust toolchain (1.95 or newer) first" >&2
  exit 1
fi

if [ "$(id -u)" -eq 0 ]; then sudo=""; else sudo="sudo"; fi

if ! command -v chromium >/dev/null 2>&1 || ! command -v chromedriver >/dev/null 2>&1; then
  echo "installing chromium and chromium-driver for the browser tests"
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq chromium chromium-driver
fi

# The interoperability tests load npz demonstrations the way the imitation library does, with numpy.
if ! python3 -c 'import numpy' >/dev/null 2>&1; then
  echo "installing numpy for the imitation-library interoperability tests"
  python3 -m pip install --quiet numpy || DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq python3-numpy
fi

cargo test --release --workspace --locked --no-fail-fast "$@"
