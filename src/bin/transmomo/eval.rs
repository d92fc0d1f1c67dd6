//! `transmomo eval`: the paper's MSE / MAE after hip alignment on a ground-truth set.
//!
//! A set is a folder with `clean.npy` and `noisy.npy`, float32 `(clips, skeletons, 15, 2,
//! T)` pixels (every clip performed by every skeleton, seen from that clip's camera), and
//! `frame.txt` (`WxH`). A case is source = clip A on skeleton P, target = clip B on
//! skeleton Q, ground truth = clip A on skeleton Q, for all A ≠ B and P ≠ Q; the noisy
//! variant reads its inputs from `noisy.npy` and its ground truth from `clean.npy`.
#![forbid(unsafe_code)]

use transmomo::input::DESPIKE_THRESHOLD;
use transmomo::pipeline::{Options, Units};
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
}

impl Set {
    fn seq<'a>(&self, data: &'a [f32], clip: usize, skel: usize) -> &'a [f32] {
        let n = 30 * self.frames;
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
        // (name, ensemble, hold_edges, speeds: 1 plain, 2 two, 3 chosen among three, despike)
        for (name, ensemble, hold_edges, speeds, despike) in [
            ("TransMoMo, one run (--single)", false, false, 1, 0.0),
            (
                "TransMoMo, one run, held edges (hold_edges)",
                false,
                true,
                1,
                0.0,
            ),
            ("TransMoMo, 4-run ensemble, held edges", true, true, 1, 0.0),
            (
                "TransMoMo, 4 runs, held edges, despiked",
                true,
                true,
                1,
                DESPIKE_THRESHOLD,
            ),
            (
                "TransMoMo, 4 runs at two speeds, held edges, despiked",
                true,
                true,
                2,
                DESPIKE_THRESHOLD,
            ),
            (
                "TransMoMo, 4 runs at speeds chosen among three, held edges, despiked (retarget's default)",
                true,
                true,
                3,
                DESPIKE_THRESHOLD,
            ),
        ] {
            let opts = Options {
                source_height: height,
                target_height: height,
                units: Units::Source,
                ensemble,
                hold_edges,
                half_speed: speeds == 2,
                adaptive_speed: speeds == 3,
                ..Options::default()
            };
            m.push((
                name,
                Box::new(move |s, t, n| {
                    let e = |e: transmomo::Error| e.to_string();
                    let (s, t) = (despiked(s, n, despike)?, despiked(t, n, despike)?);
                    let len = model.pipeline_workspace_len(n, n, &opts).map_err(e)?;
                    let (mut ws, mut out) = (vec![0f32; len], vec![0f32; 30 * n]);
                    model
                        .retarget_pixels(&s, n, &t, n, &opts, &mut out, &mut ws)
                        .map_err(e)?;
                    Ok(out)
                }),
            ));
        }
    }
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
