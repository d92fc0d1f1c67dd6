//! Pose-detector input as detectors give it: per-joint confidences, joints missing for a
//! few frames, jitter. [`fill_missing`] treats joints below a confidence as missing and
//! fills them in time; [`smooth`] is the temporal Gaussian the paper applies to its
//! detector tracks (supplementary material: nearest-neighbour filling, then σ = 2 frames);
//! [`despike`] finds joints that jump away for a few frames (detector outliers) and fills
//! them the same way.
//! Plain slices, in place or into the caller's buffer; nothing allocates.
//!
//! ```
//! use transmomo::input::{fill_missing, smooth, Fill};
//! let frames = 4;
//! // (15, 2, T) pixels and (15, T) confidences; joint 3 is unreliable in frames 1 and 2.
//! let mut x: Vec<f32> = (0..30 * frames).map(|i| (i % 7) as f32 * 10.0).collect();
//! let mut conf = vec![0.9f32; 15 * frames];
//! conf[3 * frames + 1] = 0.1;
//! conf[3 * frames + 2] = 0.0;
//! let report = fill_missing(&mut x, &conf, frames, 0.3, Fill::Linear)?;
//! assert_eq!(report.filled[3], 2);
//! let mut out = vec![0f32; x.len()];
//! smooth(&x, 2, frames, 2.0, &mut out)?;
//! # Ok::<(), transmomo::Error>(())
//! ```
#![forbid(unsafe_code)]

use crate::error::{check_len, elems, Error, Result};
use crate::skeleton::{HIP, JOINTS};

/// How a missing joint is filled between the nearest confident frames before and after it
/// (at the clip's ends, where only one side exists, both modes copy the nearest).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Fill {
    /// Linear in time between the two nearest confident frames (the default).
    Linear,
    /// The nearest confident frame's position (the paper's rule; the earlier one on ties).
    Nearest,
}

/// What [`fill_missing`] did.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct FillReport {
    /// Frames filled, per joint ([`crate::joints`] order).
    pub filled: [usize; JOINTS],
    /// Frames where no joint was confident (no person): every joint of them was filled.
    pub empty_frames: usize,
}

const NECK: usize = 1;
const SHOULDERS: (usize, usize) = (2, 5);
const HIPS: (usize, usize) = (9, 12);

/// Fills, in place, the joints of `x` `(15, 2, frames)` whose confidence in `conf`
/// `(15, frames)` is below `min_conf` (or is NaN), from the same joint's confident frames
/// (see [`Fill`]). Their coordinates may hold anything (detectors write 0 or NaN there);
/// confident ones must be finite. Neck and mid-hip, which the learning space rebuilds from
/// the shoulders and hips, are taken as those midpoints in frames where they are missing
/// (and both shoulders, or hips, are not). A joint confident in no frame is
/// [`Error::MissingJoint`] naming it: guessing a whole limb would be worse than refusing.
pub fn fill_missing(
    x: &mut [f32],
    conf: &[f32],
    frames: usize,
    min_conf: f32,
    mode: Fill,
) -> Result<FillReport> {
    check_track(x, frames)?;
    check_len(
        conf.len(),
        JOINTS * frames,
        "confidences must be (15, frames)",
    )?;
    if !min_conf.is_finite() {
        return Err(Error::NonFinite("minimum confidence"));
    }
    let ok = |j: usize, t: usize| conf[j * frames + t] >= min_conf; // false for NaN
    for j in 0..JOINTS {
        for t in (0..frames).filter(|&t| ok(j, t)) {
            for c in 0..2 {
                if !x[(2 * j + c) * frames + t].is_finite() {
                    return Err(Error::NonFinite("a confident joint"));
                }
            }
        }
    }
    let mut report = FillReport {
        empty_frames: (0..frames)
            .filter(|&t| (0..JOINTS).all(|j| !ok(j, t)))
            .count(),
        ..FillReport::default()
    };
    // Every joint but the two midpoints, from its own confident frames.
    for j in (0..JOINTS).filter(|&j| j != NECK && j != HIP) {
        report.filled[j] = fill_joint(x, frames, j, |t| ok(j, t), mode)?;
    }
    // Neck and mid-hip: their own confident frames where they have some, the midpoint of
    // the (now complete) pair elsewhere.
    for (j, (a, b)) in [(NECK, SHOULDERS), (HIP, HIPS)] {
        let mut n = 0;
        for t in (0..frames).filter(|&t| !ok(j, t)) {
            for c in 0..2 {
                let at = |k: usize| x[(2 * k + c) * frames + t];
                x[(2 * j + c) * frames + t] = 0.5 * (at(a) + at(b));
            }
            n += 1;
        }
        report.filled[j] = n;
    }
    Ok(report)
}

/// A `(15, 2, frames)` track of at least one frame.
fn check_track(x: &[f32], frames: usize) -> Result<()> {
    if frames == 0 {
        return Err(Error::SequenceTooShort { frames, min: 1 });
    }
    check_len(
        x.len(),
        elems(&[JOINTS, 2, frames])?,
        "joints must be (15, 2, frames)",
    )
}

/// Fills joint `j` where `valid(t)` is false; returns the frames filled.
fn fill_joint(
    x: &mut [f32],
    frames: usize,
    j: usize,
    valid: impl Fn(usize) -> bool,
    mode: Fill,
) -> Result<usize> {
    let first = (0..frames)
        .find(|&t| valid(t))
        .ok_or(Error::MissingJoint { joint: j })?;
    let mut filled = 0;
    let mut prev = None::<usize>; // last confident frame before t
    let mut t = 0;
    while t < frames {
        if valid(t) {
            prev = Some(t);
            t += 1;
            continue;
        }
        // A gap [t, end): bounded by `prev` (if any) and `next` (if any).
        let end = (t..frames).find(|&u| valid(u)).unwrap_or(frames);
        let next = (end < frames).then_some(end);
        for u in t..end {
            for c in 0..2 {
                let row = (2 * j + c) * frames;
                let v = match (prev, next) {
                    (Some(a), Some(b)) => {
                        let (xa, xb) = (f64::from(x[row + a]), f64::from(x[row + b]));
                        match mode {
                            Fill::Linear => xa + (xb - xa) * (u - a) as f64 / (b - a) as f64,
                            Fill::Nearest if u - a <= b - u => xa,
                            Fill::Nearest => xb,
                        }
                    }
                    (Some(a), None) => f64::from(x[row + a]),
                    (None, _) => f64::from(x[row + first]),
                };
                x[row + u] = v as f32;
            }
        }
        filled += end - t;
        t = end;
    }
    Ok(filled)
}

/// Half-width (frames) of [`despike`]'s median window: 9 frames see through an outlier
/// that lasts up to 4 of them.
pub const DESPIKE_RADIUS: usize = 4;

/// [`despike`]'s usual threshold, in person sizes: chosen on the training-distribution
/// check (`make_data.py --train-check`, among 0.05 to 0.15: lower ones flag fast limbs).
pub const DESPIKE_THRESHOLD: f32 = 0.12;

/// What a swap of left and right labels must save in motion, in person sizes, for
/// [`despike`] to undo it (paid once where it starts and once where it ends, the clip's
/// ends included). On the synthetic sets, which have no swaps, none is found at any value
/// tried (0.1 and up); on the real MediaPipe track (fixtures/detector/real) a 5-frame flip
/// of the upper body is undone at every value from 0.1 to 2, while at 0.5 or below a long
/// run of the legs, whose labels change where they cross and are ambiguous there, is
/// swapped too: 1 leaves it, with a margin.
pub const SWAP_PENALTY: f64 = 1.0;

/// The joint chains [`despike`] may find with left and right labels swapped, as (right,
/// left) pairs: shoulders, elbows, wrists; hips, knees, ankles. Detectors flip the upper
/// and the lower body independently (a front/back confusion for a few frames).
const SWAP_PAIRS: [[(usize, usize); 3]; 2] =
    [[(2, 5), (3, 6), (4, 7)], [(9, 12), (10, 13), (11, 14)]];

/// What [`despike`] did.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct DespikeReport {
    /// Frames whose left and right labels were swapped back: arms, legs.
    pub swapped: [usize; 2],
    /// Outlier frames filled, per joint ([`crate::joints`] order).
    pub filled: [usize; JOINTS],
}

/// Cleans two kinds of pose-detector error in a finite `(15, 2, frames)` track, in place:
///
/// 1. **Left/right swaps.** A detector often trades the left and right labels of the upper
///    or the lower body for a few frames (shoulders, elbows and wrists together, or hips,
///    knees and ankles). For each of the two chains the labelling over the whole clip that
///    moves the joints least from frame to frame, where each change of labelling costs
///    [`SWAP_PENALTY`] person sizes, is found exactly (a two-state Viterbi pass) and
///    applied.
/// 2. **Outliers.** A joint is an outlier in a frame where it lies more than `threshold`
///    person sizes from its running median over [`DESPIKE_RADIUS`] frames either side (each
///    coordinate's median; the clip's ends repeat the edge frame, so motion through them
///    is not flagged); outliers are filled in time as [`fill_missing`] (linear) fills
///    missing joints. Motion that keeps its direction over the window is its own median,
///    so real fast limbs pass; a jump that goes and comes back within 4 frames does not.
///
/// The person size is the 90th percentile over frames of the larger side of each frame's
/// bounding box in the running median (each joint's 9-frame median). `mask` `(15, frames)` receives the confidences used for the
/// filling: 0 where an outlier was found, 1 elsewhere (it is the scratch of both steps).
/// `x` must be finite (fill missing joints first). Nothing allocates.
///
/// ```
/// use transmomo::input::{despike, DESPIKE_THRESHOLD};
/// let frames = 20;
/// // A person 300 px tall walking right; the right wrist (joint 4) jumps 60 px up in
/// // frames 7 and 8, as a detector's wrong match does.
/// let mut x = vec![0f32; 30 * frames];
/// for j in 0..15 {
///     for t in 0..frames {
///         x[2 * j * frames + t] = 100.0 + 20.0 * j as f32 + 5.0 * t as f32;
///         x[(2 * j + 1) * frames + t] = 20.0 * j as f32;
///     }
/// }
/// let clean = x.clone();
/// x[9 * frames + 7] -= 60.0;
/// x[9 * frames + 8] -= 60.0;
/// let mut mask = vec![0f32; 15 * frames];
/// let report = despike(&mut x, frames, DESPIKE_THRESHOLD, &mut mask)?;
/// assert_eq!((report.filled[4], report.swapped), (2, [0, 0]));
/// assert_eq!((mask[4 * frames + 7], mask[4 * frames + 8]), (0.0, 0.0));
/// assert!(x.iter().zip(&clean).all(|(a, b)| (a - b).abs() < 1e-3));
/// # Ok::<(), transmomo::Error>(())
/// ```
pub fn despike(
    x: &mut [f32],
    frames: usize,
    threshold: f32,
    mask: &mut [f32],
) -> Result<DespikeReport> {
    check_track(x, frames)?;
    check_len(mask.len(), JOINTS * frames, "mask must be (15, frames)")?;
    if !(threshold.is_finite() && threshold > 0.0) {
        return Err(Error::InvalidArgument(
            "despike threshold must be a positive number",
        ));
    }
    crate::error::check_finite(x, "joints")?;
    let size = person_size(x, frames, mask);
    let mut report = DespikeReport::default();
    if size > 0.0 {
        for (pairs, n) in SWAP_PAIRS.iter().zip(&mut report.swapped) {
            *n = unswap(x, frames, pairs, SWAP_PENALTY * size, mask);
        }
    }
    let limit = f64::from(threshold) * size;
    for j in 0..JOINTS {
        let mut kept = 0;
        for t in 0..frames {
            let dx = f64::from(x[2 * j * frames + t]) - running_median(x, frames, 2 * j, t);
            let dy =
                f64::from(x[(2 * j + 1) * frames + t]) - running_median(x, frames, 2 * j + 1, t);
            let out = size > 0.0 && libm::sqrt(dx * dx + dy * dy) > limit;
            mask[j * frames + t] = if out { 0.0 } else { 1.0 };
            kept += usize::from(!out);
        }
        if kept == 0 {
            // Flagged everywhere means no track to fill from: keep it as it is.
            mask[j * frames..(j + 1) * frames].fill(1.0);
        }
    }
    report.filled = fill_missing(x, mask, frames, 0.5, Fill::Linear)?.filled;
    Ok(report)
}

/// The running median of row `r` of a `(rows, frames)` array at frame `t`, over
/// [`DESPIKE_RADIUS`] frames either side, the ends repeated.
fn running_median(x: &[f32], frames: usize, r: usize, t: usize) -> f64 {
    let mut w = [0f64; 2 * DESPIKE_RADIUS + 1];
    for (k, v) in w.iter_mut().enumerate() {
        let u = (t + k).saturating_sub(DESPIKE_RADIUS).min(frames - 1);
        *v = f64::from(x[r * frames + u]);
    }
    w.sort_unstable_by(f64::total_cmp);
    w[DESPIKE_RADIUS]
}

/// [`despike`]'s person size; `scratch` holds at least `frames` values.
fn person_size(x: &[f32], frames: usize, scratch: &mut [f32]) -> f64 {
    // Per-frame extents of the median pose, then their 90th percentile (linear between
    // order statistics, as numpy's default).
    let ext = &mut scratch[..frames];
    for (t, e) in ext.iter_mut().enumerate() {
        let mut side = 0f64;
        for c in 0..2 {
            let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
            for j in 0..JOINTS {
                let m = running_median(x, frames, 2 * j + c, t);
                lo = lo.min(m);
                hi = hi.max(m);
            }
            side = side.max(hi - lo);
        }
        *e = side as f32;
    }
    ext.sort_unstable_by(f32::total_cmp);
    let pos = 0.9 * (frames - 1) as f64;
    let (lo, hi) = (libm::floor(pos) as usize, libm::ceil(pos) as usize);
    f64::from(ext[lo]) + (f64::from(ext[hi]) - f64::from(ext[lo])) * (pos - lo as f64)
}

/// Undoes left/right swaps of one limb pair (see [`despike`]): the two-state labelling
/// (as given, or swapped) of least total motion plus `penalty` per change, found by a
/// Viterbi pass whose back pointers go in `back` (at least `2 * frames` values); the
/// clip may start and end either way (swapped costs one change at each). Returns the
/// frames swapped.
fn unswap(
    x: &mut [f32],
    frames: usize,
    pairs: &[(usize, usize); 3],
    penalty: f64,
    back: &mut [f32],
) -> usize {
    let at = |x: &[f32], j: usize, t: usize| {
        (
            f64::from(x[2 * j * frames + t]),
            f64::from(x[(2 * j + 1) * frames + t]),
        )
    };
    // Motion from frame t-1 labelled `p` to frame t labelled `s`.
    let step = |x: &[f32], t: usize, p: usize, s: usize| -> f64 {
        let mut d = 0.0;
        for &(r, l) in pairs {
            let pick = |lab: usize, side: usize| if (lab ^ side) == 0 { r } else { l };
            for side in 0..2 {
                let (a, b) = (at(x, pick(s, side), t), at(x, pick(p, side), t - 1));
                d += libm::sqrt((a.0 - b.0) * (a.0 - b.0) + (a.1 - b.1) * (a.1 - b.1));
            }
        }
        d
    };
    let mut cost = [0.0, penalty];
    for t in 1..frames {
        let mut next = [0.0; 2];
        for (s, n) in next.iter_mut().enumerate() {
            let mut best = (f64::INFINITY, 0);
            for (p, &before) in cost.iter().enumerate() {
                let change = if p == s { 0.0 } else { penalty };
                let c = before + step(x, t, p, s) + change;
                if c < best.0 {
                    best = (c, p);
                }
            }
            *n = best.0;
            back[2 * t + s] = best.1 as f32;
        }
        cost = next;
    }
    // Ending swapped costs a change too, so a run at either end of the clip pays twice,
    // as one inside it does: a flip near an end is not "fixed" by swapping all the rest.
    let mut s = usize::from(cost[1] + penalty < cost[0]);
    let mut swapped = 0;
    for t in (0..frames).rev() {
        if s == 1 {
            swapped += 1;
            for &(r, l) in pairs {
                for c in 0..2 {
                    x.swap((2 * r + c) * frames + t, (2 * l + c) * frames + t);
                }
            }
        }
        if t > 0 {
            s = back[2 * t + s] as usize;
        }
    }
    swapped
}

/// Largest σ (frames) [`smooth`] takes: a window of ±3σ = 48 frames (1.6 s at 30 fps).
pub const MAX_SIGMA: f64 = 16.0;

/// Temporal Gaussian smoothing of a `(15, dims, frames)` sequence into `out` (same shape):
/// taps `exp(-k²/2σ²)` for |k| ≤ ⌈3σ⌉, normalised. Beyond the clip's ends the sequence is
/// continued by point reflection about the end value (`x[-k] = 2·x[0] − x[k]`), so motion
/// that runs through an end is not pulled back (a constant-velocity track is unchanged, and
/// the clip keeps its extent). `sigma = 0` copies. `dims` is 2 or 3.
pub fn smooth(x: &[f32], dims: usize, frames: usize, sigma: f64, out: &mut [f32]) -> Result<()> {
    if dims != 2 && dims != 3 {
        return Err(Error::InvalidArgument("dims must be 2 or 3"));
    }
    crate::skeleton::check_same_shape(x, dims, frames, out)?;
    if !(sigma.is_finite() && (0.0..=MAX_SIGMA).contains(&sigma)) {
        return Err(Error::InvalidArgument(
            "sigma must be within 0 to 16 frames",
        ));
    }
    crate::error::check_finite(x, "sequence")?;
    if sigma == 0.0 {
        out.copy_from_slice(x);
        return Ok(());
    }
    let r = libm::ceil(3.0 * sigma) as usize;
    let mut taps = [0f64; 3 * MAX_SIGMA as usize + 1];
    for (k, w) in taps.iter_mut().enumerate().take(r + 1) {
        let k = k as f64;
        *w = libm::exp(-k * k / (2.0 * sigma * sigma));
    }
    let norm = taps[0] + 2.0 * taps[1..=r].iter().sum::<f64>();
    let last = frames as isize - 1;
    for (src, dst) in x.chunks_exact(frames).zip(out.chunks_exact_mut(frames)) {
        // The value at any integer time, reflected through the ends as often as needed.
        let at = |t: isize| -> f64 {
            let (mut t, mut base, mut sign) = (t, 0.0f64, 1.0f64);
            loop {
                if t < 0 {
                    // x[-k] = 2 x[0] - x[k]
                    base += sign * 2.0 * f64::from(src[0]);
                    sign = -sign;
                    t = -t;
                } else if t > last {
                    base += sign * 2.0 * f64::from(src[last as usize]);
                    sign = -sign;
                    t = 2 * last - t;
                } else {
                    return base + sign * f64::from(src[t as usize]);
                }
                if last == 0 {
                    // One frame: every reflection lands on it.
                    return base + sign * f64::from(src[0]);
                }
            }
        };
        for (t, o) in dst.iter_mut().enumerate() {
            let t = t as isize;
            let mut acc = taps[0] * at(t);
            for (k, &w) in taps.iter().enumerate().take(r + 1).skip(1) {
                acc += w * (at(t - k as isize) + at(t + k as isize));
            }
            *o = (acc / norm) as f32;
        }
    }
    Ok(())
}

/// Keypoint layouts of pose detectors, and how each gives the 15 joints of [`crate::joints`].
///
/// | joint | BODY_25 | BODY_25B, COCO-17, Halpe-26 | COCO-18 | MediaPipe 33 |
/// |---|---|---|---|---|
/// | 0 Nose | 0 | 0 | 0 | 0 |
/// | 1 Neck | 1 | mid(5, 6) | mid(2, 5) | mid(11, 12) |
/// | 2 RShoulder | 2 | 6 | 2 | 12 |
/// | 3 RElbow | 3 | 8 | 3 | 14 |
/// | 4 RWrist | 4 | 10 | 4 | 16 |
/// | 5 LShoulder | 5 | 5 | 5 | 11 |
/// | 6 LElbow | 6 | 7 | 6 | 13 |
/// | 7 LWrist | 7 | 9 | 7 | 15 |
/// | 8 MidHip | 8 | mid(11, 12) | mid(8, 11) | mid(23, 24) |
/// | 9 RHip | 9 | 12 | 8 | 24 |
/// | 10 RKnee | 10 | 14 | 9 | 26 |
/// | 11 RAnkle | 11 | 16 | 10 | 28 |
/// | 12 LHip | 12 | 11 | 11 | 23 |
/// | 13 LKnee | 13 | 13 | 12 | 25 |
/// | 14 LAnkle | 14 | 15 | 13 | 27 |
///
/// `mid(a, b)` is the midpoint with the lower of the two confidences: the neck and mid-hip
/// are what the learning space rebuilds from the shoulders and hips anyway (BODY_25B's
/// "upper neck" and Halpe's neck and hip points are not used for that reason).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Layout {
    /// This library's 15 joints, `(T, 15, 3)` with a confidence column.
    Body15,
    /// OpenPose BODY_25 (its first 15 points are the 15 joints).
    Body25,
    /// OpenPose BODY_25B (COCO order for its first 17 points).
    Body25B,
    /// OpenPose COCO (18 points).
    Coco18,
    /// COCO keypoints (17 points: MMPose, Detectron2, YOLO-pose).
    Coco17,
    /// Halpe-26 (AlphaPose): COCO-17 plus head, neck, hip and feet.
    Halpe26,
    /// MediaPipe Pose landmarks (33 points, normalised coordinates).
    MediaPipe33,
}

/// Where a joint comes from in a layout.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Src {
    Point(u8),
    Mid(u8, u8),
}

impl Layout {
    /// Every layout, with the name [`Layout::from_name`] takes.
    pub const ALL: [(Layout, &'static str); 7] = [
        (Layout::Body15, "body15"),
        (Layout::Body25, "openpose"),
        (Layout::Body25B, "openpose-body25b"),
        (Layout::Coco18, "openpose-coco18"),
        (Layout::Coco17, "coco17"),
        (Layout::Halpe26, "halpe26"),
        (Layout::MediaPipe33, "mediapipe33"),
    ];

    /// `body15`, `openpose` (BODY_25), `openpose-body25b`, `openpose-coco18`, `coco17`,
    /// `halpe26` or `mediapipe33`.
    pub fn from_name(s: &str) -> Option<Layout> {
        Layout::ALL.iter().find(|(_, n)| *n == s).map(|(l, _)| *l)
    }

    /// The name of [`Layout::from_name`].
    pub fn name(self) -> &'static str {
        Layout::ALL
            .iter()
            .find(|(l, _)| *l == self)
            .map_or("?", |(_, n)| n)
    }

    /// Keypoints per person in this layout.
    pub fn points(self) -> usize {
        match self {
            Layout::Body15 => 15,
            Layout::Body25 | Layout::Body25B => 25,
            Layout::Coco18 => 18,
            Layout::Coco17 => 17,
            Layout::Halpe26 => 26,
            Layout::MediaPipe33 => 33,
        }
    }

    fn sources(self) -> [Src; JOINTS] {
        use Src::{Mid, Point as P};
        // Right side then left side: shoulder, elbow, wrist, hip, knee, ankle.
        let (r, l, nose, neck, mid_hip): ([u8; 6], [u8; 6], u8, Src, Src) = match self {
            Layout::Body15 | Layout::Body25 => {
                ([2, 3, 4, 9, 10, 11], [5, 6, 7, 12, 13, 14], 0, P(1), P(8))
            }
            Layout::Body25B | Layout::Coco17 | Layout::Halpe26 => (
                [6, 8, 10, 12, 14, 16],
                [5, 7, 9, 11, 13, 15],
                0,
                Mid(5, 6),
                Mid(11, 12),
            ),
            Layout::Coco18 => (
                [2, 3, 4, 8, 9, 10],
                [5, 6, 7, 11, 12, 13],
                0,
                Mid(2, 5),
                Mid(8, 11),
            ),
            Layout::MediaPipe33 => (
                [12, 14, 16, 24, 26, 28],
                [11, 13, 15, 23, 25, 27],
                0,
                Mid(11, 12),
                Mid(23, 24),
            ),
        };
        [
            P(nose),
            neck,
            P(r[0]),
            P(r[1]),
            P(r[2]),
            P(l[0]),
            P(l[1]),
            P(l[2]),
            mid_hip,
            P(r[3]),
            P(r[4]),
            P(r[5]),
            P(l[3]),
            P(l[4]),
            P(l[5]),
        ]
    }
}

/// One person's keypoints of one frame, `points` rows of `cols` values (x, y, then the
/// confidence in column `conf_col`), to the 15 joints of frame `t` of `x` `(15, 2, frames)`
/// and `conf` `(15, frames)`; coordinates are multiplied by `scale` (the image size for
/// MediaPipe's normalised coordinates, else 1). A keypoint with a NaN coordinate gets
/// confidence 0.
pub fn map_keypoints(
    layout: Layout,
    kp: &[f32],
    cols: usize,
    conf_col: usize,
    scale: [f32; 2],
    t: usize,
    frames: usize,
    x: &mut [f32],
    conf: &mut [f32],
) -> Result<()> {
    if cols < 3 || conf_col < 2 || conf_col >= cols {
        return Err(Error::InvalidArgument(
            "keypoints need x, y and a confidence column",
        ));
    }
    check_len(
        kp.len(),
        layout.points() * cols,
        "keypoints must be (points, cols)",
    )?;
    check_len(
        x.len(),
        elems(&[JOINTS, 2, frames])?,
        "joints must be (15, 2, frames)",
    )?;
    check_len(
        conf.len(),
        JOINTS * frames,
        "confidences must be (15, frames)",
    )?;
    if t >= frames {
        return Err(Error::InvalidArgument("frame index past the sequence"));
    }
    let point = |i: u8| {
        let r = &kp[i as usize * cols..][..cols];
        let (px, py) = (r[0] * scale[0], r[1] * scale[1]);
        let c = if px.is_finite() && py.is_finite() && r[conf_col].is_finite() {
            r[conf_col]
        } else {
            0.0
        };
        (px, py, c)
    };
    for (j, src) in layout.sources().iter().enumerate() {
        let (px, py, c) = match *src {
            Src::Point(i) => point(i),
            Src::Mid(a, b) => {
                let (p, q) = (point(a), point(b));
                (0.5 * (p.0 + q.0), 0.5 * (p.1 + q.1), p.2.min(q.2))
            }
        };
        x[2 * j * frames + t] = px;
        x[(2 * j + 1) * frames + t] = py;
        conf[j * frames + t] = c;
    }
    Ok(())
}
