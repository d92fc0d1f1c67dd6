//! Many characters live: streams on one model pushed together ([`StreamGroup`]).
//!
//! Each member has its own target body, view code and output; the layers that fall due run
//! once for all members, their rows side by side in each kernel call (the weights streamed
//! once per call, not once per member). Every member's frames are bit-identical to its own
//! [`Stream`](super::Stream). Two kinds:
//! - independent members, each replaying its own source: members join and leave between
//!   pushes, each starting its clip at its first push;
//! - one shared source onto many bodies ([`Pipeline::stream_group_shared`]): the motion
//!   encoder runs once for all; members join before the first push and may leave any time.
//!
//! ```
//! use transmomo::{stream::{MemberSlot, StreamOptions}, Model, Part};
//! let bytes = std::fs::read(concat!(env!("CARGO_MANIFEST_DIR"), "/fixtures/official_f16.safetensors")).unwrap();
//! let model = Model::load(&bytes, vec![0.0f32; transmomo::model::storage_len(&bytes)?])?;
//! let p = model.pipeline();
//! // A 64-frame clip (15, 2, 64) in pixels: the target's body, and the view's calibration.
//! let t = 64;
//! let clip: Vec<f32> = (0..30 * t).map(|i| 200.0 + (i / t) as f32 * 9.0 + ((i % t) as f32 * 0.2).sin()).collect();
//! let mut body = vec![0.0; model.arch().code_channels(Part::Body)];
//! let mut view = vec![0.0; model.arch().code_channels(Part::View)];
//! let mut ws = vec![0.0; p.target_workspace_len(t)?.max(p.source_view_workspace_len(t)?)];
//! let info = p.encode_target(&clip, t, 512.0, &mut body, &mut ws)?;
//! p.source_view_code(&clip, t, 512.0, &mut view, &mut ws)?;
//! // One performer onto two characters.
//! let mut slots = [MemberSlot::EMPTY; 2];
//! let mut state = vec![0.0; p.stream_group_state_len(2, true)?];
//! let mut group = p.stream_group_shared(&mut slots, &mut state, 512.0)?;
//! for m in 0..2 {
//!     group.join(m, &body, &view, &info, &StreamOptions::default(), m == 1)?; // member 1 in 3D
//! }
//! let stride = 45 * (p.stream_latency()? + 1);
//! let (mut outs, mut counts) = (vec![0.0; 2 * stride], [0; 2]);
//! let mut returned = 0;
//! for f in 0..t {
//!     let frame: Vec<f32> = (0..30).map(|r| clip[r * t + f]).collect();
//!     group.push(&frame, &mut outs, stride, &mut counts)?;
//!     returned += counts[0];
//! }
//! group.flush_shared(&mut outs, stride, &mut counts)?;
//! assert_eq!(returned + counts[0], t);
//! # Ok::<(), transmomo::Error>(())
//! ```
#![forbid(unsafe_code)]

use super::layers::{Batch, Layout, Sched, Tracks, BATCH, CHUNK, MAX_MEMBERS};
use super::{fill_confident, hold, learn_column, Frames, Held, Progress, StreamOptions};
use crate::error::{check_len, Error, Result};
use crate::model::Model;
use crate::pipeline::{Pipeline, TargetInfo};
use crate::skeleton::{unit_for_height, JOINTS, LEARN_2D};
use core::ops::Range;

/// One member's place in a [`StreamGroup`]: the caller owns the array of them, as the
/// state (nothing allocates).
#[derive(Clone, Copy, Debug)]
pub struct MemberSlot(Option<Member>);

impl MemberSlot {
    /// A free slot.
    pub const EMPTY: MemberSlot = MemberSlot(None);
}

#[derive(Clone, Copy, Debug)]
struct Member {
    frames: Frames,
    /// Its schedule (independent members; a shared source's is the group's).
    sched: Sched,
    p: Progress,
    prev_raw: [f32; 30],
    flushed: bool,
    /// Its outputs left float's range: it takes no more frames.
    failed: bool,
    /// This push: it runs its layers, the frames written before it, its learning column.
    running: bool,
    first: usize,
    column: [f32; LEARN_2D],
    /// This push's frame (filled, for a confidence push), and each joint's last confident
    /// position.
    raw: [f32; LEARN_2D],
    held: Held,
    /// A shared source's preview: the progress and failure to restore after it.
    stash: (Progress, bool),
}

/// A shared source's schedule and hip start.
#[derive(Clone, Copy, Debug)]
struct Shared {
    sched: Sched,
    prev_raw: [f32; 30],
    su: f64,
    flushed: bool,
    held: Held,
}

/// Streams on one model pushed together (see the module docs).
pub struct StreamGroup<'a, S> {
    model: &'a Model<S>,
    lay: Layout,
    slots: &'a mut [MemberSlot],
    state: &'a mut [f32],
    shared: Option<Shared>,
    /// Occupied slots in order (a shared source's members).
    order: [u16; MAX_MEMBERS],
    count: usize,
    /// The rows of a kernel call, kept between pushes (set up once).
    batch: Batch<BATCH>,
}

impl<'m, S: AsRef<[f32]>> Pipeline<'m, S> {
    /// `f32`s of state a [`StreamGroup`] of `members` slots needs (with `shared`, one source
    /// for all: the motion encoder's rings once).
    pub fn stream_group_state_len(&self, members: usize, shared: bool) -> Result<usize> {
        Ok(self.group_layout(members, shared)?.len)
    }

    fn group_layout(&self, members: usize, shared: bool) -> Result<Layout> {
        Layout::new(self.model)
            .map_err(Error::InvalidArgument)?
            .grouped(members, shared)
    }

    /// A group of independent members, one per slot of `slots` (all free at first), in
    /// `state` ([`Pipeline::stream_group_state_len`] of `slots.len()`).
    pub fn stream_group<'a>(
        &self,
        slots: &'a mut [MemberSlot],
        state: &'a mut [f32],
    ) -> Result<StreamGroup<'a, S>>
    where
        'm: 'a,
    {
        self.group(slots, state, None)
    }

    /// A group whose members all retarget one source, from frames `source_height` pixels
    /// high: its motion encoder runs once per frame for all of them.
    pub fn stream_group_shared<'a>(
        &self,
        slots: &'a mut [MemberSlot],
        state: &'a mut [f32],
        source_height: f64,
    ) -> Result<StreamGroup<'a, S>>
    where
        'm: 'a,
    {
        let su = unit_for_height(source_height)?;
        let shared = Shared {
            sched: Sched::new(),
            prev_raw: [0.0; 30],
            su,
            flushed: false,
            held: [None; JOINTS],
        };
        self.group(slots, state, Some(shared))
    }

    fn group<'a>(
        &self,
        slots: &'a mut [MemberSlot],
        state: &'a mut [f32],
        shared: Option<Shared>,
    ) -> Result<StreamGroup<'a, S>>
    where
        'm: 'a,
    {
        let lay = self.group_layout(slots.len(), shared.is_some())?;
        crate::model::check_ws(state, lay.len)?;
        slots.iter_mut().for_each(|s| *s = MemberSlot::EMPTY);
        Ok(StreamGroup {
            model: self.model,
            lay,
            slots,
            state,
            shared,
            order: [0; MAX_MEMBERS],
            count: 0,
            batch: Batch::new(),
        })
    }
}

impl<S: AsRef<[f32]>> StreamGroup<'_, S> {
    /// Slots (members at most).
    pub fn slots(&self) -> usize {
        self.slots.len()
    }

    /// Whether slot `m` holds a member.
    pub fn is_member(&self, m: usize) -> bool {
        self.slots.get(m).is_some_and(|s| s.0.is_some())
    }

    /// Whether member `m`'s outputs left float's range (it takes no more frames).
    pub fn failed(&self, m: usize) -> bool {
        self.slots
            .get(m)
            .and_then(|s| s.0)
            .is_some_and(|s| s.failed)
    }

    /// Frames member `m` returned so far.
    pub fn frames_out(&self, m: usize) -> usize {
        self.slots.get(m).and_then(|s| s.0).map_or(0, |s| s.p.done)
    }

    /// Puts a member in free slot `m`: a stream onto the encoded target `body`, `target`
    /// ([`Pipeline::encode_target`]) with the fixed `view` code, as
    /// [`Pipeline::stream`] (`joints3d`: as [`Pipeline::stream_joints3d`]). In a group
    /// with a shared source, only before its first push, and `opts.source_height` is the
    /// group's.
    pub fn join(
        &mut self,
        m: usize,
        body: &[f32],
        view: &[f32],
        target: &TargetInfo,
        opts: &StreamOptions,
        joints3d: bool,
    ) -> Result<()> {
        if m >= self.slots.len() {
            return Err(Error::InvalidArgument("no such slot"));
        }
        if self.slots[m].0.is_some() {
            return Err(Error::InvalidArgument(
                "the slot holds a member: leave it first",
            ));
        }
        let su = match &self.shared {
            Some(sh) if sh.sched.frames() > 0 => {
                return Err(Error::InvalidArgument(
                    "members join a shared source before its first push",
                ))
            }
            Some(sh) => sh.su,
            None => unit_for_height(opts.source_height)?,
        };
        self.model
            .pipeline()
            .check_codes(body, Some(view), target)?;
        self.lay.fold_codes(self.model, body, view, self.state, m);
        self.slots[m].0 = Some(Member {
            frames: Frames {
                su,
                units: opts.units,
                target: *target,
                dims: if joints3d { 3 } else { 2 },
                start: [0.0; 2],
            },
            sched: Sched::new(),
            p: Progress::default(),
            prev_raw: [0.0; 30],
            flushed: false,
            failed: false,
            running: false,
            first: 0,
            column: [0.0; LEARN_2D],
            raw: [0.0; LEARN_2D],
            held: [None; JOINTS],
            stash: (Progress::default(), false),
        });
        self.reorder();
        Ok(())
    }

    /// Frees slot `m` (its member's frames not yet returned are dropped).
    pub fn leave(&mut self, m: usize) -> Result<()> {
        match self.slots.get_mut(m) {
            Some(s) if s.0.is_some() => {
                s.0 = None;
                self.reorder();
                Ok(())
            }
            _ => Err(Error::InvalidArgument("the slot holds no member")),
        }
    }

    fn reorder(&mut self) {
        self.count = 0;
        for (i, s) in self.slots.iter().enumerate() {
            if s.0.is_some() {
                self.order[self.count] = i as u16;
                self.count += 1;
            }
        }
    }

    /// Pushes one frame to every member (30 values, joint-major pixels, as
    /// [`Stream::push`](super::Stream::push)): `frames` holds one per slot, slot after slot
    /// (those of free, flushed or failed slots are not read), or, with a shared source, the
    /// one source frame. Member `m`'s final frames go to `outs[m * stride..]` (at most
    /// `stride` floats: room for [`Pipeline::stream_latency`] + 1 frames is always enough)
    /// and their count to `counts[m]` (0 for free slots). Frames and room are checked for
    /// every member before anything changes: an error leaves the group as it was. A member
    /// whose outputs leave float's range fails ([`StreamGroup::failed`]; the others' frames
    /// are written) and the push returns [`Error::NonFinite`].
    pub fn push(
        &mut self,
        frames: &[f32],
        outs: &mut [f32],
        stride: usize,
        counts: &mut [usize],
    ) -> Result<()> {
        self.push_with(frames, None, outs, stride, counts)
    }

    /// [`StreamGroup::push`] of detector frames with per-joint confidences (15 per slot, slot
    /// after slot, or 15 for a shared source), each member's frame filled as
    /// [`Stream::push_with_confidence`](super::Stream::push_with_confidence) fills it. A limb
    /// joint missing before it was ever confident is [`Error::MissingJoint`], and nothing is
    /// taken.
    pub fn push_with_confidence(
        &mut self,
        frames: &[f32],
        conf: &[f32],
        min_conf: f32,
        outs: &mut [f32],
        stride: usize,
        counts: &mut [usize],
    ) -> Result<()> {
        self.push_with(frames, Some((conf, min_conf)), outs, stride, counts)
    }

    fn push_with(
        &mut self,
        frames: &[f32],
        conf: Option<(&[f32], f32)>,
        outs: &mut [f32],
        stride: usize,
        counts: &mut [usize],
    ) -> Result<()> {
        self.outputs(outs, stride, counts)?;
        match self.shared {
            Some(sh) => self.push_shared(sh, frames, conf, outs, stride, counts),
            None => self.push_each(frames, conf, outs, stride, counts),
        }
    }

    fn push_each(
        &mut self,
        frames: &[f32],
        conf: Option<(&[f32], f32)>,
        outs: &mut [f32],
        stride: usize,
        counts: &mut [usize],
    ) -> Result<()> {
        check_len(
            frames.len(),
            LEARN_2D * self.slots.len(),
            "one frame per slot",
        )?;
        if let Some((c, _)) = conf {
            check_len(
                c.len(),
                JOINTS * self.slots.len(),
                "confidences for every slot",
            )?;
        }
        // Check every member's frame and room first.
        for (m, slot) in self.slots.iter_mut().enumerate() {
            let Some(mb) = slot.0.as_mut().filter(|mb| !mb.flushed && !mb.failed) else {
                continue;
            };
            let frame = &frames[LEARN_2D * m..][..LEARN_2D];
            let raw = frame_of(
                frame,
                conf.map(|(c, t)| (&c[JOINTS * m..][..JOINTS], t)),
                &mb.held,
            )?;
            let n = mb.sched.frames();
            let (column, first) = learn_column(self.model, &raw, n, &mb.prev_raw, mb.frames.su)?;
            mb.raw = raw;
            let due = self.lay.frames_after_push(mb.sched)?;
            room(stride, mb.frames.dims, due - mb.p.done)?;
            mb.column = column;
            if n == 0 {
                mb.frames.start = first;
            }
            mb.running = due > mb.sched.emitted_frames();
        }
        for (m, slot) in self.slots.iter_mut().enumerate() {
            let Some(mb) = slot.0.as_mut().filter(|mb| !mb.flushed && !mb.failed) else {
                continue;
            };
            self.lay
                .append_member(&mut mb.sched, &mb.column, self.state, m)?;
            mb.prev_raw = mb.raw;
            mb.first = mb.p.done;
        }
        let mut t = Each(Writer {
            slots: self.slots,
            outs,
            stride,
            stats: self.model.stats(),
            end: usize::MAX,
            only: None,
            newly_failed: false,
        });
        self.lay
            .run_group(self.model, &mut t, self.state, &mut self.batch)?;
        let failed = t.0.newly_failed;
        for (m, slot) in self.slots.iter_mut().enumerate() {
            if let Some(mb) = slot.0.as_mut() {
                if !mb.flushed && !mb.failed {
                    hold(&mut mb.held, &mb.raw);
                }
                counts[m] = mb.p.done - mb.first;
                mb.first = mb.p.done;
                mb.running = false;
            }
        }
        if failed {
            return Err(Error::NonFinite(
                "a member's output (see StreamGroup::failed)",
            ));
        }
        Ok(())
    }

    fn push_shared(
        &mut self,
        mut sh: Shared,
        frame: &[f32],
        conf: Option<(&[f32], f32)>,
        outs: &mut [f32],
        stride: usize,
        counts: &mut [usize],
    ) -> Result<()> {
        if sh.flushed {
            return Err(Error::InvalidArgument("the stream was flushed"));
        }
        let n = sh.sched.frames();
        let raw = frame_of(frame, conf, &sh.held)?;
        let (column, first) = learn_column(self.model, &raw, n, &sh.prev_raw, sh.su)?;
        let due = self.lay.frames_after_push(sh.sched)?;
        for &m in &self.order[..self.count] {
            if let Some(mb) = self.slots[m as usize].0.filter(|mb| !mb.failed) {
                room(stride, mb.frames.dims, due - mb.p.done)?;
            }
        }
        let running = due > sh.sched.emitted_frames();
        self.lay
            .append_member(&mut sh.sched, &column, self.state, 0)?;
        sh.prev_raw = raw;
        hold(&mut sh.held, &raw);
        for &m in &self.order[..self.count] {
            if let Some(mb) = self.slots[m as usize].0.as_mut() {
                if n == 0 {
                    mb.frames.start = first;
                }
                mb.first = mb.p.done;
            }
        }
        let r = if running {
            self.run_shared(&mut sh, outs, stride, usize::MAX)
        } else {
            Ok(false)
        };
        self.shared = Some(sh);
        self.finish_counts(counts)?;
        if r? {
            return Err(Error::NonFinite(
                "a member's output (see StreamGroup::failed)",
            ));
        }
        Ok(())
    }

    fn run_shared(
        &mut self,
        sh: &mut Shared,
        outs: &mut [f32],
        stride: usize,
        end: usize,
    ) -> Result<bool> {
        let mut t = SharedTrack {
            sched: &mut sh.sched,
            order: &self.order[..self.count],
            w: Writer {
                slots: self.slots,
                outs,
                stride,
                stats: self.model.stats(),
                end,
                only: None,
                newly_failed: false,
            },
        };
        self.lay
            .run_group(self.model, &mut t, self.state, &mut self.batch)?;
        Ok(t.w.newly_failed)
    }

    fn finish_counts(&mut self, counts: &mut [usize]) -> Result<()> {
        for &m in &self.order[..self.count] {
            if let Some(mb) = self.slots[m as usize].0.as_mut() {
                counts[m as usize] = mb.p.done - mb.first;
                mb.first = mb.p.done;
            }
        }
        Ok(())
    }

    /// Ends member `m`'s clip (independent members) as [`Stream::flush`](super::Stream::flush):
    /// writes its frames not yet returned into `out` and returns how many; it takes no more
    /// frames (leave the slot to reuse it).
    pub fn flush_member(&mut self, m: usize, out: &mut [f32]) -> Result<usize> {
        if self.shared.is_some() {
            return Err(Error::InvalidArgument(
                "a shared source ends with flush_shared",
            ));
        }
        let mb = self.live_member(m)?;
        let n = mb.sched.frames();
        if n == 0 {
            return Err(Error::SequenceTooShort { frames: 0, min: 1 });
        }
        room(out.len(), mb.frames.dims, n - mb.p.done)?;
        let r = self.run_to_end(m, mb, usize::MAX, out);
        if let Some(mb) = self.slots[m].0.as_mut() {
            mb.running = false;
            mb.flushed = true;
        }
        r
    }

    /// Ends member `m`'s clip as it is in `mb` (its schedule, or a preview's copy of it) and
    /// runs it alone, writing its frames up to `end` into `out`; returns how many. The slot
    /// holds the member as that run left it.
    fn run_to_end(
        &mut self,
        m: usize,
        mut mb: Member,
        end: usize,
        out: &mut [f32],
    ) -> Result<usize> {
        self.lay
            .finish_member(self.model, &mut mb.sched, self.state, m)?;
        mb.first = mb.p.done;
        mb.running = true;
        self.slots[m].0 = Some(mb);
        let len = out.len();
        let mut t = Each(Writer {
            slots: self.slots,
            outs: out,
            stride: len,
            stats: self.model.stats(),
            end,
            only: Some(m),
            newly_failed: false,
        });
        let r = self
            .lay
            .run_group(self.model, &mut t, self.state, &mut self.batch);
        let failed = t.0.newly_failed;
        r?;
        if failed {
            return Err(Error::NonFinite(
                "output (inputs too large for f32 at this frame scale)",
            ));
        }
        Ok(self.slots[m].0.map_or(0, |p| p.p.done - p.first))
    }

    /// Low-latency preview of independent member `m`, as
    /// [`Stream::provisional`](super::Stream::provisional): its frames not yet final up to
    /// `lag` behind its input, into `out`; returns how many. Changes nothing in the group.
    pub fn provisional_member(&mut self, m: usize, lag: usize, out: &mut [f32]) -> Result<usize> {
        if self.shared.is_some() {
            return Err(Error::InvalidArgument(
                "a shared source previews with provisional_shared",
            ));
        }
        let saved = self.live_member(m)?;
        let n = saved.sched.frames();
        if n == 0 || n.saturating_sub(lag) <= saved.p.done {
            return Ok(0);
        }
        let end = n - lag;
        room(out.len(), saved.frames.dims, end - saved.p.done)?;
        // A flush on a copy of the schedule: it appends past every ring's newest column and
        // never over one the member keeps (the layout's capacities allow it).
        let mut pv = saved;
        pv.sched = pv.sched.preview();
        let r = self.run_to_end(m, pv, end, out);
        self.slots[m].0 = Some(saved);
        r
    }

    /// The shared source, if it takes frames (`other`: the error of an independent group).
    fn live_shared(&self, other: &'static str) -> Result<Shared> {
        let Some(sh) = self.shared else {
            return Err(Error::InvalidArgument(other));
        };
        if sh.flushed {
            return Err(Error::InvalidArgument("the stream was flushed"));
        }
        Ok(sh)
    }

    /// Checks a call's outputs (one count per slot, `stride` floats per slot) and zeroes the
    /// counts.
    fn outputs(&self, outs: &[f32], stride: usize, counts: &mut [usize]) -> Result<()> {
        let n = self.slots.len();
        check_len(counts.len(), n, "one count per slot")?;
        if outs.len() / n.max(1) < stride {
            return Err(Error::BufferTooSmall {
                needed: stride.saturating_mul(n),
                got: outs.len(),
            });
        }
        counts.iter_mut().for_each(|c| *c = 0);
        Ok(())
    }

    /// Member `m`, if it takes frames.
    fn live_member(&self, m: usize) -> Result<Member> {
        let Some(mb) = self.slots.get(m).and_then(|s| s.0) else {
            return Err(Error::InvalidArgument("the slot holds no member"));
        };
        if mb.flushed {
            return Err(Error::InvalidArgument("the stream was flushed"));
        }
        if mb.failed {
            return Err(Error::NonFinite(
                "output (inputs too large for f32 at this frame scale)",
            ));
        }
        Ok(mb)
    }

    /// Low-latency preview of a shared source's members: each member's frames not yet final
    /// up to `lag` behind the input, laid out as [`StreamGroup::push`] writes them. Changes
    /// nothing in the group.
    pub fn provisional_shared(
        &mut self,
        lag: usize,
        outs: &mut [f32],
        stride: usize,
        counts: &mut [usize],
    ) -> Result<()> {
        let sh = self.live_shared("independent members preview with provisional_member")?;
        self.outputs(outs, stride, counts)?;
        let n = sh.sched.frames();
        let end = n.saturating_sub(lag);
        for &m in &self.order[..self.count] {
            if let Some(mb) = self.slots[m as usize].0.filter(|mb| !mb.failed) {
                room(stride, mb.frames.dims, end.saturating_sub(mb.p.done))?;
            }
        }
        if n == 0
            || self.order[..self.count]
                .iter()
                .all(|&m| self.slots[m as usize].0.is_none_or(|mb| end <= mb.p.done))
        {
            return Ok(());
        }
        for &m in &self.order[..self.count] {
            if let Some(mb) = self.slots[m as usize].0.as_mut() {
                mb.stash = (mb.p, mb.failed);
                mb.first = mb.p.done;
            }
        }
        let mut pv = sh;
        pv.sched = pv.sched.preview();
        let r = self
            .lay
            .finish_member(self.model, &mut pv.sched, self.state, 0)
            .and_then(|()| self.run_shared(&mut pv, outs, stride, end));
        let mut failed = false;
        for &m in &self.order[..self.count] {
            if let Some(mb) = self.slots[m as usize].0.as_mut() {
                counts[m as usize] = mb.p.done - mb.first;
                failed |= mb.failed && !mb.stash.1;
                (mb.p, mb.failed) = mb.stash;
                mb.first = mb.p.done;
            }
        }
        r?;
        if failed {
            return Err(Error::NonFinite(
                "a member's output (see StreamGroup::failed)",
            ));
        }
        Ok(())
    }

    /// Ends a shared source's clip: every member's frames not yet returned, as
    /// [`StreamGroup::push`] writes them. The group takes no more frames.
    pub fn flush_shared(
        &mut self,
        outs: &mut [f32],
        stride: usize,
        counts: &mut [usize],
    ) -> Result<()> {
        let mut sh = self.live_shared("independent members end with flush_member")?;
        self.outputs(outs, stride, counts)?;
        let n = sh.sched.frames();
        if n == 0 {
            return Err(Error::SequenceTooShort { frames: 0, min: 1 });
        }
        for &m in &self.order[..self.count] {
            if let Some(mb) = self.slots[m as usize].0.filter(|mb| !mb.failed) {
                room(stride, mb.frames.dims, n - mb.p.done)?;
            }
        }
        self.lay
            .finish_member(self.model, &mut sh.sched, self.state, 0)?;
        for &m in &self.order[..self.count] {
            if let Some(mb) = self.slots[m as usize].0.as_mut() {
                mb.first = mb.p.done;
            }
        }
        let r = self.run_shared(&mut sh, outs, stride, n);
        sh.flushed = true;
        self.shared = Some(sh);
        self.finish_counts(counts)?;
        if r? {
            return Err(Error::NonFinite(
                "a member's output (see StreamGroup::failed)",
            ));
        }
        Ok(())
    }
}

/// The frame a member takes: `frame` as it is, or filled from its confidences.
fn frame_of(frame: &[f32], conf: Option<(&[f32], f32)>, held: &Held) -> Result<[f32; LEARN_2D]> {
    match conf {
        Some((c, min)) => fill_confident(frame, c, min, held),
        None => {
            check_len(
                frame.len(),
                LEARN_2D,
                "a frame is 15 joints x 2 coordinates",
            )?;
            Ok(core::array::from_fn(|i| frame[i]))
        }
    }
}

/// [`Error::BufferTooSmall`] unless `len` floats hold `count` frames of `dims`.
fn room(len: usize, dims: usize, count: usize) -> Result<()> {
    let needed = JOINTS * dims * count;
    if len < needed {
        return Err(Error::BufferTooSmall { needed, got: len });
    }
    Ok(())
}

/// Where a run's members write their frames: member `m` at `outs[m * stride..]` (or at the
/// start, when only one member runs), frames up to `end`; a member whose outputs leave
/// float's range is marked failed.
struct Writer<'t, 's> {
    slots: &'t mut [MemberSlot],
    outs: &'t mut [f32],
    stride: usize,
    stats: crate::skeleton::Stats<'s>,
    end: usize,
    only: Option<usize>,
    newly_failed: bool,
}

impl Writer<'_, '_> {
    /// Member `m`'s decoded columns `outs` (of `frames` pushed: its own count if `None`).
    fn write(
        &mut self,
        m: usize,
        frames: Option<usize>,
        stage: (&[f32], usize, usize),
        outs: Range<usize>,
    ) -> Result<()> {
        let Some(mb) = self.slots[m].0.as_mut().filter(|mb| !mb.failed) else {
            return Ok(());
        };
        let frames = frames.unwrap_or(mb.sched.frames());
        let off = if self.only.is_some() {
            0
        } else {
            m * self.stride
        };
        let out = &mut self.outs[off..][..self.stride];
        let (first, mut p) = (mb.first, mb.p);
        match mb.frames.write(
            &self.stats,
            &mut p,
            frames,
            self.end,
            first,
            stage,
            outs,
            out,
        ) {
            Ok(()) => mb.p = p,
            Err(_) => {
                mb.failed = true;
                self.newly_failed = true;
            }
        }
        Ok(())
    }
}

/// Independent members: a track each (only `w.only`, when set).
struct Each<'t, 's>(Writer<'t, 's>);

impl Tracks for Each<'_, '_> {
    fn count(&self) -> usize {
        self.0.slots.len()
    }
    fn sched(&mut self, t: usize) -> Option<&mut Sched> {
        if self.0.only.is_some_and(|o| o != t) {
            return None;
        }
        let mb = self.0.slots[t].0.as_mut()?;
        mb.running.then_some(&mut mb.sched)
    }
    fn members(&self, _: usize) -> usize {
        1
    }
    fn member(&self, t: usize, _: usize) -> usize {
        t
    }
    fn emit(
        &mut self,
        m: usize,
        stage: &[f32],
        stride: usize,
        base: usize,
        outs: Range<usize>,
    ) -> Result<()> {
        self.0.write(m, None, (stage, stride, base), outs)
    }
}

/// A shared source: one track decoding for every member of `order`.
struct SharedTrack<'t, 's> {
    sched: &'t mut Sched,
    order: &'t [u16],
    w: Writer<'t, 's>,
}

impl Tracks for SharedTrack<'_, '_> {
    fn count(&self) -> usize {
        1
    }
    fn sched(&mut self, _: usize) -> Option<&mut Sched> {
        Some(self.sched)
    }
    fn members(&self, _: usize) -> usize {
        self.order.len()
    }
    fn member(&self, _: usize, i: usize) -> usize {
        self.order[i] as usize
    }
    fn emit(
        &mut self,
        m: usize,
        stage: &[f32],
        stride: usize,
        base: usize,
        outs: Range<usize>,
    ) -> Result<()> {
        let frames = self.sched.frames();
        self.w.write(m, Some(frames), (stage, stride, base), outs)
    }
}

const _: () = assert!(CHUNK <= 8 && MAX_MEMBERS <= u16::MAX as usize);
