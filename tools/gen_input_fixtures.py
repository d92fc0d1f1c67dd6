#!/usr/bin/env python3
"""Reference cases for `transmomo::input` (missing-joint filling and temporal smoothing),
computed with numpy by code written apart from the Rust (loops over gaps, explicit padded
convolution), so the two implementations check each other.

    pip install numpy safetensors
    python tools/gen_input_fixtures.py [--out fixtures/input_cases.safetensors]

Cases `fill_{k}_x`, `fill_{k}_conf`, `fill_{k}_min`, `fill_{k}_linear`, `fill_{k}_nearest`,
`fill_{k}_filled` (frames filled per joint, linear), and `smooth_{k}_x`, `smooth_{k}_sigma`,
`smooth_{k}_out` (dims from the shape), and `despike_{k}_x`, `despike_{k}_threshold`,
`despike_{k}_mask`, `despike_{k}_out`, `despike_{k}_swapped` (left/right swaps undone, detector
outliers found and filled; cases 0 and 1 are noisy held-out renders from fixtures/eval).
"""
import argparse
import math
import os

import numpy as np
from safetensors.numpy import save_file

J = 15
NECK, HIP = 1, 8


def fill(x, conf, min_conf, mode):
    """(15, 2, T) and (15, T): joints below min_conf filled from their confident frames."""
    x = x.astype(np.float64).copy()
    T = x.shape[-1]
    valid = conf >= min_conf
    filled = np.zeros(J, np.int64)
    for j in range(J):
        if j in (NECK, HIP):
            continue
        good = np.flatnonzero(valid[j])
        assert good.size, "fixture joints are seen at least once"
        for t in np.flatnonzero(~valid[j]):
            before, after = good[good < t], good[good > t]
            if before.size and after.size:
                a, b = before[-1], after[0]
                if mode == "linear":
                    x[j, :, t] = x[j, :, a] + (x[j, :, b] - x[j, :, a]) * (t - a) / (b - a)
                else:
                    x[j, :, t] = x[j, :, a] if t - a <= b - t else x[j, :, b]
            else:
                x[j, :, t] = x[j, :, (before[-1] if before.size else after[0])]
            filled[j] += 1
    for j, (a, b) in ((NECK, (2, 5)), (HIP, (9, 12))):
        miss = ~valid[j]
        x[j][:, miss] = 0.5 * (x[a][:, miss] + x[b][:, miss])
        filled[j] = miss.sum()
    return x.astype(np.float32), filled


def smooth(x, sigma):
    """(15, dims, T): Gaussian over time, the sequence continued by point reflection."""
    x = x.astype(np.float64)
    T = x.shape[-1]
    if sigma == 0:
        return x.astype(np.float32)
    r = int(math.ceil(3 * sigma))
    k = np.exp(-np.arange(-r, r + 1) ** 2 / (2 * sigma ** 2))
    k /= k.sum()

    def value(row, t):
        # Unfold reflections x[-k] = 2 x[0] - x[k], x[L + k] = 2 x[L] - x[L - k].
        if T == 1:
            return row[0]
        if t < 0:
            return 2 * row[0] - value(row, -t)
        if t > T - 1:
            return 2 * row[T - 1] - value(row, 2 * (T - 1) - t)
        return row[t]

    out = np.zeros_like(x)
    for j in range(x.shape[0]):
        for c in range(x.shape[1]):
            row = x[j, c]
            padded = np.array([value(row, t) for t in range(-r, T + r)])
            out[j, c] = np.convolve(padded, k, mode="valid")
    return out.astype(np.float32)


SWAP_PAIRS = ([(2, 5), (3, 6), (4, 7)], [(9, 12), (10, 13), (11, 14)])  # (right, left): upper, lower


def unswap(x, pairs, penalty):
    """Left/right labels of one limb chain over the clip, as given (0) or swapped (1): the
    sequence of least frame-to-frame motion plus `penalty` per change, starting or ending
    swapped counting as a change (Viterbi, written as a table of all costs); returns the
    relabelled copy and the frames swapped."""
    T = x.shape[-1]

    def pos(t, lab):
        return [(x[r if lab == 0 else l, :, t], x[l if lab == 0 else r, :, t]) for r, l in pairs]

    total = np.zeros((T, 2))
    total[0] = [0.0, penalty]
    came = np.zeros((T, 2), np.int64)
    for t in range(1, T):
        for s in (0, 1):
            options = []
            for p in (0, 1):
                motion = sum(np.hypot(*(a - pa)) + np.hypot(*(b - pb))
                             for (a, b), (pa, pb) in zip(pos(t, s), pos(t - 1, p)))
                options.append(total[t - 1, p] + motion + (penalty if s != p else 0.0))
            came[t, s] = 0 if options[0] <= options[1] else 1
            total[t, s] = options[came[t, s]]
    lab = np.zeros(T, np.int64)
    lab[-1] = 0 if total[-1, 0] <= total[-1, 1] + penalty else 1  # ending swapped: a change too
    for t in range(T - 1, 0, -1):
        lab[t - 1] = came[t, lab[t]]
    out = x.copy()
    for t in np.flatnonzero(lab):
        for r, l in pairs:
            out[[r, l], :, t] = x[[l, r], :, t]
    return out, int(lab.sum())


def despike(x, threshold, radius=4, swap_penalty=1.0):
    """(15, 2, T): left/right limb swaps undone (`unswap`, penalty in person sizes), then
    joints farther than threshold person sizes from their running median (2 * radius + 1
    frames, ends repeated) are outliers, filled as missing (linear). The person size is the
    input's. Returns (mask, cleaned, frames swapped: arms, legs)."""
    x = x.astype(np.float64)
    T = x.shape[-1]
    idx = np.clip(np.arange(T)[:, None] + np.arange(-radius, radius + 1)[None], 0, T - 1)

    def running_median(v):
        return np.median(v[..., idx], axis=-1)                              # (15, 2, T)

    med = running_median(x)
    side = (med.max(axis=0) - med.min(axis=0)).max(axis=0)                 # (T,)
    size = np.quantile(side, 0.9)
    swapped = [0, 0]
    if size > 0:
        for k, pairs in enumerate(SWAP_PAIRS):
            x, swapped[k] = unswap(x, pairs, swap_penalty * size)
    dev = np.sqrt(((x - running_median(x)) ** 2).sum(axis=1))              # (15, T)
    mask = np.where((size > 0) & (dev > threshold * size), 0.0, 1.0)
    mask[mask.sum(axis=1) == 0] = 1.0
    out, _ = fill(x, mask, 0.5, "linear")
    return mask.astype(np.float32), out, swapped


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--out", default=os.path.join(here, "..", "fixtures", "input_cases.safetensors"))
    a = p.parse_args()
    rng = np.random.default_rng(7)
    c = {}
    for k, T in enumerate([40, 9, 1]):
        t = np.arange(T)
        base = rng.uniform(100, 600, (J, 2, 1)) + 30 * np.sin(0.2 * t + rng.uniform(0, 6, (J, 2, 1)))
        conf = rng.uniform(0.4, 1.0, (J, T))
        if T > 1:
            # Gaps: one inside, one at each end, a whole empty frame, neck missing often.
            for j in rng.choice(J, 6, replace=False):
                s = rng.integers(0, T)
                conf[j, s:s + rng.integers(1, max(2, T // 3))] = rng.uniform(0, 0.25)
            conf[3, :2] = 0.0
            conf[11, -3:] = 0.05
            conf[:, T // 2] = 0.0
            conf[NECK, ::2] = 0.1
            conf[4, T // 2 + 1] = np.nan
        x = base.copy()
        # What detectors write for joints they did not find: 0, and NaN where conf is NaN.
        x[np.broadcast_to((conf < 0.3)[:, None, :], x.shape)] = 0.0
        x[np.broadcast_to(np.isnan(conf)[:, None, :], x.shape)] = np.nan
        conf_cmp = np.where(np.isnan(conf), -1.0, conf)
        lin, filled = fill(x, conf_cmp, 0.3, "linear")
        near, _ = fill(x, conf_cmp, 0.3, "nearest")
        c[f"fill_{k}_x"] = x.astype(np.float32)
        c[f"fill_{k}_conf"] = conf.astype(np.float32)
        c[f"fill_{k}_min"] = np.array([0.3], np.float32)
        c[f"fill_{k}_linear"] = lin
        c[f"fill_{k}_nearest"] = near
        c[f"fill_{k}_filled"] = filled.astype(np.float32)
    for k, (T, dims, sigma) in enumerate([(40, 2, 2.0), (40, 3, 1.5), (5, 2, 2.0), (1, 2, 2.0), (64, 2, 0.6)]):
        t = np.arange(T)
        x = rng.uniform(-50, 50, (J, dims, 1)) + 4.0 * t + rng.normal(0, 3, (J, dims, T))
        c[f"smooth_{k}_x"] = x.astype(np.float32)
        c[f"smooth_{k}_sigma"] = np.array([sigma], np.float32)
        c[f"smooth_{k}_out"] = smooth(x.astype(np.float32), sigma)
    noisy = np.load(os.path.join(here, "..", "fixtures", "eval", "noisy.npy"))
    walk = np.arange(40)
    synth = 300 + 40 * np.arange(J)[:, None, None] * np.array([0.3, 1.0])[None, :, None] \
        + np.stack([6.0 * walk, 20 * np.sin(0.3 * walk)])[None] + rng.normal(0, 2, (J, 2, 40))
    synth[4, :, 10:13] += [[90.0], [-60.0]]   # a wrist jump of three frames
    synth[11, :, 25] += [-110.0, 0.0]         # an ankle jump of one frame
    synth[0, :, 0:2] += [[50.0], [50.0]]      # at the start: the repeated end hides it
    synth[13, :, 36:40] += [[0.0], [80.0]]    # to the end
    still = np.broadcast_to(rng.uniform(200, 800, (J, 2, 1)), (J, 2, 12))
    # Swaps, as detectors make them: the upper body's left and right labels trade places for
    # 6 frames, the lower body's for 12, on a walk whose left side is 150 px to the right.
    body = synth.copy()
    body[[5, 6, 7, 12, 13, 14], 0] += 150.0
    swaps = body.copy()
    swaps[[2, 3, 4, 5, 6, 7], :, 20:26] = body[[5, 6, 7, 2, 3, 4], :, 20:26]
    swaps[[9, 10, 11, 12, 13, 14], :, 5:17] = body[[12, 13, 14, 9, 10, 11], :, 5:17]
    cases = [(noisy[3, 0], 0.12), (noisy[0, 1], 0.12), (synth, 0.12), (synth, 0.3),
             (synth[..., :3], 0.12), (synth[..., :1], 0.12), (still, 0.12), (swaps, 0.12),
             (swaps[..., :24], 0.12)]
    for k, (x, th) in enumerate(cases):
        x = np.ascontiguousarray(x, np.float32)
        mask, out, swapped = despike(x, th)
        c[f"despike_{k}_x"] = x
        c[f"despike_{k}_threshold"] = np.array([th], np.float32)
        c[f"despike_{k}_mask"] = mask
        c[f"despike_{k}_out"] = out
        c[f"despike_{k}_swapped"] = np.array(swapped, np.float32)
    save_file({k: np.ascontiguousarray(v) for k, v in c.items()}, a.out)
    print(f"wrote {a.out}: {len(c)} tensors")


if __name__ == "__main__":
    main()
