#!/usr/bin/env bash
# Every figure of the paper from scratch, in one command: the sweeps of Figs. 2-3 and the field
# runs of Figs. 4-8 at the paper's size (N = 10000), their analyses, and the figures (PNG + PDF).
# About 9 minutes on 2 cores after the build. Rerunning resumes the sweeps and skips finished field runs.
#   scripts/paper-figures.sh [RESULTS_DIR (default results/paper)]
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
scripts/build.sh
out="${1:-results/paper}"
gd=./build/graindrag
mkdir -p "$out"
"$gd" sweep configs/sweeps/instability.toml --out "$out/instability"     # Fig. 2
"$gd" sweep configs/sweeps/drag_ellipse.toml --out "$out/drag-ellipse"   # Fig. 3
"$gd" sweep configs/sweeps/drag_circle.toml --out "$out/drag-circle"     # Fig. 3
dir="$out/fields-flow"                                                   # Figs. 4-5
if ! grep -q '"status": "finished"' "$dir/manifest.json" 2>/dev/null; then
  if [ -f "$dir/checkpoint.bin" ]; then
    "$gd" run --resume "$dir" --set output.progress=lines
  else
    "$gd" run configs/fields_flow.toml --out "$dir" --force --set output.progress=lines
  fi
fi
"$gd" fields "$dir"
"$gd" sweep configs/sweeps/fields_stress.toml --out "$out/fields-stress"   # Figs. 6-8 (4 seeds)
"$gd" fields "$out"/fields-stress/points/* --out "$out/fields-stress/fields"
"$gd" figures --results "$out" --out "$out/figures"
echo "paper figures: $out/figures (fig02 ... fig08, PNG + PDF); the numbers behind them in the CSV files of $out"
