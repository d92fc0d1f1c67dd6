//! The learning-space retarget and its schedules, all on one [`RetargetPlan`]: items one
//! after another (`retarget`, a group of 1), groups of items through each layer
//! (`retarget_grouped`), one clip cut in time among threads (`retarget_threads`, the
//! [`TaskPlan`]), and a batch in pieces that threads take as they come free
//! (`retarget_batch_threads`). Each validates its inputs once, then runs the plan's stages;
//! all are bit-identical to [`Model::retarget`].

#![forbid(unsafe_code)]

use super::*;

/// Shortest clip [`Batch::retarget_threads`] splits among threads (two chunks of
/// [`super::tasks::CHUNK_FRAMES_MIN`]): below it, the halos and starting threads cost more
/// than a second thread saves (measured on the 2-core CI machine: README, Performance), so
/// one thread runs it, with the same numbers.
pub const THREADS_PAY_FROM: usize = 2 * super::tasks::CHUNK_FRAMES_MIN;

/// A model's batched and multi-threaded learning-space retargets (groups of items through
/// each layer, one clip cut among threads, a batch shared by threads), all bit-identical to
/// [`Model::retarget`]. Borrows the model ([`Model::batch`]).
#[derive(Clone, Copy, Debug)]
pub struct Batch<'m, S> {
    model: &'m Model<S>,
}

impl<S: AsRef<[f32]>> Model<S> {
    /// The batched and threaded retargets on this model: [`Batch`].
    pub fn batch(&self) -> Batch<'_, S> {
        Batch { model: self }
    }
}

impl<'m, S: AsRef<[f32]>> Batch<'m, S> {
    /// The checks every learning-space retarget makes of its inputs and output: `(batch,
    /// 30, frames)` each, finite.
    pub(super) fn check_retarget_io(
        &self,
        src: &[f32],
        tgt: &[f32],
        batch: usize,
        frames_src: usize,
        frames_tgt: usize,
        out: &[f32],
    ) -> Result<()> {
        self.model.check_batch_input(
            src,
            batch,
            frames_src,
            "source must be (batch, 30, frames)",
        )?;
        self.model.check_batch_input(
            tgt,
            batch,
            frames_tgt,
            "target must be (batch, 30, frames)",
        )?;
        check_len(
            out.len(),
            elems(&[batch, LEARN_2D, frames_src])?,
            "output must be (batch, 30, frames)",
        )
    }

    /// The plan of a learning-space retarget: motion and view from the source, body from the
    /// target.
    fn learning_plan(
        &self,
        frames_src: usize,
        frames_tgt: usize,
        group: usize,
    ) -> Result<RetargetPlan> {
        let (view, body) = (Code::Encode(frames_src), Code::Encode(frames_tgt));
        self.model.retarget_plan(frames_src, view, body, group)
    }

    /// Workspace of [`Batch::retarget_grouped`] with groups of `group` items.
    pub fn retarget_grouped_workspace_len(
        &self,
        frames_src: usize,
        frames_tgt: usize,
        group: usize,
    ) -> Result<usize> {
        Ok(self
            .learning_plan(frames_src, frames_tgt, group)?
            .workspace_len())
    }

    /// [`Model::retarget`] running `group` items through each layer together, so a batch
    /// streams each weight once per group rather than once per item (the workspace grows
    /// with `group`). Bit-identical to [`Model::retarget`].
    #[allow(clippy::too_many_arguments)]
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
        let p = self.learning_plan(frames_src, frames_tgt, group)?;
        check_ws(ws, p.workspace_len())?;
        self.check_retarget_io(src, tgt, batch, frames_src, frames_tgt, out)?;
        self.run_learning(&p, src, tgt, frames_tgt, out, ws);
        check_finite(out, OVERFLOW)
    }

    /// Runs a checked learning-space retarget of `out.len() / (30 · frames)` items on plan
    /// `p`, `p.group` items at a time.
    fn run_learning(
        &self,
        p: &RetargetPlan,
        src: &[f32],
        tgt: &[f32],
        frames_tgt: usize,
        out: &mut [f32],
        ws: &mut [f32],
    ) {
        let (fs, g) = (p.frames, p.group);
        let (ns, nt) = (LEARN_2D * fs, LEARN_2D * frames_tgt);
        let mut r = p.split(ws);
        for ((s, t), o) in src
            .chunks(g * ns)
            .zip(tgt.chunks(g * nt))
            .zip(out.chunks_mut(g * ns))
        {
            let n = o.len() / ns;
            let (si, ti) = (Input::items(s, ns), Input::items(t, nt));
            self.model.run_plan(p, si, si, ti, n, &mut r);
            let d3 = LEARN_3D * fs;
            for (d, o) in r.dec.chunks_exact(d3).zip(o.chunks_exact_mut(ns)) {
                drop_depth(d, fs, o);
            }
        }
    }

    /// Workspace of [`Batch::retarget_threads`] on `threads` threads: the clip's
    /// [`TaskPlan`] for them, or [`Model::retarget`]'s below
    /// [`THREADS_PAY_FROM`] (one chunk).
    pub fn retarget_threads_workspace_len(
        &self,
        frames_src: usize,
        frames_tgt: usize,
        threads: usize,
    ) -> Result<usize> {
        let p = self.threads_plan(frames_src, frames_tgt, threads)?;
        if p.chunks == 1 {
            // One chunk runs as `retarget` (no copies into chunk areas).
            return self.model.retarget_workspace_len(frames_src, frames_tgt);
        }
        Ok(p.workspace_len)
    }

    /// The chunk plan of [`Batch::retarget_threads`].
    fn threads_plan(
        &self,
        frames_src: usize,
        frames_tgt: usize,
        threads: usize,
    ) -> Result<TaskPlan> {
        if threads == 0 {
            return Err(Error::InvalidArgument("threads must be at least 1"));
        }
        // A chunk a thread (two a thread measured no better on two cores: README,
        // Performance); each chunk gets at least CHUNK_FRAMES_MIN frames, so one below
        // THREADS_PAY_FROM.
        self.model
            .tasks()
            .task_plan(frames_src, frames_tgt, threads)
    }

    /// [`Model::retarget`] on up to `threads` threads (scoped, std): each item's clip is cut
    /// in time into chunks (its [`TaskPlan`]), each chunk's encoders and then its decoder run
    /// with a halo of the clip around it, each chunk taken by whichever thread is free; clips shorter than
    /// [`THREADS_PAY_FROM`] run on one. Bit-identical to [`Model::retarget`] for any
    /// `threads`; allocates nothing but the threads.
    #[cfg(feature = "std")]
    #[allow(clippy::too_many_arguments)]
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
        let p = self.threads_plan(frames_src, frames_tgt, threads)?;
        if p.chunks == 1 {
            return self
                .model
                .retarget(src, tgt, batch, frames_src, frames_tgt, out, ws);
        }
        check_ws(ws, p.workspace_len)?;
        self.check_retarget_io(src, tgt, batch, frames_src, frames_tgt, out)?;
        let (ns, nt) = (LEARN_2D * frames_src, LEARN_2D * frames_tgt);
        for ((s, t), o) in src
            .chunks_exact(ns)
            .zip(tgt.chunks_exact(nt))
            .zip(out.chunks_exact_mut(ns))
        {
            self.model.tasks().run_chunks(&p, s, t, o, ws, threads);
        }
        check_finite(out, OVERFLOW)
    }

    /// Workspace of [`Batch::retarget_batch_threads`]: one grouped workspace per thread.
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

    /// A batch on up to `threads` threads (scoped, std): the items are cut into pieces of
    /// `group` (smaller when there would be fewer pieces than threads), each taken by
    /// whichever thread is free and run a piece a layer on the grouped plan in that
    /// thread's slice of `ws`. Bit-identical to [`Model::retarget`] for any `threads` and `group`;
    /// allocates nothing but the threads. For one long clip, see [`Batch::retarget_threads`].
    #[cfg(feature = "std")]
    #[allow(clippy::too_many_arguments)]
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
        let p = self.learning_plan(frames_src, frames_tgt, group)?;
        check_ws(
            ws,
            self.retarget_batch_threads_workspace_len(frames_src, frames_tgt, threads, group)?,
        )?;
        self.check_retarget_io(src, tgt, batch, frames_src, frames_tgt, out)?;
        let (ns, nt) = (LEARN_2D * frames_src, LEARN_2D * frames_tgt);
        // Pieces of up to `group` items (enough for every thread), each taken by whichever
        // thread is free.
        let piece = group.min(batch.div_ceil(threads.max(1))).max(1);
        let items = src
            .chunks(piece * ns)
            .zip(tgt.chunks(piece * nt))
            .zip(out.chunks_mut(piece * ns));
        let workers = ws
            .chunks_mut(p.workspace_len())
            .take(threads.clamp(1, batch.div_ceil(piece).max(1)));
        let p = &p;
        super::workers::share(items, workers, |w, ((s, t), o)| {
            self.run_learning(p, s, t, frames_tgt, o, w)
        });
        check_finite(out, OVERFLOW)
    }
}
