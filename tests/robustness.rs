//! Hostile and malformed input: clear errors, never a panic; exact workspace sizes.

mod common;

use common::{fixture, load, model, reading, Cases};
use safetensors::tensor::{Dtype as StDtype, TensorView as StView};
use std::collections::HashMap;
use transmomo::loader::{Dtype, SafeTensors};
use transmomo::pipeline::{Options, Units};
use transmomo::{model::storage_len, Error, Model, Part};

#[test]
fn our_reader_agrees_with_the_safetensors_crate() {
    for name in ["official_f16", "small_f32", "small_bf16", "small_f32_cases"] {
        let bytes = fixture(name);
        let ours = SafeTensors::parse(&bytes).unwrap();
        let theirs = safetensors::SafeTensors::deserialize(&bytes).unwrap();
        assert_eq!(ours.len(), theirs.len());
        for (key, t) in theirs.tensors() {
            let o = ours.require(&key).unwrap();
            assert_eq!(o.shape(), t.shape(), "{key}");
            assert_eq!(o.data, t.data(), "{key}");
            let want = match t.dtype() {
                StDtype::F32 => Dtype::F32,
                StDtype::F16 => Dtype::F16,
                StDtype::BF16 => Dtype::BF16,
                d => panic!("unexpected {d:?}"),
            };
            assert_eq!(o.dtype, want);
        }
    }
}

#[test]
fn truncated_or_corrupted_files_are_errors_not_panics() {
    let bytes = fixture("small_f32");
    let header = u64::from_le_bytes(bytes[..8].try_into().unwrap()) as usize;
    let mut cuts: Vec<usize> = (0..header + 16).collect();
    cuts.extend((header..bytes.len()).step_by(997));
    cuts.push(bytes.len() - 1);
    for cut in cuts {
        let r = storage_len(&bytes[..cut]);
        assert!(r.is_err(), "cut at {cut} accepted");
        assert!(load(&bytes[..cut]).is_err());
    }
    // Overwrite each header byte with characters that break JSON in different ways.
    for pos in 8..8 + header {
        for b in [b'"', b'{', b']', b'9', b'\\', 0xff] {
            let mut c = bytes.clone();
            c[pos] = b;
            let _ = load(&c); // must return, whatever it returns
        }
    }
    // A header length pointing far past the end.
    let mut c = bytes.clone();
    c[..8].copy_from_slice(&u64::MAX.to_le_bytes());
    assert!(matches!(storage_len(&c), Err(Error::InvalidFile(_))));
}

/// Rebuilds a weight file with `edit` applied to its tensors and metadata.
fn rebuild(
    name: &str,
    edit: impl FnOnce(&mut Vec<(String, StDtype, Vec<usize>, Vec<u8>)>, &mut HashMap<String, String>),
) -> Vec<u8> {
    let bytes = fixture(name);
    let st = safetensors::SafeTensors::deserialize(&bytes).unwrap();
    let mut tensors: Vec<_> = st
        .tensors()
        .into_iter()
        .map(|(k, t)| (k, t.dtype(), t.shape().to_vec(), t.data().to_vec()))
        .collect();
    let (_, meta) = safetensors::SafeTensors::read_metadata(&bytes).unwrap();
    let mut meta = meta.metadata().clone().unwrap_or_default();
    edit(&mut tensors, &mut meta);
    let views: Vec<(String, StView)> = tensors
        .iter()
        .map(|(k, d, s, b)| (k.clone(), StView::new(*d, s.clone(), b).unwrap()))
        .collect();
    safetensors::serialize(views, &Some(meta)).unwrap()
}

fn f32_bytes(v: &[f32]) -> Vec<u8> {
    v.iter().flat_map(|x| x.to_le_bytes()).collect()
}

#[test]
fn wrong_tensors_and_metadata_are_named_in_the_error() {
    // Every refusal of the loader is the size query's too (tm_model_storage_size).
    let err = |b: Vec<u8>| {
        let e = load(&b).unwrap_err();
        assert_eq!(storage_len(&b).unwrap_err().to_string(), e.to_string());
        e
    };
    // Missing tensor.
    let e = err(rebuild("small_f32", |t, _| {
        t.retain(|x| x.0 != "decoder.model.7.bias")
    }));
    assert!(
        matches!(e, Error::MissingTensor(n) if n.as_str() == "decoder.model.7.bias"),
        "{e}"
    );
    assert!(matches!(
        err(rebuild("small_f32", |t, _| t.retain(|x| x.0 != "stdpose"))),
        Error::MissingTensor(_)
    ));
    // Bias of the wrong length.
    let e = err(rebuild("small_f32", |t, _| {
        let b = t
            .iter_mut()
            .find(|x| x.0 == "body_encoder.model.5.bias")
            .unwrap();
        b.2 = vec![b.2[0] - 1];
        b.3.truncate(b.3.len() - 4);
    }));
    assert!(
        matches!(e, Error::BadTensor { name, .. } if name.as_str() == "body_encoder.model.5.bias"),
        "{e}"
    );
    // A weight of rank 2, an integer dtype.
    let e = err(rebuild("small_f32", |t, _| {
        let w = t
            .iter_mut()
            .find(|x| x.0 == "view_encoder.model.1.weight")
            .unwrap();
        w.2 = vec![w.2[0], w.2[1] * w.2[2]];
    }));
    assert!(matches!(e, Error::BadTensor { .. }), "{e}");
    let e = err(rebuild("small_f32", |t, _| {
        t.iter_mut().find(|x| x.0 == "meanpose").unwrap().1 = StDtype::I32
    }));
    assert!(matches!(e, Error::BadTensor { .. }), "{e}");
    // Channels that do not chain.
    let e = err(rebuild("small_f32", |t, _| {
        let w = t
            .iter_mut()
            .find(|x| x.0 == "motion_encoder.model.4.weight")
            .unwrap();
        w.2[1] -= 1;
        let n: usize = w.2.iter().product();
        w.3.truncate(4 * n);
    }));
    assert!(matches!(e, Error::BadTensor { .. }), "{e}");
    // Metadata that contradicts the weights or cannot be read.
    let e = err(rebuild("small_f32", |_, m| {
        m.insert("body_encoder.conv_pool".into(), "none".into());
    }));
    assert!(
        matches!(e, Error::BadTensor { .. } | Error::MissingTensor(_)),
        "{e}"
    );
    let e = err(rebuild("small_f32", |_, m| {
        m.insert("motion_encoder.stride".into(), "two".into());
    }));
    assert!(matches!(e, Error::BadMetadata { .. }), "{e}");
    let e = err(rebuild("small_f32", |_, m| {
        m.insert("view_encoder.global_pool".into(), "median".into());
    }));
    assert!(matches!(e, Error::BadMetadata { .. }), "{e}");
    // NaN weights, zero deviations.
    let e = err(rebuild("small_f32", |t, _| {
        let w = t
            .iter_mut()
            .find(|x| x.0 == "decoder.model.2.weight")
            .unwrap();
        w.3[..4].copy_from_slice(&f32::NAN.to_le_bytes());
    }));
    assert!(matches!(e, Error::BadTensor { .. }), "{e}");
    let e = err(rebuild("small_f32", |t, _| {
        t.iter_mut().find(|x| x.0 == "stdpose").unwrap().3 = f32_bytes(&[0.0; 45]);
    }));
    assert!(matches!(e, Error::BadTensor { .. }), "{e}");
    // A negative deviation, infinite statistics, a NaN bias, missing statistics.
    for (name, v) in [
        ("stdpose", -1.0),
        ("meanpose", f32::INFINITY),
        ("decoder.model.7.bias", f32::NAN),
    ] {
        let e = err(rebuild("small_f32", |t, _| {
            t.iter_mut().find(|x| x.0 == name).unwrap().3[..4].copy_from_slice(&v.to_le_bytes());
        }));
        assert!(
            matches!(&e, Error::BadTensor { name: n, .. } if n.as_str() == name),
            "{e}"
        );
    }
    let e = err(rebuild("small_f32", |t, _| t.retain(|x| x.0 != "meanpose")));
    assert!(matches!(e, Error::MissingTensor(_)), "{e}");
    // (15, 2) statistics are expanded to x, x, y.
    let m = load(&rebuild("small_f32", |t, _| {
        let mp = t.iter_mut().find(|x| x.0 == "meanpose").unwrap();
        mp.2 = vec![15, 2];
        mp.3 = f32_bytes(&(0..30).map(|i| i as f32).collect::<Vec<_>>());
    }))
    .unwrap();
    assert_eq!(&m.stats().mean[..6], &[0.0, 0.0, 1.0, 2.0, 2.0, 3.0]);
}

#[test]
fn caller_owned_storage_without_alloc_conveniences() {
    let bytes = fixture("small_f32");
    let n = storage_len(&bytes).unwrap();
    let mut small = vec![0f32; n - 1];
    assert!(matches!(
        Model::load(&bytes, &mut small[..]),
        Err(Error::BufferTooSmall { .. })
    ));
    let mut store = vec![0f32; n];
    let borrowed = Model::load(&bytes, &mut store[..]).unwrap();
    let owned = model("small_f32");
    let c = Cases::new("small_f32");
    let x = c.get("x");
    let mut a = vec![0.0; 3 * 45 * 64];
    let mut b = a.clone();
    let mut ws = vec![0.0; owned.cross_workspace_len(64, 64, 64).unwrap()];
    borrowed.reconstruct3d(&x, 3, 64, &mut a, &mut ws).unwrap();
    owned.reconstruct3d(&x, 3, 64, &mut b, &mut ws).unwrap();
    assert_eq!(a, b);
}

#[test]
fn workspaces_are_exact() {
    let m = model("official_f16");
    let c = Cases::new("official_f16");
    let x = c.get("x");
    let too_small = |r: transmomo::Result<()>| matches!(r, Err(Error::WorkspaceTooSmall { .. }));
    let n = m.encode_workspace_len(Part::Motion, 64).unwrap();
    let mut out = vec![0.0; 3 * 128 * 8];
    assert!(too_small(m.encode_motion(
        &x,
        3,
        64,
        &mut out,
        &mut vec![0.0; n - 1]
    )));
    m.encode_motion(&x, 3, 64, &mut out, &mut vec![0.0; n])
        .unwrap();

    let n = m.encode_workspace_len(Part::Body, 64).unwrap();
    let (mut code, mut seq) = (vec![0.0; 3 * 256], vec![0.0; 3 * 256 * 6]);
    assert!(too_small(m.encode_pooled(
        Part::Body,
        &x,
        3,
        64,
        &mut code,
        &mut seq,
        &mut vec![0.0; n - 1]
    )));
    m.encode_pooled(
        Part::Body,
        &x,
        3,
        64,
        &mut code,
        &mut seq,
        &mut vec![0.0; n],
    )
    .unwrap();

    let n = m.decode_workspace_len(8).unwrap();
    let mut dec = vec![0.0; 3 * 45 * 64];
    let (mo, bo, vo) = (c.get("motion"), c.get("body_code"), c.get("view_code"));
    assert!(too_small(m.decode(
        &mo,
        &bo,
        &vo,
        3,
        8,
        &mut dec,
        &mut vec![0.0; n - 1]
    )));
    m.decode(&mo, &bo, &vo, 3, 8, &mut dec, &mut vec![0.0; n])
        .unwrap();

    let n = m.retarget_workspace_len(64, 40).unwrap();
    let xb = c.get("x_body");
    let mut r = vec![0.0; 3 * 30 * 64];
    assert!(too_small(m.retarget(
        &x,
        &xb,
        3,
        64,
        40,
        &mut r,
        &mut vec![0.0; n - 1]
    )));
    m.retarget(&x, &xb, 3, 64, 40, &mut r, &mut vec![0.0; n])
        .unwrap();

    let opts = Options {
        angles: Some([0.1, 0.0, 0.2]),
        ..Options::default()
    };
    let src = c.get("p_eq64_src");
    let n = m.pipeline().pipeline_workspace_len(64, 64, &opts).unwrap();
    let mut o = vec![0.0; 30 * 64];
    let r = m
        .pipeline()
        .retarget_pixels(&src, 64, &src, 64, &opts, &mut o, &mut vec![0.0; n - 1]);
    assert!(matches!(r, Err(Error::WorkspaceTooSmall { .. })));
    m.pipeline()
        .retarget_pixels(&src, 64, &src, 64, &opts, &mut o, &mut vec![0.0; n])
        .unwrap();
}

#[test]
fn bad_arguments_are_errors() {
    let m = model("official_f16");
    let c = Cases::new("official_f16");
    let x = c.get("x");
    let mut ws = vec![0.0; 1 << 22];
    let mut out = vec![0.0; 3 * 128 * 8];
    // Wrong input length, NaN, zero batch, too-short and invalid lengths.
    assert!(matches!(
        m.encode_motion(&x[1..], 3, 64, &mut out, &mut ws),
        Err(Error::InvalidShape(_))
    ));
    assert!(matches!(
        m.encode_motion(&x, 3, 64, &mut out[1..], &mut ws),
        Err(Error::InvalidShape(_))
    ));
    let mut bad = x.clone();
    bad[100] = f32::INFINITY;
    assert!(matches!(
        m.encode_motion(&bad, 3, 64, &mut out, &mut ws),
        Err(Error::NonFinite(_))
    ));
    assert!(m.encode_motion(&[], 0, 64, &mut [], &mut ws).is_err());
    assert!(matches!(
        m.arch().code_len(Part::Body, 21),
        Err(Error::SequenceTooShort { min: 22, .. })
    ));
    assert!(matches!(
        m.retarget_workspace_len(60, 64),
        Err(Error::InvalidLength { .. })
    ));
    // Pixel pipeline: zero frames, bad heights, NaN angles, NaN pixels, short output.
    let src = c.get("p_eq64_src");
    let mut o = vec![0.0; 30 * 64];
    let opts = Options::default();
    assert!(m.pipeline().plan(0, 64, &opts).is_err());
    let bad_h = Options {
        source_height: 0.0,
        ..opts
    };
    assert!(m
        .pipeline()
        .retarget_pixels(&src, 64, &src, 64, &bad_h, &mut o, &mut ws)
        .is_err());
    let bad_a = Options {
        angles: Some([f64::NAN, 0.0, 0.0]),
        ..opts
    };
    assert!(matches!(
        m.pipeline()
            .retarget_pixels(&src, 64, &src, 64, &bad_a, &mut o, &mut ws),
        Err(Error::NonFinite(_))
    ));
    let mut nan = src.clone();
    nan[5] = f32::NAN;
    assert!(matches!(
        m.pipeline()
            .retarget_pixels(&nan, 64, &src, 64, &opts, &mut o, &mut ws),
        Err(Error::NonFinite(_))
    ));
    assert!(matches!(
        m.pipeline()
            .retarget_pixels(&src, 64, &src, 64, &opts, &mut o[1..], &mut ws),
        Err(Error::InvalidShape(_))
    ));
    let cut = Options {
        official_length: true,
        ..opts
    };
    assert!(matches!(
        m.pipeline().plan(7, 64, &cut),
        Err(Error::SequenceTooShort { .. })
    ));
}

/// A workspace filled with a sentinel NaN payload: after a run, the last element that no
/// longer holds it is the furthest offset the run wrote.
const SENTINEL: u32 = 0x7fc0_5a5a;

fn sentinel_ws(n: usize) -> Vec<f32> {
    vec![f32::from_bits(SENTINEL); n]
}

fn high_water(ws: &[f32]) -> usize {
    ws.iter()
        .rposition(|v| v.to_bits() != SENTINEL)
        .map_or(0, |i| i + 1)
}

/// Every size query is the exact high-water mark of its run: the furthest workspace offset
/// a run writes equals the declared size, for every op, batch and length class (an inflated
/// or a short query fails here).
#[test]
fn workspace_sizes_are_the_runs_high_water_marks() {
    for name in ["official_f16", "small_f32"] {
        let m = model(name);
        let c = Cases::new(name);
        let (x, xb) = (c.get("x"), c.get("x_body"));
        let check = |what: &str, declared: usize, used: usize| {
            assert_eq!(
                used, declared,
                "{name}: {what}: declared {declared}, a run reaches {used}"
            );
        };
        for batch in [1, 3] {
            for part in [Part::Motion, Part::Body, Part::View] {
                let n = m.encode_workspace_len(part, 64).unwrap();
                let mut ws = sentinel_ws(n);
                let cc = m.arch().code_channels(part);
                let l = m.arch().code_len(part, 64).unwrap();
                let (mut code, mut seq) = (vec![0.0; batch * cc], vec![0.0; batch * cc * l]);
                let xs = &x[..batch * 30 * 64];
                match part {
                    Part::Motion => m.encode_motion(xs, batch, 64, &mut seq, &mut ws).unwrap(),
                    Part::Body => m
                        .encode_pooled(Part::Body, xs, batch, 64, &mut code, &mut seq, &mut ws)
                        .unwrap(),
                    Part::View => m
                        .encode_pooled(Part::View, xs, batch, 64, &mut code, &mut seq, &mut ws)
                        .unwrap(),
                    Part::Decoder => unreachable!(),
                }
                check(
                    &format!("encode {part:?} batch {batch}"),
                    n,
                    high_water(&ws),
                );
            }
            let n = m.retarget_workspace_len(64, 40).unwrap();
            let mut ws = sentinel_ws(n);
            let mut r = vec![0.0; batch * 30 * 64];
            m.retarget(
                &x[..batch * 1920],
                &xb[..batch * 1200],
                batch,
                64,
                40,
                &mut r,
                &mut ws,
            )
            .unwrap();
            check(&format!("retarget batch {batch}"), n, high_water(&ws));
            #[cfg(feature = "std")]
            for threads in [1, 2] {
                let n = m
                    .batch()
                    .retarget_threads_workspace_len(64, 40, threads)
                    .unwrap();
                let mut ws = sentinel_ws(n);
                let (s, t) = (&x[..batch * 1920], &xb[..batch * 1200]);
                m.batch()
                    .retarget_threads(s, t, batch, 64, 40, &mut r, &mut ws, threads)
                    .unwrap();
                check(
                    &format!("threads {threads} batch {batch}"),
                    n,
                    high_water(&ws),
                );
                let n = m
                    .batch()
                    .retarget_batch_threads_workspace_len(64, 40, threads, 1)
                    .unwrap();
                let mut ws = sentinel_ws(n);
                m.batch()
                    .retarget_batch_threads(s, t, batch, 64, 40, &mut r, &mut ws, threads, 1)
                    .unwrap();
                // The workspace is one equal slice a thread, and each slice is exact: a
                // thread that ran items reaches its slice's end. Threads take items from a
                // queue as they come free, so on a busy machine one may run them all; a
                // slice is then either untouched or written to its end.
                assert_eq!(n % threads, 0, "{name}: {threads} equal slices");
                let mut ran = 0;
                for (i, slice) in ws.chunks(n / threads).enumerate() {
                    let used = high_water(slice);
                    if used > 0 {
                        ran += 1;
                        check(
                            &format!("batch threads {threads} batch {batch}, thread {i}"),
                            n / threads,
                            used,
                        );
                    }
                }
                assert!(
                    ran >= 1 && ran <= threads.min(batch),
                    "{name}: {ran} threads ran"
                );
            }
            for group in 1..=3 {
                let n = m
                    .batch()
                    .retarget_grouped_workspace_len(64, 40, group)
                    .unwrap();
                let mut ws = sentinel_ws(n);
                m.batch()
                    .retarget_grouped(
                        &x[..batch * 1920],
                        &xb[..batch * 1200],
                        batch,
                        64,
                        40,
                        &mut r,
                        &mut ws,
                        group,
                    )
                    .unwrap();
                // A group larger than the batch leaves its last slots unused: the size is
                // exact for full groups.
                if group <= batch {
                    check(
                        &format!("grouped {group} batch {batch}"),
                        n,
                        high_water(&ws),
                    );
                }
            }
        }
        let src = c.get("p_eq64_src");
        // speeds: 1 one, 2 two (half_speed), 3 chosen among three (adaptive_speed).
        let runs = [None, Some([0.1, 0.0, 0.2])].into_iter().flat_map(|a| {
            [
                (a, false, 1),
                (a, true, 1),
                (a, false, 2),
                (a, true, 2),
                (a, false, 3),
                (a, true, 3),
            ]
        });
        for (angles, ensemble, speeds) in runs {
            for (ts, tt) in [(64, 64), (1, 64), (23, 40), (37, 64), (64, 7), (130, 24)] {
                let opts = Options {
                    angles,
                    reading: reading(ensemble, speeds == 2, speeds),
                    ..Options::default()
                };
                let s = cyc(&src, 64, ts);
                let t = cyc(&src, 64, tt);
                let n = m.pipeline().pipeline_workspace_len(ts, tt, &opts).unwrap();
                let mut ws = sentinel_ws(n);
                let mut o = vec![0.0; 30 * ts];
                m.pipeline()
                    .retarget_pixels(&s, ts, &t, tt, &opts, &mut o, &mut ws)
                    .unwrap();
                check(
                    &format!(
                        "pixels {ts}<-{tt} angles {angles:?} ensemble {ensemble} speeds {speeds}"
                    ),
                    n,
                    high_water(&ws),
                );
                let n = m.pipeline().source_workspace_len(ts, &opts).unwrap();
                let mut body = vec![0.0; m.arch().code_channels(Part::Body)];
                let mut tws = vec![0.0; m.pipeline().target_workspace_len(tt).unwrap()];
                let info = m
                    .pipeline()
                    .encode_target(&t, tt, 512.0, &mut body, &mut tws)
                    .unwrap();
                let mut ws = sentinel_ws(n);
                m.pipeline()
                    .retarget_pixels_with(&s, ts, &body, &info, &opts, &mut o, &mut ws)
                    .unwrap();
                check(
                    &format!(
                        "reused target {ts} angles {angles:?} ensemble {ensemble} speeds {speeds}"
                    ),
                    n,
                    high_water(&ws),
                );
                let n = m.pipeline().target_workspace_len(tt).unwrap();
                let mut ws = sentinel_ws(n);
                m.pipeline()
                    .encode_target(&t, tt, 512.0, &mut body, &mut ws)
                    .unwrap();
                check(&format!("encode target {tt}"), n, high_water(&ws));
            }
        }
    }
}

/// `(15, 2, n)` frames cycled from a `(15, 2, t)` sequence.
fn cyc(x: &[f32], t: usize, n: usize) -> Vec<f32> {
    let mut out = vec![0.0; 30 * n];
    for r in 0..30 {
        for f in 0..n {
            out[r * n + f] = x[r * t + f % t];
        }
    }
    out
}

/// The defects of issue 15, each as a C user found it, from Rust.
#[test]
fn hostile_sizes_counts_and_values_are_errors_not_panics() {
    use transmomo::skeleton;
    let m = model("official_f16");
    let c = Cases::new("official_f16");
    // A group whose workspace size overflows, and the run with it.
    let huge = (1usize << 61) + 1;
    assert!(matches!(
        m.batch().retarget_grouped_workspace_len(64, 64, huge),
        Err(Error::InvalidLength { .. })
    ));
    let (x, xb) = (c.get("x"), c.get("x_body"));
    let mut out = vec![0f32; 3 * 30 * 64];
    let mut ws = vec![0f32; m.batch().retarget_grouped_workspace_len(64, 40, 1).unwrap()];
    assert!(m
        .batch()
        .retarget_grouped(&x, &xb, 3, 64, 40, &mut out, &mut ws, huge)
        .is_err());
    // A batch whose element count wraps.
    let wrap = usize::MAX / 30 + 2;
    assert!(m
        .retarget(&x, &xb, wrap, 64, 40, &mut out, &mut ws)
        .is_err());
    // Zero frames (and radius 0) in the array ops.
    let mut none: [f32; 0] = [];
    assert!(skeleton::median_filter(&[], 2, 0, 0, &mut none).is_err());
    assert!(skeleton::scale_limbs(&[], 2, 0, 1.0, &[1.0; 8], &mut none).is_err());
    let src = c.get("p_eq64_src");
    let mut o = vec![0f32; src.len()];
    let mut scratch = vec![0f32; src.len()];
    assert!(skeleton::limb_norm_robust(&[], 0, &src, 64, 3, 0.9, &mut none, &mut scratch).is_err());
    assert!(skeleton::limb_norm_robust(&src, 64, &[], 0, 3, 0.9, &mut o, &mut scratch).is_err());
    // postprocess refuses NaN/Inf anywhere in its input and in `start`, and zero frames.
    let learn = vec![0.1f32; 45 * 8];
    let mut world = vec![0f32; 45 * 8];
    for dims in [2, 3] {
        let n = 15 * dims * 8;
        for pos in [0, n / 2, n - 1] {
            for bad in [f32::NAN, f32::INFINITY] {
                let mut l = learn[..n].to_vec();
                l[pos] = bad;
                assert!(matches!(
                    skeleton::postprocess(&l, dims, 8, [0.0; 3], 1.0, m.stats(), &mut world[..n]),
                    Err(Error::NonFinite(_))
                ));
            }
        }
        assert!(matches!(
            skeleton::postprocess(
                &learn[..n],
                dims,
                8,
                [f64::NAN, 0.0, 0.0],
                1.0,
                m.stats(),
                &mut world[..n]
            ),
            Err(Error::NonFinite(_))
        ));
        assert!(skeleton::postprocess(&[], dims, 0, [0.0; 3], 1.0, m.stats(), &mut []).is_err());
    }
    // Frame heights outside 1..1e6 pixels, which made non-finite outputs.
    let mut pws = vec![0f32; 1 << 22];
    for (sh, th, units, angles) in [
        (1e-300, 512.0, Units::Official, None),
        (512.0, 1e-300, Units::Official, None),
        (512.0, 1e300, Units::Target, Some([0.1, 0.0, 0.3])),
        (0.5, 512.0, Units::Source, None),
        (2e6, 512.0, Units::Source, None),
    ] {
        let opts = Options {
            source_height: sh,
            target_height: th,
            units,
            angles,
            ..Options::default()
        };
        assert!(
            matches!(
                m.pipeline()
                    .retarget_pixels(&src, 64, &src, 64, &opts, &mut o, &mut pws),
                Err(Error::InvalidArgument(_))
            ),
            "heights {sh} {th} accepted"
        );
    }
}

/// `angles[1]` is ignored, so a NaN there is accepted and changes nothing.
#[test]
fn the_ignored_angle_may_be_anything() {
    let m = model("official_f16");
    let c = Cases::new("official_f16");
    let src = c.get("p_eq64_src");
    let mut ws = vec![0f32; 1 << 22];
    let (mut a, mut b) = (vec![0f32; 30 * 64], vec![0f32; 30 * 64]);
    let o = |y: f64| Options {
        angles: Some([0.3, y, 1.0]),
        ..Options::default()
    };
    m.pipeline()
        .retarget_pixels(&src, 64, &src, 64, &o(0.0), &mut a, &mut ws)
        .unwrap();
    m.pipeline()
        .retarget_pixels(&src, 64, &src, 64, &o(f64::NAN), &mut b, &mut ws)
        .unwrap();
    assert!(a == b);
    let bad = Options {
        angles: Some([f64::NAN, 0.0, 1.0]),
        ..Options::default()
    };
    assert!(m
        .pipeline()
        .retarget_pixels(&src, 64, &src, 64, &bad, &mut a, &mut ws)
        .is_err());
}

/// A tensor whose data offsets disagree with its shape is named in the error.
#[test]
fn a_malformed_tensor_entry_is_named() {
    let bytes = fixture("official_f16");
    let key = b"\"decoder.model.12.weight\"";
    let hlen = u64::from_le_bytes(bytes[..8].try_into().unwrap()) as usize;
    let header = std::str::from_utf8(&bytes[8..8 + hlen])
        .unwrap()
        .to_string();
    let at = header.find(std::str::from_utf8(key).unwrap()).unwrap();
    let shape_at = at
        + header[at..]
            .find("\"shape\":[45,128,7]")
            .expect("shape as written");
    let mut h = header.clone();
    h.replace_range(
        shape_at..shape_at + "\"shape\":[45,128,7]".len(),
        "\"shape\":[45,128,8]",
    );
    let mut c = Vec::new();
    c.extend_from_slice(&(h.len() as u64).to_le_bytes());
    c.extend_from_slice(h.as_bytes());
    c.extend_from_slice(&bytes[8 + hlen..]);
    let e = load_err(&c);
    assert!(matches!(e, Error::InvalidEntry { .. }), "{e:?}");
    assert!(e.to_string().contains("decoder.model.12.weight"), "{e}");
}

fn load_err(bytes: &[u8]) -> Error {
    storage_len(bytes)
        .and_then(|n| Model::load(bytes, vec![0f32; n]).map(|_| ()))
        .unwrap_err()
}

#[test]
fn every_length_from_1_to_130_runs_and_keeps_the_source_length() {
    let m = model("official_f16");
    let c = Cases::new("official_f16");
    let long = c.get("p_long_src"); // (15, 2, 200)
    let prefix = |t: usize| -> Vec<f32> {
        (0..30)
            .flat_map(|r| long[r * 200..r * 200 + t].to_vec())
            .collect()
    };
    for ts in (1..=130).step_by(3) {
        let tt = 1 + (ts * 7) % 90;
        let (s, t) = (prefix(ts), prefix(tt));
        for units in [Units::Official, Units::Target] {
            let opts = Options {
                units,
                angles: (ts % 2 == 0).then_some([0.2, 0.0, 0.7]),
                ..Options::default()
            };
            let mut ws = vec![0.0; m.pipeline().pipeline_workspace_len(ts, tt, &opts).unwrap()];
            let mut o = vec![0.0; 30 * ts];
            assert_eq!(
                m.pipeline()
                    .retarget_pixels(&s, ts, &t, tt, &opts, &mut o, &mut ws)
                    .unwrap(),
                ts
            );
            assert!(o.iter().all(|v| v.is_finite()), "ts {ts} tt {tt}");
        }
    }
}

#[test]
fn batched_runs_equal_item_by_item_runs() {
    let m = model("small_f32");
    let c = Cases::new("small_f32");
    let (x, xb) = (c.get("x"), c.get("x_body"));
    let mut ws = vec![0.0; m.retarget_workspace_len(64, 40).unwrap()];
    let mut all = vec![0.0; 3 * 30 * 64];
    m.retarget(&x, &xb, 3, 64, 40, &mut all, &mut ws).unwrap();
    for i in 0..3 {
        let mut one = vec![0.0; 30 * 64];
        m.retarget(
            &x[i * 1920..][..1920],
            &xb[i * 1200..][..1200],
            1,
            64,
            40,
            &mut one,
            &mut ws,
        )
        .unwrap();
        assert_eq!(&all[i * 1920..][..1920], &one[..]);
    }
}

#[test]
fn an_encoded_target_is_reused_with_identical_results() {
    let m = model("official_f16");
    let c = Cases::new("official_f16");
    let tgt = c.get("p_eq64_tgt");
    let mut body = vec![0.0; m.arch().code_channels(Part::Body)];
    let mut ws = vec![0.0; m.pipeline().target_workspace_len(64).unwrap()];
    let info = m
        .pipeline()
        .encode_target(&tgt, 64, 1080.0, &mut body, &mut ws)
        .unwrap();
    for (key, units, angles) in [
        ("eq64", Units::Target, None),
        ("neq", Units::Source, Some([0.1, 0.0, 0.4])),
        ("short", Units::Official, None),
    ] {
        let src = c.get(&format!("p_{key}_src"));
        let ts = src.len() / 30;
        let opts = Options {
            source_height: 720.0,
            target_height: 1080.0,
            units,
            angles,
            ..Options::default()
        };
        let mut a = vec![0.0; 30 * ts];
        let mut b = a.clone();
        let mut ws = vec![0.0; m.pipeline().source_workspace_len(ts, &opts).unwrap()];
        m.pipeline()
            .retarget_pixels_with(&src, ts, &body, &info, &opts, &mut a, &mut ws)
            .unwrap();
        let mut ws = vec![0.0; m.pipeline().pipeline_workspace_len(ts, 64, &opts).unwrap()];
        m.pipeline()
            .retarget_pixels(&src, ts, &tgt, 64, &opts, &mut b, &mut ws)
            .unwrap();
        assert_eq!(a, b, "{key}");
    }
    let cut = Options {
        official_length: true,
        ..Options::default()
    };
    let mut o = vec![0.0; 30 * 64];
    let r = m
        .pipeline()
        .retarget_pixels_with(&tgt, 64, &body, &info, &cut, &mut o, &mut ws);
    assert!(matches!(r, Err(Error::InvalidArgument(_))));
}

/// The data section as the reference reader requires it: tensors tile it exactly, names are
/// unique, and names with escapes (which this reader does not decode) are refused.
#[test]
fn safetensors_layout_holes_overlaps_duplicates_and_escapes_are_refused() {
    let file = |header: &str, data: usize| {
        let mut b = (header.len() as u64).to_le_bytes().to_vec();
        b.extend_from_slice(header.as_bytes());
        b.extend(std::iter::repeat_n(0u8, data));
        b
    };
    let e = |h: &str, n: usize| {
        SafeTensors::parse(&file(h, n))
            .map(|_| ())
            .unwrap_err()
            .to_string()
    };
    let ok = r#"{"a":{"dtype":"F32","shape":[2],"data_offsets":[0,8]},"b":{"dtype":"F32","shape":[1],"data_offsets":[8,12]}}"#;
    assert!(SafeTensors::parse(&file(ok, 12)).is_ok());
    assert!(e(ok, 16).contains("holes or trailing"), "trailing bytes");
    let hole = r#"{"a":{"dtype":"F32","shape":[2],"data_offsets":[0,8]},"b":{"dtype":"F32","shape":[1],"data_offsets":[12,16]}}"#;
    assert!(e(hole, 16).contains("holes or trailing"), "a hole");
    let overlap = r#"{"a":{"dtype":"F32","shape":[2],"data_offsets":[0,8]},"b":{"dtype":"F32","shape":[2],"data_offsets":[4,12]}}"#;
    assert!(e(overlap, 16).contains("overlaps"), "an overlap");
    let dup = r#"{"a":{"dtype":"F32","shape":[2],"data_offsets":[0,8]},"a":{"dtype":"F32","shape":[1],"data_offsets":[8,12]}}"#;
    assert!(e(dup, 12).contains("twice"), "a duplicate name");
    let esc = r#"{"\u0061":{"dtype":"F32","shape":[2],"data_offsets":[0,8]}}"#;
    assert!(e(esc, 8).contains("escaped"), "an escaped name");
}

/// Finite inputs whose results leave `f32` (a joint near `f32::MAX`, limb scales of 1e300)
/// are refused, not returned as infinities: preprocess, the encoders, the learning-space
/// retarget, limb scaling.
#[test]
fn finite_inputs_too_large_for_f32_are_refused() {
    let m = model("small_f32");
    let c = Cases::new("small_f32");
    let src = c.get("p_eq64_src");
    let mut huge = src.clone();
    huge[3] = 3e38;
    let mut out = vec![0f32; src.len()];
    let unit = transmomo::skeleton::unit_for_height(1.0).unwrap();
    let e = transmomo::skeleton::preprocess(&huge, 64, unit, m.stats(), &mut out).unwrap_err();
    assert!(matches!(e, Error::NonFinite(_)), "{e}");
    let e = transmomo::skeleton::scale_limbs(&src, 2, 64, 1e300, &[1.0; 8], &mut out).unwrap_err();
    assert!(matches!(e, Error::NonFinite(_)), "{e}");
    let all = vec![3e38f32; src.len()];
    let len = m.arch().code_len(Part::Motion, 64).unwrap();
    let mut code = vec![0f32; m.arch().code_channels(Part::Motion) * len];
    let mut ws = vec![0f32; m.encode_workspace_len(Part::Motion, 64).unwrap()];
    let e = m
        .encode_motion(&all, 1, 64, &mut code, &mut ws)
        .unwrap_err();
    assert!(matches!(e, Error::NonFinite(_)), "{e}");
    let mut ws = vec![0f32; m.retarget_workspace_len(64, 64).unwrap()];
    let e = m
        .retarget(&all, &all, 1, 64, 64, &mut out, &mut ws)
        .unwrap_err();
    assert!(matches!(e, Error::NonFinite(_)), "{e}");
}

/// A size query refuses the options its run refuses, so a caller learns it before sizing.
#[test]
fn size_queries_refuse_what_their_runs_refuse() {
    let m = model("small_f32");
    let view = Options {
        angles: Some([0.1, 0.0, 0.2]),
        ..Options::default()
    };
    assert!(m.pipeline().joints3d_workspace_len(64, 64, &view).is_err());
    assert!(m
        .pipeline()
        .source_joints3d_workspace_len(64, &view)
        .is_err());
    assert!(m.pipeline().pipeline_workspace_len(64, 64, &view).is_ok());
    let cut = Options {
        official_length: true,
        ..Options::default()
    };
    assert!(m.pipeline().source_workspace_len(64, &cut).is_err());
    assert!(m
        .pipeline()
        .source_joints3d_workspace_len(64, &cut)
        .is_err());
    assert!(m.pipeline().pipeline_workspace_len(64, 64, &cut).is_ok());
}
