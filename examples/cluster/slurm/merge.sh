#!/usr/bin/env bash
# The merge job of sweep.sh (sbatch'ed with --dependency=afterok on the shards' array).
# (sbatch runs a copy of this script, so it resubmits itself as $MERGE_SCRIPT.)
# `sensitivity` has one phase: its shards merge into $SWEEP/report.
# `explore`: phase 1 merges the grid's shards into $SWEEP/grid-report; if that leaves a
# refinement pending, it submits the refinement's array and itself again, as phase 2,
# after it. Phase 2 merges the grid's and the refinement's shards into $SWEEP/report.
#SBATCH --job-name=arm26-merge
set -euo pipefail
: "${ARM26:?}" "${SWEEP:?}" "${N:?}" "${MERGE_SCRIPT:?}"
PHASE="${PHASE:-1}"
if [ "${COMMAND:-explore}" = sensitivity ]; then
    "$ARM26" sensitivity --merge "$SWEEP/grid" --out "$SWEEP/report"
elif [ "$PHASE" = 1 ]; then
    "$ARM26" explore --merge "$SWEEP/grid" --out "$SWEEP/grid-report"
    refine="$SWEEP/grid-report/explore_refine_plan.jsonl"
    if [ ! -e "$refine" ]; then
        # no refinement (--refine 0): the grid's report is the result
        rm -rf "$SWEEP/report" && cp -r "$SWEEP/grid-report" "$SWEEP/report"
        exit 0
    fi
    cp "$refine" "$SWEEP/refine.plan.jsonl"
    # the refinement is small (tens of settings): fewer tasks
    M=$(( $(wc -l < "$SWEEP/refine.plan.jsonl") - 1 ))
    M=$(( M < N ? M : N ))
    array=$(sbatch --parsable --job-name=arm26-refine --array="1-$M" \
        --cpus-per-task="${CPUS:-4}" --time="${TIME:-01:00:00}" \
        --output="$SWEEP/logs/refine-%a.log" \
        --export=ALL,RAYON_NUM_THREADS="${CPUS:-4}" \
        --wrap="'$ARM26' evaluate --plan '$SWEEP/refine.plan.jsonl' --shard \$SLURM_ARRAY_TASK_ID/$M --out '$SWEEP/refine'")
    sbatch --job-name=arm26-merge --dependency="afterok:$array" \
        --cpus-per-task=1 --time=00:30:00 --output="$SWEEP/logs/merge-final.log" \
        --export=ALL,PHASE=2 "$MERGE_SCRIPT"
else
    "$ARM26" explore --merge "$SWEEP/grid" "$SWEEP/refine" --out "$SWEEP/report"
fi
