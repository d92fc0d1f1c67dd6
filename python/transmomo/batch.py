"""Retarget a motion library: every source onto every target (or the pairs of a CSV), in a
thread pool sharing one model, or over a Ray cluster with one actor per worker.

    python -m transmomo.batch --sources DIR --targets DIR --out DIR \\
        [--pairs pairs.csv] [--size WxH | --source-size WxH --target-size WxH] \\
        [--units official|source|target] [--reading plain|recommended|...] \\
        [--model M.safetensors] [--threads N] \\
        [--ray ADDRESS|local] [--shard 16]

Inputs are `(15, 2, T)` .npy files; each result is `OUT/<source>__<target>.npy`. A result
that exists already is skipped (the run resumes), a failing pair is listed at the end
without stopping the others, and the exit code is 1 if any failed. With `--ray`, the pairs
are cut into shards of `--shard` pairs; each Ray actor loads the model once and retargets
its shards, writing the same files (results are bit-identical to a serial run: the same
library computes each pair alone).
"""
import argparse
import concurrent.futures
import csv
import os
import sys
import threading
import time

import numpy as np


def _size(v):
    w, h = v.lower().split("x")
    return float(w), float(h)


def plan(sources, targets, out, pairs_csv=None):
    """[(source path, target path, output path)] still to do, and the number already done."""
    srcs = {os.path.splitext(f)[0]: os.path.join(sources, f) for f in sorted(os.listdir(sources)) if f.endswith(".npy")}
    tgts = {os.path.splitext(f)[0]: os.path.join(targets, f) for f in sorted(os.listdir(targets)) if f.endswith(".npy")}
    if pairs_csv:
        with open(pairs_csv) as f:
            names = [(r[0].strip(), r[1].strip()) for r in csv.reader(f) if r and not r[0].startswith("#")]
        for s, t in names:
            if s not in srcs or t not in tgts:
                raise SystemExit(f"{pairs_csv}: no such source or target: {s}, {t}")
    else:
        names = [(s, t) for s in srcs for t in tgts]
    todo, done = [], 0
    for s, t in names:
        o = os.path.join(out, f"{s}__{t}.npy")
        if os.path.exists(o):
            done += 1
        else:
            todo.append((srcs[s], tgts[t], o))
    return todo, done


# np.load parses each header with ast.literal_eval, which CPython (3.11, and other versions
# before the fix of python/cpython#106905) can fail spuriously in threads with "AST
# constructor recursion depth mismatch": the readers take turns. The retargeting itself
# (the GIL released) still runs in parallel.
_LOAD = threading.Lock()


def _load(path):
    with _LOAD:
        return np.load(path)


def run_pair(model, job, opts):
    """Retargets one pair and writes its result atomically (a crash leaves no half file)."""
    src, tgt, out = job
    r = model.retarget(_load(src), _load(tgt), **opts)
    tmp = out + ".part.npy"
    np.save(tmp, r)
    os.replace(tmp, out)
    return out


def _progress(done, total, failed, start):
    rate = done / max(time.time() - start, 1e-9)
    sys.stderr.write(f"\r{done}/{total} pairs, {len(failed)} failed, {rate:.1f} pairs/s")
    sys.stderr.flush()


def run_local(model_path, jobs, opts, threads):
    import transmomo

    model = transmomo.Model(model_path)
    failed, start = [], time.time()
    with concurrent.futures.ThreadPoolExecutor(max_workers=threads) as pool:
        futs = {pool.submit(run_pair, model, j, opts): j for j in jobs}
        for i, f in enumerate(concurrent.futures.as_completed(futs), 1):
            try:
                f.result()
            except Exception as e:  # listed at the end, the others go on
                failed.append((futs[f], e))
            _progress(i, len(jobs), failed, start)
    sys.stderr.write("\n")
    return failed


def run_ray(model_path, jobs, opts, address, shard, workers=None):
    import ray

    if not ray.is_initialized():
        if address == "local":
            ray.init(num_cpus=workers or os.cpu_count(), include_dashboard=False)
        else:
            ray.init(address=address)

    @ray.remote
    class Worker:
        def __init__(self, path):
            import transmomo

            self.model = transmomo.Model(path)

        def run(self, shard_jobs):
            # The installed module's run_pair, imported here: run as `python -m
            # transmomo.batch` this module is __main__, which Ray would pickle by value,
            # its reader lock (_LOAD) with it, and a lock does not pickle.
            from transmomo.batch import run_pair as run_one

            out = []
            for j in shard_jobs:
                try:
                    run_one(self.model, j, opts)
                    out.append((j, None))
                except Exception as e:
                    out.append((j, repr(e)))
            return out

    n = max(1, int(workers or ray.available_resources().get("CPU", 1)))
    actors = [Worker.remote(model_path) for _ in range(n)]
    shards = [jobs[i:i + shard] for i in range(0, len(jobs), shard)]
    pending = [actors[i % n].run.remote(s) for i, s in enumerate(shards)]
    failed, done, start = [], 0, time.time()
    while pending:
        ready, pending = ray.wait(pending, num_returns=1)
        for j, err in ray.get(ready[0]):
            done += 1
            if err:
                failed.append((j, err))
        _progress(done, len(jobs), failed, start)
    sys.stderr.write("\n")
    return failed


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--sources", required=True)
    p.add_argument("--targets", required=True)
    p.add_argument("--out", required=True)
    p.add_argument("--pairs", help="CSV of source,target names (file names without .npy)")
    p.add_argument("--model", help="weights (default: the bundled demo model)")
    p.add_argument("--size", type=_size, help="frame size of every clip, WxH")
    p.add_argument("--source-size", type=_size)
    p.add_argument("--target-size", type=_size)
    p.add_argument("--units", default="official", choices=["official", "source", "target"])
    p.add_argument("--reading", default="plain", help="how the network reads each source, as the CLI's "
                   "--reading: plain (one run, the default), recommended, or parts joined by +")
    p.add_argument("--threads", type=int, default=os.cpu_count() or 1)
    p.add_argument("--ray", metavar="ADDRESS", help="run on Ray: a cluster address, or 'local'")
    p.add_argument("--shard", type=int, default=16, help="pairs per Ray task")
    a = p.parse_args(argv)
    os.makedirs(a.out, exist_ok=True)
    jobs, done = plan(a.sources, a.targets, a.out, a.pairs)
    opts = {"source_size": a.source_size or a.size, "target_size": a.target_size or a.size, "units": a.units,
            "reading": a.reading}
    sys.stderr.write(f"{len(jobs)} pairs to do, {done} already done\n")
    if not jobs:
        return 0
    if a.ray:
        failed = run_ray(a.model, jobs, opts, a.ray, a.shard)
    else:
        failed = run_local(a.model, jobs, opts, a.threads)
    for (src, tgt, _), e in failed:
        sys.stderr.write(f"failed: {os.path.basename(src)} onto {os.path.basename(tgt)}: {e}\n")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
