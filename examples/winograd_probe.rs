//! Would Winograd minimal filtering speed up the body encoder's stride-1, 7-tap convs?
//!
//! `cargo run --release --example winograd_probe` times, per layer shape, the packed direct
//! conv the library runs against the multiply-adds of F(2,7) Winograd (8 multiplies per
//! output pair instead of 14) done as 8 one-tap convs on the same microkernels, and prints
//! both results' largest error against the scalar reference. Only the one-tap convs are
//! timed on the Winograd side (its input and output transforms come on top), so this is a
//! lower bound on its cost. On the 2-core Zen 4 VM (2026-12-20), for the body encoder at
//! T = 64, they alone took longer than the whole direct conv in layers 0 and 1 (21.3 vs
//! 16.8 µs, 37.2 vs 36.1 µs) and 16 % less in layer 2 (46.4 vs 55.4 µs); at T = 2048, 5 %
//! and 12 % less in layers 1 and 2. 43 % fewer multiply-adds buy little: one-tap tiles
//! carry a tile's fixed costs for a seventh of the work, and the weights (8/7 as many, in
//! f32) are streamed as before. The errors are alike (about 1e-6 of the largest output).

use std::time::Instant;
use transmomo::kernels::generic::{self, ConvShape};
use transmomo::kernels::isa::Isa;
use transmomo::kernels::packed::{self, Items, WFormat, NB};

/// F(2,7) from Toom-Cook on the points 0, ±1, ±2, ±1/2 and ∞: `y = AT·[(G·g) ⊙ (BT·d)]`
/// for the correlation `y[t] = Σ_k g[k] d[t + k]`, t = 0, 1, over 8 inputs `d`.
const AT: [[f64; 8]; 2] = [
    [1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 0.0],
    [0.0, 1.0, -1.0, 2.0, -2.0, 0.5, -0.5, 1.0],
];
const G: [[f64; 7]; 8] = {
    let (a, b) = (2.0 / 9.0, 1.0 / 90.0);
    [
        [-1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        [-a, -a, -a, -a, -a, -a, -a],
        [-a, a, -a, a, -a, a, -a],
        [b, 2.0 * b, 4.0 * b, 8.0 * b, 16.0 * b, 32.0 * b, 64.0 * b],
        [
            b,
            -2.0 * b,
            4.0 * b,
            -8.0 * b,
            16.0 * b,
            -32.0 * b,
            64.0 * b,
        ],
        [64.0 * b, 32.0 * b, 16.0 * b, 8.0 * b, 4.0 * b, 2.0 * b, b],
        [
            64.0 * b,
            -32.0 * b,
            16.0 * b,
            -8.0 * b,
            4.0 * b,
            -2.0 * b,
            b,
        ],
        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0],
    ]
};
const BT: [[f64; 8]; 8] = [
    [-1.0, 0.0, 5.25, 0.0, -5.25, 0.0, 1.0, 0.0],
    [0.0, 1.0, 1.0, -4.25, -4.25, 1.0, 1.0, 0.0],
    [0.0, -1.0, 1.0, 4.25, -4.25, -1.0, 1.0, 0.0],
    [0.0, 0.5, 0.25, -2.5, -1.25, 2.0, 1.0, 0.0],
    [0.0, -0.5, 0.25, 2.5, -1.25, -2.0, 1.0, 0.0],
    [0.0, 2.0, 4.0, -2.5, -5.0, 0.5, 1.0, 0.0],
    [0.0, -2.0, 4.0, 2.5, -5.0, -0.5, 1.0, 0.0],
    [0.0, -1.0, 0.0, 5.25, 0.0, -5.25, 0.0, 1.0],
];

fn fill(v: &mut [f32], seed: u32, scale: f32) {
    let mut s = seed.wrapping_mul(2654435761).wrapping_add(12345);
    for x in v {
        s ^= s << 13;
        s ^= s >> 17;
        s ^= s << 5;
        *x = scale * (s as f32 / u32::MAX as f32 - 0.5);
    }
}

fn reflect(i: isize, n: usize) -> usize {
    let j = i.unsigned_abs();
    if j < n {
        j
    } else {
        2 * (n - 1) - j
    }
}

/// Best of 7 runs of `iters` calls, in µs.
fn best_us(iters: usize, mut f: impl FnMut()) -> f64 {
    (0..7)
        .map(|_| {
            let t0 = Instant::now();
            for _ in 0..iters {
                f();
            }
            t0.elapsed().as_secs_f64() / iters as f64 * 1e6
        })
        .fold(f64::MAX, f64::min)
}

fn max_rel_err(y: &[f32], want: &[f32]) -> f32 {
    let scale = want.iter().fold(0f32, |a, v| a.max(v.abs()));
    y.iter()
        .zip(want)
        .fold(0f32, |a, (p, q)| a.max((p - q).abs()))
        / scale
}

fn main() {
    let isa = Isa::best();
    println!("kernels: {}", isa.name());
    let (k, pad, slope) = (7usize, 2usize, Some(0.2f32));
    // The body encoder's layers at T = 64 (input lengths 64, 31, 14) and at T = 2048.
    for (cin, cout, len) in [
        (28, 64, 64),
        (64, 128, 31),
        (128, 256, 14),
        (64, 128, 1023),
        (128, 256, 509),
    ] {
        let lo = len + 2 * pad + 1 - k;
        let s = ConvShape {
            cin,
            cout,
            k,
            stride: 1,
            pad,
            len,
            len_out: lo,
        };
        let (mut x, mut w, mut b) = (
            vec![0f32; cin * len],
            vec![0f32; cout * cin * k],
            vec![0f32; cout],
        );
        fill(&mut x, 1, 1.0);
        fill(&mut w, 2, 0.2);
        fill(&mut b, 3, 1.0);
        let mut want = vec![0f32; cout * lo];
        generic::conv1d(&s, &x, &w, &b, slope, &mut want);
        let nb = cout.div_ceil(NB);
        let mut pb = vec![0f32; nb * NB];
        packed::pack_bias(&b, &mut pb);

        // Direct: the library's packed conv.
        let mut pw = vec![0f32; packed::packed_len(cout, cin, k)];
        packed::pack(
            cout,
            cin,
            k,
            WFormat::F32,
            |o, i, j| w[(o * cin + i) * k + j],
            &mut pw,
        );
        let mut yd = vec![0f32; cout * lo];
        let mut direct = || {
            packed::conv1d(
                isa,
                &s,
                Items::ONE,
                &x,
                &pw,
                WFormat::F32,
                &pb,
                slope,
                0..nb,
                &mut yd,
            )
        };
        direct();
        let iters = (4_000_000 / (cin * cout * lo)).max(10);
        let t_direct = best_us(iters, &mut direct);
        let e_direct = max_rel_err(&yd, &want);

        // Winograd: transformed weights U_ξ (one-tap packed layers), transformed inputs V_ξ
        // (cin, pairs), products M_ξ = U_ξ V_ξ (cout, pairs), then y = AT·M.
        let np = lo.div_ceil(2);
        let u: Vec<Vec<f32>> = (0..8)
            .map(|xi| {
                let mut p = vec![0f32; packed::packed_len(cout, cin, 1)];
                let ug = |o: usize, i: usize, _| {
                    (0..k)
                        .map(|j| G[xi][j] * w[(o * cin + i) * k + j] as f64)
                        .sum::<f64>() as f32
                };
                packed::pack(cout, cin, 1, WFormat::F32, ug, &mut p);
                p
            })
            .collect();
        let mut v = vec![0f32; 8 * cin * np];
        for i in 0..cin {
            for p in 0..np {
                let d: [f32; 8] = core::array::from_fn(|q| {
                    x[i * len + reflect((2 * p + q) as isize - pad as isize, len)]
                });
                for xi in 0..8 {
                    v[(xi * cin + i) * np + p] = (0..8).map(|q| BT[xi][q] as f32 * d[q]).sum();
                }
            }
        }
        let zero = vec![0f32; nb * NB];
        let s1 = ConvShape {
            cin,
            cout,
            k: 1,
            stride: 1,
            pad: 0,
            len: np,
            len_out: np,
        };
        let mut m = vec![0f32; 8 * cout * np];
        let mut products = || {
            for xi in 0..8 {
                let (vx, mx) = (
                    &v[xi * cin * np..][..cin * np],
                    &mut m[xi * cout * np..][..cout * np],
                );
                packed::conv1d(
                    isa,
                    &s1,
                    Items::ONE,
                    vx,
                    &u[xi],
                    WFormat::F32,
                    &zero,
                    None,
                    0..nb,
                    mx,
                );
            }
        };
        products();
        let t_products = best_us(iters, &mut products);
        let mut yw = vec![0f32; cout * lo];
        for o in 0..cout {
            for p in 0..np {
                for (h, t) in [2 * p, 2 * p + 1]
                    .into_iter()
                    .enumerate()
                    .filter(|&(_, t)| t < lo)
                {
                    let z = b[o]
                        + (0..8)
                            .map(|xi| AT[h][xi] as f32 * m[(xi * cout + o) * np + p])
                            .sum::<f32>();
                    yw[o * lo + t] = if z < 0.0 { 0.2 * z } else { z };
                }
            }
        }
        let e_wino = max_rel_err(&yw, &want);
        println!(
            "cin {cin:3} cout {cout:3} outputs {lo:4}: direct {t_direct:8.2} µs, Winograd's products alone {t_products:8.2} µs ({:.2}x); largest error {e_direct:.1e} direct, {e_wino:.1e} Winograd",
            t_direct / t_products
        );
    }
}
