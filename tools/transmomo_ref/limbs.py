"""The limbs of src/skeleton/limbs.rs: the 14 child-parent joint pairs, limb scaling (the training's and the
library's `scale_limbs`) and per-group limb lengths (what limb normalisation matches).

A limb's 8 scale groups are `COEF`; scaling limb l moves every joint below it (`BELOW[l]`)
by the change of that limb, limbs taken from the mid-hip outward (`ORDER`)."""
import math

import numpy as np
import torch

# (child, parent) of each limb.
PAIRS = [(0, 1), (2, 1), (3, 2), (4, 3), (5, 1), (6, 5), (7, 6), (1, 8), (9, 8), (10, 9), (11, 10),
         (12, 8), (13, 12), (14, 13)]
COEF = [0, 1, 2, 3, 1, 2, 3, 4, 5, 6, 7, 5, 6, 7]
BELOW = [[0], [2, 3, 4], [3, 4], [4], [5, 6, 7], [6, 7], [7], [0, 1, 2, 3, 4, 5, 6, 7], [9, 10, 11], [10, 11],
         [11], [12, 13, 14], [13, 14], [14]]
ORDER = [7, 1, 4, 2, 5, 3, 6, 0, 8, 11, 9, 12, 10, 13]


def limbs_of(x):
    """(15, D, T) joints -> (14, D, T) limb vectors, child minus parent."""
    return np.stack([x[c] - x[p] for c, p in PAIRS])


def scale_limbs(x, g, s):
    """One sequence (15, D, T), global factor g, group factors s (8,) -> float64, each limb
    times g * s[group] (multiplied in that order: the fixtures' numbers)."""
    x = x.astype(np.float64)
    limbs = limbs_of(x)
    out = x.copy()
    for l in ORDER:
        out[BELOW[l]] += limbs[l] * g * s[COEF[l]] - limbs[l]
    return out


def scale_limbs_batch(x, g, s):
    """Batched torch (B, 15, D, T) with g (B,), s (B, 8): the training's augmentation. The
    factor g * s[group] is formed first, so the last bit can differ from `scale_limbs`."""
    limbs = torch.stack([x[:, c] - x[:, p] for c, p in PAIRS], 1)
    out = x.clone()
    for l in ORDER:
        f = (g * s[:, COEF[l]])[:, None, None]
        out[:, BELOW[l]] += (limbs[:, l] * f - limbs[:, l])[:, None]
    return out


def limb_lengths(x):
    """(15, D, T) -> (8,): each group's longest limb over frames, left/right paired by max."""
    limbs = limbs_of(x.astype(np.float64))
    longest = np.linalg.norm(limbs, axis=1).max(-1)
    out = np.zeros(8)
    for l, c in enumerate(COEF):
        out[c] = max(out[c], longest[l])
    return out


def limb_lengths_quantile(x, q):
    """Each limb's length at rank ceil(q*T) over frames; left/right paired by max."""
    limbs = limbs_of(x.astype(np.float64))
    lens = np.sort(np.linalg.norm(limbs, axis=1), axis=-1)
    T = x.shape[-1]
    k = min(max(int(math.ceil(q * T)), 1), T) - 1
    out = np.zeros(8)
    for l, c in enumerate(COEF):
        out[c] = max(out[c], lens[l, k])
    return out
