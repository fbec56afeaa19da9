#!/usr/bin/env bash
# The paper's figures with tdsim (issue: three-step, static-newton, figures), written to
# OUT (default docs/figures):
#  - Figures 7 and 8, the kinetic-energy history of the multibody integration with and
#    without the static start (three-step against dynamic), on the first 3000 m of the
#    shipped erd-10km case (rotary drilling, 2 beams per joint; the dynamic run on the whole
#    10 km string does not reach rest in a useful time: it is capped here at 60 s of
#    simulated time, so its curve is a lower bound of the time it needs);
#  - Figure 9, soft string against multibody tension and torque along md on the whole
#    erd-10km (all its operations; `tdsim run --plot` draws the profiles);
#  - the summaries (JSON) the README's tables are taken from.
# Usage: tests/bench/figures.sh [BUILD_DIR] [OUT]. Takes about 25 minutes on 2 cores.
set -euo pipefail
build="${1:-build}"
out="${2:-docs/figures}"
here="$(cd "$(dirname "$0")/../.." && pwd)"
tdsim="$build/bin/tdsim"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
mkdir -p "$out/data"

# A 3000 m rotary-drilling case from erd-10km (same well, string and fluid).
case3000="$work/erd-3000m.yaml"
sed -n '/^operations:/q;p' "$here/share/cases/erd-10km.yaml" > "$case3000"
cat >> "$case3000" <<'EOF'
operations:
  - {name: rotary drilling, type: rotary_drilling, wob: "10 kN", tob: "5 kN*m", rop: "30 m/h", rpm: 50, bit_depth: 3000}
models:
  engines: [softstring, multibody]
  multibody: {beams_per_joint: 2}
EOF

for algorithm in three-step dynamic; do
  "$tdsim" run "$case3000" --engine multibody --quiet --threads 1 --out "$work/$algorithm" \
    --set models.multibody.algorithm=$algorithm --set models.multibody.max_time=60 || true
  cp "$work/$algorithm/rotary-drilling.multibody.kinetic-energy.csv" "$out/data/erd-3000m-kinetic-energy-$algorithm.csv"
  cp "$work/$algorithm/summary.json" "$out/data/erd-3000m-summary-$algorithm.json"
done

gnuplot <<EOF
set terminal pngcairo size 1000,600 noenhanced
set output "$out/kinetic-energy-with-and-without-static-start.png"
set datafile separator ","
set logscale y
set grid
set xlabel "simulated time (s)"
set ylabel "kinetic energy (J)"
set title "multibody, first 3000 m of erd-10km, rotary drilling"
plot "$out/data/erd-3000m-kinetic-energy-three-step.csv" using 1:2 skip 1 with lines lw 2 title "three-step (static start)", \
     "$out/data/erd-3000m-kinetic-energy-dynamic.csv" using 1:2 skip 1 with lines lw 2 title "dynamic (from the unloaded string)"
EOF

# Figure 9: the whole case, soft string and multibody overlaid (FIGURES_SKIP_FULL=1 skips
# it: about 15 minutes on 2 cores).
if [ "${FIGURES_SKIP_FULL:-0}" = 1 ]; then echo "figures written to $out"; exit 0; fi
"$tdsim" run "$here/share/cases/erd-10km.yaml" --quiet --out "$work/erd-10km" --plot || true
cp "$work/erd-10km/rotary-drilling.png" "$out/erd-10km-rotary-drilling-profiles.png"
cp "$work/erd-10km/rotary-drilling.multibody.kinetic-energy.png" "$out/erd-10km-rotary-drilling-kinetic-energy-three-step.png"
cp "$work/erd-10km/summary.json" "$out/data/erd-10km-three-step-summary.json"
echo "figures written to $out"
