//! The TransMoMo autoencoder: motion, body and view encoders and the decoder, run on
//! caller-owned model storage and workspace, allocating nothing.
//!
//! Learning-space operations take a batch of sequences `(B, 30, T)` (see
//! [`crate::skeleton`]) and write codes or decoded sequences `(B, 45, T)`. Each has an exact
//! workspace query; the workspace does not grow with the batch (items run one after another).

#![forbid(unsafe_code)]

pub mod arch;
mod batch;
pub use batch::{Batch, THREADS_PAY_FROM};
mod exec;
pub mod plan;
pub mod tasks;
#[cfg(feature = "std")]
mod workers;

use crate::error::{check_finite, check_len, elems, Error, Name, Result};
use crate::kernels::generic::{conv1d, conv1d_up2, global_pool, pool2_in_place};
use crate::kernels::{packed, ConvShape, Isa, Pool};
use crate::loader::SafeTensors;
use crate::skeleton::{Stats, JOINTS, LEARN_2D, LEARN_3D};
pub use arch::{Arch, Layer, Net, Part};
use core::ops::Range;
use exec::Exec;
use plan::Input;
pub use plan::{Code, RetargetPlan};
pub use tasks::{Task, TaskPlan, Tasks};

/// A loaded model: its architecture and the weights in kernel layout, in storage `S`
/// (`&mut [f32]` from the caller, or `Vec<f32>` with the `alloc` feature). Immutable once
/// loaded, so one model can serve many threads.
#[derive(Clone, Debug)]
pub struct Model<S> {
    arch: Arch,
    store: S,
    isa: Isa,
}

/// `f32`s of model storage that [`Model::load`] needs for this weight file on this CPU
/// (16-bit weights are kept or widened as [`Isa::keeps_16bit_weights`] says for
/// [`Isa::best`]). A file [`Model::load`] would refuse is refused here, with the same
/// error: its layout and its values (finite weights, finite statistics, positive
/// deviations) are checked.
pub fn storage_len(bytes: &[u8]) -> Result<usize> {
    layout_len(bytes, Isa::best().keeps_16bit_weights())
}

/// [`storage_len`] for a chosen weight layout (`keep16`: see [`Arch::from_file`]).
fn layout_len(bytes: &[u8], keep16: bool) -> Result<usize> {
    let st = SafeTensors::parse(bytes)?;
    let arch = Arch::from_file(&st, keep16)?;
    check_values(&st, &arch)?;
    Ok(arch.storage_len)
}

/// The value rules of a weight file: every weight and bias finite, `meanpose` and `stdpose`
/// `(15, 3)` or `(15, 2)`, finite, and every deviation positive.
fn check_values(st: &SafeTensors<'_>, arch: &Arch) -> Result<()> {
    let finite = |t: &crate::loader::safetensors::TensorView<'_>| t.all_finite();
    for (part, net) in [
        (Part::Motion, &arch.motion),
        (Part::Body, &arch.body),
        (Part::View, &arch.view),
        (Part::Decoder, &arch.decoder),
    ] {
        for i in 0..net.layers().len() {
            let idx = arch::conv_index(part, i, net.pool.is_some(), net.layers().len());
            let mut buf = [0u8; 64];
            for suffix in ["weight", "bias"] {
                let name = arch::tensor_name(&mut buf, part, idx, suffix);
                if !finite(&st.require(name)?) {
                    return Err(Error::BadTensor {
                        name: Name::new(name),
                        reason: "contains NaN or infinity",
                    });
                }
            }
        }
    }
    for name in ["meanpose", "stdpose"] {
        let t = arch::float_tensor(st.require(name)?, name)?;
        let bad = |reason| Error::BadTensor {
            name: Name::new(name),
            reason,
        };
        if !matches!(*t.shape(), [JOINTS, 3] | [JOINTS, 2]) {
            return Err(bad("must be (15, 3) or (15, 2)"));
        }
        if !finite(&t) {
            return Err(bad("contains NaN or infinity"));
        }
        if name == "stdpose" && (0..t.numel()).any(|i| t.get_f32(i).is_some_and(|v| v <= 0.0)) {
            return Err(bad("contains a deviation that is not positive"));
        }
    }
    Ok(())
}

/// What a non-finite output of finite inputs is called: values beyond `f32` on the way
/// (joints or learning-space values far outside any real range), refused, not returned.
pub(crate) const OVERFLOW: &str = "output (inputs too large for f32)";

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
    pub fn load(bytes: &[u8], storage: S) -> Result<Self>
    where
        S: AsMut<[f32]>,
    {
        Self::load_as(bytes, storage, Isa::best().keeps_16bit_weights())
    }

    /// [`Model::load`] with the weight layout chosen (`keep16`: see [`Arch::from_file`]).
    fn load_as(bytes: &[u8], mut storage: S, keep16: bool) -> Result<Self>
    where
        S: AsMut<[f32]>,
    {
        let st = SafeTensors::parse(bytes)?;
        let arch = Arch::from_file(&st, keep16)?;
        check_values(&st, &arch)?;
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
                    st.require(name)?.read_f32(&mut store[off..off + n])?;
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
                let groups =
                    l.up.map_or([[packed::NO_TAP; 4]; packed::MAX_TAPS], |(t, _)| {
                        packed::premerged(&t, l.k, l.packed_taps())
                    });
                let get = |o: usize, i: usize, j: usize| {
                    let w = &src[l.w + (o * l.cin + i) * l.k..][..l.k];
                    packed::packed_tap(&groups, l.k, j, |q| w[q])
                };
                packed::pack(l.cout, pc, l.packed_taps(), l.wfmt, get, &mut dst[..n]);
                let nb = packed::padded(l.cout);
                packed::pack_bias(&src[l.b..][..l.cout], &mut dst[l.bias_p - l.packed..][..nb]);
            }
        }
        for (name, off) in [("meanpose", arch.mean), ("stdpose", arch.std)] {
            let t = arch::float_tensor(st.require(name)?, name)?;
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
                _ => {
                    return Err(Error::BadTensor {
                        name: Name::new(name),
                        reason: "must be (15, 3) or (15, 2)",
                    })
                }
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

    /// How the kernels' weights are stored: the file's 16-bit format, or `f32` (an F32
    /// file, or 16-bit weights widened at load: [`Isa::keeps_16bit_weights`]).
    pub fn kernel_weights(&self) -> packed::WFormat {
        self.arch.motion.layers()[0].wfmt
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

    /// What the stream's layers run on: the kernels, the storage, the leaky-ReLU slope.
    pub(crate) fn kernel_parts(&self) -> (Isa, &[f32], f32) {
        (self.isa, self.store(), self.arch.slope)
    }

    fn exec(&self) -> Exec<'_> {
        Exec {
            store: self.store(),
            isa: self.isa,
            slope: self.arch.slope,
        }
    }

    /// Workspace (`f32`s) of [`Model::encode_motion`] or [`Model::encode_pooled`]
    /// for sequences of `frames`.
    pub fn encode_workspace_len(&self, part: Part, frames: usize) -> Result<usize> {
        if part == Part::Decoder {
            return Err(Error::InvalidArgument("the decoder is not an encoder"));
        }
        self.arch().code_len(part, frames)?;
        Ok(self.arch().encoder(part).act_len(frames))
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
        let len = self.arch().code_len(part, frames)?;
        let c = self.arch().code_channels(part);
        self.check_batch_input(x, batch, frames, "input must be (batch, 30, frames)")?;
        check_len(
            out.len(),
            elems(&[batch, c, len])?,
            "code sequence output must be (batch, channels, code_len)",
        )?;
        check_ws(ws, self.encode_workspace_len(part, frames)?)?;
        let net = self.arch().encoder(part);
        for (xb, ob) in x
            .chunks_exact(LEARN_2D * frames)
            .zip(out.chunks_exact_mut(c * len))
        {
            self.run_net(net, xb, frames, ob, ws);
        }
        check_finite(out, OVERFLOW)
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
            Part::Body | Part::View => self.arch().encoder(part).global.unwrap_or(Pool::Avg),
            _ => {
                return Err(Error::InvalidArgument(
                    "only body and view codes are pooled",
                ))
            }
        };
        let c = self.arch().code_channels(part);
        let len = self.arch().code_len(part, frames)?;
        check_len(
            code.len(),
            elems(&[batch, c])?,
            "pooled code output must be (batch, channels)",
        )?;
        self.encode_seq(part, x, batch, frames, seq, ws)?;
        for (sb, cb) in seq.chunks_exact(c * len).zip(code.chunks_exact_mut(c)) {
            global_pool(sb, c, len, kind, cb);
        }
        check_finite(code, OVERFLOW)
    }

    /// Workspace of [`Model::decode`] for a motion code of `code_len`.
    pub fn decode_workspace_len(&self, code_len: usize) -> Result<usize> {
        self.arch().decoded_len(code_len)?;
        Ok(self.arch.decoder.input_len(code_len) + self.arch.decoder.act_len(code_len))
    }

    /// Decodes one item: `motion` `(Cm, L)`, pooled `body` `(Cb)` and `view` `(Cv)`.
    fn decode_one(
        &self,
        motion: &[f32],
        body: &[f32],
        view: &[f32],
        code_len: usize,
        out: &mut [f32],
        mut ws: &mut [f32],
    ) {
        let input = take(&mut ws, self.arch.decoder.input_len(code_len));
        decoder_input(motion, body, view, input);
        self.run_net(&self.arch.decoder, input, code_len, out, ws);
    }

    /// Decodes a batch: `motion` `(B, Cm, code_len)`, `body` `(B, Cb)`, `view` `(B, Cv)` →
    /// `(B, 45, decoded_len)`. The body and view codes hold for every time step.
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
        let frames = self.arch().decoded_len(code_len)?;
        let (cm, cb, cv) = self.arch().code_channels_all();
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
        check_finite(out, OVERFLOW)
    }

    /// Workspace of the body encoder and its global pool for a sequence of `frames` (one item).
    pub(crate) fn body_workspace_len(&self, frames: usize) -> Result<usize> {
        let lb = self.arch().code_len(Part::Body, frames)?;
        Ok(self.arch().code_channels(Part::Body) * lb
            + self.encode_workspace_len(Part::Body, frames)?)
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
            self.arch().code_channels(Part::Body),
            self.arch().code_len(Part::Body, frames)?,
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

    /// Workspace of [`Model::cross3d`] / [`Model::reconstruct3d`] with the three sequences'
    /// lengths (`frames_a`: motion, `frames_b`: body, `frames_c`: view).
    pub fn cross_workspace_len(
        &self,
        frames_a: usize,
        frames_b: usize,
        frames_c: usize,
    ) -> Result<usize> {
        let p = self.retarget_plan(frames_a, Code::Encode(frames_c), Code::Encode(frames_b), 1)?;
        Ok(p.workspace_len())
    }

    /// `decode(motion(a), body(b), view(c))` for a batch: `(B, 45, frames_a)`. The three
    /// inputs are `(B, 30, frames_·)`; `frames_a` must be a motion length ([`Arch::motion_frames_at_least`]).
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
        let p = self.retarget_plan(fa, Code::Encode(fc), Code::Encode(fb), 1)?;
        check_ws(ws, p.workspace_len())?;
        self.check_batch_input(a, batch, fa, "motion input must be (batch, 30, frames)")?;
        self.check_batch_input(b, batch, fb, "body input must be (batch, 30, frames)")?;
        self.check_batch_input(c, batch, fc, "view input must be (batch, 30, frames)")?;
        check_len(
            out.len(),
            elems(&[batch, LEARN_3D, fa])?,
            "output must be (batch, 45, frames)",
        )?;
        let mut r = p.split(ws);
        let n3 = LEARN_3D * fa;
        for (i, o) in out.chunks_exact_mut(n3).enumerate() {
            let (xa, xb, xc) = (item(a, fa, i), item(b, fb, i), item(c, fc, i));
            let inputs = [xa, xc, xb].map(|x| Input::items(x, x.len()));
            self.run_plan(&p, inputs[0], inputs[1], inputs[2], 1, &mut r);
            o.copy_from_slice(&r.dec[..n3]);
        }
        check_finite(out, OVERFLOW)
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

    /// Workspace of [`Model::retarget`].
    pub fn retarget_workspace_len(&self, frames_src: usize, frames_tgt: usize) -> Result<usize> {
        self.batch()
            .retarget_grouped_workspace_len(frames_src, frames_tgt, 1)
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
        self.batch()
            .retarget_grouped(src, tgt, batch, frames_src, frames_tgt, out, ws, 1)
    }
}

/// The decoder's compact input ([`Net::input_len`]): the motion code `(Cm, L)`, then the
/// pooled body and view codes once.
pub(crate) fn decoder_input(motion: &[f32], body: &[f32], view: &[f32], input: &mut [f32]) {
    let (m, rest) = input.split_at_mut(motion.len());
    m.copy_from_slice(motion);
    let (b, v) = rest.split_at_mut(body.len());
    b.copy_from_slice(body);
    v.copy_from_slice(view);
}

/// Item `i` of a `(B, 30, frames)` batch.
fn item(x: &[f32], frames: usize, i: usize) -> &[f32] {
    &x[i * LEARN_2D * frames..][..LEARN_2D * frames]
}

/// `(45, T)` → `(30, T)`: keep columns horizontal and vertical of each row.
pub(crate) fn drop_depth(x3: &[f32], frames: usize, out: &mut [f32]) {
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

    /// 16-bit weights kept as the file stores them or widened to `f32` at load (the layout
    /// [`Isa::keeps_16bit_weights`] picks per CPU): the same values, so on every ISA the
    /// retarget is the same bit for bit, and only the widened layout is larger.
    #[test]
    fn widened_16bit_weights_give_the_same_bits() {
        for name in ["official_f16", "small_bf16"] {
            let path = std::format!("{}/fixtures/{name}.safetensors", env!("CARGO_MANIFEST_DIR"));
            let bytes = std::fs::read(path).unwrap();
            let (kept, wide) = (
                layout_len(&bytes, true).unwrap(),
                layout_len(&bytes, false).unwrap(),
            );
            assert!(
                wide > kept,
                "{name}: widened storage {wide} not above {kept}"
            );
            let (ts, tt) = (72, 40);
            let x = |t: usize, seed: usize| -> std::vec::Vec<f32> {
                (0..LEARN_2D * t)
                    .map(|e| ((e * 37 + seed) % 211) as f32 / 70.0 - 1.5)
                    .collect()
            };
            let (src, tgt) = (x(ts, 3), x(tt, 11));
            for isa in Isa::available() {
                let mut outs = std::vec::Vec::new();
                for keep16 in [true, false] {
                    let n = layout_len(&bytes, keep16).unwrap();
                    let m = Model::load_as(&bytes, vec![0f32; n], keep16)
                        .unwrap()
                        .with_isa(isa);
                    let mut ws = vec![0f32; m.retarget_workspace_len(ts, tt).unwrap()];
                    let mut out = vec![f32::NAN; LEARN_2D * ts];
                    m.retarget(&src, &tgt, 1, ts, tt, &mut out, &mut ws)
                        .unwrap();
                    assert!(out.iter().all(|v| v.is_finite()));
                    outs.push(out);
                }
                assert!(outs[0] == outs[1], "{name} on {isa:?}: the layouts differ");
            }
        }
    }

    /// Decoder layer 0 (compact input: the body and view channels folded into the bias) on
    /// every SIMD path against the reference kernel.
    #[test]
    fn decoder_first_layer_fold_matches_the_reference() {
        let reference = official().with_isa(Isa::GENERIC);
        let net = reference.arch().decoder;
        let l = net.layers()[0];
        let len = 9;
        let x: std::vec::Vec<f32> = (0..net.input_len(len))
            .map(|e| ((e * 31 + e / len * 17) % 101) as f32 / 50.0 - 1.0)
            .collect();
        let nb = l.cout.div_ceil(packed::NB);
        let mut want = vec![0f32; l.cout * 2 * len];
        reference
            .exec()
            .run_layer(&net, 0, &x, len, 0..nb, &mut want);
        let mut tested = 0;
        for isa in Isa::available().filter(|&i| i != Isa::GENERIC) {
            let m = official().with_isa(isa);
            let mut got = vec![f32::NAN; l.cout * 2 * len];
            m.exec().run_layer(&net, 0, &x, len, 0..nb, &mut got);
            for (g, w) in got.iter().zip(&want) {
                assert!(
                    (g - w).abs() <= 1e-4 * (1.0 + w.abs()),
                    "{isa:?}: {g} vs {w}"
                );
            }
            tested += 1;
        }
        std::eprintln!("decoder layer 0 fold checked on {tested} SIMD ISA(s)");
    }
}
