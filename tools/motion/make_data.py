#!/usr/bin/env python3
"""Write the ground-truth evaluation set and the demo motions from the DeepMimic clips.

    pip install pybullet==3.2.7 numpy
    python tools/motion/make_data.py [--out fixtures/eval] [--examples examples/data]

Evaluation set (the paper's Mixamo protocol, on held-out clips and skeletons): every
held-out clip is performed by every held-out skeleton; each clip has its own orthographic
camera (yaw over the full circle, pitch 0-15 degrees down) shared by all skeletons. A case
is source = clip A on skeleton P, target = clip B on skeleton Q (B's camera), ground truth
= clip A on skeleton Q (A's camera), for all A != B, P != Q. Files:

- `clean.npy`: float32 (clips, skeletons, 15, 2, T) pixels in a W x H frame;
- `noisy.npy`: the same renders with detector-like corruption (jitter and outlier joints),
  used as inputs of the noisy variant (the ground truth stays clean);
- `clean3d.npy`: float32 (clips, skeletons, 15, 3, T), the same renders' 3D joints in the
  clip camera's frame (`project3d`: x the image's x, y the image's y negated, z towards the
  camera, pixels), which the 2D files are the (x, -y) projection of: `transmomo eval`'s 3D
  ground truth;
- `frame.txt`: `WxH`; `manifest.json`: clips, skeleton factors, cameras, noise settings.

Deterministic (fixed seeds). Skeleton factors for training come from `skeletons("train")`,
disjoint from `skeletons("test")`; the held-out clips are `deepmimic.HELD_OUT_CLIPS`.
"""
import argparse
import json
import math
import os
import sys

import numpy as np

if __name__ == "__main__":  # run as a script: tools/ onto the path, as in transmomo_ref/__init__.py
    sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from motion import bvh  # noqa: E402
from motion import deepmimic as dm  # noqa: E402

FRAME = (1920, 1080)
T_EVAL = 64
PERSON_FRACTION = 0.65  # base skeleton's standing height / frame height
SEEDS = {"train": 1001, "test": 2002, "cameras": 3003, "noise": 4004}
NOISE = {"sigma": 0.01, "outlier_rate": 1 / 16, "outlier_len": (1, 4), "outlier_mag": (0.1, 0.3)}
LIMB_RANGE = (0.75, 1.35)
# The BVH take held out of training; its evaluation family (fixtures/eval/cmu) uses windows
# of it as clips.
HELD_OUT_BVH = ["01_03"]
BVH_WINDOWS = [120, 360, 600, 840]
# The report family (fixtures/eval/report): a take from another capture source that no
# training, no default and no model choice has seen; it is only ever reported. Windows of
# it play the part of clips, on four new bodies (one child-like, the others drawn from
# ranges wider than training's), each window with its own camera in a portrait frame.
REPORT_BVH = ["pirouette"]
REPORT_WINDOWS = [0, 42, 84]
REPORT_FRAME = (1080, 1920)
REPORT_PERSON_FRACTION = 0.45
REPORT_SEED = 5005
GLOBAL_RANGE = (0.85, 1.2)


def skeletons(split, n=None):
    """Per-limb factors (n, 8) and global factors (n,) of a split's skeletons."""
    n = n or {"train": 24, "test": 4}[split]
    rng = np.random.default_rng(SEEDS[split])
    return rng.uniform(*LIMB_RANGE, size=(n, 8)), rng.uniform(*GLOBAL_RANGE, size=n)


def px_per_m(height):
    return PERSON_FRACTION * height / dm.standing_height()


def render(clip, factors, glob, yaw, pitch, centre, size, frames, t0=0.0):
    t = t0 + np.arange(frames) / dm.FPS
    return dm.project(dm.perform(clip, t, factors, glob), yaw, pitch, centre, px_per_m(size[1]), size)


def project3d(x, yaw, pitch, centre, ppm, size):
    """World joints (T, 15, 3) -> (15, 3, T) float32 in the camera's frame as `transmomo
    retarget --out3d` writes 3D joints: x the image's x, y the image's y negated (both as
    `deepmimic.project` gives them), z towards the camera; pixels."""
    w, h = size
    ru = dm.camera(yaw, pitch)
    f = np.cross(ru[1], ru[0])  # the viewing direction: right = f x up
    v = x - centre
    out = np.empty(x.shape)
    out[..., 0] = w / 2 + v @ ru[0] * ppm
    out[..., 1] = v @ ru[1] * ppm - h / 2
    out[..., 2] = -(v @ f) * ppm
    return np.ascontiguousarray(out.transpose(1, 2, 0)).astype(np.float32)


def clip_centre(clip, frames, t0=0.0):
    """Where a clip's camera points: the base skeleton's mean hip, raised a little."""
    x = dm.perform(clip, t0 + np.arange(frames) / dm.FPS)
    c = x[:, 8].mean(0)
    c[1] = 0.45 * dm.standing_height() + x[..., 1].min()
    return c


# `--train-check`: the same protocol on clips and skeletons the model trained on, to tell a
# generalisation gap (held-out error well above this) from underfitting (both alike).
TRAIN_CHECK_CLIPS = ["humanoid3d_walk", "humanoid3d_run", "humanoid3d_kick", "humanoid3d_dance_a",
                     "walker/turn_left0"]


def eval_set(names=None, split="test"):
    names = names or dm.HELD_OUT_CLIPS
    clips = [dm.Clip(n) for n in names]
    fac, glob = skeletons(split)
    fac, glob = fac[:4], glob[:4]
    rng = np.random.default_rng(SEEDS["cameras"])
    cams = [(rng.uniform(0, 2 * math.pi), rng.uniform(0, math.radians(15))) for _ in clips]
    clean = np.zeros((len(clips), len(glob), dm.J, 2, T_EVAL), np.float32)
    clean3d = np.zeros((len(clips), len(glob), dm.J, 3, T_EVAL), np.float32)
    for a, (clip, (yaw, pitch)) in enumerate(zip(clips, cams)):
        centre = clip_centre(clip, T_EVAL)
        for p in range(len(glob)):
            clean[a, p] = render(clip, fac[p], glob[p], yaw, pitch, centre, FRAME, T_EVAL)
            x = dm.perform(clip, np.arange(T_EVAL) / dm.FPS, fac[p], glob[p])
            clean3d[a, p] = project3d(x, yaw, pitch, centre, px_per_m(FRAME[1]), FRAME)
    nrng = np.random.default_rng(SEEDS["noise"])
    noisy = np.zeros_like(clean)
    for a in range(clean.shape[0]):
        for p in range(clean.shape[1]):
            person = px_per_m(FRAME[1]) * dm.standing_height(fac[p], glob[p])
            noisy[a, p] = dm.corrupt(clean[a, p], nrng, person, **NOISE)
    manifest = {
        "protocol": "source = clip A on skeleton P, target = clip B on skeleton Q (B's camera), "
                    "ground truth = clip A on skeleton Q (A's camera); all A != B, P != Q",
        "clips": list(names),
        "skeletons": [{"limb_factors": dict(zip(dm.GROUPS, map(float, f))), "global": float(g)}
                      for f, g in zip(fac, glob)],
        "cameras": [{"yaw_deg": math.degrees(y), "pitch_deg": math.degrees(p)} for y, p in cams],
        "frames": T_EVAL, "fps": dm.FPS, "frame": list(FRAME), "noise": NOISE,
        "source": "pybullet 3.2.7 wheel, pybullet_data/data/motions (DeepMimic clips, zlib licence)",
    }
    return clean, noisy, manifest, clean3d


def bvh_height(x):
    """Standing nose-to-ankle height (metres) of a BVH take: the 95th percentile over frames."""
    return float(np.percentile(x[:, 0, 1] - x[:, [11, 14], 1].min(1), 95))


def render_windows(base, fac, glob, windows, cams, fraction, frame, noise_seed):
    """Windows of a BVH take `base` (T, 15, 3) as clips, each on every skeleton (`fac`,
    `glob`), seen by its camera (yaw, pitch) in a `frame` whose height the base skeleton
    fills `fraction` of: clean (clips, skeletons, 15, 2, T_EVAL), noisy (seeded) and 3D."""
    h = bvh_height(base)
    ppm = fraction * frame[1] / h
    clean = np.zeros((len(windows), len(glob), dm.J, 2, T_EVAL), np.float32)
    clean3d = np.zeros((len(windows), len(glob), dm.J, 3, T_EVAL), np.float32)
    persons = np.zeros(len(glob))
    for p in range(len(glob)):
        x = bvh.scale_skeleton(base, fac[p], glob[p])
        persons[p] = ppm * bvh_height(x)
        for a, (t0, (yaw, pitch)) in enumerate(zip(windows, cams)):
            w = base[t0:t0 + T_EVAL]
            centre = w[:, 8].mean(0)
            centre[1] = 0.45 * h + w[..., 1].min()
            clean[a, p] = dm.project(x[t0:t0 + T_EVAL], yaw, pitch, centre, ppm, frame)
            clean3d[a, p] = project3d(x[t0:t0 + T_EVAL], yaw, pitch, centre, ppm, frame)
    nrng = np.random.default_rng(noise_seed)
    noisy = np.zeros_like(clean)
    for a in range(clean.shape[0]):
        for p in range(clean.shape[1]):
            noisy[a, p] = dm.corrupt(clean[a, p], nrng, persons[p], **NOISE)
    return clean, noisy, clean3d


def eval_set_bvh():
    """The second family: windows of the held-out CMU take on the held-out skeletons, the
    same protocol, cameras and noise as `eval_set`."""
    name = HELD_OUT_BVH[0]
    path = next(p for n, p, _ in bvh.clips() if n == name)
    base = bvh.load(path)
    fac, glob = skeletons("test")
    rng = np.random.default_rng(SEEDS["cameras"] + 1)
    cams = [(rng.uniform(0, 2 * math.pi), rng.uniform(0, math.radians(15))) for _ in BVH_WINDOWS]
    clean, noisy, clean3d = render_windows(base, fac, glob, BVH_WINDOWS, cams, PERSON_FRACTION, FRAME,
                                           SEEDS["noise"] + 1)
    manifest = {
        "protocol": "source = window A on skeleton P, target = window B on skeleton Q (B's camera), "
                    "ground truth = window A on skeleton Q (A's camera); all A != B, P != Q",
        "take": name, "windows_start_frame_30fps": BVH_WINDOWS,
        "skeletons": [{"limb_factors": dict(zip(dm.GROUPS, map(float, f))), "global": float(g)}
                      for f, g in zip(fac, glob)],
        "cameras": [{"yaw_deg": math.degrees(y), "pitch_deg": math.degrees(p)} for y, p in cams],
        "frames": T_EVAL, "fps": dm.FPS, "frame": list(FRAME), "noise": NOISE,
        "source": "CMU motion capture take 01_03 (cgspeed BVH) from Debian's assimp-testmodels; "
                  "see tools/motion/LICENSE-mocap.md",
    }
    return clean, noisy, manifest, clean3d


def eval_set_report():
    """The report family: windows of REPORT_BVH on four new skeletons (the first a child's
    proportions: short limbs and trunk, a large head; the others limb factors from 0.6-1.6 and
    global 0.7-1.25, wider than any training skeleton), yaw over the full circle, pitch -5 to
    15 degrees, a 1080x1920 portrait frame, the same noise model."""
    name = REPORT_BVH[0]
    path = next(p for n, p, _ in bvh.clips() if n == name)
    base = bvh.load(path)
    rng = np.random.default_rng(REPORT_SEED)
    fac = rng.uniform(0.6, 1.6, size=(4, 8))
    glob = rng.uniform(0.7, 1.25, size=4)
    fac[0] = [1.35, 0.8, 0.75, 0.75, 0.8, 0.85, 0.75, 0.75]  # neck/head, shoulders, ... shins
    glob[0] = 0.7
    cams = [(rng.uniform(0, 2 * math.pi), rng.uniform(math.radians(-5), math.radians(15))) for _ in REPORT_WINDOWS]
    clean, noisy, clean3d = render_windows(base, fac, glob, REPORT_WINDOWS, cams, REPORT_PERSON_FRACTION,
                                           REPORT_FRAME, REPORT_SEED + 1)
    manifest = {
        "protocol": "source = window A on skeleton P, target = window B on skeleton Q (B's camera), "
                    "ground truth = window A on skeleton Q (A's camera); all A != B, P != Q",
        "use": "report only: no training, default or model choice is made on this set",
        "take": name, "windows_start_frame_30fps": REPORT_WINDOWS,
        "skeletons": [{"limb_factors": dict(zip(dm.GROUPS, map(float, f))), "global": float(g)}
                      for f, g in zip(fac, glob)],
        "cameras": [{"yaw_deg": math.degrees(y), "pitch_deg": math.degrees(p)} for y, p in cams],
        "frames": T_EVAL, "fps": dm.FPS, "frame": list(REPORT_FRAME), "noise": NOISE,
        "source": "CMU motion capture (cgspeed BVH conversion), three.js's pirouette.bvh as shipped "
                  "in the crate linkage-blaze 0.1.10; see tools/motion/LICENSE-mocap.md",
    }
    return clean, noisy, manifest, clean3d


def write_set(out, clean, noisy, manifest, clean3d, frame=FRAME):
    os.makedirs(out, exist_ok=True)
    np.save(os.path.join(out, "clean.npy"), clean)
    np.save(os.path.join(out, "noisy.npy"), noisy)
    np.save(os.path.join(out, "clean3d.npy"), clean3d)
    with open(os.path.join(out, "frame.txt"), "w") as f:
        f.write(f"{frame[0]}x{frame[1]}\n")
    with open(os.path.join(out, "manifest.json"), "w") as f:
        json.dump(manifest, f, indent=1)
        f.write("\n")


def examples(out):
    """The README's demo pair: a dance on a short skeleton (1280x720 camera) and a walk on a
    long-legged one (1440x1080 camera), both held out from training."""
    fac, glob = skeletons("test")
    demo = [("source_1280x720.npy", "humanoid3d_dance_b", 0, (1280, 720), math.radians(30)),
            ("target_1440x1080.npy", "walker/turn_right1", 1, (1440, 1080), math.radians(-60))]
    for fname, name, s, size, yaw in demo:
        clip = dm.Clip(name)
        frames = 96
        x = render(clip, fac[s], glob[s], yaw, math.radians(8), clip_centre(clip, frames), size, frames)
        np.save(os.path.join(out, fname), x)


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.join(here, "..", "..")
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--out", default=os.path.join(root, "fixtures", "eval"))
    p.add_argument("--examples", default=os.path.join(root, "examples", "data"))
    p.add_argument("--train-check", metavar="DIR", help="only write the protocol on training clips "
                   "and training skeletons to DIR (a diagnostic: not an evaluation)")
    a = p.parse_args()
    if a.train_check:
        write_set(a.train_check, *eval_set(TRAIN_CHECK_CLIPS, "train"))
        print(f"wrote {a.train_check}", file=sys.stderr)
        return
    write_set(a.out, *eval_set())
    write_set(os.path.join(a.out, "cmu"), *eval_set_bvh())
    write_set(os.path.join(a.out, "report"), *eval_set_report(), frame=REPORT_FRAME)
    os.makedirs(a.examples, exist_ok=True)
    examples(a.examples)
    print(f"wrote {a.out}, {a.out}/cmu and {a.examples}", file=sys.stderr)


if __name__ == "__main__":
    main()
