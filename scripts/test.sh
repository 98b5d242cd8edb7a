#!/usr/bin/env bash
# The whole test suite (README command 2). Installs what it needs from nothing.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo test --release 2>&1
