#!/usr/bin/env bash
# An `arm26 explore` (or `arm26 sensitivity`) sweep as a SLURM job array:
#
#   bash examples/cluster/slurm/sweep.sh [N] [-- options of the command, e.g. --quick]
#   COMMAND=sensitivity bash examples/cluster/slurm/sweep.sh 50 -- --sobol --samples 4096
#
# makes the plan, submits N array tasks (default 100), task K running `arm26 evaluate
# --shard K/N`, and the merge as a job that starts only when every task succeeded
# (--dependency=afterok). With a refinement (explore's default --refine 3) the merge of the
# grid writes the refinement's plan; merge.sh then submits the refinement's array and its
# final merge the same way. The result goes to $SWEEP/report.
#
# Run it from the workspace on a login node, with `arm26` built (cargo build --release) on
# a file system the compute nodes share. A task killed (time limit, preemption) and
# requeued resumes from the settings it finished (`scontrol requeue`, or sbatch
# --requeue); a finished task is not run again. Environment: COMMAND (explore or
# sensitivity, default explore), ARM26 (the binary, default target/release/arm26), SWEEP
# (the work folder, default target/sweep), CPUS (cores per task, default 4), TIME (time
# limit per task, default 01:00:00), and SBATCH_* as usual (partition, account).
set -euo pipefail
cd "$(dirname "$0")/../../.."
N=100
case "${1:-}" in
    ''|--) ;;
    *[!0-9]*|0) echo "sweep.sh: N = ${1:-} must be a whole number ≥ 1" >&2; exit 2 ;;
    *) N=$1; shift ;;
esac
[ "${1:-}" = "--" ] && shift
COMMAND="${COMMAND:-explore}"
case "$COMMAND" in
    explore|sensitivity) ;;
    *) echo "sweep.sh: COMMAND = $COMMAND must be explore or sensitivity" >&2; exit 2 ;;
esac
ARM26="$(realpath "${ARM26:-target/release/arm26}")"
SWEEP="$(realpath -m "${SWEEP:-target/sweep}")"
CPUS="${CPUS:-4}"
TIME="${TIME:-01:00:00}"
mkdir -p "$SWEEP/logs"

"$ARM26" "$COMMAND" --plan "$SWEEP/grid.plan.jsonl" "$@"

# the array: one shard per task; RAYON_NUM_THREADS uses the task's cores
array=$(sbatch --parsable --job-name=arm26-grid --array="1-$N" \
    --cpus-per-task="$CPUS" --time="$TIME" \
    --output="$SWEEP/logs/grid-%a.log" \
    --export=ALL,RAYON_NUM_THREADS="$CPUS" \
    --wrap="'$ARM26' evaluate --plan '$SWEEP/grid.plan.jsonl' --shard \$SLURM_ARRAY_TASK_ID/$N --out '$SWEEP/grid'")
echo "grid: job array $array (1-$N)"

# the merge, once every task of the array succeeded
merge=$(sbatch --parsable --job-name=arm26-merge --dependency="afterok:$array" \
    --cpus-per-task=1 --time=00:30:00 --output="$SWEEP/logs/merge-grid.log" \
    --export=ALL,COMMAND="$COMMAND",ARM26="$ARM26",SWEEP="$SWEEP",N="$N",CPUS="$CPUS",TIME="$TIME",MERGE_SCRIPT="$(realpath examples/cluster/slurm/merge.sh)" \
    examples/cluster/slurm/merge.sh)
echo "merge: job $merge (after $array); the report goes to $SWEEP/report"
