//! Running the conv stacks: one layer on the kernels the model was loaded for (the packed
//! SIMD path, or the scalar reference), a whole stack on ping-pong buffers.

#![forbid(unsafe_code)]

use super::arch::MAX_FOLDED_BIAS;
use super::*;

/// What a layer needs from the model, shareable across threads whatever the storage type.
#[derive(Clone, Copy)]
pub(super) struct Exec<'m> {
    pub(super) store: &'m [f32],
    pub(super) isa: Isa,
    pub(super) slope: f32,
}

impl Exec<'_> {
    /// One conv layer (`i` of `net`) on an input of `len` frames (before upsampling),
    /// computing output blocks `blocks` (16 channels each) into `y`, which holds exactly
    /// those rows. Returns the output length (before pooling).
    pub(super) fn run_layer(
        &self,
        net: &Net,
        i: usize,
        src: &[f32],
        len: usize,
        blocks: Range<usize>,
        y: &mut [f32],
    ) -> usize {
        self.run_layer_items(net, i, src, packed::Items::ONE, len, blocks, y)
    }

    /// [`Exec::run_layer`] for `items.n` sequences at once (all blocks when `n > 1`): input
    /// `g` starts at `g * items.x_stride`, output `g` at `g * cout * len_out`.
    pub(super) fn run_layer_items(
        &self,
        net: &Net,
        i: usize,
        src: &[f32],
        items: packed::Items,
        len: usize,
        blocks: Range<usize>,
        y: &mut [f32],
    ) -> usize {
        let l = &net.layers()[i];
        let store = self.store;
        let lin = if net.upsample { 2 * len } else { len };
        let len_out = crate::kernels::conv_out_len(lin, l.k, l.stride, l.pad).unwrap_or(0);
        let s = ConvShape {
            cin: l.cin,
            cout: l.cout,
            k: l.k,
            stride: l.stride,
            pad: l.pad,
            len,
            len_out,
        };
        let slope = if net.upsample && i + 1 == net.layers().len() {
            None
        } else {
            Some(self.slope)
        };
        let rows = blocks.start * packed::NB..(blocks.end * packed::NB).min(l.cout);
        debug_assert!(items.n == 1 || rows.len() == l.cout);
        let items = packed::Items {
            y_stride: l.cout * len_out,
            ..items
        };
        let y = &mut y[..(items.n - 1) * items.y_stride + rows.len() * len_out];
        if let Some(off) = l.wsum {
            self.first_decoder_layer(l, off, &s, slope, src, items, blocks, y);
            return len_out;
        }
        if self.isa != Isa::GENERIC && l.k <= packed::MAX_TAPS {
            let pn = l
                .wfmt
                .slots(packed::packed_len(l.cout, l.packed_cin(), l.packed_taps()));
            let pw = &store[l.packed..][..pn];
            let pb = &store[l.bias_p..][..l.cout.div_ceil(packed::NB) * packed::NB];
            match l.up {
                Some((taps, _)) => packed::conv1d_up2(
                    self.isa,
                    &s,
                    &taps,
                    l.packed_taps(),
                    items,
                    src,
                    pw,
                    l.wfmt,
                    pb,
                    slope,
                    blocks,
                    l.cin,
                    y,
                ),
                None => packed::conv1d(self.isa, &s, items, src, pw, l.wfmt, pb, slope, blocks, y),
            }
        } else {
            self.reference_layer(l, &s, rows, slope, src, items, 0..items.n, y);
        }
        len_out
    }

    /// The decoder's first layer on its compact input ([`Net::input_len`]): the body and
    /// view codes are constant over time, and reflection and upsampling keep them so; they
    /// add `Σ_i c_i Σ_k w[o, i, k]` to every output, so they are folded into a per-item bias
    /// and only the motion channels are convolved (a third of the work).
    #[allow(clippy::too_many_arguments)]
    fn first_decoder_layer(
        &self,
        l: &Layer,
        wsum: usize,
        s: &ConvShape,
        slope: Option<f32>,
        src: &[f32],
        items: packed::Items,
        blocks: Range<usize>,
        y: &mut [f32],
    ) {
        let Some((taps, moff)) = l.up else {
            unreachable!("only the decoder's first layer folds constants, and it upsamples")
        };
        let store = self.store;
        let (cm, nc, len, len_out) = (l.const_from, l.cin - l.const_from, s.len, s.len_out);
        let rows = blocks.start * packed::NB..(blocks.end * packed::NB).min(l.cout);
        let nbias = l.cout.div_ceil(packed::NB) * packed::NB;
        let mut bias = [0f32; MAX_FOLDED_BIAS];
        let simd = self.isa != Isa::GENERIC && l.k <= packed::MAX_TAPS;
        for g in 0..items.n {
            let (motion, consts) = src[g * items.x_stride..][..cm * len + nc].split_at(cm * len);
            let yg = &mut y[g * items.y_stride..][..rows.len() * len_out];
            if simd {
                let pn = l
                    .wfmt
                    .slots(packed::packed_len(l.cout, l.packed_cin(), l.packed_taps()));
                let pw = &store[l.packed..][..pn];
                let pb = &store[l.bias_p..][..nbias];
                let ws = &store[wsum..][..packed::packed_len(l.cout, nc, 1)];
                // bias + Σ_i c_i wsum[o, i]: a one-tap conv of one time step on the same kernels.
                packed::fold_constants(self.isa, consts, 1, nc, ws, pb, &mut bias[..nbias]);
                let (one, b) = (packed::Items::ONE, &bias[..nbias]);
                packed::conv1d_up2(
                    self.isa,
                    s,
                    &taps,
                    l.packed_taps(),
                    one,
                    motion,
                    pw,
                    l.wfmt,
                    b,
                    slope,
                    blocks.clone(),
                    cm,
                    yg,
                );
            } else {
                for (r, o) in rows.clone().enumerate() {
                    let w = &store[l.w + (o * l.cin + cm) * l.k..][..nc * l.k];
                    bias[r] = store[l.b + o]
                        + consts
                            .iter()
                            .zip(w.chunks_exact(l.k))
                            .map(|(&c, wk)| c * wk.iter().sum::<f32>())
                            .sum::<f32>();
                }
                let sr = ConvShape {
                    cout: rows.len(),
                    ..*s
                };
                let width = 2 * taps.width();
                let w = &store[l.w + rows.start * l.cin * l.k..][..rows.len() * l.cin * l.k];
                let merged =
                    &store[moff + rows.start * l.cin * width..][..rows.len() * l.cin * width];
                // The reference kernel reads the motion rows only (the first `cm` channels).
                conv1d_up2(
                    &sr,
                    &taps,
                    motion,
                    w,
                    merged,
                    &bias[..rows.len()],
                    slope,
                    yg,
                );
            }
        }
    }

    /// Layer `l` on the reference kernels (output rows `rows` of items `which`): the
    /// generic ISA, and kernels too large for the SIMD tiles.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn reference_layer(
        &self,
        l: &Layer,
        s: &ConvShape,
        rows: Range<usize>,
        slope: Option<f32>,
        src: &[f32],
        items: packed::Items,
        which: Range<usize>,
        y: &mut [f32],
    ) {
        let (store, len, len_out) = (self.store, s.len, s.len_out);
        let sr = ConvShape {
            cout: rows.len(),
            ..*s
        };
        let w = &store[l.w + rows.start * l.cin * l.k..][..rows.len() * l.cin * l.k];
        let b = &store[l.b + rows.start..][..rows.len()];
        for g in which {
            let x = &src[g * items.x_stride..][..l.cin * len];
            let yg = &mut y[g * items.y_stride..][..rows.len() * len_out];
            match l.up {
                Some((taps, moff)) => {
                    let width = 2 * taps.width();
                    let merged =
                        &store[moff + rows.start * l.cin * width..][..rows.len() * l.cin * width];
                    conv1d_up2(&sr, &taps, x, w, merged, b, slope, yg);
                }
                None => conv1d(&sr, x, w, b, slope, yg),
            }
        }
    }
}

impl<S: AsRef<[f32]>> Model<S> {
    /// Runs one conv stack on one sequence: `x` holds at least [`Net::input_len`] values
    /// (the first `cin` channels; the decoder's compact input), `out` gets the final
    /// `(cout, len)` activation.
    pub(super) fn run_net(
        &self,
        net: &Net,
        x: &[f32],
        frames: usize,
        out: &mut [f32],
        ws: &mut [f32],
    ) {
        let (pe, po) = net.ping_pong(frames);
        let (p, rest) = ws.split_at_mut(pe);
        let q = &mut rest[..po];
        let mut len = frames;
        let mut in_p = false; // where the current input lives: x (first layer), p or q
        for (i, l) in net.layers().iter().enumerate() {
            let (src, dst): (&[f32], &mut [f32]) = if i == 0 {
                (&x[..net.input_len(frames)], &mut *p)
            } else if in_p {
                (&p[..l.cin * len], &mut *q)
            } else {
                (&q[..l.cin * len], &mut *p)
            };
            let nb = l.cout.div_ceil(packed::NB);
            len = self.exec().run_layer(net, i, src, len, 0..nb, dst);
            if let Some(kind) = net.pool {
                pool2_in_place(dst, l.cout, len, kind);
                len /= 2;
            }
            in_p = i == 0 || !in_p;
        }
        let res = if in_p { &p[..] } else { &q[..] };
        out.copy_from_slice(&res[..out.len()]);
    }

    /// One conv stack on `n` sequences at once (inputs `x_stride` apart, [`Net::input_len`]
    /// values of each read): `out` gets `(n, cout, len)`. Weights are streamed once per
    /// group instead of once per item; each row is computed exactly as by [`Model::run_net`].
    pub(super) fn run_net_items(
        &self,
        net: &Net,
        x: &[f32],
        x_stride: usize,
        n: usize,
        frames: usize,
        out: &mut [f32],
        ws: &mut [f32],
    ) {
        let (pe, po) = net.ping_pong(frames);
        let (p, rest) = ws.split_at_mut(n * pe);
        let q = &mut rest[..n * po];
        let mut len = frames;
        let mut in_p = false;
        for (i, l) in net.layers().iter().enumerate() {
            let (src, dst): (&[f32], &mut [f32]) = if i == 0 {
                (&x[..(n - 1) * x_stride + net.input_len(frames)], &mut *p)
            } else if in_p {
                (&p[..n * l.cin * len], &mut *q)
            } else {
                (&q[..n * l.cin * len], &mut *p)
            };
            let stride = if i == 0 { x_stride } else { l.cin * len };
            let items = packed::Items {
                n,
                x_stride: stride,
                y_stride: 0,
            };
            let nb = l.cout.div_ceil(packed::NB);
            len = self
                .exec()
                .run_layer_items(net, i, src, items, len, 0..nb, dst);
            if let Some(kind) = net.pool {
                pool2_in_place(dst, n * l.cout, len, kind);
                len /= 2;
            }
            in_p = i == 0 || !in_p;
        }
        let res = if in_p { &p[..] } else { &q[..] };
        out.copy_from_slice(&res[..out.len()]);
    }
}
