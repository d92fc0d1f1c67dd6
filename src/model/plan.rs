//! One retarget's lengths and workspace layout, computed and validated once.
//!
//! A [`RetargetPlan`] fixes the lengths of the three inputs (motion, view, body), their code
//! lengths and the workspace regions a run uses; the exact workspace size is the end of its
//! last region, so a size query and a run cannot disagree. Every schedule runs the same
//! stages on it: items one after another, groups of items through each layer together,
//! or a batch cut across threads. (One clip cut in time among threads or an engine's
//! job-system tasks has a plan of its own: [`crate::model::TaskPlan`].) The public entry points
//! validate their inputs once and build the plan; the stages below check nothing.

#![forbid(unsafe_code)]

use super::*;

/// Where a pooled code comes from.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Code {
    /// Encoded from an input of this many frames.
    Encode(usize),
    /// Given by the caller (a cached target's body, a fixed view).
    Given,
}

/// Workspace regions: body, motion, view, view sequence, decoder input, decoded, scratch,
/// body sequence.
const REGIONS: usize = 8;

/// The lengths and workspace layout of a retarget (see the module docs).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct RetargetPlan {
    /// Frames of the motion input, and of the decoded output.
    pub frames: usize,
    /// Where the view and body codes come from.
    pub view: Code,
    pub body: Code,
    /// Items run through each layer together.
    pub group: usize,
    /// Code lengths: motion, body and view sequences (0 for a given code).
    pub(crate) lm: usize,
    pub(crate) lb: usize,
    pub(crate) lv: usize,
    off: [usize; REGIONS],
    len: [usize; REGIONS],
}

/// The regions of one plan's workspace, each exactly as long as the plan says.
pub(crate) struct Regions<'w> {
    pub body: &'w mut [f32],
    pub body_seq: &'w mut [f32],
    pub motion: &'w mut [f32],
    pub view: &'w mut [f32],
    pub view_seq: &'w mut [f32],
    pub dec_in: &'w mut [f32],
    pub dec: &'w mut [f32],
    pub scratch: &'w mut [f32],
}

/// One input of a stage: item `g` is `x[g * stride..][..len]` (stride 0: one value shared by
/// every item, as a given code is).
#[derive(Clone, Copy)]
pub(crate) struct Input<'a> {
    pub x: &'a [f32],
    pub stride: usize,
}

impl<'a> Input<'a> {
    pub(crate) fn items(x: &'a [f32], stride: usize) -> Self {
        Input { x, stride }
    }

    pub(crate) fn shared(x: &'a [f32]) -> Self {
        Input { x, stride: 0 }
    }
}

impl RetargetPlan {
    /// `f32`s of workspace a run of this plan uses: the end of its last region.
    pub fn workspace_len(&self) -> usize {
        self.off[REGIONS - 1] + self.len[REGIONS - 1]
    }

    /// Cuts `ws` (at least [`RetargetPlan::workspace_len`] long) into the plan's regions.
    pub(crate) fn split<'w>(&self, ws: &'w mut [f32]) -> Regions<'w> {
        let mut rest = &mut ws[..self.workspace_len()];
        let mut next = |i: usize| take(&mut rest, self.len[i]);
        Regions {
            body: next(0),
            motion: next(1),
            view: next(2),
            view_seq: next(3),
            dec_in: next(4),
            dec: next(5),
            scratch: next(6),
            body_seq: next(7),
        }
    }
}

/// `a · b` for sizes, refusing what overflows or could not be a slice of `f32`s.
fn mul(a: usize, b: usize) -> Result<usize> {
    a.checked_mul(b)
        .filter(|&n| n <= isize::MAX as usize / 4)
        .ok_or(Error::InvalidLength {
            frames: a.max(b),
            reason: "the workspace of so large a group overflows",
        })
}

impl<S: AsRef<[f32]>> Model<S> {
    /// Plans a retarget: motion of `frames` (a length the motion encoder and decoder map
    /// onto itself: [`Arch::motion_frames_at_least`]), the view and body codes encoded from
    /// inputs of their lengths or given, `group` items through each layer together. Every
    /// length is checked here, once.
    pub(crate) fn retarget_plan(
        &self,
        frames: usize,
        view: Code,
        body: Code,
        group: usize,
    ) -> Result<RetargetPlan> {
        if group == 0 {
            return Err(Error::InvalidArgument("group must be at least 1"));
        }
        let a = &self.arch;
        let (cm, cb, cv) = self.arch().code_channels_all();
        let lm = self.arch().check_motion_frames(frames)?;
        let (lb, body_act) = match body {
            Code::Encode(f) => (self.arch().code_len(Part::Body, f)?, a.body.act_len(f)),
            Code::Given => (0, 0),
        };
        let (lv, view_act) = match view {
            Code::Encode(f) => (self.arch().code_len(Part::View, f)?, a.view.act_len(f)),
            Code::Given => (0, 0),
        };
        let act = body_act
            .max(a.motion.act_len(frames))
            .max(view_act)
            .max(a.decoder.act_len(lm));
        // In region order.
        let per_item = [
            cb,
            cm * lm,
            cv,
            cv * lv,
            a.decoder.input_len(lm),
            LEARN_3D * frames,
            act,
            cb * lb,
        ];
        let (mut off, mut len) = ([0; REGIONS], [0; REGIONS]);
        let mut next = 0usize;
        for i in 0..REGIONS {
            len[i] = mul(group, per_item[i])?;
            off[i] = next;
            next = next.checked_add(len[i]).ok_or(Error::InvalidLength {
                frames,
                reason: "the workspace of so large a group overflows",
            })?;
        }
        mul(next, 1)?;
        Ok(RetargetPlan {
            frames,
            view,
            body,
            group,
            lm,
            lb,
            lv,
            off,
            len,
        })
    }

    /// Stage 1: the pooled body codes of `n` items into `body` (encoded through `seq` and
    /// `scratch`, or copied when given).
    pub(crate) fn body_stage(
        &self,
        p: &RetargetPlan,
        x: Input<'_>,
        n: usize,
        body: &mut [f32],
        seq: &mut [f32],
        scratch: &mut [f32],
    ) {
        let cb = self.arch().code_channels(Part::Body);
        match p.body {
            Code::Given => {
                for b in body.chunks_exact_mut(cb).take(n) {
                    b.copy_from_slice(&x.x[..cb]);
                }
            }
            Code::Encode(f) => {
                let net = &self.arch.body;
                let seq = &mut seq[..n * cb * p.lb];
                self.run_net_items(net, x.x, x.stride, n, f, seq, scratch);
                let kind = net.global.unwrap_or(Pool::Avg);
                for (s, b) in seq.chunks_exact(cb * p.lb).zip(body.chunks_exact_mut(cb)) {
                    global_pool(s, cb, p.lb, kind, b);
                }
            }
        }
    }

    /// Stage 1 (beside the body): the motion codes and pooled view codes of `n` items.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn source_stage(
        &self,
        p: &RetargetPlan,
        motion_x: Input<'_>,
        view_x: Input<'_>,
        n: usize,
        motion: &mut [f32],
        view: &mut [f32],
        view_seq: &mut [f32],
        scratch: &mut [f32],
    ) {
        let (cm, _, cv) = self.arch().code_channels_all();
        let a = &self.arch;
        let motion = &mut motion[..n * cm * p.lm];
        self.run_net_items(
            &a.motion,
            motion_x.x,
            motion_x.stride,
            n,
            p.frames,
            motion,
            scratch,
        );
        match p.view {
            Code::Given => {
                for v in view.chunks_exact_mut(cv).take(n) {
                    v.copy_from_slice(&view_x.x[..cv]);
                }
            }
            Code::Encode(f) => {
                let seq = &mut view_seq[..n * cv * p.lv];
                self.run_net_items(&a.view, view_x.x, view_x.stride, n, f, seq, scratch);
                let kind = a.view.global.unwrap_or(Pool::Max);
                for (s, v) in seq.chunks_exact(cv * p.lv).zip(view.chunks_exact_mut(cv)) {
                    global_pool(s, cv, p.lv, kind, v);
                }
            }
        }
    }

    /// Stage 2: the decoder on `n` items' codes into `r.dec` `(n, 45, frames)`.
    pub(crate) fn decode_stage(&self, p: &RetargetPlan, n: usize, r: &mut Regions<'_>) {
        let (cm, cb, cv) = self.arch().code_channels_all();
        let din = self.arch.decoder.input_len(p.lm);
        for g in 0..n {
            decoder_input(
                &r.motion[g * cm * p.lm..][..cm * p.lm],
                &r.body[g * cb..][..cb],
                &r.view[g * cv..][..cv],
                &mut r.dec_in[g * din..][..din],
            );
        }
        let dec = &mut r.dec[..n * LEARN_3D * p.frames];
        let net = &self.arch.decoder;
        self.run_net_items(net, r.dec_in, din, n, p.lm, dec, r.scratch);
    }

    /// All stages for `n ≤ p.group` items, one after another, leaving `(n, 45, frames)` in
    /// `r.dec`.
    pub(crate) fn run_plan(
        &self,
        p: &RetargetPlan,
        motion_x: Input<'_>,
        view_x: Input<'_>,
        body_x: Input<'_>,
        n: usize,
        r: &mut Regions<'_>,
    ) {
        self.body_stage(p, body_x, n, r.body, r.body_seq, r.scratch);
        self.source_stage(
            p, motion_x, view_x, n, r.motion, r.view, r.view_seq, r.scratch,
        );
        self.decode_stage(p, n, r);
    }
}
