//! Latency of each stage and of the full retarget (motion and view encoders on the
//! source, body encoder on the target, decoder), official widths, one thread.
//!
//! `cargo bench` for the numbers; CI runs each once with `cargo test --benches`.
//! Groups: `layer/*` (each conv layer alone at T = 64, on the packed kernels),
//! `stage/*` (each encoder and the decoder) and `retarget/*` for T in
//! {24, 64, 128, 512, 2048}, f32 and f16 weight files, the retarget at batch 1 and at
//! batch 64 (T = 64; item by item and grouped), `retarget_reuse/*`, the engine case
//! where the target's body code is computed once, and `pipeline/*`, the pixel pipeline
//! under each option set of `retarget` (one run to its default).

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use safetensors::tensor::{Dtype, TensorView};
use std::hint::black_box;
use transmomo::pipeline::Options;
use transmomo::{Model, Part};

fn fixture(name: &str) -> Vec<u8> {
    std::fs::read(format!(
        "{}/fixtures/{name}.safetensors",
        env!("CARGO_MANIFEST_DIR")
    ))
    .unwrap()
}

/// The official-width fixture re-written with F32 weights (same numbers, 2x the bytes).
fn as_f32(bytes: &[u8]) -> Vec<u8> {
    let st = safetensors::SafeTensors::deserialize(bytes).unwrap();
    let tensors: Vec<(String, Vec<usize>, Vec<u8>)> = st
        .tensors()
        .into_iter()
        .map(|(k, t)| {
            let data: Vec<u8> = match t.dtype() {
                Dtype::F16 => t
                    .data()
                    .chunks_exact(2)
                    .flat_map(|c| {
                        half::f16::from_le_bytes([c[0], c[1]])
                            .to_f32()
                            .to_le_bytes()
                    })
                    .collect(),
                _ => t.data().to_vec(),
            };
            (k, t.shape().to_vec(), data)
        })
        .collect();
    let views: Vec<(String, TensorView)> = tensors
        .iter()
        .map(|(k, s, d)| {
            (
                k.clone(),
                TensorView::new(Dtype::F32, s.clone(), d).unwrap(),
            )
        })
        .collect();
    safetensors::serialize(views, &None).unwrap()
}

fn load(bytes: &[u8]) -> Model<Vec<f32>> {
    Model::from_safetensors(bytes).unwrap()
}

/// `n` plausible values in [-1, 1).
fn values(n: usize) -> Vec<f32> {
    (0..n)
        .map(|i| ((i * 7919) % 1000) as f32 / 500.0 - 1.0)
        .collect()
}

/// A learning-space batch `(batch, 30, frames)`.
fn input(batch: usize, frames: usize) -> Vec<f32> {
    values(batch * 30 * frames)
}

/// Multiply-adds of one retarget (three encoders and the decoder, as the peers compute it).
fn macs(m: &Model<Vec<f32>>, frames: usize) -> u64 {
    let a = m.arch();
    let mut total = 0u64;
    for (net, t) in [(&a.motion, frames), (&a.body, frames), (&a.view, frames)] {
        let mut len = t;
        for l in net.layers() {
            let out = (len + 2 * l.pad - l.k) / l.stride + 1;
            total += (l.cout * l.cin * l.k * out) as u64;
            len = if net.pool.is_some() { out / 2 } else { out };
        }
    }
    let mut len = m.arch().code_len(Part::Motion, frames).unwrap();
    for l in a.decoder.layers() {
        len *= 2;
        total += (l.cout * l.cin * l.k * len) as u64;
    }
    total
}

/// The official-width fixture in both weight formats.
fn models() -> [(&'static str, Model<Vec<f32>>); 2] {
    let f16 = fixture("official_f16");
    [("f16", load(&f16)), ("f32", load(&as_f32(&f16)))]
}

const FRAMES: [usize; 5] = [24, 64, 128, 512, 2048];

fn stages(c: &mut Criterion) {
    let mut g = c.benchmark_group("stage");
    for (dtype, m) in &models() {
        for t in FRAMES {
            let x = input(1, t);
            for part in [Part::Motion, Part::Body, Part::View] {
                let mut ws = vec![0f32; m.encode_workspace_len(part, t).unwrap()];
                let ch = m.arch().code_channels(part);
                let len = m.arch().code_len(part, t).unwrap();
                let mut seq = vec![0f32; ch * len];
                let mut code = vec![0f32; ch];
                g.bench_function(format!("{dtype}/{}/T{t}", part.prefix()), |b| {
                    b.iter(|| match part {
                        Part::Motion => m
                            .encode_motion(black_box(&x), 1, t, &mut seq, &mut ws)
                            .unwrap(),
                        _ => m
                            .encode_pooled(part, black_box(&x), 1, t, &mut code, &mut seq, &mut ws)
                            .unwrap(),
                    })
                });
            }
            let lm = m.arch().code_len(Part::Motion, t).unwrap();
            let motion = vec![0.1f32; m.arch().code_channels(Part::Motion) * lm];
            let body = vec![0.2f32; m.arch().code_channels(Part::Body)];
            let view = vec![0.3f32; m.arch().code_channels(Part::View)];
            let mut out = vec![0f32; 45 * t];
            let mut ws = vec![0f32; m.decode_workspace_len(lm).unwrap()];
            g.bench_function(format!("{dtype}/decoder/T{t}"), |b| {
                b.iter(|| {
                    m.decode(black_box(&motion), &body, &view, 1, lm, &mut out, &mut ws)
                        .unwrap()
                })
            });
        }
    }
    g.finish();
}

/// Each conv layer of the official network at T = 64 alone, on the packed kernels (F16 and
/// F32 weights; the decoder's first layer on its 128 convolved channels). Its weights stay
/// cached between iterations, so this is the kernel's own speed on that shape (and F32
/// against F16 the cost of widening the weights in registers).
fn layers(c: &mut Criterion) {
    use transmomo::kernels::packed::{self, Isa, Items, WFormat, NB};
    use transmomo::kernels::{conv_out_len, ConvShape, UpTaps};
    let isa = Isa::best();
    let mut g = c.benchmark_group("layer");
    // (name, cin, cout, k, stride, pad, input length, upsampled)
    let shapes = [
        ("motion0", 30, 64, 8, 2, 3, 64, false),
        ("motion1", 64, 128, 8, 2, 3, 32, false),
        ("motion2", 128, 128, 8, 2, 3, 16, false),
        ("body0", 28, 64, 7, 1, 2, 64, false),
        ("body1", 64, 128, 7, 1, 2, 31, false),
        ("body2", 128, 256, 7, 1, 2, 14, false),
        ("view1", 64, 32, 7, 1, 2, 31, false),
        ("decoder0", 128, 256, 7, 1, 3, 8, true),
        ("decoder1", 256, 128, 7, 1, 3, 16, true),
        ("decoder2", 128, 45, 7, 1, 3, 32, true),
    ];
    for ((name, cin, cout, k, stride, pad, len, up), fmt) in shapes
        .into_iter()
        .flat_map(|s| [(s, WFormat::F16), (s, WFormat::F32)])
    {
        let len_out = if up {
            2 * len
        } else {
            conv_out_len(len, k, stride, pad).unwrap()
        };
        let s = ConvShape {
            cin,
            cout,
            k,
            stride,
            pad,
            len,
            len_out,
        };
        let x = &values(cin * len)[..];
        let taps = UpTaps::new(k, pad).unwrap();
        // As the model lays them out: an f32 upsampling layer stores its merged taps summed.
        let total = if up {
            packed::up_taps_total(&taps, k, fmt)
        } else {
            k
        };
        let groups = packed::premerged(&taps, k, total);
        let mut p = vec![0f32; fmt.slots(packed::packed_len(cout, cin, total))];
        let w = |o: usize, i: usize, j: usize| ((o * 31 + i * 7 + j) % 101) as f32 / 512.0 - 0.1;
        let wt = |o: usize, i: usize, j: usize| packed::packed_tap(&groups, k, j, |q| w(o, i, q));
        packed::pack(cout, cin, total, fmt, wt, &mut p);
        let bias = vec![0.01f32; cout.div_ceil(NB) * NB];
        let mut y = vec![0f32; cout * len_out];
        let blocks = 0..cout.div_ceil(NB);
        g.throughput(Throughput::Elements(
            (cin * cout * if up { 4 } else { k } * len_out) as u64,
        ));
        let f = if fmt == WFormat::F16 { "f16" } else { "f32" };
        g.bench_function(format!("{name}/{f}/T64"), |b| {
            b.iter(|| {
                if up {
                    packed::conv1d_up2(
                        isa,
                        &s,
                        &taps,
                        total,
                        Items::ONE,
                        black_box(x),
                        &p,
                        fmt,
                        &bias,
                        Some(0.2),
                        blocks.clone(),
                        cin,
                        &mut y,
                    )
                } else {
                    packed::conv1d(
                        isa,
                        &s,
                        Items::ONE,
                        black_box(x),
                        &p,
                        fmt,
                        &bias,
                        Some(0.2),
                        blocks.clone(),
                        &mut y,
                    )
                }
            })
        });
    }
    g.finish();
}

fn retarget(c: &mut Criterion) {
    let mut g = c.benchmark_group("retarget");
    for (dtype, m) in &models() {
        for (t, batch) in FRAMES.map(|t| (t, 1)).into_iter().chain([(64, 64)]) {
            let (src, tgt) = (input(batch, t), input(batch, t));
            let mut out = vec![0f32; batch * 30 * t];
            let mut ws = vec![0f32; m.retarget_workspace_len(t, t).unwrap()];
            g.throughput(Throughput::Elements(macs(m, t) * batch as u64));
            g.bench_function(BenchmarkId::new(format!("{dtype}/b{batch}"), t), |b| {
                b.iter(|| {
                    m.retarget(
                        black_box(&src),
                        black_box(&tgt),
                        batch,
                        t,
                        t,
                        &mut out,
                        &mut ws,
                    )
                    .unwrap()
                })
            });
            if batch > 1 {
                // Items in groups of 16 through each layer: each weight streamed per group.
                let group = 16;
                let mut ws = vec![
                    0f32;
                    m.batch()
                        .retarget_grouped_workspace_len(t, t, group)
                        .unwrap()
                ];
                let id = BenchmarkId::new(format!("{dtype}/b{batch}_grouped{group}"), t);
                g.bench_function(id, |b| {
                    b.iter(|| {
                        m.batch()
                            .retarget_grouped(
                                black_box(&src),
                                black_box(&tgt),
                                batch,
                                t,
                                t,
                                &mut out,
                                &mut ws,
                                group,
                            )
                            .unwrap()
                    })
                });
            }
        }
    }
    g.finish();
}

fn retarget_reuse(c: &mut Criterion) {
    let m = load(&fixture("official_f16"));
    let mut g = c.benchmark_group("retarget_reuse");
    for t in FRAMES {
        // Raw pixel sequences: a plausible skeleton moving a little each frame.
        let raw: Vec<f32> = (0..30 * t)
            .map(|i| 300.0 + ((i / t) * 37 % 200) as f32 + (i % t) as f32 * 0.5)
            .collect();
        let opts = Options::default();
        let mut body = vec![0f32; m.arch().code_channels(Part::Body)];
        let mut ws = vec![
            0f32;
            m.pipeline()
                .target_workspace_len(t)
                .unwrap()
                .max(m.pipeline().source_workspace_len(t, &opts).unwrap())
        ];
        let info = m
            .pipeline()
            .encode_target(&raw, t, 512.0, &mut body, &mut ws)
            .unwrap();
        let mut out = vec![0f32; 30 * t];
        g.bench_function(BenchmarkId::from_parameter(t), |b| {
            b.iter(|| {
                m.pipeline()
                    .retarget_pixels_with(
                        black_box(&raw),
                        t,
                        &body,
                        &info,
                        &opts,
                        &mut out,
                        &mut ws,
                    )
                    .unwrap()
            })
        });
    }
    g.finish();
}

/// The pixel pipeline at T = 64 (the example's frames) under the options the README
/// compares: one run (`--single`, the official numbers), held edges, the 4-run ensemble with
/// held edges, that at two speeds too, and that at speeds chosen among three (`retarget`'s
/// default, inputs already despiked).
fn pipeline(c: &mut Criterion) {
    let m = load(&fixture("official_f16"));
    let mut g = c.benchmark_group("pipeline");
    let t = 64;
    let raw: Vec<f32> = (0..30 * t)
        .map(|i| 300.0 + ((i / t) * 37 % 200) as f32 + 20.0 * ((i % t) as f32 * 0.1).sin())
        .collect();
    // Criterion's ids (kept from before the readings had names), and the readings.
    for (name, reading) in [
        ("single", "plain"),
        ("held_edges", "held-edges"),
        ("ensemble_held", "flips+held-edges"),
        ("two_speeds", "flips+held-edges+two-speeds"),
        ("default", "recommended"),
    ] {
        let opts = Options {
            reading: reading.parse().unwrap(),
            ..Options::default()
        };
        let mut ws = vec![0f32; m.pipeline().pipeline_workspace_len(t, t, &opts).unwrap()];
        let mut out = vec![0f32; 30 * t];
        g.bench_function(BenchmarkId::new(name, t), |b| {
            b.iter(|| {
                m.pipeline()
                    .retarget_pixels(black_box(&raw), t, &raw, t, &opts, &mut out, &mut ws)
                    .unwrap()
            })
        });
    }
    g.finish();
}

/// Live retargeting: the amortised cost of one pushed frame in exact mode (256 frames
/// pushed, then flushed, per iteration; throughput in frames), one push in the steady state
/// of a long session, beside what a naive plug-in would do per frame (re-run the last 64
/// frames through `retarget_pixels_with`).
/// A live session's inputs: a 256-frame synthetic clip `(15, 2, 256)`, its frames one by
/// one, the body code and target info it encodes to, its view code.
struct Live {
    t: usize,
    raw: Vec<f32>,
    frames: Vec<[f32; 30]>,
    body: Vec<f32>,
    info: transmomo::pipeline::TargetInfo,
    view: Vec<f32>,
}

fn live<S: AsRef<[f32]>>(m: &Model<S>) -> Live {
    let t = 256;
    let raw: Vec<f32> = (0..30 * t)
        .map(|i| 300.0 + ((i / t) * 37 % 200) as f32 + 20.0 * ((i % t) as f32 * 0.1).sin())
        .collect();
    let mut body = vec![0f32; m.arch().code_channels(Part::Body)];
    let mut view = vec![0f32; m.arch().code_channels(Part::View)];
    let mut ws = vec![
        0f32;
        m.pipeline()
            .target_workspace_len(t)
            .unwrap()
            .max(m.pipeline().source_view_workspace_len(t).unwrap())
    ];
    let info = m
        .pipeline()
        .encode_target(&raw, t, 512.0, &mut body, &mut ws)
        .unwrap();
    m.pipeline()
        .source_view_code(&raw, t, 512.0, &mut view, &mut ws)
        .unwrap();
    let frames = (0..t)
        .map(|f| core::array::from_fn(|i| raw[i * t + f]))
        .collect();
    Live {
        t,
        raw,
        frames,
        body,
        info,
        view,
    }
}

fn stream(c: &mut Criterion) {
    let m = load(&fixture("official_f16"));
    let Live {
        t,
        raw,
        frames,
        body,
        info,
        view,
    } = live(&m);
    let opts = Options::default();
    let mut state = vec![0f32; m.pipeline().stream_state_len().unwrap()];
    let mut out = vec![0f32; 30 * 128];
    let mut g = c.benchmark_group("stream");
    g.throughput(Throughput::Elements(t as u64));
    g.bench_function("exact/256 frames", |b| {
        b.iter(|| {
            let mut s = m
                .pipeline()
                .stream(
                    &body,
                    &view,
                    &info,
                    &transmomo::stream::StreamOptions::default(),
                    &mut state,
                )
                .unwrap();
            for f in &frames {
                black_box(s.push(black_box(f), &mut out).unwrap());
            }
            s.flush(&mut out).unwrap()
        })
    });
    // The steady state of a long live session: one stream, pushed frame after frame (the
    // clip played forth and back), never flushed; the f16 file, and the same weights as F32
    // (no widening in the kernels).
    g.throughput(Throughput::Elements(1));
    for (dtype, m) in &models() {
        let mut live_state = vec![0f32; m.pipeline().stream_state_len().unwrap()];
        let mut s = m
            .pipeline()
            .stream(
                &body,
                &view,
                &info,
                &transmomo::stream::StreamOptions::default(),
                &mut live_state,
            )
            .unwrap();
        let mut k = 0usize;
        g.bench_function(format!("exact/one push, steady state, {dtype}"), |b| {
            b.iter(|| {
                let f = k % (2 * t - 2);
                let f = if f < t { f } else { 2 * t - 2 - f };
                k += 1;
                s.push(black_box(&frames[f]), &mut out).unwrap()
            })
        });
    }
    g.throughput(Throughput::Elements(t as u64));
    let mut prov = vec![0f32; 30 * 128];
    g.bench_function(
        "low-latency/256 frames, a lag-8 preview after each push",
        |b| {
            b.iter(|| {
                let mut s = m
                    .pipeline()
                    .stream(
                        &body,
                        &view,
                        &info,
                        &transmomo::stream::StreamOptions::default(),
                        &mut state,
                    )
                    .unwrap();
                for f in &frames {
                    black_box(s.push(black_box(f), &mut out).unwrap());
                    black_box(s.provisional(8, &mut prov).unwrap());
                }
                s.flush(&mut out).unwrap()
            })
        },
    );
    let window: Vec<f32> = (0..30)
        .flat_map(|r| raw[r * t..r * t + 64].to_vec())
        .collect();
    let mut wout = vec![0f32; 30 * 64];
    let mut ws = vec![0f32; m.pipeline().source_workspace_len(64, &opts).unwrap()];
    g.throughput(Throughput::Elements(1));
    g.bench_function("naive/64-frame window per frame", |b| {
        b.iter(|| {
            m.pipeline()
                .retarget_pixels_with(
                    black_box(&window),
                    64,
                    &body,
                    &info,
                    &opts,
                    &mut wout,
                    &mut ws,
                )
                .unwrap()
        })
    });
    g.finish();
}

/// Both cores: a batch of 64 at T = 64 in pieces that threads take (`retarget_batch_threads`,
/// groups of 16), and one long clip cut in time (`retarget_threads`), each on 1 and 2
/// threads (the f16 file).
fn threads(c: &mut Criterion) {
    let m = load(&fixture("official_f16"));
    let mut g = c.benchmark_group("threads");
    let (src, tgt) = (input(64, 64), input(64, 64));
    let mut out = vec![0f32; 64 * 30 * 64];
    for n in [1, 2] {
        let group = 16;
        let len = m
            .batch()
            .retarget_batch_threads_workspace_len(64, 64, n, group)
            .unwrap();
        let mut ws = vec![0f32; len];
        g.throughput(Throughput::Elements(macs(&m, 64) * 64));
        g.bench_function(format!("b64/T64/{n} threads"), |b| {
            b.iter(|| {
                m.batch()
                    .retarget_batch_threads(
                        black_box(&src),
                        black_box(&tgt),
                        64,
                        64,
                        64,
                        &mut out,
                        &mut ws,
                        n,
                        group,
                    )
                    .unwrap()
            })
        });
    }
    for t in [512, 2048] {
        let (src, tgt) = (input(1, t), input(1, t));
        let mut out = vec![0f32; 30 * t];
        for n in [1, 2] {
            let mut ws = vec![0f32; m.batch().retarget_threads_workspace_len(t, t, n).unwrap()];
            g.throughput(Throughput::Elements(macs(&m, t)));
            g.bench_function(format!("b1/T{t}/{n} threads"), |b| {
                b.iter(|| {
                    m.batch()
                        .retarget_threads(
                            black_box(&src),
                            black_box(&tgt),
                            1,
                            t,
                            t,
                            &mut out,
                            &mut ws,
                            n,
                        )
                        .unwrap()
                })
            });
        }
    }
    g.finish();
}

/// Many characters live: one push of a whole group in the steady state (throughput in
/// member-frames), N = 1, 4, 16, 64, for independent members (each its own source frame)
/// and for one shared source, beside N separate streams pushed one after another.
fn stream_group(c: &mut Criterion) {
    use transmomo::stream::{MemberSlot, StreamOptions};
    let m = load(&fixture("official_f16"));
    let Live {
        t,
        frames,
        body,
        info,
        view,
        ..
    } = live(&m);
    // Frame `k` of a clip played forth and back, member `i` `7 i` frames behind.
    let at = |k: usize, i: usize| {
        let f = (k + 7 * i) % (2 * t - 2);
        &frames[if f < t { f } else { 2 * t - 2 - f }]
    };
    let opts = StreamOptions::default();
    let stride = 30 * 64;
    let mut g = c.benchmark_group("stream_group");
    for n in [1usize, 4, 16, 64] {
        g.throughput(Throughput::Elements(n as u64));
        let mut outs = vec![0f32; stride * n];
        let mut counts = vec![0usize; n];
        for shared in [false, true] {
            let mut slots = vec![MemberSlot::EMPTY; n];
            let mut state = vec![0f32; m.pipeline().stream_group_state_len(n, shared).unwrap()];
            let mut grp = if shared {
                m.pipeline()
                    .stream_group_shared(&mut slots, &mut state, 512.0)
                    .unwrap()
            } else {
                m.pipeline().stream_group(&mut slots, &mut state).unwrap()
            };
            for i in 0..n {
                grp.join(i, &body, &view, &info, &opts, false).unwrap();
            }
            let mut input = vec![0f32; 30 * n];
            let mut k = 0usize;
            let name = if shared {
                "shared source"
            } else {
                "independent"
            };
            g.bench_function(BenchmarkId::new(name, n), |b| {
                b.iter(|| {
                    if shared {
                        input[..30].copy_from_slice(at(k, 0));
                        grp.push(black_box(&input[..30]), &mut outs, stride, &mut counts)
                            .unwrap();
                    } else {
                        for i in 0..n {
                            input[30 * i..][..30].copy_from_slice(at(k, i));
                        }
                        grp.push(black_box(&input), &mut outs, stride, &mut counts)
                            .unwrap();
                    }
                    k += 1;
                })
            });
        }
        let mut states: Vec<Vec<f32>> = (0..n)
            .map(|_| vec![0f32; m.pipeline().stream_state_len().unwrap()])
            .collect();
        let mut streams: Vec<_> = states
            .iter_mut()
            .map(|st| m.pipeline().stream(&body, &view, &info, &opts, st).unwrap())
            .collect();
        let mut k = 0usize;
        g.bench_function(BenchmarkId::new("separate streams", n), |b| {
            b.iter(|| {
                for (i, s) in streams.iter_mut().enumerate() {
                    black_box(s.push(black_box(at(k, i)), &mut outs[..stride]).unwrap());
                }
                k += 1;
            })
        });
    }
    g.finish();
    // Offline: one source (64 frames) onto 16 encoded targets (the same body 16 times), the
    // encoders once, beside 16 runs onto the same encoded target.
    let opts = Options::default();
    let src: Vec<f32> = (0..30)
        .flat_map(|r| frames.iter().take(64).map(move |f| f[r]))
        .collect();
    let list: Vec<(&[f32], &transmomo::pipeline::TargetInfo)> =
        (0..16).map(|_| (&body[..], &info)).collect();
    let mut ws = vec![0f32; m.pipeline().source_workspace_len(64, &opts).unwrap()];
    let mut out = vec![0f32; 16 * 30 * 64];
    let mut g = c.benchmark_group("retarget_many");
    g.bench_function("one source onto 16 targets", |b| {
        b.iter(|| {
            m.pipeline()
                .retarget_pixels_many(black_box(&src), 64, &list, &opts, &mut out, &mut ws)
                .unwrap()
        })
    });
    g.bench_function("16 separate retargets", |b| {
        b.iter(|| {
            for o in out.chunks_exact_mut(30 * 64) {
                m.pipeline()
                    .retarget_pixels_with(black_box(&src), 64, &body, &info, &opts, o, &mut ws)
                    .unwrap();
            }
        })
    });
    g.finish();
}

criterion_group!(
    benches,
    stages,
    layers,
    retarget,
    retarget_reuse,
    pipeline,
    stream,
    stream_group,
    threads
);
criterion_main!(benches);
