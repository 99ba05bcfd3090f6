#!/bin/bash
# Two 1-thread runs at once on the two CPUs against one alone: do the 2 vCPUs share a core's resources?
cd /work/main
B=build/benchmarks/sph_throughput
ps_of() { echo "$1" | grep 'particle-steps / s' | awk '{print $4}'; }
for rep in 1 2 3; do
 for c in "data/scenes/bench_tankB_dp5mm.yaml --duration 0.3" "data/scenes/bench_barge_case1_tank.yaml --duration 0.1"; do
  name=$(echo $c | awk '{print $1}' | xargs basename)
  a=$(taskset -c 0 $B $c --threads 1); b=$(taskset -c 1 $B $c --threads 1)
  taskset -c 0 $B $c --threads 1 > /tmp/c0.txt & taskset -c 1 $B $c --threads 1 > /tmp/c1.txt; wait
  t=$($B $c --threads 2)
  echo "$name rep $rep: alone cpu0 $(ps_of "$a") alone cpu1 $(ps_of "$b") together cpu0 $(ps_of "$(cat /tmp/c0.txt)") cpu1 $(ps_of "$(cat /tmp/c1.txt)") one run on 2 threads $(ps_of "$t")"
 done
done
