#!/bin/bash
# The first calibration sweep (docs/results-figure7.md, "Calibration") (60 grid points x 20 repetitions)
# as a Slurm job array: array task i runs shard i of the array's size, and its
# standard output is the shard file. Submit from a directory with `shards/`:
#
#   mkdir -p shards
#   jobid=$(sbatch --parsable docs/sharding/slurm-sweep.sbatch)
#   sbatch --dependency=afterok:"$jobid" --wrap 'alvis-tui merge shards/sweep-*.jsonl > sweep.md'
#
# A task that dies leaves a file without its end line; merge names it and
# refuses, and `sbatch --array=<i>` reruns just that task.
#SBATCH --job-name=alvis-sweep
#SBATCH --array=0-19
#SBATCH --cpus-per-task=2
#SBATCH --time=00:30:00
#SBATCH --output=shards/sweep-%a.jsonl
#SBATCH --error=shards/sweep-%a.err
set -euo pipefail
alvis-tui sweep \
  --grid alvis.k_r=0.5,1,2,4,8 --grid alvis.eta=0.03,0.1,0.3 --grid alvis.p_minus=0.003,0.01,0.03,0.1 \
  --reps 20 --goals 500 \
  --threads "$SLURM_CPUS_PER_TASK" \
  --shard "$SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT"
