"""The learning space of src/skeleton/learning.rs, written once: what the network reads and writes.

Pixels (15, 2, T), y down, are scaled by 512 / frame height; the neck (1) and mid-hip (8)
are rebuilt as the shoulder and hip midpoints; the other 14 joints become offsets from the
mid-hip and the mid-hip row its velocity (0 in frame 0); each row is normalised with the
dataset's mean and std pose, (15, 2) (columns 0 and 2 of the file's (15, 3)): 30 rows.

The transform is one batched torch implementation (`learning_rows`, `to_learning_batch`),
used as it is by the training and tools/train/gen_learning_fixture.py, and on a batch of one
in float64 by the fixtures (`to_learning`), so the Rust pipeline, the training and the
fixtures are all checked against the same code. Every step is an elementwise float64 op,
so the single-sequence numbers are those of a numpy loop.
"""
import math

import numpy as np
import torch

J = 15


def skeleton(x, heights):
    """(B, 15, 2, T) pixels, frame heights (B,) -> learning units (512 / height), with the
    neck and mid-hip rebuilt from the shoulders and hips (what a detector puts there is
    not used)."""
    m = x * (512.0 / heights)[:, None, None, None]
    m = m.clone()
    m[:, 1] = (m[:, 2] + m[:, 5]) / 2
    m[:, 8] = (m[:, 9] + m[:, 12]) / 2
    return m


def learning_rows(x, heights):
    """(B, 15, 2, T) pixels -> the rows before normalisation (B, 15, 2, T): 14 joints
    relative to the mid-hip, then the mid-hip's velocity. The mean and std pose are
    statistics of these."""
    m = skeleton(x, heights)
    local = m - m[:, 8:9]
    vel = torch.zeros_like(m[:, 8])
    vel[..., 1:] = m[:, 8, :, 1:] - m[:, 8, :, :-1]
    return torch.cat([local[:, :8], local[:, 9:], vel[:, None]], 1)


def to_learning_batch(x, heights, mean2, std2):
    """(B, 15, 2, T) pixels -> (B, 30, T) normalised learning space; mean2, std2 (15, 2)."""
    rows = learning_rows(x, heights)
    rows = (rows - mean2[None, :, :, None]) / std2[None, :, :, None]
    return rows.reshape(x.shape[0], 30, -1)


def to_learning(raw, height, mean, std):
    """One sequence (15, 2, T) in a frame `height` pixels high, statistics (15, 3) ->
    (30, T) float64 and the frame-0 mid-hip (2,) in learning units (where `from_learning`
    puts the hip track back)."""
    x = torch.from_numpy(np.asarray(raw, dtype=np.float64))[None]
    h = torch.tensor([height], dtype=torch.float64)
    stats = [torch.from_numpy(np.asarray(s, dtype=np.float64)[:, [0, 2]]) for s in (mean, std)]
    learn = to_learning_batch(x, h, *stats)[0].numpy()
    start = skeleton(x, h)[0, 8, :, 0].numpy().copy()
    return learn, start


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


def rotate_project(X, theta, mean3, std3, mean2, std2):
    """Decoder output (B, 45, T) -> rotate about the vertical by theta, project -> (B, 30, T)
    learning space again (the training's rotated views; theta 0 is the plain projection)."""
    B, _, Tn = X.shape
    v = X.reshape(B, 15, 3, Tn) * std3[None, :, :, None] + mean3[None, :, :, None]
    c, s = math.cos(theta), math.sin(theta)
    h = c * v[:, :, 0] + s * v[:, :, 1]
    p = torch.stack([h, v[:, :, 2]], 2)
    return ((p - mean2[None, :, :, None]) / std2[None, :, :, None]).reshape(B, 30, Tn)
