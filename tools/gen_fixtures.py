#!/usr/bin/env python3
"""Write the PyTorch reference fixtures the Rust tests compare against.

    python tools/gen_fixtures.py [--out fixtures]

It builds the TransMoMo autoencoder in PyTorch (our own module code, laid out so the
state-dict names equal the official checkpoint's), initialises it from a fixed seed, saves
it as an official-style `.pt` plus `.npy` statistics, converts those with
`convert_checkpoint.py`, reloads the converted weights (so f16/bf16 rounding is what both
sides use), and records inputs and outputs of every operation:

- `<model>.safetensors`: the weights, as the library reads them;
- `<model>_cases.safetensors`: float32 inputs and expected outputs (see `CASES` below).

Models: `official_f16` (official widths, default architecture, f16, (15, 2) statistics),
`small_f32` (other widths, kernels, pools and layer counts set through `__metadata__`),
`small_bf16` (the same network in bf16). Only CI-sized tensors are written.
"""
import argparse
import math
import os
import sys
import tempfile

import numpy as np
import torch
import torch.nn as nn
import torch.nn.functional as F
from safetensors.torch import load_file, save_file

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import convert_checkpoint  # noqa: E402

J = 15
SLOPE = 0.2


# ----------------------------------------------------------------------------- network
class Encoder(nn.Module):
    """Reflection-padded conv stack; module order gives `model.{1,4,7}` (no pool) or
    `model.{1,5,9}` (pool) as in the official checkpoint."""

    def __init__(self, channels, kernel, stride, pad, pool):
        super().__init__()
        mods = []
        for cin, cout in zip(channels[:-1], channels[1:]):
            mods += [nn.ReflectionPad1d(pad), nn.Conv1d(cin, cout, kernel, stride=stride), nn.LeakyReLU(SLOPE)]
            if pool == "avg":
                mods.append(nn.AvgPool1d(2, 2))
            elif pool == "max":
                mods.append(nn.MaxPool1d(2, 2))
        self.cin = channels[0]
        self.model = nn.Sequential(*mods)

    def forward(self, x):
        return self.model(x[:, : self.cin])


class Decoder(nn.Module):
    """Upsample, pad, conv, [dropout for the first two], [lrelu unless last]."""

    def __init__(self, channels, kernel):
        super().__init__()
        mods = []
        n = len(channels) - 1
        for i, (cin, cout) in enumerate(zip(channels[:-1], channels[1:])):
            mods += [nn.Upsample(scale_factor=2, mode="nearest"), nn.ReflectionPad1d((kernel - 1) // 2),
                     nn.Conv1d(cin, cout, kernel)]
            if i < 2:
                mods.append(nn.Dropout(0.2))
            if i != n - 1:
                mods.append(nn.LeakyReLU(SLOPE))
        self.model = nn.Sequential(*mods)

    def forward(self, x):
        return self.model(x)


class Net(nn.Module):
    def __init__(self, cfg):
        super().__init__()
        self.cfg = cfg
        m, b, v, d = cfg["motion"], cfg["body"], cfg["view"], cfg["decoder"]
        self.motion_encoder = Encoder(m["ch"], m["k"], m["s"], m["p"], None)
        self.body_encoder = Encoder(b["ch"], b["k"], 1, b["p"], b["pool"])
        self.view_encoder = Encoder(v["ch"], v["k"], 1, v["p"], v["pool"])
        self.decoder = Decoder(d["ch"], d["k"])

    def motion(self, x):
        return self.motion_encoder(x)

    def pooled(self, enc, glob, x):
        seq = enc(x)
        code = seq.mean(-1, keepdim=True) if glob == "avg" else seq.amax(-1, keepdim=True)
        return code, seq

    def body(self, x):
        return self.pooled(self.body_encoder, self.cfg["body"]["global"], x)

    def view(self, x):
        return self.pooled(self.view_encoder, self.cfg["view"]["global"], x)

    def decode(self, m, b, v):
        L = m.shape[-1]
        return self.decoder(torch.cat([m, b.expand(-1, -1, L), v.expand(-1, -1, L)], 1))

    def cross3d(self, a, b, c):
        return self.decode(self.motion(a), self.body(b)[0], self.view(c)[0])


OFFICIAL = {
    "motion": {"ch": [30, 64, 128, 128], "k": 8, "s": 2, "p": 3},
    "body": {"ch": [28, 64, 128, 256], "k": 7, "p": 2, "pool": "avg", "global": "avg"},
    "view": {"ch": [28, 64, 32, 8], "k": 7, "p": 2, "pool": "max", "global": "max"},
    "decoder": {"ch": [392, 256, 128, 45], "k": 7},
}
# Other widths, kernels, pools and depths: every architecture field goes through metadata.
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


def init(net, seed):
    g = torch.Generator().manual_seed(seed)
    for mod in net.modules():
        if isinstance(mod, nn.Conv1d):
            fan_in = mod.in_channels * mod.kernel_size[0]
            with torch.no_grad():
                mod.weight.copy_(torch.randn(mod.weight.shape, generator=g) * math.sqrt(2.0 / fan_in))
                mod.bias.copy_((torch.rand(mod.bias.shape, generator=g) - 0.5) * 0.2)


def valid_len(enc_cfg, pooled, t):
    """Output length of an encoder for input t, or None (pad >= input or empty output)."""
    for _ in enc_cfg["ch"][1:]:
        k, p, s = enc_cfg["k"], enc_cfg["p"], enc_cfg.get("s", 1)
        if p >= t or t + 2 * p < k:
            return None
        t = (t + 2 * p - k) // s + 1
        if pooled:
            t //= 2
        if t == 0:
            return None
    return t


def decoder_len(cfg, lm):
    k = cfg["decoder"]["k"]
    p = (k - 1) // 2
    for _ in cfg["decoder"]["ch"][1:]:
        u = 2 * lm
        if p >= u or u + 2 * p < k:
            return None
        lm = u + 2 * p - k + 1
    return lm


def motion_ok(cfg, t):
    lm = valid_len(cfg["motion"], False, t)
    return lm is not None and decoder_len(cfg, lm) == t


def min_len(cfg, part):
    return next(t for t in range(1, 10000) if valid_len(cfg[part], True, t) is not None)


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


# ------------------------------------------------------------ learning space (float64)
def to_learning(raw, unit, mean, std):
    """SPEC.md learning space: returns (30, T) float64 and the frame-0 hip."""
    m = raw.astype(np.float64) * unit
    m[1] = (m[2] + m[5]) / 2
    m[8] = (m[9] + m[12]) / 2
    start = m[8, :, 0].copy()
    local = m - m[8:9]
    vel = np.zeros_like(m[8])
    vel[:, 1:] = m[8, :, 1:] - m[8, :, :-1]
    rows = np.concatenate([local[:8], local[9:], vel[None]], 0)
    rows = (rows - mean[:, [0, 2], None]) / std[:, [0, 2], None]
    return rows.reshape(30, -1), start


def from_learning(learn, dims, start, mean, std):
    """Inverse: (15*dims, T) -> (15, dims, T) with the hip track start + cumsum(v)."""
    T = learn.shape[-1]
    cols = [0, 2] if dims == 2 else [0, 1, 2]
    v = learn.astype(np.float64).reshape(J, dims, T) * std[:, cols, None] + mean[:, cols, None]
    hip = np.asarray(start, dtype=np.float64).reshape(dims, 1) + np.cumsum(v[-1], axis=-1)
    out = np.zeros((J, dims, T))
    out[:8] = v[:8]
    out[9:] = v[8:14]
    return out + hip[None]


def body_basis(x3):
    """x3: (15, 3, T) float64 -> basis with columns x, y, z (official get_body_basis)."""
    h = ((x3[2] - x3[5] + x3[9] - x3[12]) / 2).mean(-1)
    h /= np.linalg.norm(h)
    z = np.array([0.0, 0.0, 1.0])
    y = np.cross(h, z)
    y /= np.linalg.norm(y)
    xa = np.cross(y, z)
    return np.stack([xa, y, z], axis=1)


def rotate(basis, angles):
    ax, _, az = angles
    a = basis[0]
    cpm = np.array([[0, -a[2], a[1]], [a[2], 0, -a[0]], [-a[1], a[0], 0]])
    rx = math.cos(ax) * np.eye(3) + math.sin(ax) * cpm + (1 - math.cos(ax)) * np.outer(a, a)
    rz = np.array([[math.cos(az), math.sin(az), 0], [-math.sin(az), math.cos(az), 0], [0, 0, 1]])
    return basis @ rx.T @ rz


def rotate_project_torch(x3, angles, project):
    """The same in float32 torch ops, one sequence at a time (B=1): the reference the
    official rotate_and_maybe_project_world computes without its batch-of-3 defect."""
    b = torch.from_numpy(rotate(body_basis(x3.astype(np.float64)), angles)).float()
    rows = b[[0, 2]] if project else b
    return torch.einsum("rc,jct->jrt", rows, torch.from_numpy(x3).float()).numpy()


def limbs_of(x):
    pairs = [(0, 1), (2, 1), (3, 2), (4, 3), (5, 1), (6, 5), (7, 6), (1, 8), (9, 8), (10, 9), (11, 10),
             (12, 8), (13, 12), (14, 13)]
    return pairs, np.stack([x[c] - x[p] for c, p in pairs])


COEF = [0, 1, 2, 3, 1, 2, 3, 4, 5, 6, 7, 5, 6, 7]
BELOW = [[0], [2, 3, 4], [3, 4], [4], [5, 6, 7], [6, 7], [7], [0, 1, 2, 3, 4, 5, 6, 7], [9, 10, 11], [10, 11],
         [11], [12, 13, 14], [13, 14], [14]]


def scale_limbs(x, g, s):
    x = x.astype(np.float64)
    _, limbs = limbs_of(x)
    out = x.copy()
    for l in [7, 1, 4, 2, 5, 3, 6, 0, 8, 11, 9, 12, 10, 13]:
        out[BELOW[l]] += limbs[l] * g * s[COEF[l]] - limbs[l]
    return out


def limb_lengths(x):
    _, limbs = limbs_of(x.astype(np.float64))
    longest = np.linalg.norm(limbs, axis=1).max(-1)
    out = np.zeros(8)
    for l, c in enumerate(COEF):
        out[c] = max(out[c], longest[l])
    return out


def global_norm(xa, xb):
    """Everybody-Dance-Now global transform (official lib/util/global_norm.py semantics):
    mean poses over time; vertical scale = ratio of nose-to-mid-ankle heights; the source's
    base point (box centre x, lowest y) moved onto the target's. x is not scaled."""
    xa, xb = xa.astype(np.float64), xb.astype(np.float64)
    ma, mb = xa.mean(-1), xb.mean(-1)
    height = lambda p: np.linalg.norm((p[14] + p[11]) / 2 - p[0])  # noqa: E731
    base = lambda p: np.array([(p[:, 0].min() + p[:, 0].max()) / 2, p[:, 1].max()])  # noqa: E731
    k = np.array([1.0, height(mb) / height(ma)])
    return (xa - base(ma)[None, :, None]) * k[None, :, None] + base(mb)[None, :, None]


def limb_norm(xa, xb):
    la, lb = limb_lengths(xa), limb_lengths(xb)
    return scale_limbs(xa, 1.0, lb / np.maximum(la, 1e-3))


def median_filter(x, radius):
    """Per-coordinate temporal median over windows of 2r+1 frames, shrunk at the ends."""
    T = x.shape[-1]
    out = np.empty(x.shape, dtype=np.float64)
    for t in range(T):
        out[..., t] = np.median(x[..., max(t - radius, 0):t + radius + 1].astype(np.float64), axis=-1)
    return out


def limb_lengths_quantile(x, q):
    """Each limb's length at rank ceil(q*T) over frames; left/right paired by max."""
    _, limbs = limbs_of(x.astype(np.float64))
    lens = np.sort(np.linalg.norm(limbs, axis=1), axis=-1)
    T = x.shape[-1]
    k = min(max(int(math.ceil(q * T)), 1), T) - 1
    out = np.zeros(8)
    for l, c in enumerate(COEF):
        out[c] = max(out[c], lens[l, k])
    return out


def limb_norm_robust(xa, xb, radius, q):
    fa, fb = median_filter(xa, radius), median_filter(xb, radius)
    la, lb = limb_lengths_quantile(fa, q), limb_lengths_quantile(fb, q)
    return scale_limbs(fa, 1.0, lb / np.maximum(la, 1e-3))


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


# --------------------------------------------------------------------- the pipeline
def mirror(x, n):
    """(C, T) -> (C, n) by reflection without repeating the edge (ReflectionPad1d style)."""
    T = x.shape[-1]
    if T == 1:
        return np.repeat(x, n, axis=-1)
    p = 2 * (T - 1)
    idx = [(t % p) if (t % p) < T else p - (t % p) for t in range(n)]
    return x[:, idx]


def pipeline(net, cfg, mean, std, src, tgt, hs, ht, units="official", angles=None, official_length=False):
    ts, tt = src.shape[-1], tgt.shape[-1]
    if official_length:
        ts = tt = 8 * (min(ts, tt, 120) // 8)
        src, tgt = src[..., :ts], tgt[..., :tt]
    su, tu = 512.0 / hs, 512.0 / ht
    ls, start = to_learning(src, su, mean, std)
    lt, tstart = to_learning(tgt, tu, mean, std)
    tm = next(t for t in range(ts, ts + 4096) if motion_ok(cfg, t))
    tv, tb = max(ts, min_len(cfg, "view")), max(tt, min_len(cfg, "body"))
    f = lambda a: torch.from_numpy(a[None]).float()  # noqa: E731
    with torch.no_grad():
        dec = net.cross3d(f(mirror(ls, tm)), f(mirror(lt, tb)), f(mirror(ls, tv)))[0].numpy()[:, :ts]
    if angles is None:
        d2 = dec.reshape(J, 3, ts)[:, [0, 2]].reshape(30, ts)
        out = from_learning(d2, 2, start, mean, std)
    else:
        world = from_learning(dec, 3, np.zeros(3), mean, std).astype(np.float32)
        out = rotate_project_torch(world, angles, True).astype(np.float64)
        v0 = dec.reshape(J, 3, ts)[14, [0, 2], 0] * std[14, [0, 2]] + mean[14, [0, 2]]
        out += (start + v0 - out[8, :, 0])[None, :, None]
    if units == "source":
        out = out / su
    elif units == "target":
        out = (out - out[8:9, :, :1]) / tu + (tstart / tu)[None, :, None]
    return out.astype(np.float32)


# ------------------------------------------------------------------------- writing
def stats_from(rng, cfg_units):
    """Mean and std of the learning space over synthetic clips, as gen_meanpose does."""
    rows = []
    for _ in range(24):
        x = synth_sequence(rng, 64, 720, 1280)
        m = x.astype(np.float64) * (512 / 720)
        m[1] = (m[2] + m[5]) / 2
        m[8] = (m[9] + m[12]) / 2
        local = m - m[8:9]
        vel = np.zeros_like(m[8])
        vel[:, 1:] = m[8, :, 1:] - m[8, :, :-1]
        rows.append(np.concatenate([local[:8], local[9:], vel[None]], 0))
    allj = np.concatenate(rows, -1)
    return allj.mean(-1), allj.std(-1)


def build(name, cfg, dtype, meta, seed, out_dir, stats_2col):
    torch.manual_seed(seed)
    rng = np.random.default_rng(seed)
    net = Net(cfg)
    init(net, seed)
    net.eval()
    mean2, std2 = stats_from(rng, None)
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
        convert_checkpoint.main(argv)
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
        return np.stack([to_learning(synth_sequence(rng, frames, 720, 1280), 512 / 720, mean, std)[0]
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

    # Preprocessing, limb scaling and the limb-normalisation baseline.
    raw = synth_sequence(rng, 30, 720, 1280)
    learn, start = to_learning(raw, 512 / 720, mean, std)
    c["pre_raw"], c["pre_learn"], c["pre_start"] = f32(raw), f32(learn), f32(start)
    s = rng.uniform(0.5, 2.0, size=8)
    c["limb_g"], c["limb_s"] = f32(np.array([1.3])), f32(s)
    c["limb_out"] = f32(scale_limbs(raw, 1.3, s))
    other = synth_sequence(rng, 25, 720, 1280)
    c["limbnorm_tgt"], c["limbnorm_out"] = f32(other), f32(limb_norm(raw, other))
    c["globalnorm_out"] = f32(global_norm(raw, other))
    return c


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--out", default=os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "fixtures"))
    p.add_argument("--only", choices=["all", "baselines"], default="all")
    a = p.parse_args()
    os.makedirs(a.out, exist_ok=True)
    torch.set_num_threads(1)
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
    # The README's example performers are real motion: tools/motion/make_data.py.


if __name__ == "__main__":
    main()
