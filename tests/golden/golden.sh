#!/usr/bin/env bash
# The command line's outputs, byte for byte, against the files in tests/golden/.
#   bash tests/golden/golden.sh FOOTING            compare (a ctest test)
#   bash tests/golden/golden.sh FOOTING --write    write them anew, to be looked at and committed
# They hold: `pose --format json` of every example at its own q and two more, a 1,001-pose
# .npy sweep of every column, and a `map` of every terrain type.
set -euo pipefail
footing="$(realpath "$1")"
write="${2:-}"
here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
root="$(cd "$here/../.." && pwd)"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
cd "$root"

for scenario in examples/*.yaml; do
  name="$(basename "$scenario" .yaml)"
  q0="$("$footing" pose "$scenario" --format json | python3 -c 'import json,sys; print(repr(json.load(sys.stdin)["q"]))')"
  for dq in 0 0.013 -0.029; do
    q="$(python3 -c "print(repr($q0 + $dq))")"
    "$footing" pose "$scenario" --q "$q" --format json >> "$out/pose_$name.json"
  done
done
"$footing" sweep examples/sinusoid.yaml --q 0:0.4:1001 --out "$out/sweep_sinusoid.npy" --quiet
"$footing" map examples/slope_equal_legs.yaml --q -0.1:0.1:11 --vary 'robot.leg_lengths[1]=0.08:0.16:5' --out "$out/map_slope.csv" --quiet
"$footing" map examples/zigzag_valley.yaml --q 0.2:0.45:11 --vary 'robot.leg_lengths[1]=0.08:0.16:5' --out "$out/map_zigzag.csv" --quiet
"$footing" map examples/zigzag_fourier.yaml --q 0:0.25:11 --vary 'robot.leg_lengths[0]=0.08:0.14:5' --out "$out/map_zigzag_fourier.csv" --quiet
"$footing" map examples/cylinders_case1.yaml --q 0:0.15:11 --vary 'terrain.gap=0.03:0.07:5' --out "$out/map_cylinders.csv" --quiet
"$footing" map examples/sinusoid.yaml --q 0:0.4:11 --vary 'terrain.amplitude=0.01:0.03:5' --out "$out/map_sinusoid.csv" --quiet
"$footing" map examples/step.yaml --q -0.15:0.25:11 --vary 'robot.leg_lengths[1]=0.08:0.16:5' --out "$out/map_polyline.csv" --quiet

if [ "$write" = "--write" ]; then
  rm -f "$here"/*.json "$here"/*.npy "$here"/*.csv
  cp "$out"/* "$here"/
  echo "golden: wrote $(ls "$out" | wc -l) files to $here"
  exit 0
fi
status=0
for f in "$out"/*; do
  name="$(basename "$f")"
  if ! cmp -s "$f" "$here/$name"; then
    echo "golden: $name differs from tests/golden/$name" >&2
    status=1
  fi
done
count="$(ls "$here" | grep -cv '\.sh$')"
if [ "$count" -ne "$(ls "$out" | wc -l)" ]; then
  echo "golden: tests/golden holds $count files, this run wrote $(ls "$out" | wc -l)" >&2
  status=1
fi
[ $status -eq 0 ] && echo "golden: $(ls "$out" | wc -l) files the same, byte for byte"
exit $status
