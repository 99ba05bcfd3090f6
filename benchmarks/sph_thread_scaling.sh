#!/bin/sh
# The SPH pair loop on 1 to 16 threads (issue 15 part 2): one build, one
# scene, each thread count once; prints wall and processor time, steps, the
# final moment and the final state's hash (equal hashes: the same bits),
# and the pair loop's bands with its predicted speed-up. On a machine with
# fewer cores than threads this checks correctness, not speed. From the
# repository root:
#   benchmarks/sph_thread_scaling.sh BUILD SCENE DURATION [THREADS...]
build=$1
scene=$2
duration=$3
shift 3
threads=${*:-1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16}
echo "# thread scaling, $(date -u), $build, $scene --duration $duration; $(nproc) cores, load average $(cut -d' ' -f1-3 /proc/loadavg)"
for t in $threads; do
  r=$("$build/benchmarks/sph_throughput" "$scene" --duration "$duration" --threads "$t")
  [ "$t" = 1 ] && echo "$r" | grep -E "^(fluid \+ wall|pair-loop bands|pair loop build)"
  wall=$(echo "$r" | sed -n 's/^wall time *\([0-9.]*\) s/\1/p')
  cpu=$(echo "$r" | sed -n 's/^processor time (all thr.) *\([0-9.]*\) s.*/\1/p')
  steps=$(echo "$r" | sed -n 's/^steps *\([0-9]*\)/\1/p')
  mom=$(echo "$r" | sed -n 's/^final moment (kinematic) *\([-0-9.e+]*\) .*/\1/p')
  hash=$(echo "$r" | sed -n 's/^final state hash *\([0-9a-f]*\)/\1/p')
  echo "threads $t | wall $wall s | cpu $cpu s | steps $steps | moment $mom | state hash $hash"
done
echo "# load average at end: $(cut -d' ' -f1-3 /proc/loadavg)"
