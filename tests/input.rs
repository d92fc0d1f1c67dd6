//! Detector input: missing-joint filling, temporal smoothing and outlier removal against the
//! numpy reference
//! (tools/gen_input_fixtures.py), and their errors.

mod common;

use common::{assert_close, Cases};
use transmomo::input::{despike, fill_missing, smooth, Fill, DESPIKE_THRESHOLD};
use transmomo::Error;

#[test]
fn filling_matches_the_numpy_reference() {
    let c = Cases::new("input");
    for k in 0..3 {
        let x = c.get(&format!("fill_{k}_x"));
        let conf = c.get(&format!("fill_{k}_conf"));
        let min = c.get(&format!("fill_{k}_min"))[0];
        let frames = conf.len() / 15;
        for (mode, key) in [(Fill::Linear, "linear"), (Fill::Nearest, "nearest")] {
            let mut got = x.clone();
            let report = fill_missing(&mut got, &conf, frames, min, mode).unwrap();
            let want = c.get(&format!("fill_{k}_{key}"));
            assert_close(&got, &want, 1e-4, &format!("fill {k} {key}"));
            let filled: Vec<usize> = c
                .get(&format!("fill_{k}_filled"))
                .iter()
                .map(|&v| v as usize)
                .collect();
            assert_eq!(
                report.filled.to_vec(),
                filled,
                "fill {k}: frames filled per joint"
            );
            if frames > 1 {
                assert_eq!(
                    report.empty_frames, 1,
                    "fill {k}: the fixture's empty frame"
                );
            }
        }
    }
}

#[test]
fn smoothing_matches_the_numpy_reference_and_keeps_linear_motion() {
    let c = Cases::new("input");
    for k in 0..5 {
        let x = c.get(&format!("smooth_{k}_x"));
        let sigma = f64::from(c.get(&format!("smooth_{k}_sigma"))[0]);
        let dims = c.shape(&format!("smooth_{k}_x"))[1];
        let frames = x.len() / (15 * dims);
        let mut out = vec![0f32; x.len()];
        smooth(&x, dims, frames, sigma, &mut out).unwrap();
        assert_close(
            &out,
            &c.get(&format!("smooth_{k}_out")),
            1e-3,
            &format!("smooth {k}"),
        );
    }
    // A constant-velocity track passes unchanged, ends included (no shrinking at the edges).
    let frames = 30;
    let x: Vec<f32> = (0..30 * frames)
        .map(|i| (i / frames) as f32 * 3.0 + 2.5 * (i % frames) as f32)
        .collect();
    let mut out = vec![0f32; x.len()];
    smooth(&x, 2, frames, 2.0, &mut out).unwrap();
    assert_close(&out, &x, 1e-3, "linear track");
}

#[test]
fn despiking_matches_the_numpy_reference() {
    let c = Cases::new("input");
    let mut found = 0;
    for k in 0..9 {
        let x = c.get(&format!("despike_{k}_x"));
        let threshold = c.get(&format!("despike_{k}_threshold"))[0];
        let frames = x.len() / 30;
        let (mut got, mut mask) = (x.clone(), vec![f32::NAN; 15 * frames]);
        let report = despike(&mut got, frames, threshold, &mut mask).unwrap();
        let want = c.get(&format!("despike_{k}_mask"));
        assert_eq!(mask, want, "despike {k}: outliers found");
        let swapped = c.get(&format!("despike_{k}_swapped"));
        assert_eq!(
            report.swapped.map(|n| n as f32).to_vec(),
            swapped,
            "despike {k}: frames swapped back"
        );
        assert_close(
            &got,
            &c.get(&format!("despike_{k}_out")),
            1e-3,
            &format!("despike {k}"),
        );
        for j in 0..15 {
            let zeros = want[j * frames..(j + 1) * frames]
                .iter()
                .filter(|&&v| v == 0.0)
                .count();
            assert_eq!(
                report.filled[j], zeros,
                "despike {k}: joint {j} frames filled"
            );
        }
        found += report.filled.iter().sum::<usize>();
        // Where nothing is to be found, nothing changes.
        if (4..7).contains(&k) {
            assert_eq!(got, x, "despike {k}: nothing to find, nothing changed");
        }
    }
    assert!(found > 20, "the noisy renders hold outliers: {found} found");
    // The swapped walk (case 7: its left side is 150 px right of its right side) comes
    // back with every left joint to the right again, and a second pass finds nothing.
    let (x, out) = (c.get("despike_7_x"), c.get("despike_7_out"));
    let frames = x.len() / 30;
    let right_of =
        |v: &[f32], l: usize, r: usize, t: usize| v[2 * l * frames + t] > v[2 * r * frames + t];
    let pairs = [(5, 2), (6, 3), (7, 4), (12, 9), (13, 10), (14, 11)];
    let flipped = (0..frames)
        .filter(|&t| pairs.iter().any(|&(l, r)| !right_of(&x, l, r, t)))
        .count();
    assert_eq!(
        flipped, 18,
        "the fixture's swapped frames: 5..17 and 20..26"
    );
    for t in 0..frames {
        for &(l, r) in &pairs {
            assert!(
                right_of(&out, l, r, t),
                "frame {t}: joint {l} still left of {r}"
            );
        }
    }
    let mut again = out.clone();
    let mut mask = vec![0f32; 15 * frames];
    let r = despike(&mut again, frames, DESPIKE_THRESHOLD, &mut mask).unwrap();
    assert_eq!(r.swapped, [0, 0], "nothing left to swap back");
}

#[test]
fn despiking_removes_most_outliers_of_the_held_out_renders() {
    // fixtures/eval: the same renders clean and corrupted (jitter of about 7 px, outlier
    // joints 60 px or more away). Despiking must take away most of the error beyond 30 px
    // (numpy: 53 % left on these fast DeepMimic clips, 17 % on the CMU ones), and move the
    // clean renders little (0.4 px on average: fast limbs near turning points).
    let set = |name: &str| common::npy_f32(&format!("fixtures/eval/{name}.npy"));
    let (clean, noisy) = (set("clean"), set("noisy"));
    let frames = 64;
    // Per joint and frame, the distance to the clean render beyond `free` pixels.
    let excess = |x: &[f32], c: &[f32], free: f32| -> f64 {
        (0..15 * frames)
            .map(|i| {
                let (j, t) = (i / frames, i % frames);
                let d = |k: usize| x[(2 * j + k) * frames + t] - c[(2 * j + k) * frames + t];
                f64::from((d(0).hypot(d(1)) - free).max(0.0))
            })
            .sum()
    };
    let (mut before, mut after, mut moved) = (0f64, 0f64, 0f64);
    let mut mask = vec![0f32; 15 * frames];
    for (c, n) in clean
        .chunks_exact(30 * frames)
        .zip(noisy.chunks_exact(30 * frames))
    {
        let mut x = n.to_vec();
        despike(&mut x, frames, DESPIKE_THRESHOLD, &mut mask).unwrap();
        let mut y = c.to_vec();
        despike(&mut y, frames, DESPIKE_THRESHOLD, &mut mask).unwrap();
        before += excess(n, c, 30.0);
        after += excess(&x, c, 30.0);
        moved += excess(&y, c, 0.0);
    }
    let moved = moved / (clean.len() / 2) as f64;
    assert!(
        after < 0.6 * before,
        "error beyond 30 px: {before:.0} -> {after:.0}"
    );
    assert!(moved < 1.0, "clean joints moved {moved:.2} px on average");
}

#[test]
fn bad_detector_input_gets_clear_errors() {
    let frames = 5;
    let mut x = vec![1f32; 30 * frames];
    let mut conf = vec![1f32; 15 * frames];
    // A joint never confident is named, not guessed.
    for t in 0..frames {
        conf[4 * frames + t] = 0.0;
    }
    let e = fill_missing(&mut x, &conf, frames, 0.5, Fill::Linear).unwrap_err();
    assert_eq!(e, Error::MissingJoint { joint: 4 });
    assert!(e.to_string().contains("RWrist"), "{e}");
    // Neck and mid-hip are rebuilt from their pairs, so they may be missing throughout.
    let mut conf = vec![1f32; 15 * frames];
    for t in 0..frames {
        conf[frames + t] = 0.0;
        conf[8 * frames + t] = 0.0;
    }
    let r = fill_missing(&mut x, &conf, frames, 0.5, Fill::Linear).unwrap();
    assert_eq!((r.filled[1], r.filled[8]), (frames, frames));
    // A confident NaN, zero frames, wrong lengths, a NaN threshold.
    let mut bad = vec![1f32; 30 * frames];
    bad[3] = f32::NAN;
    let ones = vec![1f32; 15 * frames];
    assert!(matches!(
        fill_missing(&mut bad, &ones, frames, 0.5, Fill::Linear),
        Err(Error::NonFinite(_))
    ));
    assert!(fill_missing(&mut [], &[], 0, 0.5, Fill::Linear).is_err());
    assert!(matches!(
        fill_missing(&mut x[1..], &ones, frames, 0.5, Fill::Linear),
        Err(Error::InvalidShape(_))
    ));
    assert!(fill_missing(&mut x, &ones, frames, f32::NAN, Fill::Linear).is_err());
    // Smoothing: sigma out of range, NaN input, bad dims, zero frames.
    let mut out = vec![0f32; 30 * frames];
    for s in [-1.0, 17.0, f64::NAN] {
        assert!(smooth(&x, 2, frames, s, &mut out).is_err(), "sigma {s}");
    }
    assert!(matches!(
        smooth(&bad, 2, frames, 2.0, &mut out),
        Err(Error::NonFinite(_))
    ));
    assert!(smooth(&x, 4, frames, 2.0, &mut out).is_err());
    assert!(smooth(&[], 2, 0, 2.0, &mut []).is_err());
    // Despiking: a bad threshold, NaN input, short buffers, zero frames.
    let mut mask = vec![0f32; 15 * frames];
    for th in [0.0, -0.1, f32::NAN, f32::INFINITY] {
        assert!(
            despike(&mut x, frames, th, &mut mask).is_err(),
            "threshold {th}"
        );
    }
    assert!(matches!(
        despike(&mut bad, frames, 0.12, &mut mask),
        Err(Error::NonFinite(_))
    ));
    assert!(matches!(
        despike(&mut x, frames, 0.12, &mut mask[1..]),
        Err(Error::InvalidShape(_))
    ));
    assert!(despike(&mut x[1..], frames, 0.12, &mut mask).is_err());
    assert!(despike(&mut [], 0, 0.12, &mut []).is_err());
}
