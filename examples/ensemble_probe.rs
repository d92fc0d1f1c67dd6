//! Which test-time members lower the held-out error: one run, the library's four-run
//! ensemble (`Options::ensemble`), that with the target mirrored too, and with the source
//! shifted in time by 4 or by 2, 4, 6 reflected frames in front (the motion encoder's
//! stride-8 phase). Hip-aligned MAE in % of the frame height, as `transmomo eval`, and
//! self-reconstruction (target = source); members are built in pixel space.
//!
//! ```text
//! cargo run --release --example ensemble_probe [MODEL.safetensors] [SET_DIR]
//! ```
//! Measured on the leg-11 model, fixtures/eval (2026-12-23): single 1.127 / 1.193 % H
//! (clean / noisy), ensemble 1.061 / 1.126, + target mirror 1.057 / 1.123, x shifts 0,4
//! 1.045 / 1.109, x shifts 0,2,4,6 (16 runs) 1.035 / 1.097: the shifts buy another 2-3 %
//! for 2-4x more work again, the target's mirror nothing.
use transmomo::pipeline::{Options, Units};
use transmomo::Model;

fn npy(path: &str) -> (Vec<usize>, Vec<f32>) {
    let b = std::fs::read(path).unwrap();
    let h = u16::from_le_bytes([b[8], b[9]]) as usize;
    let head = std::str::from_utf8(&b[10..10 + h]).unwrap();
    let s = head
        .split("'shape': (")
        .nth(1)
        .unwrap()
        .split(')')
        .next()
        .unwrap();
    let shape: Vec<usize> = s
        .split(',')
        .filter(|x| !x.trim().is_empty())
        .map(|x| x.trim().parse().unwrap())
        .collect();
    (
        shape,
        b[10 + h..]
            .chunks_exact(4)
            .map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]]))
            .collect(),
    )
}
const PAIRS: [(usize, usize); 6] = [(2, 5), (3, 6), (4, 7), (9, 12), (10, 13), (11, 14)];
fn partner(j: usize) -> usize {
    PAIRS
        .iter()
        .find_map(|&(a, b)| (a == j).then_some(b).or((b == j).then_some(a)))
        .unwrap_or(j)
}
fn mirror(x: &[f32], n: usize) -> Vec<f32> {
    let mut y = vec![0f32; x.len()];
    for j in 0..15 {
        for c in 0..2 {
            for t in 0..n {
                let v = x[(partner(j) * 2 + c) * n + t];
                y[(j * 2 + c) * n + t] = if c == 0 { 1920.0 - v } else { v };
            }
        }
    }
    y
}
fn rel(x: &[f32], n: usize) -> Vec<f32> {
    let mut y = vec![0f32; x.len()];
    for j in 0..15 {
        for c in 0..2 {
            for t in 0..n {
                y[(j * 2 + c) * n + t] = x[(j * 2 + c) * n + t] - x[(8 * 2 + c) * n + t];
            }
        }
    }
    y
}
/// Source with `s` reflected frames in front (frame s..1 then 0..n), as (15,2,n+s).
fn pre(x: &[f32], n: usize, s: usize) -> Vec<f32> {
    let m = n + s;
    let mut y = vec![0f32; 30 * m];
    for r in 0..30 {
        for t in 0..m {
            let src = s.abs_diff(t);
            y[r * m + t] = x[r * n + src];
        }
    }
    y
}
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let model_path = args
        .get(1)
        .cloned()
        .unwrap_or("models/demo_f16.safetensors".into());
    let set = args.get(2).cloned().unwrap_or("fixtures/eval".into());
    let bytes = std::fs::read(&model_path).unwrap();
    let m = Model::load(
        &bytes,
        vec![0f32; transmomo::model::storage_len(&bytes).unwrap()],
    )
    .unwrap();
    let (shape, clean) = npy(&format!("{set}/clean.npy"));
    let (_, noisy) = npy(&format!("{set}/noisy.npy"));
    let (clips, skels, n) = (shape[0], shape[1], shape[4]);
    let seq = |d: &[f32], a: usize, p: usize| d[(a * skels + p) * 30 * n..][..30 * n].to_vec();
    // one run on (src, tgt): hip-relative output, with options
    let run = |s: &[f32], ts: usize, t: &[f32], ens: bool| -> Vec<f32> {
        let o = Options {
            source_height: 1080.0,
            target_height: 1080.0,
            units: Units::Source,
            reading: if ens {
                "flips".parse().unwrap()
            } else {
                Default::default()
            },
            ..Options::default()
        };
        let mut ws = vec![0f32; m.pipeline().pipeline_workspace_len(ts, n, &o).unwrap()];
        let mut out = vec![0f32; 30 * ts];
        m.pipeline()
            .retarget_pixels(s, ts, t, n, &o, &mut out, &mut ws)
            .unwrap();
        out
    };
    type Member<'a> = Box<dyn Fn(&[f32], &[f32]) -> Vec<f32> + 'a>;
    let variants: Vec<(&str, Member)> = vec![
        ("single", Box::new(|s, t| rel(&run(s, n, t, false), n))),
        ("ens4", Box::new(|s, t| rel(&run(s, n, t, true), n))),
        (
            "ens4+tgt mirror",
            Box::new(|s, t| {
                let a = rel(&run(s, n, t, true), n);
                let mt = mirror(t, n);
                let b = rel(&run(s, n, &mt, true), n);
                a.iter().zip(&b).map(|(x, y)| (x + y) / 2.0).collect()
            }),
        ),
        (
            "ens4 x shifts 0,4",
            Box::new(|s, t| {
                let mut acc = vec![0f32; 30 * n];
                for sh in [0usize, 4] {
                    let e = rel(&run(&pre(s, n, sh), n + sh, t, true), n + sh);
                    for r in 0..30 {
                        for i in 0..n {
                            acc[r * n + i] += e[r * (n + sh) + sh + i] / 2.0;
                        }
                    }
                }
                acc
            }),
        ),
        (
            "ens4 x shifts 0,2,4,6",
            Box::new(|s, t| {
                let mut acc = vec![0f32; 30 * n];
                for sh in [0usize, 2, 4, 6] {
                    let e = rel(&run(&pre(s, n, sh), n + sh, t, true), n + sh);
                    for r in 0..30 {
                        for i in 0..n {
                            acc[r * n + i] += e[r * (n + sh) + sh + i] / 4.0;
                        }
                    }
                }
                acc
            }),
        ),
    ];
    for (name, f) in &variants {
        let mut res = vec![];
        for data in [&clean, &noisy] {
            let (mut sum, mut cnt, mut ssum, mut scnt) = (0f64, 0usize, 0f64, 0usize);
            for a in 0..clips {
                for b in 0..clips {
                    if a == b {
                        continue;
                    }
                    for p in 0..skels {
                        for q in 0..skels {
                            if p == q {
                                continue;
                            }
                            let out = f(&seq(data, a, p), &seq(data, b, q));
                            let gt = rel(&seq(&clean, a, q), n);
                            for (o, g) in out.iter().zip(&gt) {
                                sum += (o - g).abs() as f64;
                                cnt += 1;
                            }
                        }
                    }
                }
            }
            for a in 0..clips {
                for p in 0..skels {
                    let s = seq(data, a, p);
                    let out = f(&s, &s);
                    let gt = rel(&seq(&clean, a, p), n);
                    for (o, g) in out.iter().zip(&gt) {
                        ssum += (o - g).abs() as f64;
                        scnt += 1;
                    }
                }
            }
            res.push(100.0 * sum / cnt as f64 / 1080.0);
            res.push(100.0 * ssum / scnt as f64 / 1080.0);
        }
        println!(
            "{name:24} clean {:.3} self {:.3} | noisy {:.3} self {:.3}",
            res[0], res[1], res[2], res[3]
        );
    }
}
