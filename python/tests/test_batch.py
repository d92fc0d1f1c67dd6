"""transmomo.batch: serial, threads and Ray give the same files; resumable; failures listed."""
import os
import time

import numpy as np
import pytest

from transmomo import batch

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def library(tmp_path):
    clean = np.load(os.path.join(ROOT, "fixtures", "eval", "clean.npy"))  # (clips, skels, 15, 2, 64)
    src, tgt = tmp_path / "sources", tmp_path / "targets"
    src.mkdir()
    tgt.mkdir()
    for a in range(3):
        np.save(src / f"clip{a}.npy", clean[a, 0])
    for q in range(2):
        np.save(tgt / f"actor{q}.npy", clean[4, q + 1])
    return str(src), str(tgt)


def outputs(d):
    return {f: np.load(os.path.join(d, f)) for f in sorted(os.listdir(d)) if f.endswith(".npy")}


def test_serial_threads_resume_and_failures(tmp_path, capsys):
    src, tgt = library(tmp_path)
    a, b = str(tmp_path / "serial"), str(tmp_path / "threads")
    assert batch.main(["--sources", src, "--targets", tgt, "--out", a, "--size", "1920x1080", "--threads", "1"]) == 0
    assert batch.main(["--sources", src, "--targets", tgt, "--out", b, "--size", "1920x1080", "--threads", "2"]) == 0
    sa, sb = outputs(a), outputs(b)
    assert len(sa) == 6 and sa.keys() == sb.keys()
    for k in sa:
        np.testing.assert_array_equal(sa[k], sb[k])
    # Resumable: nothing left to do.
    capsys.readouterr()
    assert batch.main(["--sources", src, "--targets", tgt, "--out", a, "--size", "1920x1080"]) == 0
    assert "0 pairs to do, 6 already done" in capsys.readouterr().err
    # A broken source fails alone, listed at the end.
    bad = np.load(os.path.join(src, "clip0.npy"))
    bad[0, 0, 3] = np.nan
    np.save(os.path.join(src, "broken.npy"), bad)
    assert batch.main(["--sources", src, "--targets", tgt, "--out", a, "--size", "1920x1080"]) == 1
    err = capsys.readouterr().err
    assert err.count("failed: broken.npy") == 2
    assert not any(f.startswith("broken") for f in os.listdir(a))
    # A CSV of pairs.
    csv = tmp_path / "pairs.csv"
    csv.write_text("clip1,actor0\nclip2,actor1\n")
    c = str(tmp_path / "csv")
    assert batch.main(["--sources", src, "--targets", tgt, "--out", c, "--pairs", str(csv), "--size", "1920x1080"]) == 0
    assert sorted(outputs(c)) == ["clip1__actor0.npy", "clip2__actor1.npy"]


def test_ray_shards_give_the_serial_results(tmp_path):
    ray = pytest.importorskip("ray")
    src, tgt = library(tmp_path)
    serial = str(tmp_path / "serial")
    assert batch.main(["--sources", src, "--targets", tgt, "--out", serial, "--size", "1920x1080", "--threads", "1"]) == 0
    jobs, _ = batch.plan(src, tgt, str(tmp_path / "ray"))
    os.makedirs(tmp_path / "ray")
    start = time.time()
    ray.init(num_cpus=1, include_dashboard=False, log_to_driver=False)
    try:
        opts = {"source_size": (1920, 1080), "target_size": (1920, 1080), "units": "official"}
        failed = batch.run_ray(None, jobs, opts, "local", shard=2, workers=1)
    finally:
        ray.shutdown()
    assert not failed
    assert time.time() - start < 300
    s, r = outputs(serial), outputs(str(tmp_path / "ray"))
    assert s.keys() == r.keys() and len(r) == 6
    for k in s:
        np.testing.assert_array_equal(s[k], r[k])


def test_the_readmes_ray_command_runs_as_a_module(tmp_path):
    """`python -m transmomo.batch ... --ray local`, as the README gives it: run as __main__
    (which Ray pickles by value), not through batch.main."""
    pytest.importorskip("ray")
    import subprocess
    import sys

    src, tgt = library(tmp_path)
    out, serial = str(tmp_path / "ray"), str(tmp_path / "serial")
    assert batch.main(["--sources", src, "--targets", tgt, "--out", serial, "--size", "1920x1080", "--threads", "1"]) == 0
    env = dict(os.environ, RAY_DEDUP_LOGS="0")
    r = subprocess.run([sys.executable, "-m", "transmomo.batch", "--sources", src, "--targets", tgt, "--out", out,
                        "--size", "1920x1080", "--ray", "local", "--shard", "3"], capture_output=True, text=True,
                       timeout=600, env=env)
    assert r.returncode == 0, r.stderr[-3000:]
    s, o = outputs(serial), outputs(out)
    assert s.keys() == o.keys() and len(o) == 6
    for k in s:
        np.testing.assert_array_equal(s[k], o[k])
