//! Schedules of a retarget over many items or cores: groups of items through each layer
//! (`retarget_grouped`), one clip's layers split among threads (`retarget_threads`), and a
//! batch cut into per-thread chunks (`retarget_batch_threads`). Each is bit-identical to
//! [`Model::retarget`].

#![forbid(unsafe_code)]

use super::*;

impl<S: AsRef<[f32]>> Model<S> {
    /// Workspace of [`Model::retarget_grouped`] with groups of `group` items.
    pub fn retarget_grouped_workspace_len(
        &self,
        frames_src: usize,
        frames_tgt: usize,
        group: usize,
    ) -> Result<usize> {
        if group == 0 {
            return Err(Error::InvalidArgument("group must be at least 1"));
        }
        let (fs, ft) = (frames_src, frames_tgt);
        let lm = self.check_motion_frames(fs)?;
        let (lb, lv) = (
            self.code_len(Part::Body, ft)?,
            self.code_len(Part::View, fs)?,
        );
        let (cm, cb, cv) = self.code_channels_all();
        let a = &self.arch;
        let per_item =
            cb * (lb + 1) + cm * lm + cv * (lv + 1) + a.decoder.in_channels() * lm + LEARN_3D * fs;
        let act = a
            .body
            .act_len(ft)
            .max(a.motion.act_len(fs))
            .max(a.view.act_len(fs))
            .max(a.decoder.act_len(lm));
        group
            .checked_mul(per_item + act)
            .filter(|&n| n <= isize::MAX as usize / 4)
            .ok_or(Error::InvalidLength {
                frames: frames_src,
                reason: "the workspace of so large a group overflows",
            })
    }

    /// [`Model::retarget`] running `group` items through each layer together, so a batch
    /// streams each weight once per group rather than once per item (the workspace grows
    /// with `group`). Bit-identical to [`Model::retarget`].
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
        check_ws(
            ws,
            self.retarget_grouped_workspace_len(frames_src, frames_tgt, group)?,
        )?;
        self.check_retarget_io(src, tgt, batch, frames_src, frames_tgt, out)?;
        let (fs, ft) = (frames_src, frames_tgt);
        let lm = self.check_motion_frames(fs)?;
        let (lb, lv) = (
            self.code_len(Part::Body, ft)?,
            self.code_len(Part::View, fs)?,
        );
        let (cm, cb, cv) = self.code_channels_all();
        let cin = self.arch.decoder.in_channels();
        let mut ws: &mut [f32] = ws;
        let body = take(&mut ws, group * cb);
        let body_seq = take(&mut ws, group * cb * lb);
        let motion = take(&mut ws, group * cm * lm);
        let view = take(&mut ws, group * cv);
        let view_seq = take(&mut ws, group * cv * lv);
        let input = take(&mut ws, group * cin * lm);
        let dec = take(&mut ws, group * LEARN_3D * fs);
        let (ns, nt) = (LEARN_2D * fs, LEARN_2D * ft);
        let mut start = 0;
        while start < batch {
            let n = group.min(batch - start);
            let (s, t) = (
                &src[start * ns..(start + n) * ns],
                &tgt[start * nt..(start + n) * nt],
            );
            self.run_net_items(
                &self.arch.body,
                t,
                nt,
                n,
                ft,
                &mut body_seq[..n * cb * lb],
                ws,
            );
            self.run_net_items(
                &self.arch.motion,
                s,
                ns,
                n,
                fs,
                &mut motion[..n * cm * lm],
                ws,
            );
            self.run_net_items(
                &self.arch.view,
                s,
                ns,
                n,
                fs,
                &mut view_seq[..n * cv * lv],
                ws,
            );
            for g in 0..n {
                let (bg, vg) = (&mut body[g * cb..][..cb], &mut view[g * cv..][..cv]);
                global_pool(
                    &body_seq[g * cb * lb..][..cb * lb],
                    cb,
                    lb,
                    self.arch.body.global.unwrap_or(Pool::Avg),
                    bg,
                );
                global_pool(
                    &view_seq[g * cv * lv..][..cv * lv],
                    cv,
                    lv,
                    self.arch.view.global.unwrap_or(Pool::Max),
                    vg,
                );
                let inp = &mut input[g * cin * lm..][..cin * lm];
                decoder_input(&motion[g * cm * lm..][..cm * lm], bg, vg, lm, inp);
            }
            self.run_net_items(
                &self.arch.decoder,
                input,
                cin * lm,
                n,
                lm,
                &mut dec[..n * LEARN_3D * fs],
                ws,
            );
            for g in 0..n {
                drop_depth(
                    &dec[g * LEARN_3D * fs..][..LEARN_3D * fs],
                    fs,
                    &mut out[(start + g) * ns..][..ns],
                );
            }
            start += n;
        }
        Ok(())
    }

    /// Workspace of [`Model::retarget_threads`]: the body encoder's scratch and the source
    /// encoders' scratch are separate (they run at the same time), then reused by the decoder.
    pub fn retarget_threads_workspace_len(
        &self,
        frames_src: usize,
        frames_tgt: usize,
    ) -> Result<usize> {
        let lm = self.check_motion_frames(frames_src)?;
        let lv = self.code_len(Part::View, frames_src)?;
        let (cm, cb, cv) = self.code_channels_all();
        let src_scratch = self
            .encode_workspace_len(Part::Motion, frames_src)?
            .max(self.encode_workspace_len(Part::View, frames_src)?);
        let stage1 = self.body_workspace_len(frames_tgt)? + src_scratch;
        let fixed = LEARN_3D * frames_src + cb + cm * lm + cv * (lv + 1);
        Ok(fixed + stage1.max(self.decode_workspace_len(lm)?))
    }

    /// [`Model::retarget`] on up to `threads` threads (scoped, std): the body encoder runs
    /// beside the motion and view encoders, then each decoder layer's output channels are
    /// split among the threads. Bit-identical to [`Model::retarget`] for any `threads`
    /// (every channel is computed by the same code); allocates nothing.
    #[cfg(feature = "std")]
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
        check_ws(
            ws,
            self.retarget_threads_workspace_len(frames_src, frames_tgt)?,
        )?;
        self.check_retarget_io(src, tgt, batch, frames_src, frames_tgt, out)?;
        let (fs, ft) = (frames_src, frames_tgt);
        let lm = self.check_motion_frames(fs)?;
        let lv = self.code_len(Part::View, fs)?;
        let (cm, cb, cv) = self.code_channels_all();
        let body_ws_len = self.body_workspace_len(ft)?;
        let mut ws: &mut [f32] = ws;
        let dec = take(&mut ws, LEARN_3D * fs);
        let body = take(&mut ws, cb);
        let motion = take(&mut ws, cm * lm);
        let view = take(&mut ws, cv);
        let view_seq = take(&mut ws, cv * lv);
        let (ns, nt) = (LEARN_2D * fs, LEARN_2D * ft);
        for i in 0..batch {
            let (s, t) = (&src[i * ns..][..ns], &tgt[i * nt..][..nt]);
            {
                let (body_ws, src_ws) = ws.split_at_mut(body_ws_len);
                let (body, motion, view, view_seq) =
                    (&mut *body, &mut *motion, &mut *view, &mut *view_seq);
                std::thread::scope(|scope| -> Result<()> {
                    let job = scope.spawn(move || self.body_code_into(t, ft, body, body_ws));
                    self.run_net(&self.arch.motion, s, fs, motion, src_ws);
                    self.run_net(&self.arch.view, s, fs, view_seq, src_ws);
                    global_pool(
                        view_seq,
                        cv,
                        lv,
                        self.arch.view.global.unwrap_or(Pool::Max),
                        view,
                    );
                    job.join()
                        .map_err(|_| Error::InvalidArgument("body encoder thread panicked"))?
                })?;
            }
            self.decode_one_on(motion, body, view, lm, dec, ws, threads.max(1));
            drop_depth(dec, fs, &mut out[i * ns..][..ns]);
        }
        Ok(())
    }
}

impl<S: AsRef<[f32]>> Model<S> {
    /// Workspace of [`Model::retarget_batch_threads`]: one grouped workspace per thread.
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

    /// A batch on up to `threads` threads (scoped, std): the items are cut into contiguous
    /// chunks, one a thread, each run by [`Model::retarget_grouped`] (`group` items a layer)
    /// in its own slice of `ws`. Bit-identical to [`Model::retarget`] for any `threads` and
    /// `group`; allocates nothing but the threads. For one long clip, see
    /// [`Model::retarget_threads`].
    #[cfg(feature = "std")]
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
        let per_ws = self.retarget_grouped_workspace_len(frames_src, frames_tgt, group)?;
        check_ws(
            ws,
            self.retarget_batch_threads_workspace_len(frames_src, frames_tgt, threads, group)?,
        )?;
        self.check_retarget_io(src, tgt, batch, frames_src, frames_tgt, out)?;
        let (ns, nt) = (LEARN_2D * frames_src, LEARN_2D * frames_tgt);
        let tasks = threads.clamp(1, batch);
        let per = batch.div_ceil(tasks);
        std::thread::scope(|scope| -> Result<()> {
            let mut jobs = Vec::with_capacity(tasks);
            let (mut out, mut ws) = (&mut out[..], &mut ws[..]);
            for t in 0..tasks {
                let items = (t * per).min(batch)..((t + 1) * per).min(batch);
                let n = items.len();
                let (o, o_rest) = core::mem::take(&mut out).split_at_mut(n * ns);
                let (w, w_rest) = core::mem::take(&mut ws).split_at_mut(per_ws);
                (out, ws) = (o_rest, w_rest);
                if n == 0 {
                    continue;
                }
                let (s, g) = (
                    &src[items.start * ns..items.end * ns],
                    &tgt[items.start * nt..items.end * nt],
                );
                let mut run =
                    move || self.retarget_grouped(s, g, n, frames_src, frames_tgt, o, w, group);
                if t + 1 == tasks {
                    run()?;
                } else {
                    jobs.push(scope.spawn(run));
                }
            }
            for j in jobs {
                j.join()
                    .map_err(|_| Error::InvalidArgument("a batch thread panicked"))??;
            }
            Ok(())
        })
    }
}
