//! The TransMoMo autoencoder: motion, body and view encoders and the decoder, run on
//! caller-owned model storage and workspace, allocating nothing.
//!
//! Learning-space operations take a batch of sequences `(B, 30, T)` (see
//! [`crate::skeleton`]) and write codes or decoded sequences `(B, 45, T)`. Each has an exact
//! workspace query; the workspace does not grow with the batch (items run one after another).

#![forbid(unsafe_code)]

pub mod arch;
pub mod tasks;

use crate::error::{check_finite, check_len, elems, Error, Name, Result};
use crate::kernels::generic::{conv1d, conv1d_up2, global_pool, pool2_in_place};
use crate::kernels::{packed, ConvShape, Isa, Pool};
use crate::loader::SafeTensors;
use crate::skeleton::{Stats, JOINTS, LEARN_2D, LEARN_3D};
pub use arch::{Arch, Layer, Net, Part};
use core::ops::Range;
pub use tasks::{Task, TaskPlan};

/// A loaded model: its architecture and the weights in kernel layout, in storage `S`
/// (`&mut [f32]` from the caller, or `Vec<f32>` with the `alloc` feature). Immutable once
/// loaded, so one model can serve many threads.
#[derive(Clone, Debug)]
pub struct Model<S> {
    arch: Arch,
    store: S,
    isa: Isa,
}

/// `f32`s of model storage that [`Model::load`] needs for this weight file.
pub fn storage_len(bytes: &[u8]) -> Result<usize> {
    Ok(Arch::from_file(&SafeTensors::parse(bytes)?)?.storage_len)
}

/// Longest sequence any operation takes (2^24 frames, 77 hours at 60 fps): keeps every
/// size computation far from overflow, even for hostile arguments.
pub const MAX_FRAMES: usize = 1 << 24;

/// Fails with [`Error::InvalidLength`] above [`MAX_FRAMES`].
pub(crate) fn check_frames(frames: usize) -> Result<()> {
    if frames > MAX_FRAMES {
        return Err(Error::InvalidLength {
            frames,
            reason: "longer than MAX_FRAMES (2^24)",
        });
    }
    Ok(())
}

/// Splits `n` values off the front of the workspace (callers check its size first).
fn take<'w>(ws: &mut &'w mut [f32], n: usize) -> &'w mut [f32] {
    let (a, b) = core::mem::take(ws).split_at_mut(n);
    *ws = b;
    a
}

/// Fails with [`Error::WorkspaceTooSmall`] unless `ws` holds `needed` values.
pub(crate) fn check_ws(ws: &[f32], needed: usize) -> Result<()> {
    if ws.len() < needed {
        Err(Error::WorkspaceTooSmall {
            needed,
            got: ws.len(),
        })
    } else {
        Ok(())
    }
}

/// Widest decoder first layer whose time-constant channels are folded into the bias (a
/// stack buffer holds the folded bias; wider layers convolve every channel).
const MAX_FOLDED_BIAS: usize = 4096;

/// What a layer needs from the model, shareable across threads whatever the storage type.
#[derive(Clone, Copy)]
struct Exec<'m> {
    store: &'m [f32],
    isa: Isa,
    slope: f32,
}

impl Exec<'_> {
    /// One conv layer (`i` of `net`) on an input of `len` frames (before upsampling),
    /// computing output blocks `blocks` (16 channels each) into `y`, which holds exactly
    /// those rows. Returns the output length (before pooling).
    fn run_layer(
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
    fn run_layer_items(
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
        if self.isa != Isa::GENERIC && l.k <= packed::MAX_TAPS {
            let pn = l
                .wfmt
                .slots(packed::packed_len(l.cout, l.packed_cin(), l.packed_taps()));
            let pw = &store[l.packed..][..pn];
            let pb = &store[l.bias_p..][..l.cout.div_ceil(packed::NB) * packed::NB];
            match l.up {
                Some((taps, _)) => {
                    if let Some(off) = l.wsum {
                        // The decoder's first layer: its body and view channels are constant
                        // over time, so (reflection and upsampling keep them constant) they
                        // add `Σ_i c_i Σ_k w[o, i, k]` to every output: fold them into the
                        // bias and convolve only the motion channels (a third of the work).
                        let nc = l.cin - l.const_from;
                        let wsum = &store[off..][..packed::packed_len(l.cout, nc, 1)];
                        let nbias = l.cout.div_ceil(packed::NB) * packed::NB;
                        let mut bias = [0f32; MAX_FOLDED_BIAS];
                        for g in 0..items.n {
                            let x = &src[g * items.x_stride..][..l.cin * len];
                            let consts = &x[l.const_from * len..];
                            let constant = consts
                                .chunks_exact(len)
                                .all(|row| row.iter().all(|&v| v == row[0]));
                            if !constant || nbias > MAX_FOLDED_BIAS {
                                let r = rows.clone();
                                self.reference_layer(l, &s, r, slope, src, items, g..g + 1, y);
                                continue;
                            }
                            let yg = &mut y[g * items.y_stride..][..rows.len() * len_out];
                            // bias + Σ_i c_i wsum[o, i]: a one-tap conv of one time step
                            // (reading each constant row's first sample) on the same kernels.
                            packed::fold_constants(
                                self.isa,
                                consts,
                                len,
                                nc,
                                wsum,
                                pb,
                                &mut bias[..nbias],
                            );
                            let one = packed::Items::ONE;
                            let b = &bias[..nbias];
                            let cm = l.const_from;
                            packed::conv1d_up2(
                                self.isa,
                                &s,
                                &taps,
                                one,
                                x,
                                pw,
                                l.wfmt,
                                b,
                                slope,
                                blocks.clone(),
                                cm,
                                yg,
                            );
                        }
                    } else {
                        packed::conv1d_up2(
                            self.isa, &s, &taps, items, src, pw, l.wfmt, pb, slope, blocks, l.cin,
                            y,
                        )
                    }
                }
                None => packed::conv1d(self.isa, &s, items, src, pw, l.wfmt, pb, slope, blocks, y),
            }
        } else {
            self.reference_layer(l, &s, rows, slope, src, items, 0..items.n, y);
        }
        len_out
    }

    /// Layer `l` on the reference kernels (output rows `rows` of items `which`): the
    /// generic ISA, kernels too large for the SIMD tiles, and decoder inputs whose body and
    /// view channels are not constant over time (only possible through a misuse; the
    /// packed layout of that layer holds the motion channels alone).
    #[allow(clippy::too_many_arguments)]
    fn reference_layer(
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

#[cfg(feature = "alloc")]
impl Model<alloc::vec::Vec<f32>> {
    /// Loads a model into storage it allocates once (with the `alloc` feature).
    pub fn from_safetensors(bytes: &[u8]) -> Result<Self> {
        let n = storage_len(bytes)?;
        Model::load(bytes, alloc::vec![0.0f32; n])
    }
}

impl<S: AsRef<[f32]>> Model<S> {
    /// Parses a safetensors file (official state-dict names plus `meanpose`, `stdpose`) and
    /// places its weights, widened to `f32` and repacked, in `storage`, which must hold at
    /// least [`storage_len`] values. The bytes are not kept.
    pub fn load(bytes: &[u8], mut storage: S) -> Result<Self>
    where
        S: AsMut<[f32]>,
    {
        let st = SafeTensors::parse(bytes)?;
        let arch = Arch::from_file(&st)?;
        let store = storage.as_mut();
        if store.len() < arch.storage_len {
            return Err(Error::BufferTooSmall {
                needed: arch.storage_len,
                got: store.len(),
            });
        }
        for (part, net) in [
            (Part::Motion, &arch.motion),
            (Part::Body, &arch.body),
            (Part::View, &arch.view),
            (Part::Decoder, &arch.decoder),
        ] {
            for (i, l) in net.layers().iter().enumerate() {
                let idx = arch::conv_index(part, i, net.pool.is_some(), net.layers().len());
                let mut buf = [0u8; 64];
                for (suffix, off, n) in
                    [("weight", l.w, l.cout * l.cin * l.k), ("bias", l.b, l.cout)]
                {
                    let name = arch::tensor_name(&mut buf, part, idx, suffix);
                    let t = st.require(name)?;
                    let dst = &mut store[off..off + n];
                    t.read_f32(dst)?;
                    if dst.iter().any(|v| !v.is_finite()) {
                        return Err(Error::BadTensor {
                            name: Name::new(name),
                            reason: "contains NaN or infinity",
                        });
                    }
                }
                if let Some((taps, moff)) = l.up {
                    let width = 2 * taps.width();
                    for pair in 0..l.cout * l.cin {
                        let (w, m) = store.split_at_mut(moff);
                        taps.merge(
                            &w[l.w + pair * l.k..][..l.k],
                            &mut m[pair * width..][..width],
                        );
                    }
                }
                // Decoder layer 0: per (out, in) kernel sums for folding constant channels.
                if let Some(off) = l.wsum {
                    let nc = l.cin - l.const_from;
                    let (src, dst) = store.split_at_mut(off);
                    let sum = |o: usize, i: usize, _| {
                        let w = &src[l.w + (o * l.cin + l.const_from + i) * l.k..][..l.k];
                        w.iter().sum()
                    };
                    let n = packed::packed_len(l.cout, nc, 1);
                    packed::pack(l.cout, nc, 1, packed::WFormat::F32, sum, &mut dst[..n]);
                }
                // The SIMD layout: 16-channel blocks of the kernel taps.
                let (src, dst) = store.split_at_mut(l.packed);
                let pc = l.packed_cin();
                let n = l
                    .wfmt
                    .slots(packed::packed_len(l.cout, pc, l.packed_taps()));
                let get = |o: usize, i: usize, j: usize| src[l.w + (o * l.cin + i) * l.k + j];
                packed::pack(l.cout, pc, l.packed_taps(), l.wfmt, get, &mut dst[..n]);
                let nb = l.cout.div_ceil(packed::NB) * packed::NB;
                packed::pack_bias(&src[l.b..][..l.cout], &mut dst[l.bias_p - l.packed..][..nb]);
            }
        }
        for (name, off) in [("meanpose", arch.mean), ("stdpose", arch.std)] {
            let t = arch::float_tensor(st.require(name)?, name)?;
            let bad = |reason| Error::BadTensor {
                name: Name::new(name),
                reason,
            };
            let dst = &mut store[off..off + 3 * JOINTS];
            match *t.shape() {
                [JOINTS, 3] => t.read_f32(dst)?,
                [JOINTS, 2] => {
                    // (15, 2) statistics mean columns x, x, y (official `get_meanpose`).
                    let mut two = [0f32; 2 * JOINTS];
                    t.read_f32(&mut two)?;
                    for r in 0..JOINTS {
                        dst[3 * r] = two[2 * r];
                        dst[3 * r + 1] = two[2 * r];
                        dst[3 * r + 2] = two[2 * r + 1];
                    }
                }
                _ => return Err(bad("must be (15, 3) or (15, 2)")),
            }
            if dst.iter().any(|v| !v.is_finite()) {
                return Err(bad("contains NaN or infinity"));
            }
            if name == "stdpose" && dst.contains(&0.0) {
                return Err(bad("contains a zero deviation"));
            }
        }
        Ok(Model {
            arch,
            store: storage,
            isa: Isa::best(),
        })
    }

    /// The kernels this model runs ([`Isa::best`] at load).
    pub fn isa(&self) -> Isa {
        self.isa
    }

    /// Runs on `isa` instead (for tests and benchmarks); an [`Isa`] is always one this
    /// CPU has.
    pub fn with_isa(mut self, isa: Isa) -> Self {
        self.isa = isa;
        self
    }

    /// The architecture read from the weight file.
    pub fn arch(&self) -> &Arch {
        &self.arch
    }

    fn store(&self) -> &[f32] {
        self.store.as_ref()
    }

    /// The learning-space statistics `(15, 3)` each.
    pub fn stats(&self) -> Stats<'_> {
        let s = self.store();
        Stats {
            mean: &s[self.arch.mean..][..3 * JOINTS],
            std: &s[self.arch.std..][..3 * JOINTS],
        }
    }

    fn encoder(&self, part: Part) -> &Net {
        match part {
            Part::Motion => &self.arch.motion,
            Part::Body => &self.arch.body,
            Part::View => &self.arch.view,
            Part::Decoder => &self.arch.decoder,
        }
    }

    /// Runs one conv stack on one sequence: `x` is `(>=cin, frames)` of which the first
    /// `cin` channels are read, `out` gets the final `(cout, len)` activation. With
    /// `threads > 1` (std), each layer's output blocks are split among scoped threads;
    /// every channel is computed by the same code either way, so results are identical.
    fn run_net_on(
        &self,
        net: &Net,
        x: &[f32],
        frames: usize,
        out: &mut [f32],
        ws: &mut [f32],
        threads: usize,
    ) {
        let (pe, po) = net.ping_pong(frames);
        let (p, rest) = ws.split_at_mut(pe);
        let q = &mut rest[..po];
        let mut len = frames;
        let mut in_p = false; // where the current input lives: x (first layer), p or q
        for (i, l) in net.layers().iter().enumerate() {
            let (src, dst): (&[f32], &mut [f32]) = if i == 0 {
                (&x[..l.cin * frames], &mut *p)
            } else if in_p {
                (&p[..l.cin * len], &mut *q)
            } else {
                (&q[..l.cin * len], &mut *p)
            };
            let nb = l.cout.div_ceil(packed::NB);
            let len_out = layer_parallel(self.exec(), net, i, src, len, nb, dst, threads);
            len = len_out;
            if let Some(kind) = net.pool {
                pool2_in_place(dst, l.cout, len, kind);
                len /= 2;
            }
            in_p = i == 0 || !in_p;
        }
        let res = if in_p { &p[..] } else { &q[..] };
        out.copy_from_slice(&res[..out.len()]);
    }

    /// One conv stack on `n` sequences at once (inputs `x_stride` apart, the first `cin`
    /// channels of each read): `out` gets `(n, cout, len)`. Weights are streamed once per
    /// group instead of once per item; each row is computed exactly as by [`Model::run_net`].
    fn run_net_items(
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
                (&x[..(n - 1) * x_stride + l.cin * frames], &mut *p)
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

    /// Workspace of [`Model::retarget_grouped`] with groups of `group` items.
    pub fn retarget_grouped_workspace_len(
        &self,
        frames_src: usize,
        frames_tgt: usize,
        group: usize,
    ) -> Result<usize> {
        if group == 0 {
            return Err(Error::InvalidArgument("group must be at least 1"));
        }
        let (fs, ft) = (frames_src, frames_tgt);
        let lm = self.check_motion_frames(fs)?;
        let (lb, lv) = (
            self.code_len(Part::Body, ft)?,
            self.code_len(Part::View, fs)?,
        );
        let (cm, cb, cv) = self.code_channels_all();
        let a = &self.arch;
        let per_item =
            cb * (lb + 1) + cm * lm + cv * (lv + 1) + a.decoder.in_channels() * lm + LEARN_3D * fs;
        let act = a
            .body
            .act_len(ft)
            .max(a.motion.act_len(fs))
            .max(a.view.act_len(fs))
            .max(a.decoder.act_len(lm));
        group
            .checked_mul(per_item + act)
            .filter(|&n| n <= isize::MAX as usize / 4)
            .ok_or(Error::InvalidLength {
                frames: frames_src,
                reason: "the workspace of so large a group overflows",
            })
    }

    /// [`Model::retarget`] running `group` items through each layer together, so a batch
    /// streams each weight once per group rather than once per item (the workspace grows
    /// with `group`). Bit-identical to [`Model::retarget`].
    pub fn retarget_grouped(
        &self,
        src: &[f32],
        tgt: &[f32],
        batch: usize,
        frames_src: usize,
        frames_tgt: usize,
        out: &mut [f32],
        ws: &mut [f32],
        group: usize,
    ) -> Result<()> {
        check_ws(
            ws,
            self.retarget_grouped_workspace_len(frames_src, frames_tgt, group)?,
        )?;
        self.check_batch_input(src, batch, frames_src, "source must be (batch, 30, frames)")?;
        self.check_batch_input(tgt, batch, frames_tgt, "target must be (batch, 30, frames)")?;
        check_len(
            out.len(),
            elems(&[batch, LEARN_2D, frames_src])?,
            "output must be (batch, 30, frames)",
        )?;
        let (fs, ft) = (frames_src, frames_tgt);
        let lm = self.check_motion_frames(fs)?;
        let (lb, lv) = (
            self.code_len(Part::Body, ft)?,
            self.code_len(Part::View, fs)?,
        );
        let (cm, cb, cv) = self.code_channels_all();
        let cin = self.arch.decoder.in_channels();
        let mut ws: &mut [f32] = ws;
        let body = take(&mut ws, group * cb);
        let body_seq = take(&mut ws, group * cb * lb);
        let motion = take(&mut ws, group * cm * lm);
        let view = take(&mut ws, group * cv);
        let view_seq = take(&mut ws, group * cv * lv);
        let input = take(&mut ws, group * cin * lm);
        let dec = take(&mut ws, group * LEARN_3D * fs);
        let (ns, nt) = (LEARN_2D * fs, LEARN_2D * ft);
        let mut start = 0;
        while start < batch {
            let n = group.min(batch - start);
            let (s, t) = (
                &src[start * ns..(start + n) * ns],
                &tgt[start * nt..(start + n) * nt],
            );
            self.run_net_items(
                &self.arch.body,
                t,
                nt,
                n,
                ft,
                &mut body_seq[..n * cb * lb],
                ws,
            );
            self.run_net_items(
                &self.arch.motion,
                s,
                ns,
                n,
                fs,
                &mut motion[..n * cm * lm],
                ws,
            );
            self.run_net_items(
                &self.arch.view,
                s,
                ns,
                n,
                fs,
                &mut view_seq[..n * cv * lv],
                ws,
            );
            for g in 0..n {
                let (bg, vg) = (&mut body[g * cb..][..cb], &mut view[g * cv..][..cv]);
                global_pool(
                    &body_seq[g * cb * lb..][..cb * lb],
                    cb,
                    lb,
                    self.arch.body.global.unwrap_or(Pool::Avg),
                    bg,
                );
                global_pool(
                    &view_seq[g * cv * lv..][..cv * lv],
                    cv,
                    lv,
                    self.arch.view.global.unwrap_or(Pool::Max),
                    vg,
                );
                let inp = &mut input[g * cin * lm..][..cin * lm];
                decoder_input(&motion[g * cm * lm..][..cm * lm], bg, vg, lm, inp);
            }
            self.run_net_items(
                &self.arch.decoder,
                input,
                cin * lm,
                n,
                lm,
                &mut dec[..n * LEARN_3D * fs],
                ws,
            );
            for g in 0..n {
                drop_depth(
                    &dec[g * LEARN_3D * fs..][..LEARN_3D * fs],
                    fs,
                    &mut out[(start + g) * ns..][..ns],
                );
            }
            start += n;
        }
        Ok(())
    }

    fn exec(&self) -> Exec<'_> {
        Exec {
            store: self.store(),
            isa: self.isa,
            slope: self.arch.slope,
        }
    }

    fn run_net(&self, net: &Net, x: &[f32], frames: usize, out: &mut [f32], ws: &mut [f32]) {
        self.run_net_on(net, x, frames, out, ws, 1)
    }

    /// Length of an encoder's code sequence for `frames` input frames.
    pub fn code_len(&self, part: Part, frames: usize) -> Result<usize> {
        check_frames(frames)?;
        let net = self.encoder(part);
        net.out_len(frames).ok_or_else(|| Error::SequenceTooShort {
            frames,
            min: net.min_frames(),
        })
    }

    /// Channels of the motion, body and view codes.
    pub(crate) fn code_channels_all(&self) -> (usize, usize, usize) {
        (
            self.code_channels(Part::Motion),
            self.code_channels(Part::Body),
            self.code_channels(Part::View),
        )
    }

    /// Channels of an encoder's code (or 45 for the decoder).
    pub fn code_channels(&self, part: Part) -> usize {
        self.encoder(part).out_channels()
    }

    /// Workspace (`f32`s) of [`Model::encode_motion`], [`Model::encode_body`] or
    /// [`Model::encode_view`] for sequences of `frames`.
    pub fn encode_workspace_len(&self, part: Part, frames: usize) -> Result<usize> {
        if part == Part::Decoder {
            return Err(Error::InvalidArgument("the decoder is not an encoder"));
        }
        self.code_len(part, frames)?;
        Ok(self.encoder(part).act_len(frames))
    }

    fn check_batch_input(
        &self,
        x: &[f32],
        batch: usize,
        frames: usize,
        what: &'static str,
    ) -> Result<()> {
        if batch == 0 {
            return Err(Error::InvalidArgument("batch must be at least 1"));
        }
        check_len(x.len(), elems(&[batch, LEARN_2D, frames])?, what)?;
        check_finite(x, what)
    }

    fn encode_seq(
        &self,
        part: Part,
        x: &[f32],
        batch: usize,
        frames: usize,
        out: &mut [f32],
        ws: &mut [f32],
    ) -> Result<()> {
        let len = self.code_len(part, frames)?;
        let c = self.code_channels(part);
        self.check_batch_input(x, batch, frames, "input must be (batch, 30, frames)")?;
        check_len(
            out.len(),
            elems(&[batch, c, len])?,
            "code sequence output must be (batch, channels, code_len)",
        )?;
        check_ws(ws, self.encode_workspace_len(part, frames)?)?;
        let net = self.encoder(part);
        for (xb, ob) in x
            .chunks_exact(LEARN_2D * frames)
            .zip(out.chunks_exact_mut(c * len))
        {
            self.run_net(net, xb, frames, ob, ws);
        }
        Ok(())
    }

    /// Motion codes `(B, Cm, code_len)` of `x` `(B, 30, frames)`.
    pub fn encode_motion(
        &self,
        x: &[f32],
        batch: usize,
        frames: usize,
        out: &mut [f32],
        ws: &mut [f32],
    ) -> Result<()> {
        self.encode_seq(Part::Motion, x, batch, frames, out, ws)
    }

    /// Body (`part = Body`) or view (`View`) codes: the per-window sequence into `seq`
    /// `(B, C, code_len)` and its global pool over time into `code` `(B, C)`. `seq` is
    /// scratch the caller may inspect (it must be given: the run allocates nothing).
    #[allow(clippy::too_many_arguments)]
    pub fn encode_pooled(
        &self,
        part: Part,
        x: &[f32],
        batch: usize,
        frames: usize,
        code: &mut [f32],
        seq: &mut [f32],
        ws: &mut [f32],
    ) -> Result<()> {
        let kind = match part {
            Part::Body | Part::View => self.encoder(part).global.unwrap_or(Pool::Avg),
            _ => {
                return Err(Error::InvalidArgument(
                    "only body and view codes are pooled",
                ))
            }
        };
        let c = self.code_channels(part);
        let len = self.code_len(part, frames)?;
        check_len(
            code.len(),
            elems(&[batch, c])?,
            "pooled code output must be (batch, channels)",
        )?;
        self.encode_seq(part, x, batch, frames, seq, ws)?;
        for (sb, cb) in seq.chunks_exact(c * len).zip(code.chunks_exact_mut(c)) {
            global_pool(sb, c, len, kind, cb);
        }
        Ok(())
    }

    /// Body codes: see [`Model::encode_pooled`].
    pub fn encode_body(
        &self,
        x: &[f32],
        batch: usize,
        frames: usize,
        code: &mut [f32],
        seq: &mut [f32],
        ws: &mut [f32],
    ) -> Result<()> {
        self.encode_pooled(Part::Body, x, batch, frames, code, seq, ws)
    }

    /// View codes: see [`Model::encode_pooled`].
    pub fn encode_view(
        &self,
        x: &[f32],
        batch: usize,
        frames: usize,
        code: &mut [f32],
        seq: &mut [f32],
        ws: &mut [f32],
    ) -> Result<()> {
        self.encode_pooled(Part::View, x, batch, frames, code, seq, ws)
    }

    /// Frames the decoder writes for a motion code of `code_len` (`code_len · 2^layers`).
    pub fn decoded_len(&self, code_len: usize) -> Result<usize> {
        check_frames(code_len)?;
        self.arch
            .decoder
            .out_len(code_len)
            .ok_or_else(|| Error::SequenceTooShort {
                frames: code_len,
                min: self.arch.decoder.min_frames(),
            })
    }

    /// Workspace of [`Model::decode`] for a motion code of `code_len`.
    pub fn decode_workspace_len(&self, code_len: usize) -> Result<usize> {
        self.decoded_len(code_len)?;
        Ok(self.arch.decoder.in_channels() * code_len + self.arch.decoder.act_len(code_len))
    }

    /// Decodes one item: `motion` `(Cm, L)`, pooled `body` `(Cb)` and `view` `(Cv)`.
    fn decode_one(
        &self,
        motion: &[f32],
        body: &[f32],
        view: &[f32],
        code_len: usize,
        out: &mut [f32],
        ws: &mut [f32],
    ) {
        self.decode_one_on(motion, body, view, code_len, out, ws, 1)
    }

    fn decode_one_on(
        &self,
        motion: &[f32],
        body: &[f32],
        view: &[f32],
        code_len: usize,
        out: &mut [f32],
        mut ws: &mut [f32],
        threads: usize,
    ) {
        let cin = self.arch.decoder.in_channels();
        let input = take(&mut ws, cin * code_len);
        decoder_input(motion, body, view, code_len, input);
        self.run_net_on(&self.arch.decoder, input, code_len, out, ws, threads);
    }

    /// Decodes a batch: `motion` `(B, Cm, code_len)`, `body` `(B, Cb)`, `view` `(B, Cv)` →
    /// `(B, 45, decoded_len)`. The body and view codes are repeated along time.
    #[allow(clippy::too_many_arguments)]
    pub fn decode(
        &self,
        motion: &[f32],
        body: &[f32],
        view: &[f32],
        batch: usize,
        code_len: usize,
        out: &mut [f32],
        ws: &mut [f32],
    ) -> Result<()> {
        let frames = self.decoded_len(code_len)?;
        let (cm, cb, cv) = self.code_channels_all();
        if batch == 0 {
            return Err(Error::InvalidArgument("batch must be at least 1"));
        }
        check_len(
            motion.len(),
            elems(&[batch, cm, code_len])?,
            "motion code must be (batch, Cm, code_len)",
        )?;
        check_len(
            body.len(),
            elems(&[batch, cb])?,
            "body code must be (batch, Cb)",
        )?;
        check_len(
            view.len(),
            elems(&[batch, cv])?,
            "view code must be (batch, Cv)",
        )?;
        check_len(
            out.len(),
            elems(&[batch, LEARN_3D, frames])?,
            "decoded output must be (batch, 45, frames)",
        )?;
        for (v, what) in [
            (motion, "motion code"),
            (body, "body code"),
            (view, "view code"),
        ] {
            check_finite(v, what)?;
        }
        check_ws(ws, self.decode_workspace_len(code_len)?)?;
        for b in 0..batch {
            self.decode_one(
                &motion[b * cm * code_len..][..cm * code_len],
                &body[b * cb..][..cb],
                &view[b * cv..][..cv],
                code_len,
                &mut out[b * LEARN_3D * frames..][..LEARN_3D * frames],
                ws,
            );
        }
        Ok(())
    }

    /// Checks that `frames` suits the motion encoder and decoder (output as long as input).
    pub fn check_motion_frames(&self, frames: usize) -> Result<usize> {
        let len = self.code_len(Part::Motion, frames)?;
        let out = self.decoded_len(len)?;
        if out != frames {
            return Err(Error::InvalidLength {
                frames,
                reason: "the decoder would not return as many frames (official model: use a multiple of 8)",
            });
        }
        Ok(len)
    }

    /// The smallest length `≥ frames` the motion encoder and decoder map onto itself.
    pub fn motion_frames_at_least(&self, frames: usize) -> Result<usize> {
        check_frames(frames)?;
        (frames.max(1)..frames.max(1).saturating_add(4096))
            .find(|&t| self.check_motion_frames(t).is_ok())
            .ok_or(Error::InvalidLength {
                frames,
                reason: "no valid motion length found for this architecture",
            })
    }

    /// Workspace of the body encoder and its global pool for a sequence of `frames` (one item).
    pub fn body_workspace_len(&self, frames: usize) -> Result<usize> {
        let lb = self.code_len(Part::Body, frames)?;
        Ok(self.code_channels(Part::Body) * lb + self.encode_workspace_len(Part::Body, frames)?)
    }

    /// The pooled body code `(Cb)` of one `(30, frames)` sequence (validated by the caller).
    pub(crate) fn body_code_into(
        &self,
        x: &[f32],
        frames: usize,
        code: &mut [f32],
        mut ws: &mut [f32],
    ) -> Result<()> {
        let (cb, lb) = (
            self.code_channels(Part::Body),
            self.code_len(Part::Body, frames)?,
        );
        let seq = take(&mut ws, cb * lb);
        self.run_net(&self.arch.body, x, frames, seq, ws);
        global_pool(
            seq,
            cb,
            lb,
            self.arch.body.global.unwrap_or(Pool::Avg),
            code,
        );
        Ok(())
    }

    /// Workspace of the source half of a cross run: motion of `frames_a`, view of
    /// `frames_c`, decoding with a given body code.
    pub fn cross_with_body_workspace_len(&self, frames_a: usize, frames_c: usize) -> Result<usize> {
        let lm = self.check_motion_frames(frames_a)?;
        let lv = self.code_len(Part::View, frames_c)?;
        let (cm, cv) = (
            self.code_channels(Part::Motion),
            self.code_channels(Part::View),
        );
        let scratch = self
            .encode_workspace_len(Part::Motion, frames_a)?
            .max(self.encode_workspace_len(Part::View, frames_c)?)
            .max(self.decode_workspace_len(lm)?);
        Ok(cm * lm + cv * (lv + 1) + scratch)
    }

    /// `decode(motion(a), body, view(c))` for one item whose inputs were validated.
    pub(crate) fn cross_one(
        &self,
        a: &[f32],
        frames_a: usize,
        body: &[f32],
        c: &[f32],
        frames_c: usize,
        out: &mut [f32],
        mut ws: &mut [f32],
    ) -> Result<()> {
        let lm = self.check_motion_frames(frames_a)?;
        let lv = self.code_len(Part::View, frames_c)?;
        let (cm, cv) = (
            self.code_channels(Part::Motion),
            self.code_channels(Part::View),
        );
        let motion = take(&mut ws, cm * lm);
        let view = take(&mut ws, cv);
        let view_seq = take(&mut ws, cv * lv);
        self.run_net(&self.arch.motion, a, frames_a, motion, ws);
        self.run_net(&self.arch.view, c, frames_c, view_seq, ws);
        global_pool(
            view_seq,
            cv,
            lv,
            self.arch.view.global.unwrap_or(Pool::Max),
            view,
        );
        self.decode_one(motion, body, view, lm, out, ws);
        Ok(())
    }

    /// Workspace of [`Model::cross3d`] / [`Model::reconstruct3d`] with the three sequences'
    /// lengths (`frames_a`: motion, `frames_b`: body, `frames_c`: view). The body code is
    /// computed first, so its scratch is reused by the rest.
    pub fn cross_workspace_len(
        &self,
        frames_a: usize,
        frames_b: usize,
        frames_c: usize,
    ) -> Result<usize> {
        let cb = self.code_channels(Part::Body);
        Ok(cb
            + self
                .body_workspace_len(frames_b)?
                .max(self.cross_with_body_workspace_len(frames_a, frames_c)?))
    }

    /// `decode(motion(a), body(b), view(c))` for a batch: `(B, 45, frames_a)`. The three
    /// inputs are `(B, 30, frames_·)`; `frames_a` must pass [`Model::check_motion_frames`].
    #[allow(clippy::too_many_arguments)]
    pub fn cross3d(
        &self,
        a: &[f32],
        b: &[f32],
        c: &[f32],
        batch: usize,
        frames: [usize; 3],
        out: &mut [f32],
        ws: &mut [f32],
    ) -> Result<()> {
        let [fa, fb, fc] = frames;
        let needed = self.cross_workspace_len(fa, fb, fc)?;
        self.check_batch_input(a, batch, fa, "motion input must be (batch, 30, frames)")?;
        self.check_batch_input(b, batch, fb, "body input must be (batch, 30, frames)")?;
        self.check_batch_input(c, batch, fc, "view input must be (batch, 30, frames)")?;
        check_len(
            out.len(),
            elems(&[batch, LEARN_3D, fa])?,
            "output must be (batch, 45, frames)",
        )?;
        check_ws(ws, needed)?;
        let (body, rest) = ws.split_at_mut(self.code_channels(Part::Body));
        for i in 0..batch {
            self.body_code_into(item(b, fb, i), fb, body, rest)?;
            let o = &mut out[i * LEARN_3D * fa..][..LEARN_3D * fa];
            self.cross_one(item(a, fa, i), fa, body, item(c, fc, i), fc, o, rest)?;
        }
        Ok(())
    }

    /// `cross3d(x, x, x)`: the network's 3D reading of its own input, `(B, 45, frames)`.
    pub fn reconstruct3d(
        &self,
        x: &[f32],
        batch: usize,
        frames: usize,
        out: &mut [f32],
        ws: &mut [f32],
    ) -> Result<()> {
        self.cross3d(x, x, x, batch, [frames; 3], out, ws)
    }

    /// Workspace of [`Model::retarget`]: [`Model::cross_workspace_len`] plus one decoded item.
    pub fn retarget_workspace_len(&self, frames_src: usize, frames_tgt: usize) -> Result<usize> {
        Ok(self.cross_workspace_len(frames_src, frames_tgt, frames_src)? + LEARN_3D * frames_src)
    }

    /// The official retarget `cross2d(source, target, source)`: motion and view from the
    /// source, body from the target, depth dropped: `(B, 30, frames_src)` in the 2D
    /// learning space.
    #[allow(clippy::too_many_arguments)]
    pub fn retarget(
        &self,
        src: &[f32],
        tgt: &[f32],
        batch: usize,
        frames_src: usize,
        frames_tgt: usize,
        out: &mut [f32],
        ws: &mut [f32],
    ) -> Result<()> {
        check_ws(ws, self.retarget_workspace_len(frames_src, frames_tgt)?)?;
        self.check_batch_input(src, batch, frames_src, "source must be (batch, 30, frames)")?;
        self.check_batch_input(tgt, batch, frames_tgt, "target must be (batch, 30, frames)")?;
        check_len(
            out.len(),
            elems(&[batch, LEARN_2D, frames_src])?,
            "output must be (batch, 30, frames)",
        )?;
        let (dec, rest) = ws.split_at_mut(LEARN_3D * frames_src);
        let (ns, nt) = (LEARN_2D * frames_src, LEARN_2D * frames_tgt);
        for i in 0..batch {
            let s = &src[i * ns..][..ns];
            let t = &tgt[i * nt..][..nt];
            self.cross3d(s, t, s, 1, [frames_src, frames_tgt, frames_src], dec, rest)?;
            drop_depth(dec, frames_src, &mut out[i * ns..][..ns]);
        }
        Ok(())
    }

    /// Workspace of [`Model::retarget_threads`]: the body encoder's scratch and the source
    /// encoders' scratch are separate (they run at the same time), then reused by the decoder.
    pub fn retarget_threads_workspace_len(
        &self,
        frames_src: usize,
        frames_tgt: usize,
    ) -> Result<usize> {
        let lm = self.check_motion_frames(frames_src)?;
        let lv = self.code_len(Part::View, frames_src)?;
        let (cm, cb, cv) = self.code_channels_all();
        let src_scratch = self
            .encode_workspace_len(Part::Motion, frames_src)?
            .max(self.encode_workspace_len(Part::View, frames_src)?);
        let stage1 = self.body_workspace_len(frames_tgt)? + src_scratch;
        let fixed = LEARN_3D * frames_src + cb + cm * lm + cv * (lv + 1);
        Ok(fixed + stage1.max(self.decode_workspace_len(lm)?))
    }

    /// [`Model::retarget`] on up to `threads` threads (scoped, std): the body encoder runs
    /// beside the motion and view encoders, then each decoder layer's output channels are
    /// split among the threads. Bit-identical to [`Model::retarget`] for any `threads`
    /// (every channel is computed by the same code); allocates nothing.
    #[cfg(feature = "std")]
    pub fn retarget_threads(
        &self,
        src: &[f32],
        tgt: &[f32],
        batch: usize,
        frames_src: usize,
        frames_tgt: usize,
        out: &mut [f32],
        ws: &mut [f32],
        threads: usize,
    ) -> Result<()>
    where
        S: Sync,
    {
        check_ws(
            ws,
            self.retarget_threads_workspace_len(frames_src, frames_tgt)?,
        )?;
        self.check_batch_input(src, batch, frames_src, "source must be (batch, 30, frames)")?;
        self.check_batch_input(tgt, batch, frames_tgt, "target must be (batch, 30, frames)")?;
        check_len(
            out.len(),
            elems(&[batch, LEARN_2D, frames_src])?,
            "output must be (batch, 30, frames)",
        )?;
        let (fs, ft) = (frames_src, frames_tgt);
        let lm = self.check_motion_frames(fs)?;
        let lv = self.code_len(Part::View, fs)?;
        let (cm, cb, cv) = self.code_channels_all();
        let body_ws_len = self.body_workspace_len(ft)?;
        let mut ws: &mut [f32] = ws;
        let dec = take(&mut ws, LEARN_3D * fs);
        let body = take(&mut ws, cb);
        let motion = take(&mut ws, cm * lm);
        let view = take(&mut ws, cv);
        let view_seq = take(&mut ws, cv * lv);
        let (ns, nt) = (LEARN_2D * fs, LEARN_2D * ft);
        for i in 0..batch {
            let (s, t) = (&src[i * ns..][..ns], &tgt[i * nt..][..nt]);
            {
                let (body_ws, src_ws) = ws.split_at_mut(body_ws_len);
                let (body, motion, view, view_seq) =
                    (&mut *body, &mut *motion, &mut *view, &mut *view_seq);
                std::thread::scope(|scope| -> Result<()> {
                    let job = scope.spawn(move || self.body_code_into(t, ft, body, body_ws));
                    self.run_net(&self.arch.motion, s, fs, motion, src_ws);
                    self.run_net(&self.arch.view, s, fs, view_seq, src_ws);
                    global_pool(
                        view_seq,
                        cv,
                        lv,
                        self.arch.view.global.unwrap_or(Pool::Max),
                        view,
                    );
                    job.join()
                        .map_err(|_| Error::InvalidArgument("body encoder thread panicked"))?
                })?;
            }
            self.decode_one_on(motion, body, view, lm, dec, ws, threads.max(1));
            drop_depth(dec, fs, &mut out[i * ns..][..ns]);
        }
        Ok(())
    }
}

impl<S: AsRef<[f32]>> Model<S> {
    /// Workspace of [`Model::retarget_batch_threads`]: one grouped workspace per thread.
    pub fn retarget_batch_threads_workspace_len(
        &self,
        frames_src: usize,
        frames_tgt: usize,
        threads: usize,
        group: usize,
    ) -> Result<usize> {
        if threads == 0 {
            return Err(Error::InvalidArgument("threads must be at least 1"));
        }
        elems(&[
            threads,
            self.retarget_grouped_workspace_len(frames_src, frames_tgt, group)?,
        ])
    }

    /// A batch on up to `threads` threads (scoped, std): the items are cut into contiguous
    /// chunks, one a thread, each run by [`Model::retarget_grouped`] (`group` items a layer)
    /// in its own slice of `ws`. Bit-identical to [`Model::retarget`] for any `threads` and
    /// `group`; allocates nothing but the threads. For one long clip, see
    /// [`Model::retarget_threads`].
    #[cfg(feature = "std")]
    pub fn retarget_batch_threads(
        &self,
        src: &[f32],
        tgt: &[f32],
        batch: usize,
        frames_src: usize,
        frames_tgt: usize,
        out: &mut [f32],
        ws: &mut [f32],
        threads: usize,
        group: usize,
    ) -> Result<()>
    where
        S: Sync,
    {
        let per_ws = self.retarget_grouped_workspace_len(frames_src, frames_tgt, group)?;
        check_ws(
            ws,
            self.retarget_batch_threads_workspace_len(frames_src, frames_tgt, threads, group)?,
        )?;
        self.check_batch_input(src, batch, frames_src, "source must be (batch, 30, frames)")?;
        self.check_batch_input(tgt, batch, frames_tgt, "target must be (batch, 30, frames)")?;
        check_len(
            out.len(),
            elems(&[batch, LEARN_2D, frames_src])?,
            "output must be (batch, 30, frames)",
        )?;
        let (ns, nt) = (LEARN_2D * frames_src, LEARN_2D * frames_tgt);
        let tasks = threads.clamp(1, batch);
        let per = batch.div_ceil(tasks);
        std::thread::scope(|scope| -> Result<()> {
            let mut jobs = Vec::with_capacity(tasks);
            let (mut out, mut ws) = (&mut out[..], &mut ws[..]);
            for t in 0..tasks {
                let items = (t * per).min(batch)..((t + 1) * per).min(batch);
                let n = items.len();
                let (o, o_rest) = core::mem::take(&mut out).split_at_mut(n * ns);
                let (w, w_rest) = core::mem::take(&mut ws).split_at_mut(per_ws);
                (out, ws) = (o_rest, w_rest);
                if n == 0 {
                    continue;
                }
                let (s, g) = (
                    &src[items.start * ns..items.end * ns],
                    &tgt[items.start * nt..items.end * nt],
                );
                let mut run =
                    move || self.retarget_grouped(s, g, n, frames_src, frames_tgt, o, w, group);
                if t + 1 == tasks {
                    run()?;
                } else {
                    jobs.push(scope.spawn(run));
                }
            }
            for j in jobs {
                j.join()
                    .map_err(|_| Error::InvalidArgument("a batch thread panicked"))??;
            }
            Ok(())
        })
    }
}

#[cfg(feature = "std")]
fn layer_parallel(
    ex: Exec<'_>,
    net: &Net,
    i: usize,
    src: &[f32],
    len: usize,
    nb: usize,
    dst: &mut [f32],
    threads: usize,
) -> usize {
    let l = &net.layers()[i];
    let lin = if net.upsample { 2 * len } else { len };
    let len_out = crate::kernels::conv_out_len(lin, l.k, l.stride, l.pad).unwrap_or(0);
    let tasks = threads.clamp(1, nb);
    if tasks == 1 {
        return ex.run_layer(net, i, src, len, 0..nb, dst);
    }
    let per = nb.div_ceil(tasks);
    let dst = &mut dst[..l.cout * len_out];
    std::thread::scope(|scope| {
        let mut rest = dst;
        for t in 0..tasks {
            let blocks = (t * per).min(nb)..((t + 1) * per).min(nb);
            let rows =
                (blocks.end * packed::NB).min(l.cout) - (blocks.start * packed::NB).min(l.cout);
            let (mine, tail) = core::mem::take(&mut rest).split_at_mut(rows * len_out);
            rest = tail;
            if blocks.is_empty() {
                continue;
            }
            if t + 1 == tasks {
                ex.run_layer(net, i, src, len, blocks, mine);
            } else {
                scope.spawn(move || ex.run_layer(net, i, src, len, blocks, mine));
            }
        }
    });
    len_out
}

#[cfg(not(feature = "std"))]
fn layer_parallel(
    ex: Exec<'_>,
    net: &Net,
    i: usize,
    src: &[f32],
    len: usize,
    nb: usize,
    dst: &mut [f32],
    _threads: usize,
) -> usize {
    ex.run_layer(net, i, src, len, 0..nb, dst)
}

/// The decoder input `(Cm + Cb + Cv, L)`: the motion code, then the pooled body and view
/// codes repeated along time.
pub(crate) fn decoder_input(
    motion: &[f32],
    body: &[f32],
    view: &[f32],
    code_len: usize,
    input: &mut [f32],
) {
    let (m, rest) = input.split_at_mut(motion.len());
    m.copy_from_slice(motion);
    for (row, &v) in rest.chunks_exact_mut(code_len).zip(body.iter().chain(view)) {
        row.fill(v);
    }
}

/// Item `i` of a `(B, 30, frames)` batch.
fn item(x: &[f32], frames: usize, i: usize) -> &[f32] {
    &x[i * LEARN_2D * frames..][..LEARN_2D * frames]
}

/// `(45, T)` → `(30, T)`: keep columns horizontal and vertical of each row.
pub fn drop_depth(x3: &[f32], frames: usize, out: &mut [f32]) {
    for r in 0..JOINTS {
        for (c, src) in [(0, 0), (1, 2)] {
            out[(2 * r + c) * frames..][..frames]
                .copy_from_slice(&x3[(3 * r + src) * frames..][..frames]);
        }
    }
}

#[cfg(all(test, feature = "std"))]
mod tests {
    extern crate std;
    use super::*;
    use std::vec;

    fn official() -> Model<std::vec::Vec<f32>> {
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/fixtures/official_f16.safetensors"
        );
        Model::from_safetensors(&std::fs::read(path).unwrap()).unwrap()
    }

    /// Decoder layer 0 on every SIMD path against the reference, with the body and view
    /// channels constant over time (folded into the bias) and not (the reference fallback).
    #[test]
    fn decoder_first_layer_fold_and_its_fallback_match_the_reference() {
        let reference = official().with_isa(Isa::GENERIC);
        let net = reference.arch().decoder;
        let l = net.layers()[0];
        let len = 9;
        for isa in Isa::available().filter(|&i| i != Isa::GENERIC) {
            let m = official().with_isa(isa);
            for constant in [true, false] {
                let x: std::vec::Vec<f32> = (0..l.cin * len)
                    .map(|e| {
                        let (i, t) = (e / len, e % len);
                        let t = if constant && i >= l.const_from { 0 } else { t };
                        ((i * 31 + t * 17) % 101) as f32 / 50.0 - 1.0
                    })
                    .collect();
                let nb = l.cout.div_ceil(packed::NB);
                let mut want = vec![0f32; l.cout * 2 * len];
                let mut got = vec![f32::NAN; l.cout * 2 * len];
                reference
                    .exec()
                    .run_layer(&net, 0, &x, len, 0..nb, &mut want);
                m.exec().run_layer(&net, 0, &x, len, 0..nb, &mut got);
                for (g, w) in got.iter().zip(&want) {
                    assert!(
                        (g - w).abs() <= 1e-4 * (1.0 + w.abs()),
                        "{isa:?} constant={constant}: {g} vs {w}"
                    );
                }
            }
        }
    }
}
