"""The library's whole pixel pipeline in PyTorch and numpy (the reference of the `p_*`
fixture cases): learning space, padding to lengths the network takes, retargeting, and
back to pixels in the official, source or target units, optionally from another view."""
import numpy as np
import torch

from transmomo_ref.learning import J, from_learning, to_learning
from transmomo_ref.net import min_len, motion_ok
from transmomo_ref.view import rotate_project_torch


def mirror(x, n):
    """(C, T) -> (C, n) by reflection without repeating the edge (ReflectionPad1d style)."""
    T = x.shape[-1]
    if T == 1:
        return np.repeat(x, n, axis=-1)
    p = 2 * (T - 1)
    idx = [(t % p) if (t % p) < T else p - (t % p) for t in range(n)]
    return x[:, idx]


def hold_frames(cfg):
    """Frames `hold_edges` holds at each end: the motion encoder's total stride."""
    return cfg["motion"]["s"] ** (len(cfg["motion"]["ch"]) - 1)


def pipeline(net, cfg, mean, std, src, tgt, hs, ht, units="official", angles=None, official_length=False,
             joints3d=False, hold_edges=False):
    """Source (15, 2, Ts) in a frame hs high retargeted onto the body of target (15, 2, Tt)
    (frame ht high) -> (15, 2, Ts) float32 pixels; with `joints3d`, the decoder's 3D joints
    (15, 3, Ts) instead: the hip track of the 2D result, right-handed with y up
    (x, -image y, -depth), in the same units (depth from the first hip in target units).
    `hold_edges`: the network reads the source with its first pixel frame repeated
    `hold_frames(cfg)` times before it and its last after it, and its output is cropped to
    the source's frames before the return to pixels (the hip track starting there)."""
    ts, tt = src.shape[-1], tgt.shape[-1]
    if official_length:
        ts = tt = 8 * (min(ts, tt, 120) // 8)
        src, tgt = src[..., :ts], tgt[..., :tt]
    su, tu = 512.0 / hs, 512.0 / ht
    h = hold_frames(cfg) if hold_edges else 0
    run = np.concatenate([np.repeat(src[..., :1], h, -1), src, np.repeat(src[..., -1:], h, -1)], -1)
    ls, start = to_learning(run, hs, mean, std)
    lt, tstart = to_learning(tgt, ht, mean, std)
    n = ts + 2 * h
    tm = next(t for t in range(n, n + 4096) if motion_ok(cfg, t))
    tv, tb = max(n, min_len(cfg, "view")), max(tt, min_len(cfg, "body"))
    f = lambda a: torch.from_numpy(a[None]).float()  # noqa: E731
    with torch.no_grad():
        dec = net.cross3d(f(mirror(ls, tm)), f(mirror(lt, tb)), f(mirror(ls, tv)))[0].numpy()[:, h:h + ts]
    if joints3d:
        assert angles is None
        w = from_learning(dec, 3, np.array([start[0], 0.0, start[1]]), mean, std)  # x, depth, vertical
        if units == "source":
            w = w / su
        elif units == "target":
            w = (w - w[8:9, :, :1]) / tu + (np.array([tstart[0], 0.0, tstart[1]]) / tu)[None, :, None]
        return np.stack([w[:, 0], -w[:, 2], -w[:, 1]], 1).astype(np.float32)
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
