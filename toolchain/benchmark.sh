#!/usr/bin/env bash
# Host benchmarks (Google Benchmark), with ratios against baselines measured in the same
# run: the KdTree against nanoflann and brute force, the tick against the model terms, the
# generated FR3 dynamics against orocos-KDL.
# Usage: toolchain/benchmark.sh    (needs the host-release build; writes build/benchmarks/)
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/host-release/tests/bench
out=build/benchmarks
mkdir -p "$out"
"$bin/tandem_bench_kd_tree" --benchmark_format=csv --benchmark_min_time=0.5 \
  --benchmark_repetitions=3 --benchmark_report_aggregates_only=true > "$out/kd_tree.csv"
"$bin/tandem_bench_tick" --benchmark_format=csv --benchmark_min_time=0.5 \
  --benchmark_repetitions=3 --benchmark_report_aggregates_only=true > "$out/tick.csv"
"$bin/tandem_bench_dynamics" --benchmark_format=csv --benchmark_min_time=0.5 \
  --benchmark_repetitions=3 --benchmark_report_aggregates_only=true > "$out/dynamics.csv"

# Median CPU time per benchmark (ns), then the ratios.
awk -F, '
  FNR == 1 { next }
  $1 ~ /_median"$/ { name = $1; gsub(/"|_median/, "", name); t[name] = $4 }
  END {
    split("0 1", sets, " "); label[0] = "workspace queries"; label[1] = "near-path queries";
    printf "%-8s %-18s %12s %12s %12s %10s %10s\n", "N", "queries", "KdTree ns", "nanoflann ns", "brute ns", "Kd/nano", "brute/Kd";
    n = split("1000 10000 100000", sizes, " ");
    for (i = 1; i <= n; ++i) for (j = 0; j <= 1; ++j) {
      s = sizes[i] "/" sets[j + 1];
      k = t["BM_KdTree/" s]; f = t["BM_Nanoflann/" s]; b = t["BM_BruteForce/" s];
      printf "%-8s %-18s %12.1f %12.1f %12.1f %10.3f %10.1f\n", sizes[i], label[j], k, f, b, k / f, b / k;
    }
    printf "\ntick (1000 samples, 2 obstacles, 7-joint gantry model): %.0f ns; model and task-space terms alone: %.0f ns (%.2f of the tick)\n",
      t["BM_Tick"], t["BM_ModelTermsOnly"], t["BM_ModelTermsOnly"] / t["BM_Tick"];
    printf "FR3 M + C qdot + g + J: generated %.0f ns, orocos-KDL %.0f ns: KDL / generated = %.2f\n",
      t["BM_GeneratedDynamics"], t["BM_KdlTerms"], t["BM_KdlTerms"] / t["BM_GeneratedDynamics"];
    printf "FR3 all terms the core uses (pose, J, Jdot, M, C matrix, g): %.0f ns (KDL / this = %.2f)\n",
      t["BM_GeneratedTerms"], t["BM_KdlTerms"] / t["BM_GeneratedTerms"];
    printf "tick on the generated FR3 (1000 samples, 2 obstacles): %.0f ns\n", t["BM_TickFr3"];
  }' "$out/kd_tree.csv" "$out/tick.csv" "$out/dynamics.csv" | tee "$out/summary.txt"
