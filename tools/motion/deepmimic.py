"""DeepMimic motion clips (as shipped in the `pybullet` wheel) to 2D skeletons.

Our own forward kinematics for `pybullet_data/humanoid/humanoid.urdf` driven by the
`data/motions/*.txt` clips: per frame `[dt, root xyz, root quat, chest quat, neck quat,
r_hip quat, r_knee angle, r_ankle quat, r_shoulder quat, r_elbow angle, l_hip quat,
l_knee angle, l_ankle quat, l_shoulder quat, l_elbow angle]` (quaternions w, x, y, z;
knees and elbows turn about their local z axis). World frame: y up, the humanoid faces +x
with its right side at +z; the URDF is drawn at 4x and loaded at scale 0.25 (metres).

Output joints are the 15 of src/joints.rs (OpenPose BODY_25's first 15). The humanoid has no
nose: it is a point on the head sphere, in front of its centre. Neck (1) and MidHip (8)
are the shoulder and hip midpoints, which is what the learning space makes of them anyway.

Skeletons differ by 8 per-limb factors (neck/head, shoulder width, upper arm, forearm,
spine, pelvis width, thigh, shin) and a global factor; the root track scales with the leg
length (strides follow the legs) and every sequence is shifted so its lowest point stays on
the ground. Cameras are orthographic: yaw about the vertical, a small pitch, one pixel scale
for every skeleton so that body size differences stay visible.
"""
import functools
import json
import math
import os
import xml.etree.ElementTree as ET

import numpy as np

URDF_SCALE = 0.25
FPS = 30.0
J = 15

# Spherical (4) and revolute (1) joints in file order, and their URDF parents.
DOFS = [("chest", 4), ("neck", 4), ("right_hip", 4), ("right_knee", 1), ("right_ankle", 4),
        ("right_shoulder", 4), ("right_elbow", 1), ("left_hip", 4), ("left_knee", 1),
        ("left_ankle", 4), ("left_shoulder", 4), ("left_elbow", 1)]
# Nose: a point on the head (neck link frame, URDF units): head sphere centre is (0, 0.7, 0)
# with radius 0.41.
NOSE_OFFSET = np.array([0.40, 0.62, 0.0])
# Limb-factor groups, in the limb-scaling coefficient order of src/skeleton/limbs.rs.
GROUPS = ["neck", "shoulders", "arms", "forearms", "spine", "pelvis", "thighs", "shins"]

HELD_OUT_CLIPS = ["humanoid3d_dance_b", "humanoid3d_jump", "humanoid3d_punch", "humanoid3d_spinkick",
                  "walker/turn_right1"]


def data_path():
    import pybullet_data  # the wheel only ships data; nothing of pybullet itself runs

    return pybullet_data.getDataPath()


def clip_names():
    root = os.path.join(data_path(), "data", "motions")
    names = [f[:-4] for f in sorted(os.listdir(root)) if f.startswith("humanoid3d_") and f.endswith(".txt")]
    names += ["walker/" + f[:-4] for f in sorted(os.listdir(os.path.join(root, "walker"))) if f.endswith(".txt")]
    return names


@functools.lru_cache(maxsize=None)
def urdf_offsets():
    """Joint origins (metres) in the parent link frame, keyed by child joint name."""
    with open(os.path.join(data_path(), "humanoid", "humanoid.urdf"), "rb") as f:
        text = f.read().replace(b"\0", b"")  # the shipped file ends in NUL padding
    out = {}
    for j in ET.fromstring(text).iter("joint"):
        xyz = j.find("origin").get("xyz").split()
        out[j.get("name")] = np.array([float(v) for v in xyz]) * URDF_SCALE
    return out


# ------------------------------------------------------------------- quaternions (w,x,y,z)
def qmul(a, b):
    aw, ax, ay, az = np.moveaxis(a, -1, 0)
    bw, bx, by, bz = np.moveaxis(b, -1, 0)
    return np.stack([aw * bw - ax * bx - ay * by - az * bz, aw * bx + ax * bw + ay * bz - az * by,
                     aw * by - ax * bz + ay * bw + az * bx, aw * bz + ax * by - ay * bx + az * bw], -1)


def qrot(q, v):
    """Rotate vectors v (..., 3) by unit quaternions q (..., 4)."""
    w, u = q[..., :1], q[..., 1:]
    t = 2.0 * np.cross(u, v)
    return v + w * t + np.cross(u, t)


def qnorm(q):
    return q / np.linalg.norm(q, axis=-1, keepdims=True)


def qaxis(axis, angle):
    angle = np.asarray(angle, dtype=np.float64)[..., None]
    return np.concatenate([np.cos(angle / 2), np.sin(angle / 2) * np.asarray(axis, dtype=np.float64)], -1)


def slerp(a, b, t):
    d = np.sum(a * b, -1, keepdims=True)
    b = np.where(d < 0, -b, b)
    d = np.abs(d)
    t = t[..., None] if np.ndim(t) else t
    lin = d > 0.9995
    th = np.arccos(np.clip(d, -1, 1))
    s = np.sin(th)
    s = np.where(lin, 1.0, s)
    wa = np.where(lin, 1 - t, np.sin((1 - t) * th) / s)
    wb = np.where(lin, t, np.sin(t * th) / s)
    return qnorm(wa * a + wb * b)


def yaw_of(q):
    fwd = qrot(q, np.array([1.0, 0.0, 0.0]))
    return math.atan2(-fwd[2], fwd[0])


# --------------------------------------------------------------------------- clips
class Clip:
    """One motion: root positions (n, 3), local rotations (n, 13, 4) with the root first,
    frame times (n,), whether it loops."""

    def __init__(self, name):
        path = os.path.join(data_path(), "data", "motions", name + ".txt")
        with open(path) as f:
            d = json.load(f)
        fr = np.asarray(d["Frames"], dtype=np.float64)
        self.name = name
        self.loop = d.get("Loop", "none") == "wrap"
        dt = fr[:, 0]
        self.times = np.concatenate([[0.0], np.cumsum(dt[:-1])])
        self.root = fr[:, 1:4]
        rots = [qnorm(fr[:, 4:8])]
        i = 8
        for name_, n in DOFS:
            if n == 4:
                rots.append(qnorm(fr[:, i:i + 4]))
            else:
                rots.append(qaxis([0.0, 0.0, 1.0], fr[:, i]))
            i += n
        assert i == fr.shape[1] == 44, (name, fr.shape)
        self.rots = np.stack(rots, 1)

    @property
    def duration(self):
        return self.times[-1]

    def frames(self):
        """Natural length at FPS."""
        return int(math.floor(self.duration * FPS)) + 1

    def sample(self, t):
        """Root positions and rotations at times t (seconds, any range): looping clips
        repeat cycle after cycle, each continuing where the last ended (heading included);
        the others play forwards and backwards."""
        t = np.asarray(t, dtype=np.float64)
        D = self.duration
        if self.loop:
            k = np.floor(t / D).astype(int)
            tl = t - k * D
        else:
            k = np.zeros(t.shape, dtype=int)
            p = np.mod(t, 2 * D)
            tl = np.where(p > D, 2 * D - p, p)
        i = np.clip(np.searchsorted(self.times, tl, side="right") - 1, 0, len(self.times) - 2)
        a = (tl - self.times[i]) / np.maximum(self.times[i + 1] - self.times[i], 1e-9)
        a = np.clip(a, 0, 1)
        root = self.root[i] * (1 - a[:, None]) + self.root[i + 1] * a[:, None]
        rots = slerp(self.rots[i], self.rots[i + 1], np.repeat(a[:, None], self.rots.shape[1], 1))
        if self.loop:
            # Cycle transform: yaw about y by the heading change, then the horizontal shift.
            dyaw = yaw_of(self.rots[-1, 0]) - yaw_of(self.rots[0, 0])
            for c in np.unique(k):
                sel = k == c
                r, q = root[sel], rots[sel, 0]
                for _ in range(abs(c)):
                    if c > 0:
                        r, q = self._next_cycle(r, q, dyaw)
                    else:
                        r, q = self._prev_cycle(r, q, dyaw)
                root[sel], rots[sel, 0] = r, q
        return root, rots

    def _next_cycle(self, r, q, dyaw):
        p0, p1 = self.root[0], self.root[-1]
        qy = qaxis([0.0, 1.0, 0.0], dyaw)
        d = r - np.array([p0[0], 0.0, p0[2]])
        r = qrot(np.broadcast_to(qy, d.shape[:-1] + (4,)), d) + np.array([p1[0], 0.0, p1[2]])
        return r, qmul(np.broadcast_to(qy, q.shape), q)

    def _prev_cycle(self, r, q, dyaw):
        p0, p1 = self.root[0], self.root[-1]
        qy = qaxis([0.0, 1.0, 0.0], -dyaw)
        d = r - np.array([p1[0], 0.0, p1[2]])
        r = qrot(np.broadcast_to(qy, d.shape[:-1] + (4,)), d) + np.array([p0[0], 0.0, p0[2]])
        return r, qmul(np.broadcast_to(qy, q.shape), q)


# ------------------------------------------------------------------- skeletons and FK
def base_skeleton():
    off = urdf_offsets()
    return {k: off[k] for k in ["chest", "neck", "right_hip", "right_knee", "right_ankle", "right_shoulder",
                                "right_elbow", "right_wrist", "left_hip", "left_knee", "left_ankle",
                                "left_shoulder", "left_elbow", "left_wrist"]}


def scaled_offsets(factors, glob):
    """Bone offsets for limb factors (8, GROUPS order) and a global factor."""
    f = dict(zip(GROUPS, factors))
    o = {k: v.copy() for k, v in base_skeleton().items()}
    o["nose"] = NOSE_OFFSET * URDF_SCALE * f["neck"]
    o["chest"][1] *= f["spine"]
    o["neck"][1] *= f["spine"]
    for side in ("right", "left"):
        sh = o[side + "_shoulder"]
        sh[1] *= f["spine"]
        sh[[0, 2]] *= f["shoulders"]
        o[side + "_elbow"] *= f["arms"]
        o[side + "_wrist"] *= f["forearms"]
        o[side + "_hip"] *= f["pelvis"]
        o[side + "_knee"] *= f["thighs"]
        o[side + "_ankle"] *= f["shins"]
    for k in o:
        o[k] = o[k] * glob
    return o


def leg_ratio(factors, glob):
    base = base_skeleton()
    lt, ls = np.linalg.norm(base["right_knee"]), np.linalg.norm(base["right_ankle"])
    f = dict(zip(GROUPS, factors))
    return glob * (f["thighs"] * lt + f["shins"] * ls) / (lt + ls)


def fk(root, rots, factors=np.ones(8), glob=1.0):
    """World joints (T, 15, 3) of a skeleton performing (root, rots), root scaled with the
    legs; not yet put on the ground."""
    o = scaled_offsets(factors, glob)
    rr = rots[:, 0]
    T = root.shape[0]
    pos = root * leg_ratio(factors, glob)

    def child(ppos, prot, off, local):
        p = ppos + qrot(prot, np.broadcast_to(off, (T, 3)))
        return p, (qmul(prot, local) if local is not None else prot)

    R = {n: rots[:, i + 1] for i, (n, _) in enumerate(DOFS)}
    chest_p, chest_q = child(pos, rr, o["chest"], R["chest"])
    neck_p, neck_q = child(chest_p, chest_q, o["neck"], R["neck"])
    nose_p, _ = child(neck_p, neck_q, o["nose"], None)
    out = np.zeros((T, J, 3))
    out[:, 0] = nose_p
    for side, (sh, el, wr, hp, kn, an) in (("right", (2, 3, 4, 9, 10, 11)), ("left", (5, 6, 7, 12, 13, 14))):
        s_p, s_q = child(chest_p, chest_q, o[side + "_shoulder"], R[side + "_shoulder"])
        e_p, e_q = child(s_p, s_q, o[side + "_elbow"], R[side + "_elbow"])
        w_p, _ = child(e_p, e_q, o[side + "_wrist"], None)
        h_p, h_q = child(pos, rr, o[side + "_hip"], R[side + "_hip"])
        k_p, k_q = child(h_p, h_q, o[side + "_knee"], R[side + "_knee"])
        a_p, _ = child(k_p, k_q, o[side + "_ankle"], None)
        out[:, sh], out[:, el], out[:, wr] = s_p, e_p, w_p
        out[:, hp], out[:, kn], out[:, an] = h_p, k_p, a_p
    out[:, 1] = (out[:, 2] + out[:, 5]) / 2
    out[:, 8] = (out[:, 9] + out[:, 12]) / 2
    return out


def perform(clip, t, factors=np.ones(8), glob=1.0):
    """World joints (T, 15, 3) of `clip` at times t on a skeleton, lowest point on the
    ground level the base skeleton has there (feet stay on the floor)."""
    root, rots = clip.sample(t)
    base = fk(root, rots)
    x = fk(root, rots, factors, glob)
    x[..., 1] += base[..., 1].min() - x[..., 1].min()
    return x


# ---------------------------------------------------------------------------- cameras
def camera(yaw, pitch):
    """Orthographic camera basis (right, up) rows, world y up; pitch > 0 looks down."""
    f = np.array([0.0, -math.sin(pitch), -math.cos(pitch)])
    u = np.array([0.0, math.cos(pitch), -math.sin(pitch)])
    qy = qaxis([0.0, 1.0, 0.0], yaw)
    f, u = qrot(qy, f), qrot(qy, u)
    return np.stack([np.cross(f, u), u])


def project(x, yaw, pitch, centre, px_per_m, size):
    """World joints (T, 15, 3) -> pixels (15, 2, T) float32, y down; `centre` (3,) lands
    at the middle of a (w, h) frame."""
    w, h = size
    ru = camera(yaw, pitch)
    uv = (x - centre) @ ru.T * px_per_m
    px = np.empty(uv.shape)
    px[..., 0] = w / 2 + uv[..., 0]
    px[..., 1] = h / 2 - uv[..., 1]
    return np.ascontiguousarray(px.transpose(1, 2, 0)).astype(np.float32)


def corrupt(x, rng, person_px, sigma=0.01, outlier_rate=1 / 16, outlier_len=(1, 4), outlier_mag=(0.1, 0.3)):
    """Detector-like corruption of a (15, 2, T) pixel sequence: Gaussian jitter of `sigma`
    person heights on every coordinate, and about `outlier_rate * T` events where one joint
    jumps `outlier_mag` person heights away for a few frames."""
    x = x.astype(np.float64).copy()
    T = x.shape[-1]
    x += rng.normal(0.0, sigma * person_px, size=x.shape)
    for _ in range(rng.poisson(outlier_rate * T)):
        j = rng.integers(J)
        n = rng.integers(outlier_len[0], outlier_len[1] + 1)
        t0 = rng.integers(0, max(T - n, 0) + 1)
        ang = rng.uniform(0, 2 * math.pi)
        mag = rng.uniform(*outlier_mag) * person_px
        x[j, 0, t0:t0 + n] += mag * math.cos(ang)
        x[j, 1, t0:t0 + n] += mag * math.sin(ang)
    return x.astype(np.float32)


def standing_height(factors=np.ones(8), glob=1.0):
    """Nose-to-ankle height (metres) of a skeleton in the clips' rest pose."""
    o = scaled_offsets(factors, glob)
    up = o["chest"][1] + o["neck"][1] + o["nose"][1]
    down = -(o["right_knee"][1] + o["right_ankle"][1])
    return up + down
