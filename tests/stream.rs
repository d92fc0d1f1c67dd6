//! Live retargeting: a stream's frames equal the offline pipeline's for the whole clip (same
//! body and view codes), for every clip length, in every unit; latency as documented.

mod common;

use common::{model, Cases};
use transmomo::pipeline::{Options, Units};
use transmomo::reading::Reading;
use transmomo::Part;

/// `(15, 2, T)` → frame `t` as 30 joint-major values.
fn frame(x: &[f32], frames: usize, t: usize) -> [f32; 30] {
    core::array::from_fn(|i| x[i * frames + t])
}

/// Prefix of `t` frames of a `(15, 2, T)` sequence.
fn prefix(x: &[f32], frames: usize, t: usize) -> Vec<f32> {
    (0..30)
        .flat_map(|r| x[r * frames..r * frames + t].to_vec())
        .collect()
}

/// Largest difference between stream frames `got` (frame after frame) and an offline
/// `(15, 2, ts)` result.
fn worst_diff(got: &[f32], want: &[f32], ts: usize) -> f32 {
    (0..ts)
        .flat_map(|t| (0..30).map(move |i| (got[30 * t + i] - want[i * ts + t]).abs()))
        .fold(0.0, f32::max)
}

/// The body code and target info of `tgt` `(15, 2, tt)` from a frame `ht` pixels high.
fn target_code<S: AsRef<[f32]>>(
    m: &transmomo::Model<S>,
    tgt: &[f32],
    tt: usize,
    ht: f64,
) -> (Vec<f32>, transmomo::pipeline::TargetInfo) {
    let mut body = vec![0f32; m.arch().code_channels(Part::Body)];
    let mut tws = vec![0f32; m.pipeline().target_workspace_len(tt).unwrap()];
    let info = m
        .pipeline()
        .encode_target(tgt, tt, ht, &mut body, &mut tws)
        .unwrap();
    (body, info)
}

/// The view code of `src` `(15, 2, ts)` from a frame `hs` pixels high, as offline pools it.
fn view_code<S: AsRef<[f32]>>(
    m: &transmomo::Model<S>,
    src: &[f32],
    ts: usize,
    hs: f64,
) -> Vec<f32> {
    let mut view = vec![0f32; m.arch().code_channels(Part::View)];
    let mut vws = vec![0f32; m.pipeline().source_view_workspace_len(ts).unwrap()];
    m.pipeline()
        .source_view_code(src, ts, hs, &mut view, &mut vws)
        .unwrap();
    view
}

#[test]
fn a_stream_equals_the_offline_pipeline_for_every_length() {
    for name in ["official_f16", "small_f32"] {
        let m = model(name);
        let c = Cases::new(name);
        let (src, tgt) = (c.get("p_long_src"), c.get("p_long_tgt"));
        let (ts_all, tt) = (src.len() / 30, tgt.len() / 30);
        let (hs, ht) = (1080.0, 720.0);
        let (body, info) = target_code(&m, &tgt, tt, ht);
        let latency = m.pipeline().stream_latency().unwrap();
        let mut state = vec![0f32; m.pipeline().stream_state_len().unwrap()];
        let mut worst_delay = 0;
        for ts in [
            1, 2, 7, 8, 15, 16, 17, 23, 24, 25, 40, 63, 64, 65, 100, 129, 200,
        ] {
            assert!(ts <= ts_all);
            let s = prefix(&src, ts_all, ts);
            let view = view_code(&m, &s, ts, hs);
            for units in [Units::Official, Units::Source, Units::Target] {
                let opts = Options {
                    source_height: hs,
                    target_height: ht,
                    units,
                    ..Options::default()
                };
                let mut want = vec![0f32; 30 * ts];
                let mut ws = vec![0f32; m.pipeline().source_workspace_len(ts, &opts).unwrap()];
                m.pipeline()
                    .retarget_pixels_with(&s, ts, &body, &info, &opts, &mut want, &mut ws)
                    .unwrap();
                let mut st = m
                    .pipeline()
                    .stream(
                        &body,
                        &view,
                        &info,
                        &common::stream_options(&opts),
                        &mut state,
                    )
                    .unwrap();
                let mut got = Vec::new();
                let mut buf = vec![0f32; 30 * (latency + 1)];
                for t in 0..ts {
                    let n = st.push(&frame(&s, ts, t), &mut buf).unwrap();
                    got.extend_from_slice(&buf[..30 * n]);
                    worst_delay = worst_delay.max(st.frames_in() - st.frames_out());
                }
                let mut tail = vec![0f32; 30 * (latency + 16)];
                let n = st.flush(&mut tail).unwrap();
                got.extend_from_slice(&tail[..30 * n]);
                assert_eq!(
                    got.len(),
                    30 * ts,
                    "{name} T={ts}: every frame comes out once"
                );
                let worst = worst_diff(&got, &want, ts);
                assert!(
                    worst <= 1e-3,
                    "{name} T={ts} {units:?}: stream differs from offline by {worst} px"
                );
                if ts == 200 && units == Units::Source {
                    println!(
                        "{name} T=200: max diff {worst} px; a value {} vs {}",
                        got[30 * 150 + 3],
                        frame(&want, ts, 150)[3]
                    );
                }
                assert!(
                    st.push(&frame(&s, ts, 0), &mut buf).is_err(),
                    "no push after flush"
                );
            }
        }
        assert!(
            worst_delay <= latency,
            "{name}: a frame waited {worst_delay} > latency {latency}"
        );
        if name == "official_f16" {
            let bytes = 4 * m.pipeline().stream_state_len().unwrap();
            println!(
                "official model: stream latency {latency} frames ({:.2} s at 30 fps), state {bytes} bytes",
                latency as f64 / 30.0
            );
            // The per-layer schedule: 42-49 frames by phase (the simulation), and
            // the state the goal allows.
            assert_eq!(latency, 49, "latency");
            assert!(bytes <= 64 * 1024, "state {bytes} bytes");
        }
    }
}

/// Every length from 1 to 260, and a 2,000-frame clip (the fixture played forth and back).
/// (Under aarch64 emulation, where all of it takes many minutes: every 5th length and a
/// 600-frame clip; the window logic does not depend on the instruction set.)
#[test]
fn every_length_and_a_long_clip() {
    let m = model("official_f16");
    let c = Cases::new("official_f16");
    let (src0, tgt) = (c.get("p_long_src"), c.get("p_long_tgt"));
    let (t0, tt) = (src0.len() / 30, tgt.len() / 30);
    let long: Vec<f32> = (0..30)
        .flat_map(|r| {
            (0..2000).map(move |t| {
                let k = t % (2 * t0 - 2);
                let k = if k < t0 { k } else { 2 * t0 - 2 - k };
                (r, k)
            })
        })
        .map(|(r, k)| src0[r * t0 + k])
        .collect();
    let (body, info) = target_code(&m, &tgt, tt, 720.0);
    let latency = m.pipeline().stream_latency().unwrap();
    let mut state = vec![0f32; m.pipeline().stream_state_len().unwrap()];
    let opts = Options {
        source_height: 1080.0,
        target_height: 720.0,
        units: Units::Source,
        ..Options::default()
    };
    let lengths: Vec<usize> = if cfg!(target_arch = "aarch64") {
        (1..=260).step_by(5).chain([600]).collect()
    } else {
        (1..=260).chain([2000]).collect()
    };
    for ts in lengths {
        let s = prefix(&long, 2000, ts);
        let view = view_code(&m, &s, ts, 1080.0);
        let mut want = vec![0f32; 30 * ts];
        let mut ws = vec![0f32; m.pipeline().source_workspace_len(ts, &opts).unwrap()];
        m.pipeline()
            .retarget_pixels_with(&s, ts, &body, &info, &opts, &mut want, &mut ws)
            .unwrap();
        let mut st = m
            .pipeline()
            .stream(
                &body,
                &view,
                &info,
                &common::stream_options(&opts),
                &mut state,
            )
            .unwrap();
        let (mut got, mut buf) = (Vec::new(), vec![0f32; 30 * (latency + 1)]);
        for t in 0..ts {
            let n = st.push(&frame(&s, ts, t), &mut buf).unwrap();
            got.extend_from_slice(&buf[..30 * n]);
        }
        let mut tail = vec![0f32; 30 * (latency + 16)];
        let n = st.flush(&mut tail).unwrap();
        got.extend_from_slice(&tail[..30 * n]);
        assert_eq!(got.len(), 30 * ts);
        for t in 0..ts {
            let w = frame(&want, ts, t);
            for i in 0..30 {
                assert!(
                    (got[30 * t + i] - w[i]).abs() <= 1e-3,
                    "T={ts}: frame {t} differs"
                );
                // On the SIMD kernels (offline's own) the layers compute every output with
                // the offline arithmetic: bit for bit.
                if m.isa() != transmomo::kernels::Isa::GENERIC {
                    assert!(
                        got[30 * t + i] == w[i],
                        "T={ts}: frame {t} not bit-identical"
                    );
                }
            }
        }
    }
}

#[test]
fn a_stream_refuses_bad_input() {
    let m = model("official_f16");
    let (cb, cv) = (
        m.arch().code_channels(Part::Body),
        m.arch().code_channels(Part::View),
    );
    let info = transmomo::pipeline::TargetInfo {
        unit: 1.0,
        hip0: [0.0, 0.0],
    };
    let mut state = vec![0f32; m.pipeline().stream_state_len().unwrap()];
    let opts = Options::default();
    let (body, view) = (vec![0.1f32; cb], vec![0.1f32; cv]);
    assert!(
        m.pipeline()
            .stream(
                &body,
                &view,
                &info,
                &common::stream_options(&opts),
                &mut state[1..]
            )
            .is_err(),
        "short state"
    );
    assert!(
        m.pipeline()
            .stream(
                &body[1..],
                &view,
                &info,
                &common::stream_options(&opts),
                &mut state
            )
            .is_err(),
        "short body"
    );
    let mut st = m
        .pipeline()
        .stream(
            &body,
            &view,
            &info,
            &common::stream_options(&opts),
            &mut state,
        )
        .unwrap();
    let mut out = vec![0f32; 30 * 64];
    assert!(st.push(&[f32::NAN; 30], &mut out).is_err(), "NaN frame");
    assert!(st.push(&[1.0; 29], &mut out).is_err(), "short frame");
    let mut empty = m
        .pipeline()
        .stream(
            &body,
            &view,
            &info,
            &common::stream_options(&opts),
            &mut state,
        )
        .unwrap();
    assert!(empty.flush(&mut out).is_err(), "flush of nothing");
}

/// Given codes: the source's own view code reproduces retarget_pixels_with exactly; an
/// interpolation's ends are its two codes.
#[test]
fn given_codes_and_their_interpolation() {
    use transmomo::pipeline::interpolate_codes;
    let m = model("official_f16");
    let c = Cases::new("official_f16");
    let (src, tgt) = (c.get("p_eq64_src"), c.get("p_eq64_tgt"));
    let opts = Options {
        source_height: 720.0,
        target_height: 1080.0,
        units: Units::Source,
        ..Options::default()
    };
    let mut ws = vec![0f32; 1 << 22];
    let mut body = vec![0f32; m.arch().code_channels(Part::Body)];
    let info = m
        .pipeline()
        .encode_target(&tgt, 64, 1080.0, &mut body, &mut ws)
        .unwrap();
    let mut view = vec![0f32; m.arch().code_channels(Part::View)];
    m.pipeline()
        .source_view_code(&src, 64, 720.0, &mut view, &mut ws)
        .unwrap();
    let (mut a, mut b) = (vec![0f32; 1920], vec![0f32; 1920]);
    m.pipeline()
        .retarget_pixels_with(&src, 64, &body, &info, &opts, &mut a, &mut ws)
        .unwrap();
    m.pipeline()
        .retarget_pixels_codes(&src, 64, &body, &view, &info, &opts, &mut b, &mut ws)
        .unwrap();
    assert!(
        a == b,
        "the source's own view code is what retarget_pixels_with uses"
    );
    let other: Vec<f32> = view.iter().map(|v| v + 1.0).collect();
    let mut mid = vec![0f32; view.len()];
    interpolate_codes(&view, &other, 0.0, &mut mid).unwrap();
    assert!(mid == view);
    interpolate_codes(&view, &other, 1.0, &mut mid).unwrap();
    assert!(mid == other);
    interpolate_codes(&view, &other, 0.5, &mut mid).unwrap();
    assert!(mid
        .iter()
        .zip(&view)
        .all(|(m, v)| (m - v - 0.5).abs() < 1e-6));
    assert!(interpolate_codes(&view, &other[1..], 0.5, &mut mid).is_err());
    assert!(interpolate_codes(&view, &other, f32::NAN, &mut mid).is_err());
    m.pipeline()
        .retarget_pixels_codes(&src, 64, &body, &mid, &info, &opts, &mut b, &mut ws)
        .unwrap();
    assert!(
        b.iter().all(|v| v.is_finite()) && a != b,
        "another view moves the result"
    );
    assert!(m
        .pipeline()
        .retarget_pixels_codes(&src, 64, &body, &view[1..], &info, &opts, &mut b, &mut ws)
        .is_err());
    // The workspace query is exact for a run with a given view code too, in every reading.
    for reading in [Reading::plain(), Reading::recommended()] {
        let opts = Options { reading, ..opts };
        let n = m.pipeline().source_workspace_len(64, &opts).unwrap();
        let r = m.pipeline().retarget_pixels_codes(
            &src,
            64,
            &body,
            &view,
            &info,
            &opts,
            &mut b,
            &mut ws[..n - 1],
        );
        assert!(
            matches!(r, Err(transmomo::Error::WorkspaceTooSmall { .. })),
            "{r:?}"
        );
        m.pipeline()
            .retarget_pixels_codes(&src, 64, &body, &view, &info, &opts, &mut b, &mut ws[..n])
            .unwrap();
    }
}

/// A 3D-joints stream (`stream_joints3d`) equals the offline `retarget_joints3d_with` of the
/// whole clip, in every unit and for lengths across the window schedule.
#[test]
fn a_joints3d_stream_equals_the_offline_3d_joints() {
    for name in ["official_f16", "small_f32"] {
        let m = model(name);
        let c = Cases::new(name);
        let (src, tgt) = (c.get("p_long_src"), c.get("p_long_tgt"));
        let (ts_all, tt) = (src.len() / 30, tgt.len() / 30);
        let (hs, ht) = (1080.0, 720.0);
        let (body, info) = target_code(&m, &tgt, tt, ht);
        let latency = m.pipeline().stream_latency().unwrap();
        let mut state = vec![0f32; m.pipeline().stream_state_len().unwrap()];
        for ts in [1, 9, 24, 65, 129, 200] {
            let s = prefix(&src, ts_all, ts);
            let view = view_code(&m, &s, ts, hs);
            for units in [Units::Official, Units::Source, Units::Target] {
                let opts = Options {
                    source_height: hs,
                    target_height: ht,
                    units,
                    ..Options::default()
                };
                let mut want = vec![0f32; 45 * ts];
                let mut ws = vec![
                    0f32;
                    m.pipeline()
                        .source_joints3d_workspace_len(ts, &opts)
                        .unwrap()
                ];
                m.pipeline()
                    .retarget_joints3d_with(&s, ts, &body, &info, &opts, &mut want, &mut ws)
                    .unwrap();
                let mut st = m
                    .pipeline()
                    .stream_joints3d(
                        &body,
                        &view,
                        &info,
                        &common::stream_options(&opts),
                        &mut state,
                    )
                    .unwrap();
                let mut got = Vec::new();
                let mut buf = vec![0f32; 45 * (latency + 1)];
                for t in 0..ts {
                    let n = st.push(&frame(&s, ts, t), &mut buf).unwrap();
                    got.extend_from_slice(&buf[..45 * n]);
                }
                let mut tail = vec![0f32; 45 * (latency + 16)];
                let n = st.flush(&mut tail).unwrap();
                got.extend_from_slice(&tail[..45 * n]);
                assert_eq!(got.len(), 45 * ts, "{name} T={ts}: every frame once");
                let mut worst = 0f32;
                for t in 0..ts {
                    for i in 0..45 {
                        worst = worst.max((got[45 * t + i] - want[i * ts + t]).abs());
                    }
                }
                assert!(
                    worst <= 1e-3,
                    "{name} T={ts} {units:?}: 3D stream differs by {worst}"
                );
            }
        }
    }
}

/// Low-latency preview: provisional frames change nothing in the stream, are the flush's
/// numbers when the clip does end there, and approach the final frames as the lag grows.
/// Prints the error of the newest provisional frame against its final value for each lag
/// (the bundled demo model on the bundled pair: the README's table).
#[test]
fn provisional_frames_preview_the_final_ones() {
    let m = common::demo_model();
    let npy = common::example_npy;
    let (src, tgt) = (npy("source_1280x720.npy"), npy("target_1440x1080.npy"));
    let (ts, tt) = (src.len() / 30, tgt.len() / 30);
    let opts = Options {
        source_height: 720.0,
        target_height: 1080.0,
        units: Units::Source,
        ..Options::default()
    };
    let (body, info) = target_code(&m, &tgt, tt, 1080.0);
    let view = view_code(&m, &src, ts, 720.0);
    let latency = m.pipeline().stream_latency().unwrap();
    let mut state = vec![0f32; m.pipeline().stream_state_len().unwrap()];
    let mut buf = vec![0f32; 30 * (latency + 16)];
    // The final frames, without provisional calls.
    let mut want = Vec::new();
    {
        let mut st = m
            .pipeline()
            .stream(
                &body,
                &view,
                &info,
                &common::stream_options(&opts),
                &mut state,
            )
            .unwrap();
        for t in 0..ts {
            let n = st.push(&frame(&src, ts, t), &mut buf).unwrap();
            want.extend_from_slice(&buf[..30 * n]);
        }
        let n = st.flush(&mut buf).unwrap();
        want.extend_from_slice(&buf[..30 * n]);
    }
    let mut table = Vec::new();
    for lag in [0usize, 4, 8, 16, 24, 32, 40, 48] {
        let mut st = m
            .pipeline()
            .stream(
                &body,
                &view,
                &info,
                &common::stream_options(&opts),
                &mut state,
            )
            .unwrap();
        let (mut got, mut err, mut count) = (Vec::new(), 0f64, 0usize);
        let mut prov = vec![0f32; 30 * (latency + 16)];
        for t in 0..ts {
            let n = st.push(&frame(&src, ts, t), &mut buf).unwrap();
            got.extend_from_slice(&buf[..30 * n]);
            let k = st.provisional(lag, &mut prov).unwrap();
            if k > 0 {
                // The newest provisional frame, t − lag, against its final value.
                let f = t - lag;
                assert_eq!(st.frames_out() + k, f + 1);
                let newest = &prov[30 * (k - 1)..30 * k];
                err += newest
                    .iter()
                    .zip(&want[30 * f..30 * f + 30])
                    .map(|(a, b)| f64::from((a - b).abs()))
                    .sum::<f64>()
                    / 30.0;
                count += 1;
            }
        }
        // At the clip's end, provisional frames with lag 0 are the flush's.
        let k = st.provisional(0, &mut prov).unwrap();
        let n = st.flush(&mut buf).unwrap();
        assert_eq!(k, n);
        assert!(
            prov[..30 * k] == buf[..30 * n],
            "provisional(0) at the end = flush"
        );
        got.extend_from_slice(&buf[..30 * n]);
        assert!(
            got == want,
            "lag {lag}: provisional calls changed the final frames"
        );
        let mean = if count > 0 { err / count as f64 } else { 0.0 };
        table.push((lag, mean, count));
    }
    println!("lag (frames) | mean |error| of the newest provisional frame (px, 720-px frame) | % H | frames compared");
    for (lag, e, c) in &table {
        println!("{lag} | {e:.2} | {:.3} | {c}", 100.0 * e / 720.0);
    }
    assert!(
        table[0].1 > 0.0,
        "a provisional frame at lag 0 is an estimate"
    );
    assert!(
        table.last().unwrap().1 < table[0].1,
        "the error falls with the lag"
    );
}

/// The delay of each frame (pushes until the push that returns it) by its phase mod 8, on
/// the official model: what the docs state (42 to 49 frames), and never above the latency.
#[test]
fn the_delay_by_phase_is_as_documented() {
    let m = model("official_f16");
    let c = Cases::new("official_f16");
    let (src, tgt) = (c.get("p_long_src"), c.get("p_long_tgt"));
    let (ts, tt) = (src.len() / 30, tgt.len() / 30);
    let (body, info) = target_code(&m, &tgt, tt, 720.0);
    let view = vec![0f32; m.arch().code_channels(Part::View)];
    let mut state = vec![0f32; m.pipeline().stream_state_len().unwrap()];
    let opts = Options::default();
    let mut st = m
        .pipeline()
        .stream(
            &body,
            &view,
            &info,
            &common::stream_options(&opts),
            &mut state,
        )
        .unwrap();
    let mut buf = vec![0f32; 30 * 64];
    let mut delay = [None::<usize>; 8];
    let mut out = 0;
    for t in 0..ts {
        let n = st.push(&frame(&src, ts, t), &mut buf).unwrap();
        for f in out..out + n {
            // Past the start (whose reflection is known at once), each phase's delay is fixed.
            if f >= 64 {
                let d = t - f;
                assert!(delay[f % 8].is_none_or(|e| e == d), "frame {f}: delay {d}");
                delay[f % 8] = Some(d);
            }
        }
        out += n;
    }
    let delay: Vec<usize> = delay.iter().map(|d| d.unwrap()).collect();
    println!("delay by phase mod 8: {delay:?}");
    assert_eq!(*delay.iter().min().unwrap(), 42);
    assert_eq!(
        *delay.iter().max().unwrap(),
        m.pipeline().stream_latency().unwrap()
    );
}

/// On every instruction set (the scalar fallback, AVX2, AVX-512 or NEON) the stream gives
/// the offline numbers; an output buffer too small leaves the stream as it was (the frame
/// pushed again, the result unchanged).
#[test]
fn every_isa_and_a_short_output_buffer() {
    let c = Cases::new("official_f16");
    let (src, tgt) = (c.get("p_long_src"), c.get("p_long_tgt"));
    let (ts, tt) = (src.len() / 30, tgt.len() / 30);
    let opts = Options {
        source_height: 1080.0,
        target_height: 720.0,
        units: Units::Source,
        ..Options::default()
    };
    for (isa, m) in common::models_per_isa("official_f16") {
        let (body, info) = target_code(&m, &tgt, tt, 720.0);
        let view = view_code(&m, &src, ts, 1080.0);
        let mut want = vec![0f32; 30 * ts];
        let mut ws = vec![0f32; m.pipeline().source_workspace_len(ts, &opts).unwrap()];
        m.pipeline()
            .retarget_pixels_with(&src, ts, &body, &info, &opts, &mut want, &mut ws)
            .unwrap();
        let latency = m.pipeline().stream_latency().unwrap();
        let mut state = vec![0f32; m.pipeline().stream_state_len().unwrap()];
        let mut st = m
            .pipeline()
            .stream(
                &body,
                &view,
                &info,
                &common::stream_options(&opts),
                &mut state,
            )
            .unwrap();
        let (mut got, mut buf) = (Vec::new(), vec![0f32; 30 * (latency + 16)]);
        let mut refused = 0;
        for t in 0..ts {
            let f = frame(&src, ts, t);
            // A one-frame buffer: refused whenever more frames are due, then pushed again.
            match st.push(&f, &mut buf[..30]) {
                Ok(n) => got.extend_from_slice(&buf[..30 * n]),
                Err(transmomo::Error::BufferTooSmall { .. }) => {
                    refused += 1;
                    assert_eq!(st.frames_in(), t, "{isa}: a refused push takes no frame");
                    let n = st.push(&f, &mut buf).unwrap();
                    got.extend_from_slice(&buf[..30 * n]);
                }
                Err(e) => panic!("{isa}: {e}"),
            }
        }
        assert!(
            st.flush(&mut buf[..30]).is_err(),
            "{isa}: short flush buffer"
        );
        let n = st.flush(&mut buf).unwrap();
        got.extend_from_slice(&buf[..30 * n]);
        assert!(refused > 0);
        assert_eq!(got.len(), 30 * ts);
        let worst = worst_diff(&got, &want, ts);
        assert!(
            worst <= 1e-3,
            "{isa}: stream differs from offline by {worst} px"
        );
    }
}

/// Detector frames with confidences: missing joints are filled with their last confident
/// position, so the stream gives what the offline pipeline gives for the causally filled
/// clip; a joint missing before it was ever seen is refused, and the frame not taken.
#[test]
fn missing_joints_are_filled_causally() {
    let m = model("official_f16");
    let c = Cases::new("official_f16");
    let (src, tgt) = (c.get("p_long_src"), c.get("p_long_tgt"));
    let (ts, tt) = (src.len() / 30, tgt.len() / 30);
    let opts = Options {
        source_height: 1080.0,
        target_height: 720.0,
        units: Units::Source,
        ..Options::default()
    };
    let (body, info) = target_code(&m, &tgt, tt, 720.0);
    // Gaps: joint j is missing in frames where (t * 7 + j * 13) % 17 < 3, never in frame 0;
    // missing coordinates are NaN, as some detectors write.
    let missing = |j: usize, t: usize| t > 0 && (t * 7 + j * 13) % 17 < 3;
    let mut filled = src.clone();
    for j in 0..15 {
        for t in 1..ts {
            if missing(j, t) {
                for k in 0..2 {
                    let r = (2 * j + k) * ts;
                    filled[r + t] = if j == 1 || j == 8 {
                        // The neck and mid-hip: midpoints of the (filled) pairs.
                        let (a, b) = if j == 1 { (2, 5) } else { (9, 12) };
                        0.5 * (filled[(2 * a + k) * ts + t] + filled[(2 * b + k) * ts + t])
                    } else {
                        filled[r + t - 1]
                    };
                }
            }
        }
    }
    // The pairs first: fill the midpoints again now that every other joint is filled.
    for (j, (a, b)) in [(1usize, (2usize, 5usize)), (8, (9, 12))] {
        for t in 1..ts {
            if missing(j, t) {
                for k in 0..2 {
                    filled[(2 * j + k) * ts + t] =
                        0.5 * (filled[(2 * a + k) * ts + t] + filled[(2 * b + k) * ts + t]);
                }
            }
        }
    }
    // The stream's fixed view: the filled clip's own, as offline pools it.
    let view = view_code(&m, &filled, ts, 1080.0);
    let mut want = vec![0f32; 30 * ts];
    let mut ws = vec![0f32; m.pipeline().source_workspace_len(ts, &opts).unwrap()];
    m.pipeline()
        .retarget_pixels_with(&filled, ts, &body, &info, &opts, &mut want, &mut ws)
        .unwrap();
    let latency = m.pipeline().stream_latency().unwrap();
    let mut state = vec![0f32; m.pipeline().stream_state_len().unwrap()];
    let mut st = m
        .pipeline()
        .stream(
            &body,
            &view,
            &info,
            &common::stream_options(&opts),
            &mut state,
        )
        .unwrap();
    let (mut got, mut buf) = (Vec::new(), vec![0f32; 30 * (latency + 16)]);
    for t in 0..ts {
        let mut f = frame(&src, ts, t);
        let conf: [f32; 15] = core::array::from_fn(|j| if missing(j, t) { 0.1 } else { 0.9 });
        for j in (0..15).filter(|&j| missing(j, t)) {
            f[2 * j] = f32::NAN;
            f[2 * j + 1] = f32::NAN;
        }
        let n = st.push_with_confidence(&f, &conf, 0.3, &mut buf).unwrap();
        got.extend_from_slice(&buf[..30 * n]);
    }
    let n = st.flush(&mut buf).unwrap();
    got.extend_from_slice(&buf[..30 * n]);
    assert_eq!(got.len(), 30 * ts);
    let worst = worst_diff(&got, &want, ts);
    assert!(
        worst <= 1e-3,
        "filled stream differs from offline by {worst} px"
    );
    // A limb joint never seen yet: refused, nothing taken; a missing neck is rebuilt.
    let mut st = m
        .pipeline()
        .stream(
            &body,
            &view,
            &info,
            &common::stream_options(&opts),
            &mut state,
        )
        .unwrap();
    let mut conf = [0.9f32; 15];
    conf[4] = 0.0;
    let f = frame(&src, ts, 0);
    let r = st.push_with_confidence(&f, &conf, 0.3, &mut buf);
    assert!(
        matches!(r, Err(transmomo::Error::MissingJoint { joint: 4 })),
        "{r:?}"
    );
    assert_eq!(st.frames_in(), 0);
    conf[4] = 0.9;
    conf[1] = f32::NAN;
    st.push_with_confidence(&f, &conf, 0.3, &mut buf).unwrap();
    assert_eq!(st.frames_in(), 1);
    let mut bad = f;
    bad[6] = f32::NAN;
    assert!(
        st.push_with_confidence(&bad, &[0.9; 15], 0.3, &mut buf)
            .is_err(),
        "NaN confident"
    );
    assert!(
        st.push_with_confidence(&f, &[0.9; 14], 0.3, &mut buf)
            .is_err(),
        "14 confidences"
    );
    assert!(
        st.push_with_confidence(&f, &[0.9; 15], f32::NAN, &mut buf)
            .is_err(),
        "NaN threshold"
    );
    assert_eq!(st.frames_in(), 1);
}

/// Plain and confidence pushes mix: every joint of a plain push counts as seen, so a later
/// detector frame may miss any limb joint, filled with its position in the last plain push;
/// the outputs equal plain pushes of the held clip, bit for bit.
#[test]
fn plain_and_confidence_pushes_mix() {
    let m = model("official_f16");
    let c = Cases::new("official_f16");
    let (src, tgt) = (c.get("p_eq64_src"), c.get("p_eq64_tgt"));
    let opts = Options::default();
    let (body, info) = target_code(&m, &tgt, 64, 512.0);
    let view = view_code(&m, &src, 64, 512.0);
    let so = common::stream_options(&opts);
    let (mut sa, mut sb) = (
        vec![0f32; m.pipeline().stream_state_len().unwrap()],
        vec![0f32; m.pipeline().stream_state_len().unwrap()],
    );
    let mut a = m
        .pipeline()
        .stream(&body, &view, &info, &so, &mut sa)
        .unwrap();
    let mut b = m
        .pipeline()
        .stream(&body, &view, &info, &so, &mut sb)
        .unwrap();
    let mut buf = vec![0f32; 30 * 64];
    let (mut got, mut want) = (Vec::new(), Vec::new());
    let mut held = [0f32; 2];
    for t in 0..64 {
        let mut f = frame(&src, 64, t);
        let wrist_missing = t >= 5 && t % 2 == 1;
        let n = if t < 5 {
            a.push(&f, &mut buf).unwrap()
        } else {
            let mut conf = [1f32; 15];
            if wrist_missing {
                conf[4] = 0.0;
                f[8] = f32::NAN;
                f[9] = f32::NAN;
            }
            a.push_with_confidence(&f, &conf, 0.5, &mut buf).unwrap()
        };
        got.extend_from_slice(&buf[..30 * n]);
        if wrist_missing {
            f[8..10].copy_from_slice(&held);
        } else {
            held.copy_from_slice(&f[8..10]);
        }
        let n = b.push(&f, &mut buf).unwrap();
        want.extend_from_slice(&buf[..30 * n]);
    }
    let n = a.flush(&mut buf).unwrap();
    got.extend_from_slice(&buf[..30 * n]);
    let n = b.flush(&mut buf).unwrap();
    want.extend_from_slice(&buf[..30 * n]);
    assert_eq!(got.len(), 30 * 64);
    assert!(got == want, "mixed pushes differ from the held clip");
}
