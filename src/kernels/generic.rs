//! Portable scalar kernels: the reference every other path is tested against.
//!
//! Layout: activations are `(C, L)` channel-major `f32`; conv weights `(out, in, k)`.
//! Reflection padding is folded into the index arithmetic (no padded copy): each tap runs a
//! contiguous interior loop, and only the few border outputs map their index through
//! [`reflect`]. Shapes are checked by the caller (the model) once; here they are
//! `debug_assert!`s.
#![forbid(unsafe_code)]

/// Where a conv reads: pad-reflected index `j` of a length-`len` signal (PyTorch's
/// `ReflectionPad1d`, valid for `-len < j < 2*len - 1`).
#[inline]
pub fn reflect(j: isize, len: usize) -> usize {
    let n = len as isize;
    let r = if j < 0 {
        -j
    } else if j >= n {
        2 * (n - 1) - j
    } else {
        j
    };
    debug_assert!(r >= 0 && r < n, "reflection index out of range");
    r as usize
}

/// Output length of a reflection-padded conv, or `None` when PyTorch would refuse the input
/// (padding must be smaller than the input; the padded input must cover the kernel).
pub fn conv_out_len(len: usize, k: usize, stride: usize, pad: usize) -> Option<usize> {
    if len == 0 || pad >= len || len + 2 * pad < k || stride == 0 {
        return None;
    }
    Some((len + 2 * pad - k) / stride + 1)
}

/// Leaky ReLU in place (`slope * v` for negative `v`).
#[inline]
pub fn leaky_relu(v: &mut [f32], slope: f32) {
    for x in v {
        if *x < 0.0 {
            *x *= slope;
        }
    }
}

/// Geometry of one conv call.
#[derive(Clone, Copy, Debug)]
pub struct ConvShape {
    pub cin: usize,
    pub cout: usize,
    pub k: usize,
    pub stride: usize,
    pub pad: usize,
    /// Input length.
    pub len: usize,
    /// Output length (`conv_out_len`).
    pub len_out: usize,
}

/// `y[o, t] = b[o] + Σ_i Σ_k w[o, i, k] · x[i, reflect(stride·t + k − pad)]`, then leaky
/// ReLU with `slope` if given.
pub fn conv1d(s: &ConvShape, x: &[f32], w: &[f32], b: &[f32], slope: Option<f32>, y: &mut [f32]) {
    debug_assert_eq!(x.len(), s.cin * s.len);
    debug_assert_eq!(w.len(), s.cout * s.cin * s.k);
    debug_assert_eq!(b.len(), s.cout);
    debug_assert_eq!(y.len(), s.cout * s.len_out);
    debug_assert_eq!(conv_out_len(s.len, s.k, s.stride, s.pad), Some(s.len_out));
    let (len, lo, st) = (s.len, s.len_out, s.stride);
    for (o, row) in y.chunks_exact_mut(lo).enumerate() {
        row.fill(b[o]);
        for (i, xr) in x.chunks_exact(len).enumerate() {
            let wr = &w[(o * s.cin + i) * s.k..][..s.k];
            for (kk, &wv) in wr.iter().enumerate() {
                // Interior: every t with 0 <= st*t + kk - pad < len.
                let off = kk as isize - s.pad as isize;
                let t0 = if off < 0 {
                    ((-off) as usize).div_ceil(st).min(lo)
                } else {
                    0
                };
                let t1 = if (len as isize - off) <= 0 {
                    0
                } else {
                    ((len as isize - off - 1) as usize / st + 1).min(lo)
                };
                let t1 = t1.max(t0);
                for t in (0..t0).chain(t1..lo) {
                    row[t] += wv * xr[reflect((st * t) as isize + off, len)];
                }
                if t1 > t0 {
                    let start = (st * t0) as isize + off;
                    let start = start as usize;
                    if st == 1 {
                        for (r, &xv) in row[t0..t1].iter_mut().zip(&xr[start..start + (t1 - t0)]) {
                            *r += wv * xv;
                        }
                    } else {
                        for (r, xv) in row[t0..t1].iter_mut().zip(xr[start..].iter().step_by(st)) {
                            *r += wv * *xv;
                        }
                    }
                }
            }
        }
        if let Some(sl) = slope {
            leaky_relu(row, sl);
        }
    }
}

/// Largest number of merged taps per phase of an upsample-folded conv ([`UpTaps`]).
pub const MAX_UP_TAPS: usize = 16;

/// A stride-1 conv after nearest ×2 upsampling, split into its two phases: output `2m + φ`
/// reads `x[m + off[φ][j]]` with merged weight `Σ` of the taps that land on the same input
/// sample. For k = 7, pad = 3 that is 4 taps per phase instead of 7 (polyphase form).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct UpTaps {
    /// Number of merged taps per phase.
    pub n: [usize; 2],
    /// Input offset of each merged tap, relative to `m`.
    pub off: [[isize; MAX_UP_TAPS]; 2],
    /// For each phase and original tap `kk`, which merged tap it adds into.
    pub slot: [[u8; 2 * MAX_UP_TAPS]; 2],
}

impl UpTaps {
    /// Tap plan for kernel `k` and padding `pad` (`None` if `k` is too large).
    pub fn new(k: usize, pad: usize) -> Option<UpTaps> {
        if k == 0 || k > 2 * MAX_UP_TAPS - 2 {
            return None;
        }
        let mut t = UpTaps {
            n: [0; 2],
            off: [[0; MAX_UP_TAPS]; 2],
            slot: [[0; 2 * MAX_UP_TAPS]; 2],
        };
        for phase in 0..2 {
            for kk in 0..k {
                let d = (phase + kk) as isize - pad as isize;
                let off = d.div_euclid(2);
                let n = t.n[phase];
                let j = match t.off[phase][..n].iter().position(|&o| o == off) {
                    Some(j) => j,
                    None => {
                        t.off[phase][n] = off;
                        t.n[phase] += 1;
                        n
                    }
                };
                t.slot[phase][kk] = j as u8;
            }
        }
        Some(t)
    }

    /// Merged taps stored per phase for one `(out, in)` pair (the larger phase count).
    pub fn width(&self) -> usize {
        self.n[0].max(self.n[1])
    }

    /// Merged weights of one `(out, in)` pair: `merged[φ * width + j]`.
    pub fn merge(&self, w: &[f32], merged: &mut [f32]) {
        let width = self.width();
        debug_assert_eq!(merged.len(), 2 * width);
        merged.fill(0.0);
        for phase in 0..2 {
            for (kk, &wv) in w.iter().enumerate() {
                merged[phase * width + self.slot[phase][kk] as usize] += wv;
            }
        }
    }
}

/// Conv (stride 1, reflection pad `pad`) applied to the nearest ×2 upsampling of `x`,
/// without building the upsampled signal. `s.len` is the length *before* upsampling and
/// `s.len_out == 2 * s.len`. `merged` holds `(out, in, 2, taps.width())` weights from
/// [`UpTaps::merge`]; `w` the original `(out, in, k)` ones, used at the reflected borders.
#[allow(clippy::too_many_arguments)]
pub fn conv1d_up2(
    s: &ConvShape,
    taps: &UpTaps,
    x: &[f32],
    w: &[f32],
    merged: &[f32],
    b: &[f32],
    slope: Option<f32>,
    y: &mut [f32],
) {
    let (len, k, pad) = (s.len, s.k, s.pad as isize);
    let ulen = 2 * len;
    debug_assert_eq!(s.stride, 1);
    // `x` may hold only the first input channels: the rest add nothing (the decoder's
    // first layer folds its constant channels into `b`).
    debug_assert!(x.len() <= s.cin * len && x.len().is_multiple_of(len));
    debug_assert_eq!(y.len(), s.cout * ulen);
    let width = taps.width();
    debug_assert_eq!(merged.len(), s.cout * s.cin * 2 * width);
    debug_assert_eq!(conv_out_len(ulen, k, 1, s.pad), Some(ulen));
    for (o, row) in y.chunks_exact_mut(ulen).enumerate() {
        row.fill(b[o]);
        for (i, xr) in x.chunks_exact(len).enumerate() {
            let pair = o * s.cin + i;
            let wr = &w[pair * k..][..k];
            let mw = &merged[pair * 2 * width..][..2 * width];
            for phase in 0..2usize {
                // Interior m: every upsampled index 2m + phase + kk - pad lies in [0, ulen).
                let lo_u = pad - phase as isize; // need 2m >= lo_u
                let hi_u = ulen as isize - 1 - phase as isize - (k as isize - 1) + pad; // 2m <= hi_u
                let m0 = if lo_u <= 0 {
                    0
                } else {
                    (((lo_u + 1) / 2) as usize).min(len)
                };
                let m1 = if hi_u < 0 {
                    0
                } else {
                    ((hi_u / 2 + 1) as usize).min(len)
                };
                let m1 = m1.max(m0);
                for m in (0..m0).chain(m1..len) {
                    let mut acc = 0.0f32;
                    for (kk, &wv) in wr.iter().enumerate() {
                        let u = reflect((2 * m + phase + kk) as isize - pad, ulen);
                        acc += wv * xr[u / 2];
                    }
                    row[2 * m + phase] += acc;
                }
                for j in 0..if m1 > m0 { taps.n[phase] } else { 0 } {
                    let wv = mw[phase * width + j];
                    let start = (m0 as isize + taps.off[phase][j]) as usize;
                    let outs = row[2 * m0 + phase..].iter_mut().step_by(2);
                    for (r, &xv) in outs.zip(&xr[start..start + (m1 - m0)]) {
                        *r += wv * xv;
                    }
                }
            }
        }
        if let Some(sl) = slope {
            leaky_relu(row, sl);
        }
    }
}

/// Pooling kind of an encoder layer or of its global pool.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Pool {
    Avg,
    Max,
}

/// Kernel-2, stride-2 pooling (floor), in place: `(c, len)` rows become `(c, len / 2)` rows
/// at the front of `buf`. Safe in place because output `c·len/2 + j` never passes input
/// `c·len + 2j`.
pub fn pool2_in_place(buf: &mut [f32], channels: usize, len: usize, kind: Pool) {
    let lp = len / 2;
    debug_assert!(buf.len() >= channels * len);
    let pool = |a: f32, b: f32| match kind {
        Pool::Avg => (a + b) / 2.0,
        Pool::Max => {
            if a >= b || a.is_nan() {
                a
            } else {
                b
            }
        }
    };
    if channels == 0 {
        return;
    }
    // Channel 0 pools onto itself (each write trails its reads).
    for j in 0..lp {
        buf[j] = pool(buf[2 * j], buf[2 * j + 1]);
    }
    // Channel c ≥ 1 writes `[c·lp, (c+1)·lp)`, wholly before its input `[c·len, ..)`: two
    // disjoint slices, a loop the compiler vectorises.
    for c in 1..channels {
        let (head, tail) = buf.split_at_mut(c * len);
        let out = &mut head[c * lp..][..lp];
        for (o, pair) in out.iter_mut().zip(tail[..2 * lp].chunks_exact(2)) {
            *o = pool(pair[0], pair[1]);
        }
    }
}

/// Mean or max of each `(c, len)` row into `out[c]`.
pub fn global_pool(x: &[f32], channels: usize, len: usize, kind: Pool, out: &mut [f32]) {
    debug_assert_eq!(x.len(), channels * len);
    debug_assert_eq!(out.len(), channels);
    for (o, row) in out.iter_mut().zip(x.chunks_exact(len)) {
        *o = match kind {
            Pool::Avg => row.iter().sum::<f32>() / len as f32,
            Pool::Max => row.iter().copied().fold(f32::NEG_INFINITY, f32::max),
        };
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Plain reference: build the padded (and upsampled) signal, then convolve.
    fn naive(
        x: &[f32],
        s: &ConvShape,
        up: bool,
        w: &[f32],
        b: &[f32],
        slope: Option<f32>,
    ) -> [f32; 4096] {
        let src_len = if up { 2 * s.len } else { s.len };
        let mut y = [0f32; 4096];
        for o in 0..s.cout {
            for t in 0..s.len_out {
                let mut acc = b[o];
                for i in 0..s.cin {
                    for kk in 0..s.k {
                        let j = reflect((s.stride * t + kk) as isize - s.pad as isize, src_len);
                        let xv = if up {
                            x[i * s.len + j / 2]
                        } else {
                            x[i * s.len + j]
                        };
                        acc += w[(o * s.cin + i) * s.k + kk] * xv;
                    }
                }
                if let Some(sl) = slope {
                    if acc < 0.0 {
                        acc *= sl;
                    }
                }
                y[o * s.len_out + t] = acc;
            }
        }
        y
    }

    fn fill(v: &mut [f32], seed: u32) {
        let mut s = seed.wrapping_mul(2654435761).wrapping_add(1);
        for x in v {
            s ^= s << 13;
            s ^= s >> 17;
            s ^= s << 5;
            *x = (s % 17) as f32 - 8.0; // small integers: sums are exact
        }
    }

    #[test]
    fn conv_matches_naive_over_lengths_strides_and_pads() {
        for &(k, stride, pad) in &[
            (8, 2, 3),
            (7, 1, 2),
            (7, 1, 3),
            (3, 1, 0),
            (4, 3, 1),
            (1, 1, 0),
        ] {
            for len in 1..40 {
                let Some(len_out) = conv_out_len(len, k, stride, pad) else {
                    continue;
                };
                let s = ConvShape {
                    cin: 3,
                    cout: 2,
                    k,
                    stride,
                    pad,
                    len,
                    len_out,
                };
                let mut x = [0f32; 120];
                let mut w = [0f32; 64];
                let mut b = [0f32; 2];
                fill(&mut x[..3 * len], len as u32);
                fill(&mut w[..6 * k], k as u32);
                fill(&mut b, 7);
                let mut y = [0f32; 512];
                conv1d(
                    &s,
                    &x[..3 * len],
                    &w[..6 * k],
                    &b,
                    Some(0.25),
                    &mut y[..2 * len_out],
                );
                let r = naive(&x, &s, false, &w, &b, Some(0.25));
                assert_eq!(
                    &y[..2 * len_out],
                    &r[..2 * len_out],
                    "k{k} s{stride} p{pad} len{len}"
                );
            }
        }
    }

    #[test]
    fn upsample_folded_conv_matches_naive() {
        for &(k, pad) in &[(7, 3), (5, 2), (3, 1), (1, 0), (9, 4), (6, 2)] {
            let taps = UpTaps::new(k, pad).unwrap();
            for len in 1..30 {
                if conv_out_len(2 * len, k, 1, pad) != Some(2 * len) {
                    continue;
                }
                let s = ConvShape {
                    cin: 2,
                    cout: 3,
                    k,
                    stride: 1,
                    pad,
                    len,
                    len_out: 2 * len,
                };
                let mut x = [0f32; 60];
                let mut w = [0f32; 64];
                let mut b = [0f32; 3];
                fill(&mut x[..2 * len], 3 + len as u32);
                fill(&mut w[..6 * k], 11 + k as u32);
                fill(&mut b, 5);
                let width = taps.width();
                let mut merged = [0f32; 6 * 2 * MAX_UP_TAPS];
                let merged = &mut merged[..6 * 2 * width];
                for (p, m) in merged.chunks_exact_mut(2 * width).enumerate() {
                    taps.merge(&w[p * k..(p + 1) * k], m);
                }
                let mut y = [0f32; 180];
                conv1d_up2(
                    &s,
                    &taps,
                    &x[..2 * len],
                    &w[..6 * k],
                    merged,
                    &b,
                    None,
                    &mut y[..6 * len],
                );
                let r = naive(&x, &s, true, &w, &b, None);
                assert_eq!(&y[..6 * len], &r[..6 * len], "k{k} p{pad} len{len}");
            }
        }
        assert_eq!(UpTaps::new(7, 3).unwrap().n, [4, 4]);
    }

    #[test]
    fn pools() {
        let mut v = [1.0, 3.0, -2.0, -4.0, 5.0, 9.0, 7.0, 0.0, 1.0];
        pool2_in_place(&mut v, 3, 3, Pool::Avg);
        assert_eq!(&v[..3], &[2.0, 0.5, 3.5]);
        let mut v = [1.0, 3.0, -2.0, -4.0, 5.0, 9.0, 7.0, 0.0];
        pool2_in_place(&mut v, 2, 4, Pool::Max);
        assert_eq!(&v[..4], &[3.0, -2.0, 9.0, 7.0]);
        let mut out = [0.0; 2];
        global_pool(
            &[1.0, 2.0, 6.0, -1.0, -3.0, -2.0],
            2,
            3,
            Pool::Avg,
            &mut out,
        );
        assert_eq!(out, [3.0, -2.0]);
        global_pool(
            &[1.0, 2.0, 6.0, -1.0, -3.0, -2.0],
            2,
            3,
            Pool::Max,
            &mut out,
        );
        assert_eq!(out, [6.0, -1.0]);
        assert_eq!(conv_out_len(64, 8, 2, 3), Some(32));
        assert_eq!(conv_out_len(3, 7, 1, 3), None);
    }
}
