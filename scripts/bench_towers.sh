#!/usr/bin/env bash
# Target 5: the towers planner on 1,000-block random problems (whole process: start-up,
# parse, ground, plan, print), plan length against the blocks-out-of-position lower bound,
# with one place per block and with fewer places. Usage: scripts/bench_towers.sh [OUT_DIR]
set -euo pipefail
out="${1:-bench-results/towers}"
for places in 1000 100 10; do
    "${BWPLAN:-bwplan}" bench --blocks 1000 --places "$places" --count 5 --seed 1 \
        --planners towers --reference none --timeout 60 --jobs 2 --out "$out/$places"
done
