#!/usr/bin/env bash
# Issue 14: optimal A* with the deadlock heuristic on large problems, whole-process figures
# from `bwplan bench` (each run its own process), then the table of docs/performance.md.
#   one place per block: 10 problems of 50 and of 100 blocks, 5 of 200;
#   finite places: 20 problems of 16 blocks on 6 places and of 20 blocks on 8 places.
# "length = root bound" counts the plans proved optimal by the deadlock bound alone.
# Usage: scripts/bench_large.sh [OUT_DIR] [JOBS]   (JOBS=1 keeps wall times closest to CPU)
set -euo pipefail
out="${1:-bench-results/large}"
jobs="${2:-1}"
run() {  # NAME BLOCKS PLACES COUNT
    "${BWPLAN:-bwplan}" bench --blocks "$2" --places "$3" --count "$4" --seed 1 \
        --planners astar/deadlocks --reference none --timeout 300 --jobs "$jobs" --out "$out/$1" > /dev/null
}
run 50-50 50 50 10
run 100-100 100 100 10
run 200-200 200 200 5
run 16-6 16 6 20
run 20-8 20 8 20
python "$(dirname "$0")/bench_table.py" "$out"/{50-50,100-100,200-200,16-6,20-8}/bench.json
