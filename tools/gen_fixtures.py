#!/usr/bin/env python3
"""Write the PyTorch reference fixtures the Rust tests compare against.

    python tools/gen_fixtures.py [--out fixtures]

It builds the TransMoMo autoencoder in PyTorch (`transmomo_ref.net`: our own module code,
laid out so the state-dict names equal the official checkpoint's), initialises it from a
fixed seed, saves it as an official-style `.pt` plus `.npy` statistics, converts those with
`transmomo_ref.convert` (tools/convert_checkpoint.py), reloads the converted weights (so
f16/bf16 rounding is what both sides use), and records inputs and outputs of every
operation, computed by the references in tools/transmomo_ref/:

- `<model>.safetensors`: the weights, as the library reads them;
- `<model>_cases.safetensors`: float32 inputs and expected outputs (see `cases` below);
- `baselines_cases.safetensors`: the rule-based baselines (`transmomo_ref.baselines`);
- `hold_edges_cases.safetensors`: the pipeline with held edges (`--only hold` writes just
  this file, from the committed `official_f16` and `small_f32` weights).

Models: `official_f16` (official widths, default architecture, f16, (15, 2) statistics),
`small_f32` (other widths, kernels, pools and layer counts set through `__metadata__`),
`small_bf16` (the same network in bf16). Only CI-sized tensors are written.
"""
import argparse
import os
import sys
import tempfile

import numpy as np
import torch
from safetensors.torch import load_file, save_file

from transmomo_ref import convert
from transmomo_ref.baselines import global_norm, limb_norm, limb_norm_robust, median_filter
from transmomo_ref.learning import J, from_learning, learning_rows, to_learning
from transmomo_ref.limbs import limb_lengths_quantile, scale_limbs
from transmomo_ref.net import OFFICIAL, Net, init
from transmomo_ref.pipeline import pipeline
from transmomo_ref.view import rotate_project_torch

# The fixtures' second architecture: other widths, kernels, pools and depths, every field
# going through metadata.
SMALL = {
    "motion": {"ch": [30, 24, 16], "k": 6, "s": 2, "p": 2},
    "body": {"ch": [28, 20, 32, 40], "k": 5, "p": 1, "pool": "max", "global": "avg"},
    "view": {"ch": [28, 12, 6], "k": 7, "p": 2, "pool": "avg", "global": "max"},
    "decoder": {"ch": [62, 40, 45], "k": 5},
}
SMALL_META = {
    "motion_encoder.stride": "2", "motion_encoder.padding": "2",
    "body_encoder.padding": "1", "body_encoder.conv_pool": "max", "body_encoder.global_pool": "avg",
    "view_encoder.padding": "2", "view_encoder.conv_pool": "avg", "view_encoder.global_pool": "max",
    "decoder.padding": "2",
}


# --------------------------------------------------------------------------- skeletons
def synth_sequence(rng, frames, height, width):
    """A plausible 2D performer (15, 2, T) in pixels, y down: a proportioned body that walks,
    swings its limbs and bobs, filling about 60% of the frame height."""
    h = height * rng.uniform(0.5, 0.7)
    scale = h / 8.0 * rng.uniform(0.85, 1.15, size=8)
    hip = np.array([width * rng.uniform(0.3, 0.7), height * rng.uniform(0.5, 0.6)])
    t = np.arange(frames)
    w = rng.uniform(0.1, 0.3)
    ph = rng.uniform(0, 2 * np.pi, size=16)
    sway = lambda i, a: a * np.sin(w * t + ph[i])  # noqa: E731
    x = np.zeros((J, 2, frames))
    drift = rng.uniform(-2, 2) * t
    x[8, 0], x[8, 1] = hip[0] + drift + sway(0, 5), hip[1] + sway(1, 3)
    up = lambda j, dx, dy: (x[j, 0] + dx, x[j, 1] + dy)  # noqa: E731
    x[9, 0], x[9, 1] = up(8, -0.5 * scale[5], 0)
    x[12, 0], x[12, 1] = up(8, 0.5 * scale[5], 0)
    x[1, 0], x[1, 1] = up(8, sway(2, 4), -2.5 * scale[4])
    x[0, 0], x[0, 1] = up(1, sway(3, 3), -0.9 * scale[0])
    for side, (sh, el, wr, hp, kn, an) in enumerate([(2, 3, 4, 9, 10, 11), (5, 6, 7, 12, 13, 14)]):
        sg = -1 if side == 0 else 1
        x[sh, 0], x[sh, 1] = up(1, sg * 0.9 * scale[1], sway(4 + side, 2))
        a = 0.6 * np.sin(w * t + ph[6 + side])
        x[el, 0], x[el, 1] = up(sh, 1.3 * scale[2] * np.sin(a) * sg, 1.3 * scale[2] * np.cos(a))
        b = a + 0.5 * np.sin(w * t + ph[8 + side]) - 0.3
        x[wr, 0], x[wr, 1] = up(el, 1.1 * scale[3] * np.sin(b) * sg, 1.1 * scale[3] * np.cos(b))
        c = 0.4 * np.sin(w * t + ph[10 + side] + np.pi * side)
        x[kn, 0], x[kn, 1] = up(hp, 1.8 * scale[6] * np.sin(c), 1.8 * scale[6] * np.cos(c))
        d = c - 0.4 * np.abs(np.sin(w * t + ph[12 + side]))
        x[an, 0], x[an, 1] = up(kn, 1.7 * scale[7] * np.sin(d), 1.7 * scale[7] * np.cos(d))
    x += rng.normal(0, 0.5, size=x.shape)
    return x.astype(np.float32)


def baseline_cases(rng):
    """Rule-based baselines on sequences with detector-like outliers."""
    c = {}
    f32 = lambda a: torch.from_numpy(np.asarray(a, dtype=np.float32))  # noqa: E731
    src = synth_sequence(rng, 40, 720, 1280)
    tgt = synth_sequence(rng, 33, 720, 1280)
    for x in (src, tgt):
        for _ in range(5):
            j, t0 = rng.integers(15), rng.integers(0, x.shape[-1] - 2)
            x[j, :, t0:t0 + 2] += rng.uniform(-150, 150, size=(2, 1))
    c["src"], c["tgt"] = f32(src), f32(tgt)
    for r in (0, 1, 2, 8):
        c[f"median_r{r}"] = f32(median_filter(src, r))
    for q in (0.5, 0.9, 1.0):
        c[f"lengths_q{q}"] = f32(limb_lengths_quantile(src, q))
    c["robust_r2_q0.9"] = f32(limb_norm_robust(src, tgt, 2, 0.9))
    c["robust_r0_q1"] = f32(limb_norm_robust(src, tgt, 0, 1.0))
    c["limbnorm"] = f32(limb_norm(src, tgt))
    return c


# ------------------------------------------------------------------------- writing
def stats_from(rng):
    """Mean and std of the learning space over synthetic clips, as gen_meanpose does."""
    rows = []
    for _ in range(24):
        x = torch.from_numpy(synth_sequence(rng, 64, 720, 1280).astype(np.float64))[None]
        rows.append(learning_rows(x, torch.tensor([720.0], dtype=torch.float64))[0].numpy())
    allj = np.concatenate(rows, -1)
    return allj.mean(-1), allj.std(-1)


def build(name, cfg, dtype, meta, seed, out_dir, stats_2col):
    torch.manual_seed(seed)
    rng = np.random.default_rng(seed)
    net = Net(cfg)
    init(net, seed)
    net.eval()
    mean2, std2 = stats_from(rng)
    with tempfile.TemporaryDirectory() as tmp:
        ckpt = os.path.join(tmp, "autoencoder.pt")
        torch.save(net.state_dict(), ckpt)
        if stats_2col:
            mp, sp = mean2, std2
        else:  # (15, 3): a depth column of its own
            mp = np.stack([mean2[:, 0], mean2[:, 0] * 0.5, mean2[:, 1]], 1)
            sp = np.stack([std2[:, 0], std2[:, 0] * 0.7 + 1, std2[:, 1]], 1)
        np.save(os.path.join(tmp, "meanpose.npy"), mp)
        np.save(os.path.join(tmp, "stdpose.npy"), sp)
        path = os.path.join(out_dir, f"{name}.safetensors")
        argv = [ckpt, "--meanpose", os.path.join(tmp, "meanpose.npy"), "--stdpose",
                os.path.join(tmp, "stdpose.npy"), "--out", path, "--dtype", dtype]
        for k, v in meta.items():
            argv += ["--meta", f"{k}={v}"]
        convert.main(argv)
    # Reload what the library will read, so both sides use the same rounded weights.
    loaded = load_file(path)
    net.load_state_dict({k: v.float() for k, v in loaded.items() if k not in ("meanpose", "stdpose")})
    mean = loaded["meanpose"].double().numpy()
    std = loaded["stdpose"].double().numpy()
    return net, mean, std, rng


def cases(net, cfg, mean, std, rng, full):
    c = {}
    f32 = lambda a: torch.as_tensor(np.ascontiguousarray(a)).float().contiguous()  # noqa: E731
    T = 64
    # Learning-space batch built from real-looking skeletons.
    def learn_batch(n, frames):
        return np.stack([to_learning(synth_sequence(rng, frames, 720, 1280), 720, mean, std)[0]
                         for _ in range(n)]).astype(np.float32)

    x = learn_batch(3, T)
    xb = learn_batch(3, 40)
    xc = learn_batch(3, 56)
    tx = torch.from_numpy(x)
    with torch.no_grad():
        c["x"] = tx
        c["x_body"] = torch.from_numpy(xb)
        c["x_view"] = torch.from_numpy(xc)
        c["motion"] = net.motion(tx)
        bc, bs = net.body(tx)
        vc, vs = net.view(tx)
        c["body_code"], c["body_seq"] = bc[..., 0], bs
        c["view_code"], c["view_seq"] = vc[..., 0], vs
        # decode with codes mixed across items
        c["decode"] = net.decode(c["motion"], bc.roll(1, 0), vc.roll(2, 0))
        c["cross3d"] = net.cross3d(tx, torch.from_numpy(xb), torch.from_numpy(xc))
        rec = net.cross3d(tx, tx, tx)
        c["reconstruct3d"] = rec
        cross = net.cross3d(tx, torch.from_numpy(xb), tx)
        c["retarget"] = cross.view(3, J, 3, T)[:, :, [0, 2]].reshape(3, 30, T)
    world = np.stack([from_learning(rec[i].numpy(), 3, np.zeros(3), mean, std) for i in range(3)]).astype(np.float32)
    c["world"] = f32(world)
    ang = (0.4, 0.0, 1.2)
    c["angles"] = f32(np.array(ang))
    c["projected"] = f32(np.stack([rotate_project_torch(w, ang, True) for w in world]))
    c["rotated"] = f32(np.stack([rotate_project_torch(w, ang, False) for w in world]))

    # Raw pixel pipeline cases.
    pairs = {
        "eq64": (64, 64, 720, 1080, {}),
        "eq24": (24, 24, 1080, 480, {}),
        "eq120": (120, 120, 480, 720, {}),
        "neq_official": (100, 77, 720, 720, {"official_length": True}),
        "neq": (37, 19, 720, 1080, {}),
        "short": (5, 3, 600, 900, {}),
        "one": (1, 1, 512, 512, {}),
        "long": (200, 150, 1080, 720, {}),
        "units_source": (64, 48, 720, 1080, {"units": "source"}),
        "units_target": (64, 48, 720, 1080, {"units": "target"}),
        "view": (64, 64, 720, 1080, {"angles": (0.3, 0.0, 2.0)}),
        "view_neq_target": (45, 70, 720, 1080, {"angles": (-0.2, 0.5, -1.0), "units": "target"}),
    }
    if not full:
        pairs = {k: pairs[k] for k in ("eq64", "neq", "view", "units_target")}
    for key, (ts, tt, hs, ht, kw) in pairs.items():
        src = synth_sequence(rng, ts, hs, hs * 16 / 9)
        tgt = synth_sequence(rng, tt, ht, ht * 4 / 3)
        c[f"p_{key}_src"] = f32(src)
        c[f"p_{key}_tgt"] = f32(tgt)
        opts = [hs, ht, {"official": 0, "source": 1, "target": 2}[kw.get("units", "official")],
                int(kw.get("official_length", False)), int("angles" in kw)] + list(kw.get("angles", (0, 0, 0)))
        c[f"p_{key}_opts"] = f32(np.array(opts, dtype=np.float64))
        c[f"p_{key}_out"] = f32(pipeline(net, cfg, mean, std, src, tgt, hs, ht, **kw))
        if "angles" not in kw:
            c[f"p_{key}_out3d"] = f32(pipeline(net, cfg, mean, std, src, tgt, hs, ht, joints3d=True, **kw))

    # Preprocessing, limb scaling and the limb-normalisation baseline.
    raw = synth_sequence(rng, 30, 720, 1280)
    learn, start = to_learning(raw, 720, mean, std)
    c["pre_raw"], c["pre_learn"], c["pre_start"] = f32(raw), f32(learn), f32(start)
    s = rng.uniform(0.5, 2.0, size=8)
    c["limb_g"], c["limb_s"] = f32(np.array([1.3])), f32(s)
    c["limb_out"] = f32(scale_limbs(raw, 1.3, s))
    other = synth_sequence(rng, 25, 720, 1280)
    c["limbnorm_tgt"], c["limbnorm_out"] = f32(other), f32(limb_norm(raw, other))
    c["globalnorm_out"] = f32(global_norm(raw, other))
    return c


def hold_cases(out_dir):
    """Pipeline cases with held edges on the committed fixture models (their weights as the
    library reads them): `<model>/<key>_{src,tgt,opts,out[,out3d]}`, opts as the `p_*` cases'."""
    c = {}
    rng = np.random.default_rng(17)
    for name, cfg in [("official_f16", OFFICIAL), ("small_f32", SMALL)]:
        loaded = load_file(os.path.join(out_dir, f"{name}.safetensors"))
        net = Net(cfg)
        net.load_state_dict({k: v.float() for k, v in loaded.items() if k not in ("meanpose", "stdpose")})
        net.eval()
        mean, std = loaded["meanpose"].double().numpy(), loaded["stdpose"].double().numpy()
        for key, (ts, tt, hs, ht, kw) in {
            "neq": (61, 40, 720, 1080, {"units": "source"}),
            "short": (9, 30, 600, 900, {}),
            "view": (64, 64, 720, 1080, {"angles": (0.3, 0.0, 2.0), "units": "target"}),
        }.items():
            src = synth_sequence(rng, ts, hs, hs * 16 / 9)
            tgt = synth_sequence(rng, tt, ht, ht * 4 / 3)
            k = f"{name}/{key}"
            c[f"{k}_src"], c[f"{k}_tgt"] = torch.from_numpy(src).float(), torch.from_numpy(tgt).float()
            opts = [hs, ht, {"official": 0, "source": 1, "target": 2}[kw.get("units", "official")], 0,
                    int("angles" in kw)] + list(kw.get("angles", (0, 0, 0)))
            c[f"{k}_opts"] = torch.tensor(opts, dtype=torch.float32)
            c[f"{k}_out"] = torch.from_numpy(pipeline(net, cfg, mean, std, src, tgt, hs, ht, hold_edges=True, **kw))
            if "angles" not in kw:
                c[f"{k}_out3d"] = torch.from_numpy(
                    pipeline(net, cfg, mean, std, src, tgt, hs, ht, joints3d=True, hold_edges=True, **kw))
    save_file({k: v.contiguous() for k, v in c.items()}, os.path.join(out_dir, "hold_edges_cases.safetensors"),
              metadata={"generator": "tools/gen_fixtures.py --only hold", "torch": torch.__version__})


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--out", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "fixtures"))
    p.add_argument("--only", choices=["all", "baselines", "hold"], default="all")
    a = p.parse_args()
    os.makedirs(a.out, exist_ok=True)
    torch.set_num_threads(1)
    if a.only == "hold":
        hold_cases(a.out)
        return
    save_file({k: v.contiguous() for k, v in baseline_cases(np.random.default_rng(11)).items()},
              os.path.join(a.out, "baselines_cases.safetensors"), metadata={"generator": "tools/gen_fixtures.py"})
    if a.only == "baselines":
        return
    for name, cfg, dtype, meta, seed, two, full in [
        ("official_f16", OFFICIAL, "f16", {}, 1, True, True),
        ("small_f32", SMALL, "f32", SMALL_META, 2, False, True),
        ("small_bf16", SMALL, "bf16", SMALL_META, 3, False, False),
    ]:
        net, mean, std, rng = build(name, cfg, dtype, meta, seed, a.out, two)
        c = cases(net, cfg, mean, std, rng, full)
        save_file({k: v.float().contiguous() for k, v in c.items()}, os.path.join(a.out, f"{name}_cases.safetensors"),
                  metadata={"generator": "tools/gen_fixtures.py", "torch": torch.__version__})
        print(f"{name}: {len(c)} tensors", file=sys.stderr)
    hold_cases(a.out)
    # The README's example performers are real motion: tools/motion/make_data.py.


if __name__ == "__main__":
    main()
