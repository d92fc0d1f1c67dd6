//! BVH export of 3D joints `(15, 3, T)` (right-handed, y up: `Pipeline::retarget_joints3d`).
//!
//! A fixed hierarchy rooted at the mid-hip: legs from the hips, the neck from the mid-hip,
//! the nose and shoulders from the neck, arms from the shoulders; wrists, ankles and the nose
//! end in an End Site. The rest pose is a T-pose of the clip's body: every bone keeps its
//! mean length, legs and spine straight down and up, hips and shoulders straight across,
//! arms out, the nose above the neck (at its mean height and reach forward, not sideways).
//! Rotations are solved from the positions. The pelvis and the chest take their frames from
//! the torso as a whole, not from one short line: across the body, the hip line plus the
//! shoulder line (a network's 3D hips may be a few centimetres apart and askew), up the spine
//! for the pelvis; the shoulder line and the spine for the chest. Every other joint is the
//! smallest rotation that turns its bone from the parent's frame onto the target direction
//! (no twist about the bone), which is stable from frame to frame. Bone lengths are fixed
//! in BVH, so a joint lands on its position up to the clip's length variation
//! ([`Written::max_error`], also as a share of the stature).

use std::fmt::Write;

type V = [f64; 3];
type M = [[f64; 3]; 3]; // rows

use transmomo::skeleton::JOINT_NAMES as NAMES;
const ROOT: usize = 8;
/// Parent of each joint (the root's is itself).
const PARENT: [usize; 15] = [1, 8, 1, 2, 3, 1, 5, 6, 8, 8, 9, 10, 8, 12, 13];
/// Children in file order.
const CHILDREN: [&[usize]; 15] = [
    &[],
    &[0, 2, 5],
    &[3],
    &[4],
    &[],
    &[6],
    &[7],
    &[],
    &[9, 12, 1],
    &[10],
    &[11],
    &[],
    &[13],
    &[14],
    &[],
];
/// T-pose direction of each single-child bone's child (`joint → child`), y up, facing +z
/// (the person's left is +x).
fn tpose(child: usize) -> V {
    match child {
        3 | 4 => [-1.0, 0.0, 0.0],
        6 | 7 => [1.0, 0.0, 0.0],
        _ => [0.0, -1.0, 0.0],
    }
}

fn sub(a: V, b: V) -> V {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}
fn add(a: V, b: V) -> V {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}
fn scale(a: V, k: f64) -> V {
    [a[0] * k, a[1] * k, a[2] * k]
}
fn dot(a: V, b: V) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn cross(a: V, b: V) -> V {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
fn norm(a: V) -> f64 {
    dot(a, a).sqrt()
}
fn unit(a: V, fallback: V) -> V {
    let n = norm(a);
    if n > 1e-12 {
        scale(a, 1.0 / n)
    } else {
        fallback
    }
}
fn mul(a: &M, b: &M) -> M {
    let mut r = [[0.0; 3]; 3];
    for (i, row) in r.iter_mut().enumerate() {
        for (j, v) in row.iter_mut().enumerate() {
            *v = (0..3).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    r
}
fn apply(m: &M, v: V) -> V {
    [dot(m[0], v), dot(m[1], v), dot(m[2], v)]
}
fn transpose(m: &M) -> M {
    let mut r = [[0.0; 3]; 3];
    for (i, row) in m.iter().enumerate() {
        for (j, v) in row.iter().enumerate() {
            r[j][i] = *v;
        }
    }
    r
}
const I3: M = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];

/// The rotation whose columns are `a` (made orthogonal to `u`), `u` and `a × u`: the up
/// axis exact (a torso's spine), the across axis as near `a` as that allows.
fn frame_up(a: V, u: V) -> M {
    let u = unit(u, [0.0, 1.0, 0.0]);
    let a = unit(sub(a, scale(u, dot(a, u))), [1.0, 0.0, 0.0]);
    let f = cross(a, u);
    [[a[0], u[0], f[0]], [a[1], u[1], f[1]], [a[2], u[2], f[2]]]
}

/// The smallest rotation turning unit `u` onto unit `v`.
fn min_rotation(u: V, v: V) -> M {
    let c = dot(u, v);
    if c < -1.0 + 1e-9 {
        // Half a turn about any axis perpendicular to u.
        let p = if u[0].abs() < 0.9 {
            [1.0, 0.0, 0.0]
        } else {
            [0.0, 1.0, 0.0]
        };
        let k = unit(cross(u, p), [0.0, 0.0, 1.0]);
        let mut r = [[0.0; 3]; 3];
        for (i, row) in r.iter_mut().enumerate() {
            for (j, x) in row.iter_mut().enumerate() {
                *x = 2.0 * k[i] * k[j] - if i == j { 1.0 } else { 0.0 };
            }
        }
        return r;
    }
    let k = cross(u, v);
    let kx: M = [[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]];
    let kx2 = mul(&kx, &kx);
    let f = 1.0 / (1.0 + c);
    let mut r = I3;
    for i in 0..3 {
        for j in 0..3 {
            r[i][j] += kx[i][j] + kx2[i][j] * f;
        }
    }
    r
}

/// The elementary rotations about z, x and y by `a`, `b`, `c` radians (the tests build
/// motions and read files with them).
#[cfg(test)]
fn rotations(a: f64, b: f64, c: f64) -> (M, M, M) {
    let rz = [
        [a.cos(), -a.sin(), 0.0],
        [a.sin(), a.cos(), 0.0],
        [0.0, 0.0, 1.0],
    ];
    let rx = [
        [1.0, 0.0, 0.0],
        [0.0, b.cos(), -b.sin()],
        [0.0, b.sin(), b.cos()],
    ];
    let ry = [
        [c.cos(), 0.0, c.sin()],
        [0.0, 1.0, 0.0],
        [-c.sin(), 0.0, c.cos()],
    ];
    (rz, rx, ry)
}

/// `R = Rz(a) · Rx(b) · Ry(c)` → `(a, b, c)` in degrees (the "Zrotation Xrotation
/// Yrotation" channel order).
fn euler_zxy(r: &M) -> V {
    let b = r[2][1].clamp(-1.0, 1.0).asin();
    let (a, c) = if b.cos().abs() > 1e-9 {
        ((-r[0][1]).atan2(r[1][1]), (-r[2][0]).atan2(r[2][2]))
    } else {
        (r[1][0].atan2(r[0][0]), 0.0)
    };
    [a.to_degrees(), b.to_degrees(), c.to_degrees()]
}

/// Two directions that fix the frame of a multi-child joint at time t, across the body and
/// up: the pelvis's from the hip line plus the shoulder line (their sum: the longer, the
/// surer, leads) and the spine; the chest's from the shoulder line and the spine.
fn two_directions(p: &[V; 15], j: usize) -> (V, V) {
    let spine = sub(p[1], p[8]);
    match j {
        ROOT => (add(sub(p[12], p[9]), sub(p[5], p[2])), spine),
        _ => (sub(p[5], p[2]), spine),
    }
}

/// What [`write`] made of a clip.
pub struct Written {
    /// The BVH file.
    pub text: String,
    /// The largest distance between a joint of the file's skeleton and its position in the
    /// input, in the input's units.
    pub max_error: f64,
    /// The mean of that distance over every joint and frame.
    pub mean_error: f64,
    /// The body's stature in the same units: the mean length of the chain nose, neck,
    /// mid-hip, knee, ankle (both legs averaged) over 0.9, as `joints3d_to_metres` takes it.
    pub stature: f64,
}

impl Written {
    /// [`Written::max_error`] and [`Written::mean_error`] in % of the stature.
    pub fn error_percent(&self) -> (f64, f64) {
        let k = if self.stature > 0.0 {
            100.0 / self.stature
        } else {
            0.0
        };
        (k * self.max_error, k * self.mean_error)
    }

    /// The line the CLI prints about the fit.
    pub fn summary(&self) -> String {
        let (max, mean) = self.error_percent();
        format!(
            "joints within {:.3} of the 3D positions, {:.3} on average ({max:.1} % / {mean:.1} % of the stature; the network's bones change length, a file's cannot)",
            self.max_error, self.mean_error
        )
    }
}

/// Mean length of a bone `a → b` over the clip.
fn mean_len(pos: &dyn Fn(usize) -> [V; 15], frames: usize, a: usize, b: usize) -> f64 {
    (0..frames)
        .map(|t| {
            let p = pos(t);
            norm(sub(p[b], p[a]))
        })
        .sum::<f64>()
        / frames.max(1) as f64
}

/// The BVH file of `x` `(15, 3, frames)` at `fps`, with its fit error.
pub fn write(x: &[f32], frames: usize, fps: f64) -> Written {
    let pos = |t: usize| -> [V; 15] {
        let mut p = [[0.0; 3]; 15];
        for (j, pj) in p.iter_mut().enumerate() {
            for (c, v) in pj.iter_mut().enumerate() {
                *v = f64::from(x[(j * 3 + c) * frames + t]);
            }
        }
        p
    };
    // Rest offsets, a T-pose: single-child bones at their mean lengths along T-pose
    // directions; hips and shoulders straight across at their mean half widths, the spine
    // straight up; the nose at its mean height and reach in the chest's frame.
    let mut offset = [[0.0; 3]; 15];
    for (j, kids) in CHILDREN.iter().enumerate() {
        if let [c] = kids[..] {
            offset[c] = scale(tpose(c), mean_len(&pos, frames, j, c));
        }
    }
    let half = |a: usize, b: usize| 0.5 * mean_len(&pos, frames, a, b);
    let (hips, shoulders) = (half(9, 12), half(2, 5));
    offset[9] = [-hips, 0.0, 0.0];
    offset[12] = [hips, 0.0, 0.0];
    offset[2] = [-shoulders, 0.0, 0.0];
    offset[5] = [shoulders, 0.0, 0.0];
    offset[1] = [0.0, mean_len(&pos, frames, 8, 1), 0.0];
    let mut nose = [0.0; 3];
    for t in 0..frames {
        let p = pos(t);
        let (a, u) = two_directions(&p, 1);
        nose = add(nose, apply(&transpose(&frame_up(a, u)), sub(p[0], p[1])));
    }
    let nose = scale(nose, 1.0 / frames.max(1) as f64);
    offset[0] = [0.0, nose[1], nose[2]];
    let stature = {
        let leg = |h: usize, k: usize, a: usize| {
            mean_len(&pos, frames, h, k) + mean_len(&pos, frames, k, a)
        };
        (mean_len(&pos, frames, 0, 1)
            + mean_len(&pos, frames, 1, 8)
            + 0.5 * (leg(8, 10, 11) + leg(8, 13, 14)))
            / 0.9
    };
    let mut text = String::from("HIERARCHY\n");
    hierarchy(&mut text, ROOT, 0, &offset);
    let _ = write!(
        text,
        "MOTION\nFrames: {frames}\nFrame Time: {:.8}\n",
        1.0 / fps
    );
    let (mut max_error, mut sum_error) = (0f64, 0f64);
    for t in 0..frames {
        let p = pos(t);
        let mut g = [I3; 15]; // global rotations
        let mut q = [[0.0; 3]; 15]; // the file skeleton's joint positions
        let mut local = [I3; 15];
        q[ROOT] = p[ROOT];
        for &j in &ORDER {
            let parent = PARENT[j];
            if j != ROOT {
                q[j] = add(q[parent], apply(&g[parent], offset[j]));
            }
            let gp = if j == ROOT { I3 } else { g[parent] };
            let kids = CHILDREN[j];
            g[j] = match kids.len() {
                0 => gp,
                1 => {
                    let c = kids[0];
                    let from = unit(apply(&gp, offset[c]), [0.0, -1.0, 0.0]);
                    let to = unit(sub(p[c], q[j]), from);
                    mul(&min_rotation(from, to), &gp)
                }
                _ => {
                    let (a, u) = two_directions(&p, j);
                    frame_up(a, u)
                }
            };
            local[j] = mul(&transpose(&gp), &g[j]);
            let e = norm(sub(q[j], p[j]));
            max_error = max_error.max(e);
            sum_error += e;
        }
        let mut line = String::new();
        let _ = write!(
            line,
            "{:.6} {:.6} {:.6}",
            p[ROOT][0], p[ROOT][1], p[ROOT][2]
        );
        for &j in &ORDER {
            if !CHILDREN[j].is_empty() || j == ROOT {
                let e = euler_zxy(&local[j]);
                let _ = write!(line, " {:.6} {:.6} {:.6}", e[0], e[1], e[2]);
            } else {
                line.push_str(" 0 0 0");
            }
        }
        text.push_str(&line);
        text.push('\n');
    }
    Written {
        text,
        max_error,
        mean_error: sum_error / (15 * frames.max(1)) as f64,
        stature,
    }
}

/// Joints in file (depth-first) order.
const ORDER: [usize; 15] = [8, 9, 10, 11, 12, 13, 14, 1, 0, 2, 3, 4, 5, 6, 7];

fn hierarchy(text: &mut String, j: usize, depth: usize, offset: &[V; 15]) {
    let pad = "  ".repeat(depth);
    let o = if j == ROOT { [0.0; 3] } else { offset[j] };
    let kind = if j == ROOT { "ROOT" } else { "JOINT" };
    let _ = writeln!(text, "{pad}{kind} {}\n{pad}{{", NAMES[j]);
    let _ = writeln!(text, "{pad}  OFFSET {:.6} {:.6} {:.6}", o[0], o[1], o[2]);
    if j == ROOT {
        let _ = writeln!(
            text,
            "{pad}  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation"
        );
    } else {
        let _ = writeln!(text, "{pad}  CHANNELS 3 Zrotation Xrotation Yrotation");
    }
    if CHILDREN[j].is_empty() {
        // A short end along the bone into this joint (a tail for tools that draw bones).
        let e = scale(offset[j], 0.25);
        let _ = writeln!(
            text,
            "{pad}  End Site\n{pad}  {{\n{pad}    OFFSET {:.6} {:.6} {:.6}\n{pad}  }}",
            e[0], e[1], e[2]
        );
    }
    for &c in CHILDREN[j] {
        hierarchy(text, c, depth + 1, offset);
    }
    let _ = writeln!(text, "{pad}}}");
}

/// Joint positions `(15, 3, frames)` of a BVH file as [`write`] lays it out (the hierarchy
/// in [`ORDER`], channels Zrotation Xrotation Yrotation): the reader the tests and
/// `tests/cli.rs` check the files with.
#[cfg(test)]
pub fn read_positions(text: &str) -> (Vec<f32>, usize) {
    let mut offsets = Vec::new();
    let mut lines = text.lines();
    let mut in_end = false;
    for l in lines.by_ref() {
        let l = l.trim();
        if l.starts_with("End Site") {
            in_end = true;
        } else if let Some(o) = l.strip_prefix("OFFSET ") {
            if !in_end {
                let v: Vec<f64> = o.split_whitespace().map(|v| v.parse().unwrap()).collect();
                offsets.push([v[0], v[1], v[2]]);
            }
        } else if l == "}" {
            in_end = false;
        } else if l == "MOTION" {
            break;
        }
    }
    let frames: usize = lines.next().unwrap()["Frames: ".len()..].parse().unwrap();
    lines.next();
    let mut out = vec![0f32; 45 * frames];
    for (t, l) in lines.take(frames).enumerate() {
        let v: Vec<f64> = l.split_whitespace().map(|v| v.parse().unwrap()).collect();
        let rot = |k: usize| {
            let [a, b, c] = [v[3 + 3 * k], v[4 + 3 * k], v[5 + 3 * k]].map(f64::to_radians);
            let (rz, rx, ry) = rotations(a, b, c);
            mul(&rz, &mul(&rx, &ry))
        };
        let (mut g, mut p) = ([I3; 15], [[0.0; 3]; 15]);
        for (k, &j) in ORDER.iter().enumerate() {
            if j == ROOT {
                p[j] = [v[0], v[1], v[2]];
                g[j] = rot(k);
            } else {
                let q = PARENT[j];
                p[j] = add(p[q], apply(&g[q], offsets[k]));
                g[j] = mul(&g[q], &rot(k));
            }
        }
        for j in 0..15 {
            for c in 0..3 {
                out[(j * 3 + c) * frames + t] = p[j][c] as f32;
            }
        }
    }
    (out, frames)
}

/// A rigid body in this file's hierarchy: random smooth local rotations of fixed offsets,
/// `(15, 3, frames)`, y up (for the tests here and in `tests/cli.rs`).
#[cfg(test)]
pub fn rigid_motion(frames: usize) -> Vec<f32> {
    let mut offset = [[0.0; 3]; 15];
    for (j, o) in offset.iter_mut().enumerate() {
        *o = match j {
            9 => [-0.1, 0.0, 0.0],
            12 => [0.1, 0.0, 0.0],
            1 => [0.0, 0.5, 0.0],
            0 => [0.0, 0.15, 0.08],
            2 => [-0.18, 0.0, 0.0],
            5 => [0.18, 0.0, 0.0],
            10 | 13 => [0.0, -0.42, 0.0],
            11 | 14 => [0.0, -0.4, 0.0],
            3 => [-0.28, 0.0, 0.0],
            4 => [-0.25, 0.0, 0.0],
            6 => [0.28, 0.0, 0.0],
            7 => [0.25, 0.0, 0.0],
            _ => [0.0; 3],
        };
    }
    let mut out = vec![0f32; 45 * frames];
    for t in 0..frames {
        let s = t as f64 / 10.0;
        let rot = |j: usize| {
            let (a, b, c) = (
                0.7 * (s + j as f64).sin(),
                0.5 * (1.3 * s + 2.0 * j as f64).cos(),
                0.9 * (0.7 * s - j as f64).sin(),
            );
            let (rz, rx, ry) = rotations(a, b, c);
            mul(&ry, &mul(&rx, &rz))
        };
        let (mut g, mut p) = ([I3; 15], [[0.0; 3]; 15]);
        for &j in &ORDER {
            if j == ROOT {
                p[j] = [0.3 * s, 1.0 + 0.05 * s.sin(), -0.2 * s];
                g[j] = rot(j);
            } else {
                let q = PARENT[j];
                p[j] = add(p[q], apply(&g[q], offset[j]));
                // The chest turns with the pelvis (a torso is one frame, fitted as one).
                g[j] = if j == 1 { g[q] } else { mul(&g[q], &rot(j)) };
            }
        }
        for j in 0..15 {
            for c in 0..3 {
                out[(j * 3 + c) * frames + t] = p[j][c] as f32;
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A rigid body in the file's own hierarchy comes back exactly (solver and text), and
    /// the reported error of any input is the distance of the file's joints to it.
    #[test]
    fn rigid_motion_round_trips_and_errors_are_reported() {
        let frames = 50;
        let x = rigid_motion(frames);
        let w = write(&x, frames, 30.0);
        let (text, err) = (w.text, w.max_error);
        assert!(err < 1e-5, "solver error {err}");
        let (back, n) = read_positions(&text);
        assert_eq!(n, frames);
        let worst = back
            .iter()
            .zip(&x)
            .map(|(a, b)| (a - b).abs())
            .fold(0f32, f32::max);
        assert!(worst < 1e-4, "BVH text round trip: {worst}");
        // Non-rigid input: the file's joints are `err` from the positions at most.
        let mut y = x.clone();
        for (i, v) in y.iter_mut().enumerate() {
            *v += 0.02 * ((i * 7919 % 101) as f32 / 101.0 - 0.5);
        }
        let w = write(&y, frames, 30.0);
        let (max, mean) = w.error_percent();
        assert!((max - 100.0 * w.max_error / w.stature).abs() < 1e-9 && w.stature > 1.0);
        assert!(mean > 0.0 && mean <= max, "{mean} {max}");
        let (text, err) = (w.text, w.max_error);
        let (back, _) = read_positions(&text);
        for j in 0..15 {
            for t in 0..frames {
                let d: f64 = (0..3)
                    .map(|c| {
                        f64::from(back[(j * 3 + c) * frames + t] - y[(j * 3 + c) * frames + t])
                            .powi(2)
                    })
                    .sum::<f64>()
                    .sqrt();
                assert!(d <= err + 1e-4, "joint {j} frame {t}: {d} > reported {err}");
            }
        }
    }

    #[test]
    fn euler_round_trips_and_min_rotation_maps_directions() {
        let (a, b, c) = (0.3f64, -0.4f64, 1.1f64);
        let (rz, rx, ry) = rotations(a, b, c);
        let e = euler_zxy(&mul(&rz, &mul(&rx, &ry)));
        for (got, want) in e.iter().zip([a, b, c]) {
            assert!((got - want.to_degrees()).abs() < 1e-9);
        }
        for (u, v) in [
            ([0.0, -1.0, 0.0], [0.6, 0.0, 0.8]),
            ([1.0, 0.0, 0.0], [-1.0, 0.0, 0.0]),
        ] {
            let r = min_rotation(u, v);
            let w = apply(&r, u);
            assert!(norm(sub(w, v)) < 1e-9, "{w:?} vs {v:?}");
        }
    }

    fn parse_text(path: &std::path::Path) -> Vec<f32> {
        let t = std::fs::read_to_string(path).unwrap();
        t.split_whitespace()
            .skip(3)
            .map(|v| v.parse().unwrap())
            .collect()
    }

    /// Real tools read the files: Blender's importer (headless, `tools/blender/
    /// bvh_positions.py`) puts every joint where the file's skeleton has it, for a rigid body
    /// (then where the input has it) and a non-rigid one (then within the reported error of
    /// the input); `assimp info` reads 15 animation channels. Skipped, saying so, where the
    /// tools are not installed (CI installs them).
    #[test]
    fn blender_and_assimp_read_the_files() {
        let dir = std::env::temp_dir().join(format!("transmomo-bvh-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let frames = 40;
        let rigid = rigid_motion(frames);
        let mut bent = rigid.clone();
        for (i, v) in bent.iter_mut().enumerate() {
            *v += 0.03 * ((i * 7919 % 101) as f32 / 101.0 - 0.5);
        }
        let script = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/tools/blender/bvh_positions.py"
        );
        let have = |tool: &str| {
            std::process::Command::new(tool)
                .arg("--version")
                .output()
                .is_ok()
        };
        for (name, x) in [("rigid", &rigid), ("bent", &bent)] {
            let w = write(x, frames, 24.0);
            let (text, err) = (w.text, w.max_error);
            let bvh = dir.join(format!("{name}.bvh"));
            std::fs::write(&bvh, &text).unwrap();
            let (file, _) = read_positions(&text);
            if have("blender") {
                let out = dir.join(format!("{name}.txt"));
                let st = std::process::Command::new("blender")
                    .args(["-b", "--factory-startup", "--python", script, "--"])
                    .arg(&bvh)
                    .arg(&out)
                    .output()
                    .unwrap();
                assert!(
                    st.status.success(),
                    "blender: {}",
                    String::from_utf8_lossy(&st.stderr)
                );
                let got = parse_text(&out);
                assert_eq!(got.len(), x.len(), "{name}: frames imported");
                let to_file = got
                    .iter()
                    .zip(&file)
                    .map(|(a, b)| (a - b).abs())
                    .fold(0f32, f32::max);
                assert!(
                    to_file < 1e-4,
                    "{name}: Blender vs the file's skeleton: {to_file}"
                );
                let to_x = (0..15 * frames)
                    .map(|k| {
                        let (j, t) = (k / frames, k % frames);
                        (0..3)
                            .map(|c| {
                                f64::from(
                                    got[(j * 3 + c) * frames + t] - x[(j * 3 + c) * frames + t],
                                )
                                .powi(2)
                            })
                            .sum::<f64>()
                            .sqrt()
                    })
                    .fold(0f64, f64::max);
                assert!(
                    to_x <= err + 1e-4,
                    "{name}: Blender vs input {to_x} > reported {err}"
                );
                eprintln!("blender 3.4 import of {name}.bvh: {to_file:.1e} from the file's skeleton, {to_x:.4} from the input (reported {err:.4})");
            } else {
                eprintln!("skipped: blender is not installed (apt-get install blender)");
            }
            if have("assimp") {
                let st = std::process::Command::new("assimp")
                    .arg("info")
                    .arg(&bvh)
                    .output()
                    .unwrap();
                let text = String::from_utf8_lossy(&st.stdout);
                assert!(
                    st.status.success() && text.contains("Animation Channels: 15"),
                    "assimp info: {text}"
                );
            } else {
                eprintln!("skipped: assimp is not installed (apt-get install assimp-utils)");
            }
        }
        let _ = std::fs::remove_dir_all(&dir);
    }
}
