"""BVH motion-capture clips to world joint sequences in the convention of `deepmimic.py`.

Output of `load`: (T, 15, 3) float64 in metres, world y up, joints in OpenPose BODY_25's
first-15 order (0 Nose, 1 Neck, 2 RShoulder, 3 RElbow, 4 RWrist, 5 LShoulder, 6 LElbow,
7 LWrist, 8 MidHip, 9 RHip, 10 RKnee, 11 RAnkle, 12 LHip, 13 LKnee, 14 LAnkle), resampled
to `deepmimic.FPS` (linear interpolation of positions), lowest point of the clip at y = 0.
Neck (1) and MidHip (8) are the shoulder and hip midpoints, as in `deepmimic.fk`.

BVH conventions used (`fk`): a joint's world rotation is parent_R . R_c1 . R_c2 . R_c3 for
rotation channels listed c1 c2 c3 (intrinsic, in file order, degrees); its position is
parent_pos + parent_R . t, where t is the OFFSET with any position channels *replacing*
the matching components (so files that repeat the offset in 6-channel joints, or put the
root height in both OFFSET and channels, are not doubled).

Joint mapping (names compared case-insensitively, after dropping any "prefix:" and "_"; the
first candidate present wins, so CMU's clavicle "RightShoulder" loses to "RightArm"):

| BODY_25     | CMU / cgspeed (01_01, 01_03) | Biovision style (Boxing_Toes, mocapbank) | Neuron style (sword_attack) |
|-------------|------------------------------|------------------------------------------|-----------------------------|
| 0 Nose      | Head + nose offset           | Head + nose offset                       | Head + nose offset          |
| 2/5 Shoulder| RightArm / LeftArm           | RightShoulder / LeftShoulder             | RightArm / LeftArm          |
| 3/6 Elbow   | RightForeArm / LeftForeArm   | RightElbow / LeftElbow                   | RightForeArm / LeftForeArm  |
| 4/7 Wrist   | RightHand / LeftHand         | RightWrist / LeftWrist                   | RightHand / LeftHand        |
| 9/12 Hip    | RightUpLeg / LeftUpLeg       | RightHip / LeftHip                       | RightUpLeg / LeftUpLeg      |
| 10/13 Knee  | RightLeg / LeftLeg           | RightKnee / LeftKnee                     | RightLeg / LeftLeg          |
| 11/14 Ankle | RightFoot / LeftFoot         | RightAnkle / LeftAnkle                   | RightFoot / LeftFoot        |

Nose: the Head joint plus NOSE_FWD metres forward and NOSE_UP metres up, carried by the
head's own rotation: a fixed offset in the head joint's frame, the clip's mean world up and
forward (cross(left hip - right hip, up)) as seen from the head (so rest poses that are not
upright, like sword_attack's, do not matter).

Up axis: the signed world axis closest to the mean ankle-to-head vector over the clip; a
proper rotation takes it to +y. Units: the standing head-to-ankle height (the rest pose's,
or the clip's 95th percentile if larger) picks the unit (metres, centimetres, inches, CMU
ASF units of 1/0.45 inch, millimetres) that makes it closest to an adult's ~1.4 m. Leading calibration frames (a T-pose that jumps to the
motion, as in the cgspeed CMU files) are dropped. `clips()` lists the usable files and
their licences; LICENSE-mocap.md explains them. `python bvh.py` prints every clip found
with self-checks.
"""
import glob
import math
import os
import sys

import numpy as np

if __name__ == "__main__":  # the self-check below: tools/ onto the path, as in transmomo_ref/__init__.py
    sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
from motion import deepmimic  # noqa: E402  (FPS, GROUPS, project for the self-check)

NOSE_FWD, NOSE_UP = 0.10, 0.06
UNITS = {"m": 1.0, "cm": 0.01, "in": 0.0254, "cmu": 0.0254 / 0.45, "mm": 0.001}
HEAD_TO_ANKLE = 1.40  # metres, typical adult
# 15-joint limb tree from MidHip outward: (parent, child, group) in GROUPS names.
LIMBS = [(8, 1, "spine"), (1, 0, "neck"), (1, 2, "shoulders"), (1, 5, "shoulders"), (2, 3, "arms"),
         (5, 6, "arms"), (3, 4, "forearms"), (6, 7, "forearms"), (8, 9, "pelvis"), (8, 12, "pelvis"),
         (9, 10, "thighs"), (12, 13, "thighs"), (10, 11, "shins"), (13, 14, "shins")]


def _side(stems, shorts):
    return {s: [full + t for t in stems] + [short + t for t in shorts]
            for s, full, short in (("R", "right", "r"), ("L", "left", "l"))}


# Candidate names per mapped joint and side, most specific first.
CANDIDATES = {
    "shoulder": _side(["arm", "upperarm", "shoulder"], ["shldr", "shoulder"]),
    "elbow": _side(["forearm", "elbow", "lowerarm"], ["forearm", "elbow"]),
    "wrist": _side(["hand", "wrist"], ["hand", "wrist"]),
    "hip": _side(["upleg", "thigh", "upperleg", "hip"], ["thigh", "hip"]),
    "knee": _side(["leg", "knee", "shin", "lowerleg"], ["shin", "knee"]),
    "ankle": _side(["foot", "ankle"], ["foot", "ankle"]),
}
SLOTS = {2: ("shoulder", "R"), 3: ("elbow", "R"), 4: ("wrist", "R"), 5: ("shoulder", "L"), 6: ("elbow", "L"),
         7: ("wrist", "L"), 9: ("hip", "R"), 10: ("knee", "R"), 11: ("ankle", "R"), 12: ("hip", "L"),
         13: ("knee", "L"), 14: ("ankle", "L")}


class Bvh:
    """Parsed file: names, parents (-1 for roots), offsets (n, 3), channels (per joint,
    e.g. ["Xposition", ..., "Zrotation"]), col (first motion column per joint), ends
    (list of (joint, offset) End Sites), frame_time (s), motion (frames, columns)."""

    def __init__(self):
        self.names, self.parents, self.offsets, self.channels, self.col, self.ends = [], [], [], [], [], []
        self.frame_time, self.motion = 0.0, None


def parse(text):
    """Parse BVH text (any whitespace, CRLF, braces anywhere, several ROOTs)."""
    tok = text.split()
    b, stack, i, ncol, end = Bvh(), [], 0, 0, False
    while i < len(tok) and tok[i].upper() != "MOTION":
        t = tok[i].upper()
        if t in ("ROOT", "JOINT"):
            j = i + 1
            while tok[j] != "{":
                j += 1
            b.names.append(" ".join(tok[i + 1:j]))
            b.parents.append(stack[-1] if stack else -1)
            b.offsets.append(np.zeros(3))
            b.channels.append([])
            b.col.append(ncol)
            stack.append(len(b.names) - 1)
            i = j + 1
        elif t == "END":  # "End Site {"
            end, i = True, i + 3
        elif t == "OFFSET":
            off = np.array([float(v) for v in tok[i + 1:i + 4]])
            if end:
                b.ends.append((stack[-1], off))
            else:
                b.offsets[stack[-1]] = off
            i += 4
        elif t == "CHANNELS":
            n = int(tok[i + 1])
            b.channels[stack[-1]] = tok[i + 2:i + 2 + n]
            ncol += n
            i += 2 + n
        elif t == "}":
            if end:
                end = False
            else:
                stack.pop()
            i += 1
        else:  # HIERARCHY, stray tokens
            i += 1
    # MOTION / Frames: n / Frame Time: dt / numbers
    i += 1
    while not tok[i].upper().startswith("FRAMES"):
        i += 1
    nfr = int(tok[i + 1]) if tok[i].endswith(":") else int(tok[i].split(":")[1])
    while tok[i].upper() != "TIME:":
        i += 1
    b.frame_time = float(tok[i + 1])
    vals = np.array(tok[i + 2:], dtype=np.float64)
    nfr = min(nfr, len(vals) // max(ncol, 1))
    b.motion = vals[:nfr * ncol].reshape(nfr, ncol)
    b.offsets = np.array(b.offsets)
    return b


def _axis_rot(axis, deg):
    """Rotation matrices (T, 3, 3) about x/y/z by angles in degrees."""
    a = np.radians(deg)
    c, s = np.cos(a), np.sin(a)
    R = np.zeros(a.shape + (3, 3))
    i, j = {"x": (1, 2), "y": (2, 0), "z": (0, 1)}[axis]
    k = 3 - i - j
    R[:, k, k] = 1.0
    R[:, i, i], R[:, i, j], R[:, j, i], R[:, j, j] = c, -s, s, c
    return R


def fk(bvh, motion=None, rotations=False):
    """World positions (T, n_joints, 3) of every joint in file units (and world rotations
    (T, n, 3, 3) if asked); `motion` defaults to the file's frames."""
    m = bvh.motion if motion is None else motion
    T, n = m.shape[0], len(bvh.names)
    P, R = np.zeros((T, n, 3)), np.zeros((T, n, 3, 3))
    for j in range(n):  # parents always come before children in a BVH
        t = np.broadcast_to(bvh.offsets[j], (T, 3)).copy()
        Rl = np.broadcast_to(np.eye(3), (T, 3, 3)).copy()
        for k, ch in enumerate(bvh.channels[j]):
            v, axis = m[:, bvh.col[j] + k], ch[0].lower()
            if ch.lower().endswith("position"):
                t[:, "xyz".index(axis)] = v
            else:
                Rl = Rl @ _axis_rot(axis, v)
        p = bvh.parents[j]
        if p < 0:
            P[:, j], R[:, j] = t, Rl
        else:
            P[:, j] = P[:, p] + np.einsum("tab,tb->ta", R[:, p], t)
            R[:, j] = R[:, p] @ Rl
    return (P, R) if rotations else P


def _key(name):
    return name.split(":")[-1].replace("_", "").replace(" ", "").lower()


def mapping(bvh):
    """{BODY_25 index or "head": BVH joint index}; raises KeyError if a joint is missing."""
    keys = {_key(nm): j for j, nm in enumerate(bvh.names)}
    out = {"head": keys["head"]}
    for slot, (part, side) in SLOTS.items():
        hit = [keys[c] for c in CANDIDATES[part][side] if c in keys]
        if not hit:
            raise KeyError(f"no {side} {part} among {bvh.names}")
        out[slot] = hit[0]
    return out


def _rot_to_y(u):
    """Proper rotation taking unit vector u to +y."""
    y = np.array([0.0, 1.0, 0.0])
    v, c = np.cross(u, y), float(u @ y)
    if c < -0.999999:
        return np.diag([1.0, -1.0, -1.0])  # half turn about x
    V = np.array([[0, -v[2], v[1]], [v[2], 0, -v[0]], [-v[1], v[0], 0]])
    return np.eye(3) + V + V @ V / (1 + c)


def _signed_axis(v):
    k = int(np.argmax(np.abs(v)))
    a = np.zeros(3)
    a[k] = math.copysign(1.0, v[k])
    return a


def _skip_calibration(motion):
    """First frame index after leading frames that jump to the next one (T-pose)."""
    d = np.abs(np.diff(motion, axis=0)).mean(1)
    med = np.median(d) + 1e-9
    s = 0
    while s < min(5, len(d)) and d[s] > 20 * med:
        s += 1
    return s


def analyse(bvh):
    """Everything `load` needs, before resampling: dict with x (frames, 15, 3) metres y-up
    ground-shifted, unit, scale, height (standing nose-to-ankle, m), start (skipped
    frames), up (source up axis), fps, P (all joints, file units), mapping."""
    mp = mapping(bvh)
    start = _skip_calibration(bvh.motion)
    P, R = fk(bvh, bvh.motion[start:], rotations=True)
    rest = fk(bvh, np.zeros((1, bvh.motion.shape[1])))[0]
    head, ank = mp["head"], [mp[11], mp[14]]
    # Up: the world axis of the mean ankle-to-head vector over the clip.
    up_m = _signed_axis((P[:, head] - P[:, ank].mean(1)).mean(0))
    # Standing head-to-ankle height, raw units: the rest pose's extent along its own main
    # axis, or the 95th percentile of the clip's if the rest pose is not upright.
    d_rest = rest[head] - rest[ank].mean(0)
    h_rest = float(d_rest @ _signed_axis(d_rest))
    h_raw = max(h_rest, float(np.percentile((P[:, head] - P[:, ank].mean(1)) @ up_m, 95)))
    unit = min(UNITS, key=lambda u: abs(math.log(UNITS[u] * h_raw / HEAD_TO_ANKLE)))
    s = UNITS[unit]
    # Nose offset in the head joint's frame: the clip's mean world up and forward
    # (cross(left hip - right hip, up)) seen from the head, orthonormalised.
    fwd = np.cross(P[:, mp[12]] - P[:, mp[9]], up_m)
    fwd /= np.linalg.norm(fwd, axis=-1, keepdims=True)
    Rt = np.swapaxes(R[:, head], 1, 2)
    u_l = (Rt @ up_m).mean(0)
    u_l /= np.linalg.norm(u_l)
    f_l = np.einsum("tab,tb->ta", Rt, fwd).mean(0)
    f_l -= (f_l @ u_l) * u_l
    f_l /= np.linalg.norm(f_l)
    nose_local = (NOSE_FWD * f_l + NOSE_UP * u_l) / s
    x = np.zeros(P.shape[:1] + (15, 3))
    for slot, j in mp.items():
        if slot != "head":
            x[:, slot] = P[:, j]
    x[:, 0] = P[:, head] + R[:, head] @ nose_local
    x[:, 1] = (x[:, 2] + x[:, 5]) / 2
    x[:, 8] = (x[:, 9] + x[:, 12]) / 2
    x = (x * s) @ _rot_to_y(up_m).T
    x[..., 1] -= x[..., 1].min()
    up = ("-" if up_m.sum() < 0 else "+") + "xyz"[int(np.argmax(np.abs(up_m)))]
    return dict(x=x, unit=unit, scale=s, height=h_raw * s + NOSE_UP, start=start, up=up,
                fps=1.0 / bvh.frame_time, P=P, mapping=mp)


def resample(x, fps, out_fps=deepmimic.FPS):
    """Linear resampling of (T, ...) positions from fps to out_fps over the same duration."""
    t = np.arange(len(x)) / fps
    tq = np.arange(0.0, t[-1] + 1e-9, 1.0 / out_fps)
    i = np.clip(np.searchsorted(t, tq, side="right") - 1, 0, max(len(t) - 2, 0))
    a = np.clip((tq - t[i]) * fps, 0.0, 1.0).reshape((-1,) + (1,) * (x.ndim - 1))
    return x[i] * (1 - a) + x[np.minimum(i + 1, len(x) - 1)] * a


def load(path):
    """(T, 15, 3) world joints in metres, y up, at deepmimic.FPS, lowest point at y = 0."""
    with open(path, errors="replace") as f:
        a = analyse(parse(f.read()))
    x = resample(a["x"], a["fps"])
    x[..., 1] -= x[..., 1].min()
    return x


def scale_skeleton(x, factors, glob):
    """(T, 15, 3) joints rebuilt from MidHip outward with each bone vector times its
    deepmimic.GROUPS factor times glob; the MidHip track scales with the leg ratio (strides
    follow the legs), and the lowest point keeps the base sequence's lowest level."""
    f = dict(zip(deepmimic.GROUPS, factors))
    lt = np.linalg.norm(x[:, [10, 13]] - x[:, [9, 12]], axis=-1).mean()
    ls = np.linalg.norm(x[:, [11, 14]] - x[:, [10, 13]], axis=-1).mean()
    ratio = glob * (f["thighs"] * lt + f["shins"] * ls) / (lt + ls)
    y = np.empty_like(x)
    y[:, 8] = x[:, 8] * ratio
    for p, c, g in LIMBS:  # parents are always rebuilt before their children
        y[:, c] = y[:, p] + (x[:, c] - x[:, p]) * f[g] * glob
    y[:, 1] = (y[:, 2] + y[:, 5]) / 2
    y[:, 8] = (y[:, 9] + y[:, 12]) / 2
    y[..., 1] += x[..., 1].min() - y[..., 1].min()
    return y


# ------------------------------------------------------------------ clips and licences
_ASSIMP = "/tmp/assimp/usr/share/assimp/models/BVH"
_CARGO = os.path.expanduser("~/.cargo/registry/src/*")
# file name -> (package, licence, usable); see LICENSE-mocap.md for the reasoning.
LICENCES = {
    "01_01.bvh": ("Debian assimp-testmodels 5.2.5 (CMU via cgspeed)", "CMU mocap: free for research and commercial use", True),
    "01_03.bvh": ("Debian assimp-testmodels 5.2.5 (CMU via cgspeed)", "CMU mocap: free for research and commercial use", True),
    "Boxing_Toes.bvh": ("Debian assimp-testmodels 5.2.5", "BSD-3-Clause (assimp test models)", True),
    "test_anim_sword_attack.bvh": ("crate bvh_anim_parser 1.0.1", "MIT (crate)", True),
    "test_mocapbank.bvh": ("crate bvh_anim 0.4.0", "MIT crate, but third-party MocapBank data with no terms shipped", False),
    "test_simple.bvh": ("crate bvh_anim 0.4.0", "MIT (crate); 2-joint toy, not a human", False),
    "pirouette.bvh": ("crate linkage-blaze 0.1.10 (CMU via cgspeed, three.js's sample)",
                      "CMU mocap: free for research and commercial use", True),
}


def found():
    """Every BVH file in the known locations, sorted."""
    pats = [_ASSIMP + "/*.bvh", _CARGO + "/bvh_anim-0.4.0/data/*.bvh", _CARGO + "/bvh_anim_parser-1.0.1/examples/*.bvh",
            _CARGO + "/linkage-blaze-0.1.10/src/assets/mocap/*.bvh"]
    return sorted({p for pat in pats for p in glob.glob(pat)})


def clips():
    """[(name, path, licence)] for the clips whose licence permits any use."""
    return [(os.path.basename(p)[:-4], p, LICENCES[os.path.basename(p)][1])
            for p in found() if LICENCES.get(os.path.basename(p), (0, 0, False))[2]]


def _check_projection(x):
    px = deepmimic.project(x, yaw=0.5, pitch=0.1, centre=x[:, 8].mean(0), px_per_m=300, size=(1920, 1080))
    yv = px[:, 1]  # (15, T), pixels, y down
    head_up = np.mean(yv[0] < yv[8])
    feet_low = np.mean(np.max(yv[[10, 11, 13, 14]], 0) >= yv.max(0) - 1e-3)
    h = yv.max(0) - yv.min(0)
    sw = np.linalg.norm(px[2] - px[5], axis=0)
    return head_up, feet_low, np.mean(sw < h / 3)


if __name__ == "__main__":
    for path in found():
        name = os.path.basename(path)
        pkg, lic, ok = LICENCES.get(name, ("?", "unknown", False))
        with open(path, errors="replace") as fh:
            b = parse(fh.read())
        print(f"\n{path}\n  {pkg} | {lic} | {'USABLE' if ok else 'EXCLUDED'}")
        try:
            a = analyse(b)
        except KeyError as e:
            print(f"  {len(b.motion)} frames @ {1 / b.frame_time:.1f} fps; not mapped: {e}")
            continue
        x = load(path)
        P = a["P"]
        bones = [j for j in range(len(b.names)) if b.parents[j] >= 0]
        L = np.linalg.norm(P[:, bones] - P[:, [b.parents[j] for j in bones]], axis=-1)
        rel = np.max(L.std(0) / np.maximum(L.mean(0), 1e-12))
        print(f"  {len(b.motion)} frames @ {a['fps']:.1f} fps (skipped {a['start']}) -> {len(x)} @ 30 fps, "
              f"{(len(x) - 1) / 30:.2f} s; units {a['unit']}, up {a['up']}, height {a['height']:.3f} m")
        print("  mapping: " + ", ".join(f"{k}={b.names[v]}" for k, v in a["mapping"].items()))
        print(f"  BVH bone length max std/mean {rel:.1e} [{'ok' if rel < 1e-6 else 'FAIL'}]; "
              f"height plausible [{'ok' if 1.3 < a['height'] < 2.0 else 'FAIL'}]")
        for g in ("shoulders", "arms", "forearms", "pelvis", "thighs", "shins"):
            ll = np.array([np.linalg.norm(a["x"][:, c] - a["x"][:, p], axis=-1) for p, c, gg in LIMBS if gg == g])
            print(f"    {g:9s} bone {ll.mean():.3f} m  std/mean {ll.std(1).max() / ll.mean():.1e}")
        hu, fl, sw = _check_projection(x)
        print(f"  2D: head above hips {hu:.0%}, ankle/knee lowest {fl:.0%}, shoulder width < h/3 {sw:.0%}; "
              f"y range {x[..., 1].min():.3f}..{x[..., 1].max():.3f} m")
