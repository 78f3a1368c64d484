#!/usr/bin/env bash
# The example paper figures of docs/design.md ("Figures for a paper"), drawn anew:
#   bash docs/figures/make.sh build/release/footing
# Each comes from the command line's own output: a sweep, a map, a stand report and a leg plan.
set -euo pipefail
footing="$(realpath "$1")"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$root"
low_mu=(--set robot.friction.static=0.3 --set robot.friction.kinetic=0.2)
"$footing" sweep examples/sinusoid.yaml --q 0:0.4:401 --out "$work/sweep.csv" --quiet
"$footing" plot "$work/sweep.csv" --scenario examples/sinusoid.yaml --out "$here/sweep_sinusoid.svg"
"$footing" map examples/sinusoid.yaml "${low_mu[@]}" --q 0:0.4:41 \
  --vary 'terrain.amplitude=0.005:0.04:15' --out "$work/map.csv" --quiet
"$footing" plot "$work/map.csv" --scenario examples/sinusoid.yaml "${low_mu[@]}" \
  --out "$here/map_sinusoid.svg"
stand_mu=(--set robot.friction.static=0.2 --set robot.friction.kinetic=0.1)
"$footing" stand examples/sinusoid.yaml --q 0:0.4 "${stand_mu[@]}" --out "$work/stand.json"
# The scenario told, not taken from the report: one that is not the report's fails here (exit 2)
# instead of falling back to μ*'s range bars with a warning.
"$footing" plot "$work/stand.json" --scenario examples/sinusoid.yaml "${stand_mu[@]}" \
  --out "$here/stand.svg"
"$footing" plan examples/sinusoid.yaml --q 0:0.4:81 --fix-leg 0 --out "$work/plan.json" --quiet
"$footing" plot "$work/plan.json" --out "$here/plan.svg"
echo "figures: wrote sweep_sinusoid.svg map_sinusoid.svg stand.svg plan.svg to $here"
