"""Imports a BVH file in Blender (headless) and writes every joint's position in every
frame, in the file's own axes (y up): what an engine's importer sees. OUT is text: a line
"15 3 T", then the (15, 3, T) values in that order, one per line (Blender's Python may have
no numpy).

    blender -b --factory-startup --python tools/blender/bvh_positions.py -- IN.bvh OUT.txt

Used by tests/cli.rs (when blender is installed) to check `transmomo retarget --bvh`.
"""
import builtins
import sys

import bpy

JOINTS = ["Nose", "Neck", "RShoulder", "RElbow", "RWrist", "LShoulder", "LElbow", "LWrist",
          "MidHip", "RHip", "RKnee", "RAnkle", "LHip", "LKnee", "LAnkle"]

# Blender 3.4's importer opens the file with mode "rU", which Python 3.11 (Debian's) refuses.
_open = builtins.open
builtins.open = lambda file, mode="r", *a, **k: _open(file, mode.replace("U", ""), *a, **k)

src, out = sys.argv[sys.argv.index("--") + 1:][:2]
# Keep the file's axes and scale: no axis conversion (forward -Z, up Y is the identity here
# once undone below), native Euler order, one scene frame per file frame.
bpy.ops.import_anim.bvh(filepath=src, global_scale=1.0, frame_start=1, use_fps_scale=False,
                        update_scene_fps=True, update_scene_duration=True, rotate_mode="NATIVE",
                        axis_forward="-Z", axis_up="Y")
arm = next(o for o in bpy.context.scene.objects if o.type == "ARMATURE")
scene = bpy.context.scene
first, last = (int(round(f)) for f in arm.animation_data.action.frame_range)
frames = last - first + 1
res = [[[0.0] * frames for _ in range(3)] for _ in range(15)]
for t in range(frames):
    scene.frame_set(first + t)
    for j, name in enumerate(JOINTS):
        p = arm.matrix_world @ arm.pose.bones[name].head
        # Blender is z up: the importer mapped file (x, y, z) to (x, -z, y).
        for c, v in enumerate((p.x, p.z, -p.y)):
            res[j][c][t] = v
with open(out, "w") as f:
    f.write(f"15 3 {frames}\n")
    f.write("\n".join(repr(v) for joint in res for row in joint for v in row) + "\n")
print(f"bvh_positions: {frames} frames of {len(JOINTS)} joints -> {out}")
