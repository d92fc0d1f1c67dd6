//! The network's architecture, read from a weight file: channel counts and kernel sizes from
//! the tensor shapes, strides, paddings and pool kinds from `__metadata__` (defaults: the
//! official `configs/transmomo.yaml`). Also the sequence-length arithmetic of each network.
#![forbid(unsafe_code)]

use crate::error::{Error, Name, Result};
use crate::kernels::{conv_out_len, packed, Pool, UpTaps};
use crate::loader::{SafeTensors, TensorView};
use crate::skeleton::JOINTS;

use super::check_frames;

/// Most conv layers one network may have.
pub const MAX_LAYERS: usize = 8;

/// One conv layer and where its parameters sit in model storage.
#[derive(Clone, Copy, Debug)]
pub struct Layer {
    pub cin: usize,
    pub cout: usize,
    pub k: usize,
    pub stride: usize,
    pub pad: usize,
    /// Offsets into model storage of the `(out, in, k)` weights and the bias.
    pub(crate) w: usize,
    pub(crate) b: usize,
    /// Decoder layers: the upsample-folded tap plan and the offset of its merged weights.
    pub(crate) up: Option<(UpTaps, usize)>,
    /// Offsets of the SIMD layout: packed weights (`kernels::packed`) and padded bias.
    pub(crate) packed: usize,
    pub(crate) bias_p: usize,
    /// How the packed weights are stored: the file's 16-bit format when it has one.
    pub(crate) wfmt: packed::WFormat,
    /// Decoder layer 0: input channels from `const_from` on are the (time-constant) body and
    /// view codes, and `wsum` holds `Σ_k w[o, i, k]` for them, packed as a one-tap `f32` layer (`kernels::packed`).
    pub(crate) const_from: usize,
    pub(crate) wsum: Option<usize>,
}

impl Layer {
    /// Taps per (out, in) pair in the packed layout: the `k` kernel taps, and for an `f32`
    /// upsampling layer its merged taps summed ([`packed::up_taps_total`]).
    pub(crate) fn packed_taps(&self) -> usize {
        match self.up {
            Some((t, _)) => packed::up_taps_total(&t, self.k, self.wfmt),
            None => self.k,
        }
    }

    /// Input channels in the packed layout: decoder layer 0 packs only the convolved
    /// (motion) channels, so each tap's weights are one contiguous run.
    pub(crate) fn packed_cin(&self) -> usize {
        if self.wsum.is_some() {
            self.const_from
        } else {
            self.cin
        }
    }
}

/// Widest decoder first layer (its folded bias lives in a stack buffer of this size).
pub(crate) const MAX_FOLDED_BIAS: usize = 4096;

/// Which of the four networks.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Part {
    Motion,
    Body,
    View,
    Decoder,
}

impl Part {
    /// State-dict prefix (and metadata prefix) of the network.
    pub fn prefix(self) -> &'static str {
        match self {
            Part::Motion => "motion_encoder",
            Part::Body => "body_encoder",
            Part::View => "view_encoder",
            Part::Decoder => "decoder",
        }
    }
}

/// One network: a stack of reflection-padded convs.
#[derive(Clone, Copy, Debug)]
pub struct Net {
    layers: [Layer; MAX_LAYERS],
    n: usize,
    /// Encoders: the pool after each conv (`None`: none).
    pub pool: Option<Pool>,
    /// Body and view encoders: the pool over time giving the code.
    pub global: Option<Pool>,
    /// Decoder: nearest ×2 upsampling before each conv.
    pub upsample: bool,
}

impl Net {
    /// The layers, input first.
    pub fn layers(&self) -> &[Layer] {
        &self.layers[..self.n]
    }

    /// Channels read from the input.
    pub fn in_channels(&self) -> usize {
        self.layers[0].cin
    }

    /// `f32`s of one input of `frames`. The decoder's is compact: the motion code `(Cm,
    /// frames)`, then the pooled body and view codes once (`Cb + Cv`), which the first layer
    /// folds into its bias rather than reading them repeated along time.
    pub(crate) fn input_len(&self, frames: usize) -> usize {
        let l = &self.layers[0];
        match l.wsum {
            Some(_) => l.const_from * frames + (l.cin - l.const_from),
            None => l.cin * frames,
        }
    }

    /// Channels of the output (the code, for encoders).
    pub fn out_channels(&self) -> usize {
        self.layers[self.n - 1].cout
    }

    /// Visits each layer with its input length; returns the final length, or `None` when
    /// some layer cannot take its input (the official model would fail there too).
    pub(crate) fn walk(
        &self,
        frames: usize,
        mut f: impl FnMut(&Layer, usize, usize),
    ) -> Option<usize> {
        let mut len = frames;
        for l in self.layers() {
            let lin = if self.upsample { 2 * len } else { len };
            let lc = conv_out_len(lin, l.k, l.stride, l.pad)?;
            f(l, len, lc);
            len = if self.pool.is_some() { lc / 2 } else { lc };
            if len == 0 {
                return None;
            }
        }
        Some(len)
    }

    /// Output length for an input of `frames` (before any global pool).
    pub fn out_len(&self, frames: usize) -> Option<usize> {
        self.walk(frames, |_, _, _| ())
    }

    /// The two ping-pong activation buffers (`f32`s): layers 0, 2, 4, ... write the first,
    /// layers 1, 3, ... the second; each is the largest output (`channels × length`, before
    /// pooling) written to it. Their sum is exactly what a run of the stack touches.
    pub(crate) fn ping_pong(&self, frames: usize) -> (usize, usize) {
        let (mut even, mut odd, mut i) = (0, 0, 0);
        self.walk(frames, |l, _, lc| {
            let m = if i % 2 == 0 { &mut even } else { &mut odd };
            *m = (*m).max(l.cout * lc);
            i += 1;
        });
        (even, odd)
    }

    /// Scratch of one run of the stack: both ping-pong buffers.
    pub(crate) fn act_len(&self, frames: usize) -> usize {
        let (a, b) = self.ping_pong(frames);
        a + b
    }

    /// Fewest input frames the network can take.
    pub fn min_frames(&self) -> usize {
        (1..100_000)
            .find(|&t| self.out_len(t).is_some())
            .unwrap_or(usize::MAX)
    }
}

/// The four networks, the statistics and the leaky-ReLU slope.
#[derive(Clone, Copy, Debug)]
pub struct Arch {
    pub motion: Net,
    pub body: Net,
    pub view: Net,
    pub decoder: Net,
    pub slope: f32,
    /// Storage offsets of `meanpose` and `stdpose`, each `(15, 3)`.
    pub(crate) mean: usize,
    pub(crate) std: usize,
    /// `f32`s of model storage the weights need.
    pub storage_len: usize,
}

fn meta<'a>(
    st: &SafeTensors<'a>,
    part: Part,
    key: &'static str,
    full: &mut [u8; 48],
) -> Option<&'a str> {
    let p = part.prefix().as_bytes();
    let k = key.as_bytes();
    full[..p.len()].copy_from_slice(p);
    full[p.len()] = b'.';
    full[p.len() + 1..p.len() + 1 + k.len()].copy_from_slice(k);
    let s = core::str::from_utf8(&full[..p.len() + 1 + k.len()]).ok()?;
    st.metadata(s)
}

fn bad_meta(part: Part, reason: &'static str) -> Error {
    Error::BadMetadata {
        key: Name::new(part.prefix()),
        reason,
    }
}

fn meta_uint(st: &SafeTensors<'_>, part: Part, key: &'static str, default: usize) -> Result<usize> {
    let mut buf = [0u8; 48];
    match meta(st, part, key, &mut buf) {
        None => Ok(default),
        Some(v) => v
            .trim()
            .parse::<usize>()
            .ok()
            .filter(|&n| n <= 1024)
            .ok_or(bad_meta(
                part,
                "stride/padding must be an integer in 0..=1024",
            )),
    }
}

fn meta_pool(
    st: &SafeTensors<'_>,
    part: Part,
    key: &'static str,
    default: Option<Pool>,
) -> Result<Option<Pool>> {
    let mut buf = [0u8; 48];
    match meta(st, part, key, &mut buf).map(str::trim) {
        None => Ok(default),
        Some("none" | "null" | "None" | "") => Ok(None),
        Some("avg" | "AvgPool1d" | "avg_pool1d") => Ok(Some(Pool::Avg)),
        Some("max" | "MaxPool1d" | "max_pool1d") => Ok(Some(Pool::Max)),
        Some(_) => Err(bad_meta(part, "pool must be none, avg or max")),
    }
}

/// Formats `"{prefix}.model.{index}.{suffix}"` into `buf`.
pub(crate) fn tensor_name<'b>(
    buf: &'b mut [u8; 64],
    part: Part,
    index: usize,
    suffix: &str,
) -> &'b str {
    struct W<'b>(&'b mut [u8; 64], usize);
    impl core::fmt::Write for W<'_> {
        fn write_str(&mut self, s: &str) -> core::fmt::Result {
            let end = self.1 + s.len();
            if end > self.0.len() {
                return Err(core::fmt::Error);
            }
            self.0[self.1..end].copy_from_slice(s.as_bytes());
            self.1 = end;
            Ok(())
        }
    }
    let mut w = W(buf, 0);
    let _ = core::fmt::write(
        &mut w,
        format_args!("{}.model.{}.{}", part.prefix(), index, suffix),
    );
    let n = w.1;
    core::str::from_utf8(&buf[..n]).unwrap_or("")
}

pub(crate) fn float_tensor<'a>(t: TensorView<'a>, name: &str) -> Result<TensorView<'a>> {
    match t.dtype {
        crate::loader::Dtype::Other(_) => Err(Error::BadTensor {
            name: Name::new(name),
            reason: "dtype must be F32, F16, BF16 or F64",
        }),
        _ => Ok(t),
    }
}

/// Index in `nn.Sequential` of conv `i`, given the module pattern of the network.
pub(crate) fn conv_index(part: Part, i: usize, pooled: bool, n_layers_hint: usize) -> usize {
    match part {
        Part::Decoder => {
            // up, pad, conv, [dropout if i < 2], [lrelu unless last]
            let mut idx = 0;
            for j in 0..i {
                idx += 3 + usize::from(j < 2) + usize::from(j + 1 != n_layers_hint);
            }
            idx + 2
        }
        _ => i * if pooled { 4 } else { 3 } + 1,
    }
}

impl Arch {
    /// The network of `part`.
    pub(crate) fn encoder(&self, part: Part) -> &Net {
        match part {
            Part::Motion => &self.motion,
            Part::Body => &self.body,
            Part::View => &self.view,
            Part::Decoder => &self.decoder,
        }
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

    /// Frames the decoder writes for a motion code of `code_len` (`code_len · 2^layers`).
    pub fn decoded_len(&self, code_len: usize) -> Result<usize> {
        check_frames(code_len)?;
        self.decoder
            .out_len(code_len)
            .ok_or_else(|| Error::SequenceTooShort {
                frames: code_len,
                min: self.decoder.min_frames(),
            })
    }

    /// Checks that `frames` suits the motion encoder and decoder (output as long as input).
    pub(crate) fn check_motion_frames(&self, frames: usize) -> Result<usize> {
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

    /// Reads and validates the architecture of a weight file. `storage_len` is then the
    /// number of `f32`s [`crate::Model::load`] needs. With `keep16`, a 16-bit file's weights
    /// stay 16-bit in the kernel layout, else they are widened to `f32`
    /// ([`Isa::keeps_16bit_weights`](crate::kernels::Isa::keeps_16bit_weights)).
    pub fn from_file(st: &SafeTensors<'_>, keep16: bool) -> Result<Arch> {
        let mut next = 0usize;
        let motion = Self::read_net(st, Part::Motion, &mut next, 0, keep16)?;
        let body = Self::read_net(st, Part::Body, &mut next, 0, keep16)?;
        let view = Self::read_net(st, Part::View, &mut next, 0, keep16)?;
        let decoder = Self::read_net(st, Part::Decoder, &mut next, motion.out_channels(), keep16)?;

        let slope = match st.metadata("leaky_relu_slope") {
            None => 0.2,
            Some(v) => v
                .trim()
                .parse::<f32>()
                .ok()
                .filter(|s| s.is_finite())
                .ok_or(Error::BadMetadata {
                    key: Name::new("leaky_relu_slope"),
                    reason: "must be a finite number",
                })?,
        };
        let bad = |part: Part, reason| Error::BadTensor {
            name: Name::new(part.prefix()),
            reason,
        };
        // What an architecture may read (the learning space, `skeleton::learning`): the motion encoder all 30 learning-space
        // channels; body and view the 28 joint channels (the official model) or all 30.
        // Anything else (a transposed `[out, k, in]` weight reads as another network) is
        // refused rather than run.
        if motion.in_channels() != 2 * JOINTS {
            return Err(bad(
                Part::Motion,
                "must read the 30 learning-space channels",
            ));
        }
        for (part, net) in [(Part::Body, &body), (Part::View, &view)] {
            if net.in_channels() != 2 * JOINTS - 2 && net.in_channels() != 2 * JOINTS {
                return Err(bad(
                    part,
                    "must read 28 (joints, no velocity) or 30 channels",
                ));
            }
            if net.global.is_none() {
                return Err(bad_meta(part, "global_pool must be avg or max"));
            }
        }
        let code = motion.out_channels() + body.out_channels() + view.out_channels();
        if decoder.in_channels() != code {
            return Err(bad(
                Part::Decoder,
                "input channels differ from motion + body + view codes",
            ));
        }
        if decoder.layers()[0].cout > MAX_FOLDED_BIAS {
            return Err(bad(Part::Decoder, "first layer wider than 4096 channels"));
        }
        if decoder.out_channels() != 3 * JOINTS {
            return Err(bad(
                Part::Decoder,
                "must output 45 channels (15 joints x 3)",
            ));
        }
        let mean = next;
        let std = mean + 3 * JOINTS;
        Ok(Arch {
            motion,
            body,
            view,
            decoder,
            slope,
            mean,
            std,
            storage_len: std + 3 * JOINTS,
        })
    }

    /// Reads one network's layers and lays out their storage from `next` on. For the
    /// decoder, `motion_channels` is where its time-constant inputs start.
    fn read_net(
        st: &SafeTensors<'_>,
        part: Part,
        next: &mut usize,
        motion_channels: usize,
        keep16: bool,
    ) -> Result<Net> {
        let (stride, pad, pool, global) = match part {
            Part::Motion => (2, 3, None, None),
            Part::Body => (1, 2, Some(Pool::Avg), Some(Pool::Avg)),
            Part::View => (1, 2, Some(Pool::Max), Some(Pool::Max)),
            Part::Decoder => (1, usize::MAX, None, None),
        };
        let encoder = part != Part::Decoder;
        let (stride, pool, global) = if encoder {
            (
                meta_uint(st, part, "stride", stride)?,
                meta_pool(st, part, "conv_pool", pool)?,
                meta_pool(st, part, "global_pool", global)?,
            )
        } else {
            (1, None, None)
        };
        if stride == 0 {
            return Err(bad_meta(part, "stride must be at least 1"));
        }

        // The decoder's module indices depend on the layer count: find it first.
        let mut n = 0;
        let mut buf = [0u8; 64];
        if part == Part::Decoder {
            for guess in 1..=MAX_LAYERS {
                let all = (0..guess).all(|i| {
                    let name =
                        tensor_name(&mut buf, part, conv_index(part, i, false, guess), "weight");
                    matches!(st.tensor(name), Ok(Some(_)))
                });
                if all {
                    n = guess;
                }
            }
        } else {
            while n < MAX_LAYERS {
                let name = tensor_name(
                    &mut buf,
                    part,
                    conv_index(part, n, pool.is_some(), 0),
                    "weight",
                );
                if st.tensor(name)?.is_none() {
                    break;
                }
                n += 1;
            }
        }
        if n == 0 {
            let name = tensor_name(
                &mut buf,
                part,
                conv_index(part, 0, pool.is_some(), 1),
                "weight",
            );
            return Err(Error::MissingTensor(Name::new(name)));
        }

        let mut layers = [Layer {
            cin: 0,
            cout: 0,
            k: 0,
            stride: 0,
            pad: 0,
            w: 0,
            b: 0,
            up: None,
            packed: 0,
            bias_p: 0,
            wfmt: packed::WFormat::F32,
            const_from: 0,
            wsum: None,
        }; MAX_LAYERS];
        for (i, layer) in layers[..n].iter_mut().enumerate() {
            let idx = conv_index(part, i, pool.is_some(), n);
            let wname = tensor_name(&mut buf, part, idx, "weight");
            let w = float_tensor(st.require(wname)?, wname)?;
            let [cout, cin, k] = match *w.shape() {
                [o, i, k] if o > 0 && i > 0 && k > 0 => [o, i, k],
                _ => {
                    return Err(Error::BadTensor {
                        name: Name::new(wname),
                        reason: "conv weight must be (out, in, kernel), all non-zero",
                    })
                }
            };
            let bname = tensor_name(&mut buf, part, idx, "bias");
            let b = float_tensor(st.require(bname)?, bname)?;
            if b.shape() != [cout] {
                return Err(Error::BadTensor {
                    name: Name::new(bname),
                    reason: "bias must be (out,) matching its weight",
                });
            }
            let pad_l = if encoder {
                meta_uint(st, part, "padding", pad)?
            } else {
                meta_uint(st, part, "padding", (k - 1) / 2)?
            };
            *layer = Layer {
                cin,
                cout,
                k,
                stride,
                pad: pad_l,
                w: 0,
                b: 0,
                up: None,
                packed: 0,
                bias_p: 0,
                const_from: 0,
                wsum: None,
                wfmt: match w.dtype {
                    crate::loader::Dtype::F16 if keep16 => packed::WFormat::F16,
                    crate::loader::Dtype::BF16 if keep16 => packed::WFormat::Bf16,
                    _ => packed::WFormat::F32,
                },
            };
        }
        for i in 1..n {
            if layers[i].cin != layers[i - 1].cout {
                let name = tensor_name(
                    &mut buf,
                    part,
                    conv_index(part, i, pool.is_some(), n),
                    "weight",
                );
                return Err(Error::BadTensor {
                    name: Name::new(name),
                    reason: "input channels differ from the previous layer's output",
                });
            }
        }
        // Storage offsets.
        for (i, layer) in layers[..n].iter_mut().enumerate() {
            layer.w = *next;
            *next += layer.cout * layer.cin * layer.k;
            layer.b = *next;
            *next += layer.cout;
            if !encoder {
                let taps = UpTaps::new(layer.k, layer.pad).ok_or(Error::BadTensor {
                    name: Name::new(part.prefix()),
                    reason: "decoder kernel too large",
                })?;
                layer.up = Some((taps, *next));
                *next += layer.cout * layer.cin * 2 * taps.width();
                // The first layer folds its time-constant inputs (body, view codes) into
                // its bias: their kernel sums, as a one-tap packed layer.
                let cm = motion_channels;
                if i == 0 && cm > 0 && cm < layer.cin {
                    layer.const_from = cm;
                    layer.wsum = Some(*next);
                    *next += packed::packed_len(layer.cout, layer.cin - cm, 1);
                }
            }
            layer.packed = *next;
            *next += layer.wfmt.slots(packed::packed_len(
                layer.cout,
                layer.packed_cin(),
                layer.packed_taps(),
            ));
            layer.bias_p = *next;
            *next += layer.cout.div_ceil(packed::NB) * packed::NB;
        }
        // Refuse tensors of this network that the layer pattern does not use: they mean the
        // metadata (pool kinds) does not match the weights.
        let mut prefix = [0u8; 64];
        let plen = part.prefix().len();
        prefix[..plen].copy_from_slice(part.prefix().as_bytes());
        prefix[plen] = b'.';
        let prefix = core::str::from_utf8(&prefix[..plen + 1]).unwrap_or("");
        let mut stray = None;
        st.for_each(|name, _| {
            if name.starts_with(prefix) {
                let used = (0..n).any(|i| {
                    let idx = conv_index(part, i, pool.is_some(), n);
                    let mut b1 = [0u8; 64];
                    let mut b2 = [0u8; 64];
                    name == tensor_name(&mut b1, part, idx, "weight")
                        || name == tensor_name(&mut b2, part, idx, "bias")
                });
                if !used && stray.is_none() {
                    stray = Some(Name::new(name));
                }
            }
            Ok(())
        })?;
        if let Some(name) = stray {
            return Err(Error::BadTensor {
                name,
                reason: "not part of the network's layer pattern (check conv_pool metadata)",
            });
        }
        Ok(Net {
            layers,
            n,
            pool,
            global,
            upsample: !encoder,
        })
    }
}
