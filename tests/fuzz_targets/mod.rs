//! The fuzz targets: arbitrary bytes in, never a panic out (every bad input is an `Err`).
//! `fuzz/` runs them under AFL++ (`tools/fuzz.sh`, coverage-guided, stable Rust);
//! `tests/fuzz_corpus.rs` replays the committed corpus and every crash ever found through
//! them in the normal test run. Sizes derived from the input are capped so one input stays
//! fast (a fuzzer wants thousands of executions a second).
#![allow(dead_code, clippy::manual_is_multiple_of, clippy::too_many_lines)]

#[path = "../../src/bin/transmomo/json.rs"]
mod json;
#[path = "../../src/bin/transmomo/npy.rs"]
mod npy;

#[path = "bytes.rs"]
mod bytes;
use bytes::Bytes;
use std::sync::OnceLock;
use transmomo::input::{despike, fill_missing, map_keypoints, smooth, Fill, Layout};
use transmomo::pipeline::{interpolate_codes, Options, Units};
use transmomo::reading::{Edges, Flips, Reading, Speeds};
use transmomo::{geometry, skeleton, Model, Part};

/// The model the op target runs (the small f32 fixture: other widths and pools than the
/// official ones, fast).
fn model() -> &'static Model<Vec<f32>> {
    static M: OnceLock<Model<Vec<f32>>> = OnceLock::new();
    M.get_or_init(|| {
        let bytes = include_bytes!("../../fixtures/small_f32.safetensors");
        Model::from_safetensors(bytes).expect("the fixture model loads")
    })
}

impl Bytes<'_> {
    /// A float: mostly plausible pixels, sometimes raw bits (NaN, Inf, huge, tiny).
    fn f32(&mut self) -> f32 {
        let kind = self.u8();
        if kind < 200 {
            f32::from(self.u8()) * 4.0 + f32::from(kind) * 0.01
        } else {
            f32::from_le_bytes([self.u8(), self.u8(), self.u8(), self.u8()])
        }
    }
    fn f64(&mut self) -> f64 {
        let kind = self.u8();
        match kind {
            0..=199 => f64::from(self.u8()) * 8.0 + f64::from(kind),
            200..=219 => f64::NAN,
            220..=229 => f64::INFINITY,
            230..=239 => 1e-300,
            240..=249 => -1.0,
            _ => 1e300,
        }
    }
    fn vec(&mut self, n: usize) -> Vec<f32> {
        // One float per byte pair is enough to reach every branch; repeat the tail.
        let mut v = Vec::with_capacity(n);
        for i in 0..n {
            v.push(if i < 64 || !self.d.is_empty() {
                self.f32()
            } else {
                v[i % 64]
            });
        }
        v
    }
    fn vec_near(&mut self, n: usize) -> Vec<f32> {
        let k = self.len_near(n);
        self.vec(k)
    }
    /// `n` give or take a little (an off-by-some buffer), never huge.
    fn len_near(&mut self, n: usize) -> usize {
        match self.u8() % 8 {
            0 => n.saturating_sub(1),
            1 => n + 1,
            2 => 0,
            3 => n / 2,
            _ => n,
        }
    }
}

/// The safetensors loader and model load on arbitrary bytes; one model in 16 that loads
/// (by the input's last byte) also runs once: running is what the ops targets fuzz, and
/// every run costs the loader a thousand executions.
pub fn safetensors(data: &[u8]) {
    let _ = transmomo::model::storage_len(data);
    let Ok(m) = Model::from_safetensors(data) else {
        return;
    };
    if m.arch().storage_len > 1 << 22 || data.last().is_some_and(|b| b % 16 != 0) {
        return;
    }
    let opts = Options::default();
    let x: Vec<f32> = (0..30 * 24)
        .map(|i| (i % 97) as f32 * 3.0 + 100.0)
        .collect();
    if let Ok(n) = m.pipeline().pipeline_workspace_len(24, 24, &opts) {
        if n < 1 << 24 {
            let mut ws = vec![0f32; n];
            let mut out = vec![0f32; 30 * 24];
            let _ = m
                .pipeline()
                .retarget_pixels(&x, 24, &x, 24, &opts, &mut out, &mut ws);
        }
    }
}

/// The CLI's `.npy` reader.
pub fn npy(data: &[u8]) {
    let _ = npy::parse(data);
}

/// The CLI's JSON reader (detector files).
pub fn json(data: &[u8]) {
    if let Ok(text) = std::str::from_utf8(data) {
        if let Ok(v) = json::parse(text) {
            let _ = v.get("people").and_then(|p| p.as_arr()).map(|p| {
                p.iter()
                    .filter_map(|q| q.get("pose_keypoints_2d"))
                    .filter_map(|k| k.numbers())
                    .map(|v| v.len())
                    .sum::<usize>()
            });
            let _ = v
                .as_arr()
                .map(|a| a.iter().filter_map(|x| x.as_f64()).sum::<f64>());
        }
    }
}

/// Every public op of the core with shapes, lengths, options and floats from the input.
pub fn ops(data: &[u8]) {
    let m = model();
    let mut b = Bytes { d: data };
    let op = b.u8() % 12;
    let ts = 1 + b.below(160);
    let tt = 1 + b.below(160);
    let units = [Units::Official, Units::Source, Units::Target][b.below(3)];
    let angles = if b.u8() % 3 == 0 {
        Some([b.f64(), b.f64(), b.f64()])
    } else {
        None
    };
    let opts = Options {
        source_height: b.f64(),
        target_height: b.f64(),
        units,
        angles,
        official_length: b.u8() % 5 == 0,
        reading: Reading::plain(),
    };
    let src = b.vec(30 * ts);
    let tgt = b.vec(30 * tt);
    // Read after the sequences, so that the committed corpus decodes as before (the held
    // edges and the readings at several speeds from the same byte: no byte more is read).
    let e = b.u8();
    let opts = Options {
        reading: Reading {
            flips: if e % 4 == 1 {
                Flips::MirrorReverse
            } else {
                Flips::None
            },
            edges: if (e / 4) % 2 == 1 {
                Edges::Hold
            } else {
                Edges::Reflect
            },
            // Both speed bits: chosen speeds (as the two booleans were resolved).
            speeds: match ((e / 8) % 2 == 1, (e / 16) % 2 == 1) {
                (_, true) => Speeds::Chosen,
                (true, false) => Speeds::Two,
                (false, false) => Speeds::One,
            },
        },
        ..opts
    };
    let cb = m.arch().code_channels(Part::Body);
    match op {
        0 | 1 => {
            let three_d = op == 1;
            let n = if three_d {
                m.pipeline().joints3d_workspace_len(ts, tt, &opts)
            } else {
                m.pipeline().pipeline_workspace_len(ts, tt, &opts)
            }
            .unwrap_or(64);
            let mut ws = vec![0f32; b.len_near(n)];
            let dims = if three_d { 45 } else { 30 };
            let mut out = vec![0f32; b.len_near(dims * ts)];
            let src_in = &src[..b.len_near(src.len()).min(src.len())];
            let _ = if three_d {
                m.pipeline()
                    .retarget_joints3d(src_in, ts, &tgt, tt, &opts, &mut out, &mut ws)
            } else {
                m.pipeline()
                    .retarget_pixels(src_in, ts, &tgt, tt, &opts, &mut out, &mut ws)
            };
        }
        2 => {
            let mut body = vec![0f32; b.len_near(cb)];
            let mut tws =
                vec![0f32; b.len_near(m.pipeline().target_workspace_len(tt).unwrap_or(64))];
            let Ok(info) =
                m.pipeline()
                    .encode_target(&tgt, tt, opts.target_height, &mut body, &mut tws)
            else {
                return;
            };
            let n = m.pipeline().source_workspace_len(ts, &opts).unwrap_or(64);
            let mut ws = vec![0f32; b.len_near(n)];
            let mut out = vec![0f32; b.len_near(30 * ts)];
            let _ = m
                .pipeline()
                .retarget_pixels_with(&src, ts, &body, &info, &opts, &mut out, &mut ws);
            let view = b.vec(m.arch().code_channels(Part::View));
            let _ = m
                .pipeline()
                .retarget_pixels_codes(&src, ts, &body, &view, &info, &opts, &mut out, &mut ws);
            let mut state = vec![0f32; b.len_near(m.pipeline().stream_state_len().unwrap_or(64))];
            if let Ok(mut st) = m.pipeline().stream(
                &body,
                &view,
                &info,
                &transmomo::stream::StreamOptions {
                    source_height: opts.source_height,
                    units: opts.units,
                },
                &mut state,
            ) {
                let mut o = vec![0f32; b.len_near(30 * 80)];
                for t in 0..ts.min(100) {
                    let f: Vec<f32> = (0..30).map(|i| src[i * ts + t]).collect();
                    // Some frames with fuzzed confidences (missing joints filled causally).
                    let r = if b.u8() % 4 == 0 {
                        let conf = b.vec(15);
                        st.push_with_confidence(&f, &conf, 0.5, &mut o)
                    } else {
                        st.push(&f, &mut o)
                    };
                    if r.is_err() && b.u8() % 2 == 0 {
                        break;
                    }
                    if b.u8() % 8 == 0 {
                        let _ = st.provisional(b.below(60), &mut o);
                    }
                }
                let _ = st.flush(&mut o);
            }
        }
        3 => {
            // Learning space: batches, groups, tasks.
            let batch = 1 + b.below(3);
            let (fs, ft) = (8 * (1 + b.below(12)), 1 + b.below(100));
            let s = b.vec(batch * 30 * fs);
            let t = b.vec(batch * 30 * ft);
            let group = b.below(4);
            let n = m
                .batch()
                .retarget_grouped_workspace_len(fs, ft, group)
                .unwrap_or(64);
            let mut ws = vec![0f32; b.len_near(n).min(1 << 22)];
            let mut out = vec![0f32; b.len_near(batch * 30 * fs)];
            let _ = m
                .batch()
                .retarget_grouped(&s, &t, batch, fs, ft, &mut out, &mut ws, group);
            let _ = m.batch().retarget_batch_threads(
                &s,
                &t,
                batch,
                fs,
                ft,
                &mut out,
                &mut ws,
                2,
                group.max(1),
            );
            let _ = m
                .batch()
                .retarget_threads(&s, &t, batch, fs, ft, &mut out, &mut ws, 2);
            if let Ok(plan) = m.tasks().task_plan(fs, ft, 1 + b.below(4)) {
                // Tasks on buffers of near (not exact) sizes: errors, never a panic.
                let chunk = b.below(3);
                let mut area = vec![0.5f32; b.len_near(plan.workspace_len / 2)];
                let mut codes = vec![0.5f32; b.len_near(plan.workspace_len / 2)];
                let _ = m.tasks().run_encode_task(&plan, chunk, &s, &t, &mut area);
                let _ = m.tasks().run_gather_task(&plan, &area, &mut codes);
                let _ = m.tasks().run_decode_task(&plan, chunk, &codes, &mut area);
                let _ = m.tasks().run_output_task(&plan, &area, &mut out);
            }
            let mut dec = vec![0f32; b.len_near(batch * 45 * fs)];
            let cw = m.cross_workspace_len(fs, ft, fs).unwrap_or(64);
            let mut ws = vec![0f32; b.len_near(cw)];
            let _ = m.cross3d(&s, &t, &s, batch, [fs, ft, fs], &mut dec, &mut ws);
        }
        4 => {
            let mut out = vec![0f32; b.len_near(30 * ts)];
            let _ = skeleton::limb_norm(&src, ts, &tgt, tt, &mut out);
            let _ = skeleton::global_norm(&src, ts, &tgt, tt, &mut out);
            let radius = b.below(12);
            let q = b.f64() / 256.0;
            let mut scratch = vec![0f32; b.len_near(30 * (ts + tt))];
            let _ =
                skeleton::limb_norm_robust(&src, ts, &tgt, tt, radius, q, &mut out, &mut scratch);
            let _ = skeleton::median_filter(&src, 2, ts, radius, &mut out);
            let local: [f64; 8] = core::array::from_fn(|_| b.f64() / 128.0);
            let _ = skeleton::scale_limbs(&src, 2, ts, b.f64() / 128.0, &local, &mut out);
        }
        5 => {
            let dims = 2 + b.below(2);
            let frames = (src.len() / (15 * dims)).max(1);
            let x = &src[..(15 * dims * frames).min(src.len())];
            let mut out = vec![0f32; b.len_near(x.len())];
            let start = [b.f64(), b.f64(), b.f64()];
            let _ = skeleton::postprocess(x, dims, frames, start, b.f64(), m.stats(), &mut out);
            if let Ok(unit) = skeleton::unit_for_height(b.f64()) {
                let _ = skeleton::preprocess(&src, ts, unit, m.stats(), &mut out);
            }
            let _ = geometry::rotate_and_project(
                x,
                frames,
                [b.f64(), b.f64(), b.f64()],
                b.u8() % 2 == 0,
                &mut out,
            );
            let _ = geometry::body_basis(x, frames);
            let mut o3 = vec![0f32; b.len_near(45 * frames)];
            let j3 = b.vec(45 * frames);
            let _ = geometry::joints3d_to_metres(&j3, frames, b.f64() / 64.0, &mut o3);
        }
        6 => {
            let mut x = src.clone();
            let conf = b.vec_near(15 * ts);
            let mode = if b.u8() % 2 == 0 {
                Fill::Linear
            } else {
                Fill::Nearest
            };
            let _ = fill_missing(&mut x, &conf, ts, b.f32(), mode);
            let mut out = vec![0f32; b.len_near(x.len())];
            let _ = smooth(&x, 2, ts, b.f64() / 16.0, &mut out);
            // Last, so the committed corpus decodes as before.
            let mut mask = vec![0f32; b.len_near(15 * ts)];
            let _ = despike(&mut x, ts, b.f32() / 64.0, &mut mask);
        }
        7 => {
            let (layout, _) = Layout::ALL[b.below(Layout::ALL.len())];
            let cols = b.below(6);
            let conf_col = b.below(6);
            let kp = b.vec_near(layout.points() * cols.max(1));
            let frames = 1 + b.below(8);
            let mut x = vec![0f32; b.len_near(30 * frames)];
            let mut conf = vec![0f32; b.len_near(15 * frames)];
            let scale = [b.f32(), b.f32()];
            let _ = map_keypoints(
                layout,
                &kp,
                cols,
                conf_col,
                scale,
                b.below(10),
                frames,
                &mut x,
                &mut conf,
            );
        }
        8 => {
            let n = m.arch().code_channels(Part::View);
            let (a, c) = (b.vec(n), b.vec_near(n));
            let mut out = vec![0f32; b.len_near(n)];
            let _ = interpolate_codes(&a, &c, b.f32(), &mut out);
        }
        9 => {
            // Encoders and the decoder alone, with hostile lengths.
            let part = [Part::Motion, Part::Body, Part::View, Part::Decoder][b.below(4)];
            let frames = b.below(200);
            let batch = b.below(3);
            let x = b.vec_near(batch * 30 * frames);
            let n = m.encode_workspace_len(part, frames).unwrap_or(64);
            let mut ws = vec![0f32; b.len_near(n)];
            let l = m.arch().code_len(part, frames).unwrap_or(1);
            let c = m.arch().code_channels(part);
            let mut seq = vec![0f32; b.len_near(batch * c * l)];
            let mut code = vec![0f32; b.len_near(batch * c)];
            let _ = m.encode_motion(&x, batch, frames, &mut seq, &mut ws);
            let _ = m.encode_pooled(part, &x, batch, frames, &mut code, &mut seq, &mut ws);
            let (cm, cv) = (
                m.arch().code_channels(Part::Motion),
                m.arch().code_channels(Part::View),
            );
            let lm = b.below(20);
            let mo = b.vec_near(batch * cm * lm);
            let bo = b.vec_near(batch * cb);
            let vo = b.vec_near(batch * cv);
            let mut dec = vec![0f32; b.len_near(batch * 45 * lm * 8)];
            let dn = m.decode_workspace_len(lm).unwrap_or(64);
            let mut ws = vec![0f32; b.len_near(dn)];
            let _ = m.decode(&mo, &bo, &vo, batch, lm, &mut dec, &mut ws);
        }
        10 => {
            let mut v = vec![0f32; b.len_near(m.arch().code_channels(Part::View))];
            let mut ws =
                vec![0f32; b.len_near(m.pipeline().source_view_workspace_len(ts).unwrap_or(64))];
            let _ = m
                .pipeline()
                .source_view_code(&src, ts, opts.source_height, &mut v, &mut ws);
        }
        _ => {
            let _ = m.pipeline().plan(ts, tt, &opts);
            let _ = m.arch().motion_frames_at_least(b.below(1 << 20));
            let _ = m.pipeline().stream_latency();
        }
    }
}
