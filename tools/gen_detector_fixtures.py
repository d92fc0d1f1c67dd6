#!/usr/bin/env python3
"""Detector-output fixtures for `transmomo convert` / `retarget --source-format`: one track
(the first 48 frames of examples/data/source_1280x720.npy) written in every supported
format, with what detectors do to it: joints lost for a few frames (confidence 0,
coordinates 0), an empty frame, a second, smaller person in some frames (listed first), and
OpenPose frame files whose names sort differently from their numbers. `expected.npy` is
the track cleaned by an implementation written apart from the Rust (this file's mapping
tables, tools/gen_input_fixtures.py's filling).

    pip install numpy
    python tools/gen_detector_fixtures.py [--out fixtures/detector]
"""
import argparse
import json
import os

import numpy as np

from gen_input_fixtures import fill  # a sibling script: its folder, tools/, is on sys.path

T = 48
SIZE = (1280, 720)
MIN_CONF = 0.3

# Where each of the 15 joints sits in each layout (None: the layout lacks it and the
# reader takes the midpoint of the shoulders or hips).
R = {"body25": [0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14],
     "coco17": [0, None, 6, 8, 10, 5, 7, 9, None, 12, 14, 16, 11, 13, 15],
     "coco18": [0, None, 2, 3, 4, 5, 6, 7, None, 8, 9, 10, 11, 12, 13],
     "mediapipe33": [0, None, 12, 14, 16, 11, 13, 15, None, 24, 26, 28, 23, 25, 27]}
R["body15"] = R["body25"]
R["body25b"] = R["halpe26"] = R["coco17"]
POINTS = {"body15": 15, "body25": 25, "body25b": 25, "coco18": 18, "coco17": 17, "halpe26": 26,
          "mediapipe33": 33}


def keypoints(x, conf, layout, rng):
    """(15, 2, T) and (15, T) -> (T, K, 3) in the layout; points it has beyond the 15 get
    plausible positions near the head and feet."""
    k = POINTS[layout]
    kp = np.zeros((T, k, 3), np.float32)
    taken = set()
    for j, i in enumerate(R[layout]):
        if i is None:
            continue
        kp[:, i, :2] = x[j].T
        kp[:, i, 2] = conf[j]
        taken.add(i)
    for i in range(k):
        if i not in taken:
            near = 0 if i < 5 or i > 28 else 11
            kp[:, i, :2] = x[near].T + rng.normal(0, 5, (T, 2))
            kp[:, i, 2] = 0.8
    return kp


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    root = os.path.join(here, "..")
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--out", default=os.path.join(root, "fixtures", "detector"))
    a = p.parse_args()
    os.makedirs(a.out, exist_ok=True)
    rng = np.random.default_rng(11)
    x = np.load(os.path.join(root, "examples", "data", "source_1280x720.npy"))[..., :T].astype(np.float32)
    conf = rng.uniform(0.6, 1.0, (15, T)).astype(np.float32)
    for j, t0, n in [(4, 5, 4), (7, 0, 3), (11, 44, 4), (13, 20, 6), (0, 30, 2), (1, 10, 5), (8, 12, 2)]:
        conf[j, t0:t0 + n] = 0.0
    conf[:, 25] = 0.0  # nobody detected in frame 25
    x_in = x.copy()
    x_in[np.broadcast_to((conf < MIN_CONF)[:, None, :], x.shape)] = 0.0
    expected, _ = fill(x_in, conf, MIN_CONF, "linear")
    # The midpoints a layout without neck/mid-hip gives are the same joints here: the
    # source's neck and mid-hip are the shoulder and hip midpoints (deepmimic.fk).
    np.save(os.path.join(a.out, "expected.npy"), expected)
    # A second, smaller person to the right, in frames 0-9 and 30-39.
    other = (x - x[8:9].mean(-1, keepdims=True)) * 0.6 + np.array([[900.0], [420.0]])[None]
    other_frames = set(range(0, 10)) | set(range(30, 40))
    empty = conf.max(0) == 0

    for layout in ["body15", "coco17", "coco18", "body25b", "halpe26"]:
        kp = keypoints(x_in, conf, layout, rng)
        kp[empty] = 0.0
        np.save(os.path.join(a.out, f"{layout}.npy"), kp)
    mp = keypoints(x_in, conf, "mediapipe33", rng)
    mp4 = np.zeros((T, 33, 4), np.float32)
    mp4[..., 0] = mp[..., 0] / SIZE[0]
    mp4[..., 1] = mp[..., 1] / SIZE[1]
    mp4[..., 3] = mp[..., 2]
    mp4[empty] = 0.0
    np.save(os.path.join(a.out, "mediapipe33.npy"), mp4)
    # COCO-style JSON: image ids from 100, the second person listed first where present,
    # no entry at all for the empty frame.
    kp, ko = keypoints(x_in, conf, "coco17", rng), keypoints(other, np.ones_like(conf), "coco17", rng)
    entries = []
    for t in range(T):
        if empty[t]:
            continue
        if t in other_frames:
            entries.append({"image_id": 100 + t, "category_id": 1, "keypoints": ko[t].ravel().tolist(), "score": 0.9})
        entries.append({"image_id": 100 + t, "category_id": 1, "keypoints": kp[t].ravel().tolist(), "score": 0.95})
    with open(os.path.join(a.out, "coco17.json"), "w") as f:
        json.dump(entries, f)
    # OpenPose BODY_25 frame files, names unpadded (frame 10 sorts before frame 9 by name).
    d = os.path.join(a.out, "openpose")
    os.makedirs(d, exist_ok=True)
    kp, ko = keypoints(x_in, conf, "body25", rng), keypoints(other, np.ones_like(conf), "body25", rng)
    for t in range(T):
        people = []
        if t in other_frames:
            people.append({"person_id": [-1], "pose_keypoints_2d": ko[t].ravel().tolist()})
        if not empty[t]:
            people.append({"person_id": [-1], "pose_keypoints_2d": kp[t].ravel().tolist()})
        with open(os.path.join(d, f"clip_{t}_keypoints.json"), "w") as f:
            json.dump({"version": 1.3, "people": people}, f)
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
