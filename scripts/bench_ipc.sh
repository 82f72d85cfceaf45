#!/usr/bin/env bash
# Target 2 and 5: the 35 IPC-2000 blocks instances, one place per block (optimum = half the
# 4-operator optimum of OPTIMAL.md), optimal A* and the towers planner.
# Usage: scripts/bench_ipc.sh [IPC_DIR] [OUT_DIR]
set -euo pipefail
ipc="${1:-problems/ipc2000-blocks}"
out="${2:-bench-results/ipc}"
"${BWPLAN:-bwplan}" bench --ipc "$ipc" --planners astar/deadlocks,towers --reference astar/deadlocks \
    --timeout 60 --jobs 2 --out "$out"
