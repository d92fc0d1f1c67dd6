//! `transmomo eval`: the paper's MSE / MAE after hip alignment on a ground-truth set.
//!
//! A set is a folder with `clean.npy` and `noisy.npy`, float32 `(clips, skeletons, 15, 2,
//! T)` pixels (every clip performed by every skeleton, seen from that clip's camera), and
//! `frame.txt` (`WxH`). A case is source = clip A on skeleton P, target = clip B on
//! skeleton Q, ground truth = clip A on skeleton Q, for all A ≠ B and P ≠ Q; the noisy
//! variant reads its inputs from `noisy.npy` and its ground truth from `clean.npy`.
//!
//! With `clean3d.npy`, float32 `(clips, skeletons, 15, 3, T)` (the same renders' joints in
//! the clip camera's frame as `--out3d` writes them: x the image's x, y the image's y
//! negated, z towards the camera, pixels), the 3D output is scored too ([`score3d`]).
#![forbid(unsafe_code)]

use transmomo::input::DESPIKE_THRESHOLD;
use transmomo::pipeline::{Options, Reading, Units};
use transmomo::skeleton::{self, HIP, JOINTS};
use transmomo::Model;

/// The renders of one set, `(clips, skeletons)` sequences of `30 * frames` values.
pub struct Set {
    pub clips: usize,
    pub skeletons: usize,
    pub frames: usize,
    pub height: f64,
    pub clean: Vec<f32>,
    pub noisy: Vec<f32>,
    /// The 3D ground truth, `(clips, skeletons, 15, 3, T)`, where the set has one.
    pub clean3d: Option<Vec<f32>>,
}

impl Set {
    fn seq<'a>(&self, data: &'a [f32], clip: usize, skel: usize) -> &'a [f32] {
        self.seq_dims(data, clip, skel, 2)
    }

    fn seq_dims<'a>(&self, data: &'a [f32], clip: usize, skel: usize, dims: usize) -> &'a [f32] {
        let n = JOINTS * dims * self.frames;
        &data[(clip * self.skeletons + skel) * n..][..n]
    }

    /// `(A, P, B, Q)` for every case.
    pub fn cases(&self) -> Vec<[usize; 4]> {
        let mut v = Vec::new();
        for a in 0..self.clips {
            for b in (0..self.clips).filter(|&b| b != a) {
                for p in 0..self.skeletons {
                    for q in (0..self.skeletons).filter(|&q| q != p) {
                        v.push([a, p, b, q]);
                    }
                }
            }
        }
        v
    }
}

/// A retargeting method under test: (source, target) -> source-frame pixels.
pub type Method<'a> = Box<dyn Fn(&[f32], &[f32], usize) -> Result<Vec<f32>, String> + 'a>;

/// The methods of the table: the model (when given: one run as the official code, one run
/// with held edges, the ensemble with held edges, that on despiked inputs, that at two
/// speeds too, and that at speeds chosen among three, as `retarget` runs it) and the rule-based baselines (limb normalisation also on despiked
/// inputs, so the rules get the same outlier removal).
pub fn methods<'a>(
    model: Option<&'a Model<Vec<f32>>>,
    height: f64,
) -> Vec<(&'static str, Method<'a>)> {
    let mut m: Vec<(&'static str, Method<'a>)> = Vec::new();
    if let Some(model) = model {
        for (name, opts, despike) in readings(height) {
            m.push((name, model_method(model, opts, despike, false)));
        }
    }
    m.extend(baselines());
    m
}

/// The model's readings of the table: (name, options, despike threshold).
fn readings(height: f64) -> Vec<(&'static str, Options, f32)> {
    let r = |s: &str| s.parse::<Reading>().expect("a reading name");
    [
        ("TransMoMo, one run (--single)", Reading::plain(), 0.0),
        (
            "TransMoMo, one run, held edges (held-edges)",
            r("held-edges"),
            0.0,
        ),
        (
            "TransMoMo, 4-run ensemble, held edges (flips+held-edges)",
            r("flips+held-edges"),
            0.0,
        ),
        (
            "TransMoMo, 4 runs, held edges, despiked",
            r("flips+held-edges"),
            DESPIKE_THRESHOLD,
        ),
        (
            "TransMoMo, 4 runs at two speeds, held edges, despiked (flips+held-edges+two-speeds)",
            r("flips+held-edges+two-speeds"),
            DESPIKE_THRESHOLD,
        ),
        (
            "TransMoMo, recommended reading, despiked (retarget's default)",
            Reading::recommended(),
            DESPIKE_THRESHOLD,
        ),
    ]
    .into_iter()
    .map(|(name, reading, despike)| {
        let opts = Options {
            source_height: height,
            target_height: height,
            units: Units::Source,
            reading,
            ..Options::default()
        };
        (name, opts, despike)
    })
    .collect()
}

/// One reading of the model as a method: source-frame pixels `(15, 2, n)`, or with
/// `joints3d` the 3D joints `(15, 3, n)` in the same units (`retarget_joints3d`).
fn model_method<'a>(
    model: &'a Model<Vec<f32>>,
    opts: Options,
    despike: f32,
    joints3d: bool,
) -> Method<'a> {
    Box::new(move |s, t, n| {
        let e = |e: transmomo::Error| e.to_string();
        let (s, t) = (despiked(s, n, despike)?, despiked(t, n, despike)?);
        let (len, dims) = if joints3d {
            (
                model
                    .pipeline()
                    .joints3d_workspace_len(n, n, &opts)
                    .map_err(e)?,
                3,
            )
        } else {
            (
                model
                    .pipeline()
                    .pipeline_workspace_len(n, n, &opts)
                    .map_err(e)?,
                2,
            )
        };
        let (mut ws, mut out) = (vec![0f32; len], vec![0f32; JOINTS * dims * n]);
        if joints3d {
            model
                .pipeline()
                .retarget_joints3d(&s, n, &t, n, &opts, &mut out, &mut ws)
        } else {
            model
                .pipeline()
                .retarget_pixels(&s, n, &t, n, &opts, &mut out, &mut ws)
        }
        .map_err(e)?;
        Ok(out)
    })
}

/// The rule-based baselines.
fn baselines<'a>() -> Vec<(&'static str, Method<'a>)> {
    let mut m: Vec<(&'static str, Method<'a>)> = Vec::new();
    m.push((
        "limb normalisation",
        Box::new(|s, t, n| {
            let mut out = vec![0f32; 30 * n];
            skeleton::limb_norm(s, n, t, n, &mut out).map_err(|e| e.to_string())?;
            Ok(out)
        }),
    ));
    m.push((
        "limb normalisation, despiked",
        Box::new(|s, t, n| {
            let (s, t) = (
                despiked(s, n, DESPIKE_THRESHOLD)?,
                despiked(t, n, DESPIKE_THRESHOLD)?,
            );
            let mut out = vec![0f32; 30 * n];
            skeleton::limb_norm(&s, n, &t, n, &mut out).map_err(|e| e.to_string())?;
            Ok(out)
        }),
    ));
    m.push((
        "robust limb normalisation",
        Box::new(|s, t, n| {
            let (mut out, mut scratch) = (vec![0f32; 30 * n], vec![0f32; 30 * n]);
            skeleton::limb_norm_robust(
                s,
                n,
                t,
                n,
                ROBUST_RADIUS,
                ROBUST_QUANTILE,
                &mut out,
                &mut scratch,
            )
            .map_err(|e| e.to_string())?;
            Ok(out)
        }),
    ));
    m.push((
        "global normalisation (EDN)",
        Box::new(|s, t, n| {
            let mut out = vec![0f32; 30 * n];
            skeleton::global_norm(s, n, t, n, &mut out).map_err(|e| e.to_string())?;
            Ok(out)
        }),
    ));
    m.push((
        "identity (source unchanged)",
        Box::new(|s, _, _| Ok(s.to_vec())),
    ));
    m
}

/// A despiked copy of a `(15, 2, n)` sequence (`threshold` 0: a plain copy).
fn despiked(x: &[f32], n: usize, threshold: f32) -> Result<Vec<f32>, String> {
    let mut x = x.to_vec();
    crate::detect::despiked(&mut x, n, threshold).map_err(|e| e.to_string())?;
    Ok(x)
}

/// Median window radius and length quantile of the robust baseline: outliers of up to 2
/// frames are filtered, and the lengths ignore the longest 10% of frames.
pub const ROBUST_RADIUS: usize = 2;
pub const ROBUST_QUANTILE: f64 = 0.9;

/// Squared and absolute error sums and their count, after per-frame hip alignment.
#[derive(Default, Clone, Copy)]
pub struct Score {
    pub sq: f64,
    pub abs: f64,
    pub n: usize,
}

impl Score {
    pub fn add(&mut self, out: &[f32], gt: &[f32], frames: usize) {
        for j in 0..JOINTS {
            for c in 0..2 {
                for t in 0..frames {
                    let at = |x: &[f32], j: usize| f64::from(x[(j * 2 + c) * frames + t]);
                    let d = (at(out, j) - at(out, HIP)) - (at(gt, j) - at(gt, HIP));
                    self.sq += d * d;
                    self.abs += d.abs();
                    self.n += 1;
                }
            }
        }
    }

    pub fn mse(&self) -> f64 {
        self.sq / self.n as f64
    }

    pub fn mae(&self) -> f64 {
        self.abs / self.n as f64
    }
}

/// Scores every method on both variants: rows of (name, clean, noisy).
pub fn score(
    set: &Set,
    methods: &[(&'static str, Method<'_>)],
) -> Result<Vec<(&'static str, Score, Score)>, String> {
    let cases = set.cases();
    let mut rows = Vec::new();
    for (name, f) in methods {
        let mut errs = [Score::default(); 2];
        for (v, input) in [&set.clean, &set.noisy].into_iter().enumerate() {
            for &[a, p, b, q] in &cases {
                let out = f(set.seq(input, a, p), set.seq(input, b, q), set.frames)?;
                errs[v].add(&out, set.seq(&set.clean, a, q), set.frames);
            }
        }
        rows.push((*name, errs[0], errs[1]));
    }
    Ok(rows)
}

/// The model retargeting each source onto itself (target = source, ground truth = source):
/// its reconstruction error, the floor under every retargeting number of the table.
pub fn score_self(set: &Set, method: &Method<'_>) -> Result<(Score, Score), String> {
    let mut errs = [Score::default(); 2];
    for (v, input) in [&set.clean, &set.noisy].into_iter().enumerate() {
        for a in 0..set.clips {
            for p in 0..set.skeletons {
                let s = set.seq(input, a, p);
                let out = method(s, s, set.frames)?;
                errs[v].add(&out, set.seq(&set.clean, a, p), set.frames);
            }
        }
    }
    Ok((errs[0], errs[1]))
}

/// The table, paper Table 1 style: MSE in px², MAE in px and in % of the frame height.
pub fn table(rows: &[(&'static str, Score, Score)], height: f64) -> String {
    let mut s = String::new();
    s.push_str("| method | clean MSE (px²) | clean MAE (px) | clean MAE (% H) | noisy MSE (px²) | noisy MAE (px) | noisy MAE (% H) |\n");
    s.push_str("|---|---:|---:|---:|---:|---:|---:|\n");
    for (name, c, n) in rows {
        s.push_str(&format!(
            "| {name} | {:.1} | {:.2} | {:.2} | {:.1} | {:.2} | {:.2} |\n",
            c.mse(),
            c.mae(),
            100.0 * c.mae() / height,
            n.mse(),
            n.mae(),
            100.0 * n.mae() / height
        ));
    }
    s
}

/// A 3D output under test: (source, target, 3D ground truth, frames) -> `(15, 3, n)` joints
/// in the ground truth's frame and units (source pixels; x, −y, z towards the camera).
pub type Method3d<'a> = Box<dyn Fn(&[f32], &[f32], &[f32], usize) -> Result<Vec<f32>, String> + 'a>;

/// The novel view of the 3D table: both skeletons turned this far about the vertical.
pub const SIDE_YAW_DEG: f64 = 90.0;

/// The 3D rows: the model's one run and retarget's default (its 3D joints), and two flat
/// baselines that know no depth: the one run's 2D output, and the true 2D answer, each
/// lifted with z = 0.
pub fn methods3d<'a>(model: &'a Model<Vec<f32>>, height: f64) -> Vec<(&'static str, Method3d<'a>)> {
    let r = readings(height);
    let (plain, default) = (r[0], r[r.len() - 1]);
    let one = model_method(model, plain.1, plain.2, true);
    let dflt = model_method(model, default.1, default.2, true);
    let two_d = model_method(model, plain.1, plain.2, false);
    vec![
        (
            "TransMoMo, one run (--single)",
            Box::new(move |s, t, _, n| one(s, t, n)),
        ),
        (
            "TransMoMo, retarget's default",
            Box::new(move |s, t, _, n| dflt(s, t, n)),
        ),
        (
            "flat: the one run's 2D with z = 0",
            Box::new(move |s, t, _, n| two_d(s, t, n).map(|x| flat(&x, n))),
        ),
        (
            "flat: the true 2D with z = 0",
            Box::new(|_, _, gt, n| {
                let mut x = gt.to_vec();
                for j in 0..JOINTS {
                    x[(3 * j + 2) * n..][..n].fill(0.0);
                }
                Ok(x)
            }),
        ),
    ]
}

/// `(15, 2, n)` pixels (y down) as `(15, 3, n)` 3D joints (x, −y, 0).
fn flat(x: &[f32], n: usize) -> Vec<f32> {
    let mut out = vec![0f32; JOINTS * 3 * n];
    for j in 0..JOINTS {
        for t in 0..n {
            out[(3 * j) * n + t] = x[(2 * j) * n + t];
            out[(3 * j + 1) * n + t] = -x[(2 * j + 1) * n + t];
        }
    }
    out
}

/// 3D error sums over a set's cases, in pixels, after per-frame hip centring of both sides.
#[derive(Default, Clone, Copy)]
pub struct Score3d {
    /// Per-joint distances (MPJPE) and absolute depth errors, as output: the documented
    /// frame (right-handed, z towards the camera), nothing fitted.
    pub dist: f64,
    pub depth: f64,
    /// The same after one yaw about the vertical per case, and a mirror z → −z where it fits
    /// better (the most generous reading of a depth).
    pub dist_fit: f64,
    pub depth_fit: f64,
    /// Absolute 2D error of both turned by [`SIDE_YAW_DEG`] and projected (the novel view).
    pub side: f64,
    /// Joint-frames counted (each side error counts two coordinates per joint-frame).
    pub n: usize,
    /// Cases whose best fit was mirrored, and cases.
    pub mirrored: usize,
    pub cases: usize,
    /// Sums for the correlation of output and true depth (as output).
    sz: [f64; 5],
}

impl Score3d {
    /// Adds one case: `out` and `gt` `(15, 3, frames)`.
    pub fn add(&mut self, out: &[f32], gt: &[f32], frames: usize) {
        let centred = |x: &[f32]| -> Vec<[f64; 3]> {
            let mut v = vec![[0.0; 3]; JOINTS * frames];
            for j in 0..JOINTS {
                for t in 0..frames {
                    for c in 0..3 {
                        let at = |j: usize| f64::from(x[(3 * j + c) * frames + t]);
                        v[j * frames + t][c] = at(j) - at(HIP);
                    }
                }
            }
            v
        };
        let (o, g) = (centred(out), centred(gt));
        let dist = |o: &[[f64; 3]]| -> (f64, f64) {
            o.iter().zip(&g).fold((0.0, 0.0), |(d, z), (a, b)| {
                let e = [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
                (
                    d + (e[0] * e[0] + e[1] * e[1] + e[2] * e[2]).sqrt(),
                    z + e[2].abs(),
                )
            })
        };
        let (d, z) = dist(&o);
        self.dist += d;
        self.depth += z;
        // The best yaw in closed form (2D Procrustes in the x–z plane), with and without the
        // mirror.
        let mut best = (f64::INFINITY, 0.0, false);
        for mirror in [false, true] {
            let m: Vec<[f64; 3]> = o
                .iter()
                .map(|a| [a[0], a[1], if mirror { -a[2] } else { a[2] }])
                .collect();
            let (cs, sn) = m.iter().zip(&g).fold((0.0, 0.0), |(c, s), (a, b)| {
                (c + a[0] * b[0] + a[2] * b[2], s + a[2] * b[0] - a[0] * b[2])
            });
            let yaw = sn.atan2(cs);
            let turned: Vec<[f64; 3]> = m.iter().map(|a| turn(a, yaw)).collect();
            let (d, z) = dist(&turned);
            if d < best.0 {
                best = (d, z, mirror);
            }
        }
        self.dist_fit += best.0;
        self.depth_fit += best.1;
        self.mirrored += usize::from(best.2);
        let yaw = SIDE_YAW_DEG.to_radians();
        for (a, b) in o.iter().zip(&g) {
            let (a, b) = (turn(a, yaw), turn(b, yaw));
            self.side += (a[0] - b[0]).abs() + (a[1] - b[1]).abs();
        }
        for (a, b) in o.iter().zip(&g) {
            let (x, y) = (a[2], b[2]);
            for (s, v) in self.sz.iter_mut().zip([x, y, x * x, y * y, x * y]) {
                *s += v;
            }
        }
        self.n += o.len();
        self.cases += 1;
    }

    /// Pearson correlation of the output's depth with the true depth (hip-centred).
    pub fn depth_corr(&self) -> f64 {
        let n = self.n as f64;
        let [x, y, xx, yy, xy] = self.sz;
        let cov = xy / n - (x / n) * (y / n);
        let (vx, vy) = (xx / n - (x / n).powi(2), yy / n - (y / n).powi(2));
        if vx <= 0.0 || vy <= 0.0 {
            return 0.0;
        }
        cov / (vx * vy).sqrt()
    }
}

/// A point `[x, y, z]` turned by `yaw` about the vertical (y), right-handed.
fn turn(a: &[f64; 3], yaw: f64) -> [f64; 3] {
    let (s, c) = yaw.sin_cos();
    [c * a[0] + s * a[2], a[1], -s * a[0] + c * a[2]]
}

/// Scores every 3D method on the clean variant (the 3D truth is clean).
pub fn score3d(
    set: &Set,
    truth: &[f32],
    methods: &[(&'static str, Method3d<'_>)],
) -> Result<Vec<(&'static str, Score3d)>, String> {
    let mut rows = Vec::new();
    for (name, f) in methods {
        let mut sc = Score3d::default();
        for [a, p, b, q] in set.cases() {
            let gt = set.seq_dims(truth, a, q, 3);
            let out = f(
                set.seq(&set.clean, a, p),
                set.seq(&set.clean, b, q),
                gt,
                set.frames,
            )?;
            sc.add(&out, gt, set.frames);
        }
        rows.push((*name, sc));
    }
    Ok(rows)
}

/// The 3D table: errors in % of the frame height.
pub fn table3d(rows: &[(&'static str, Score3d)], height: f64) -> String {
    let mut s = format!(
        "| 3D output (clean inputs) | MPJPE (% H) | depth error (% H) | depth correlation | MPJPE, yaw and mirror fitted (% H) | depth error, fitted (% H) | mirrored fits | turned {SIDE_YAW_DEG:.0}°: 2D MAE (% H) |\n"
    );
    s.push_str("|---|---:|---:|---:|---:|---:|---:|---:|\n");
    for (name, r) in rows {
        let pc = |v: f64, n: usize| 100.0 * v / n as f64 / height;
        s.push_str(&format!(
            "| {name} | {:.2} | {:.2} | {:.2} | {:.2} | {:.2} | {} / {} | {:.2} |\n",
            pc(r.dist, r.n),
            pc(r.depth, r.n),
            r.depth_corr(),
            pc(r.dist_fit, r.n),
            pc(r.depth_fit, r.n),
            r.mirrored,
            r.cases,
            pc(r.side, 2 * r.n),
        ));
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A body-like cloud `(15, 3, n)` with depth, moving.
    fn cloud(n: usize) -> Vec<f32> {
        let mut x = vec![0f32; JOINTS * 3 * n];
        for j in 0..JOINTS {
            for t in 0..n {
                let (jf, tf) = (j as f32, t as f32);
                x[(3 * j) * n + t] = 10.0 * (jf * 1.3).sin() + tf;
                x[(3 * j + 1) * n + t] = 7.0 * jf - 2.0 * tf;
                x[(3 * j + 2) * n + t] = 5.0 * (jf * 0.7).cos() * (1.0 + 0.1 * tf);
            }
        }
        x
    }

    fn turned(x: &[f32], n: usize, yaw: f64, mirror: bool) -> Vec<f32> {
        let mut out = x.to_vec();
        for j in 0..JOINTS {
            for t in 0..n {
                let at = |c: usize| f64::from(x[(3 * j + c) * n + t]);
                let z = if mirror { -at(2) } else { at(2) };
                let p = turn(&[at(0), at(1), z], yaw);
                for c in 0..3 {
                    out[(3 * j + c) * n + t] = p[c] as f32;
                }
            }
        }
        out
    }

    #[test]
    fn fit_undoes_one_yaw_and_a_mirror_and_nothing_else() {
        let n = 8;
        let gt = cloud(n);
        let mut exact = Score3d::default();
        exact.add(&gt, &gt, n);
        assert!(exact.dist < 1e-9 && exact.side < 1e-9 && (exact.depth_corr() - 1.0).abs() < 1e-9);
        // Turned by 0.4 rad and mirrored: as output it is off, fitted it is exact.
        let out = turned(&gt, n, 0.4, true);
        let mut s = Score3d::default();
        s.add(&out, &gt, n);
        assert!(s.dist > 1.0 && s.depth > 0.5, "{}", s.dist);
        assert!(s.dist_fit < 1e-3 && s.depth_fit < 1e-3, "{}", s.dist_fit);
        assert_eq!(s.mirrored, 1);
        // Depth alone negated: correlation -1 when nothing else moved off the vertical.
        let mut flip = gt.clone();
        for j in 0..JOINTS {
            for v in &mut flip[(3 * j + 2) * n..][..n] {
                *v = -*v;
            }
        }
        let mut f = Score3d::default();
        f.add(&flip, &gt, n);
        assert!((f.depth_corr() + 1.0).abs() < 1e-6, "{}", f.depth_corr());
        // The side view of a flat copy errs by the true depth (hip-centred), exactly.
        let flat: Vec<f32> = {
            let mut x = gt.clone();
            for j in 0..JOINTS {
                x[(3 * j + 2) * n..][..n].fill(0.0);
            }
            x
        };
        let mut sf = Score3d::default();
        sf.add(&flat, &gt, n);
        assert!(
            (sf.side - sf.depth).abs() < 1e-3 * sf.depth,
            "{} vs {}",
            sf.side,
            sf.depth
        );
    }
}
