#!/usr/bin/env bash
# Installs what is missing, builds magsph (release) and runs the small default case: the quick
# preset of the paper's experiment (examples/paper/chain3_quick.toml), a 3-bead magnetic chain
# sheared in a Couette cell while a co-rotating field spins it, gamma_dot/omega_H = 0.16, three
# field periods (about 6 minutes on 2 cores). Output goes to runs/quick/ (series.csv with
# eta(t)/eta0, chains.csv with the chain angle); the plot of eta(t)/eta0 and theta(t) to
# runs/quick/rheology.png. Extra arguments go to `magsph run` (e.g. --set run.threads=1).
set -euo pipefail
cd "$(dirname "$0")/.."

./scripts/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release --target magsph
./build/release/app/magsph run examples/paper/chain3_quick.toml -o runs/quick --force "$@"
/usr/bin/python3 scripts/plot_rheology.py runs/quick --output runs/quick/rheology.png
echo "eta(t)/eta0 and chain angle: runs/quick/rheology.png"
