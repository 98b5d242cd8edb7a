#!/usr/bin/env bash
# The main job (README command 1): build everything, package the FMUs into fmu/, and run
# the default braking-in-a-turn simulation THROUGH THE PACKAGED FMU (FMPy), writing
# out/tank_slosh_braking_in_turn.csv and .png.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cargo build --release
cargo run --release -- package
mkdir -p out
python/.venv/bin/python python/braking_in_turn.py --fmu fmu/TankSlosh.fmu --out out
