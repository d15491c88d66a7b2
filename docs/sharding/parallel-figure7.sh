#!/bin/bash
# Figure 7 (75 repetitions x 500 goals) in eight shards on one machine with
# GNU parallel, one single-threaded shard per core, and its random baseline
# in eight more, so that merge can draw the plot exactly as
# `alvis-tui --headless --plot` does.
#
#   bash docs/sharding/parallel-figure7.sh
#
# Each shard is written to a .part file and renamed when it is complete, so a
# rerun never truncates a finished shard and an interrupted one leaves only
# its .part (which merge's globs do not read).
set -euo pipefail
n=8
mkdir -p shards
seq 0 $((n - 1)) | parallel --halt now,fail=1 -j "$(nproc)" \
  "alvis-tui --headless --threads 1 --shard {}/$n > shards/alvis-{}.jsonl.part && mv shards/alvis-{}.jsonl.part shards/alvis-{}.jsonl"
seq 0 $((n - 1)) | parallel --halt now,fail=1 -j "$(nproc)" \
  "alvis-tui --headless --threads 1 --policy random --shard {}/$n > shards/random-{}.jsonl.part && mv shards/random-{}.jsonl.part shards/random-{}.jsonl"
alvis-tui merge shards/alvis-*.jsonl shards/random-*.jsonl --out figure7.csv --plot figure7.svg
