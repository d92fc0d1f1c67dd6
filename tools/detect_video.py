#!/usr/bin/env python3
"""Real pose-detector output for the tests and the README's second command: MediaPipe Pose
run offline on the demo video that the `sports2d` wheel ships (people walking outdoors).

    pip install mediapipe==0.10.14 opencv-python-headless numpy
    pip download --no-deps sports2d==0.8.34 -d /tmp/s2d && unzip -o /tmp/s2d/*.whl 'Sports2D/Demo/*' -d /tmp/s2d
    python tools/detect_video.py /tmp/s2d/Sports2D/Demo/demo.mp4 [--out fixtures/detector/real]

Writes `mediapipe33.npy` ((T, 33, 4) float32: normalised x, y, z and visibility, as
MediaPipe returns them; all zero where it found nobody), `size.txt` (WxH), and the same
landmarks of the first 60 frames re-expressed as COCO-17 keypoints (`coco17.json`, a
COCO-style list in pixels, visibility as the score, one entry per frame) and as OpenPose BODY_25 frame files
(`openpose/`, joints the landmarks lack at confidence 0), so every reader is tested on a
real detector's output. Licences: MediaPipe and its models Apache-2.0; the video BSD-3-Clause
(Sports2D, perfanalytics); see LICENSE-detector.md beside the output.
"""
import argparse
import json
import os

import cv2
import mediapipe as mp
import numpy as np

# MediaPipe landmark index of each COCO-17 keypoint, and of BODY_25's points we can fill.
MP_FOR_COCO = [0, 2, 5, 7, 8, 11, 12, 13, 14, 15, 16, 23, 24, 25, 26, 27, 28]
MP_FOR_BODY25 = {0: 0, 2: 12, 3: 14, 4: 16, 5: 11, 6: 13, 7: 15, 9: 24, 10: 26, 11: 28, 12: 23, 13: 25, 14: 27,
                 15: 5, 16: 2, 17: 8, 18: 7, 19: 31, 22: 32, 21: 29, 24: 30}


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("video")
    p.add_argument("--out", default=os.path.join(here, "..", "fixtures", "detector", "real"))
    p.add_argument("--json-frames", type=int, default=60)
    a = p.parse_args()
    os.makedirs(a.out, exist_ok=True)
    cap = cv2.VideoCapture(a.video)
    w, h = int(cap.get(cv2.CAP_PROP_FRAME_WIDTH)), int(cap.get(cv2.CAP_PROP_FRAME_HEIGHT))
    frames = []
    with mp.solutions.pose.Pose(static_image_mode=False, model_complexity=1) as pose:
        while True:
            ok, img = cap.read()
            if not ok:
                break
            r = pose.process(cv2.cvtColor(img, cv2.COLOR_BGR2RGB))
            lm = np.zeros((33, 4), np.float32)
            if r.pose_landmarks:
                for i, l in enumerate(r.pose_landmarks.landmark):
                    lm[i] = (l.x, l.y, l.z, l.visibility)
            frames.append(lm)
    x = np.stack(frames)
    np.save(os.path.join(a.out, "mediapipe33.npy"), x)
    with open(os.path.join(a.out, "size.txt"), "w") as f:
        f.write(f"{w}x{h}\n")
    n = min(a.json_frames, len(x))
    px = x[:n].copy()
    px[..., 0] *= w
    px[..., 1] *= h
    entries = []
    for t in range(n):
        # A frame without a person is an entry with zero keypoints (as some exporters
        # write it), so image ids stay frame numbers from 0.
        kp = np.concatenate([px[t, MP_FOR_COCO, :2], px[t, MP_FOR_COCO, 3:4]], 1)
        entries.append({"image_id": t, "category_id": 1, "keypoints": [round(float(v), 3) for v in kp.ravel()],
                        "score": float(px[t, :, 3].mean())})
    with open(os.path.join(a.out, "coco17.json"), "w") as f:
        json.dump(entries, f)
    d = os.path.join(a.out, "openpose")
    os.makedirs(d, exist_ok=True)
    for t in range(n):
        people = []
        if px[t, :, 3].any():
            kp = np.zeros((25, 3))
            for j, i in MP_FOR_BODY25.items():
                kp[j] = (px[t, i, 0], px[t, i, 1], px[t, i, 3])
            kp[1] = (kp[2] + kp[5]) / 2
            kp[1, 2] = min(kp[2, 2], kp[5, 2])
            kp[8] = (kp[9] + kp[12]) / 2
            kp[8, 2] = min(kp[9, 2], kp[12, 2])
            people.append({"person_id": [-1], "pose_keypoints_2d": [round(float(v), 3) for v in kp.ravel()]})
        with open(os.path.join(d, f"demo_{t:012d}_keypoints.json"), "w") as f:
            json.dump({"version": 1.3, "people": people}, f)
    print(f"wrote {a.out}: {len(x)} frames of {w}x{h}, {int((x[..., 3].max(1) > 0).sum())} with a person")


if __name__ == "__main__":
    main()
