//! Pose-detector files to a `(15, 2, T)` track: the formats of `--source-format` /
//! `--target-format`, the choice of one person per frame, then the core's missing-joint
//! filling, outlier removal and smoothing (`transmomo::input`).

use std::path::Path;

use transmomo::input::{despike, fill_missing, map_keypoints, smooth, Fill, Layout};
use transmomo::skeleton::{JOINTS, JOINT_NAMES};

use crate::json::{self, Value};
use crate::npy;

/// How to read and clean one input.
#[derive(Clone, Debug)]
pub struct Reading {
    /// `npy` (the `(15, 2, T)` array) or a layout name of [`Layout::from_name`].
    pub format: String,
    pub min_confidence: f32,
    pub fill: Fill,
    /// Outlier threshold of [`despike`] in person sizes (0: none).
    pub despike: f32,
    /// Temporal Gaussian σ in frames (0: none).
    pub smooth: f64,
    /// Index of the person to follow at the first frame with people (default: largest).
    pub person: Option<usize>,
    /// Image size, for MediaPipe's normalised coordinates.
    pub size: Option<(f64, f64)>,
    /// Frames `start..end` of the file only (before tracking and filling).
    pub range: Option<(usize, usize)>,
}

/// A cleaned track and what was done to get it.
pub struct Track {
    pub x: Vec<f32>,
    pub frames: usize,
    pub summary: String,
}

/// The formats `--source-format` takes, for messages.
pub const FORMATS: &str =
    "npy, body15, openpose, openpose-body25b, openpose-coco18, coco17, halpe26, mediapipe33";

/// Every person of every frame, in the layout's own keypoints (`points * cols` floats).
struct Frames {
    layout: Layout,
    cols: usize,
    conf_col: usize,
    people: Vec<Vec<Vec<f32>>>,
}

pub fn read(path: &str, r: &Reading) -> Result<Track, String> {
    if r.format == "npy" {
        return Err("npy input is read by the caller".into());
    }
    let layout = Layout::from_name(&r.format)
        .ok_or_else(|| format!("unknown format {:?}: one of {FORMATS}", r.format))?;
    let mut frames = if Path::new(path).is_dir() {
        read_openpose_dir(path, layout)?
    } else if path.ends_with(".json") {
        read_json_file(path, layout)?
    } else {
        read_npy(path, layout)?
    };
    if let Some((a, b)) = r.range {
        let n = frames.people.len();
        if a >= b || b > n {
            return Err(bad(
                path,
                format!("--range {a}:{b} is not within its {n} frames"),
            ));
        }
        frames.people = frames.people.drain(a..b).collect();
    }
    let scale = match layout {
        Layout::MediaPipe33 => {
            let (w, h) = r.size.ok_or_else(|| {
                format!("{path}: MediaPipe coordinates are normalised: give the image size (--source-size/--target-size WxH)")
            })?;
            [w as f32, h as f32]
        }
        _ => [1.0, 1.0],
    };
    track(path, &frames, scale, r)
}

fn bad(path: &str, why: impl std::fmt::Display) -> String {
    format!("{path}: {why}")
}

/// `(T, points, cols)` npy, one person per frame.
fn read_npy(path: &str, layout: Layout) -> Result<Frames, String> {
    let bytes = std::fs::read(path).map_err(|e| bad(path, e))?;
    let a = npy::parse(&bytes).map_err(|e| bad(path, e.0))?;
    let (t, k, c) = match a.shape[..] {
        [t, k, c] if t > 0 => (t, k, c),
        _ => {
            return Err(bad(
                path,
                format!(
                    "expected (T, {}, 3) keypoints for {}, got shape {:?}",
                    layout.points(),
                    layout.name(),
                    a.shape
                ),
            ))
        }
    };
    if k != layout.points() {
        return Err(bad(
            path,
            format!(
                "{} has {} keypoints per person, this array {k} (shape {:?}): wrong --*-format?",
                layout.name(),
                layout.points(),
                a.shape
            ),
        ));
    }
    let conf_col = conf_col(layout, c).ok_or_else(|| {
        bad(
            path,
            format!(
                "expected 3 columns (x, y, confidence){}, got {c}",
                if layout == Layout::MediaPipe33 {
                    " or 4 (x, y, z, visibility)"
                } else {
                    ""
                }
            ),
        )
    })?;
    let people = a
        .data
        .chunks_exact(k * c)
        .map(|p| vec![p.to_vec()])
        .collect::<Vec<_>>();
    debug_assert_eq!(people.len(), t);
    Ok(Frames {
        layout,
        cols: c,
        conf_col,
        people,
    })
}

fn conf_col(layout: Layout, cols: usize) -> Option<usize> {
    match (layout, cols) {
        (Layout::MediaPipe33, 4) => Some(3),
        (_, 3) => Some(2),
        _ => None,
    }
}

/// The number in a frame file's name (its last run of digits): `clip_000000000012_keypoints.json` is 12.
fn frame_number(name: &str) -> Option<u64> {
    let digits: Vec<&str> = name
        .split(|c: char| !c.is_ascii_digit())
        .filter(|s| !s.is_empty())
        .collect();
    digits.last()?.parse().ok()
}

/// A folder of OpenPose per-frame files, ordered by their frame number.
fn read_openpose_dir(dir: &str, layout: Layout) -> Result<Frames, String> {
    let mut files: Vec<(u64, std::path::PathBuf)> = Vec::new();
    for e in std::fs::read_dir(dir).map_err(|e| bad(dir, e))? {
        let p = e.map_err(|e| bad(dir, e))?.path();
        let name = p
            .file_name()
            .and_then(|n| n.to_str())
            .unwrap_or("")
            .to_string();
        if !name.ends_with(".json") {
            continue;
        }
        let n = frame_number(&name)
            .ok_or_else(|| bad(dir, format!("{name}: no frame number in the file name")))?;
        files.push((n, p));
    }
    if files.is_empty() {
        return Err(bad(dir, "no .json frame files"));
    }
    files.sort();
    if let Some(w) = files.windows(2).find(|w| w[0].0 == w[1].0) {
        return Err(bad(
            dir,
            format!(
                "two files for frame {}: {} and {}",
                w[0].0,
                w[0].1.display(),
                w[1].1.display()
            ),
        ));
    }
    let k = layout.points();
    let mut people = Vec::with_capacity(files.len());
    for (_, p) in &files {
        let name = p.display().to_string();
        let text = std::fs::read_to_string(p).map_err(|e| bad(&name, e))?;
        let v = json::parse(&text).map_err(|e| bad(&name, e))?;
        let list = v
            .get("people")
            .and_then(Value::as_arr)
            .ok_or_else(|| bad(&name, "no \"people\" array (not an OpenPose frame file)"))?;
        let mut frame = Vec::new();
        for (i, person) in list.iter().enumerate() {
            let kp = person
                .get("pose_keypoints_2d")
                .and_then(Value::numbers)
                .ok_or_else(|| bad(&name, format!("person {i}: no pose_keypoints_2d numbers")))?;
            if kp.is_empty() {
                continue;
            }
            if kp.len() != 3 * k {
                return Err(bad(
                    &name,
                    format!(
                        "person {i} has {} keypoints, {} has {k}: wrong --*-format?",
                        kp.len() / 3,
                        layout.name()
                    ),
                ));
            }
            frame.push(kp);
        }
        people.push(frame);
    }
    Ok(Frames {
        layout,
        cols: 3,
        conf_col: 2,
        people,
    })
}

/// A COCO-style JSON list (`[{"image_id": .., "keypoints": [x, y, c, ...]}, ...]`, several
/// people per image, frames ordered by image id), or for MediaPipe a list of frames of 33
/// `[x, y, z, visibility]` landmarks (an empty frame: nobody detected).
fn read_json_file(path: &str, layout: Layout) -> Result<Frames, String> {
    let text = std::fs::read_to_string(path).map_err(|e| bad(path, e))?;
    let v = json::parse(&text).map_err(|e| bad(path, e))?;
    let list = v
        .as_arr()
        .ok_or_else(|| bad(path, "expected a JSON list"))?;
    let k = layout.points();
    if layout == Layout::MediaPipe33 {
        let mut people = Vec::new();
        for (t, f) in list.iter().enumerate() {
            let rows = f
                .as_arr()
                .ok_or_else(|| bad(path, format!("frame {t}: expected a list of landmarks")))?;
            if rows.is_empty() {
                people.push(Vec::new());
                continue;
            }
            if rows.len() != k {
                return Err(bad(
                    path,
                    format!("frame {t}: {} landmarks, mediapipe33 has {k}", rows.len()),
                ));
            }
            let mut kp = Vec::with_capacity(4 * k);
            for r in rows {
                let n = r.numbers().filter(|n| n.len() == 4).ok_or_else(|| {
                    bad(
                        path,
                        format!("frame {t}: each landmark must be [x, y, z, visibility]"),
                    )
                })?;
                kp.extend_from_slice(&n);
            }
            people.push(vec![kp]);
        }
        return Ok(Frames {
            layout,
            cols: 4,
            conf_col: 3,
            people,
        });
    }
    let mut by_image: std::collections::BTreeMap<i64, Vec<Vec<f32>>> = Default::default();
    for (i, d) in list.iter().enumerate() {
        let id = d
            .get("image_id")
            .and_then(Value::as_f64)
            .ok_or_else(|| bad(path, format!("entry {i}: no numeric image_id")))?
            as i64;
        let kp = d
            .get("keypoints")
            .and_then(Value::numbers)
            .ok_or_else(|| bad(path, format!("entry {i}: no keypoints numbers")))?;
        if kp.len() != 3 * k {
            return Err(bad(
                path,
                format!(
                    "entry {i}: {} keypoints, {} has {k}: wrong --*-format?",
                    kp.len() / 3,
                    layout.name()
                ),
            ));
        }
        by_image.entry(id).or_default().push(kp);
    }
    if by_image.is_empty() {
        return Err(bad(path, "no detections"));
    }
    // Image ids are frame numbers: frames between them without a detection are empty.
    let (first, last) = (
        *by_image.keys().next().unwrap(),
        *by_image.keys().last().unwrap(),
    );
    if last - first > 10_000_000 {
        return Err(bad(path, "image ids span more than 10 million frames"));
    }
    let people = (first..=last)
        .map(|id| by_image.remove(&id).unwrap_or_default())
        .collect();
    Ok(Frames {
        layout,
        cols: 3,
        conf_col: 2,
        people,
    })
}

/// Follows one person: at the first frame with people, `--person N` or the largest box of
/// confident joints; then, each frame, the person whose confident hip/neck centre is
/// nearest the track's last one, within half the tracked person's height. Frames without
/// a match are missing (filled later).
fn track(path: &str, f: &Frames, scale: [f32; 2], r: &Reading) -> Result<Track, String> {
    let frames = f.people.len();
    let mut x = vec![0f32; 30 * frames];
    let mut conf = vec![0f32; 15 * frames];
    let mut one_x = [0f32; 30];
    let mut one_c = [0f32; 15];
    let mut body = |kp: &[f32]| -> Option<([f32; 30], [f32; 15])> {
        map_keypoints(
            f.layout, kp, f.cols, f.conf_col, scale, 0, 1, &mut one_x, &mut one_c,
        )
        .ok()?;
        Some((one_x, one_c))
    };
    let mut last: Option<([f32; 2], f32)> = None; // centre and height of the tracked person
    let (mut with_people, mut crowded, mut lost) = (0usize, 0usize, 0usize);
    for (t, people) in f.people.iter().enumerate() {
        // A "person" with no confident joint is no detection.
        let cands: Vec<([f32; 30], [f32; 15])> = people
            .iter()
            .filter_map(|p| body(p))
            .filter(|c| c.1.iter().any(|&v| v >= r.min_confidence))
            .collect();
        if !cands.is_empty() {
            with_people += 1;
        }
        if cands.len() > 1 {
            crowded += 1;
        }
        let pick = match last {
            None if cands.is_empty() => None,
            None => {
                let i = match r.person {
                    Some(i) if i < cands.len() => i,
                    Some(i) => {
                        return Err(bad(
                            path,
                            format!(
                                "--person {i}: the first frame with people has {} of them",
                                cands.len()
                            ),
                        ))
                    }
                    None => (0..cands.len())
                        .max_by(|&a, &b| {
                            extent(&cands[a], r.min_confidence)
                                .total_cmp(&extent(&cands[b], r.min_confidence))
                        })
                        .unwrap_or(0),
                };
                Some(i)
            }
            Some((c0, h)) => {
                let near = (0..cands.len())
                    .filter_map(|i| centre(&cands[i], r.min_confidence).map(|c| (i, dist(c, c0))))
                    .filter(|&(_, d)| d <= 0.5 * h.max(1.0))
                    .min_by(|a, b| a.1.total_cmp(&b.1));
                if near.is_none() && !cands.is_empty() {
                    lost += 1;
                }
                near.map(|(i, _)| i)
            }
        };
        if let Some(i) = pick {
            let (px, pc) = &cands[i];
            for j in 0..JOINTS {
                for c in 0..2 {
                    x[(2 * j + c) * frames + t] = px[2 * j + c];
                }
                conf[j * frames + t] = pc[j];
            }
            if let Some(c) = centre(&cands[i], r.min_confidence) {
                let h = extent(&cands[i], r.min_confidence).sqrt();
                last = Some((
                    c,
                    if h > 0.0 {
                        h
                    } else {
                        last.map_or(100.0, |l| l.1)
                    },
                ));
            }
        }
    }
    if with_people == 0 {
        return Err(bad(path, "no person in any frame"));
    }
    let report =
        fill_missing(&mut x, &conf, frames, r.min_confidence, r.fill).map_err(|e| bad(path, e))?;
    let despiked = despiked(&mut x, frames, r.despike).map_err(|e| bad(path, e))?;
    let mut out = x.clone();
    if r.smooth > 0.0 {
        smooth(&x, 2, frames, r.smooth, &mut out).map_err(|e| bad(path, e))?;
    }
    let filled: Vec<String> = report
        .filled
        .iter()
        .enumerate()
        .filter(|(_, &n)| n > 0)
        .map(|(j, n)| format!("{} {n}", JOINT_NAMES[j]))
        .collect();
    let summary = format!(
        "{path}: {frames} frames ({}), {} without a person, {crowded} with several (followed one, lost it in {lost}); \
         filled below confidence {}: {}; despiked: {}; smoothing sigma {}",
        f.layout.name(),
        frames - with_people,
        r.min_confidence,
        if filled.is_empty() { "nothing".to_string() } else { filled.join(", ") },
        match (r.despike == 0.0, despiked.is_empty()) {
            (true, _) => "off",
            (false, true) => "nothing found",
            (false, false) => &despiked,
        },
        r.smooth
    );
    Ok(Track {
        x: out,
        frames,
        summary,
    })
}

/// Runs [`despike`] at `threshold` (0: off) on a filled `(15, 2, frames)` track in place;
/// returns what it did, in words (empty when it found nothing).
pub fn despiked(x: &mut [f32], frames: usize, threshold: f32) -> transmomo::Result<String> {
    if threshold == 0.0 {
        return Ok(String::new());
    }
    let mut mask = vec![0f32; 15 * frames];
    let r = despike(x, frames, threshold, &mut mask)?;
    let mut done = Vec::new();
    for (n, what) in r.swapped.iter().zip(["upper", "lower"]) {
        if *n > 0 {
            done.push(format!(
                "{what} body's left and right swapped back in {n} frames"
            ));
        }
    }
    let filled: usize = r.filled.iter().sum();
    if filled > 0 {
        done.push(format!("{filled} outlier joint-frames filled"));
    }
    Ok(done.join(", "))
}

/// Area of the bounding box of a person's confident joints (0 when fewer than two).
fn extent(p: &([f32; 30], [f32; 15]), min: f32) -> f32 {
    let pts: Vec<(f32, f32)> = (0..JOINTS)
        .filter(|&j| p.1[j] >= min)
        .map(|j| (p.0[2 * j], p.0[2 * j + 1]))
        .collect();
    if pts.len() < 2 {
        return 0.0;
    }
    let (mut x0, mut x1, mut y0, mut y1) = (f32::MAX, f32::MIN, f32::MAX, f32::MIN);
    for (x, y) in pts {
        x0 = x0.min(x);
        x1 = x1.max(x);
        y0 = y0.min(y);
        y1 = y1.max(y);
    }
    (x1 - x0) * (y1 - y0)
}

/// Mean of a person's confident neck and mid-hip (the torso), else of all confident joints.
fn centre(p: &([f32; 30], [f32; 15]), min: f32) -> Option<[f32; 2]> {
    let mean = |js: &mut dyn Iterator<Item = usize>| {
        let (mut s, mut n) = ([0f32; 2], 0);
        for j in js {
            s[0] += p.0[2 * j];
            s[1] += p.0[2 * j + 1];
            n += 1;
        }
        (n > 0).then(|| [s[0] / n as f32, s[1] / n as f32])
    };
    mean(&mut [1usize, 8].into_iter().filter(|&j| p.1[j] >= min))
        .or_else(|| mean(&mut (0..JOINTS).filter(|&j| p.1[j] >= min)))
}

fn dist(a: [f32; 2], b: [f32; 2]) -> f32 {
    ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2)).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frame_numbers_order_files_numerically() {
        assert_eq!(frame_number("video_000000000012_keypoints.json"), Some(12));
        assert_eq!(frame_number("9.json"), Some(9));
        assert_eq!(frame_number("keypoints.json"), None);
        let mut v = vec!["f_10.json", "f_9.json", "f_100.json"];
        v.sort_by_key(|n| frame_number(n));
        assert_eq!(v, ["f_9.json", "f_10.json", "f_100.json"]);
    }
}
