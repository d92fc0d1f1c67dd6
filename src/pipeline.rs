//! From pixels to pixels: the official `infer_pair.py` flow (preprocess both sequences,
//! `cross2d(source, target, source)`, postprocess), generalised to any lengths, units and
//! an optional novel view.
//!
//! Lengths: the output has the source's length, and the target's body code is pooled over
//! its whole clip. A source whose length the motion encoder and decoder do not map onto
//! itself (the official model: not a multiple of 8, or under 16) is extended to the next
//! valid length by mirroring its learning-space frames (the reflection the network itself
//! pads with), run, and cropped back; a source or target shorter than the view or body
//! encoder can take (22 frames for the official model) is mirrored up to that length for
//! that encoder. Equal lengths that are multiples of 8 from 24 up run unpadded and give the
//! official numbers. Nothing is cut unless [`Options::official_length`] asks for
//! `infer_pair`'s cut to `8·⌊min(Ts, Tt, 120) / 8⌋` leading frames.

#![forbid(unsafe_code)]

use crate::error::{check_finite, check_len, Error, Result};
use crate::geometry::rotate_and_project;
use crate::model::plan::{Code, Input, Regions, RetargetPlan};
use crate::model::{check_frames, check_ws, drop_depth, Model, Part};
use crate::reading::Edges;
pub use crate::reading::Reading;
use crate::skeleton::{
    add_reading, choice_scratch_len, choose_speeds, flip, hold_edges, postprocess,
    preprocess_prefix, slow_down, unit_for_height, HIP, JOINTS, LEARN_2D, LEARN_3D,
};

/// Units of the retargeted output.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Units {
    /// What the official `infer_pair.py` returns: the source's 512-px-high units.
    #[default]
    Official,
    /// Source-frame pixels.
    Source,
    /// Target-frame pixels, the hip track starting at the target's first hip position.
    Target,
}

/// How to run [`Pipeline::retarget_pixels`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Options {
    /// Height in pixels of the source's frame (its scale is `512 / height`), within
    /// [`FRAME_HEIGHT_RANGE`](crate::skeleton::FRAME_HEIGHT_RANGE) (1 to 1e6).
    pub source_height: f64,
    /// Height in pixels of the target's frame, in the same range.
    pub target_height: f64,
    /// Units of the output.
    pub units: Units,
    /// Novel view: angles `(ax, ay, az)` in radians relative to the body basis (official
    /// `rotate_and_maybe_project_world`; `az` turns about the vertical, `ay` is ignored).
    /// The hip track starts where it does without a view.
    pub angles: Option<[f64; 3]>,
    /// Cut both sequences to `8·⌊min(Ts, Tt, 120) / 8⌋` leading frames, as `infer_pair` does.
    pub official_length: bool,
    /// How the network reads the source ([`Reading`]): [`Reading::plain`] (the default) is
    /// the official computation, one run; the other readings cost more runs for lower error
    /// (README, "Readings"). Streams have their own options, without one.
    pub reading: Reading,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            source_height: 512.0,
            target_height: 512.0,
            units: Units::Official,
            angles: None,
            official_length: false,
            reading: Reading::plain(),
        }
    }
}

/// The lengths one pipeline run works with.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Plan {
    /// Source frames used, which is also the number of output frames.
    pub source: usize,
    /// Target frames used.
    pub target: usize,
    /// Length the motion encoder and decoder run on (the source, with its held edges under
    /// [`Edges::Hold`], mirrored up to it; the slowest reading's, the longest, when
    /// [`Reading::speeds`] reads it slowed down).
    pub motion: usize,
    /// Length the view encoder runs on (the longer reading's, as `motion`).
    pub view: usize,
    /// Length the body encoder runs on.
    pub body: usize,
}

/// A target performer encoded once ([`Pipeline::encode_target`]); its pooled body code lives
/// in the caller's buffer beside it. Reuse both for any number of sources.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TargetInfo {
    /// The target's frame scale, `512 / height`.
    pub unit: f64,
    /// The target's first hip position in target pixels (the anchor of [`Units::Target`]).
    pub hip0: [f64; 2],
}

/// What a pixel-pipeline run writes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Output {
    /// `(15, 2, n)` joints in the frame's pixel axes (y down), seen from `opts.angles`.
    Pixels,
    /// `(15, 3, n)` joints of the decoder's 3D reading: right-handed, y up (see
    /// [`Pipeline::retarget_joints3d`]).
    Joints3d,
}

impl Output {
    fn dims(self) -> usize {
        match self {
            Output::Pixels => 2,
            Output::Joints3d => 3,
        }
    }
}

/// `(1 - alpha)·a + alpha·b`, element by element: a point between two codes (body or view)
/// of the same model, for [`Pipeline::retarget_pixels_codes`]. `alpha` outside [0, 1]
/// extrapolates.
pub fn interpolate_codes(a: &[f32], b: &[f32], alpha: f32, out: &mut [f32]) -> Result<()> {
    check_len(b.len(), a.len(), "codes must have the same length")?;
    check_len(out.len(), a.len(), "output must have the codes' length")?;
    if !alpha.is_finite() {
        return Err(Error::NonFinite("alpha"));
    }
    check_finite(a, "code")?;
    check_finite(b, "code")?;
    for ((o, &x), &y) in out.iter_mut().zip(a).zip(b) {
        *o = (1.0 - alpha) * x + alpha * y;
    }
    Ok(())
}

/// Mirror-extends `(C, len)` rows to `(C, len2)` (`len2 ≥ len`), reflecting without
/// repeating the edge frame, as `ReflectionPad1d` does, as often as needed.
pub(crate) fn extend_reflect(src: &[f32], len: usize, dst: &mut [f32], len2: usize) {
    let period = 2 * (len - 1);
    let head = len.min(len2);
    for (s, d) in src.chunks_exact(len).zip(dst.chunks_exact_mut(len2)) {
        // The samples themselves, then (only past the end) their reflection: no division
        // per sample in the common case of a clip already long enough.
        d[..head].copy_from_slice(&s[..head]);
        for (t, v) in d.iter_mut().enumerate().skip(head) {
            let m = if period == 0 { 0 } else { t % period };
            *v = s[if m < len { m } else { period - m }];
        }
    }
}

/// The pixel pipeline of a model, from 2D joints in pixels to the retargeted joints: the
/// target's encoding, offline runs of whole clips (2D and 3D), the view code and the live
/// [`Stream`](crate::stream::Stream). It borrows the model ([`Model::pipeline`]) and adds
/// no state: make one wherever it is needed.
#[derive(Clone, Copy, Debug)]
pub struct Pipeline<'m, S> {
    pub(crate) model: &'m Model<S>,
}

impl<S: AsRef<[f32]>> Model<S> {
    /// The pixel pipeline on this model: [`Pipeline`].
    pub fn pipeline(&self) -> Pipeline<'_, S> {
        Pipeline { model: self }
    }
}

impl<'m, S: AsRef<[f32]>> Pipeline<'m, S> {
    /// The lengths [`Pipeline::retarget_pixels`] uses for a source of `ts` and a target of `tt`.
    pub fn plan(&self, ts: usize, tt: usize, opts: &Options) -> Result<Plan> {
        if ts == 0 || tt == 0 {
            return Err(Error::SequenceTooShort {
                frames: ts.min(tt),
                min: 1,
            });
        }
        let (source, target) = if opts.official_length {
            let l = 8 * (ts.min(tt).min(120) / 8);
            if l == 0 {
                return Err(Error::SequenceTooShort {
                    frames: ts.min(tt),
                    min: 8,
                });
            }
            (l, l)
        } else {
            (ts, tt)
        };
        let big = self.longest_reading(source, opts, false)?;
        Ok(Plan {
            source,
            target,
            motion: big.tm,
            view: big.tv,
            body: target.max(self.model.arch().body.min_frames()),
        })
    }

    /// The network's reading of an `n`-frame source at speed `1 / slow` (`slow` 1 to 3):
    /// its frames, the held edges around them, and the lengths the network runs on.
    fn reading(
        &self,
        n: usize,
        slow: usize,
        opts: &Options,
        view_given: bool,
    ) -> Result<NetReading> {
        let len = n
            .checked_sub(1)
            .ok_or(Error::SequenceTooShort { frames: 0, min: 1 })?
            .checked_mul(slow)
            .and_then(|f| f.checked_add(1))
            .ok_or(Error::InvalidArgument("sequence too long"))?;
        let (h, run) = self.held(len, opts)?;
        let (tm, tv) = (
            self.model.arch().motion_frames_at_least(run)?,
            run.max(self.model.arch().view.min_frames()),
        );
        let view = if view_given {
            Code::Given
        } else {
            Code::Encode(tv)
        };
        let net = self.model.retarget_plan(tm, view, Code::Given, 1)?;
        Ok(NetReading {
            slow,
            len,
            h,
            run,
            tm,
            tv,
            net,
        })
    }

    /// The longest of the readings `opts` asks for (the slowest).
    fn longest_reading(&self, n: usize, opts: &Options, view_given: bool) -> Result<NetReading> {
        let slow = *opts.reading.slowdowns().last().unwrap_or(&1);
        self.reading(n, slow, opts, view_given)
    }

    /// Workspace of the source side of a run of `n` frames: the network's inputs at the
    /// longest reading, the postprocessing and ensemble scratch, and the largest plan.
    fn source_ws_len(
        &self,
        n: usize,
        opts: &Options,
        kind: Output,
        view_given: bool,
    ) -> Result<usize> {
        let big = self.longest_reading(n, opts, view_given)?;
        let mut net = 0;
        for &slow in opts.reading.slowdowns() {
            net = net.max(self.reading(n, slow, opts, view_given)?.net.workspace_len());
        }
        let k = opts.reading.chosen();
        if k > 0 {
            // The source's own body (and, with a given view, view) code is encoded in the
            // network's region first (room for both either way, so that the query without a
            // view code covers a run with one).
            net = net
                .max(self.target_workspace_len(n)?)
                .max(self.source_view_workspace_len(n)?);
        }
        let members = opts.reading.flip_set(view_given).len() * opts.reading.slowdowns().len();
        Ok(LEARN_2D * (big.tm + big.tv)
            + Self::post_len(n, opts, kind)
            + self.ensemble_len(n, big.run, members, k)
            + net)
    }

    /// Frames held at each edge of a source of `n` frames, and the length the network then
    /// reads (`n` plus both holds).
    fn held(&self, n: usize, opts: &Options) -> Result<(usize, usize)> {
        let h = if opts.reading.edges == Edges::Hold {
            self.model
                .arch()
                .motion
                .layers()
                .iter()
                .map(|l| l.stride)
                .product()
        } else {
            0
        };
        let run = h
            .checked_mul(2)
            .and_then(|d| d.checked_add(n))
            .ok_or(Error::InvalidArgument("sequence too long"))?;
        check_frames(run)?;
        Ok((h, run))
    }

    /// Workspace (`f32`s) of [`Pipeline::encode_target`] for a target of `tt` frames.
    pub fn target_workspace_len(&self, tt: usize) -> Result<usize> {
        if tt == 0 {
            return Err(Error::SequenceTooShort { frames: 0, min: 1 });
        }
        check_frames(tt)?;
        let tb = tt.max(self.model.arch().body.min_frames());
        Ok(LEARN_2D * (tt + tb) + self.model.body_workspace_len(tb)?)
    }

    /// Encodes a target performer once: `target` `(15, 2, tt)` pixels from a frame of
    /// `height` pixels → its pooled body code into `body` (`code_channels(Part::Body)`
    /// values), pooled over the whole clip.
    pub fn encode_target(
        &self,
        target: &[f32],
        tt: usize,
        height: f64,
        body: &mut [f32],
        ws: &mut [f32],
    ) -> Result<TargetInfo> {
        self.encode_target_prefix(target, tt, tt, height, body, ws)
    }

    fn encode_target_prefix(
        &self,
        target: &[f32],
        raw_frames: usize,
        tt: usize,
        height: f64,
        body: &mut [f32],
        ws: &mut [f32],
    ) -> Result<TargetInfo> {
        check_ws(ws, self.target_workspace_len(tt)?)?;
        check_len(
            target.len(),
            JOINTS * 2 * raw_frames,
            "target must be (15, 2, frames)",
        )?;
        check_len(
            body.len(),
            self.model.arch().code_channels(Part::Body),
            "body code must hold the body channels",
        )?;
        let unit = unit_for_height(height)?;
        let tb = tt.max(self.model.arch().body.min_frames());
        let (tmp, rest) = ws.split_at_mut(LEARN_2D * tt);
        let (padded, rest) = rest.split_at_mut(LEARN_2D * tb);
        let start = preprocess_prefix(target, raw_frames, tt, unit, self.model.stats(), tmp)?;
        extend_reflect(tmp, tt, padded, tb);
        self.model.body_code_into(padded, tb, body, rest)?;
        Ok(TargetInfo {
            unit,
            hip0: [start[0] / unit, start[1] / unit],
        })
    }

    /// Workspace of [`Pipeline::retarget_pixels_with`] for a source of `ts` frames (options
    /// that run refuses are refused here too).
    pub fn source_workspace_len(&self, ts: usize, opts: &Options) -> Result<usize> {
        check_onto_target(opts)?;
        self.source_len(ts, opts, Output::Pixels)
    }

    /// Workspace of [`Pipeline::retarget_joints3d_with`] for a source of `ts` frames (options
    /// that run refuses are refused here too).
    pub fn source_joints3d_workspace_len(&self, ts: usize, opts: &Options) -> Result<usize> {
        check_onto_target(opts)?;
        self.source_len(ts, opts, Output::Joints3d)
    }

    fn source_len(&self, ts: usize, opts: &Options, kind: Output) -> Result<usize> {
        check_output(opts, kind)?;
        if ts == 0 {
            return Err(Error::SequenceTooShort { frames: 0, min: 1 });
        }
        check_frames(ts)?;
        // One size for a run with the source's own view code and one given (the query is
        // exact for both: each refuses a float less).
        Ok(self
            .source_ws_len(ts, opts, kind, false)?
            .max(self.source_ws_len(ts, opts, kind, true)?))
    }

    /// The scratch of several readings (`members`): the preprocessed source and one
    /// reading's output at the longest reading's `run` frames, and their sum at `n` (one sum
    /// per speed when `k` speeds are chosen among, with the sums of the source's
    /// reconstructions, its body and view codes, its rows and the choice's scratch).
    fn ensemble_len(&self, n: usize, run: usize, members: usize, k: usize) -> usize {
        if members == 1 {
            return 0;
        }
        let mut len = (LEARN_2D + LEARN_3D) * run + LEARN_3D * n * k.max(1);
        if k > 0 {
            len += LEARN_3D * n * k
                + self.model.arch().code_channels(Part::Body)
                + self.model.arch().code_channels(Part::View)
                + LEARN_2D * n
                + choice_scratch_len(n, k);
        }
        len
    }

    /// Postprocessing scratch: the novel view's 3D learning rows and world joints, or the
    /// 3D output's learning rows.
    fn post_len(n: usize, opts: &Options, kind: Output) -> usize {
        match (kind, opts.angles) {
            (Output::Joints3d, _) => LEARN_3D * n,
            (Output::Pixels, Some(_)) => 2 * LEARN_3D * n,
            (Output::Pixels, None) => 0,
        }
    }

    /// Workspace (`f32`s) of [`Pipeline::retarget_pixels`].
    pub fn pipeline_workspace_len(&self, ts: usize, tt: usize, opts: &Options) -> Result<usize> {
        self.pipeline_len(ts, tt, opts, Output::Pixels)
    }

    /// Workspace (`f32`s) of [`Pipeline::retarget_joints3d`].
    pub fn joints3d_workspace_len(&self, ts: usize, tt: usize, opts: &Options) -> Result<usize> {
        self.pipeline_len(ts, tt, opts, Output::Joints3d)
    }

    fn pipeline_len(&self, ts: usize, tt: usize, opts: &Options, kind: Output) -> Result<usize> {
        let p = self.plan(ts, tt, opts)?;
        let target = self.target_workspace_len(p.target)?;
        let source = self.source_len(p.source, opts, kind)?;
        Ok(self.model.arch().code_channels(Part::Body) + target.max(source))
    }

    /// Retargets raw pixel sequences: `source` `(15, 2, ts)`, `target` `(15, 2, tt)` →
    /// `out` `(15, 2, plan.source)` (`ts` frames unless `official_length`). Returns the
    /// number of frames written. Equal to [`Pipeline::encode_target`] followed by
    /// [`Pipeline::retarget_pixels_with`].
    #[allow(clippy::too_many_arguments)]
    pub fn retarget_pixels(
        &self,
        source: &[f32],
        ts: usize,
        target: &[f32],
        tt: usize,
        opts: &Options,
        out: &mut [f32],
        ws: &mut [f32],
    ) -> Result<usize> {
        self.pixels_run(source, ts, target, tt, opts, Output::Pixels, out, ws)
    }

    /// [`Pipeline::retarget_pixels`] returning the decoder's 3D joints `(15, 3, plan.source)`
    /// instead of their projection, for an engine to animate a 3D character. The frame is
    /// right-handed with y up: x is the image's x, y the negated image y, z the network's
    /// depth negated (towards the camera); units as `opts.units` (the hip track, x and y, is
    /// the 2D result's, negated in y; with [`Units::Target`] depth is in target pixels from
    /// the first hip). `opts.angles` is refused (a 3D character is turned by the engine; the
    /// [`crate::geometry`] functions work in the decoder's own axes, not these).
    /// [`crate::geometry::joints3d_to_metres`] rescales to metres. The depth axis is the
    /// network's own (learned through the rotation terms of training), so "right-handed"
    /// holds for a model whose depth points away from the camera; the README says how the
    /// bundled demo model's depth fares.
    #[allow(clippy::too_many_arguments)]
    pub fn retarget_joints3d(
        &self,
        source: &[f32],
        ts: usize,
        target: &[f32],
        tt: usize,
        opts: &Options,
        out: &mut [f32],
        ws: &mut [f32],
    ) -> Result<usize> {
        self.pixels_run(source, ts, target, tt, opts, Output::Joints3d, out, ws)
    }

    #[allow(clippy::too_many_arguments)]
    fn pixels_run(
        &self,
        source: &[f32],
        ts: usize,
        target: &[f32],
        tt: usize,
        opts: &Options,
        kind: Output,
        out: &mut [f32],
        ws: &mut [f32],
    ) -> Result<usize> {
        let p = self.plan(ts, tt, opts)?;
        check_ws(ws, self.pipeline_len(ts, tt, opts, kind)?)?;
        check_len(
            source.len(),
            JOINTS * 2 * ts,
            "source must be (15, 2, frames)",
        )?;
        let (body, rest) = ws.split_at_mut(self.model.arch().code_channels(Part::Body));
        let info =
            self.encode_target_prefix(target, tt, p.target, opts.target_height, body, rest)?;
        self.retarget_prefix(
            source,
            ts,
            p.source,
            &[(&*body, &info)],
            None,
            opts,
            kind,
            out,
            rest,
        )
    }

    /// Retargets `source` `(15, 2, ts)` onto a target encoded by [`Pipeline::encode_target`]
    /// (`body`, `target`), writing `(15, 2, ts)`. `opts.target_height` is unused (the
    /// target's scale is in `target`) and `opts.official_length` is refused (its cut needs
    /// the target clip: use [`Pipeline::retarget_pixels`]).
    #[allow(clippy::too_many_arguments)]
    pub fn retarget_pixels_with(
        &self,
        source: &[f32],
        ts: usize,
        body: &[f32],
        target: &TargetInfo,
        opts: &Options,
        out: &mut [f32],
        ws: &mut [f32],
    ) -> Result<usize> {
        self.retarget_onto(
            source,
            ts,
            body,
            None,
            target,
            opts,
            Output::Pixels,
            out,
            ws,
        )
    }

    /// [`Pipeline::retarget_pixels_with`] returning 3D joints `(15, 3, ts)`, as
    /// [`Pipeline::retarget_joints3d`] does.
    #[allow(clippy::too_many_arguments)]
    pub fn retarget_joints3d_with(
        &self,
        source: &[f32],
        ts: usize,
        body: &[f32],
        target: &TargetInfo,
        opts: &Options,
        out: &mut [f32],
        ws: &mut [f32],
    ) -> Result<usize> {
        self.retarget_onto(
            source,
            ts,
            body,
            None,
            target,
            opts,
            Output::Joints3d,
            out,
            ws,
        )
    }

    /// [`Pipeline::retarget_pixels_with`] with a given view code too (`code_channels(View)`
    /// values) instead of the source's own: to hold a view fixed, or to interpolate views
    /// ([`interpolate_codes`]) as in the paper's latent-space figures.
    #[allow(clippy::too_many_arguments)]
    pub fn retarget_pixels_codes(
        &self,
        source: &[f32],
        ts: usize,
        body: &[f32],
        view: &[f32],
        target: &TargetInfo,
        opts: &Options,
        out: &mut [f32],
        ws: &mut [f32],
    ) -> Result<usize> {
        self.retarget_onto(
            source,
            ts,
            body,
            Some(view),
            target,
            opts,
            Output::Pixels,
            out,
            ws,
        )
    }

    /// The checks every run onto given codes makes: the body code (and the view code, if
    /// given) of this model's sizes and finite, the target info finite with a positive unit.
    pub(crate) fn check_codes(
        &self,
        body: &[f32],
        view: Option<&[f32]>,
        target: &TargetInfo,
    ) -> Result<()> {
        check_len(
            body.len(),
            self.model.arch().code_channels(Part::Body),
            "body code must hold the body channels",
        )?;
        check_finite(body, "body code")?;
        if let Some(v) = view {
            check_len(
                v.len(),
                self.model.arch().code_channels(Part::View),
                "view code must hold the view channels",
            )?;
            check_finite(v, "view code")?;
        }
        if !(target.unit.is_finite() && target.unit > 0.0)
            || target.hip0.iter().any(|v| !v.is_finite())
        {
            return Err(Error::InvalidArgument(
                "target info must be finite with a positive unit",
            ));
        }
        Ok(())
    }

    /// The checks of an encoded target's run, then the run.
    #[allow(clippy::too_many_arguments)]
    fn retarget_onto(
        &self,
        source: &[f32],
        ts: usize,
        body: &[f32],
        view: Option<&[f32]>,
        target: &TargetInfo,
        opts: &Options,
        kind: Output,
        out: &mut [f32],
        ws: &mut [f32],
    ) -> Result<usize> {
        check_onto_target(opts)?;
        self.check_codes(body, view, target)?;
        check_ws(ws, self.source_len(ts, opts, kind)?)?;
        self.retarget_prefix(source, ts, ts, &[(body, target)], view, opts, kind, out, ws)
    }

    /// [`Pipeline::retarget_pixels_with`] of one source onto several encoded targets
    /// (`(body, target)` each), writing their `(15, 2, ts)` results one after another into
    /// `out`, each bit-identical to its own run. With a plain or fast reading the encoders
    /// run once and only the decoder once per target; other readings run each target in
    /// turn. The workspace is [`Pipeline::source_workspace_len`]'s, whatever the count.
    #[allow(clippy::too_many_arguments)]
    pub fn retarget_pixels_many(
        &self,
        source: &[f32],
        ts: usize,
        targets: &[(&[f32], &TargetInfo)],
        opts: &Options,
        out: &mut [f32],
        ws: &mut [f32],
    ) -> Result<usize> {
        check_onto_target(opts)?;
        if targets.is_empty() {
            return Err(Error::InvalidArgument("no target to retarget onto"));
        }
        for (body, target) in targets {
            self.check_codes(body, None, target)?;
        }
        check_ws(ws, self.source_len(ts, opts, Output::Pixels)?)?;
        self.retarget_prefix(source, ts, ts, targets, None, opts, Output::Pixels, out, ws)
    }

    /// The first `n` of `raw_frames` source frames onto each of `targets`, their results one
    /// after another in `out`.
    #[allow(clippy::too_many_arguments)]
    fn retarget_prefix(
        &self,
        source: &[f32],
        raw_frames: usize,
        n: usize,
        targets: &[(&[f32], &TargetInfo)],
        view: Option<&[f32]>,
        opts: &Options,
        kind: Output,
        out: &mut [f32],
        ws: &mut [f32],
    ) -> Result<usize> {
        check_output(opts, kind)?;
        if n == 0 {
            return Err(Error::SequenceTooShort { frames: 0, min: 1 });
        }
        // The lengths, once (`source_ws_len` sizes the same layout). Each reading of the
        // network reads its `run` frames: the source (at its speed) and its held edges.
        let view_given = view.is_some();
        let big = self.longest_reading(n, opts, view_given)?;
        let (flips, speeds) = (opts.reading.flip_set(view_given), opts.reading.slowdowns());
        let members = flips.len() * speeds.len();
        let k = opts.reading.chosen();
        let (post, ens) = (
            Self::post_len(n, opts, kind),
            self.ensemble_len(n, big.run, members, k),
        );
        check_ws(ws, self.source_ws_len(n, opts, kind, view_given)?)?;
        check_len(
            source.len(),
            JOINTS * 2 * raw_frames,
            "source must be (15, 2, frames)",
        )?;
        let each = JOINTS * kind.dims() * n;
        check_len(
            out.len(),
            each * targets.len(),
            "output must be (15, dims, source frames) per target",
        )?;
        let su = unit_for_height(opts.source_height)?;
        if let Some(a) = opts.angles {
            // angles[1] is ignored (as in the official code), so any value passes.
            if !(a[0].is_finite() && a[2].is_finite()) {
                return Err(Error::NonFinite("angles"));
            }
        }
        let stats = self.model.stats();
        let (src_m, rest) = ws.split_at_mut(LEARN_2D * big.tm);
        let (src_v, rest) = rest.split_at_mut(LEARN_2D * big.tv);
        let (view_ws, rest) = rest.split_at_mut(post);
        let (ens_ws, net_ws) = rest.split_at_mut(ens);

        // Rows of `len` frames from `from` on, out of rows of `stride` frames.
        let crop = |dst: &mut [f32], rows: usize, src: &[f32], stride, from, len: usize| {
            for (r, row) in dst.chunks_exact_mut(len).enumerate().take(rows) {
                row.copy_from_slice(&src[r * stride + from..][..len]);
            }
        };
        // A reading's preprocessed source with its held edges, `(30, run)` into `dst`
        // (`s1` and `s2` hold the rows in between).
        let prep = |rd: &NetReading, dst: &mut [f32], s1: &mut [f32], s2: &mut [f32]| {
            if rd.h == 0 && rd.slow == 1 {
                return preprocess_prefix(source, raw_frames, n, su, stats, dst);
            }
            let plain = &mut s1[..LEARN_2D * n];
            let start = preprocess_prefix(source, raw_frames, n, su, stats, plain)?;
            match (rd.slow, rd.h) {
                (1, h) => hold_edges(plain, n, h, stats, dst),
                (_, 0) => slow_down(plain, n, rd.slow, stats, dst),
                (_, h) => {
                    let slowed = &mut s2[..LEARN_2D * rd.len];
                    slow_down(plain, n, rd.slow, stats, slowed);
                    hold_edges(slowed, rd.len, h, stats, dst);
                }
            }
            Ok(start)
        };
        // Mirror-extends a reading's input into the motion and view inputs.
        let extend = |rd: &NetReading, src: &[f32], src_m: &mut [f32], src_v: &mut [f32]| {
            extend_reflect(src, rd.run, &mut src_m[..LEARN_2D * rd.tm], rd.tm);
            extend_reflect(src, rd.run, &mut src_v[..LEARN_2D * rd.tv], rd.tv);
        };
        let run_net =
            |rd: &NetReading, r: &mut Regions<'_>, src_m: &[f32], src_v: &[f32], body: &[f32]| {
                let (src_m, src_v) = (&src_m[..LEARN_2D * rd.tm], &src_v[..LEARN_2D * rd.tv]);
                let view_x = match view {
                    Some(v) => Input::shared(v),
                    None => Input::items(src_v, src_v.len()),
                };
                let (m, b) = (Input::items(src_m, src_m.len()), Input::shared(body));
                self.model.run_plan(&rd.net, m, view_x, b, 1, r);
            };
        // The decoder's rows `(45, stride)`, the clip from frame `from` on.
        if members > 1 {
            for (ti, &(body, target)) in targets.iter().enumerate() {
                // Each member reads the source at its speed, flips the preprocessed rows, runs,
                // flips the output back and adds it, at full speed, to the sum; their mean (in
                // normalised space, which is affine per channel: the mean of the joints)
                // replaces the single run's output.
                // Under `adaptive_speed` each speed has its own sum, and each member is decoded
                // a second time with the source's own body code into the sums of `recon` (and
                // its own view code where the run's is given: a reconstruction from another
                // view would measure the view, not the reading).
                let one_n = LEARN_3D * n;
                let (base, rest) = ens_ws.split_at_mut(LEARN_2D * big.run);
                let (one, rest) = rest.split_at_mut(LEARN_3D * big.run);
                let (sum, rest) = rest.split_at_mut(one_n * k.max(1));
                let (recon, rest) = rest.split_at_mut(one_n * k);
                let (cb, cv) = if k > 0 {
                    (
                        self.model.arch().code_channels(Part::Body),
                        self.model.arch().code_channels(Part::View),
                    )
                } else {
                    (0, 0)
                };
                let (own, rest) = rest.split_at_mut(cb);
                let (own_view, rest) = rest.split_at_mut(cv);
                let (plain, choice) = rest.split_at_mut(LEARN_2D * n * k.min(1));
                if k > 0 {
                    let h = opts.source_height;
                    self.encode_target_prefix(source, raw_frames, n, h, own, net_ws)?;
                    if view_given {
                        self.view_code_prefix(source, raw_frames, n, su, own_view, net_ws)?;
                    }
                    preprocess_prefix(source, raw_frames, n, su, stats, plain)?;
                }
                sum.fill(0.0);
                recon.fill(0.0);
                let mut start = [0.0; 2];
                for (i, &slow) in speeds.iter().enumerate() {
                    let rd = self.reading(n, slow, opts, view_given)?;
                    let base = &mut base[..LEARN_2D * rd.run];
                    let one = &mut one[..LEARN_3D * rd.run];
                    let at = if k > 0 { i * one_n } else { 0 };
                    start = prep(&rd, base, src_v, src_m)?;
                    for &(mirror, reverse) in flips {
                        let mut r = rd.net.split(net_ws);
                        let src = &mut r.dec[..LEARN_2D * rd.run];
                        src.copy_from_slice(base);
                        flip(src, 2, rd.run, stats, mirror, reverse);
                        extend(&rd, src, src_m, src_v);
                        run_net(&rd, &mut r, src_m, src_v, body);
                        let mut add = |dec: &[f32], to: &mut [f32]| {
                            crop(one, LEARN_3D, &dec[..LEARN_3D * rd.tm], rd.tm, 0, rd.run);
                            flip(one, 3, rd.run, stats, mirror, reverse);
                            add_reading(one, rd.run, rd.h, slow, stats, &mut to[at..][..one_n]);
                        };
                        add(r.dec, sum);
                        if k > 0 {
                            // The same motion (and view) code, the source's body.
                            r.body.copy_from_slice(own);
                            if view_given {
                                r.view.copy_from_slice(own_view);
                            }
                            self.model.decode_stage(&rd.net, 1, &mut r);
                            add(r.dec, recon);
                        }
                    }
                }
                let dec: &[f32] = if k > 0 {
                    let out = &mut one[..one_n];
                    choose_speeds(sum, recon, plain, n, k, flips.len(), stats, out, choice)?;
                    out
                } else {
                    let k = 1.0 / members as f32;
                    sum.iter_mut().for_each(|v| *v *= k);
                    sum
                };
                let o = &mut out[ti * each..][..each];
                self.write_output(
                    dec,
                    n,
                    0,
                    n,
                    start,
                    target,
                    opts,
                    kind,
                    su,
                    (src_m, src_v, view_ws),
                    o,
                )?;
            }
        } else {
            let mut r = big.net.split(net_ws);
            let input = &mut r.dec[..LEARN_2D * big.run];
            let start = prep(&big, input, src_m, src_v)?;
            extend(&big, input, src_m, src_v);
            run_net(&big, &mut r, src_m, src_v, targets[0].0);
            // The other targets: the same motion and view codes, their bodies decoded.
            for (ti, &(body, target)) in targets.iter().enumerate() {
                if ti > 0 {
                    r.body[..body.len()].copy_from_slice(body);
                    self.model.decode_stage(&big.net, 1, &mut r);
                }
                let dec = &r.dec[..LEARN_3D * big.tm];
                let o = &mut out[ti * each..][..each];
                self.write_output(
                    dec,
                    big.tm,
                    big.h,
                    n,
                    start,
                    target,
                    opts,
                    kind,
                    su,
                    (src_m, src_v, view_ws),
                    o,
                )?;
            }
        }
        Ok(n)
    }

    /// Decoded rows `dec` `(45, stride)`, the clip's `n` frames from `from` on, written as
    /// the run's output `out` (hip track from `start`), with `scratch` for the steps.
    #[allow(clippy::too_many_arguments)]
    fn write_output(
        &self,
        dec: &[f32],
        stride: usize,
        from: usize,
        n: usize,
        start: [f64; 2],
        target: &TargetInfo,
        opts: &Options,
        kind: Output,
        su: f64,
        (src_m, src_v, view_ws): (&mut [f32], &mut [f32], &mut [f32]),
        out: &mut [f32],
    ) -> Result<()> {
        let stats = self.model.stats();
        let crop = |dst: &mut [f32], rows: usize, src: &[f32], stride, from, len: usize| {
            for (r, row) in dst.chunks_exact_mut(len).enumerate().take(rows) {
                row.copy_from_slice(&src[r * stride + from..][..len]);
            }
        };

        if kind == Output::Joints3d {
            let learn = &mut view_ws[..LEARN_3D * n];
            crop(learn, LEARN_3D, dec, stride, from, n);
            // Columns x, depth, vertical; the hip's x and vertical tracks are the 2D ones.
            postprocess(learn, 3, n, [start[0], 0.0, start[1]], 1.0, stats, out)?;
            match opts.units {
                Units::Official => {}
                Units::Source => out
                    .iter_mut()
                    .for_each(|v| *v = (f64::from(*v) / su) as f32),
                Units::Target => {
                    for (c, anchor) in [(0, target.hip0[0]), (1, 0.0), (2, target.hip0[1])] {
                        let hip0 = f64::from(out[(HIP * 3 + c) * n]);
                        map_coord(out, 3, n, c, |v| (v - hip0) / target.unit + anchor);
                    }
                }
            }
            // (x, depth, y down) → right-handed, y up: (x, −y, −depth).
            for j in 0..JOINTS {
                let (d, v) = out[(j * 3 + 1) * n..(j * 3 + 3) * n].split_at_mut(n);
                for (dz, vy) in d.iter_mut().zip(v.iter_mut()) {
                    (*dz, *vy) = (-*vy, -*dz);
                }
            }
            check_finite(out, "output (inputs too large for f32 at this frame scale)")?;
            return Ok(());
        }
        match opts.angles {
            None => {
                let full = &mut src_m[..LEARN_2D * stride];
                drop_depth(dec, stride, full);
                let learn = &mut src_v[..LEARN_2D * n];
                crop(learn, LEARN_2D, full, stride, from, n);
                postprocess(learn, 2, n, [start[0], start[1], 0.0], 1.0, stats, out)?;
            }
            Some(angles) => {
                let (learn, world) = view_ws.split_at_mut(LEARN_3D * n);
                crop(learn, LEARN_3D, dec, stride, from, n);
                postprocess(learn, 3, n, [0.0; 3], 1.0, stats, world)?;
                rotate_and_project(world, n, angles, true, out)?;
                // Start the hip track where the plain 2D result starts: start + v[0].
                let v0 = |col: usize| {
                    let (m, s) = (stats.mean[14 * 3 + col], stats.std[14 * 3 + col]);
                    f64::from(learn[(3 * 14 + col) * n]) * f64::from(s) + f64::from(m)
                };
                let want = [start[0] + v0(0), start[1] + v0(2)];
                for (c, w) in want.iter().enumerate() {
                    let shift = w - f64::from(out[(HIP * 2 + c) * n]);
                    map_coord(out, 2, n, c, |v| v + shift);
                }
            }
        }

        match opts.units {
            Units::Official => {}
            Units::Source => out
                .iter_mut()
                .for_each(|v| *v = (f64::from(*v) / su) as f32),
            Units::Target => {
                for c in 0..2 {
                    let hip0 = f64::from(out[(HIP * 2 + c) * n]);
                    let anchor = target.hip0[c];
                    map_coord(out, 2, n, c, |v| (v - hip0) / target.unit + anchor);
                }
            }
        }
        // Finite inputs and in-range options can still overflow f32 (joints far outside any
        // frame): say so instead of returning infinities.
        check_finite(out, "output (inputs too large for f32 at this frame scale)")
    }
}

/// Applies `f` (in `f64`) to coordinate `c` of every joint of a `(15, dims, n)` sequence.
fn map_coord(x: &mut [f32], dims: usize, n: usize, c: usize, f: impl Fn(f64) -> f64) {
    for j in 0..JOINTS {
        for v in &mut x[(j * dims + c) * n..][..n] {
            *v = f(f64::from(*v)) as f32;
        }
    }
}

/// One reading of the source by the network at one speed (see [`Reading`]).
#[derive(Clone, Copy)]
struct NetReading {
    /// 1: the source as given; 2, 3: played at half, a third of its speed.
    slow: usize,
    /// Frames of the source at that speed, `slow·(n − 1) + 1`.
    len: usize,
    /// Frames held at each edge ([`Edges::Hold`]).
    h: usize,
    /// Frames the network reads: `len` and both holds.
    run: usize,
    /// Lengths the motion and view encoders run on.
    tm: usize,
    tv: usize,
    net: RetargetPlan,
}

/// Options a run onto an encoded target refuses (the sizes refuse them too).
fn check_onto_target(opts: &Options) -> Result<()> {
    if opts.official_length {
        return Err(Error::InvalidArgument(
            "official_length needs the target clip: use retarget_pixels",
        ));
    }
    Ok(())
}

/// Options an output refuses (the sizes refuse them too).
fn check_output(opts: &Options, kind: Output) -> Result<()> {
    if kind == Output::Joints3d && opts.angles.is_some() {
        return Err(Error::InvalidArgument(
            "3D joints have no view: leave angles unset and turn the joints",
        ));
    }
    Ok(())
}
