//! Live retargeting, frame by frame, with the offline result (exact mode).
//!
//! A [`Stream`] takes source frames one at a time (a webcam and a pose detector, a network
//! feed) and returns each retargeted frame once it is final: equal to what
//! [`Pipeline::retarget_pixels_with`] gives for the whole clip with the same body and view
//! codes. The view code cannot be causal (offline it is pooled over the whole source), so
//! it is a parameter: take it from a calibration clip with [`Pipeline::source_view_code`].
//!
//! How: each conv layer of the motion encoder and the decoder keeps its own input in a
//! ring (`layers`) and computes an output as soon as every input it reads has arrived;
//! reflection padding applies at the real start of the clip, and at its end only at
//! [`Stream::flush`], which first mirrors the input to the next valid length as the offline
//! pipeline does. So a pushed frame costs one frame's share of the network, and a frame is
//! final [`Pipeline::stream_latency`] frames after it arrives at most (49 for the official
//! model: 42 to 49 by the frame's phase mod 8, 1.4-1.63 s at 30 fps, 0.7-0.82 s at 60 fps).
//! The hip track is integrated as offline, in `f64`. Everything lives in the caller's state
//! buffer ([`Pipeline::stream_state_len`]); nothing allocates.
//!
//! [`Stream::provisional`] previews the frames not yet final at a chosen lag (a flush run
//! on a copy of the schedule, as if the clip ended now); the final frames supersede them.
#![forbid(unsafe_code)]

mod group;
mod layers;

use crate::error::{check_finite, check_len, Error, Result};
use crate::model::{Model, Part};
use crate::pipeline::{extend_reflect, Pipeline, TargetInfo, Units};
use crate::skeleton::{
    preprocess, preprocess_prefix, row_joint, unit_for_height, HIP, JOINTS, LEARN_2D,
};

/// The neck (rebuilt from the shoulders, as the mid-hip from the hips).
const NECK: usize = 1;
pub use group::{MemberSlot, StreamGroup};
pub use layers::{Layout, MAX_MEMBERS};
use layers::{Sched, CHUNK};

impl<'m, S: AsRef<[f32]>> Pipeline<'m, S> {
    /// The live stream's layout (a dry run of the schedule over this model's layers, about a
    /// millisecond for the official widths: query once), or why this model cannot stream.
    /// The stream owns it: the model knows nothing of streams.
    fn stream_layout(&self) -> Result<Layout> {
        Layout::new(self.model).map_err(Error::InvalidArgument)
    }

    /// Most frames a pushed frame waits before it is final (before flush): the largest
    /// difference between the push that returns a frame and the push that brought it.
    pub fn stream_latency(&self) -> Result<usize> {
        Ok(self.stream_layout()?.latency)
    }

    /// `f32`s of state a [`Stream`] needs: each layer's ring, the folded bias, a staging of
    /// decoded frames, the kernels' table of rows.
    pub fn stream_state_len(&self) -> Result<usize> {
        Ok(self.stream_layout()?.len)
    }

    /// The view code [`Pipeline::retarget_pixels`] computes for `source` `(15, 2, ts)` from a
    /// frame `height` pixels high: for a stream, from a calibration clip.
    pub fn source_view_code(
        &self,
        source: &[f32],
        ts: usize,
        height: f64,
        view: &mut [f32],
        ws: &mut [f32],
    ) -> Result<()> {
        self.view_code_prefix(source, ts, ts, unit_for_height(height)?, view, ws)
    }

    /// [`Pipeline::source_view_code`] of the first `ts` frames of `(15, 2, raw_frames)` at
    /// frame scale `unit`.
    pub(crate) fn view_code_prefix(
        &self,
        source: &[f32],
        raw_frames: usize,
        ts: usize,
        unit: f64,
        view: &mut [f32],
        ws: &mut [f32],
    ) -> Result<()> {
        crate::model::check_ws(ws, self.source_view_workspace_len(ts)?)?;
        check_len(
            view.len(),
            self.model.arch().code_channels(Part::View),
            "view code must hold the view channels",
        )?;
        let tv = ts.max(self.model.arch().view.min_frames());
        let lv = self.model.arch().code_len(Part::View, tv)?;
        let (tmp, rest) = ws.split_at_mut(LEARN_2D * ts);
        let (padded, rest) = rest.split_at_mut(LEARN_2D * tv);
        let (seq, rest) = rest.split_at_mut(self.model.arch().code_channels(Part::View) * lv);
        preprocess_prefix(source, raw_frames, ts, unit, self.model.stats(), tmp)?;
        extend_reflect(tmp, ts, padded, tv);
        self.model
            .encode_pooled(Part::View, padded, 1, tv, view, seq, rest)
    }

    /// Workspace of [`Pipeline::source_view_code`].
    pub fn source_view_workspace_len(&self, ts: usize) -> Result<usize> {
        if ts == 0 {
            return Err(Error::SequenceTooShort { frames: 0, min: 1 });
        }
        let tv = ts.max(self.model.arch().view.min_frames());
        let lv = self.model.arch().code_len(Part::View, tv)?;
        Ok(LEARN_2D * (ts + tv)
            + self.model.arch().code_channels(Part::View) * lv
            + self.model.encode_workspace_len(Part::View, tv)?)
    }

    /// A stream onto an encoded target (`body`, `target` from [`Pipeline::encode_target`]) with
    /// a fixed `view` code, in `state` ([`Pipeline::stream_state_len`] `f32`s).
    pub fn stream<'a>(
        &self,
        body: &[f32],
        view: &[f32],
        target: &TargetInfo,
        opts: &StreamOptions,
        state: &'a mut [f32],
    ) -> Result<Stream<'a, S>>
    where
        'm: 'a,
    {
        self.stream_dims(body, view, target, opts, state, 2)
    }

    /// [`Pipeline::stream`] whose frames are the decoder's 3D joints, 45 values each
    /// (`[x0, y0, z0, ...]`, right-handed, y up, as [`Pipeline::retarget_joints3d`] writes
    /// them) instead of their projection; with the clip's own view code
    /// ([`Pipeline::source_view_code`] of the whole clip) equal to
    /// [`Pipeline::retarget_joints3d_with`] of the whole clip.
    pub fn stream_joints3d<'a>(
        &self,
        body: &[f32],
        view: &[f32],
        target: &TargetInfo,
        opts: &StreamOptions,
        state: &'a mut [f32],
    ) -> Result<Stream<'a, S>>
    where
        'm: 'a,
    {
        self.stream_dims(body, view, target, opts, state, 3)
    }

    fn stream_dims<'a>(
        &self,
        body: &[f32],
        view: &[f32],
        target: &TargetInfo,
        opts: &StreamOptions,
        state: &'a mut [f32],
        dims: usize,
    ) -> Result<Stream<'a, S>>
    where
        'm: 'a,
    {
        let lay = self.stream_layout()?;
        crate::model::check_ws(state, lay.len)?;
        self.check_codes(body, Some(view), target)?;
        let su = unit_for_height(opts.source_height)?;
        lay.fold_codes(self.model, body, view, state, 0);
        Ok(Stream {
            model: self.model,
            state,
            lay,
            su,
            units: opts.units,
            target: *target,
            dims,
            live: Live {
                sched: Sched::new(),
                p: Progress::default(),
            },
            prev_raw: [0.0; 30],
            start: [0.0; 2],
            flushed: false,
            held: [None; JOINTS],
        })
    }
}

/// `frame` (30 values, finite-checked) in the learning space after `prev` (when `n`, the
/// frames before it, is not 0): as `preprocess` of (previous, this) frames, so the velocity
/// row is the offline one; and the hip `preprocess` starts from.
fn learn_column<S: AsRef<[f32]>>(
    model: &Model<S>,
    frame: &[f32],
    n: usize,
    prev: &[f32; 30],
    su: f64,
) -> Result<([f32; LEARN_2D], [f64; 2])> {
    check_len(
        frame.len(),
        LEARN_2D,
        "a frame is 15 joints x 2 coordinates",
    )?;
    check_finite(frame, "frame")?;
    let mut raw = [0f32; 60];
    let mut learn = [0f32; 60];
    let prev = if n == 0 { frame } else { &prev[..] };
    for j in 0..JOINTS {
        for c in 0..2 {
            raw[(2 * j + c) * 2] = prev[2 * j + c];
            raw[(2 * j + c) * 2 + 1] = frame[2 * j + c];
        }
    }
    let first = preprocess(&raw, 2, su, model.stats(), &mut learn)?;
    let col = if n == 0 { 0 } else { 1 };
    Ok((core::array::from_fn(|ch| learn[ch * 2 + col]), first))
}

/// Each joint's last confident position, if any (a confidence push fills from it).
type Held = [Option<[f32; 2]>; JOINTS];

/// Every joint of a taken frame counts as confident: a later detector frame may hold any of
/// them (plain and confidence pushes mix).
fn hold(held: &mut Held, frame: &[f32]) {
    for (j, h) in held.iter_mut().enumerate() {
        *h = Some([frame[2 * j], frame[2 * j + 1]]);
    }
}

/// A detector frame with confidences `conf` made whole (see
/// [`Stream::push_with_confidence`]): each joint below `min_conf` (or NaN) filled with its
/// held position; a missing neck or mid-hip the midpoint of its shoulders or hips.
fn fill_confident(
    frame: &[f32],
    conf: &[f32],
    min_conf: f32,
    held: &Held,
) -> Result<[f32; LEARN_2D]> {
    check_len(
        frame.len(),
        LEARN_2D,
        "a frame is 15 joints x 2 coordinates",
    )?;
    check_len(conf.len(), JOINTS, "confidences are one per joint")?;
    if !min_conf.is_finite() {
        return Err(Error::NonFinite("minimum confidence"));
    }
    let ok = |j: usize| conf[j] >= min_conf; // false for NaN
    let mut filled = [0f32; LEARN_2D];
    for j in 0..JOINTS {
        let p = [frame[2 * j], frame[2 * j + 1]];
        let v = if ok(j) {
            check_finite(&p, "a confident joint")?;
            p
        } else if j == NECK || j == HIP {
            continue; // rebuilt below
        } else {
            held[j].ok_or(Error::MissingJoint { joint: j })?
        };
        filled[2 * j..2 * j + 2].copy_from_slice(&v);
    }
    for (j, (a, b)) in [(NECK, (2, 5)), (HIP, (9, 12))] {
        if !ok(j) {
            for c in 0..2 {
                filled[2 * j + c] = 0.5 * (filled[2 * a + c] + filled[2 * b + c]);
            }
        }
    }
    Ok(filled)
}

/// Options of a stream: only what a live retarget can use (it reads each frame once, as it
/// comes, and outputs the 2D view or the 3D joints: no reading, view angles or length cut).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StreamOptions {
    /// Height in pixels of the source's frame (its scale is `512 / height`).
    pub source_height: f64,
    /// Units of the output.
    pub units: Units,
}

impl Default for StreamOptions {
    fn default() -> Self {
        let o = crate::pipeline::Options::default();
        StreamOptions {
            source_height: o.source_height,
            units: o.units,
        }
    }
}

/// What emitting frames changes: the schedule, the frames returned, the hip track.
#[derive(Clone, Copy, Debug)]
struct Live {
    sched: Sched,
    p: Progress,
}

/// A live retarget (see the module docs). Frames in are 30 values, joint-major:
/// `[x0, y0, x1, y1, ..., x14, y14]` in pixels; frames out the same (45 values, `[x0, y0,
/// z0, ...]`, for [`Pipeline::stream_joints3d`]).
pub struct Stream<'a, S> {
    model: &'a Model<S>,
    state: &'a mut [f32],
    lay: Layout,
    su: f64,
    units: Units,
    target: TargetInfo,
    /// Coordinates per output joint: 2 (the projection) or 3 (3D joints, y up).
    dims: usize,
    live: Live,
    prev_raw: [f32; 30],
    /// The first frame's hip (learning-space start of the hip track).
    start: [f64; 2],
    flushed: bool,
    /// [`Stream::push_with_confidence`]: each joint's last confident position, if any.
    held: Held,
}

impl<S: AsRef<[f32]>> Stream<'_, S> {
    /// Frames pushed so far.
    pub fn frames_in(&self) -> usize {
        self.live.sched.frames()
    }

    /// Frames returned so far.
    pub fn frames_out(&self) -> usize {
        self.live.p.done
    }

    fn not_flushed(&self) -> Result<()> {
        if self.flushed {
            return Err(Error::InvalidArgument("the stream was flushed"));
        }
        Ok(())
    }

    /// Pushes one source frame (30 values, joint-major pixels, finite); writes the frames
    /// that became final into `out` (30 values each, 45 for 3D joints, frame after frame;
    /// room for [`Pipeline::stream_latency`] + 1 frames is always enough) and returns how many.
    /// If `out` is too small for them the stream is left as it was: push the frame again.
    pub fn push(&mut self, frame: &[f32], out: &mut [f32]) -> Result<usize> {
        self.not_flushed()?;
        let n = self.live.sched.frames();
        let (column, first) = learn_column(self.model, frame, n, &self.prev_raw, self.su)?;
        // How many frames this push finishes (the schedule on counters), before anything
        // changes.
        let due = self.lay.frames_after_push(self.live.sched)?;
        self.room(out, due - self.live.p.done)?;
        if n == 0 {
            self.start = first;
        }
        self.prev_raw.copy_from_slice(frame);
        let mut live = self.live;
        let r = self.run(&mut live, Some((&column, due)), usize::MAX, out);
        // A failed run leaves the counters as they were (the rings hold nothing newer).
        if r.is_ok() {
            self.live = live;
            // Every joint of a taken frame counts as confident: a later detector frame may
            // hold any of them (plain and confidence pushes mix).
            hold(&mut self.held, frame);
        }
        r
    }

    /// [`Stream::push`] of a detector frame with per-joint confidences `conf` (15 values):
    /// a joint below `min_conf` (or NaN) is missing, and filled causally, with its last
    /// confident position (what [`crate::input::fill_missing`] does after a clip's last
    /// confident frame); a missing neck or mid-hip is the midpoint of its shoulders or hips,
    /// as the learning space rebuilds them anyway. Missing joints' coordinates may hold
    /// anything (every joint of a [`Stream::push`] frame counts as confident: the two mix).
    /// A joint missing before it was ever confident is [`Error::MissingJoint`] naming it, and the frame is not taken (a stream starts at the
    /// first frame in which every limb joint has been seen).
    pub fn push_with_confidence(
        &mut self,
        frame: &[f32],
        conf: &[f32],
        min_conf: f32,
        out: &mut [f32],
    ) -> Result<usize> {
        self.not_flushed()?;
        let filled = fill_confident(frame, conf, min_conf, &self.held)?;
        // `push` holds the filled frame's joints (a rebuilt neck or mid-hip is never read).
        self.push(&filled, out)
    }

    /// Fails with [`Error::BufferTooSmall`] unless `out` holds `count` frames.
    fn room(&self, out: &[f32], count: usize) -> Result<()> {
        let needed = JOINTS * self.dims * count;
        if out.len() < needed {
            return Err(Error::BufferTooSmall {
                needed,
                got: out.len(),
            });
        }
        Ok(())
    }

    /// Low-latency preview: writes provisional frames `frames_out()..frames_in() − lag`
    /// into `out` (as [`Stream::push`] lays them out) and returns how many. They are what the
    /// clip would give if it ended now (the input mirrored at its end, as [`Stream::flush`]
    /// does), so the newest is `lag` frames behind the input instead of up to
    /// [`Pipeline::stream_latency`]; the final frames that `push` returns later supersede them
    /// (identical once `lag` reaches the latency). Changes nothing in the stream; costs a
    /// flush's work (the layers' pending outputs). How far they are from the final ones as
    /// a function of `lag`: README.
    pub fn provisional(&mut self, lag: usize, out: &mut [f32]) -> Result<usize> {
        self.not_flushed()?;
        let n = self.live.sched.frames();
        if n == 0 || n.saturating_sub(lag) <= self.live.p.done {
            return Ok(0);
        }
        let end = n - lag;
        self.room(out, end - self.live.p.done)?;
        // A flush on a copy of the counters: it appends past every ring's newest column
        // and never over one the stream still keeps (the layout's capacities allow it).
        let mut live = self.live;
        live.sched = live.sched.preview();
        self.run(&mut live, None, end, out)
    }

    /// Ends the clip: writes every frame not yet returned (at most the latency + the last
    /// period) and returns how many. The stream takes no more frames.
    pub fn flush(&mut self, out: &mut [f32]) -> Result<usize> {
        self.not_flushed()?;
        let n = self.live.sched.frames();
        if n == 0 {
            return Err(Error::SequenceTooShort { frames: 0, min: 1 });
        }
        self.room(out, n - self.live.p.done)?;
        let mut live = self.live;
        let r = self.run(&mut live, None, n, out)?;
        self.live = live;
        self.flushed = true;
        Ok(r)
    }

    /// Pushes `push` (a learning-space column and the frames final after it) or, without
    /// one, ends the clip, from `live`; writes the decoded frames from `live.done` up to
    /// `end` that come out, returning how many.
    fn run(
        &mut self,
        live: &mut Live,
        push: Option<(&[f32], usize)>,
        end: usize,
        out: &mut [f32],
    ) -> Result<usize> {
        let model = self.model;
        let frames = live.sched.frames();
        let writer = self.writer();
        let (first, mut p) = (live.p.done, live.p);
        let stats = model.stats();
        let mut emit = |_: usize,
                        stage: &[f32],
                        stride: usize,
                        base: usize,
                        outs: core::ops::Range<usize>|
         -> Result<()> {
            writer.write(
                &stats,
                &mut p,
                frames,
                end,
                first,
                (stage, stride, base),
                outs,
                out,
            )
        };
        self.lay
            .advance(model, &mut live.sched, push, self.state, &mut emit)?;
        let count = p.done - first;
        live.p = p;
        Ok(count)
    }

    fn writer(&self) -> Frames {
        Frames {
            su: self.su,
            units: self.units,
            target: self.target,
            dims: self.dims,
            start: self.start,
        }
    }
}

/// How one stream's (or group member's) decoded columns become its output frames.
#[derive(Clone, Copy, Debug)]
struct Frames {
    su: f64,
    units: Units,
    target: TargetInfo,
    /// Coordinates per output joint: 2 (the projection) or 3 (3D joints, y up).
    dims: usize,
    /// The first frame's hip (learning-space start of the hip track).
    start: [f64; 2],
}

/// What writing frames changes: the frames written, the hip track.
#[derive(Clone, Copy, Debug, Default)]
struct Progress {
    /// Frames returned as final.
    done: usize,
    hip: [f64; 3],
    out_hip0: Option<[f64; 3]>,
}

impl Frames {
    /// Un-normalises the decoded columns `outs` (in `stage`: row stride, first column, slot
    /// `t % CHUNK` from there), integrates the hip, converts units: the frames from
    /// `p.done` up to `end` (of `frames` pushed) into `out`, whose start is frame `first`.
    #[allow(clippy::too_many_arguments)]
    fn write(
        &self,
        stats: &crate::skeleton::Stats<'_>,
        p: &mut Progress,
        frames: usize,
        end: usize,
        first: usize,
        (stage, stride, base): (&[f32], usize, usize),
        outs: core::ops::Range<usize>,
        out: &mut [f32],
    ) -> Result<()> {
        let (dims, su, units, target) = (self.dims, self.su, self.units, self.target);
        let fl = JOINTS * dims;
        // Decoder columns (x, depth, vertical) of each output coordinate, and the hip's
        // start: the 2D track's, depth from 0.
        let (cols, start): (&[usize], [f64; 3]) = if dims == 2 {
            (&[0, 2], [self.start[0], self.start[1], 0.0])
        } else {
            (&[0, 1, 2], [self.start[0], 0.0, self.start[1]])
        };
        let anchor = if dims == 2 {
            [target.hip0[0], target.hip0[1], 0.0]
        } else {
            [target.hip0[0], 0.0, target.hip0[1]]
        };
        let value = |r: usize, col: usize, t: usize| {
            let (m, s) = (
                f64::from(stats.mean[3 * r + col]),
                f64::from(stats.std[3 * r + col]),
            );
            f64::from(stage[(3 * r + col) * stride + base + t % CHUNK]) * s + m
        };
        for t in outs.start.max(p.done)..outs.end.min(frames).min(end) {
            let o = &mut out[fl * (t - first)..fl * (t - first + 1)];
            for (c, &col) in cols.iter().enumerate() {
                let hip = if t == 0 { start[c] } else { p.hip[c] } + value(JOINTS - 1, col, t);
                p.hip[c] = hip;
                o[dims * HIP + c] = hip as f32;
                for r in 0..JOINTS - 1 {
                    o[dims * row_joint(r) + c] = (value(r, col, t) + hip) as f32;
                }
            }
            match units {
                Units::Official => {}
                Units::Source => o.iter_mut().for_each(|v| *v = (f64::from(*v) / su) as f32),
                Units::Target => {
                    let mut first = [0.0; 3];
                    for (c, f) in first.iter_mut().enumerate().take(dims) {
                        *f = f64::from(o[dims * HIP + c]);
                    }
                    let h0 = *p.out_hip0.get_or_insert(first);
                    for j in 0..JOINTS {
                        for c in 0..dims {
                            let v = f64::from(o[dims * j + c]);
                            o[dims * j + c] = ((v - h0[c]) / target.unit + anchor[c]) as f32;
                        }
                    }
                }
            }
            if dims == 3 {
                // (x, depth, y down) → right-handed, y up: (x, −y, −depth).
                for j in o.chunks_exact_mut(3) {
                    (j[1], j[2]) = (-j[2], -j[1]);
                }
            }
            check_finite(o, "output (inputs too large for f32 at this frame scale)")?;
            p.done = t + 1;
        }
        Ok(())
    }
}
