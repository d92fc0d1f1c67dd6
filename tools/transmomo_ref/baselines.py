"""The rule-based retargeting baselines the library ships (`limb_norm`, `global_norm`,
`median_filter`, `limb_norm_robust`), in numpy float64: the references of
fixtures/baselines_cases.safetensors."""
import numpy as np

from transmomo_ref.limbs import limb_lengths, limb_lengths_quantile, scale_limbs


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
    """The source's limbs scaled to the target's lengths (longest over frames)."""
    la, lb = limb_lengths(xa), limb_lengths(xb)
    return scale_limbs(xa, 1.0, lb / np.maximum(la, 1e-3))


def median_filter(x, radius):
    """Per-coordinate temporal median over windows of 2r+1 frames, shrunk at the ends."""
    T = x.shape[-1]
    out = np.empty(x.shape, dtype=np.float64)
    for t in range(T):
        out[..., t] = np.median(x[..., max(t - radius, 0):t + radius + 1].astype(np.float64), axis=-1)
    return out


def limb_norm_robust(xa, xb, radius, q):
    """`limb_norm` of median-filtered sequences with quantile lengths (outliers ignored)."""
    fa, fb = median_filter(xa, radius), median_filter(xb, radius)
    la, lb = limb_lengths_quantile(fa, q), limb_lengths_quantile(fb, q)
    return scale_limbs(fa, 1.0, lb / np.maximum(la, 1e-3))
