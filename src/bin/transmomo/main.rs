//! `transmomo`: run the TransMoMo core from the command line.
//!
//! ```text
//! transmomo retarget [--model M.safetensors] --source S.npy --target T.npy \
//!     --source-size WxH --target-size WxH --out OUT.npy [--preview OUT.svg] \
//!     [--turntable OUT.svg] [--units official|source|target] [--angles AX,AY,AZ] [--official-length] [--single]
//! transmomo eval [--model M.safetensors] [--set fixtures/eval]
//! transmomo info [--model M.safetensors]
//! ```
//! Without `--model` the bundled demo model (`models/demo_f16.safetensors`, compiled into
//! the binary) runs.
//! Bad input gets a one-line error on stderr and exit code 1 (2 for usage errors).
#![forbid(unsafe_code)]

mod bvh;
mod detect;
mod eval;
mod json;
mod npy;
mod preview;

use std::process::ExitCode;

use transmomo::pipeline::{Options, Reading, Units};
use transmomo::{Model, Part};

/// The demo model trained by `tools/train/train.py`: the default when `--model` is absent.
const DEMO_MODEL: &[u8] = include_bytes!("../../../models/demo_f16.safetensors");

const USAGE: &str = "usage:
  transmomo retarget [--model M.safetensors] --source S --target T
                     --source-size WxH --target-size WxH --out OUT.npy [--preview OUT.svg]
                     [--source-format F] [--target-format F] [--min-confidence C] [--smooth SIGMA]
                     [--despike T] [--turntable OUT.svg] [--units official|source|target] [--angles AX,AY,AZ] [--official-length]
                     [--reading R] [--single] [--out3d OUT3D.npy] [--bvh OUT.bvh] [--fps 30] [--metres STATURE]
  transmomo convert --source S --source-format F [--source-size WxH] --out OUT.npy|DIR
  transmomo bvh --source JOINTS3D.npy --out OUT.bvh [--fps 30]
  transmomo grid --source S --target T --source-size WxH --target-size WxH --preview GRID.svg [--steps 5] [--reading R] [--single]
  transmomo eval [--model M.safetensors] [--set DIR]
  transmomo info [--model M.safetensors]
  transmomo bench [--model M.safetensors] [--frames 24,64,128] [--batch 1] [--iters 200] [--threads N] [--group G]

Without --model the bundled demo model runs (models/demo_f16.safetensors, built in).

Inputs are (15, 2, T) float32/float64 .npy files in pixels (OpenPose BODY_25's first 15
joints); the output is float32 (15, 2, T_source), or OpenPose BODY_25 per-frame JSON files
when --out is not a .npy path (a folder). convert writes a detector track cleaned as
retarget reads it.
  --units official   the source's 512-px-high units, as the official infer_pair.py (default)
  --units source     source-frame pixels
  --units target     target-frame pixels, hip track starting at the target's first hip
  --angles AX,AY,AZ  radians, relative to the body basis: AZ turns about the vertical,
                     AY is ignored (as in the official code)
  --official-length  cut both inputs to 8*(min(Ts, Tt, 120)//8) frames, as infer_pair.py
  --reading R        how the network reads the source: plain (one run, as infer_pair.py),
                     recommended (the default: four runs, the source as given, mirrored,
                     played backwards and both, each with the first and last poses held
                     for 8 frames around the clip and read at full, half and a third of
                     the speed, as many of the three averaged at each frame as reconstruct
                     the source best there: about 30x the work), or parts joined by +:
                     flips, held-edges, two-speeds, chosen-speeds
  --single           the official computation: --reading plain --despike 0
  --preview OUT.svg  also write an animated SVG: source, target and result side by side
  --turntable OUT.svg  and one of the result whose view turns once about the body's vertical
  --out3d OUT.npy    the decoder's 3D joints (15, 3, T) float32: right-handed, y up (x the
                     image's x, y the image's y negated, z towards the camera), in --units
  --bvh OUT.bvh      the same as a BVH animation (15 joints, mid-hip root) at --fps (30)
  --metres STATURE   3D outputs in metres for a person STATURE metres tall, floor at y = 0
                     (--out may be left out when a 3D output is asked for)
Detector output (how each format maps onto the 15 joints: docs/detectors.md):
  --source-format F / --target-format F   npy (default: the (15, 2, T) array), body15
                     ((T, 15, 3) npy with confidences), openpose (BODY_25), openpose-body25b,
                     openpose-coco18 (a folder of per-frame JSON files, ordered by frame
                     number), coco17, halpe26 ((T, K, 3) npy or a COCO-style JSON list),
                     mediapipe33 ((T, 33, 3|4) npy or JSON, normalised: needs the size)
  --min-confidence C joints below C are missing and filled in time (default 0.3)
  --fill linear|nearest  between the nearest confident frames (default linear)
  --smooth SIGMA     temporal Gaussian in frames after filling (default 0: off; paper 2)
  --despike T        every input, .npy too: left/right swaps of the upper or lower body are
                     undone, and joints more than T person sizes from their 9-frame running
                     median (detector outliers) are filled in time (default 0.12; 0: off)
  --person N         follow person N of the first frame with people (default: largest)
  --range A:B        read frames A..B (end exclusive) of a detector file
  --quiet            no summary of the reading on stderr
eval scores the model and the rule-based baselines (limb normalisation, a robust variant,
the Everybody-Dance-Now global transform, identity) on a ground-truth set (default
fixtures/eval): MSE and MAE after per-frame hip alignment, clean and noisy inputs.
bench times the learning-space retarget (three encoders and the decoder, the peers' work)
and the engine case with a reused target body code, one thread, printing JSON lines.";

/// An error with its exit code: 2 for usage, 1 for everything else.
struct Fail(u8, String);

fn usage(msg: impl Into<String>) -> Fail {
    Fail(2, msg.into())
}

fn fail(msg: impl Into<String>) -> Fail {
    Fail(1, msg.into())
}

#[derive(Default)]
struct Args {
    model: Option<String>,
    source: Option<String>,
    target: Option<String>,
    source_size: Option<(f64, f64)>,
    target_size: Option<(f64, f64)>,
    out: Option<String>,
    preview: Option<String>,
    turntable: Option<String>,
    set: Option<String>,
    units: Units,
    angles: Option<[f64; 3]>,
    official_length: bool,
    single: bool,
    reading: Option<Reading>,
    frames: Vec<usize>,
    batch: usize,
    iters: usize,
    threads: usize,
    source_format: Option<String>,
    target_format: Option<String>,
    min_confidence: Option<f32>,
    fill_nearest: bool,
    smooth: f64,
    despike: Option<f32>,
    person: Option<usize>,
    range: Option<(usize, usize)>,
    steps: usize,
    quiet: bool,
    out3d: Option<String>,
    bvh: Option<String>,
    metres: Option<f64>,
    fps: Option<f64>,
    group: Option<usize>,
}

fn parse_size(flag: &str, v: &str) -> Result<(f64, f64), Fail> {
    let bad = || {
        usage(format!(
            "{flag} expects WxH with positive numbers, got {v:?}"
        ))
    };
    let (w, h) = v.split_once(['x', 'X']).ok_or_else(bad)?;
    let w: f64 = w.trim().parse().map_err(|_| bad())?;
    let h: f64 = h.trim().parse().map_err(|_| bad())?;
    if !(w.is_finite() && h.is_finite() && w > 0.0 && h > 0.0) {
        return Err(bad());
    }
    Ok((w, h))
}

/// The reading `retarget`, `grid` and `convert` use unless told otherwise.
const CLI_READING: Reading = Reading::recommended();

impl Args {
    /// The reading asked for: `--reading`, plain under `--single`, else [`CLI_READING`].
    fn reading(&self) -> Reading {
        match (self.reading, self.single) {
            (Some(r), _) => r,
            (None, true) => Reading::plain(),
            (None, false) => CLI_READING,
        }
    }
}

fn parse_args(it: impl Iterator<Item = String>) -> Result<Args, Fail> {
    let a = parse_flags(it)?;
    if a.single && a.reading.is_some_and(|r| !r.is_plain()) {
        return Err(usage("--single is --reading plain: give one of them"));
    }
    Ok(a)
}

fn parse_flags(mut it: impl Iterator<Item = String>) -> Result<Args, Fail> {
    let mut a = Args::default();
    while let Some(flag) = it.next() {
        if flag == "--official-length" {
            a.official_length = true;
            continue;
        }
        if flag == "--single" {
            a.single = true;
            continue;
        }
        if flag == "--quiet" {
            a.quiet = true;
            continue;
        }
        if flag == "-h" || flag == "--help" {
            return Err(Fail(0, USAGE.into()));
        }
        let value = it
            .next()
            .ok_or_else(|| usage(format!("{flag} needs a value")))?;
        match flag.as_str() {
            "--model" => a.model = Some(value),
            "--source" => a.source = Some(value),
            "--target" => a.target = Some(value),
            "--out" => a.out = Some(value),
            "--out3d" => a.out3d = Some(value),
            "--bvh" => a.bvh = Some(value),
            "--metres" | "--meters" => {
                a.metres = Some(positive(&flag, &value, "a stature in metres")?);
            }
            "--fps" => a.fps = Some(positive(&flag, &value, "frames per second")?),
            "--group" => {
                a.group = Some(
                    value
                        .parse::<usize>()
                        .ok()
                        .filter(|&g| g > 0)
                        .ok_or_else(|| usage("--group expects a positive integer"))?,
                )
            }
            "--reading" => {
                a.reading = Some(value.parse().map_err(|e: transmomo::Error| {
                    usage(format!("--reading {value:?}: {e}"))
                })?)
            }
            "--preview" => a.preview = Some(value),
            "--turntable" => a.turntable = Some(value),
            "--set" => a.set = Some(value),
            "--source-format" => a.source_format = Some(format_flag(&flag, value)?),
            "--target-format" => a.target_format = Some(format_flag(&flag, value)?),
            "--min-confidence" => {
                a.min_confidence = Some(
                    value
                        .parse::<f32>()
                        .ok()
                        .filter(|c| c.is_finite() && (0.0..=1.0).contains(c))
                        .ok_or_else(|| {
                            usage(format!(
                                "--min-confidence expects a number in [0, 1], got {value:?}"
                            ))
                        })?,
                )
            }
            "--fill" => {
                a.fill_nearest = match value.as_str() {
                    "linear" => false,
                    "nearest" => true,
                    _ => {
                        return Err(usage(format!(
                            "--fill must be linear or nearest, got {value:?}"
                        )))
                    }
                }
            }
            "--smooth" => {
                a.smooth = value
                    .parse::<f64>()
                    .ok()
                    .filter(|s| s.is_finite() && (0.0..=transmomo::input::MAX_SIGMA).contains(s))
                    .ok_or_else(|| {
                        usage(format!(
                            "--smooth expects a sigma in frames from 0 to 16, got {value:?}"
                        ))
                    })?
            }
            "--despike" => {
                a.despike = Some(
                    value
                        .parse::<f32>()
                        .ok()
                        .filter(|s| s.is_finite() && (0.0..=1.0).contains(s))
                        .ok_or_else(|| {
                            usage(format!(
                                "--despike expects a threshold in person sizes from 0 (off) to 1, got {value:?}"
                            ))
                        })?,
                )
            }
            "--steps" => {
                a.steps = value
                    .parse()
                    .map_err(|_| usage("--steps expects an integer >= 2"))?
            }
            "--range" => {
                let r = value
                    .split_once(':')
                    .and_then(|(a, b)| Some((a.trim().parse().ok()?, b.trim().parse().ok()?)))
                    .filter(|(a, b): &(usize, usize)| a < b)
                    .ok_or_else(|| {
                        usage(format!(
                            "--range expects START:END frames, START < END, got {value:?}"
                        ))
                    })?;
                a.range = Some(r);
            }
            "--person" => {
                a.person = Some(
                    value
                        .parse()
                        .map_err(|_| usage("--person expects an index (0 = first)"))?,
                )
            }
            "--source-size" => a.source_size = Some(parse_size(&flag, &value)?),
            "--target-size" => a.target_size = Some(parse_size(&flag, &value)?),
            "--frames" => {
                a.frames = value
                    .split(',')
                    .map(|s| s.trim().parse::<usize>())
                    .collect::<Result<_, _>>()
                    .map_err(|_| {
                        usage(format!(
                            "--frames expects a comma-separated list, got {value:?}"
                        ))
                    })?
            }
            "--batch" => {
                a.batch = value
                    .parse()
                    .map_err(|_| usage("--batch expects a positive integer"))?
            }
            "--threads" => {
                a.threads = value
                    .parse()
                    .map_err(|_| usage("--threads expects a positive integer"))?
            }
            "--iters" => {
                a.iters = value
                    .parse()
                    .map_err(|_| usage("--iters expects a positive integer"))?
            }
            "--units" => {
                a.units = match value.as_str() {
                    "official" => Units::Official,
                    "source" => Units::Source,
                    "target" => Units::Target,
                    _ => {
                        return Err(usage(format!(
                            "--units must be official, source or target, got {value:?}"
                        )))
                    }
                }
            }
            "--angles" => {
                let v: Vec<f64> = value
                    .split(',')
                    .map(|s| s.trim().parse::<f64>())
                    .collect::<Result<_, _>>()
                    .map_err(|_| {
                        usage(format!(
                            "--angles expects AX,AY,AZ in radians, got {value:?}"
                        ))
                    })?;
                if v.len() != 3 || v.iter().any(|x| !x.is_finite()) {
                    return Err(usage(format!(
                        "--angles expects three finite numbers, got {value:?}"
                    )));
                }
                a.angles = Some([v[0], v[1], v[2]]);
            }
            _ => return Err(usage(format!("unknown option {flag}"))),
        }
    }
    Ok(a)
}

fn positive(flag: &str, v: &str, what: &str) -> Result<f64, Fail> {
    v.parse::<f64>()
        .ok()
        .filter(|x| x.is_finite() && *x > 0.0)
        .ok_or_else(|| {
            usage(format!(
                "{flag} expects {what} (a positive number), got {v:?}"
            ))
        })
}

fn format_flag(flag: &str, v: String) -> Result<String, Fail> {
    if v == "npy" || transmomo::input::Layout::from_name(&v).is_some() {
        Ok(v)
    } else {
        Err(usage(format!(
            "{flag} must be one of {}, got {v:?}",
            detect::FORMATS
        )))
    }
}

/// Default `--min-confidence`: OpenPose's and MMPose's usual display threshold.
const MIN_CONFIDENCE: f32 = 0.3;

/// A source or target: the `(15, 2, T)` npy, or a detector's output cleaned into one.
fn load_input(
    a: &Args,
    path: &str,
    format: &Option<String>,
    size: Option<(f64, f64)>,
) -> Result<(Vec<f32>, usize), Fail> {
    // --single is the official computation: no despiking unless asked for.
    let despike = a.despike.unwrap_or(if a.single {
        0.0
    } else {
        transmomo::input::DESPIKE_THRESHOLD
    });
    match format.as_deref() {
        None | Some("npy") => {
            let (mut x, t) = load_sequence(path)?;
            let done =
                detect::despiked(&mut x, t, despike).map_err(|e| fail(format!("{path}: {e}")))?;
            if !done.is_empty() && !a.quiet {
                eprintln!("{path}: {done} (--despike {despike})");
            }
            Ok((x, t))
        }
        Some(f) => {
            let r = detect::Reading {
                format: f.to_string(),
                min_confidence: a.min_confidence.unwrap_or(MIN_CONFIDENCE),
                fill: if a.fill_nearest {
                    transmomo::input::Fill::Nearest
                } else {
                    transmomo::input::Fill::Linear
                },
                despike,
                smooth: a.smooth,
                person: a.person,
                size,
                range: a.range,
            };
            let t = detect::read(path, &r).map_err(fail)?;
            if !a.quiet {
                eprintln!("{}", t.summary);
            }
            Ok((t.x, t.frames))
        }
    }
}

fn read(path: &str) -> Result<Vec<u8>, Fail> {
    std::fs::read(path).map_err(|e| fail(format!("{path}: {e}")))
}

/// The bytes of the model at `path`, or of the bundled demo model.
fn model_bytes(path: &Option<String>) -> Result<std::borrow::Cow<'static, [u8]>, Fail> {
    Ok(match path {
        Some(path) => read(path)?.into(),
        None => DEMO_MODEL.into(),
    })
}

/// The model at `path`, or the bundled demo model.
fn load_model(path: &Option<String>) -> Result<Model<Vec<f32>>, Fail> {
    Model::from_safetensors(&model_bytes(path)?)
        .map_err(|e| fail(format!("{}: {e}", model_name(path))))
}

fn model_name(path: &Option<String>) -> &str {
    path.as_deref()
        .unwrap_or("bundled demo model (models/demo_f16.safetensors)")
}

/// A `(15, 2, T)` sequence of finite values.
fn load_sequence(path: &str) -> Result<(Vec<f32>, usize), Fail> {
    let a = npy::parse(&read(path)?).map_err(|e| fail(format!("{path}: {e}")))?;
    match a.shape[..] {
        [15, 2, t] if t > 0 => {}
        _ => {
            return Err(fail(format!(
                "{path}: expected shape (15, 2, T) with T >= 1, got {:?}",
                a.shape
            )))
        }
    }
    if let Some(i) = a.data.iter().position(|v| !v.is_finite()) {
        return Err(fail(format!("{path}: value {i} is NaN or infinite")));
    }
    let t = a.shape[2];
    Ok((a.data, t))
}

fn required<T: Clone>(v: &Option<T>, flag: &str) -> Result<T, Fail> {
    v.clone().ok_or_else(|| usage(format!("missing {flag}")))
}

fn retarget(a: Args) -> Result<(), Fail> {
    let model = load_model(&a.model)?;
    let (src_path, tgt_path) = (
        required(&a.source, "--source")?,
        required(&a.target, "--target")?,
    );
    let three_d = a.out3d.is_some() || a.bvh.is_some();
    let out_path = if three_d {
        a.out.clone()
    } else {
        Some(required(&a.out, "--out")?)
    };
    if three_d && a.angles.is_some() {
        return Err(usage(
            "--out3d/--bvh write the 3D joints, which have no view: drop --angles",
        ));
    }
    if (a.metres.is_some() || a.fps.is_some()) && !three_d {
        return Err(usage("--metres and --fps apply to --out3d/--bvh"));
    }
    let (_, sh) = required(&a.source_size, "--source-size")?;
    let (_, th) = required(&a.target_size, "--target-size")?;
    let (src, ts) = load_input(&a, &src_path, &a.source_format, a.source_size)?;
    let (tgt, tt) = load_input(&a, &tgt_path, &a.target_format, a.target_size)?;
    let opts = Options {
        source_height: sh,
        target_height: th,
        units: a.units,
        angles: a.angles,
        official_length: a.official_length,
        reading: a.reading(),
    };
    let plan = model
        .pipeline()
        .plan(ts, tt, &opts)
        .map_err(|e| fail(e.to_string()))?;
    let mut ws = vec![
        0f32;
        model
            .pipeline()
            .pipeline_workspace_len(ts, tt, &opts)
            .map_err(|e| fail(e.to_string()))?
    ];
    let mut out = vec![0f32; 30 * plan.source];
    let n = model
        .pipeline()
        .retarget_pixels(&src, ts, &tgt, tt, &opts, &mut out, &mut ws)
        .map_err(|e| fail(e.to_string()))?;
    if let Some(p) = &out_path {
        write_output(p, &out[..30 * n], n)?;
    }
    if three_d {
        write_3d(&a, &model, &src, ts, &tgt, tt, &opts)?;
    }
    // Output pixels are of a frame this high (for the previews' common scale).
    let out_h = match a.units {
        Units::Official => 512.0,
        Units::Source => sh,
        Units::Target => th,
    };
    if let Some(path) = &a.preview {
        let panels = [
            preview::Panel::new("source", &src, ts, sh),
            preview::Panel::new("target", &tgt, tt, th),
            preview::Panel::new("result", &out[..30 * n], n, out_h),
        ];
        std::fs::write(path, preview::svg(&panels, 30.0))
            .map_err(|e| fail(format!("{path}: {e}")))?;
        eprintln!("wrote {path}: animated SVG preview");
    }
    if let Some(path) = &a.turntable {
        // Frame t seen from azimuth 2*pi*t/n about the body's vertical (novel view).
        let mut turning = vec![0f32; 30 * n];
        let mut view = vec![0f32; 30 * plan.source];
        for t in 0..n {
            let az = std::f64::consts::TAU * t as f64 / n as f64;
            let o = Options {
                angles: Some([0.0, 0.0, az]),
                ..opts
            };
            let len = model
                .pipeline()
                .pipeline_workspace_len(ts, tt, &o)
                .map_err(|e| fail(e.to_string()))?;
            ws.resize(ws.len().max(len), 0.0);
            model
                .pipeline()
                .retarget_pixels(&src, ts, &tgt, tt, &o, &mut view, &mut ws)
                .map_err(|e| fail(e.to_string()))?;
            for r in 0..30 {
                turning[r * n + t] = view[r * n + t];
            }
        }
        let panels = [
            preview::Panel::new("result", &out[..30 * n], n, out_h),
            preview::Panel::new("result, view turning once", &turning, n, out_h),
        ];
        std::fs::write(path, preview::svg(&panels, 30.0))
            .map_err(|e| fail(format!("{path}: {e}")))?;
        eprintln!("wrote {path}: animated SVG turntable");
    }
    Ok(())
}

/// `transmomo bvh --source J.npy --out OUT.bvh [--fps F]`: any `(15, 3, T)` y-up joint track
/// (`--out3d`, `tm_retarget_joints3d`) as BVH.
fn bvh_command(a: Args) -> Result<(), Fail> {
    let path = required(&a.source, "--source")?;
    let out = required(&a.out, "--out")?;
    let j = npy::parse(&read(&path)?).map_err(|e| fail(format!("{path}: {e}")))?;
    let n = match j.shape[..] {
        [15, 3, t] if t > 0 => t,
        _ => {
            return Err(fail(format!(
                "{path}: expected shape (15, 3, T) with T >= 1, got {:?}",
                j.shape
            )))
        }
    };
    if j.data.iter().any(|v| !v.is_finite()) {
        return Err(fail(format!("{path}: NaN or infinite values")));
    }
    let fps = a.fps.unwrap_or(30.0);
    let w = bvh::write(&j.data, n, fps);
    std::fs::write(&out, &w.text).map_err(|e| fail(format!("{out}: {e}")))?;
    eprintln!(
        "wrote {out}: BVH, 15 joints, {n} frames at {fps} fps; {}",
        w.summary()
    );
    Ok(())
}

/// `--out3d` / `--bvh`: the decoder's 3D joints (right-handed, y up, in `--units`, or in
/// metres from the floor with `--metres STATURE`) as `(15, 3, T)` npy and as BVH.
#[allow(clippy::too_many_arguments)]
fn write_3d(
    a: &Args,
    model: &Model<Vec<f32>>,
    src: &[f32],
    ts: usize,
    tgt: &[f32],
    tt: usize,
    opts: &Options,
) -> Result<(), Fail> {
    let e = |e: transmomo::Error| fail(e.to_string());
    let n = model.pipeline().plan(ts, tt, opts).map_err(e)?.source;
    let mut ws = vec![
        0f32;
        model
            .pipeline()
            .joints3d_workspace_len(ts, tt, opts)
            .map_err(e)?
    ];
    let mut x = vec![0f32; 45 * n];
    model
        .pipeline()
        .retarget_joints3d(src, ts, tgt, tt, opts, &mut x, &mut ws)
        .map_err(e)?;
    let mut unit = match a.units {
        Units::Official => "official units (512-px-high source frame)",
        Units::Source => "source pixels",
        Units::Target => "target pixels",
    };
    if let Some(stature) = a.metres {
        let mut m = vec![0f32; x.len()];
        transmomo::geometry::joints3d_to_metres(&x, n, stature, &mut m).map_err(e)?;
        x = m;
        unit = "metres, floor at y = 0";
    }
    if let Some(path) = &a.out3d {
        std::fs::write(path, npy::write(&[15, 3, n], &x))
            .map_err(|e| fail(format!("{path}: {e}")))?;
        eprintln!("wrote {path}: (15, 3, {n}) float32, right-handed, y up, {unit}");
    }
    if let Some(path) = &a.bvh {
        let fps = a.fps.unwrap_or(30.0);
        let w = bvh::write(&x, n, fps);
        std::fs::write(path, &w.text).map_err(|e| fail(format!("{path}: {e}")))?;
        eprintln!(
            "wrote {path}: BVH, 15 joints, {n} frames at {fps} fps, {unit}; {}",
            w.summary()
        );
    }
    Ok(())
}

/// Writes a `(15, 2, n)` track: an `.npy` file, or else a folder of OpenPose BODY_25
/// per-frame JSON files (`{frame:012}_keypoints.json`, confidence 1 for the 15 joints, 0
/// for BODY_25's feet and face points), which OpenPose viewers and tools read.
fn write_output(path: &str, x: &[f32], n: usize) -> Result<(), Fail> {
    if path.ends_with(".npy") {
        std::fs::write(path, npy::write(&[15, 2, n], x))
            .map_err(|e| fail(format!("{path}: {e}")))?;
        eprintln!("wrote {path}: (15, 2, {n}) float32");
        return Ok(());
    }
    std::fs::create_dir_all(path).map_err(|e| fail(format!("{path}: {e}")))?;
    for t in 0..n {
        let mut kp = Vec::with_capacity(75);
        for j in 0..25 {
            if j < 15 {
                kp.push(format!("{},{},1", x[2 * j * n + t], x[(2 * j + 1) * n + t]));
            } else {
                kp.push("0,0,0".to_string());
            }
        }
        let text = format!(
            "{{\"version\":1.3,\"people\":[{{\"person_id\":[-1],\"pose_keypoints_2d\":[{}]}}]}}\n",
            kp.join(",")
        );
        let f = format!("{path}/{t:012}_keypoints.json");
        std::fs::write(&f, text).map_err(|e| fail(format!("{f}: {e}")))?;
    }
    eprintln!("wrote {path}/: {n} OpenPose BODY_25 frame files");
    Ok(())
}

/// `transmomo grid`: the paper's latent-space figure. The source's motion with body codes
/// interpolated from the source's to the target's (view held), then with view codes
/// interpolated likewise (body held): `2 x steps` panels.
fn grid(a: Args) -> Result<(), Fail> {
    let m = load_model(&a.model)?;
    let e = |e: transmomo::Error| fail(e.to_string());
    let (sp, tp) = (
        required(&a.source, "--source")?,
        required(&a.target, "--target")?,
    );
    let (_, sh) = required(&a.source_size, "--source-size")?;
    let (_, th) = required(&a.target_size, "--target-size")?;
    let out_path = required(&a.preview, "--preview")?;
    let (src, ts) = load_input(&a, &sp, &a.source_format, a.source_size)?;
    let (tgt, tt) = load_input(&a, &tp, &a.target_format, a.target_size)?;
    let steps = if a.steps == 0 { 5 } else { a.steps };
    if steps < 2 {
        return Err(usage("--steps must be at least 2"));
    }
    let (cb, cv) = (
        m.arch().code_channels(Part::Body),
        m.arch().code_channels(Part::View),
    );
    let opts = Options {
        source_height: sh,
        target_height: th,
        units: Units::Source,
        reading: a.reading(),
        ..Options::default()
    };
    let mut ws = vec![
        0f32;
        m.pipeline()
            .target_workspace_len(ts.max(tt))
            .map_err(e)?
            .max(
                m.pipeline()
                    .source_view_workspace_len(ts.max(tt))
                    .map_err(e)?
            )
            .max(m.pipeline().source_workspace_len(ts, &opts).map_err(e)?)
    ];
    let (mut body_s, mut body_t) = (vec![0f32; cb], vec![0f32; cb]);
    let info = m
        .pipeline()
        .encode_target(&src, ts, sh, &mut body_s, &mut ws)
        .map_err(e)?;
    m.pipeline()
        .encode_target(&tgt, tt, th, &mut body_t, &mut ws)
        .map_err(e)?;
    let (mut view_s, mut view_t) = (vec![0f32; cv], vec![0f32; cv]);
    m.pipeline()
        .source_view_code(&src, ts, sh, &mut view_s, &mut ws)
        .map_err(e)?;
    m.pipeline()
        .source_view_code(&tgt, tt, th, &mut view_t, &mut ws)
        .map_err(e)?;
    let mut titles = Vec::new();
    let mut seqs = Vec::new();
    for kind in ["body", "view"] {
        for i in 0..steps {
            let alpha = i as f32 / (steps - 1) as f32;
            let (mut body, mut view) = (body_s.clone(), view_s.clone());
            let (code, (a0, a1)) = if kind == "body" {
                (&mut body, (&body_s, &body_t))
            } else {
                (&mut view, (&view_s, &view_t))
            };
            transmomo::pipeline::interpolate_codes(a0, a1, alpha, code).map_err(e)?;
            let mut out = vec![0f32; 30 * ts];
            m.pipeline()
                .retarget_pixels_codes(&src, ts, &body, &view, &info, &opts, &mut out, &mut ws)
                .map_err(e)?;
            titles.push(format!("{kind} {alpha:.2}"));
            seqs.push(out);
        }
    }
    let panels: Vec<preview::Panel<'_>> = titles
        .iter()
        .zip(&seqs)
        .map(|(t, s)| preview::Panel::new(t, s, ts, sh))
        .collect();
    std::fs::write(&out_path, preview::svg(&panels, 30.0))
        .map_err(|err| fail(format!("{out_path}: {err}")))?;
    eprintln!(
        "wrote {out_path}: {} panels (body, then view, from the source's codes to the target's)",
        panels.len()
    );
    Ok(())
}

/// `transmomo convert`: a detector track cleaned into the `(15, 2, T)` array (or OpenPose
/// frame files), with no model: what `retarget` would feed the network.
fn convert(a: Args) -> Result<(), Fail> {
    let src = required(&a.source, "--source")?;
    let out = required(&a.out, "--out")?;
    let (x, t) = load_input(&a, &src, &a.source_format, a.source_size)?;
    write_output(&out, &x, t)
}

fn info(a: Args) -> Result<(), Fail> {
    let m = load_model(&a.model)?;
    let path = model_name(&a.model);
    let bytes = model_bytes(&a.model)?;
    let arch = m.arch();
    println!("{path}");
    for (part, net) in [
        (Part::Motion, &arch.motion),
        (Part::Body, &arch.body),
        (Part::View, &arch.view),
        (Part::Decoder, &arch.decoder),
    ] {
        let chans: Vec<String> = std::iter::once(net.in_channels())
            .chain(net.layers().iter().map(|l| l.cout))
            .map(|c| c.to_string())
            .collect();
        let l = &net.layers()[0];
        println!(
            "  {:<15} channels {:<18} kernel {} stride {} pad {} pool {:?} global {:?}{}",
            part.prefix(),
            chans.join("->"),
            l.k,
            l.stride,
            l.pad,
            net.pool,
            net.global,
            if net.upsample {
                " (nearest x2 before each conv)"
            } else {
                ""
            }
        );
    }
    println!(
        "  fewest frames: motion/decoder {} (longer clips are mirror-padded to a valid length), body {}, view {}",
        m.arch().motion_frames_at_least(1).map_err(|e| fail(e.to_string()))?,
        arch.body.min_frames(),
        arch.view.min_frames()
    );
    println!(
        "  model storage: {} f32 ({:.1} MiB)",
        arch.storage_len,
        arch.storage_len as f64 * 4.0 / 1048576.0
    );
    println!(
        "  kernels: {}, weights as {:?}",
        m.isa(),
        m.kernel_weights()
    );
    // What the file says about itself (the demo model records its training and scores).
    if let Ok(st) = transmomo::loader::SafeTensors::parse(&bytes) {
        for key in [
            "source",
            "dtype",
            "trained_on",
            "held_out_clips",
            "steps",
            "batch",
            "lr",
            "minutes",
            "threads",
            "eval",
        ] {
            if let Some(v) = st.metadata(key) {
                println!("  {key}: {v}");
            }
        }
    }
    Ok(())
}

/// Median and minimum wall time in milliseconds of `iters` calls of `f` (after a warm-up).
fn time_ms(iters: usize, mut f: impl FnMut()) -> (f64, f64) {
    for _ in 0..iters.div_ceil(10).max(3) {
        f();
    }
    let mut t: Vec<f64> = (0..iters)
        .map(|_| {
            let s = std::time::Instant::now();
            f();
            s.elapsed().as_secs_f64() * 1e3
        })
        .collect();
    t.sort_by(f64::total_cmp);
    (t[t.len() / 2], t[0])
}

/// The benchmark's `(15, 2, T)` pixel skeleton: distinct, moving, finite joints (the same
/// formula as `ffi-tests/bench.c`, so both time the same input).
fn bench_pixels(t: usize) -> Vec<f32> {
    let mut x = vec![0f32; 30 * t];
    for j in 0..15 {
        for f in 0..t {
            let (jf, ff) = (j as f32, f as f32);
            x[(2 * j) * t + f] =
                256.0 + 20.0 * (j % 5) as f32 - 40.0 + 10.0 * (0.1 * ff + jf).sin();
            x[(2 * j + 1) * t + f] = 100.0 + 22.0 * jf + 5.0 * (0.13 * ff + jf).cos();
        }
    }
    x
}

/// Prints a line to stdout, ignoring a closed pipe (`transmomo bench | head`).
macro_rules! out {
    ($($t:tt)*) => {{
        use std::io::Write;
        let _ = writeln!(std::io::stdout(), $($t)*);
    }};
}

fn bench(a: Args) -> Result<(), Fail> {
    let m = load_model(&a.model)?;
    let frames = if a.frames.is_empty() {
        vec![24, 64, 128, 512, 2048]
    } else {
        a.frames.clone()
    };
    let (batch, iters) = (a.batch.max(1), a.iters.max(1));
    let e = |e: transmomo::Error| fail(e.to_string());
    for t in frames {
        let x: Vec<f32> = (0..batch * 30 * t)
            .map(|i| ((i * 7919) % 1000) as f32 / 500.0 - 1.0)
            .collect();
        let mut out = vec![0f32; batch * 30 * t];
        let mut ws = vec![0f32; m.retarget_workspace_len(t, t).map_err(e)?];
        m.retarget(&x, &x, batch, t, t, &mut out, &mut ws)
            .map_err(e)?;
        let (med, min) = time_ms(iters, || {
            let _ = m.retarget(&x, &x, batch, t, t, &mut out, &mut ws);
        });
        out!(
            r#"{{"impl":"transmomo","case":"retarget","frames":{t},"batch":{batch},"isa":"{}","median_ms":{med:.4},"min_ms":{min:.4}}}"#,
            m.isa()
        );
        if batch > 1 {
            let group = a.group.unwrap_or(16).min(batch);
            let mut gws = vec![
                0f32;
                m.batch()
                    .retarget_grouped_workspace_len(t, t, group)
                    .map_err(e)?
            ];
            let (med, min) = time_ms(iters, || {
                let _ = m
                    .batch()
                    .retarget_grouped(&x, &x, batch, t, t, &mut out, &mut gws, group);
            });
            out!(
                r#"{{"impl":"transmomo","case":"retarget_grouped","frames":{t},"batch":{batch},"group":{group},"median_ms":{med:.4},"min_ms":{min:.4}}}"#
            );
        }
        if a.threads > 1 && batch > 1 {
            let group = a.group.unwrap_or(16).min(batch.div_ceil(a.threads));
            let mut bws = vec![
                0f32;
                m.batch()
                    .retarget_batch_threads_workspace_len(t, t, a.threads, group)
                    .map_err(e)?
            ];
            let (med, min) = time_ms(iters, || {
                let _ = m.batch().retarget_batch_threads(
                    &x, &x, batch, t, t, &mut out, &mut bws, a.threads, group,
                );
            });
            out!(
                r#"{{"impl":"transmomo","case":"retarget_batch_threads{}","frames":{t},"batch":{batch},"group":{group},"median_ms":{med:.4},"min_ms":{min:.4}}}"#,
                a.threads
            );
        }
        if a.threads > 1 {
            let mut pws = vec![
                0f32;
                m.batch()
                    .retarget_threads_workspace_len(t, t, a.threads)
                    .map_err(e)?
            ];
            let (med, min) = time_ms(iters, || {
                let _ = m
                    .batch()
                    .retarget_threads(&x, &x, batch, t, t, &mut out, &mut pws, a.threads);
            });
            out!(
                r#"{{"impl":"transmomo","case":"retarget_threads{}","frames":{t},"batch":{batch},"median_ms":{med:.4},"min_ms":{min:.4}}}"#,
                a.threads
            );
        }
        // Pixels to pixels (what `tm_retarget_pixels` does; ffi-tests/bench.c times the same
        // input through the C library).
        // Also under `retarget`'s options (the ensemble at speeds chosen among three with held
        // edges; its despiking of the inputs is not timed): "retarget_pixels_default".
        if batch == 1 {
            let px = bench_pixels(t);
            let plain = transmomo::pipeline::Options::default();
            let default = transmomo::pipeline::Options {
                reading: CLI_READING,
                ..plain
            };
            for (case, opts) in [
                ("retarget_pixels", plain),
                ("retarget_pixels_default", default),
            ] {
                let mut pws = vec![
                    0f32;
                    m.pipeline()
                        .pipeline_workspace_len(t, t, &opts)
                        .map_err(e)?
                ];
                let mut pout = vec![0f32; 30 * t];
                m.pipeline()
                    .retarget_pixels(&px, t, &px, t, &opts, &mut pout, &mut pws)
                    .map_err(e)?;
                let (med, min) = time_ms(iters, || {
                    let _ = m
                        .pipeline()
                        .retarget_pixels(&px, t, &px, t, &opts, &mut pout, &mut pws);
                });
                out!(
                    r#"{{"impl":"transmomo","case":"{case}","frames":{t},"batch":1,"isa":"{}","median_ms":{med:.4},"min_ms":{min:.4}}}"#,
                    m.isa()
                );
            }
        }
        // The engine case: the target's body code computed once, motion + view + decoder.
        let mut body = vec![0f32; batch * m.arch().code_channels(Part::Body)];
        let mut seq = vec![
            0f32;
            batch
                * m.arch().code_channels(Part::Body)
                * m.arch().code_len(Part::Body, t).map_err(e)?
        ];
        let mut bws = vec![0f32; m.encode_workspace_len(Part::Body, t).map_err(e)?];
        m.encode_pooled(Part::Body, &x, batch, t, &mut body, &mut seq, &mut bws)
            .map_err(e)?;
        let lm = m.arch().code_len(Part::Motion, t).map_err(e)?;
        let (cm, cv) = (
            m.arch().code_channels(Part::Motion),
            m.arch().code_channels(Part::View),
        );
        let mut motion = vec![0f32; batch * cm * lm];
        let mut view = vec![0f32; batch * cv];
        let mut vseq = vec![0f32; batch * cv * m.arch().code_len(Part::View, t).map_err(e)?];
        let mut dec = vec![0f32; batch * 45 * t];
        let mut ews = vec![
            0f32;
            m.encode_workspace_len(Part::Motion, t)
                .map_err(e)?
                .max(m.encode_workspace_len(Part::View, t).map_err(e)?)
                .max(m.decode_workspace_len(lm).map_err(e)?)
        ];
        let (med, min) = time_ms(iters, || {
            let _ = m.encode_motion(&x, batch, t, &mut motion, &mut ews);
            let _ = m.encode_pooled(Part::View, &x, batch, t, &mut view, &mut vseq, &mut ews);
            let _ = m.decode(&motion, &body, &view, batch, lm, &mut dec, &mut ews);
        });
        out!(
            r#"{{"impl":"transmomo","case":"reuse_target","frames":{t},"batch":{batch},"median_ms":{med:.4},"min_ms":{min:.4}}}"#
        );
    }
    Ok(())
}

/// A 5-D `(clips, skeletons, 15, 2, T)` render array of a set.
fn load_renders(path: &str) -> Result<(Vec<f32>, [usize; 3]), Fail> {
    load_renders_dims(path, 2)
}

/// A render set `(clips >= 2, skeletons >= 2, 15, dims, T)`, every value finite.
fn load_renders_dims(path: &str, dims: usize) -> Result<(Vec<f32>, [usize; 3]), Fail> {
    let a = npy::parse(&read(path)?).map_err(|e| fail(format!("{path}: {e}")))?;
    match a.shape[..] {
        [c, s, 15, d, t] if c >= 2 && s >= 2 && t >= 1 && d == dims => {
            if let Some(i) = a.data.iter().position(|v| !v.is_finite()) {
                return Err(fail(format!("{path}: value {i} is NaN or infinite")));
            }
            Ok((a.data, [c, s, t]))
        }
        _ => Err(fail(format!(
            "{path}: expected shape (clips >= 2, skeletons >= 2, 15, {dims}, T), got {:?}",
            a.shape
        ))),
    }
}

fn evaluate(a: Args) -> Result<(), Fail> {
    let dir = a.set.clone().unwrap_or_else(|| "fixtures/eval".into());
    let model = load_model(&a.model)?;
    let frame = String::from_utf8_lossy(&read(&format!("{dir}/frame.txt"))?)
        .trim()
        .to_string();
    let (_, height) = parse_size(&format!("{dir}/frame.txt"), &frame)?;
    let (clean, dims) = load_renders(&format!("{dir}/clean.npy"))?;
    let (noisy, ndims) = load_renders(&format!("{dir}/noisy.npy"))?;
    if dims != ndims {
        return Err(fail(format!(
            "{dir}: clean.npy is {dims:?} but noisy.npy is {ndims:?} (clips, skeletons, frames)"
        )));
    }
    let path3d = format!("{dir}/clean3d.npy");
    let clean3d = if std::path::Path::new(&path3d).exists() {
        let (x, d3) = load_renders_dims(&path3d, 3)?;
        if d3 != dims {
            return Err(fail(format!(
                "{dir}: clean3d.npy is {d3:?} but clean.npy is {dims:?} (clips, skeletons, frames)"
            )));
        }
        Some(x)
    } else {
        None
    };
    let set = eval::Set {
        clips: dims[0],
        skeletons: dims[1],
        frames: dims[2],
        height,
        clean,
        noisy,
        clean3d,
    };
    let methods = eval::methods(Some(&model), set.height);
    let mut rows = eval::score(&set, &methods).map_err(fail)?;
    let (c, n) = eval::score_self(&set, &methods[0].1).map_err(fail)?;
    let default = methods
        .iter()
        .position(|(name, _)| name.ends_with("(retarget's default)"))
        .expect("eval has a row for retarget's default");
    let (ce, ne) = eval::score_self(&set, &methods[default].1).map_err(fail)?;
    rows.insert(
        1,
        (
            "TransMoMo, one run, target = source (self-reconstruction)",
            c,
            n,
        ),
    );
    rows.insert(
        default + 2,
        ("TransMoMo, retarget's default, target = source", ce, ne),
    );
    out!(
        "{} cases ({} clips x {} skeletons, A != B, P != Q), {} frames, {frame} frame; model: {}\n",
        set.cases().len(),
        set.clips,
        set.skeletons,
        set.frames,
        model_name(&a.model)
    );
    out!("{}", eval::table(&rows, set.height));
    if let Some(truth) = &set.clean3d {
        let rows =
            eval::score3d(&set, truth, &eval::methods3d(&model, set.height)).map_err(fail)?;
        out!(
            "\n3D: the same cases against clean3d.npy, both sides centred on the mid-hip in each frame\n"
        );
        out!("{}", eval::table3d(&rows, set.height));
    }
    Ok(())
}

fn run() -> Result<(), Fail> {
    let mut it = std::env::args().skip(1);
    let cmd = it
        .next()
        .ok_or_else(|| usage("missing command (see transmomo --help)"))?;
    match cmd.as_str() {
        "retarget" => retarget(parse_args(it)?),
        "convert" => convert(parse_args(it)?),
        "grid" => grid(parse_args(it)?),
        "bvh" => bvh_command(parse_args(it)?),
        "info" => info(parse_args(it)?),
        "bench" => bench(parse_args(it)?),
        "eval" => evaluate(parse_args(it)?),
        "-h" | "--help" | "help" => Err(Fail(0, USAGE.into())),
        "-V" | "--version" => {
            println!("transmomo {}", transmomo::VERSION);
            Ok(())
        }
        _ => Err(usage(format!(
            "unknown command {cmd:?} (see transmomo --help)"
        ))),
    }
}

fn main() -> ExitCode {
    match run() {
        Ok(()) => ExitCode::SUCCESS,
        Err(Fail(0, msg)) => {
            println!("{msg}");
            ExitCode::SUCCESS
        }
        Err(Fail(code, msg)) => {
            eprintln!("transmomo: error: {msg}");
            ExitCode::from(code)
        }
    }
}
