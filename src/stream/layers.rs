//! The stream's per-layer state: each conv layer of the motion encoder and the decoder keeps
//! its input in a ring of columns and computes an output as soon as every column it reads
//! is known. Reflection padding applies at the clip's real start at once and at its end
//! only at flush, where the input is first mirrored to the next valid length as the offline
//! pipeline does; so every output is the offline one.
//!
//! [`Layout`] is computed once per model (at load): the layers' geometry, each ring's
//! capacity and the stream's latency, found by running the schedule on counters alone
//! ([`Sched`] without compute) over enough frames to reach its periodic steady state, with
//! a flush simulated after every push (a provisional preview is such a flush).
#![forbid(unsafe_code)]

use crate::error::{Error, Result};
use crate::kernels::packed::{self, WFormat, MAX_TAPS, NO_TAP, ROW_FLOATS};
use crate::kernels::{conv_out_len, Isa, UpTaps};
use crate::model::arch::MAX_LAYERS;
use crate::model::Model;
use core::ops::Range;

/// Layers a stream runs: the motion encoder's, then the decoder's.
const MAX_STREAM: usize = 2 * MAX_LAYERS;
/// Most body + view code channels (folded into a stack buffer at init).
const MAX_CONSTS: usize = 4096;
/// Most outputs a layer computes per step (bounds the columns a step appends downstream).
pub(super) const CHUNK: usize = 8;
/// Most members of a stream group.
pub const MAX_MEMBERS: usize = 1024;
/// Rows gathered for one kernel call (a group's members' rows go in calls of this many).
pub(super) const BATCH: usize = 128;

/// One layer as the schedule sees it.
#[derive(Clone, Copy, Debug)]
struct Geo {
    k: usize,
    stride: usize,
    pad: usize,
    /// Nearest ×2 upsampling before the conv (decoder layers).
    up: bool,
    /// Channels the ring holds (the decoder's first layer: the motion code only) and out.
    cin: usize,
    cout: usize,
    /// Storage offsets of the packed weights and padded bias, their format.
    packed: usize,
    bias: usize,
    wfmt: WFormat,
    /// Leaky ReLU after the conv (all but the decoder's last layer).
    relu: bool,
    /// Upsampling layers: the merged tap plan, and each phase's tap groups (made at load).
    taps: Option<UpTaps>,
    merged: Option<[[[u8; 4]; MAX_TAPS]; 2]>,
    /// Taps per pair in the packed weights (`k`, or more with pre-summed merged taps).
    taps_total: usize,
    /// The decoder's first layer: its bias is the stream's folded one.
    folded: bool,
}

impl Geo {
    /// A slot not holding a layer.
    const NONE: Geo = Geo {
        k: 0,
        stride: 1,
        pad: 0,
        up: false,
        cin: 0,
        cout: 0,
        packed: 0,
        bias: 0,
        wfmt: WFormat::F32,
        relu: false,
        folded: false,
        taps: None,
        merged: None,
        taps_total: 0,
    };

    /// Padded-input indices (upsampled domain for `up`) of output `o`'s first and last taps.
    fn taps_of(&self, o: usize) -> (isize, isize) {
        let lo = (self.stride * o) as isize - self.pad as isize;
        (lo, lo + self.k as isize - 1)
    }

    /// The input column padded index `j` reads, with `n` columns known (`fin`: all of them).
    fn column(&self, j: isize, n: usize, fin: bool) -> Option<usize> {
        let len = if self.up { 2 * n } else { n } as isize;
        let r = if j < 0 {
            -j
        } else if j >= len {
            if !fin {
                return None;
            }
            2 * (len - 1) - j
        } else {
            j
        };
        if r < 0 || r >= len {
            return None;
        }
        Some(if self.up { r as usize / 2 } else { r as usize })
    }

    /// Whether output `o` can be computed from `n` known input columns.
    fn ready(&self, o: usize, n: usize, fin: bool) -> bool {
        if fin && Some(o) >= self.out_len(n) {
            return false;
        }
        let (lo, hi) = self.taps_of(o);
        self.column(lo, n, fin).is_some() && self.column(hi, n, fin).is_some()
    }

    /// Outputs of a complete input of `n` columns.
    fn out_len(&self, n: usize) -> Option<usize> {
        conv_out_len(
            if self.up { 2 * n } else { n },
            self.k,
            self.stride,
            self.pad,
        )
    }

    /// First input column that outputs from `next` on, and the end reflection at flush
    /// (the input has `n` columns or more by then), may read.
    fn first_needed(&self, next: usize, n: usize) -> usize {
        let (lo, _) = self.taps_of(next);
        let lo = if self.up { lo.div_euclid(2) } else { lo }.max(0) as usize;
        let end = if self.up {
            (2 * n).saturating_sub(1 + self.pad) / 2
        } else {
            n.saturating_sub(1 + self.pad)
        };
        lo.min(end)
    }
}

/// A layer's counters: input columns appended, the first still kept, outputs made.
#[derive(Clone, Copy, Debug, Default)]
struct Counts {
    n: usize,
    keep: usize,
    done: usize,
}

/// The schedule's state: the counters of every layer, the frames pushed, whether the clip
/// ended. `Copy`, so a preview runs a flush on a copy and leaves the stream as it was.
#[derive(Clone, Copy, Debug)]
pub(super) struct Sched {
    c: [Counts; MAX_STREAM],
    /// Frames pushed (the clip's length once `fin`).
    frames: usize,
    /// The clip ended: the first ring holds its mirrored extension.
    fin: bool,
    /// A preview: columns the stream kept before it (`keep` here) must survive it.
    floor: [usize; MAX_STREAM],
    /// Outputs the last layer made.
    out: usize,
}

impl Sched {
    pub(super) fn new() -> Sched {
        Sched {
            c: [Counts::default(); MAX_STREAM],
            frames: 0,
            fin: false,
            floor: [usize::MAX; MAX_STREAM],
            out: 0,
        }
    }

    /// Frames pushed.
    pub(super) fn frames(&self) -> usize {
        self.frames
    }

    /// Decoded frames made (at most the frames pushed: the mirrored ones are not frames).
    fn emitted(&self) -> usize {
        self.out.min(self.frames)
    }

    /// Decoded frames made so far.
    pub(super) fn emitted_frames(&self) -> usize {
        self.emitted()
    }

    /// A copy for a preview: what the stream keeps now is protected from its appends.
    pub(super) fn preview(&self) -> Sched {
        let mut p = *self;
        for (f, c) in p.floor.iter_mut().zip(&self.c) {
            *f = c.keep;
        }
        p
    }
}

/// Geometry, ring capacities and the state's regions, per model.
#[derive(Clone, Copy, Debug)]
pub struct Layout {
    geo: [Geo; MAX_STREAM],
    nl: usize,
    cap: [usize; MAX_STREAM],
    /// `f32` offsets of each ring in the state, of the folded bias, of the staging of the
    /// last layer's outputs, and the state's length.
    ring: [usize; MAX_STREAM],
    bias: usize,
    stage: usize,
    pub(super) len: usize,
    /// Most frames a pushed frame waits before it is final.
    pub(super) latency: usize,
    /// Members whose state the regions hold side by side (1 for a [`super::Stream`]): each
    /// ring is `(cin, lanes x cap)`, member `m`'s columns from `m x cap`, so the rows of
    /// every member share one tile pass. The first `shared` rings (the motion encoder's,
    /// and its output, when the members share a source) hold one lane only.
    lanes: usize,
    shared: usize,
    /// Rows of each kind the state's table holds for one kernel call ([`CHUNK`] for a
    /// stream, [`BATCH`] for a group): the table lives in the state, not on the stack.
    row_cap: usize,
    /// Frames from the end the first ring keeps for the flush's mirrored extension, and
    /// below which length it keeps everything.
    ext_gap: usize,
    ext_all: usize,
}

/// Receives each chunk of decoded columns: the member, the staging (row stride, the
/// member's first column: its slot `t % CHUNK` from there) and the columns' range.
pub(super) type Emit<'e> = dyn FnMut(usize, &[f32], usize, usize, Range<usize>) -> Result<()> + 'e;

/// A no-op [`Emit`] (dry runs).
fn nothing(_: usize, _: &[f32], _: usize, _: usize, _: Range<usize>) -> Result<()> {
    Ok(())
}

/// What a step appends and computes: the counters always; with `run`, the rings too.
struct Run<'r> {
    isa: Isa,
    store: &'r [f32],
    slope: f32,
    state: &'r mut [f32],
}

/// Ring capacities and latency seen by a dry run.
#[derive(Default)]
struct Seen {
    cap: [usize; MAX_STREAM],
    latency: usize,
}

impl Layout {
    /// The layout of `model`'s stream, or why it cannot stream.
    pub(crate) fn new<S: AsRef<[f32]>>(
        model: &Model<S>,
    ) -> core::result::Result<Layout, &'static str> {
        let a = model.arch();
        if a.motion.pool.is_some() {
            return Err("streaming needs a motion encoder without pooling");
        }
        let mut geo = [Geo::NONE; MAX_STREAM];
        let mut nl = 0;
        let mut period = 1;
        for (net, up) in [(&a.motion, false), (&a.decoder, true)] {
            let last = net.layers().len() - 1;
            for (i, l) in net.layers().iter().enumerate() {
                if l.k > MAX_TAPS {
                    return Err("streaming needs kernels of at most 32 taps");
                }
                if up && (l.up.is_none() || l.stride != 1) {
                    return Err("streaming needs a decoder of upsampling stride-1 convs");
                }
                if !up {
                    period *= l.stride;
                }
                geo[nl] = Geo {
                    k: l.k,
                    stride: l.stride,
                    pad: l.pad,
                    up,
                    cin: l.packed_cin(),
                    cout: l.cout,
                    packed: l.packed,
                    bias: l.bias_p,
                    wfmt: l.wfmt,
                    relu: !(up && i == last),
                    folded: l.wsum.is_some(),
                    taps: l.up.map(|(t, _)| t),
                    merged: l.up.map(|(t, _)| {
                        [0, 1].map(|ph| packed::phase_taps(&t, l.k, l.packed_taps(), ph))
                    }),
                    taps_total: l.packed_taps(),
                };
                nl += 1;
            }
        }
        if !geo[nl - 1].up || geo[nl - 1].cout != crate::skeleton::LEARN_3D {
            return Err("streaming needs the decoder's 45 output channels");
        }
        let d0 = &a.decoder.layers()[0];
        if d0.wsum.is_none() || d0.cin - d0.const_from > MAX_CONSTS {
            return Err("streaming needs a decoder whose first layer folds the codes");
        }
        let min = model
            .arch()
            .motion_frames_at_least(1)
            .map_err(|_| "no valid motion length")?;
        let mut gap = 1;
        for n in 1..=4 * min {
            let te = model
                .arch()
                .motion_frames_at_least(n)
                .map_err(|_| "no valid motion length")?;
            gap = gap.max(te - n + 1);
        }
        let mut lay = Layout {
            geo,
            nl,
            cap: [0; MAX_STREAM],
            ring: [0; MAX_STREAM],
            bias: 0,
            stage: 0,
            len: 0,
            latency: 0,
            lanes: 1,
            shared: 0,
            row_cap: CHUNK,
            ext_gap: gap,
            ext_all: 2 * min.max(gap),
        };
        // The dry run: pushes to a steady state (past the span every layer's taps cover,
        // whose schedule repeats with the period), a flush simulated after each.
        let span: usize = geo[..nl].iter().map(|g| g.k).sum::<usize>() * period;
        let frames = span + 2 * lay.ext_all + 4 * period;
        let mut seen = Seen::default();
        let mut s = Sched::new();
        for _ in 0..frames {
            let before = s.emitted();
            let due = lay.frames_after_push(s).map_err(|_| "stream schedule")?;
            lay.append_frame(&mut s, None, &mut seen)
                .map_err(|_| "stream schedule")?;
            lay.after_push(&mut s, due, None, &mut seen, &mut nothing)
                .map_err(|_| "stream schedule")?;
            if s.emitted() > before {
                seen.latency = seen.latency.max(s.frames - 1 - before);
            }
            let mut f = s.preview();
            lay.finish(model, &mut f, None, 0, &mut seen)
                .and_then(|()| {
                    lay.step_all::<CHUNK>(&mut One(&mut f, &mut nothing), None, &mut seen, None)
                })
                .map_err(|_| "stream schedule")?;
            if f.emitted() != f.frames {
                return Err("stream schedule: a flush left frames");
            }
        }
        for l in 0..nl {
            lay.cap[l] = seen.cap[l].max(1);
        }
        lay.latency = seen.latency;
        lay.place();
        Ok(lay)
    }

    /// The layout of `lanes` members side by side; with `shared`, one motion encoder for all
    /// (its rings and its output ring hold one lane).
    pub(super) fn grouped(&self, lanes: usize, shared: bool) -> Result<Layout> {
        if lanes == 0 || lanes > MAX_MEMBERS {
            return Err(Error::InvalidArgument("a group has 1 to 1024 members"));
        }
        let mut lay = *self;
        lay.lanes = lanes;
        lay.shared = if shared { self.encoder_layers() + 1 } else { 0 };
        lay.row_cap = BATCH;
        lay.place();
        Ok(lay)
    }

    /// Layers of the motion encoder (the first ones the stream runs).
    pub(super) fn encoder_layers(&self) -> usize {
        self.geo[..self.nl].iter().take_while(|g| !g.up).count()
    }

    /// Lanes ring `ring` holds (ring `nl` is the last layer's staging).
    fn lanes_of(&self, ring: usize) -> usize {
        if ring < self.shared {
            1
        } else {
            self.lanes
        }
    }

    /// Ring `ring` for member `m`: its offset in the state, its row stride, the first
    /// column of the member's lane, the lane's capacity.
    fn ring_of(&self, ring: usize, m: usize) -> (usize, usize, usize, usize) {
        let (off, cap) = if ring == self.nl {
            (self.stage, CHUNK)
        } else {
            (self.ring[ring], self.cap[ring])
        };
        let lanes = self.lanes_of(ring);
        (off, cap * lanes, if lanes == 1 { 0 } else { m * cap }, cap)
    }

    /// Offset of member `m`'s folded bias.
    pub(super) fn bias_of(&self, m: usize) -> usize {
        self.bias + m * packed::padded(self.geo[self.folded_layer()].cout)
    }

    fn folded_layer(&self) -> usize {
        self.geo[..self.nl]
            .iter()
            .position(|g| g.folded)
            .unwrap_or(0)
    }

    /// Where row `i` of kind `kind` lies in the state's row table.
    fn row_at(&self, kind: usize, i: usize) -> usize {
        (kind * self.row_cap + i) * ROW_FLOATS
    }

    /// The state's regions: the kernels' row table, every member's folded bias, each ring,
    /// the last layer's staging.
    fn place(&mut self) {
        let mut off = 3 * self.row_cap * ROW_FLOATS;
        self.bias = off;
        off += self.lanes * packed::padded(self.geo[self.folded_layer()].cout);
        for l in 0..self.nl {
            self.ring[l] = off;
            off += self.geo[l].cin * self.cap[l] * self.lanes_of(l);
        }
        self.stage = off;
        off += self.geo[self.nl - 1].cout * CHUNK * self.lanes;
        self.len = off;
    }

    /// Folds the body and view codes into the decoder's first bias, in `state`: they are
    /// constant over time, so the layer convolves the motion code only (as offline).
    pub(super) fn fold_codes<S: AsRef<[f32]>>(
        &self,
        model: &Model<S>,
        body: &[f32],
        view: &[f32],
        state: &mut [f32],
        member: usize,
    ) {
        let (isa, store, _) = model.kernel_parts();
        let l = &model.arch().decoder.layers()[0];
        let Some(wsum) = l.wsum else {
            unreachable!("Layout::new requires a folding first decoder layer")
        };
        let nc = l.cin - l.const_from;
        let mut consts = [0f32; MAX_CONSTS];
        consts[..body.len()].copy_from_slice(body);
        consts[body.len()..nc].copy_from_slice(view);
        let nbias = packed::padded(l.cout);
        packed::fold_constants(
            isa,
            &consts[..nc],
            1,
            nc,
            &store[wsum..][..packed::packed_len(l.cout, nc, 1)],
            &store[l.bias_p..][..nbias],
            &mut state[self.bias_of(member)..][..nbias],
        );
    }

    /// Appends a pushed frame to the first ring (with `write`: its learning-space column,
    /// into the state).
    fn append_frame(
        &self,
        s: &mut Sched,
        write: Option<(&[f32], &mut [f32], usize)>,
        seen: &mut Seen,
    ) -> Result<()> {
        let n = s.c[0].n;
        self.check_room(s, 0, n)?;
        if let Some((column, state, m)) = write {
            let (off, stride, base, cap) = self.ring_of(0, m);
            for (ch, &v) in column.iter().enumerate().take(self.geo[0].cin) {
                state[off + ch * stride + base + n % cap] = v;
            }
        }
        s.c[0].n += 1;
        s.frames += 1;
        self.note_append(s, 0, seen);
        Ok(())
    }

    /// Decoded frames made once a frame is pushed onto `s` (the schedule on counters).
    pub(super) fn frames_after_push(&self, mut s: Sched) -> Result<usize> {
        s.c[0].n += 1;
        s.frames += 1;
        self.step_all::<CHUNK>(
            &mut One(&mut s, &mut nothing),
            None,
            &mut Seen::default(),
            None,
        )?;
        Ok(s.emitted())
    }

    /// After a push that makes `due` frames final ([`Layout::frames_after_push`]): runs
    /// the layers only if that is more than were, so each runs once a period on a period's
    /// rows (streaming its weights once, not once per output). What is computable depends
    /// only on the frames pushed, so the frames come out at the same push as computing
    /// every output at once would give.
    fn after_push(
        &self,
        s: &mut Sched,
        due: usize,
        run: Option<&mut Run<'_>>,
        seen: &mut Seen,
        emit: &mut Emit<'_>,
    ) -> Result<()> {
        if due > s.emitted() {
            let mut b = run.as_ref().map(|_| Batch::<CHUNK>::new());
            self.step_all(&mut One(s, emit), run, seen, b.as_mut())?;
        }
        Ok(())
    }

    /// Pushes the frame `column` (learning space) after which `due` frames are final, or
    /// with `finish` ends the clip, running the layers in `state` and handing each chunk of
    /// decoded columns to `emit`.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn advance<S: AsRef<[f32]>>(
        &self,
        model: &Model<S>,
        s: &mut Sched,
        push: Option<(&[f32], usize)>,
        state: &mut [f32],
        emit: &mut Emit<'_>,
    ) -> Result<()> {
        let (isa, store, slope) = model.kernel_parts();
        let mut seen = Seen::default();
        if let Some((column, _)) = push {
            self.append_frame(s, Some((column, &mut *state, 0)), &mut seen)?;
        }
        let mut run = Run {
            isa,
            store,
            slope,
            state,
        };
        match push {
            Some((_, due)) => self.after_push(s, due, Some(&mut run), &mut seen, emit),
            None => {
                self.finish(model, s, Some(&mut run), 0, &mut seen)?;
                let mut b = Batch::<CHUNK>::new();
                self.step_all(&mut One(s, emit), Some(&mut run), &mut seen, Some(&mut b))
            }
        }
    }

    /// A group's push of member `m`'s learning-space `column` onto its schedule `s`
    /// (the rings only: [`Layout::run_group`] steps the layers).
    pub(super) fn append_member(
        &self,
        s: &mut Sched,
        column: &[f32],
        state: &mut [f32],
        m: usize,
    ) -> Result<()> {
        self.append_frame(s, Some((column, state, m)), &mut Seen::default())
    }

    /// A group's end of track `t`'s clip: its first ring mirrored (member `m`'s lane).
    pub(super) fn finish_member<S: AsRef<[f32]>>(
        &self,
        model: &Model<S>,
        s: &mut Sched,
        state: &mut [f32],
        m: usize,
    ) -> Result<()> {
        let (isa, store, slope) = model.kernel_parts();
        let mut run = Run {
            isa,
            store,
            slope,
            state,
        };
        self.finish(model, s, Some(&mut run), m, &mut Seen::default())
    }

    /// Steps the running tracks of a group until none computes more, their members' rows
    /// side by side in each kernel call.
    pub(super) fn run_group<S: AsRef<[f32]>>(
        &self,
        model: &Model<S>,
        tracks: &mut dyn Tracks,
        state: &mut [f32],
        batch: &mut Batch<BATCH>,
    ) -> Result<()> {
        let (isa, store, slope) = model.kernel_parts();
        let mut run = Run {
            isa,
            store,
            slope,
            state,
        };
        self.step_all(tracks, Some(&mut run), &mut Seen::default(), Some(batch))
    }

    /// Records ring `l`'s live span after an append (dry run).
    fn note_append(&self, s: &Sched, l: usize, seen: &mut Seen) {
        let floor = s.c[l].keep.min(s.floor[l]);
        seen.cap[l] = seen.cap[l].max(s.c[l].n - floor);
    }

    /// Whether layer `l`'s input is complete (the clip ended and the layers above are done).
    fn input_final(&self, s: &Sched, l: usize) -> bool {
        if !s.fin {
            return false;
        }
        (0..l).all(|i| Some(s.c[i].done) == self.geo[i].out_len(s.c[i].n))
    }

    /// Steps every layer of every running track until none can compute more; the rows of
    /// a layer go to the kernels `B` at a time.
    fn step_all<const B: usize>(
        &self,
        tracks: &mut dyn Tracks,
        mut run: Option<&mut Run<'_>>,
        seen: &mut Seen,
        mut batch: Option<&mut Batch<B>>,
    ) -> Result<()> {
        loop {
            let mut progress = false;
            for l in 0..self.nl {
                progress |=
                    self.step::<B>(tracks, l, run.as_deref_mut(), seen, batch.as_deref_mut())?;
            }
            if !progress {
                return Ok(());
            }
        }
    }

    /// Ends the clip in `s`: mirrors the first ring (member `m`'s lane) to the next valid
    /// length; the caller then runs every layer to its end.
    fn finish<S: AsRef<[f32]>>(
        &self,
        model: &Model<S>,
        s: &mut Sched,
        mut run: Option<&mut Run<'_>>,
        m: usize,
        seen: &mut Seen,
    ) -> Result<()> {
        let t = s.frames;
        let te = model.arch().motion_frames_at_least(t)?;
        let period = 2 * (t - 1);
        let (off, stride, base, cap) = self.ring_of(0, m);
        for e in t..te {
            let mm = if period == 0 { 0 } else { e % period };
            let src = if mm < t { mm } else { period - mm };
            self.check_room(s, 0, e)?;
            if let Some(r) = run.as_deref_mut() {
                for ch in 0..self.geo[0].cin {
                    let row = &mut r.state[off + ch * stride + base..][..cap];
                    row[e % cap] = row[src % cap];
                }
            }
            s.c[0].n = e + 1;
            self.note_append(s, 0, seen);
        }
        s.fin = true;
        Ok(())
    }

    /// Fails if appending column `col` to ring `l` would overwrite one still needed.
    fn check_room(&self, s: &Sched, l: usize, col: usize) -> Result<()> {
        let floor = s.c[l].keep.min(s.floor[l]);
        if self.cap[l] != 0 && col - floor >= self.cap[l] {
            return Err(Error::InvalidArgument(
                "stream ring full (internal schedule error)",
            ));
        }
        Ok(())
    }

    /// Computes up to [`CHUNK`] new outputs of layer `l` on each running track; returns
    /// whether any made one.
    fn step<const B: usize>(
        &self,
        tracks: &mut dyn Tracks,
        l: usize,
        mut run: Option<&mut Run<'_>>,
        seen: &mut Seen,
        mut batch: Option<&mut Batch<B>>,
    ) -> Result<bool> {
        let g = &self.geo[l];
        let last = l + 1 == self.nl;
        // Rows per member's lane when the layer writes one (else once for the track).
        let per_member = self.lanes_of(l + 1) != 1;
        let mut any = false;
        for t in 0..tracks.count() {
            let Some(s) = tracks.sched(t) else { continue };
            let fin = self.input_final(s, l);
            let (n, o0) = (s.c[l].n, s.c[l].done);
            let mut o1 = o0;
            while o1 - o0 < CHUNK && g.ready(o1, n, fin) {
                o1 += 1;
            }
            if o1 == o0 {
                continue;
            }
            any = true;
            if !last {
                for col in o0..o1 {
                    self.check_room(s, l + 1, col)?;
                }
            }
            self.commit(s, l, o1, n, fin, seen);
            let k = if per_member { tracks.members(t) } else { 1 };
            for i in 0..k {
                let m = tracks.member(t, i);
                match (run.as_deref_mut(), batch.as_deref_mut()) {
                    (Some(r), Some(b)) => {
                        self.gather(r, b, tracks, l, m, o0..o1, n, fin)?;
                    }
                    _ if last => tracks.emit(m, &[], 0, 0, o0..o1)?,
                    _ => {}
                }
            }
        }
        if let (Some(r), Some(b)) = (run, batch) {
            self.flush(r, b, tracks, l)?;
        }
        Ok(any)
    }

    /// The counters after layer `l` computed outputs up to `o1` of `n` input columns.
    fn commit(&self, s: &mut Sched, l: usize, o1: usize, n: usize, fin: bool, seen: &mut Seen) {
        let g = &self.geo[l];
        let last = l + 1 == self.nl;
        s.c[l].done = o1;
        // What the layer still reads: from its next output's first tap, and at flush its
        // end reflection; the first ring also the frames the flush mirrors.
        let mut keep = if fin && Some(o1) == g.out_len(n) {
            n
        } else {
            g.first_needed(o1, n)
        };
        if l == 0 && !fin {
            let ext = if n < self.ext_all {
                0
            } else {
                n - self.ext_gap
            };
            keep = keep.min(ext);
        }
        s.c[l].keep = s.c[l].keep.max(keep);
        if last {
            s.out = o1;
        } else {
            s.c[l + 1].n = o1;
            self.note_append(s, l + 1, seen);
        }
    }

    /// Adds member `m`'s rows for layer `l`'s outputs `outs` to the batch (running it first
    /// when full, or when the layer's folded bias is another member's).
    #[allow(clippy::too_many_arguments)]
    fn gather<const B: usize>(
        &self,
        r: &mut Run<'_>,
        b: &mut Batch<B>,
        tracks: &mut dyn Tracks,
        l: usize,
        m: usize,
        outs: Range<usize>,
        n: usize,
        fin: bool,
    ) -> Result<()> {
        let g = &self.geo[l];
        debug_assert_eq!(B, self.row_cap, "the batch's capacity is the table's");
        if b.total + outs.len() > B || (g.folded && b.total > 0 && b.member != m) {
            self.flush(r, b, tracks, l)?;
        }
        b.member = m;
        let (_, _, xbase, cap) = self.ring_of(l, m);
        let (_, _, ybase, ycap) = self.ring_of(l + 1, m);
        // Three kinds of rows, each one tile table: single taps (strided convs and the
        // reflected borders of upsampling ones), and each upsampling phase's merged taps:
        // the offline arithmetic bit for bit. (Single taps for every row would stream the
        // weights once instead of once per phase, but round differently, and the hip track
        // integrates the decoder's output: 1e-3 px of drift by 2,000 frames, measured.)
        for o in outs.clone() {
            let (lo, _) = g.taps_of(o);
            let mut idx = [0u32; MAX_TAPS];
            // Rows the merged taps compute exactly, as the batch driver picks them
            // (`packed::merged_columns`: interior, and borders whose pairs stay together).
            let merged = g.taps.filter(|_| g.up).and_then(|t| {
                let col = |kk: usize| {
                    g.column(lo + kk as isize, n, fin)
                        .expect("a ready output reads known columns")
                };
                packed::merged_columns(&t, g.k, o % 2, col).map(|at| (t, at))
            });
            let kind = if let Some((t, at)) = merged {
                let phase = o % 2;
                for (v, &c) in idx.iter_mut().zip(&at).take(t.n[phase]) {
                    *v = (xbase + c % cap) as u32;
                }
                1 + phase
            } else {
                for (kk, v) in idx.iter_mut().enumerate().take(g.k) {
                    let c = g
                        .column(lo + kk as isize, n, fin)
                        .expect("a ready output reads known columns");
                    *v = (xbase + c % cap) as u32;
                }
                0
            };
            // The row into the state's table, as `packed::conv_rows_in` reads it.
            let at = self.row_at(kind, b.count[kind]);
            let row = &mut r.state[at..][..ROW_FLOATS];
            row[0] = f32::from_bits((ybase + o % ycap) as u32);
            for (v, &i) in row[1..].iter_mut().zip(&idx) {
                *v = f32::from_bits(i);
            }
            b.count[kind] += 1;
        }
        b.total += outs.len();
        if l + 1 == self.nl {
            b.pending[b.npending] = (m, outs);
            b.npending += 1;
        }
        Ok(())
    }

    /// Runs the batch's rows of layer `l` on the kernels, from its ring into the next one
    /// (or the staging, for the last layer), then hands decoded columns to `emit`.
    fn flush<const B: usize>(
        &self,
        r: &mut Run<'_>,
        b: &mut Batch<B>,
        tracks: &mut dyn Tracks,
        l: usize,
    ) -> Result<()> {
        if b.total == 0 {
            return Ok(());
        }
        let g = &self.geo[l];
        let (xoff, xlen, _, _) = self.ring_of(l, b.member);
        let (yoff, ylen, _, _) = self.ring_of(l + 1, b.member);
        let fmt = g.wfmt;
        let nbias = packed::padded(g.cout);
        let pn = fmt.slots(packed::packed_len(g.cout, g.cin, g.taps_total));
        {
            // The row table leads the state, the regions the kernels read and write follow.
            let (table, rest) = r.state.split_at_mut(self.bias);
            let (head, tail) = rest.split_at_mut(yoff - self.bias);
            let (xoff, boff) = (xoff - self.bias, self.bias_of(b.member) - self.bias);
            let x = &head[xoff..][..g.cin * xlen];
            let bias = if g.folded {
                &head[boff..][..nbias]
            } else {
                &r.store[g.bias..][..nbias]
            };
            let y = &mut tail[..g.cout * ylen];
            let w = &r.store[g.packed..][..pn];
            let slope = g.relu.then_some(r.slope);
            let single: [[u8; 4]; MAX_TAPS] =
                core::array::from_fn(|j| [j as u8, NO_TAP, NO_TAP, NO_TAP]);
            for kind in 0..3 {
                if b.count[kind] == 0 {
                    continue;
                }
                let (taps, ntaps) = match (kind, &g.merged, &g.taps) {
                    (0, _, _) => (&single, g.k),
                    (_, Some(m), Some(t)) => (&m[kind - 1], t.n[kind - 1]),
                    _ => unreachable!("merged rows only in upsampling layers"),
                };
                packed::conv_rows_in(
                    r.isa,
                    x,
                    xlen,
                    g.cin,
                    w,
                    fmt,
                    g.taps_total,
                    bias,
                    slope,
                    taps,
                    ntaps,
                    &table[self.row_at(kind, 0)..],
                    b.count[kind],
                    g.cout,
                    ylen,
                    y,
                );
            }
        }
        if l + 1 == self.nl {
            let stage = &r.state[self.stage..][..g.cout * ylen];
            for (m, outs) in b.pending[..b.npending].iter().cloned() {
                tracks.emit(m, stage, ylen, self.ring_of(self.nl, m).2, outs)?;
            }
        }
        b.count = [0; 3];
        b.total = 0;
        b.npending = 0;
        Ok(())
    }
}

/// The schedules a step runs: one per independent member, or one that a shared source
/// drives, its members decoding side by side.
pub(super) trait Tracks {
    /// Schedules (some may not run now).
    fn count(&self) -> usize;
    /// Track `t`'s schedule, if it runs now.
    fn sched(&mut self, t: usize) -> Option<&mut Sched>;
    /// Members track `t` decodes for, and the `i`-th of them (its lane).
    fn members(&self, t: usize) -> usize;
    fn member(&self, t: usize, i: usize) -> usize;
    /// Hands member `m` its decoded columns `outs`, in the staging (as [`Emit`]).
    fn emit(
        &mut self,
        m: usize,
        stage: &[f32],
        stride: usize,
        base: usize,
        outs: Range<usize>,
    ) -> Result<()>;
}

/// One schedule decoding for member 0 (a [`super::Stream`], a dry run).
struct One<'s, 'e>(&'s mut Sched, &'s mut Emit<'e>);

impl Tracks for One<'_, '_> {
    fn count(&self) -> usize {
        1
    }
    fn sched(&mut self, _: usize) -> Option<&mut Sched> {
        Some(self.0)
    }
    fn members(&self, _: usize) -> usize {
        1
    }
    fn member(&self, _: usize, _: usize) -> usize {
        0
    }
    fn emit(
        &mut self,
        m: usize,
        stage: &[f32],
        stride: usize,
        base: usize,
        outs: Range<usize>,
    ) -> Result<()> {
        (self.1)(m, stage, stride, base, outs)
    }
}

/// Rows gathered for the kernels, by kind (single taps, each phase's merged taps), up to `B`
/// in all, of one member when the layer's bias is folded; the last layer's decoded ranges
/// to hand out once they are computed.
pub(super) struct Batch<const B: usize> {
    count: [usize; 3],
    total: usize,
    member: usize,
    pending: [(usize, Range<usize>); B],
    npending: usize,
}

impl<const B: usize> Batch<B> {
    pub(super) fn new() -> Self {
        Batch {
            count: [0; 3],
            total: 0,
            member: 0,
            pending: core::array::from_fn(|_| (0, 0..0)),
            npending: 0,
        }
    }
}
