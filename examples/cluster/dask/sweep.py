"""An `arm26` sweep on Dask: one `arm26 evaluate` subprocess per shard, then the merge.

    python examples/cluster/dask/sweep.py --arm26 target/release/arm26 --work target/dask \
        --shards 8 --workers 2 -- --quick

makes the plan (`arm26 explore --plan`, with the options after `--`), submits every shard
of it to the cluster as a task running `arm26 evaluate --shard K/N` (each task a separate
process; a failed task is retried by Dask and resumes from the settings it finished),
merges the grid (`arm26 explore --merge`), runs the refinement's shards the same way and
merges both into <work>/report. With `--sensitivity` it runs `arm26 sensitivity` instead
(one phase; `-- --sobol --quick` for the Sobol indices).

The cluster is a LocalCluster with --workers processes of one thread each; each thread
runs one shard at a time with --threads rayon threads (RAYON_NUM_THREADS). On SLURM
(`pip install dask-jobqueue`), swap the `return LocalCluster(...)` line of `make_cluster`
for the commented SLURMCluster line below it (25 jobs of 4 cores, one shard per core);
nothing else changes. Needs `pip install "dask[distributed]"`.
"""

import argparse
import os
import subprocess
import sys
from pathlib import Path

from dask.distributed import Client, LocalCluster, as_completed

try:  # only for the SLURM line of make_cluster
    from dask_jobqueue import SLURMCluster
except ImportError:
    SLURMCluster = None


def make_cluster(workers: int):
    return LocalCluster(n_workers=workers, threads_per_worker=1, processes=True)
    # return SLURMCluster(cores=4, processes=1, memory="8GB", walltime="01:00:00", n_workers=25)


def evaluate(arm26: str, plan: str, shard: str, out: str, threads: int) -> str:
    """One shard in its own process; raises (and Dask retries) if it fails."""
    env = dict(os.environ, RAYON_NUM_THREADS=str(threads))
    r = subprocess.run(
        [arm26, "evaluate", "--plan", plan, "--shard", shard, "--out", out],
        capture_output=True,
        text=True,
        env=env,
    )
    if r.returncode != 0:
        raise RuntimeError(f"arm26 evaluate --shard {shard} failed:\n{r.stderr}")
    return r.stdout.strip()


def run_shards(client: Client, a, plan: Path, out: Path, n: int) -> None:
    futures = [
        client.submit(
            evaluate, a.arm26, str(plan), f"{k}/{n}", str(out), a.threads,
            key=f"evaluate-{plan.name}-{k}-of-{n}", retries=2, pure=False,
        )
        for k in range(1, n + 1)
    ]
    for f in as_completed(futures):
        print(f.result(), flush=True)


def arm26(a, *args: str) -> None:
    subprocess.run([a.arm26, *args], check=True)


def main() -> int:
    p = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    p.add_argument("--arm26", default="target/release/arm26")
    p.add_argument("--work", default="target/dask")
    p.add_argument("--shards", type=int, default=8)
    p.add_argument("--workers", type=int, default=2)
    p.add_argument("--threads", type=int, default=1, help="rayon threads per shard")
    p.add_argument("--sensitivity", action="store_true")
    p.add_argument("options", nargs="*", help="options of explore/sensitivity, after --")
    a = p.parse_args()
    a.arm26 = str(Path(a.arm26).resolve())
    work = Path(a.work).resolve()
    work.mkdir(parents=True, exist_ok=True)
    command = "sensitivity" if a.sensitivity else "explore"
    plan = work / "plan.jsonl"
    arm26(a, command, "--plan", str(plan), *a.options)
    with make_cluster(a.workers) as cluster, Client(cluster) as client:
        print(f"dask: {client.dashboard_link}", flush=True)
        run_shards(client, a, plan, work / "shards", a.shards)
        if a.sensitivity:
            arm26(a, command, "--merge", str(work / "shards"), "--out", str(work / "report"))
            return 0
        arm26(a, "explore", "--merge", str(work / "shards"), "--out", str(work / "grid-report"))
        refine = work / "grid-report" / "explore_refine_plan.jsonl"
        if not refine.exists():
            arm26(a, "explore", "--merge", str(work / "shards"), "--out", str(work / "report"))
            return 0
        settings = sum(1 for _ in refine.open()) - 1
        run_shards(client, a, refine, work / "refine", max(1, min(a.shards, settings)))
    arm26(a, "explore", "--merge", str(work / "shards"), str(work / "refine"),
          "--out", str(work / "report"))
    return 0


if __name__ == "__main__":
    sys.exit(main())
