#!/bin/bash
# The first calibration sweep (docs/results-figure7.md, "Calibration") (60 grid points x 20 repetitions)
# as a Slurm job array: array task i runs shard i of N = 20, the size of
# --array below. Submit from a directory with `shards/`:
#
#   mkdir -p shards
#   jobid=$(sbatch --parsable docs/sharding/slurm-sweep.sbatch)
#   sbatch --dependency=afterok:"$jobid" --wrap 'alvis-tui merge shards/sweep-*.jsonl > sweep.md'
#
# N is written here and not read from SLURM_ARRAY_TASK_COUNT: `sbatch
# --array=<i>` reruns task i alone, in an array of one, and must still run
# shard i of 20. A task writes shards/sweep-<i>.jsonl.part and renames it to
# shards/sweep-<i>.jsonl only when alvis-tui has succeeded, so a rerun never
# truncates a finished shard, and a task that fails or is cancelled (scancel,
# the time limit, a lost node) leaves its .part, empty or cut off, and no
# sweep-<i>.jsonl (or the one a previous run finished). Merge then names the
# missing shard and refuses; rerun that task.
#SBATCH --job-name=alvis-sweep
#SBATCH --array=0-19
#SBATCH --cpus-per-task=2
#SBATCH --time=00:30:00
#SBATCH --output=shards/sweep-%a.log
set -euo pipefail
n=20
i="$SLURM_ARRAY_TASK_ID"
alvis-tui sweep \
  --grid alvis.k_r=0.5,1,2,4,8 --grid alvis.eta=0.03,0.1,0.3 --grid alvis.p_minus=0.003,0.01,0.03,0.1 \
  --reps 20 --goals 500 \
  --threads "${SLURM_CPUS_PER_TASK:-1}" \
  --shard "$i/$n" > "shards/sweep-$i.jsonl.part"
mv "shards/sweep-$i.jsonl.part" "shards/sweep-$i.jsonl"
