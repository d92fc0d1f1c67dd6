#!/usr/bin/env python3
"""Train the demo TransMoMo model on the DeepMimic clips, unsupervised, as the paper does.

    pip install torch numpy safetensors pybullet==3.2.7
    python tools/train/train.py --minutes 55 --out models/demo_f16.safetensors

Data: the training clips (every DeepMimic clip but `deepmimic.HELD_OUT_CLIPS`) performed by
the 24 training skeletons (`make_data.skeletons("train")`), each window of 64 frames seen
from a random orthographic camera (yaw over the full circle, pitch -5..20 degrees, the body
40-85% of a 480-1440 px frame). No pairs are used: only single 2D sequences.

Method (paper section 3.2, our own code): limb scaling with global and local factors drawn
uniformly from [0.5, 2] makes x'; the decoder's 3D output is rotated about the vertical by
k*pi/(K+1), k = 1..K, K = 3, and projected; losses are reconstruction, cross reconstruction,
adversarial (a temporal conv discriminator on real vs rotated projections), triplet (cosine,
margin 0.2) on body and view codes, and the motion/body/view invariance terms, weighted
rec 10, crs 4, adv 2, trip 10, inv 2. Detector-like noise (jitter, outlier joints) is added
to the encoder inputs only; reconstruction targets stay clean (a denoising autoencoder).
Motion augmentation makes motions no clip holds: mirrored clips, reversed windows, arms (and
with --legs, legs) from another window, and with --bend smooth random limb bends.
Adam (betas 0.5, 0.999), batch 64 (the paper's); the paper's lr 2e-4 over 200k steps is
too slow for an hour, so lr 1e-3 (discriminator 1e-4) with a 200-step warm-up and a cosine
decay over the time budget, for as many steps as fit in --minutes (7,314 in 55 minutes on
the 2-core CI machine for the bundled model).

The network, the learning space, the limb scaling and the export are those of the shared
references in tools/transmomo_ref/ (`net`, `learning`, `limbs`, `convert`: same state-dict
names as the official checkpoint), with metadata saying what it was trained on and for how
long.
"""
import argparse
import copy
import json
import math
import os
import sys
import time

import numpy as np
import torch
import torch.nn as nn
import torch.nn.functional as F

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))  # tools/: see transmomo_ref/__init__.py
from motion import bvh, make_data  # noqa: E402
from motion import deepmimic as dm  # noqa: E402
from transmomo_ref import convert  # noqa: E402
from transmomo_ref.learning import learning_rows, rotate_project, to_learning_batch  # noqa: E402
from transmomo_ref.limbs import scale_limbs_batch  # noqa: E402
from transmomo_ref.net import OFFICIAL, Net  # noqa: E402

T = 64
K = 3
W = {"rec": 10.0, "crs": 4.0, "adv": 2.0, "trip": 10.0, "inv": 2.0}
# Supervised cross pairs rendered from the mocap (the evaluation's protocol on training data).
PAIR_W = 10.0
# The same pairs' decoded 3D, turned by each of VIEWS3D about the camera's vertical and
# projected (`rotate_project`), against the ground truth seen from the camera turned alike:
# the depth the frontal projection cannot see (`--w pair3d=0`: legs 1-18 ran without).
PAIR3D_W = 10.0
VIEWS3D = (math.pi / 4, math.pi / 2, 3 * math.pi / 4)
# Playback speeds of training windows (frame-rate augmentation).
SPEED = (0.7, 1.5)
# Share of corrupted items that also lose joints (confidence 0 for 1-10 frames, then filled
# as `transmomo::input::fill_missing` does, linear in time).
MISSING_SHARE = 0.5
MARGIN = 0.2
# Motion augmentation (`--no-aug` turns it off): share of windows played backwards, share
# whose arms come from another window (`swap_arms`); mirrored clips are added to the pool.
REVERSE = 0.3
ARMS_SHARE = 0.4
# Further motion augmentation, off unless asked for (`--legs`, `--bend`; legs 1-8 ran
# without): share of windows whose legs come from another window (`swap_legs`), share whose
# limbs are bent by smooth random rotations (`bend_limbs`), and the largest such angle.
LEGS_SHARE = 0.0
BEND_SHARE = 0.0
BEND_DEG = 20.0
# Off unless asked for (legs 1-12 ran without): share of skeleton reads that get a fresh
# body drawn from the training skeletons' ranges (`--fresh-bodies`; the 24 training
# skeletons are 24 samples of those ranges, the held-out ones 4 others), and whether the
# bends also lean the upper body about the mid-hip (`--bend-spine`).
FRESH_SHARE = 0.0
BEND_SPINE = False
# Off unless asked for: share of windows that turn about the vertical through their mean
# mid-hip at a constant rate (`--turn`, `turn`), up to TURN_DEG_S degrees a second.
TURN_SHARE = 0.0
TURN_DEG_S = 540.0
# Fresh bodies' factor ranges, as multiples of make_data's (`--fresh-widen`: 1 keeps the
# training skeletons' ranges; legs 1-18 ran at 1), and the share of frames that are portrait
# (`--portrait`: height 16/9 of the width, the body a smaller share of it; legs 1-18 had none).
FRESH_WIDEN = 1.0
PORTRAIT_SHARE = 0.0


# ------------------------------------------------------------------------------ data
class Pool:
    """World joints of every training clip on every training skeleton, at 30 fps, long
    enough for random windows (looping clips run several cycles): the DeepMimic clips but
    the held-out ones, and (with `mocap`) the BVH takes of `bvh.clips()` but
    `HELD_OUT_BVH`, their bones rescaled to each training skeleton."""

    def __init__(self, seconds=8.0, mocap=True, aug=True, cache=None):
        frames = int(seconds * dm.FPS)
        if cache and os.path.exists(cache):
            # A pool saved by an earlier run (`--pool-cache`): the same arrays without pybullet
            # or the BVH files (a GPU machine without network has neither).
            z = np.load(cache, allow_pickle=False)
            self.names = [str(n) for n in z["names"]]
            self.x = [z[f"x{i}"] for i in range(len(self.names))]
            self.clip_heights = [z[f"h{i}"] for i in range(len(self.names))]
            self.S = self.x[0].shape[0]
        else:
            self._build(frames, mocap)
            if cache:
                np.savez_compressed(cache, names=np.array(self.names),
                                    **{f"x{i}": x for i, x in enumerate(self.x)},
                                    **{f"h{i}": h for i, h in enumerate(self.clip_heights)})
        self.fac, self.glob = make_data.skeletons("train")
        assert len(self.glob) == self.S, "the pool cache was built on other skeletons"
        self._finish(frames, aug)

    def _build(self, frames, mocap):
        names = [n for n in dm.clip_names() if n not in dm.HELD_OUT_CLIPS]
        fac, glob = make_data.skeletons("train")
        self.names = list(names)
        self.S = len(glob)
        heights = np.array([dm.standing_height(f, g) for f, g in zip(fac, glob)])
        self.x, self.clip_heights = [], []
        for n in names:
            clip = dm.Clip(n)
            # Non-looping clips play forth and back; keep at least one window of T frames.
            span = frames if clip.loop else max(2 * clip.frames(), T + 1)
            span = min(span, frames)
            t = np.arange(span) / dm.FPS
            self.x.append(np.stack([dm.perform(clip, t, fac[s], glob[s]) for s in range(self.S)]).astype(np.float32))
            self.clip_heights.append(heights)
        if mocap:
            for name, path, _ in bvh.clips():
                if name in make_data.HELD_OUT_BVH or name in make_data.REPORT_BVH:
                    continue
                x = bvh.load(path)
                self.names.append("bvh/" + name)
                self.x.append(np.stack([bvh.scale_skeleton(x, fac[s], glob[s]) for s in range(self.S)]).astype(np.float32))
                base = make_data.bvh_height(x)
                self.clip_heights.append(np.array([base * dm.standing_height(f, g) / dm.standing_height()
                                                   for f, g in zip(fac, glob)]))

    def _finish(self, frames, aug):
        if aug:
            # Mirror images of every training motion (left and right swapped): new motions of
            # the same bodies, never a held-out clip's.
            for i in range(len(self.x)):
                self.x.append(mirror(self.x[i]))
                self.names.append(self.names[i] + "~mirror")
                self.clip_heights.append(self.clip_heights[i])
        self.aug = aug
        self.frames = np.array([x.shape[1] for x in self.x])
        # Windows are drawn per clip, then per time: weight long takes by their length (capped)
        # so a 37-second take is not seen as often as a 2-second one, nor 20 times as often.
        w = np.minimum(self.frames, 4 * frames).astype(float)
        self.p = w / w.sum()

    def window(self, rng, plain=False):
        """A random clip and a window of T frames of it at a random playback speed (frame
        rate augmentation: 0.7x to 1.5x): (clip, start, speed, reversed, arms, legs, bend).
        With the motion augmentation on, REVERSE of the windows play backwards, ARMS_SHARE
        take their arms from another window (`swap_arms`), LEGS_SHARE their legs
        (`swap_legs`); `arms` and `legs` are those windows or None. BEND_SHARE are bent
        (`bend_limbs`): `bend` is the bends' parameters or None. A window's draws are all
        in the tuple, so every skeleton reading it performs the same motion. TURN_SHARE
        turn (`turn`): `omega` is their rate in radians a frame, or None."""
        c = rng.choice(len(self.x), p=self.p)
        speed = math.exp(rng.uniform(math.log(SPEED[0]), math.log(SPEED[1])))
        speed = min(speed, (self.frames[c] - 1) / (T - 1))
        span = speed * (T - 1)
        rev = bool(self.aug and rng.random() < REVERSE)
        donor = lambda share: self.window(rng, plain=True) if self.aug and rng.random() < share else None  # noqa: E731
        arms = legs = bend = omega = None
        if not plain:
            arms, legs = donor(ARMS_SHARE), donor(LEGS_SHARE)
            bend = bend_params(rng) if self.aug and rng.random() < BEND_SHARE else None
            if self.aug and TURN_SHARE > 0 and rng.random() < TURN_SHARE:
                omega = math.radians(rng.uniform(-TURN_DEG_S, TURN_DEG_S)) / dm.FPS
        return c, rng.uniform(0, self.frames[c] - 1 - span), speed, rev, arms, legs, bend, omega

    def body(self, rng, s=None):
        """A body to read a window on (`read`): (s, None), training skeleton s (a random one
        unless given), or with FRESH_SHARE (s, fresh): s's clip rebuilt at the bone lengths
        of a fresh skeleton drawn from the training ranges (`bvh.scale_skeleton` with the
        ratios to s's factors), and the ratio of the two standing heights."""
        s = int(rng.integers(self.S)) if s is None else int(s)
        if not (self.aug and FRESH_SHARE > 0 and rng.random() < FRESH_SHARE):
            return s, None
        widen = lambda r: (1 - (1 - r[0]) * FRESH_WIDEN, 1 + (r[1] - 1) * FRESH_WIDEN)  # noqa: E731
        f, g = rng.uniform(*widen(make_data.LIMB_RANGE), 8), rng.uniform(*widen(make_data.GLOBAL_RANGE))
        ratio = dm.standing_height(f, g) / dm.standing_height(self.fac[s], self.glob[s])
        return s, (f / self.fac[s], g / self.glob[s], ratio)

    def height(self, c, b):
        """Standing height (metres) of body b (from `body`) in clip c."""
        s, fresh = b
        return self.clip_heights[c][s] * (fresh[2] if fresh is not None else 1.0)

    def read(self, c, b, w):
        """Body b (from `body`) performing window w of clip c (from `window`), linearly
        resampled."""
        s, fresh = b
        x = self._read(w[0], s, w)
        if w[4] is not None:
            x = swap_arms(x, self._read(w[4][0], s, w[4]))
        if w[5] is not None:
            x = swap_legs(x, self._read(w[5][0], s, w[5]))
        if w[6] is not None:
            x = bend_limbs(x, w[6])
        if fresh is not None:
            x = bvh.scale_skeleton(x, fresh[0], fresh[1])
        if w[7] is not None:
            x = turn(x, w[7])
        return x

    def _read(self, c, s, w):
        _, t0, speed, rev = w[:4]
        t = t0 + speed * np.arange(T)
        if rev:
            t = t[::-1]
        i = np.minimum(t.astype(int), self.frames[c] - 2)
        f = (t - i)[:, None, None]
        x = self.x[c][s]
        return (x[i] * (1 - f) + x[i + 1] * f).astype(np.float64)

    @staticmethod
    def frame_sizes(rng, B):
        """Frame heights (B,), the frames' sizes and the body's share range of the height:
        landscape 16:9 at 480-1440 px high, or with PORTRAIT_SHARE portrait 9:16 at 854-1920
        (the body then 25-60 % of the height)."""
        hs = rng.uniform(480, 1440, B)
        portrait = rng.random(B) < PORTRAIT_SHARE
        hs[portrait] = rng.uniform(854, 1920, int(portrait.sum()))
        sizes = [(h * 9 / 16, h) if p else (h * 16 / 9, h) for h, p in zip(hs, portrait)]
        fracs = [(0.25, 0.6) if p else (0.4, 0.85) for p in portrait]
        return hs, sizes, fracs

    def batch(self, rng, B):
        """Clean pixels (B, 15, 2, T), frame heights (B,), person heights in pixels (B,)."""
        out = np.zeros((B, dm.J, 2, T), np.float32)
        hs, sizes, fracs = self.frame_sizes(rng, B)
        person = np.zeros(B)
        for i in range(B):
            w = self.window(rng)
            c = w[0]
            b = self.body(rng)
            x = self.read(c, b, w)
            height = self.height(c, b)
            frac = rng.uniform(*fracs[i])
            ppm = frac * hs[i] / height
            centre = x[:, 8].mean(0)
            centre[1] = 0.45 * height + x[..., 1].min()
            centre[[0, 2]] += rng.normal(0, 0.2, 2)
            yaw, pitch = rng.uniform(0, 2 * math.pi), math.radians(rng.uniform(-5, 20))
            out[i] = project(x, camera(yaw, pitch), centre, ppm, sizes[i])
            person[i] = frac * hs[i]
        return out, hs, person


    def pairs(self, rng, B):
        """Supervised cross pairs, the evaluation's protocol on training clips and skeletons:
        source = clip A on skeleton P (camera 1), target = clip B on skeleton Q (camera 2),
        ground truth = clip A on skeleton Q seen by camera 1. Both cameras share one metric
        scale per frame height, as TransMoMo's learning space assumes. Returns pixels
        (B, 15, 2, T) src, tgt, gt, frame heights hs, ht (B,), person heights in pixels, and
        gt3 (len(VIEWS3D), B, 15, 2, T): the ground truth seen by camera 1 turned by each of
        VIEWS3D about its own vertical (right' = cos a right + sin a forward), which is what
        `rotate_project` makes of a decoder output whose depth points away from the camera."""
        src, tgt, gt = (np.zeros((B, dm.J, 2, T), np.float32) for _ in range(3))
        gt3 = np.zeros((len(VIEWS3D), B, dm.J, 2, T), np.float32)
        (hs, ss, fs), (ht, st_, ft) = self.frame_sizes(rng, B), self.frame_sizes(rng, B)
        ps, pt = np.zeros(B), np.zeros(B)
        base = dm.standing_height()
        for i in range(B):
            wa, wb = self.window(rng), self.window(rng)
            a, b = wa[0], wb[0]
            p, q = (self.body(rng, s) for s in rng.choice(self.S, 2, replace=False))
            k = rng.uniform(*fs[i]) / base  # base skeleton's share of the frame height
            xa_p, xa_q, xb_q = self.read(a, p, wa), self.read(a, q, wa), self.read(b, q, wb)
            for x, h, size, out, other, height in ((xa_p, hs[i], ss[i], src, gt, self.height(a, p)),
                                                   (xb_q, ht[i], st_[i], tgt, None, self.height(b, q))):
                centre = x[:, 8].mean(0)
                centre[1] = 0.45 * height + x[..., 1].min()
                centre[[0, 2]] += rng.normal(0, 0.2, 2)
                yaw, pitch = rng.uniform(0, 2 * math.pi), math.radians(rng.uniform(-5, 20))
                ru = camera(yaw, pitch)
                out[i] = project(x, ru, centre, k * h, size)
                if other is not None:
                    other[i] = project(xa_q, ru, centre, k * h, size)
                    fwd = np.cross(ru[1], ru[0])  # the viewing direction (right = forward x up)
                    for v, ang in enumerate(VIEWS3D):
                        turned = np.stack([math.cos(ang) * ru[0] + math.sin(ang) * fwd, ru[1]])
                        gt3[v, i] = project(xa_q, turned, centre, k * h, size)
            ps[i], pt[i] = k * hs[i] * self.height(a, p), k * ht[i] * self.height(b, q)
        return src, tgt, gt, hs, ht, ps, pt, gt3


# Left-right swap of the 15 joints (src/joints.rs order).
MIRROR = [0, 1, 5, 6, 7, 2, 3, 4, 8, 12, 13, 14, 9, 10, 11]


def mirror(x):
    """World joints (..., 15, 3), y up, mirrored in the plane x = 0, left and right swapped."""
    m = x[..., MIRROR, :].copy()
    m[..., 0] = -m[..., 0]
    return m


def norm(v):
    """`np.linalg.norm(v, axis=-1, keepdims=True)`, the same values, without its overhead
    (a tenth of a step's data time went to it and to `np.cross` on these tiny arrays)."""
    return np.sqrt(np.add.reduce(v * v, axis=-1, keepdims=True))


def cross(a, b):
    """`np.cross` of (..., 3) arrays, the same values, without its overhead."""
    a0, a1, a2 = a[..., 0], a[..., 1], a[..., 2]
    b0, b1, b2 = b[..., 0], b[..., 1], b[..., 2]
    return np.stack([a1 * b2 - a2 * b1, a2 * b0 - a0 * b2, a0 * b1 - a1 * b0], -1)


def body_frame(x, right, left):
    """(T, 3, 3) rotations whose columns are the body's across (joint `right` to joint
    `left`), up (mid-hip to neck, made orthogonal) and forward axes."""
    a = x[:, left] - x[:, right]
    a /= norm(a) + 1e-9
    u = x[:, 1] - x[:, 8]
    u = u - (u * a).sum(-1, keepdims=True) * a
    u /= norm(u) + 1e-9
    return np.stack([a, u, cross(a, u)], -1)


def swap_limbs(x, donor, chains, right, left):
    """x (T, 15, 3) with the limbs `chains` of `donor` (another motion): each bone takes the
    donor's direction in the donor's body frame (`body_frame(., right, left)`), turned into
    x's, at x's own bone length, so the body stays x's and the limbs move with it. A
    combination of two real motions that no clip holds."""
    ra, rd = body_frame(x, right, left), body_frame(donor, right, left)
    out = x.copy()
    for chain in chains:
        for p, j in zip(chain[:-1], chain[1:]):
            d = np.einsum("tji,tj->ti", rd, donor[:, j] - donor[:, p])
            d /= norm(d) + 1e-9
            length = norm(x[:, j] - x[:, p])
            out[:, j] = out[:, p] + np.einsum("tij,tj->ti", ra, d) * length
    return out


def swap_arms(x, donor):
    """The donor's upper arms and forearms, in the torso's frame (across the shoulders)."""
    return swap_limbs(x, donor, ((2, 3, 4), (5, 6, 7)), 2, 5)


def swap_legs(x, donor):
    """The donor's thighs and shins, in the pelvis's frame (across the hips; the feet may
    leave the ground: the 2D inputs only see a body, not a floor)."""
    return swap_limbs(x, donor, ((9, 10, 11), (12, 13, 14)), 9, 12)


# Bones bent by `bend_limbs`: (joint, child, the joints that turn with the child).
BENDS = [(1, 0, [0]), (2, 3, [3, 4]), (3, 4, [4]), (5, 6, [6, 7]), (6, 7, [7]),
         (9, 10, [10, 11]), (10, 11, [11]), (12, 13, [13, 14]), (13, 14, [14])]
# With BEND_SPINE, first: the upper body leans about the mid-hip.
SPINE = (8, 1, [0, 1, 2, 3, 4, 5, 6, 7])


def bends():
    return [SPINE] + BENDS if BEND_SPINE else BENDS


def bend_params(rng):
    """Per bone of BENDS: a random unit axis, an angle offset and a slow sine (amplitude,
    period 1-4 s at 30 fps, phase), angles within BEND_DEG."""
    n = len(bends())
    axis = rng.normal(size=(n, 3))
    axis /= np.linalg.norm(axis, axis=-1, keepdims=True)
    lim = math.radians(BEND_DEG)
    off = rng.uniform(-0.6, 0.6, n) * lim
    amp = rng.uniform(0, 0.4, n) * lim
    period = rng.uniform(30, 120, n)
    phase = rng.uniform(0, 2 * math.pi, n)
    return axis, off, amp, period, phase


def bend_limbs(x, params):
    """x (T, 15, 3) with each bone of BENDS turned about its joint by a smooth random
    rotation (Rodrigues; world axis), its descendants with it, lengths kept: poses no clip
    holds, every one a body's."""
    axis, off, amp, period, phase = params
    t = np.arange(x.shape[0])[:, None]
    ang = off + amp * np.sin(2 * math.pi * t / period + phase)  # (T, bones)
    c, s_ = np.cos(ang)[..., None, None], np.sin(ang)[..., None, None]
    bones = bends()
    cross = np.zeros((len(bones), 3, 3))
    cross[:, 0, 1], cross[:, 0, 2], cross[:, 1, 2] = -axis[:, 2], axis[:, 1], -axis[:, 0]
    cross -= cross.transpose(0, 2, 1)
    rot = c * np.eye(3) + s_ * cross + (1 - c) * np.einsum("bi,bj->bij", axis, axis)  # (T, bones, 3, 3)
    out = x.copy()
    for b, (p, _, moved) in enumerate(bones):
        v = out[:, moved] - out[:, p:p + 1]
        out[:, moved] = out[:, p:p + 1] + np.einsum("tij,tmj->tmi", rot[:, b], v)
    return out


def turn(x, omega):
    """x (T, 15, 3) turned about the vertical through its mean mid-hip by omega radians a
    frame: every motion also as a spin or a turn (the held-out spin kick was the worst
    clip). Bodies whose hip tracks are scaled copies (`bvh.scale_skeleton`) stay so."""
    centre = x[:, 8].mean(0)
    a = omega * np.arange(x.shape[0])[:, None]
    c, s_ = np.cos(a), np.sin(a)
    v = x - centre
    out = x.copy()
    out[..., 0] = centre[0] + c * v[..., 0] + s_ * v[..., 2]
    out[..., 2] = centre[2] - s_ * v[..., 0] + c * v[..., 2]
    return out


def camera(yaw, pitch):
    """`deepmimic.camera` in closed form (its quaternion maths was a fifth of a step):
    rows right and up of an orthographic camera, world y up, pitch > 0 looks down."""
    cy, sy, cp, sp = math.cos(yaw), math.sin(yaw), math.cos(pitch), math.sin(pitch)
    rot = lambda v: np.array([v[0] * cy + v[2] * sy, v[1], -v[0] * sy + v[2] * cy])  # noqa: E731
    f, u = rot((0.0, -sp, -cp)), rot((0.0, cp, -sp))
    return np.stack([np.cross(f, u), u])


def project(x, ru, centre, ppm, size):
    """`deepmimic.project` with a camera basis from `camera`."""
    w, h = size
    uv = (x - centre) @ ru.T * ppm
    px = np.empty(uv.shape)
    px[..., 0] = w / 2 + uv[..., 0]
    px[..., 1] = h / 2 - uv[..., 1]
    return np.ascontiguousarray(px.transpose(1, 2, 0)).astype(np.float32)


def corrupt_batch(x, rng, person, share=0.8, despike=0.0):
    """Augmentation: a `share` of the items get jitter of 0-1.5% of the body height and 0-6
    outlier events; with `despike` > 0 every item then goes through the CLI's outlier
    removal (`transmomo::input::despike` at that threshold), as `retarget` feeds the network."""
    out = np.empty_like(x)
    for i in range(x.shape[0]):
        if rng.random() >= share:
            out[i] = x[i]
        else:
            out[i] = dm.corrupt(x[i], rng, person[i], sigma=rng.uniform(0, 0.015),
                                outlier_rate=rng.uniform(0, 0.1), outlier_mag=(0.05, 0.35))
            if rng.random() < MISSING_SHARE:
                out[i] = drop_and_fill(out[i], rng)
    return despike_batch(out, despike) if despike > 0 else out


def despike_batch(x, threshold, radius=4):
    """`transmomo::input::despike`'s outlier step over a (B, 15, 2, T) batch (the numpy
    reference of tools/gen_input_fixtures.py, batched; neck and mid-hip filled like the other
    joints, which the learning space ignores for them). Its left/right swap step is left out:
    the corruption here makes no swaps, and on such data it finds none."""
    T = x.shape[-1]
    idx = np.clip(np.arange(T)[:, None] + np.arange(-radius, radius + 1)[None], 0, T - 1)
    xd = x.astype(np.float64)
    med = np.median(xd[..., idx], axis=-1)
    size = np.quantile((med.max(axis=1) - med.min(axis=1)).max(axis=1), 0.9, axis=-1)
    bad = (size[:, None, None] > 0) & (np.linalg.norm(xd - med, axis=2) > threshold * size[:, None, None])
    bad[bad.all(axis=-1)] = False
    out = x.copy()
    t = np.arange(T)
    for b, j in zip(*np.nonzero(bad.any(axis=-1))):
        m = bad[b, j]
        for c in range(2):
            out[b, j, c, m] = np.interp(t[m], t[~m], xd[b, j, c, ~m])
    return out


def drop_and_fill(x, rng):
    """A detector losing joints: 1-4 spans of 1-10 frames of one joint each (never the
    neck or mid-hip, rebuilt from their pairs anyway), filled linearly in time from the
    joint's remaining frames, nearest at the ends (the core's `Fill::Linear`)."""
    x = x.copy()
    Tn = x.shape[-1]
    for _ in range(rng.integers(1, 5)):
        j = rng.choice([0, 2, 3, 4, 5, 6, 7, 9, 10, 11, 12, 13, 14])
        n = rng.integers(1, 11)
        t0 = rng.integers(0, Tn - n + 1)
        keep = np.ones(Tn, bool)
        keep[t0:t0 + n] = False
        t = np.arange(Tn)
        for c in range(2):
            x[j, c, ~keep] = np.interp(t[~keep], t[keep], x[j, c, keep])
    return x


# ------------------------------------------------------------------- statistics
def stats(pool, rng, n=20000):
    xs = []
    for _ in range(n // 500):
        x, hs, _ = pool.batch(rng, 500)
        xs.append(learning_rows(torch.from_numpy(x).double(), torch.from_numpy(hs)))
    a = torch.cat(xs).permute(1, 2, 0, 3).reshape(15, 2, -1)
    return a.mean(-1).numpy(), np.maximum(a.std(-1).numpy(), 1e-2)


# ---------------------------------------------------------------------------- nets
class Discriminator(nn.Module):
    """Temporal conv net like the motion encoder, one logit per output step."""

    def __init__(self):
        super().__init__()
        self.model = nn.Sequential(
            nn.ReflectionPad1d(3), nn.Conv1d(30, 64, 8, stride=2), nn.LeakyReLU(0.2),
            nn.ReflectionPad1d(3), nn.Conv1d(64, 128, 8, stride=2), nn.LeakyReLU(0.2),
            nn.ReflectionPad1d(3), nn.Conv1d(128, 128, 8, stride=2), nn.LeakyReLU(0.2),
            nn.Conv1d(128, 1, 1))

    def forward(self, x):
        return self.model(x)


def triplet(a, b):
    """Paper eq. (6)/(7): codes (B, C, M) of two sequences; cosine similarities between
    steps t1 != t2 of one sequence must beat those to the other sequence by MARGIN."""
    an, bn = F.normalize(a, dim=1), F.normalize(b, dim=1)
    aa = torch.einsum("bct,bcu->btu", an, an)
    bb = torch.einsum("bct,bcu->btu", bn, bn)
    ab = torch.einsum("bct,bcu->btu", an, bn)
    M = a.shape[-1]
    off = 1.0 - torch.eye(M, dtype=a.dtype, device=a.device)
    t1 = F.relu(ab - aa + MARGIN) * off
    t2 = F.relu(ab.transpose(1, 2) - bb + MARGIN) * off
    return ((t1 + t2).sum((1, 2)) / (2 * M)).mean()


def encode(net, x):
    m = net.motion(x)
    b, bs = net.body(x)
    v, vs = net.view(x)
    return m, b, bs, v, vs


def losses(net, disc, x_in, xp_in, x_cl, xp_cl, st, pair=None):
    """Every loss term of one step; the terms whose weight is 0 are not computed. With
    `pair` (noisy source, noisy target, clean ground truth, ground truths at VIEWS3D), the
    pair's encoders and decoder run in the same batched calls as the unsupervised terms'."""
    B = x_in.shape[0]
    on = lambda k: W.get(k, 0.0) > 0  # noqa: E731
    ins = [x_in, xp_in] + (list(pair[:2]) if pair is not None else [])
    m, b, bs, v, vs = encode(net, torch.cat(ins))
    parts = [t.split(B) for t in (m, b, bs, v, vs)]
    (m1, m2), (b1, b2), (bs1, bs2), (v1, v2), (vs1, vs2) = [p[:2] for p in parts]
    codes = [[m1, m2, m1], [b1, b1, b2], [v1, v1, v2]]
    if pair is not None:
        # Motion and view of the pair's source (item 2), body of its target (item 3).
        for c, extra in zip(codes, (parts[0][2], parts[1][3], parts[3][2])):
            c.append(extra)
    Xall = net.decode(*[torch.cat(c) for c in codes])
    X, Xc1, Xc2 = Xall[:3 * B].split(B)
    proj0 = lambda Y: rotate_project(Y, 0.0, *st)  # noqa: E731
    L = {}
    L["rec"] = F.l1_loss(proj0(X), x_cl)
    L["crs"] = 0.5 * F.l1_loss(proj0(Xc1), x_cl) + 0.5 * F.l1_loss(proj0(Xc2), xp_cl)
    if pair is not None:
        L["pair"] = F.l1_loss(proj0(Xall[3 * B:]), pair[2])
        if on("pair3d"):
            L["pair3d"] = sum(F.l1_loss(rotate_project(Xall[3 * B:], ang, *st), g)
                              for ang, g in zip(VIEWS3D, pair[3])) / len(VIEWS3D)
    xr = None
    if on("inv") or on("trip") or on("adv"):
        xr = torch.cat([rotate_project(X, k * math.pi / (K + 1), *st) for k in range(1, K + 1)])
        mr, br, bsr, vr, vsr = encode(net, xr)
        L["inv"] = (F.l1_loss(m1, m2) + F.l1_loss(m1.repeat(K, 1, 1), mr) + F.l1_loss(b1.repeat(K, 1, 1), br)
                    + F.l1_loss(v1, v2))
        L["trip"] = triplet(bs1, bs2) + triplet(vs1.repeat(K, 1, 1), vsr)
        logits = disc(xr)
        L["adv"] = F.binary_cross_entropy_with_logits(logits, torch.ones_like(logits))
    total = sum(W[k] * L[k] for k in L if on(k))
    return total, L, xr


# ------------------------------------------------------------------- held-out scores
class HeldOut:
    """`transmomo eval`'s protocol in PyTorch, batched: fixtures/eval (held-out clips and
    skeletons), MAE after per-frame hip alignment in % of the frame height, for retargeting
    (A on P onto B on Q, ground truth A on Q) and self-reconstruction (A on P onto itself),
    clean and noisy inputs (ground truth always clean)."""

    def __init__(self, root, dev=torch.device("cpu"), ev=None):
        self.dev = dev
        ev = ev or os.path.join(root, "fixtures", "eval")
        self.clean = np.load(os.path.join(ev, "clean.npy")).astype(np.float64)
        self.noisy = np.load(os.path.join(ev, "noisy.npy")).astype(np.float64)
        self.H = float(open(os.path.join(ev, "frame.txt")).read().split("x")[1])
        A, S = self.clean.shape[:2]
        self.cases = [(a, p, b, q) for a in range(A) for b in range(A) if b != a
                      for p in range(S) for q in range(S) if q != p]
        self.selfs = [(a, p, a, p) for a in range(A) for p in range(S)]
        p3 = os.path.join(ev, "clean3d.npy")
        self.clean3d = np.load(p3).astype(np.float64) if os.path.exists(p3) else None

    def depth(self, net, st, st_dev, inputs, cases):
        """3D of one run against clean3d.npy (no fit: the depth must point away from the
        camera, as the README documents): the mean absolute depth error and the MPJPE of the
        hip-relative joints, in % of the frame height, and the flat baseline's (depth 0)."""
        src = torch.from_numpy(np.stack([inputs[a, p] for a, p, _, _ in cases]))
        tgt = torch.from_numpy(np.stack([inputs[b, q] for _, _, b, q in cases]))
        gt = np.stack([self.clean3d[a, q] for a, _, _, q in cases])  # (B, 15, 3, T): x, -y, z
        h = torch.full((len(cases),), self.H, dtype=torch.float64)
        z = lambda v: to_learning_batch(v, h, *[t.double() for t in st[2:]]).float()  # noqa: E731
        with torch.no_grad():
            zs, zt = z(src).to(self.dev), z(tgt).to(self.dev)
            dec = net.decode(net.motion(zs), net.body(zt)[0], net.view(zs)[0]).double().cpu()
        B, Tn = dec.shape[0], dec.shape[-1]
        v = (dec.reshape(B, 15, 3, Tn) * st[1].double()[None, :, :, None]
             + st[0].double()[None, :, :, None]).numpy()[:, :14] * self.H / 512.0
        out = np.stack([v[:, :, 0], -v[:, :, 2], -v[:, :, 1]], 2)  # to x, -y, z (towards the camera)
        want = (gt - gt[:, 8:9])[:, [j for j in range(15) if j != 8]]
        mpjpe = lambda o: 100.0 * np.linalg.norm(o - want, axis=2).mean() / self.H  # noqa: E731
        flat = out.copy()
        flat[:, :, 2] = 0.0
        return {"depth": 100.0 * np.abs(out[:, :, 2] - want[:, :, 2]).mean() / self.H,
                "depth_flat": 100.0 * np.abs(want[:, :, 2]).mean() / self.H,
                "mpjpe": mpjpe(out), "mpjpe_flat": mpjpe(flat),
                "depth_corr": float(np.corrcoef(out[:, :, 2].ravel(), want[:, :, 2].ravel())[0, 1])}

    def mae(self, net, st, st_dev, inputs, cases):
        src = torch.from_numpy(np.stack([inputs[a, p] for a, p, _, _ in cases]))
        tgt = torch.from_numpy(np.stack([inputs[b, q] for _, _, b, q in cases]))
        gt = np.stack([self.clean[a, q] for a, _, _, q in cases])
        h = torch.full((len(cases),), self.H, dtype=torch.float64)
        z = lambda v: to_learning_batch(v, h, *[t.double() for t in st[2:]]).float()  # noqa: E731
        with torch.no_grad():
            zs, zt = z(src).to(self.dev), z(tgt).to(self.dev)
            dec = net.decode(net.motion(zs), net.body(zt)[0], net.view(zs)[0])
            rows = rotate_project(dec, 0.0, *st_dev).double().cpu()
        B, Tn = rows.shape[0], rows.shape[-1]
        local = (rows.reshape(B, 15, 2, Tn) * st[3].double()[None, :, :, None]
                 + st[2].double()[None, :, :, None]).numpy() * self.H / 512.0
        out = np.zeros((B, 15, 2, Tn))
        out[:, :8], out[:, 9:] = local[:, :8], local[:, 8:14]
        want = gt - gt[:, 8:9]
        return 100.0 * np.abs(out - want).mean() / self.H

    def scores(self, net, st, st_dev=None):
        st_dev = st if st_dev is None else st_dev
        was = net.training
        net.eval()
        r = {"heldout_clean": self.mae(net, st, st_dev, self.clean, self.cases),
             "heldout_noisy": self.mae(net, st, st_dev, self.noisy, self.cases),
             "self_clean": self.mae(net, st, st_dev, self.clean, self.selfs),
             "self_noisy": self.mae(net, st, st_dev, self.noisy, self.selfs)}
        if self.clean3d is not None:
            r.update({"heldout3d_" + k: v for k, v in self.depth(net, st, st_dev, self.clean, self.cases).items()})
        net.train(was)
        return {k: round(float(v), 4) for k, v in r.items()}


# ------------------------------------------------------------------------------ main
def stat_tensors(mean2, std2):
    """The learning space's statistics as the network code takes them: the (15, 3) mean and
    std poses (horizontal, horizontal, vertical) and the (15, 2) ones, float32 tensors."""
    exp3 = lambda s: np.stack([s[:, 0], s[:, 0], s[:, 1]], 1)  # noqa: E731  (15,2) -> (15,3)
    return [torch.from_numpy(v).float() for v in (exp3(mean2), exp3(std2), mean2, std2)]


def load_model(path):
    """A converted model (f16 or f32 safetensors, the bundled one): its state dict (float32),
    2D mean and std poses, and metadata."""
    from safetensors import safe_open
    with safe_open(path, "pt") as f:
        meta = f.metadata() or {}
        sd = {k: f.get_tensor(k).float() for k in f.keys() if k not in ("meanpose", "stdpose")}
        mean3, std3 = f.get_tensor("meanpose").double().numpy(), f.get_tensor("stdpose").double().numpy()
    return sd, mean3[:, [0, 2]], std3[:, [0, 2]], meta


def export(net, mean2, std2, out, meta, dtype="f16"):
    sd = {k: v.detach().cpu() for k, v in net.state_dict().items()}
    convert.convert(sd, mean2, std2, out, dtype, meta)


def main():
    global LEGS_SHARE, BEND_SHARE, BEND_DEG, FRESH_SHARE, BEND_SPINE, TURN_SHARE, TURN_DEG_S
    global FRESH_WIDEN, PORTRAIT_SHARE
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--minutes", type=float, default=55.0)
    p.add_argument("--max-steps", type=int, default=200000)
    p.add_argument("--batch", type=int, default=64)
    p.add_argument("--lr", type=float, default=1e-3)
    p.add_argument("--warmup", type=int, default=200)
    p.add_argument("--beta1", type=float, default=0.5, help="Adam beta1 of the autoencoder (the paper's 0.5)")
    # At the generator's rate the discriminator wins: its loss falls, the adversarial term
    # becomes the largest and the held-out error rises (seen in a 60-minute run at 1e-3).
    p.add_argument("--d-lr", type=float, default=1e-4, help="discriminator peak lr")
    p.add_argument("--threads", type=int, default=2)
    p.add_argument("--device", default="cpu", help="torch device: cpu, or cuda where a GPU is (the data "
                   "is prepared on the CPU, the network runs there)")
    p.add_argument("--pool-cache", metavar="NPZ", help="load the training pool from NPZ if it exists, "
                   "else build it and save it there (for a machine without pybullet or the BVH files)")
    # A resumed leg with the seed of the leg before it draws that leg's batches again: give
    # each leg its own.
    p.add_argument("--seed", type=int, default=0, help="seed of the batches (give each leg its own)")
    p.add_argument("--out", default=os.path.join(HERE, "..", "..", "models", "demo_f16.safetensors"))
    p.add_argument("--work", default=os.path.join(HERE, "..", "..", "target", "train"))
    p.add_argument("--log-every", type=int, default=50)
    p.add_argument("--export", metavar="CKPT", help="only convert a checkpoint of a run to --out")
    p.add_argument("--resume", metavar="CKPT", help="continue a run from its checkpoint (ckpt.pt: weights, "
                   "optimisers, step) or from a converted .safetensors model (weights only, e.g. the "
                   "bundled one); --minutes is then the time of this leg")
    p.add_argument("--w", default="", help="loss weights to override, e.g. pair=10,adv=0 "
                   f"(defaults {W}, pair {PAIR_W}; 0 drops a term)")
    p.add_argument("--scale", default="0.5,2.0", help="range of the global and local limb-scale "
                   "factors of the unsupervised pairs (the paper: 0.5,2.0)")
    p.add_argument("--noise", type=float, default=0.8, help="share of encoder inputs corrupted")
    p.add_argument("--despike", type=float, default=0.0,
                   help="outlier removal of every encoder input at this threshold (0: off; the CLI's 0.12)")
    p.add_argument("--no-mocap", action="store_true", help="DeepMimic clips only (no BVH takes)")
    p.add_argument("--no-aug", action="store_true", help="no motion augmentation (mirrored clips, "
                   "reversed windows, arms and legs from another window, limb bends)")
    p.add_argument("--legs", type=float, default=LEGS_SHARE, help="share of windows whose legs come from "
                   "another window")
    p.add_argument("--bend", type=float, default=BEND_SHARE, help="share of windows whose limbs are bent by "
                   f"smooth random rotations (up to --bend-deg, default {BEND_DEG})")
    p.add_argument("--bend-deg", type=float, default=BEND_DEG)
    p.add_argument("--fresh-bodies", type=float, default=FRESH_SHARE, help="share of skeleton reads on a fresh "
                   "skeleton drawn from the training skeletons' ranges (default: the 24 training skeletons only)")
    p.add_argument("--bend-spine", action="store_true", help="the bends also lean the upper body about the mid-hip")
    p.add_argument("--turn", type=float, default=TURN_SHARE, help="share of windows turning about the vertical "
                   "at a constant rate (up to --turn-deg-s)")
    p.add_argument("--turn-deg-s", type=float, default=TURN_DEG_S)
    p.add_argument("--fresh-widen", type=float, default=FRESH_WIDEN, help="fresh bodies' factor ranges as "
                   "multiples of the training skeletons' (2: twice as far from 1 on each side)")
    p.add_argument("--portrait", type=float, default=PORTRAIT_SHARE, help="share of portrait (9:16) frames")
    p.add_argument("--ema", type=float, default=0.0, help="also keep an exponential moving average of "
                   "the weights with this decay (e.g. 0.999), scored beside them and exported to "
                   "WORK/model_ema_f16.safetensors; 0: none")
    p.add_argument("--eval-every", type=int, default=250, help="held-out scores every N steps")
    a = p.parse_args()
    LEGS_SHARE, BEND_SHARE, BEND_DEG = a.legs, a.bend, a.bend_deg
    FRESH_SHARE, BEND_SPINE, TURN_SHARE, TURN_DEG_S = a.fresh_bodies, a.bend_spine, a.turn, a.turn_deg_s
    FRESH_WIDEN, PORTRAIT_SHARE = a.fresh_widen, a.portrait
    W["pair"], W["pair3d"] = PAIR_W, PAIR3D_W
    for kv in filter(None, a.w.split(",")):
        k, v = kv.split("=")
        if k not in W:
            raise SystemExit(f"unknown loss {k}: one of {list(W)}")
        W[k] = float(v)
    lo, hi = map(float, a.scale.split(","))
    if a.export:
        ck = torch.load(a.export, map_location="cpu", weights_only=False)
        net = Net(OFFICIAL)
        net.load_state_dict(ck["net"])
        export(net, ck["mean2"], ck["std2"], a.out, {"source": "tools/train/train.py checkpoint",
                                                     "steps": str(ck["step"])})
        print(f"wrote {a.out} from step {ck['step']}")
        return
    torch.set_num_threads(a.threads)
    torch.manual_seed(a.seed)
    rng = np.random.default_rng(a.seed)
    os.makedirs(a.work, exist_ok=True)
    t_start = time.time()
    pool = Pool(mocap=not a.no_mocap, aug=not a.no_aug, cache=a.pool_cache)
    if not a.resume:  # a resumed run keeps the statistics it was trained with
        mean2, std2 = stats(pool, np.random.default_rng(a.seed + 1))
        st = stat_tensors(mean2, std2)
    dev = torch.device(a.device)
    net = Net(OFFICIAL).to(dev)
    disc = Discriminator().to(dev)
    opt = torch.optim.Adam(net.parameters(), lr=a.lr, betas=(a.beta1, 0.999))
    d_lr = a.d_lr
    opt_d = torch.optim.Adam(disc.parameters(), lr=d_lr, betas=(0.5, 0.999))
    step, prior_s, prog0 = 0, 0.0, 0.0
    if a.resume and a.resume.endswith(".safetensors"):
        # A converted model (the bundled one, f16 or f32): weights and statistics only; the
        # optimisers start afresh. The step count comes from its metadata.
        sd, mean2, std2, meta = load_model(a.resume)
        net.load_state_dict({k: v.to(dev) for k, v in sd.items()})
        st = stat_tensors(mean2, std2)
        step = int(meta.get("steps", "0"))
        prior_s = 60.0 * float(meta.get("minutes", "0"))
        print(f"resumed weights of {a.resume} (step {step}; fresh optimisers)", flush=True)
    elif a.resume:
        ck = torch.load(a.resume, map_location=dev, weights_only=False)
        net.load_state_dict(ck["net"])
        if "disc" in ck:
            disc.load_state_dict(ck["disc"])
            opt.load_state_dict(ck["opt"])
            opt_d.load_state_dict(ck["opt_d"])
        mean2, std2 = ck["mean2"], ck["std2"]
        st = stat_tensors(mean2, std2)
        step, prior_s = ck["step"], ck.get("seconds", 0.0)
        print(f"resumed {a.resume} at step {step}", flush=True)
    st_dev = [t.to(dev) for t in st]
    # The weights' moving average (a copy of the network), continued from a checkpoint's.
    ema = None
    if a.ema > 0:
        ema = copy.deepcopy(net)
        if a.resume and not a.resume.endswith(".safetensors") and "ema" in ck:
            ema.load_state_dict(ck["ema"])
        ema.requires_grad_(False)
    held = HeldOut(os.path.join(HERE, "..", ".."), dev)
    print(f"pool of {len(pool.x)} clips x {pool.S} skeletons, {int(pool.frames.sum())} frames each, ready in {time.time() - t_start:.1f}s; losses {W}", flush=True)
    log = open(os.path.join(a.work, "log.jsonl"), "a" if a.resume else "w")
    deadline = t_start + a.minutes * 60
    budget = deadline - time.time()
    first = step

    def save():
        torch.save({"net": net.state_dict(), "disc": disc.state_dict(), "opt": opt.state_dict(),
                    "opt_d": opt_d.state_dict(), "step": step, "mean2": mean2, "std2": std2,
                    **({"ema": ema.state_dict()} if ema is not None else {}),
                    "seconds": prior_s + time.time() - t_start}, os.path.join(a.work, "ckpt.pt"))

    while step < a.max_steps and time.time() < deadline:
        # Warm-up, then a cosine decay over the time budget (the step count is not known in
        # advance on a shared machine).
        prog = max((step - first) / max(a.max_steps - first, 1), 1.0 - (deadline - time.time()) / budget)
        lr = a.lr * min(1.0, (step - first + 1) / a.warmup) * (0.01 + 0.99 * 0.5 * (1 + math.cos(math.pi * prog)))
        for o, peak in ((opt, a.lr), (opt_d, d_lr)):
            for g_ in o.param_groups:
                g_["lr"] = lr * peak / a.lr
        x, hs, person = pool.batch(rng, a.batch)
        g = rng.uniform(lo, hi, a.batch)
        s = rng.uniform(lo, hi, (a.batch, 8))
        xt = torch.from_numpy(x).double()
        xp = scale_limbs_batch(xt, torch.from_numpy(g), torch.from_numpy(s))
        xn = torch.from_numpy(corrupt_batch(x, rng, person, a.noise, a.despike)).double()
        xpn = torch.from_numpy(corrupt_batch(xp.numpy().astype(np.float32), rng, person * g, a.noise,
                                             a.despike)).double()
        hs_t = torch.from_numpy(hs)
        z = lambda v: to_learning_batch(v, hs_t, *[t.double() for t in st[2:]]).float()  # noqa: E731
        x_cl, xp_cl, x_in, xp_in = (z(v).to(dev) for v in (xt, xp, xn, xpn))
        pair = None
        if W["pair"] > 0:
            ps_, pt_, pg_, phs, pht, pps, ppt, pg3 = pool.pairs(rng, a.batch)
            zh = lambda v, h: to_learning_batch(torch.from_numpy(v).double(), torch.from_numpy(h),  # noqa: E731
                                                *[t.double() for t in st[2:]]).float().to(dev)
            pair = (zh(corrupt_batch(ps_, rng, pps, a.noise, a.despike), phs),
                    zh(corrupt_batch(pt_, rng, ppt, a.noise, a.despike), pht),
                    zh(pg_, phs), [zh(g, phs) for g in pg3])
        net.train()
        total, L, xr = losses(net, disc, x_in, xp_in, x_cl, xp_cl, st_dev, pair)
        opt.zero_grad(set_to_none=True)
        total.backward()
        opt.step()
        if ema is not None:
            with torch.no_grad():
                for e, w in zip(ema.parameters(), net.parameters()):
                    e.mul_(a.ema).add_(w, alpha=1.0 - a.ema)
        d_loss = torch.zeros(())
        if xr is not None and W["adv"] > 0:
            real, fake = disc(x_cl), disc(xr.detach())
            d_loss = 0.5 * (F.binary_cross_entropy_with_logits(real, torch.ones_like(real))
                            + F.binary_cross_entropy_with_logits(fake, torch.zeros_like(fake)))
            opt_d.zero_grad(set_to_none=True)
            d_loss.backward()
            opt_d.step()
        step += 1
        if step % a.log_every == 0 or step == first + 1:
            rec = {"step": step, "s": round(prior_s + time.time() - t_start, 1), "lr": lr, "total": float(total.detach()),
                   "d": float(d_loss.detach())}
            rec.update({k: round(float(v.detach()), 4) for k, v in L.items()})
            if step % a.eval_every == 0 or step == first + 1:
                rec.update(held.scores(net, st, st_dev))
                if ema is not None:
                    rec.update({"ema_" + k: v for k, v in held.scores(ema, st, st_dev).items()})
            print(json.dumps(rec), flush=True)
            log.write(json.dumps(rec) + "\n")
            log.flush()
        if step % 500 == 0:
            save()
    minutes = (prior_s + time.time() - t_start) / 60
    final = held.scores(net, st, st_dev)
    print(json.dumps({"step": step, "final": final}), flush=True)
    meta = {
        "source": "tools/train/train.py (libtransmomo demo model)",
        "trained_on": "DeepMimic clips from the pybullet 3.2.7 wheel (zlib licence) and BVH takes "
                      "(tools/motion/LICENSE-mocap.md), training split: "
                      + ",".join(pool.names) + f"; {pool.S} training skeletons; random orthographic views; "
                      "unsupervised TransMoMo losses plus supervised cross pairs rendered from the mocap",
        "held_out_clips": ",".join(dm.HELD_OUT_CLIPS + ["bvh/" + n for n in make_data.HELD_OUT_BVH]),
        "steps": str(step), "batch": str(a.batch), "minutes": f"{minutes:.1f}",
        "lr": f"{a.lr} peak (discriminator {d_lr}), {a.warmup}-step warm-up, cosine decay over the time budget",
        "threads": str(a.threads), "losses": json.dumps(W), "K": str(K),
    }
    meta.update({"scale_range": a.scale, "noise_share": str(a.noise), "despike": str(a.despike), "device": str(dev),
                 "motion_aug": f"mirror, reverse {REVERSE}, arms {ARMS_SHARE}, legs {LEGS_SHARE}, "
                               f"bend {BEND_SHARE} (up to {BEND_DEG} deg{', spine too' if BEND_SPINE else ''}), "
                               f"fresh bodies {FRESH_SHARE}, turn {TURN_SHARE} (up to {TURN_DEG_S} deg/s)"
                               if not a.no_aug else "off",
                 "heldout_pytorch": json.dumps(final)})
    save()
    export(net, mean2, std2, a.out, meta)
    if ema is not None:
        ema_final = held.scores(ema, st, st_dev)
        print(json.dumps({"step": step, "final_ema": ema_final}), flush=True)
        out_ema = os.path.join(a.work, "model_ema_f16.safetensors")
        export(ema, mean2, std2, out_ema, {**meta, "weights": f"moving average, decay {a.ema}",
                                           "heldout_pytorch": json.dumps(ema_final)})
        print(f"wrote {out_ema}", flush=True)
    print(f"wrote {a.out} after {step} steps, {minutes:.1f} min", flush=True)


if __name__ == "__main__":
    main()
