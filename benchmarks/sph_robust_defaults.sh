#!/usr/bin/env bash
# Short runs that compare the shipped robust SPH scenes (issue 16 item 5)
# with their *_study.yaml twins: case 2 (steepness 7.35e-3) at 6.52 and 6.91
# rad/s with 400 and 800 particles, and tank B case 1 at T/T1 = 1.0 with
# 1200 particles; and, to tell what the shifting changes, the robust case-2
# scene with `shifting: none` (kind noshift). One run at a time, niced. Each writes its scene, command,
# log and result tables under benchmarks/results/sph_robust_defaults/RUN/
# and one line to summary.txt there (failure, repairs, roll amplitude or
# moment amplitude, processor and wall time).
#
#   benchmarks/sph_robust_defaults.sh --list | RUN [RUN..] | all
#   (SLOSH=path/to/slosh, default build/apps/slosh; TANKB_PERIODS, default 8)
set -euo pipefail
cd "$(dirname "$0")/.."
SLOSH=${SLOSH:-build/apps/slosh}
OUT=benchmarks/results/sph_robust_defaults
TANKB_PERIODS=${TANKB_PERIODS:-8}
runs=()
for kind in robust study; do
  for n in 400 800; do for w in 6.52 6.91; do runs+=("case2_${kind}_n${n}_w${w}"); done; done
  runs+=("tankB1_${kind}_n1200_T1.0")
done
for n in 400 800; do for w in 6.52 6.91; do runs+=("case2_noshift_n${n}_w${w}"); done; done
if [[ $# -eq 0 || "$1" == "--list" ]]; then printf '%s\n' "${runs[@]}"; exit 0; fi
[[ "$1" == "all" ]] && set -- "${runs[@]}"
mkdir -p "$OUT"
for run in "$@"; do
  dir=$OUT/$run
  rm -rf "$dir"; mkdir -p "$dir"
  kind=$(echo "$run" | cut -d_ -f2)
  n=$(echo "$run" | sed -E 's/.*_n([0-9]+).*/\1/')
  suffix=$([[ $kind == study ]] && echo _study || echo "")
  shifting=$([[ $kind == noshift ]] && echo none || echo "")
  if [[ $run == case2_* ]]; then
    w=${run##*_w}
    src=data/scenes/barge_case2_sph$suffix.yaml mode=sweep args=(--omega "$w")
  else
    src=data/scenes/tankB_lng_case1_sph$suffix.yaml mode=forced
    # T/T1 = 1.0: the tank's linear first-mode frequency.
    w=$(python3 -c "import math; k = math.pi / 0.9; print(repr(math.sqrt(9.81 * k * math.tanh(k * 0.093))))")
    args=(--omega "$w" --periods "$TANKB_PERIODS")
  fi
  python3 - "$src" "$dir/scene.yaml" "$n" "$shifting" <<'EOF'
import os, sys, yaml
src, dst, n, shifting = sys.argv[1:]
s = yaml.safe_load(open(src))
if "ship" in s:
    s["ship"] = os.path.relpath(os.path.join(os.path.dirname(src), s["ship"]), os.path.dirname(dst))
s["tank"]["sph"]["particles"] = int(n)
if shifting:
    s["tank"]["sph"]["shifting"] = shifting
yaml.safe_dump(s, open(dst, "w"), sort_keys=False)
EOF
  echo "nice $SLOSH $mode $dir/scene.yaml ${args[*]} --out $dir  # from $src, $(git rev-parse --short HEAD), $(date -u +%FT%TZ)" > "$dir/command.txt"
  /usr/bin/time -v nice "$SLOSH" "$mode" "$dir/scene.yaml" "${args[@]}" --out "$dir" > "$dir/log.txt" 2>&1 || true
  python3 - "$dir" "$run" "$mode" >> "$OUT/summary.txt" <<'EOF'
import csv, re, subprocess, sys
d, run, mode = sys.argv[1:]
def last(name):
    try:
        txt = subprocess.run(["h5dump", "-d", "/omega_00/" + name, "%s/%s.h5" % (d, mode)], capture_output=True, text=True).stdout
        body = txt.split("DATA {", 1)[1].split("}", 1)[0]
        return int(float(re.findall(r"[-+0-9.eE]+(?=[,\s])", re.sub(r"\(\d+\):", " ", body))[-1]))
    except Exception:
        return "nan"
log = open(d + "/log.txt", errors="replace").read()
user = re.search(r"User time \(seconds\): ([0-9.]+)", log)
wall = re.search(r"Elapsed \(wall clock\) time \(h:mm:ss or m:ss\): ([0-9:.]+)", log)
fail = re.search(r"SPH tank: particle[^\n]*", log)
try:
    row = next(csv.DictReader(open("%s/%s.csv" % (d, mode))))
except Exception:
    row = {}
if mode == "sweep":
    res = "roll_amplitude_deg %s last_periods_amplitude_deg %s periodic %s failed %s sph_repairs %s" % (
        row.get("roll_amplitude_deg"), row.get("last_periods_amplitude_deg"), row.get("periodic"), row.get("failed"),
        row.get("sph_repairs"))
else:
    res = "moment_amplitude %s phase_lag_deg %s failed %s sph_repairs %s" % (
        row.get("moment_amplitude"), row.get("phase_lag_deg"), row.get("failed"), last("tank_sph_repairs"))
print("%s: %s excluded %s; user %s s, wall %s; %s" % (run, res, last("tank_sph_excluded"),
      user.group(1) if user else "?", wall.group(1) if wall else "?", fail.group(0) if fail else "no failure"))
EOF
  tail -1 "$OUT/summary.txt"
done
