//! What the bundled demo model's outputs mean, checked on its own numbers: its 3D joints are
//! right-handed in the frame `retarget_joints3d` documents (the network's depth sign is
//! learned, so a model that learned the mirror image would fail here).

mod common;

use transmomo::pipeline::{Options, Units};

fn npy(path: &str) -> Vec<f32> {
    let b = std::fs::read(format!("{}/{path}", env!("CARGO_MANIFEST_DIR"))).unwrap();
    let h = u16::from_le_bytes([b[8], b[9]]) as usize;
    b[10 + h..]
        .chunks_exact(4)
        .map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]]))
        .collect()
}

/// In a right-handed y-up frame, (left shoulder − right shoulder) × (neck − mid-hip) points
/// where the body faces, and the nose lies on that side of the neck: the mean cosine
/// between the two over the clip is positive (a mirrored frame makes it negative).
#[test]
fn joints3d_are_right_handed() {
    let bytes = std::fs::read(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/models/demo_f16.safetensors"
    ))
    .unwrap();
    let m = common::load(&bytes).unwrap();
    let (src, tgt) = (
        npy("examples/data/source_1280x720.npy"),
        npy("examples/data/target_1440x1080.npy"),
    );
    let (ts, tt) = (src.len() / 30, tgt.len() / 30);
    let opts = Options {
        source_height: 720.0,
        target_height: 1080.0,
        units: Units::Source,
        ..Options::default()
    };
    let mut ws = vec![0f32; m.joints3d_workspace_len(ts, tt, &opts).unwrap()];
    let mut x = vec![0f32; 45 * ts];
    m.retarget_joints3d(&src, ts, &tgt, tt, &opts, &mut x, &mut ws)
        .unwrap();
    let p = |j: usize, t: usize| -> [f64; 3] {
        core::array::from_fn(|c| f64::from(x[(j * 3 + c) * ts + t]))
    };
    let sub = |a: [f64; 3], b: [f64; 3]| [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
    let mut mean = 0.0;
    for t in 0..ts {
        let (a, u, n) = (
            sub(p(5, t), p(2, t)),
            sub(p(1, t), p(8, t)),
            sub(p(0, t), p(1, t)),
        );
        let f = [
            a[1] * u[2] - a[2] * u[1],
            a[2] * u[0] - a[0] * u[2],
            a[0] * u[1] - a[1] * u[0],
        ];
        let norm = |v: [f64; 3]| (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        mean += (f[0] * n[0] + f[1] * n[1] + f[2] * n[2]) / (norm(f) * norm(n) + 1e-12);
    }
    mean /= ts as f64;
    println!("bundled model: mean cos(facing, nose - neck) = {mean:.3}");
    assert!(
        mean > 0.1,
        "the 3D joints look mirrored: mean cosine {mean:.3}"
    );
}
