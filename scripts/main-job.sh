#!/usr/bin/env bash
# The README's main job: install what is needed, build, run the default
# scene's sweep (the ballast condition of the reference barge) beside the tank
# scenes shipped with it, and show the result as a table and a plot.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
scenes=(data/scenes/barge_ballast.yaml)
labels=ballast
if [ -f data/scenes/barge_case1_multimodal.yaml ]; then
  scenes+=(data/scenes/barge_case1_multimodal.yaml)
  labels+=,case1_multimodal
fi
build/apps/slosh compare "${scenes[@]}" --labels "$labels" --out out/main
/usr/bin/python3 tools/plot_roll.py out/main/roll_response.png \
  --title "Reference barge, s_w = 7.35e-3: ballast condition against case 1 tank" out/main/compare.csv
echo "table: out/main/compare.csv   plot: out/main/roll_response.png (the README shows docs/figures/roll_response_case1.png, made the same way)"
