//! Live retargeting, frame by frame, with the offline result (exact mode).
//!
//! A [`Stream`] takes source frames one at a time (a webcam and a pose detector, a network
//! feed) and returns each retargeted frame once it is final: equal to what
//! [`Model::retarget_pixels_with`] gives for the whole clip with the same body and view
//! codes. The view code cannot be causal (offline it is pooled over the whole source), so
//! it is a parameter: take it from a calibration clip with [`Model::source_view_code`].
//!
//! How: the network runs on a sliding window of the learning-space frames whose start is a
//! multiple of the motion encoder's period (8 for the official model), so its codes are the
//! offline ones; outputs too close to a window edge that is not a real end of the clip (the
//! reflection padding there differs) are recomputed in a later window. A frame is final
//! [`Model::stream_latency`] frames after it arrives at most (45-52 frames for the official
//! model: 1.5-1.7 s at 30 fps, 0.75-0.87 s at 60 fps), and [`Stream::flush`] ends the clip
//! (the last window mirrors to a valid length as the offline pipeline does). The hip track
//! is integrated as offline, in `f64`. Everything lives in the caller's state buffer
//! ([`Model::stream_state_len`]); nothing allocates.
//!
//! [`Stream::provisional`] previews the frames not yet final at a chosen lag (the window
//! mirrored at its end, as if the clip ended now); the final frames supersede them.
//!
//! The window is recomputed every 8 frames, so a frame costs about a window's run / 8 (see
//! the README); per-layer state would be cheaper and is not done.
#![forbid(unsafe_code)]

use crate::error::{check_finite, check_len, Error, Result};
use crate::model::{Model, Part};
use crate::pipeline::{extend_reflect, Options, TargetInfo, Units};
use crate::skeleton::{preprocess, row_joint, unit_for_height, HIP, JOINTS, LEARN_2D, LEARN_3D};

/// The motion path's period and its contamination margins (frames a window edge spoils).
#[derive(Clone, Copy, Debug)]
struct Margins {
    period: usize,
    left: usize,
}

impl<S: AsRef<[f32]>> Model<S> {
    fn margins(&self) -> Result<Margins> {
        let a = self.arch();
        if a.motion.pool.is_some() {
            return Err(Error::InvalidArgument(
                "streaming needs a motion encoder without pooling",
            ));
        }
        let (mut period, mut left) = (1usize, 0usize);
        for l in a.motion.layers() {
            period *= l.stride;
            left = (left + l.pad).div_ceil(l.stride);
        }
        for l in a.decoder.layers() {
            left = 2 * left + l.pad;
        }
        Ok(Margins { period, left })
    }

    /// Output frames at the end of a window of `w` frames that its right edge spoils.
    fn right_margin(&self, w: usize) -> usize {
        let a = self.arch();
        let (mut n, mut r) = (w, 0usize);
        let step = |n: usize, r: usize, k: usize, s: usize, p: usize| -> (usize, usize) {
            let out = crate::kernels::conv_out_len(n, k, s, p).unwrap_or(0);
            // Output o is clean while its last tap s*o - p + k - 1 stays below n - r.
            let clean = (n + p).checked_sub(r + k).map_or(0, |v| v / s + 1).min(out);
            (out, out - clean)
        };
        for l in a.motion.layers() {
            (n, r) = step(n, r, l.k, l.stride, l.pad);
        }
        for l in a.decoder.layers() {
            (n, r) = step(2 * n, 2 * r, l.k, l.stride, l.pad);
        }
        r
    }

    /// Most frames a pushed frame waits before it is final (before flush).
    pub fn stream_latency(&self) -> Result<usize> {
        let m = self.margins()?;
        Ok(self.right_margin(self.stream_window(&m)?) + m.period - 1)
    }

    /// The steady window length: both margins, a period of new frames, rounded to periods.
    fn stream_window(&self, m: &Margins) -> Result<usize> {
        let w =
            (m.left + self.right_margin(16 * m.period) + 2 * m.period).next_multiple_of(m.period);
        let w = self.motion_frames_at_least(w)?;
        Ok(w)
    }

    /// `f32`s of state a [`Stream`] needs (the window, its workspace, the codes).
    pub fn stream_state_len(&self) -> Result<usize> {
        let m = self.margins()?;
        let cap = self.stream_window(&m)? + 2 * m.period;
        // At flush the window may be mirrored up to a period past the buffer.
        let we = self.motion_frames_at_least(cap + m.period)?;
        let lm = self.check_motion_frames(we)?;
        let (cm, cb, cv) = (
            self.code_channels(Part::Motion),
            self.code_channels(Part::Body),
            self.code_channels(Part::View),
        );
        Ok(cb
            + cv
            + LEARN_2D * cap
            + LEARN_2D * we
            + LEARN_3D * we
            + cm * lm
            + self
                .encode_workspace_len(Part::Motion, we)?
                .max(self.decode_workspace_len(lm)?))
    }

    /// The view code [`Model::retarget_pixels`] computes for `source` `(15, 2, ts)` from a
    /// frame `height` pixels high: for a stream, from a calibration clip.
    pub fn source_view_code(
        &self,
        source: &[f32],
        ts: usize,
        height: f64,
        view: &mut [f32],
        ws: &mut [f32],
    ) -> Result<()> {
        crate::model::check_ws(ws, self.source_view_workspace_len(ts)?)?;
        check_len(
            view.len(),
            self.code_channels(Part::View),
            "view code must hold the view channels",
        )?;
        let tv = ts.max(self.arch().view.min_frames());
        let lv = self.code_len(Part::View, tv)?;
        let (tmp, rest) = ws.split_at_mut(LEARN_2D * ts);
        let (padded, rest) = rest.split_at_mut(LEARN_2D * tv);
        let (seq, rest) = rest.split_at_mut(self.code_channels(Part::View) * lv);
        preprocess(source, ts, unit_for_height(height)?, self.stats(), tmp)?;
        extend_reflect(tmp, ts, padded, tv);
        self.encode_view(padded, 1, tv, view, seq, rest)
    }

    /// Workspace of [`Model::source_view_code`].
    pub fn source_view_workspace_len(&self, ts: usize) -> Result<usize> {
        if ts == 0 {
            return Err(Error::SequenceTooShort { frames: 0, min: 1 });
        }
        let tv = ts.max(self.arch().view.min_frames());
        let lv = self.code_len(Part::View, tv)?;
        Ok(LEARN_2D * (ts + tv)
            + self.code_channels(Part::View) * lv
            + self.encode_workspace_len(Part::View, tv)?)
    }

    /// A stream onto an encoded target (`body`, `target` from [`Model::encode_target`]) with
    /// a fixed `view` code, in `state` ([`Model::stream_state_len`] `f32`s). `opts`: the
    /// source frame height and the output units (`angles` and `official_length` are refused).
    pub fn stream<'a>(
        &'a self,
        body: &[f32],
        view: &[f32],
        target: &TargetInfo,
        opts: &Options,
        state: &'a mut [f32],
    ) -> Result<Stream<'a, S>> {
        self.stream_dims(body, view, target, opts, state, 2)
    }

    /// [`Model::stream`] whose frames are the decoder's 3D joints, 45 values each
    /// (`[x0, y0, z0, ...]`, right-handed, y up, as [`Model::retarget_joints3d`] writes
    /// them) instead of their projection; with the clip's own view code
    /// ([`Model::source_view_code`] of the whole clip) equal to
    /// [`Model::retarget_joints3d_with`] of the whole clip.
    pub fn stream_joints3d<'a>(
        &'a self,
        body: &[f32],
        view: &[f32],
        target: &TargetInfo,
        opts: &Options,
        state: &'a mut [f32],
    ) -> Result<Stream<'a, S>> {
        self.stream_dims(body, view, target, opts, state, 3)
    }

    fn stream_dims<'a>(
        &'a self,
        body: &[f32],
        view: &[f32],
        target: &TargetInfo,
        opts: &Options,
        state: &'a mut [f32],
        dims: usize,
    ) -> Result<Stream<'a, S>> {
        if opts.angles.is_some() || opts.official_length {
            return Err(Error::InvalidArgument(
                "a stream outputs the 2D view; angles and official_length are refused",
            ));
        }
        let m = self.margins()?;
        crate::model::check_ws(state, self.stream_state_len()?)?;
        let (cb, cv) = (
            self.code_channels(Part::Body),
            self.code_channels(Part::View),
        );
        self.check_codes(body, Some(view), target)?;
        let su = unit_for_height(opts.source_height)?;
        state[..cb].copy_from_slice(body);
        state[cb..cb + cv].copy_from_slice(view);
        let cap = self.stream_window(&m)? + 2 * m.period;
        Ok(Stream {
            model: self,
            state,
            m,
            cap,
            su,
            units: opts.units,
            target: *target,
            n: 0,
            base: 0,
            w0: 0,
            done: 0,
            runs_at: 0,
            prev_raw: [0.0; 30],
            start: [0.0; 2],
            hip: [0.0; 3],
            out_hip0: None,
            flushed: false,
            dims,
        })
    }
}

/// A live retarget (see the module docs). Frames in are 30 values, joint-major:
/// `[x0, y0, x1, y1, ..., x14, y14]` in pixels; frames out the same (45 values, `[x0, y0,
/// z0, ...]`, for [`Model::stream_joints3d`]).
pub struct Stream<'a, S> {
    model: &'a Model<S>,
    state: &'a mut [f32],
    m: Margins,
    /// Frames the learning-space buffer holds at most.
    cap: usize,
    su: f64,
    units: Units,
    target: TargetInfo,
    /// Frames pushed.
    n: usize,
    /// Absolute index of the buffer's first frame.
    base: usize,
    /// Start of the next window (a multiple of the period, >= base).
    w0: usize,
    /// Frames returned as final.
    done: usize,
    /// `n` when the window last ran.
    runs_at: usize,
    prev_raw: [f32; 30],
    start: [f64; 2],
    hip: [f64; 3],
    out_hip0: Option<[f64; 3]>,
    flushed: bool,
    /// Coordinates per output joint: 2 (the projection) or 3 (3D joints, y up).
    dims: usize,
}

impl<S: AsRef<[f32]>> Stream<'_, S> {
    /// Frames pushed so far.
    pub fn frames_in(&self) -> usize {
        self.n
    }

    /// Frames returned so far.
    pub fn frames_out(&self) -> usize {
        self.done
    }

    /// The state's regions: the two codes, the learning-space buffer, the rest (scratch).
    fn layout(state: &mut [f32], codes: usize, cap: usize) -> (&mut [f32], &mut [f32], &mut [f32]) {
        let (c, rest) = state.split_at_mut(codes);
        let (buf, rest) = rest.split_at_mut(LEARN_2D * cap);
        (c, buf, rest)
    }

    fn codes_len(&self) -> usize {
        self.model.code_channels(Part::Body) + self.model.code_channels(Part::View)
    }

    /// Pushes one source frame (30 values, joint-major pixels, finite); writes the frames
    /// that became final into `out` (30 values each, 45 for 3D joints, frame after frame; room for
    /// [`Model::stream_latency`] + 1 frames is always enough) and returns how many.
    pub fn push(&mut self, frame: &[f32], out: &mut [f32]) -> Result<usize> {
        if self.flushed {
            return Err(Error::InvalidArgument("the stream was flushed"));
        }
        check_len(
            frame.len(),
            LEARN_2D,
            "a frame is 15 joints x 2 coordinates",
        )?;
        check_finite(frame, "frame")?;
        // The frame in the learning space: as `preprocess` of (previous, this) frames, so
        // the velocity row is the offline one.
        let mut raw = [0f32; 60];
        let mut learn = [0f32; 60];
        let prev = if self.n == 0 {
            frame
        } else {
            &self.prev_raw[..]
        };
        for j in 0..JOINTS {
            for c in 0..2 {
                raw[(2 * j + c) * 2] = prev[2 * j + c];
                raw[(2 * j + c) * 2 + 1] = frame[2 * j + c];
            }
        }
        let first = preprocess(&raw, 2, self.su, self.model.stats(), &mut learn)?;
        if self.n == 0 {
            self.start = first;
        }
        let col = if self.n == 0 { 0 } else { 1 };
        if self.n - self.base == self.cap {
            return Err(Error::InvalidArgument(
                "stream buffer full (internal schedule error)",
            ));
        }
        let (cap, slot, codes) = (self.cap, self.n - self.base, self.codes_len());
        let (_, buf, _) = Self::layout(self.state, codes, cap);
        for ch in 0..LEARN_2D {
            buf[ch * cap + slot] = learn[ch * 2 + col];
        }
        self.prev_raw.copy_from_slice(frame);
        self.n += 1;
        if self.n - self.runs_at >= self.m.period || self.n - self.base == self.cap {
            return self.run(false, out);
        }
        Ok(0)
    }

    /// Low-latency preview: writes provisional frames `frames_out()..frames_in() − lag`
    /// into `out` (as [`Stream::push`] lays them out) and returns how many. They are what the
    /// clip would give if it ended now (the window mirrored at its end, as [`Stream::flush`]
    /// does), so the newest is `lag` frames behind the input instead of up to
    /// [`Model::stream_latency`]; the final frames that `push` returns later supersede them
    /// (identical once `lag` reaches the latency). Changes nothing in the stream; costs one
    /// window run. How far they are from the final ones as a function of `lag`: README.
    pub fn provisional(&mut self, lag: usize, out: &mut [f32]) -> Result<usize> {
        if self.flushed {
            return Err(Error::InvalidArgument("the stream was flushed"));
        }
        if self.n == 0 || self.n.saturating_sub(lag) <= self.done {
            return Ok(0);
        }
        self.run_window(true, Some(lag), out)
    }

    /// Ends the clip: writes every frame not yet returned (at most the latency + the last
    /// period) and returns how many. The stream takes no more frames.
    pub fn flush(&mut self, out: &mut [f32]) -> Result<usize> {
        if self.flushed {
            return Err(Error::InvalidArgument("the stream was flushed"));
        }
        if self.n == 0 {
            return Err(Error::SequenceTooShort { frames: 0, min: 1 });
        }
        let r = self.run(true, out);
        self.flushed = true;
        r
    }

    /// Runs the window [w0, w1) and emits its final frames.
    fn run(&mut self, last: bool, out: &mut [f32]) -> Result<usize> {
        self.run_window(last, None, out)
    }

    /// Runs the window [w0, n) and emits frames from `done`: the final ones (`provisional:
    /// None`, committing them), or frames up to `n − lag` computed as if the clip ended now
    /// (`Some(lag)`, with `last`), which changes nothing in the stream.
    fn run_window(
        &mut self,
        last: bool,
        provisional: Option<usize>,
        out: &mut [f32],
    ) -> Result<usize> {
        let model = self.model;
        let commit = provisional.is_none();
        let w0 = self.w0;
        let avail = self.n - w0;
        // The window: up to the last valid length before flush; everything at flush, mirrored
        // to the length the offline pipeline pads the clip to.
        let (w, we) = if last {
            let ext = model.motion_frames_at_least(self.n)? - self.n;
            (avail, avail + ext)
        } else {
            let mut w = avail;
            while w > 0 && model.check_motion_frames(w).is_err() {
                w -= 1;
            }
            if w == 0 {
                self.runs_at = self.n;
                return Ok(0);
            }
            (w, w)
        };
        if !last && model.check_motion_frames(we).is_err() {
            return Ok(0);
        }
        let end = match provisional {
            Some(lag) => self.n.saturating_sub(lag),
            None if last => self.n,
            None => (w0 + w).saturating_sub(model.right_margin(we)),
        };
        if end <= self.done {
            if commit {
                self.runs_at = self.n;
            }
            return Ok(0);
        }
        let count = end - self.done;
        let fl = JOINTS * self.dims;
        if out.len() < fl * count {
            // Nothing is lost: the next push runs the window again.
            return Err(Error::BufferTooSmall {
                needed: fl * count,
                got: out.len(),
            });
        }
        if commit {
            self.runs_at = self.n;
        }
        let lm = model.check_motion_frames(we)?;
        let (cm, cb, cv) = (
            model.code_channels(Part::Motion),
            model.code_channels(Part::Body),
            model.code_channels(Part::View),
        );
        let (cap, base) = (self.cap, self.base);
        let (done, start, mut hips, su, units, target) = (
            self.done,
            self.start,
            self.hip,
            self.su,
            self.units,
            self.target,
        );
        let mut out_hip0 = self.out_hip0;
        let (codes, buf, rest) = Self::layout(self.state, cb + cv, cap);
        let (body, view) = codes.split_at(cb);
        let (win, rest) = rest.split_at_mut(LEARN_2D * we);
        let (dec, rest) = rest.split_at_mut(LEARN_3D * we);
        let (motion, ws) = rest.split_at_mut(cm * lm);
        // The window, channel-major, mirrored at its end only at flush.
        let off = w0 - base;
        for ch in 0..LEARN_2D {
            win[ch * we..ch * we + w].copy_from_slice(&buf[ch * cap + off..ch * cap + off + w]);
        }
        if we > w {
            // extend_reflect row by row, in place (rows are `we` long, the first `w` filled).
            for ch in 0..LEARN_2D {
                let row = &mut win[ch * we..(ch + 1) * we];
                let period = 2 * (w - 1);
                for t in w..we {
                    let m = if period == 0 { 0 } else { t % period };
                    row[t] = row[if m < w { m } else { period - m }];
                }
            }
        }
        model.encode_motion(win, 1, we, motion, ws)?;
        model.decode(motion, body, &view[..cv], 1, lm, dec, ws)?;
        // Emit [done, end): un-normalise, integrate the hip, convert units.
        let stats = model.stats();
        let value = |r: usize, col: usize, t: usize| {
            let (m, s) = (
                f64::from(stats.mean[3 * r + col]),
                f64::from(stats.std[3 * r + col]),
            );
            f64::from(dec[(3 * r + col) * we + t]) * s + m
        };
        let dims = self.dims;
        // Decoder columns (x, depth, vertical) of each output coordinate, and the hip's
        // start: the 2D track's, depth from 0.
        let (cols, start): (&[usize], [f64; 3]) = if dims == 2 {
            (&[0, 2], [start[0], start[1], 0.0])
        } else {
            (&[0, 1, 2], [start[0], 0.0, start[1]])
        };
        let anchor = if dims == 2 {
            [target.hip0[0], target.hip0[1], 0.0]
        } else {
            [target.hip0[0], 0.0, target.hip0[1]]
        };
        for (k, t) in (done..end).enumerate() {
            let tw = t - w0;
            let o = &mut out[fl * k..fl * (k + 1)];
            for (c, &col) in cols.iter().enumerate() {
                let hip = if t == 0 { start[c] } else { hips[c] } + value(JOINTS - 1, col, tw);
                hips[c] = hip;
                o[dims * HIP + c] = hip as f32;
                for r in 0..JOINTS - 1 {
                    o[dims * row_joint(r) + c] = ((value(r, col, tw) + hip) / 1.0) as f32;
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
                    let h0 = *out_hip0.get_or_insert(first);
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
        }
        check_finite(
            &out[..fl * count],
            "output (inputs too large for f32 at this frame scale)",
        )?;
        if !commit {
            return Ok(count);
        }
        self.hip = hips;
        self.out_hip0 = out_hip0;
        self.done = end;
        // The next window starts far enough back for its first unfinished frame, on a period.
        let next = self.done.saturating_sub(self.m.left) / self.m.period * self.m.period;
        let next = next.max(self.w0);
        if next > self.base {
            let shift = next - self.base;
            let keep = self.n - next;
            let (cap, codes) = (self.cap, self.codes_len());
            let (_, buf, _) = Self::layout(self.state, codes, cap);
            for ch in 0..LEARN_2D {
                buf.copy_within(ch * cap + shift..ch * cap + shift + keep, ch * cap);
            }
            self.base = next;
        }
        self.w0 = next;
        Ok(count)
    }
}
