"""Writes the Godot demo's data as JSON (GDScript reads it natively), from the repository's
bundled clips; the output is committed, so building the plug-in needs no Python.

- data/track.json: the real MediaPipe Pose track (fixtures/detector/real/mediapipe33.npy,
  1768x994 pixels) mapped to the 15 joints as `transmomo::input::map_keypoints` maps
  MediaPipe 33 (the neck and mid-hip are the shoulders' and hips' midpoints, with the lower
  of their two confidences), raw: one frame per row, 45 values (x, y, confidence per
  joint); frames without a person have confidence 0 everywhere.
- data/target.json: the target clip examples/data/target_1440x1080.npy, one frame per row,
  30 values (x, y per joint).

    python3 plugins/godot/tools/make_data.py   (needs numpy)
"""
import json
import os

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.join(HERE, "..", "..", "..")
W, H = 1768, 994
# MediaPipe 33 -> BODY_25's first 15: right side, left side (shoulder, elbow, wrist, hip,
# knee, ankle), as src/input.rs.
RIGHT = [12, 14, 16, 24, 26, 28]
LEFT = [11, 13, 15, 23, 25, 27]


def joints(kp):
    """(33, 4) normalised x, y, z, visibility -> (15, 3) pixels and confidence."""
    p = lambda i: (kp[i, 0] * W, kp[i, 1] * H, kp[i, 3])
    mid = lambda a, b: ((p(a)[0] + p(b)[0]) / 2, (p(a)[1] + p(b)[1]) / 2, min(p(a)[2], p(b)[2]))
    r, l = RIGHT, LEFT
    order = [p(0), mid(11, 12), p(r[0]), p(r[1]), p(r[2]), p(l[0]), p(l[1]), p(l[2]), mid(23, 24),
             p(r[3]), p(r[4]), p(r[5]), p(l[3]), p(l[4]), p(l[5])]
    return [round(float(v), 3) for j in order for v in j]


def main():
    mp = np.load(os.path.join(ROOT, "fixtures", "detector", "real", "mediapipe33.npy"))
    frames = [joints(mp[t]) for t in range(mp.shape[0])]
    with open(os.path.join(HERE, "..", "data", "track.json"), "w") as f:
        json.dump({"size": [W, H], "fps": 30, "frames": frames}, f, separators=(",", ":"))
    tgt = np.load(os.path.join(ROOT, "examples", "data", "target_1440x1080.npy"))  # (15, 2, T)
    rows = [[round(float(tgt[j, c, t]), 3) for j in range(15) for c in range(2)] for t in range(tgt.shape[2])]
    with open(os.path.join(HERE, "..", "data", "target.json"), "w") as f:
        json.dump({"size": [1440, 1080], "frames": rows}, f, separators=(",", ":"))
    print(f"wrote {len(frames)} track frames and {len(rows)} target frames")


if __name__ == "__main__":
    main()
