//! One clip's retarget cut in time into chunks, for threads ([`Batch::retarget_threads`](super::Batch::retarget_threads)) or
//! an engine's job system (the C API's tasks).
//!
//! Each chunk runs every network on its stretch of the clip plus a halo: the outputs that a
//! cut's reflection padding spoils, found from the layers' kernels, paddings, strides and
//! pools. The outputs inside are the whole clip's bit for bit (an output's arithmetic
//! depends only on the inputs it reads), and the chunk keeps those. Four stages:
//!
//! 0. one task a chunk: its motion and view encoders on the source, its body encoder on the
//!    target, keeping its pieces of the three code sequences;
//! 1. one task: the pieces gathered into whole sequences, the body and view codes pooled
//!    (as one thread pools them);
//! 2. one task a chunk: its decoder on its codes plus a halo, keeping its frames;
//! 3. one task: the frames into the caller's output.
//!
//! A [`TaskPlan`] lays the workspace out so that the tasks of a stage touch disjoint ranges;
//! stage `s` may start once every task of stage `s − 1` has finished, and a stage's tasks
//! may run in any order. Clips too short for chunks to pay run as one chunk (no halo).
//! Batch 1; nothing allocates.

#![forbid(unsafe_code)]

use core::ops::Range;

use super::{Model, Net, Part};
use crate::error::{check_finite, check_len, Error, Result};
use crate::kernels::generic::{conv_out_len, global_pool};
use crate::kernels::Pool;
use crate::skeleton::{JOINTS, LEARN_2D, LEARN_3D};

/// Stages of a plan.
pub const MAX_STAGES: usize = 4;
/// Most chunks a clip is cut into.
pub const MAX_CHUNKS: usize = 64;
/// Fewest source frames a chunk gets: shorter chunks cost more in halos and thread starts
/// than a second thread saves (measured on the 2-core CI machine: README, Performance).
pub const CHUNK_FRAMES_MIN: usize = 256;

/// What one task does and which workspace ranges (in `f32`s) it reads and writes.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Task {
    /// Stage 0: chunk `chunk`'s encoders; writes its code pieces in `area`, its scratch.
    Encode { chunk: usize, area: Range<usize> },
    /// Stage 1: reads the code pieces in `areas`, writes the whole code sequences and the
    /// pooled codes in `codes`.
    Gather {
        codes: Range<usize>,
        areas: Range<usize>,
    },
    /// Stage 2: chunk `chunk`'s decoder; reads `codes`, writes its frames in `area`.
    Decode {
        chunk: usize,
        codes: Range<usize>,
        area: Range<usize>,
    },
    /// Stage 3: reads the frames in `areas` into the caller's output.
    Output { areas: Range<usize> },
}

/// A network run on a stretch: input `sub` (frames, or code columns for the decoder),
/// keeping outputs `keep` (the whole clip's positions).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
struct Span {
    sub: (usize, usize),
    keep: (usize, usize),
}

impl Span {
    fn sub_len(&self) -> usize {
        self.sub.1 - self.sub.0
    }

    fn keep_len(&self) -> usize {
        self.keep.1 - self.keep.0
    }
}

/// One chunk: its stretch of each network.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
struct Chunk {
    motion: Span,
    view: Span,
    body: Span,
    decoder: Span,
    /// Start of its area in the workspace, and the area's length.
    area: usize,
    area_len: usize,
}

/// The chunks and workspace layout of a time-split retarget (see the module docs).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TaskPlan {
    /// Source and target frames (the source a motion length, as for [`Model::retarget`]).
    pub frames_src: usize,
    pub frames_tgt: usize,
    /// The chunks asked for, and made (fewer for a clip too short for them to pay).
    pub parts: usize,
    pub chunks: usize,
    /// Number of stages, and the tasks of each.
    pub stages: usize,
    pub tasks: [usize; MAX_STAGES],
    /// `f32`s of workspace the tasks share.
    pub workspace_len: usize,
    /// Code lengths (motion, body, view sequences).
    lm: usize,
    lb: usize,
    lv: usize,
    chunk: [Chunk; MAX_CHUNKS],
}

impl TaskPlan {
    /// Chunk `chunk` of the plan.
    fn chunk_at(&self, chunk: usize) -> Result<&Chunk> {
        self.chunk[..self.chunks]
            .get(chunk)
            .ok_or(Error::InvalidArgument("no such chunk in the plan"))
    }
}

/// Outputs at the front and at the back of a network's run on `len` inputs that read the
/// reflection padding of a cut (exactly: a conv's output is spoiled when one of its taps
/// reads a spoiled input or the padding; an upsampled input is spoiled where its source
/// is; a pooled output where one of its pair is). `None` when the network cannot take
/// `len` inputs.
fn spoiled(net: &Net, len: usize) -> Option<(usize, usize)> {
    let (mut front, mut back, mut len) = (0usize, 0usize, len);
    for l in net.layers() {
        if net.upsample {
            (front, back, len) = (2 * front, 2 * back, 2 * len);
        }
        let out = conv_out_len(len, l.k, l.stride, l.pad)?;
        // Output o reads inputs o*stride − pad ..= o*stride − pad + k − 1.
        front = (front + l.pad).div_ceil(l.stride);
        let last_good = (len + l.pad).checked_sub(back + l.k).map(|v| v / l.stride);
        back = last_good.map_or(out, |g| out.saturating_sub(g + 1));
        len = out;
        if net.pool.is_some() {
            front = front.div_ceil(2);
            // Pair o reads 2o and 2o + 1; a trailing odd output is dropped.
            let pooled = len / 2;
            let last_good = len.checked_sub(back + 2).map(|v| v / 2);
            back = last_good.map_or(pooled, |g| pooled.saturating_sub(g + 1));
            len = pooled;
        }
        if len == 0 {
            return None;
        }
        front = front.min(len);
        back = back.min(len);
    }
    Some((front, back))
}

/// Input frames per output position of an encoder (its strides and pools).
fn encoder_scale(net: &Net) -> usize {
    let pools = if net.pool.is_some() { 2 } else { 1 };
    net.layers().iter().map(|l| l.stride * pools).product()
}

/// `f32`s a network's run on a stretch needs: its input, its output, its activations.
fn run_len(net: &Net, cin: usize, len: usize, cout: usize, out_len: usize) -> usize {
    cin * len + cout * out_len + net.act_len(len)
}

/// A model's retarget cut into tasks for a caller's job system ([`TaskPlan`], [`Task`]):
/// borrows the model ([`Model::tasks`]).
#[derive(Clone, Copy, Debug)]
pub struct Tasks<'m, S> {
    model: &'m Model<S>,
}

impl<S: AsRef<[f32]>> Model<S> {
    /// The job-system tasks on this model: [`Tasks`].
    pub fn tasks(&self) -> Tasks<'_, S> {
        Tasks { model: self }
    }
}

impl<'m, S: AsRef<[f32]>> Tasks<'m, S> {
    /// Plans a retarget of one source of `frames_src` onto one target of `frames_tgt` cut
    /// into at most `parts` chunks (e.g. the threads or the job system's workers); each
    /// chunk gets at least [`CHUNK_FRAMES_MIN`] source frames.
    pub fn task_plan(
        &self,
        frames_src: usize,
        frames_tgt: usize,
        parts: usize,
    ) -> Result<TaskPlan> {
        if parts == 0 {
            return Err(Error::InvalidArgument("parts must be at least 1"));
        }
        let (fs, ft) = (frames_src, frames_tgt);
        let lm = self.model.arch().check_motion_frames(fs)?;
        let lb = self.model.arch().code_len(Part::Body, ft)?;
        let lv = self.model.arch().code_len(Part::View, fs)?;
        let mut n = parts.min(MAX_CHUNKS).min(fs / CHUNK_FRAMES_MIN).max(1);
        loop {
            if let Some(p) = self.chunked(fs, ft, parts, n, lm, lb, lv) {
                return Ok(p);
            }
            // A stretch too short for a network (a tiny target): fewer chunks.
            n -= 1;
            if n == 0 {
                return Err(Error::InvalidArgument("no chunking fits this clip"));
            }
        }
    }

    /// The plan with `n` chunks, or `None` if a chunk's stretch does not suit a network.
    #[allow(clippy::too_many_arguments)]
    fn chunked(
        &self,
        fs: usize,
        ft: usize,
        parts: usize,
        n: usize,
        lm: usize,
        lb: usize,
        lv: usize,
    ) -> Option<TaskPlan> {
        let a = &self.model.arch;
        let (cm, cb, cv) = self.model.arch().code_channels_all();
        let period = fs / lm;
        // Chunk boundaries: source frames on the motion period, target frames on the body
        // encoder's scale.
        let cut = |k: usize, total: usize, unit: usize| {
            if k == n {
                total
            } else {
                k * total / n / unit * unit
            }
        };
        let encoder = |net: &Net, total: usize, keep: (usize, usize)| -> Option<Span> {
            if keep.0 >= keep.1 {
                return Some(Span { sub: (0, 0), keep });
            }
            if n == 1 {
                return Some(Span {
                    sub: (0, total),
                    keep,
                });
            }
            let scale = encoder_scale(net);
            // The front's spoiled count does not depend on the length.
            let (front, _) = spoiled(net, total)?;
            let s = keep.0.saturating_sub(front) * scale;
            // The stretch ends where its output covers the kept positions and what its back
            // cut spoils past them, or at the clip's end.
            let mut e = (keep.1 * scale).max(s + scale);
            loop {
                if e >= total {
                    let out = net.out_len(total - s)?;
                    return (keep.1 - s / scale <= out).then_some(Span {
                        sub: (s, total),
                        keep,
                    });
                }
                if let (Some(out), Some((_, back))) = (net.out_len(e - s), spoiled(net, e - s)) {
                    if keep.1 - s / scale + back <= out {
                        return Some(Span { sub: (s, e), keep });
                    }
                }
                e += scale;
            }
        };
        // The decoder's stretches in code columns: its front cut spoils `dfront` frames
        // whatever the length.
        let (dfront, _) = spoiled(&a.decoder, lm)?;
        let decoder_span = |f0: usize, f1: usize| -> Option<Span> {
            let keep = (f0, f1);
            if n == 1 {
                return Some(Span { sub: (0, lm), keep });
            }
            let c0 = f0.saturating_sub(dfront) / period;
            let mut c1 = f1.div_ceil(period).max(c0 + 1);
            loop {
                if c1 >= lm {
                    return Some(Span {
                        sub: (c0, lm),
                        keep,
                    });
                }
                // (A stretch too short for the decoder grows.)
                if let Some((_, back)) = spoiled(&a.decoder, c1 - c0) {
                    if f1 + back <= c1 * period {
                        return Some(Span {
                            sub: (c0, c1),
                            keep,
                        });
                    }
                }
                c1 += 1;
            }
        };
        let mut plan = TaskPlan {
            frames_src: fs,
            frames_tgt: ft,
            parts,
            chunks: n,
            stages: MAX_STAGES,
            tasks: [n, 1, n, 1],
            workspace_len: 0,
            lm,
            lb,
            lv,
            chunk: [Chunk::default(); MAX_CHUNKS],
        };
        // The whole code sequences and pooled codes come first: motion, body, view, the
        // body and view sequences.
        let mut off = cm * lm + cb + cv + cb * lb + cv * lv;
        let sv = encoder_scale(&a.view);
        let sb = encoder_scale(&a.body);
        for k in 0..n {
            let (f0, f1) = (cut(k, fs, period), cut(k + 1, fs, period));
            let (t0, t1) = (cut(k, ft, sb), cut(k + 1, ft, sb));
            let last = k + 1 == n;
            let clip = |v: usize, len: usize| v.min(len);
            let motion = encoder(&a.motion, fs, (f0 / period, f1 / period))?;
            let vk = (clip(f0 / sv, lv), if last { lv } else { clip(f1 / sv, lv) });
            let view = encoder(&a.view, fs, vk)?;
            let bk = (clip(t0 / sb, lb), if last { lb } else { clip(t1 / sb, lb) });
            let body = encoder(&a.body, ft, bk)?;
            let decoder = decoder_span(f0, f1)?;
            // Stage 0: the pieces, then the largest encoder run; stage 2: the frames, then
            // the decoder run.
            let pieces = cm * motion.keep_len() + cv * view.keep_len() + cb * body.keep_len();
            let enc = [
                (&a.motion, motion, cm),
                (&a.view, view, cv),
                (&a.body, body, cb),
            ]
            .iter()
            .filter(|(_, s, _)| s.sub_len() > 0)
            .map(|&(net, s, c)| {
                let out = net.out_len(s.sub_len()).unwrap_or(0);
                run_len(net, LEARN_2D, s.sub_len(), c, out)
            })
            .max()
            .unwrap_or(0);
            let lc = decoder.sub_len();
            let frames = self
                .model
                .arch()
                .decoded_len(lc)
                .ok()
                .filter(|&f| f == lc * period)?;
            let dec = LEARN_3D * (f1 - f0)
                + a.decoder.input_len(lc)
                + LEARN_3D * frames
                + a.decoder.act_len(lc);
            let area_len = (pieces + enc).max(dec);
            plan.chunk[k] = Chunk {
                motion,
                view,
                body,
                decoder,
                area: off,
                area_len,
            };
            off = off.checked_add(area_len)?;
        }
        plan.workspace_len = off;
        Some(plan)
    }

    /// Task `task` of stage `stage`, with the workspace ranges it touches.
    pub fn task(&self, plan: &TaskPlan, stage: usize, task: usize) -> Result<Task> {
        if stage >= plan.stages || task >= plan.tasks[stage] {
            return Err(Error::InvalidArgument("no such stage or task in the plan"));
        }
        let codes = 0..plan.chunk[0].area;
        let areas = plan.chunk[0].area..plan.workspace_len;
        let area = |k: usize| {
            let c = &plan.chunk[k];
            c.area..c.area + c.area_len
        };
        Ok(match stage {
            0 => Task::Encode {
                chunk: task,
                area: area(task),
            },
            1 => Task::Gather { codes, areas },
            2 => Task::Decode {
                chunk: task,
                codes,
                area: area(task),
            },
            _ => Task::Output { areas },
        })
    }

    /// Checks `plan` against this model (a plan is plain data: it may come from another
    /// model or be built by hand) by making it again.
    fn check_plan(&self, plan: &TaskPlan) -> Result<()> {
        if self.task_plan(plan.frames_src, plan.frames_tgt, plan.parts)? != *plan {
            return Err(Error::InvalidArgument("the plan does not match this model"));
        }
        Ok(())
    }

    /// Runs a [`Task::Encode`]: `src` `(30, frames_src)` and `tgt` `(30, frames_tgt)` in the
    /// learning space, `area` its range of the workspace.
    pub fn run_encode_task(
        &self,
        plan: &TaskPlan,
        chunk: usize,
        src: &[f32],
        tgt: &[f32],
        area: &mut [f32],
    ) -> Result<()> {
        self.check_plan(plan)?;
        let c = plan.chunk_at(chunk)?;
        check_len(
            src.len(),
            LEARN_2D * plan.frames_src,
            "source must be (30, frames)",
        )?;
        check_len(
            tgt.len(),
            LEARN_2D * plan.frames_tgt,
            "target must be (30, frames)",
        )?;
        check_len(area.len(), c.area_len, "chunk area")?;
        check_finite(src, "source")?;
        check_finite(tgt, "target")?;
        self.encode_chunk(plan, c, src, tgt, area);
        Ok(())
    }

    /// Chunk `c`'s encoders into its area: the motion, view and body pieces, then scratch.
    fn encode_chunk(&self, plan: &TaskPlan, c: &Chunk, src: &[f32], tgt: &[f32], area: &mut [f32]) {
        let a = &self.model.arch;
        let (cm, cb, cv) = self.model.arch().code_channels_all();
        let (fs, ft) = (plan.frames_src, plan.frames_tgt);
        let (pm, rest) = area.split_at_mut(cm * c.motion.keep_len());
        let (pv, rest) = rest.split_at_mut(cv * c.view.keep_len());
        let (pb, work) = rest.split_at_mut(cb * c.body.keep_len());
        // In a retarget's order (body, motion, view).
        for (net, span, x, total, ch, piece) in [
            (&a.body, c.body, tgt, ft, cb, pb),
            (&a.motion, c.motion, src, fs, cm, pm),
            (&a.view, c.view, src, fs, cv, pv),
        ] {
            if span.keep_len() == 0 {
                continue;
            }
            let len = span.sub_len();
            let lo = net.out_len(len).unwrap_or(0);
            let (input, rest) = work.split_at_mut(LEARN_2D * len);
            let (out, scratch) = rest.split_at_mut(ch * lo);
            for (r, row) in input.chunks_exact_mut(len).enumerate() {
                row.copy_from_slice(&x[r * total + span.sub.0..][..len]);
            }
            self.model.run_net(net, input, len, out, scratch);
            let (w, shift) = (span.keep_len(), span.sub.0 / encoder_scale(net));
            for (p, o) in piece.chunks_exact_mut(w).zip(out.chunks_exact(lo)) {
                p.copy_from_slice(&o[span.keep.0 - shift..][..w]);
            }
        }
    }

    /// Runs a [`Task::Gather`]: `areas` and `codes` its two ranges of the workspace.
    pub fn run_gather_task(&self, plan: &TaskPlan, areas: &[f32], codes: &mut [f32]) -> Result<()> {
        self.check_plan(plan)?;
        check_len(codes.len(), plan.chunk[0].area, "codes region")?;
        check_len(
            areas.len(),
            plan.workspace_len - plan.chunk[0].area,
            "chunk areas",
        )?;
        self.gather_chunks(plan, areas, codes);
        Ok(())
    }

    /// The chunks' code pieces into the whole sequences, then the pooled codes.
    fn gather_chunks(&self, plan: &TaskPlan, areas: &[f32], codes: &mut [f32]) {
        let a = &self.model.arch;
        let (cm, cb, cv) = self.model.arch().code_channels_all();
        let (lm, lb, lv) = (plan.lm, plan.lb, plan.lv);
        let (motion, rest) = codes.split_at_mut(cm * lm);
        let (body, rest) = rest.split_at_mut(cb);
        let (view, rest) = rest.split_at_mut(cv);
        let (body_seq, view_seq) = rest.split_at_mut(cb * lb);
        let base = plan.chunk[0].area;
        for c in &plan.chunk[..plan.chunks] {
            let area = &areas[c.area - base..][..c.area_len];
            let (pm, rest) = area.split_at(cm * c.motion.keep_len());
            let (pv, rest) = rest.split_at(cv * c.view.keep_len());
            let pb = &rest[..cb * c.body.keep_len()];
            for (seq, len, span, piece) in [
                (&mut *motion, lm, c.motion, pm),
                (&mut *view_seq, lv, c.view, pv),
                (&mut *body_seq, lb, c.body, pb),
            ] {
                let w = span.keep_len();
                if w == 0 {
                    continue;
                }
                for (row, p) in seq.chunks_exact_mut(len).zip(piece.chunks_exact(w)) {
                    row[span.keep.0..][..w].copy_from_slice(p);
                }
            }
        }
        global_pool(body_seq, cb, lb, a.body.global.unwrap_or(Pool::Avg), body);
        global_pool(view_seq, cv, lv, a.view.global.unwrap_or(Pool::Max), view);
    }

    /// Runs a [`Task::Decode`]: `codes` and `area` its two ranges of the workspace.
    pub fn run_decode_task(
        &self,
        plan: &TaskPlan,
        chunk: usize,
        codes: &[f32],
        area: &mut [f32],
    ) -> Result<()> {
        self.check_plan(plan)?;
        let c = plan.chunk_at(chunk)?;
        check_len(codes.len(), plan.chunk[0].area, "codes region")?;
        check_len(area.len(), c.area_len, "chunk area")?;
        self.decode_chunk(plan, c, codes, area);
        Ok(())
    }

    /// Chunk `c`'s decoder into its area: its frames `(45, f1 − f0)`, then scratch.
    fn decode_chunk(&self, plan: &TaskPlan, c: &Chunk, codes: &[f32], area: &mut [f32]) {
        let net = &self.model.arch.decoder;
        let (cm, cb, cv) = self.model.arch().code_channels_all();
        let lm = plan.lm;
        let (motion, rest) = codes.split_at(cm * lm);
        let (body, rest) = rest.split_at(cb);
        let view = &rest[..cv];
        let span = c.decoder;
        let (lc, w) = (span.sub_len(), span.keep_len());
        let period = plan.frames_src / lm;
        let frames = lc * period;
        let (piece, rest) = area.split_at_mut(LEARN_3D * w);
        let (input, rest) = rest.split_at_mut(net.input_len(lc));
        let (out, scratch) = rest.split_at_mut(LEARN_3D * frames);
        // The compact input: the motion codes of the stretch, then the pooled codes once.
        let (m, consts) = input.split_at_mut(cm * lc);
        for (row, src) in m.chunks_exact_mut(lc).zip(motion.chunks_exact(lm)) {
            row.copy_from_slice(&src[span.sub.0..][..lc]);
        }
        consts[..cb].copy_from_slice(body);
        consts[cb..].copy_from_slice(view);
        self.model.run_net(net, input, lc, out, scratch);
        let shift = span.sub.0 * period;
        for (p, o) in piece.chunks_exact_mut(w).zip(out.chunks_exact(frames)) {
            p.copy_from_slice(&o[span.keep.0 - shift..][..w]);
        }
    }

    /// Runs a [`Task::Output`]: writes `(30, frames_src)` into `out`.
    pub fn run_output_task(&self, plan: &TaskPlan, areas: &[f32], out: &mut [f32]) -> Result<()> {
        self.check_plan(plan)?;
        check_len(
            areas.len(),
            plan.workspace_len - plan.chunk[0].area,
            "chunk areas",
        )?;
        check_len(
            out.len(),
            LEARN_2D * plan.frames_src,
            "output must be (30, frames)",
        )?;
        self.output_chunks(plan, areas, out);
        Ok(())
    }

    /// The chunks' frames, depth dropped, into `out` `(30, frames_src)`.
    fn output_chunks(&self, plan: &TaskPlan, areas: &[f32], out: &mut [f32]) {
        let (fs, base) = (plan.frames_src, plan.chunk[0].area);
        for c in &plan.chunk[..plan.chunks] {
            let (f0, w) = (c.decoder.keep.0, c.decoder.keep_len());
            let piece = &areas[c.area - base..][..LEARN_3D * w];
            for r in 0..JOINTS {
                for (col, src) in [(0, 0), (1, 2)] {
                    out[(2 * r + col) * fs + f0..][..w]
                        .copy_from_slice(&piece[(3 * r + src) * w..][..w]);
                }
            }
        }
    }

    /// A checked one-item retarget on `plan`, each stage's chunks shared among `threads`
    /// threads (std).
    #[cfg(feature = "std")]
    pub(super) fn run_chunks(
        &self,
        plan: &TaskPlan,
        src: &[f32],
        tgt: &[f32],
        out: &mut [f32],
        ws: &mut [f32],
        threads: usize,
    ) where
        S: Sync,
    {
        let (codes, areas) = ws[..plan.workspace_len].split_at_mut(plan.chunk[0].area);
        let chunks = &plan.chunk[..plan.chunks];
        on_threads(chunks, areas, threads, |c, a| {
            self.encode_chunk(plan, c, src, tgt, a)
        });
        self.gather_chunks(plan, areas, codes);
        let codes = &*codes;
        on_threads(chunks, areas, threads, |c, a| {
            self.decode_chunk(plan, c, codes, a)
        });
        self.output_chunks(plan, areas, out);
    }
}

/// Runs `f` on each chunk and its area of `areas` (they follow one another) on `threads`
/// threads, this one and scoped ones, each taking the next chunk when it is free.
#[cfg(feature = "std")]
fn on_threads(
    chunks: &[Chunk],
    areas: &mut [f32],
    threads: usize,
    f: impl Fn(&Chunk, &mut [f32]) + Sync,
) {
    let mut rest = areas;
    let items = chunks.iter().map(move |c| {
        let (mine, tail) = core::mem::take(&mut rest).split_at_mut(c.area_len);
        rest = tail;
        (c, mine)
    });
    let workers = core::iter::repeat_n((), threads.clamp(1, chunks.len().max(1)));
    super::workers::share(items, workers, |_, (c, a)| f(c, a));
}

#[cfg(all(test, feature = "std"))]
mod tests {
    extern crate std;
    use super::*;
    use std::vec;
    use std::vec::Vec;

    /// `spoiled` is exact, for every network of the official widths: cutting a network's
    /// input at a stretch's start (end) changes exactly the first (last) outputs it counts,
    /// and no more (random inputs: a spoiled output differs).
    #[test]
    fn spoiled_counts_exactly_the_outputs_a_cut_changes() {
        let path = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/fixtures/official_f16.safetensors"
        );
        let m = Model::from_safetensors(&std::fs::read(path).unwrap()).unwrap();
        let a = &m.arch;
        let mut seed = 12345u32;
        let mut value = move || {
            seed ^= seed << 13;
            seed ^= seed >> 17;
            seed ^= seed << 5;
            (seed % 2001) as f32 / 1000.0 - 1.0
        };
        // (network, input length, input positions per output position, outputs per input)
        let ups = a.decoder.layers().len();
        for (net, len, scale, up) in [
            (&a.motion, 200, encoder_scale(&a.motion), 1),
            (&a.body, 200, encoder_scale(&a.body), 1),
            (&a.view, 200, encoder_scale(&a.view), 1),
            (&a.decoder, 30, 1, 1 << ups),
        ] {
            let l0 = &net.layers()[0];
            // Time-varying channels, then (decoder) the constant ones once.
            let (rows, consts) = match l0.wsum {
                Some(_) => (l0.const_from, l0.cin - l0.const_from),
                None => (l0.cin, 0),
            };
            let x: Vec<f32> = (0..rows * len + consts).map(|_| value()).collect();
            let stretch = |s: usize, e: usize| -> Vec<f32> {
                let mut v: Vec<f32> = (0..rows)
                    .flat_map(|r| x[r * len + s..r * len + e].iter().copied())
                    .collect();
                v.extend_from_slice(&x[rows * len..]);
                v
            };
            let run = |x: &[f32], frames: usize| -> (Vec<f32>, usize) {
                let lo = net.out_len(frames).unwrap();
                let mut out = vec![0f32; net.out_channels() * lo];
                let mut ws = vec![0f32; net.act_len(frames)];
                m.run_net(net, x, frames, &mut out, &mut ws);
                (out, lo)
            };
            let (whole, lw) = run(&x, len);
            let column_equal = |sub: &[f32], ls: usize, o: usize, shift: usize| {
                (0..net.out_channels()).all(|c| sub[c * ls + o] == whole[c * lw + shift + o])
            };
            let cut = 4 * scale;
            let (front, _) = spoiled(net, len - cut).unwrap();
            let (sub, ls) = run(&stretch(cut, len), len - cut);
            let shift = cut / scale * up;
            assert!((front..ls).all(|o| column_equal(&sub, ls, o, shift)));
            assert!(front == 0 || !column_equal(&sub, ls, front - 1, shift));
            let end = len - cut;
            let (_, back) = spoiled(net, end).unwrap();
            let (sub, ls) = run(&stretch(0, end), end);
            assert!((0..ls - back).all(|o| column_equal(&sub, ls, o, 0)));
            assert!(back == 0 || !column_equal(&sub, ls, ls - back, 0));
            assert!(front > 0 && back > 0, "a cut spoils something");
        }
    }
}
