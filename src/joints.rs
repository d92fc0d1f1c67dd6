//! The joint layout every other module shares: 15 joints, the first 15 of OpenPose
//! BODY_25 (0 nose, 1 neck, 2–4 right shoulder, elbow, wrist, 5–7 left, 8 mid-hip, 9–11
//! right hip, knee, ankle, 12–14 left), and the widths of the learning space built on them.
//! A leaf: it imports nothing, so `error`, `model` and `skeleton` can all depend on it.

/// Joints per skeleton (the first 15 of OpenPose BODY_25).
pub const JOINTS: usize = 15;
/// The root joint (MidHip).
pub const HIP: usize = 8;
/// The joints' names, OpenPose BODY_25's first 15.
pub const JOINT_NAMES: [&str; JOINTS] = [
    "Nose",
    "Neck",
    "RShoulder",
    "RElbow",
    "RWrist",
    "LShoulder",
    "LElbow",
    "LWrist",
    "MidHip",
    "RHip",
    "RKnee",
    "RAnkle",
    "LHip",
    "LKnee",
    "LAnkle",
];
/// Channels of the 2D learning space: 14 local joints and the hip velocity, x and y each.
pub const LEARN_2D: usize = 2 * JOINTS;
/// Channels of the network output: the same 15 rows with horizontal, depth, vertical.
pub const LEARN_3D: usize = 3 * JOINTS;
