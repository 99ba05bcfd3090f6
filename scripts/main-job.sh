#!/usr/bin/env bash
# The README's main job: install what is needed, build, run the default
# scene's sweep and show the result as a table and a plot.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
mkdir -p out
build/apps/slosh sweep data/scenes/barge_ballast.yaml --out out/barge_ballast
plots=("ballast=out/barge_ballast/sweep.csv")
for scene in barge_case1_multimodal; do
  if [ -f "data/scenes/$scene.yaml" ]; then
    build/apps/slosh sweep "data/scenes/$scene.yaml" --out "out/$scene"
    plots+=("${scene#barge_}=out/$scene/sweep.csv")
  fi
done
/usr/bin/python3 tools/plot_sweep.py out/roll_response.png "${plots[@]}"
echo "plot: out/roll_response.png"
