#!/bin/bash
# Figure 7 (75 repetitions x 500 goals) in eight shards on one machine with
# GNU parallel, one single-threaded shard per core, and its random baseline
# in eight more, so that merge can draw the plot exactly as
# `alvis-tui --headless --plot` does.
#
#   bash docs/sharding/parallel-figure7.sh
set -euo pipefail
n=8
mkdir -p shards
seq 0 $((n - 1)) | parallel --halt now,fail=1 -j "$(nproc)" \
  "alvis-tui --headless --threads 1 --shard {}/$n > shards/alvis-{}.jsonl"
seq 0 $((n - 1)) | parallel --halt now,fail=1 -j "$(nproc)" \
  "alvis-tui --headless --threads 1 --policy random --shard {}/$n > shards/random-{}.jsonl"
alvis-tui merge shards/alvis-*.jsonl shards/random-*.jsonl --out figure7.csv --plot figure7.svg
