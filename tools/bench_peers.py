#!/usr/bin/env python3
"""Time libtransmomo against PyTorch (eager and TorchScript), ONNX Runtime and tract, in one
run on one machine: same weights (fixtures/official_f16.safetensors, widened to f32), same
shapes, one thread each. One retarget = motion and view encoders on the source, body
encoder on the target, decoder (the official cross2d).

    pip install torch numpy safetensors onnx onnxruntime tract
    cargo build --release
    python tools/bench_peers.py [--frames 24,64,128,512,2048] [--batch 1] [--iters 200]

Prints a table of medians over rounds (ms) and ratios (peer / libtransmomo `retarget` on the F16
file, taken within each round, median over rounds), plus
the engine case where the target's body code is reused, the same weights from an F32 file, and
for batch > 1 `retarget_grouped`.
"""
import argparse
import json
import os
import platform
import subprocess
import sys
import tempfile
import time

import numpy as np
import torch

from transmomo_ref.net import OFFICIAL, Net

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..")


class Retarget(torch.nn.Module):
    def __init__(self, net):
        super().__init__()
        self.net = net

    def forward(self, src, tgt):
        out = self.net.cross3d(src, tgt, src)
        b, c, t = out.shape
        return out.view(b, 15, 3, t)[:, :, [0, 2]].reshape(b, 30, t)


def median_ms(fn, iters):
    for _ in range(max(3, iters // 10)):
        fn()
    ts = []
    for _ in range(iters):
        s = time.perf_counter()
        fn()
        ts.append((time.perf_counter() - s) * 1e3)
    ts.sort()
    return ts[len(ts) // 2]


def cpu_name():
    """The CPU model (the README quotes it with the numbers)."""
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("model name"):
                    return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor() or platform.machine()


def inputs(batch, frames):
    i = np.arange(batch * 30 * frames)
    x = (((i * 7919) % 1000) / 500.0 - 1.0).astype(np.float32).reshape(batch, 30, frames)
    return x


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--frames", default="24,64,128,512,2048")
    p.add_argument("--batch", type=int, default=1)
    p.add_argument("--iters", type=int, default=200)
    p.add_argument("--rounds", type=int, default=3, help="interleaved rounds; the median is reported")
    p.add_argument("--model", default=os.path.join(ROOT, "fixtures", "official_f16.safetensors"))
    a = p.parse_args()
    frames = [int(f) for f in a.frames.split(",")]
    torch.set_num_threads(1)
    torch.set_num_interop_threads(1)
    from safetensors.torch import load_file

    net = Net(OFFICIAL)
    sd = load_file(a.model)
    net.load_state_dict({k: v.float() for k, v in sd.items() if k not in ("meanpose", "stdpose")})
    net.eval()
    model = Retarget(net).eval()

    exe = os.path.join(ROOT, "target", "release", "transmomo")

    def ours(t, model, f32_file):
        out = subprocess.run([exe, "bench", "--model", model, "--frames", str(t), "--batch", str(a.batch),
                              "--iters", str(a.iters)], check=True, capture_output=True, text=True).stdout
        got = {}
        for line in out.splitlines():
            r = json.loads(line)
            if f32_file:
                key = {"retarget": "f32 file"}.get(r["case"])
            else:
                key = {"retarget": "libtransmomo", "reuse_target": "reuse", "retarget_grouped": "grouped"}.get(r["case"])
            if key:
                got[key] = r["median_ms"]
        return got

    try:
        import onnxruntime as ort
    except ImportError:
        ort = None
    try:
        import tract
    except ImportError:
        tract = None

    # Every implementation is timed at each T in each round, interleaved, and the median of
    # the rounds is reported: the machine's speed drifts, and this keeps comparisons fair.
    samples = {}
    with tempfile.TemporaryDirectory() as tmp, torch.no_grad():
        # The same weights in an F32 file: libtransmomo then streams twice the bytes.
        from safetensors.torch import save_file
        f32_model = os.path.join(tmp, "f32.safetensors")
        with open(a.model, "rb") as f:
            header = json.loads(f.read(int.from_bytes(f.read(8), "little")))
        save_file({k: v.float().contiguous() for k, v in sd.items()}, f32_model, metadata=header.get("__metadata__"))
        runners = {}
        for t in frames:
            x = inputs(a.batch, t)
            tx = torch.from_numpy(x)
            run = {"PyTorch eager": lambda tx=tx: model(tx, tx)}
            if hasattr(torch.jit, "freeze"):  # TorchScript: gone from recent torch releases
                jit = torch.jit.freeze(torch.jit.trace(model, (tx, tx)))
                run["PyTorch JIT"] = lambda tx=tx, jit=jit: jit(tx, tx)
            path = os.path.join(tmp, f"retarget_{t}.onnx")
            torch.onnx.export(model, (tx, tx), path, input_names=["src", "tgt"], output_names=["out"],
                              opset_version=17, dynamo=False)
            if ort is not None:
                so = ort.SessionOptions()
                so.intra_op_num_threads = 1
                so.inter_op_num_threads = 1
                so.execution_mode = ort.ExecutionMode.ORT_SEQUENTIAL
                so.graph_optimization_level = ort.GraphOptimizationLevel.ORT_ENABLE_ALL
                sess = ort.InferenceSession(path, so, providers=["CPUExecutionProvider"])
                feed = {"src": x, "tgt": x}
                assert np.allclose(sess.run(None, feed)[0], model(tx, tx).numpy(), atol=1e-3), "ORT disagrees"
                run["ONNX Runtime"] = lambda sess=sess, feed=feed: sess.run(None, feed)
            if tract is not None:
                try:
                    tm = tract.onnx().load(path).into_model().into_runnable()
                    run["tract"] = lambda tm=tm, x=x: tm.run([x, x])
                except Exception as e:  # report, do not hide
                    print(f"tract failed at T={t}: {e}", file=sys.stderr)
            runners[t] = run
        for _ in range(a.rounds):
            for t in frames:
                for model_file, f32_file in ((a.model, False), (f32_model, True)):
                    for k, v in ours(t, model_file, f32_file).items():
                        samples.setdefault(t, {}).setdefault(k, []).append(v)
                for k, fn in runners[t].items():
                    samples[t].setdefault(k, []).append(median_ms(fn, a.iters))
    rows = {t: {k: float(np.median(v)) for k, v in d.items()} for t, d in samples.items()}
    # Ratios are taken within each round (peer and libtransmomo timed minutes apart at most),
    # then the median over rounds: a slow spell of the machine then moves both sides.
    ratio = {t: {k: float(np.median(np.array(v) / np.array(d["libtransmomo"]))) for k, v in d.items()}
             for t, d in samples.items()}

    peers = ["PyTorch eager", "PyTorch JIT", "tract", "ONNX Runtime"]
    print(f"# {cpu_name()}, {os.cpu_count()} cores, one thread each, batch {a.batch}, "
          f"median of {a.rounds} interleaved rounds, "
          f"{time.strftime('%Y-%m-%d')}; torch {torch.__version__}"
          + (f", onnxruntime {ort.__version__}" if ort else "") + (f", tract {tract.version()}" if tract else ""))
    grouped = any("grouped" in rows[t] for t in frames)
    print("| T | libtransmomo | " + ("grouped (16 items) | " if grouped else "") + "reused target | F32 file | "
          + " | ".join(peers) + " |")
    print("|---|---|---|---|" + ("---|" if grouped else "") + "---|" * len(peers))
    for t in frames:
        r = rows[t]
        ours = r["libtransmomo"]
        cells = []
        for k in peers:
            cells.append(f"{r[k]:.3f} ms ({ratio[t][k]:.2f}x)" if k in r else "n/a")
        g = f"{r['grouped']:.3f} ms | " if grouped else ""
        print(f"| {t} | {ours:.3f} ms | {g}{r.get('reuse', float('nan')):.3f} ms | {r.get('f32 file', float('nan')):.3f} ms | "
              + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
