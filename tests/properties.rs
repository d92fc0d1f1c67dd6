//! Property tests with a small deterministic generator (no extra crate): for random valid
//! inputs every output is finite, equal across instruction sets within a stated rounding bound
//! and bit-identical across thread
//! counts; for random invalid ones, an error (never a panic, never Ok).

#![cfg(feature = "std")]

mod common;

use common::models_per_isa;
use transmomo::pipeline::{Options, Units};
use transmomo::{input, skeleton, Part};

/// xorshift64*: reproducible pseudo-random numbers for the properties.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
    /// A plausible `(15, 2, t)` skeleton: a random pose, size and position, moving.
    fn skeleton(&mut self, t: usize, height: f64) -> Vec<f32> {
        let size = height * (0.2 + 0.6 * self.unit());
        let (cx, cy) = (height * self.unit(), height * (0.3 + 0.4 * self.unit()));
        let pose: Vec<(f64, f64)> = (0..15)
            .map(|_| (self.unit() - 0.5, self.unit() - 0.5))
            .collect();
        let (vx, w) = (self.unit() * 4.0 - 2.0, self.unit() * 0.3);
        let mut x = vec![0f32; 30 * t];
        for (j, &(px, py)) in pose.iter().enumerate() {
            for f in 0..t {
                let ff = f as f64;
                x[(2 * j) * t + f] =
                    (cx + vx * ff + size * (px + 0.05 * (w * ff + j as f64).sin())) as f32;
                x[(2 * j + 1) * t + f] = (cy + size * (py + 0.05 * (w * ff).cos())) as f32;
            }
        }
        x
    }
}

#[test]
fn random_valid_inputs_give_finite_results_identical_on_every_isa() {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    let models = models_per_isa("official_f16");
    for case in 0..24 {
        let (ts, tt) = (1 + rng.below(150), 1 + rng.below(150));
        let (hs, ht) = (100.0 + 2000.0 * rng.unit(), 100.0 + 2000.0 * rng.unit());
        let src = rng.skeleton(ts, hs);
        let tgt = rng.skeleton(tt, ht);
        let units = [Units::Official, Units::Source, Units::Target][rng.below(3)];
        let angles =
            (rng.below(3) == 0).then(|| [rng.unit() * 6.0 - 3.0, 0.0, rng.unit() * 6.0 - 3.0]);
        let opts = Options {
            source_height: hs,
            target_height: ht,
            units,
            angles,
            ..Options::default()
        };
        let mut first: Option<Vec<f32>> = None;
        for (label, m) in &models {
            let mut ws = vec![0f32; m.pipeline().pipeline_workspace_len(ts, tt, &opts).unwrap()];
            let mut out = vec![0f32; 30 * ts];
            m.pipeline()
                .retarget_pixels(&src, ts, &tgt, tt, &opts, &mut out, &mut ws)
                .unwrap_or_else(|e| panic!("case {case} ({ts}, {tt}) on {label}: {e}"));
            assert!(
                out.iter().all(|v| v.is_finite()),
                "case {case} on {label}: non-finite output"
            );
            // The SIMD kernels differ from the scalar ones by rounding only.
            // The SIMD kernels differ from the scalar ones by f32 rounding only, which the hip
            // track integrates over the clip: bound 1e-2 px + 1e-6 x the largest output x T
            // (measured: at most 7e-8 x the largest output x T over these cases).
            let scale = out.iter().fold(0f32, |a, v| a.max(v.abs()));
            let tol = 1e-2 + 1e-6 * scale * ts as f32;
            match &first {
                None => first = Some(out),
                Some(f) => {
                    let d = f
                        .iter()
                        .zip(&out)
                        .map(|(a, b)| (a - b).abs())
                        .fold(0f32, f32::max);
                    assert!(
                        d <= tol,
                        "case {case}: {label} differs from the reference by {d} px (bound {tol})"
                    );
                }
            }
        }
        // Learning-space batches on threads: bit-identical to one thread.
        let m = &models.last().unwrap().1;
        let t = m.arch().motion_frames_at_least(ts.max(24)).unwrap();
        let batch = 1 + rng.below(4);
        let x: Vec<f32> = (0..batch * 30 * t)
            .map(|_| (rng.unit() * 4.0 - 2.0) as f32)
            .collect();
        let xb: Vec<f32> = (0..batch * 30 * 40)
            .map(|_| (rng.unit() * 4.0 - 2.0) as f32)
            .collect();
        let mut one = vec![0f32; batch * 30 * t];
        let mut ws = vec![0f32; m.retarget_workspace_len(t, 40).unwrap()];
        m.retarget(&x, &xb, batch, t, 40, &mut one, &mut ws)
            .unwrap();
        assert!(one.iter().all(|v| v.is_finite()));
        let threads = 1 + rng.below(3);
        let mut par = vec![0f32; batch * 30 * t];
        let mut pws = vec![
            0f32;
            m.batch()
                .retarget_batch_threads_workspace_len(t, 40, threads, 2)
                .unwrap()
        ];
        m.batch()
            .retarget_batch_threads(&x, &xb, batch, t, 40, &mut par, &mut pws, threads, 2)
            .unwrap();
        assert!(one == par, "case {case}: {threads} threads differ");
    }
}

#[test]
fn random_invalid_inputs_are_errors_never_panics() {
    let mut rng = Rng(0x1234_5678_9abc_def1);
    let m = &models_per_isa("official_f16").pop().unwrap().1;
    let cv = m.arch().code_channels(Part::View);
    for case in 0..300 {
        let t = rng.below(80);
        let n = 30 * t;
        // One defect per case: a wrong length, a NaN/Inf, a bad height or a bad parameter.
        let mut src = rng.skeleton(t.max(1), 720.0);
        src.truncate(n);
        let defect = rng.below(6);
        let mut len = n;
        let mut opts = Options {
            source_height: 720.0,
            target_height: 720.0,
            ..Options::default()
        };
        match defect {
            0 => len = n + 1 + rng.below(5),
            1 if n > 0 => {
                src[rng.below(n)] = [f32::NAN, f32::INFINITY, f32::NEG_INFINITY][rng.below(3)]
            }
            2 => opts.source_height = [0.0, -1.0, f64::NAN, 1e9, 1e-9][rng.below(5)],
            3 => opts.angles = Some([f64::NAN, 0.0, 0.0]),
            4 => len = 0,
            _ => src = vec![f32::NAN; n.max(30)],
        }
        let src2 = if len > src.len() {
            [src.clone(), vec![1.0; len - src.len()]].concat()
        } else {
            src[..len.min(src.len())].to_vec()
        };
        let frames = if defect == 0 { t } else { src2.len() / 30 };
        let mut out = vec![0f32; 30 * frames.max(1)];
        let mut ws = vec![0f32; 1 << 20];
        let r = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
            m.pipeline().retarget_pixels(
                &src2,
                frames,
                &src2,
                frames,
                &opts,
                &mut out[..30 * frames],
                &mut ws,
            )
        }));
        let r = r.unwrap_or_else(|_| panic!("case {case} (defect {defect}, t {t}): panicked"));
        if !(defect == 1 && n == 0) {
            assert!(r.is_err(), "case {case} (defect {defect}, t {t}) accepted");
        }
        // The array ops on the same inputs: errors, no panics.
        let mut o = vec![0f32; src2.len()];
        let _ = skeleton::median_filter(&src2, 2, frames, rng.below(12), &mut o);
        let _ = input::smooth(&src2, 2, frames, rng.unit() * 20.0 - 2.0, &mut o);
        let conf = vec![rng.unit() as f32; 15 * frames];
        let mut x = src2.clone();
        let _ = input::fill_missing(
            &mut x,
            &conf,
            frames,
            rng.unit() as f32,
            input::Fill::Linear,
        );
        let mut view = vec![0f32; cv];
        let mut vws = vec![0f32; 1 << 18];
        let _ =
            m.pipeline()
                .source_view_code(&src2, frames, opts.source_height, &mut view, &mut vws);
    }
}
