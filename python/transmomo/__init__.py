"""TransMoMo motion retargeting with numpy arrays: a thin layer over libtransmomo's C ABI
(the cffi module `transmomo._native`, generated from include/transmomo.h by maturin).

    import numpy as np, transmomo
    model = transmomo.Model()                      # the bundled demo model
    out = model.retarget(source, target, source_size=(1280, 720), target_size=(1440, 1080),
                         units="source")           # (15, 2, T) arrays in and out

Arrays are `(15, 2, T)` pixels (OpenPose BODY_25's first 15 joints, y down). float32
C-contiguous input is passed without a copy; other float dtypes (float16, float64) and
layouts are converted, and any other dtype (integers, strings, objects) is a TypeError, as
the CLI refuses them. Errors raise `transmomo.Error` with the library's status and message
(a NaN or infinite input names its array). `reading=` takes the names the CLI's `--reading`
takes: "plain" (the default, one run), "recommended" (the CLI's default), or parts joined
by "+" (see README, "Readings"). The GIL is released during
every call into the library (cffi does so), so threads sharing one model run in parallel.
"""
import os
import threading

import numpy as np

from ._native import ffi, lib

__all__ = ["Model", "Target", "Error", "limb_norm", "limb_norm_robust", "global_norm", "fill_missing",
           "smooth", "despike", "reading_flags", "version"]

UNITS = {"official": lib.TM_UNITS_OFFICIAL, "source": lib.TM_UNITS_SOURCE, "target": lib.TM_UNITS_TARGET}
_HERE = os.path.dirname(os.path.abspath(__file__))
DEMO_MODEL = os.path.join(_HERE, "demo_f16.safetensors")


class Error(Exception):
    """A libtransmomo call failed: `status` is the tm_status number."""

    def __init__(self, status, message=None):
        self.status = int(status)
        text = ffi.string(lib.tm_status_str(status)).decode()
        # The loader's messages already start with the status text: say it once.
        if message and message.lower().startswith(text.lower()):
            super().__init__(message)
        else:
            super().__init__(f"{text}: {message}" if message else text)


def _check(status, message=None):
    if status != lib.TM_OK:
        raise Error(status, message)


def version():
    """The library's version string."""
    return ffi.string(lib.tm_version_string()).decode()


def _floats(x, name, finite=True):
    """`x` as a float32 C-contiguous array (no copy when it already is one): float dtypes
    only, every value finite unless `finite` is False (the error names the array)."""
    a = np.asarray(x)
    if a.dtype.kind != "f":
        raise TypeError(f"{name} must hold floats (float16, float32 or float64), got dtype {a.dtype}")
    a = np.ascontiguousarray(a, dtype=np.float32)
    if finite and not np.isfinite(a).all():
        i = int(np.flatnonzero(~np.isfinite(a))[0])
        at = tuple(int(k) for k in np.unravel_index(i, a.shape))
        raise Error(lib.TM_NON_FINITE, f"{name}: value {i} (index {at}) is NaN or infinite")
    return a


def _seq(x, name):
    """A (15, 2, T) float32 C-contiguous array of finite values (no copy when it already is
    one)."""
    a = _floats(x, name)
    if a.ndim != 3 or a.shape[:2] != (15, 2) or a.shape[2] < 1:
        raise ValueError(f"{name} must be (15, 2, T) with T >= 1, got shape {a.shape}")
    return a


def reading_flags(reading):
    """The TM_READING_* flags of a reading name ("plain", "recommended", or parts such as
    "flips+held-edges"), parsed by the library itself, as the CLI parses `--reading`."""
    flags = ffi.new("uint32_t *")
    if not isinstance(reading, str):
        raise TypeError(f"reading must be a name such as 'plain' or 'recommended', got {reading!r}")
    _check(lib.tm_reading_parse(reading.encode(), flags), f"reading {reading!r}")
    return int(flags[0])


def _fp(a):
    return ffi.cast("float *", ffi.from_buffer(a))


class _Workspaces(threading.local):
    """One growing workspace per thread: runs on one model from several threads never share."""

    def get(self, n):
        buf = getattr(self, "buf", None)
        if buf is None or buf.nbytes < n:
            buf = self.buf = np.empty(max(n, 4) // 4 + 16, np.float32)
        return ffi.cast("void *", ffi.from_buffer(buf)), buf.nbytes


def _options(source_size, target_size, units, angles, official_length, reading="plain"):
    o = ffi.new("tm_options *")
    _check(lib.tm_options_default(o))
    if source_size is not None:
        o.source_height = float(source_size[1])
    if target_size is not None:
        o.target_height = float(target_size[1])
    if units not in UNITS:
        raise ValueError(f"units must be one of {sorted(UNITS)}, got {units!r}")
    o.units = UNITS[units]
    if angles is not None:
        if len(angles) != 3:
            raise ValueError("angles must be (ax, ay, az) in radians")
        o.use_angles = 1
        o.angles = [float(v) for v in angles]
    o.official_length = 1 if official_length else 0
    o.reading = reading_flags(reading)
    return o


class Model:
    """A loaded model (immutable; share it between threads). `path=None` loads the bundled
    demo model; `data` (bytes) loads from memory."""

    def __init__(self, path=None, data=None):
        if data is None:
            with open(path or DEMO_MODEL, "rb") as f:
                data = f.read()
        msg = ffi.new("char[512]")
        out = ffi.new("tm_model **")
        _check(lib.tm_model_new(data, len(data), msg, 512, out), ffi.string(msg).decode(errors="replace"))
        self._m = ffi.gc(out[0], lib.tm_model_free)
        self._ws = _Workspaces()

    @property
    def isa(self):
        """The kernels the model runs: "avx512", "avx2" or "generic"."""
        p = ffi.new("const char **")
        _check(lib.tm_model_isa(self._m, p))
        return ffi.string(p[0]).decode()

    def retarget(self, source, target, source_size=None, target_size=None, units="official", angles=None,
                 official_length=False, reading="plain"):
        """The source's motion on the target's body: (15, 2, T_source) (or the official cut
        with `official_length`). Sizes are (width, height) of each video frame (only the
        heights matter; default 512). `units`: "official", "source" or "target" pixels;
        `angles` (radians, relative to the body basis) for a novel view; `reading`: how the
        network reads the source, "plain" (one run, the official computation) or another
        reading by name (the CLI's default is "recommended" on despiked inputs: `despike`)."""
        s, t = _seq(source, "source"), _seq(target, "target")
        o = _options(source_size, target_size, units, angles, official_length, reading)
        ts, tt = s.shape[2], t.shape[2]
        n, wsz = ffi.new("size_t *"), ffi.new("size_t *")
        _check(lib.tm_pipeline_output_frames(self._m, ts, tt, o, n))
        _check(lib.tm_pipeline_workspace_size(self._m, ts, tt, o, wsz))
        out = np.empty((15, 2, n[0]), np.float32)
        ws, wlen = self._ws.get(wsz[0])
        _check(lib.tm_retarget_pixels(self._m, _fp(s), ts, _fp(t), tt, o, _fp(out), out.size, ws, wlen, ffi.NULL))
        return out

    def retarget_joints3d(self, source, target, source_size=None, target_size=None, units="official",
                          official_length=False, stature=None, reading="plain"):
        """The decoder's 3D joints (15, 3, T_source): right-handed, y up (x the image's x,
        y the image's y negated, z towards the camera), in `units`; with `stature` (metres)
        in metres, floor at y = 0 (`tm_joints3d_to_metres`)."""
        s, t = _seq(source, "source"), _seq(target, "target")
        o = _options(source_size, target_size, units, None, official_length, reading)
        ts, tt = s.shape[2], t.shape[2]
        n, wsz = ffi.new("size_t *"), ffi.new("size_t *")
        _check(lib.tm_pipeline_output_frames(self._m, ts, tt, o, n))
        _check(lib.tm_joints3d_workspace_size(self._m, ts, tt, o, wsz))
        out = np.empty((15, 3, n[0]), np.float32)
        ws, wlen = self._ws.get(wsz[0])
        _check(lib.tm_retarget_joints3d(self._m, _fp(s), ts, _fp(t), tt, o, _fp(out), out.size, ws, wlen, ffi.NULL))
        return out if stature is None else joints3d_to_metres(out, stature)

    def target(self, target, target_size=None):
        """Encodes a target performer once for many `Target.retarget` calls."""
        return Target(self, target, target_size)


class Target:
    """A target performer encoded once (its body code): retarget any number of sources."""

    def __init__(self, model, target, target_size=None):
        t = _seq(target, "target")
        height = float(target_size[1]) if target_size is not None else 512.0
        wsz = ffi.new("size_t *")
        _check(lib.tm_target_workspace_size(model._m, t.shape[2], wsz))
        ws, wlen = model._ws.get(wsz[0])
        out = ffi.new("tm_target **")
        _check(lib.tm_target_new(model._m, _fp(t), t.shape[2], height, ws, wlen, out))
        self._t = ffi.gc(out[0], lib.tm_target_free)
        self.model = model

    def retarget(self, source, source_size=None, units="official", angles=None, reading="plain"):
        """As `Model.retarget` with this target: (15, 2, T_source)."""
        m = self.model
        s = _seq(source, "source")
        o = _options(source_size, None, units, angles, False, reading)
        wsz = ffi.new("size_t *")
        _check(lib.tm_source_workspace_size(m._m, s.shape[2], o, wsz))
        out = np.empty((15, 2, s.shape[2]), np.float32)
        ws, wlen = m._ws.get(wsz[0])
        _check(lib.tm_target_retarget(m._m, self._t, _fp(s), s.shape[2], o, _fp(out), out.size, ws, wlen,
                                      ffi.NULL))
        return out


def joints3d_to_metres(joints, stature):
    """3D joints (15, 3, T) in metres for a person `stature` metres tall (see
    `tm_joints3d_to_metres`): floor at y = 0, the first mid-hip at x = z = 0."""
    j = _floats(joints, "joints")
    if j.ndim != 3 or j.shape[:2] != (15, 3):
        raise ValueError(f"joints must be (15, 3, T), got {j.shape}")
    out = np.empty_like(j)
    _check(lib.tm_joints3d_to_metres(_fp(j), j.shape[2], float(stature), _fp(out), out.size, ffi.NULL))
    return out


def limb_norm(source, target):
    """The paper's limb-normalisation baseline: (15, 2, Ts) with the target's limb lengths."""
    s, t = _seq(source, "source"), _seq(target, "target")
    out = np.empty_like(s)
    _check(lib.tm_limb_norm(_fp(s), s.shape[2], _fp(t), t.shape[2], _fp(out), out.size))
    return out


def limb_norm_robust(source, target, radius=2, quantile=0.9):
    """Limb normalisation robust to detector outliers (median filter, quantile lengths)."""
    s, t = _seq(source, "source"), _seq(target, "target")
    out = np.empty_like(s)
    n = ffi.new("size_t *")
    _check(lib.tm_limb_norm_robust_workspace_size(s.shape[2], t.shape[2], n))
    ws = np.empty(n[0] // 4 + 1, np.float32)
    _check(lib.tm_limb_norm_robust(_fp(s), s.shape[2], _fp(t), t.shape[2], radius, quantile, _fp(out), out.size,
                                   ffi.cast("void *", ffi.from_buffer(ws)), ws.nbytes))
    return out


def global_norm(source, target):
    """The Everybody-Dance-Now global transform baseline."""
    s, t = _seq(source, "source"), _seq(target, "target")
    out = np.empty_like(s)
    _check(lib.tm_global_norm(_fp(s), s.shape[2], _fp(t), t.shape[2], _fp(out), out.size))
    return out


def fill_missing(joints, confidence, min_confidence=0.3, mode="linear"):
    """A detector track `(15, 2, T)` with confidences `(15, T)`: joints below
    `min_confidence` filled in time ("linear" or "nearest"). Returns (joints, filled per
    joint)."""
    x = np.array(_floats(joints, "joints", finite=False), order="C", copy=True)
    if x.ndim != 3 or x.shape[:2] != (15, 2):
        raise ValueError(f"joints must be (15, 2, T), got {x.shape}")
    c = _floats(confidence, "confidence", finite=False)
    if c.shape != (15, x.shape[2]):
        raise ValueError(f"confidence must be (15, {x.shape[2]}), got {c.shape}")
    modes = {"linear": lib.TM_FILL_LINEAR, "nearest": lib.TM_FILL_NEAREST}
    if mode not in modes:
        raise ValueError(f"mode must be linear or nearest, got {mode!r}")
    filled = ffi.new("size_t[15]")
    _check(lib.tm_fill_missing(_fp(x), _fp(c), x.shape[2], float(min_confidence), modes[mode], filled))
    return x, np.array(list(filled))


def despike(joints, threshold=0.12):
    """Detector errors in a finite `(15, 2, T)` track, what the `transmomo` tool cleans in
    every input by default: left/right swaps of the upper or lower body undone, and joints
    more than `threshold` person sizes from their 9-frame running median filled in time as
    missing joints are. Returns (joints, mask, swapped): mask `(15, T)` is 0 where an outlier
    was filled, 1 elsewhere; swapped the frames whose upper and lower body were swapped back."""
    x = np.array(_floats(joints, "joints"), order="C", copy=True)
    if x.ndim != 3 or x.shape[:2] != (15, 2):
        raise ValueError(f"joints must be (15, 2, T), got {x.shape}")
    mask = np.empty((15, x.shape[2]), np.float32)
    swapped = ffi.new("size_t[2]")
    _check(lib.tm_despike(_fp(x), x.shape[2], float(threshold), _fp(mask), mask.size, ffi.NULL, swapped))
    return x, mask, (swapped[0], swapped[1])


def smooth(joints, sigma=2.0):
    """Temporal Gaussian (sigma in frames) of a (15, 2|3, T) sequence."""
    x = _floats(joints, "joints")
    if x.ndim != 3 or x.shape[0] != 15 or x.shape[1] not in (2, 3):
        raise ValueError(f"joints must be (15, 2|3, T), got {x.shape}")
    out = np.empty_like(x)
    _check(lib.tm_smooth(_fp(x), x.shape[1], x.shape[2], float(sigma), _fp(out), out.size))
    return out
