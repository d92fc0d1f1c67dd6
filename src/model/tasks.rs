//! A retarget cut into tasks for an engine's job system: the three encoders are independent,
//! and each decoder layer splits by output-channel blocks. A [`TaskPlan`] lays the caller's
//! workspace out so that the tasks of one stage touch disjoint ranges; stage `s` may start
//! once every task of stage `s - 1` has finished. Every channel is computed by the same code
//! as [`Model::retarget`], so the result is bit-identical whatever the split or the order of
//! tasks within a stage. Batch 1; nothing allocates.

#![forbid(unsafe_code)]

use core::ops::Range;

use super::plan::{Code, Input, Region, RetargetPlan};
use super::{arch::MAX_LAYERS, decoder_input, drop_depth, Model};
use crate::error::{check_finite, check_len, Error, Result};
use crate::kernels::packed::NB;
use crate::skeleton::{LEARN_2D, LEARN_3D};

/// Most stages a plan has (encoders, decoder input, one per decoder layer, output).
pub const MAX_STAGES: usize = MAX_LAYERS + 3;

/// What one task does and which workspace ranges (in `f32`s) it reads and writes.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Task {
    /// Body code of the target: writes `code`, uses `scratch`.
    Body {
        code: Range<usize>,
        scratch: Range<usize>,
    },
    /// Motion and view codes of the source: writes `motion`, `view`, `view_seq`, uses `scratch`.
    Source {
        motion: Range<usize>,
        view: Range<usize>,
        view_seq: Range<usize>,
        scratch: Range<usize>,
    },
    /// The decoder input: reads the three codes, writes `input`.
    Concat {
        motion: Range<usize>,
        body: Range<usize>,
        view: Range<usize>,
        input: Range<usize>,
    },
    /// Output blocks `blocks` of decoder layer `layer`: reads `input` (`len` frames before
    /// upsampling), writes `output` (those blocks' rows only).
    Layer {
        layer: usize,
        len: usize,
        blocks: Range<usize>,
        input: Range<usize>,
        output: Range<usize>,
    },
    /// Drops depth from the decoded `(45, T)` in `input` into the caller's output.
    Output { input: Range<usize> },
}

/// The stages and workspace layout of a task-split retarget (see the module docs).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TaskPlan {
    /// Source and target frames (the source a motion length, as for [`Model::retarget`]).
    pub frames_src: usize,
    pub frames_tgt: usize,
    /// Most tasks a decoder layer is split into.
    pub parts: usize,
    /// Number of stages, and the tasks of each.
    pub stages: usize,
    pub tasks: [usize; MAX_STAGES],
    /// `f32`s of workspace the tasks share.
    pub workspace_len: usize,
    /// The retarget's plan (the body encoder with scratch of its own), whose regions the
    /// tasks use; the decoder's two activations share its scratch.
    net: RetargetPlan,
}

impl TaskPlan {
    /// The blocks of decoder layer `cout` channels handled by task `t` of `n`.
    fn blocks(cout: usize, n: usize, t: usize) -> Range<usize> {
        let nb = cout.div_ceil(NB);
        let per = nb.div_ceil(n);
        (t * per).min(nb)..((t + 1) * per).min(nb)
    }

    /// Decoder activation `i` (0 or 1) within the scratch region.
    fn act(&self, dec: &crate::model::Net, i: usize) -> usize {
        let (even, _) = dec.ping_pong(self.net.lm);
        self.net.range(Region::Scratch).start + if i == 0 { 0 } else { even }
    }
}

impl<S: AsRef<[f32]>> Model<S> {
    /// Plans a retarget of one source of `frames_src` onto one target of `frames_tgt` with
    /// each decoder layer split into at most `parts` tasks.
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
        let net = self.retarget_plan(fs, Code::Encode(fs), Code::Encode(ft), 1, true)?;
        let dec = &self.arch().decoder;
        let mut tasks = [0; MAX_STAGES];
        tasks[0] = 2;
        tasks[1] = 1;
        let n = dec.layers().len();
        for (i, l) in dec.layers().iter().enumerate() {
            tasks[2 + i] = parts.min(l.cout.div_ceil(NB));
        }
        tasks[2 + n] = 1;
        Ok(TaskPlan {
            frames_src: fs,
            frames_tgt: ft,
            parts,
            stages: n + 3,
            tasks,
            workspace_len: net.workspace_len(),
            net,
        })
    }

    /// Task `task` of stage `stage`, with the workspace ranges it touches.
    pub fn task(&self, plan: &TaskPlan, stage: usize, task: usize) -> Result<Task> {
        if stage >= plan.stages || task >= plan.tasks[stage] {
            return Err(Error::InvalidArgument("no such stage or task in the plan"));
        }
        let dec = &self.arch().decoder;
        let n = dec.layers().len();
        let (net, lm) = (&plan.net, plan.net.lm);
        Ok(match stage {
            0 if task == 0 => Task::Body {
                code: net.range(Region::Body),
                scratch: net.range(Region::BodySeq).start..net.range(Region::BodyScratch).end,
            },
            0 => Task::Source {
                motion: net.range(Region::Motion),
                view: net.range(Region::View),
                view_seq: net.range(Region::ViewSeq),
                scratch: net.range(Region::Scratch),
            },
            1 => Task::Concat {
                motion: net.range(Region::Motion),
                body: net.range(Region::Body),
                view: net.range(Region::View),
                input: net.range(Region::DecIn),
            },
            s if s < 2 + n => {
                let layer = s - 2;
                let mut len = lm;
                for _ in 0..layer {
                    len *= 2;
                }
                let l = &dec.layers()[layer];
                let blocks = TaskPlan::blocks(l.cout, plan.tasks[s], task);
                let rows = (blocks.start * NB).min(l.cout)..(blocks.end * NB).min(l.cout);
                let out_len = 2 * len;
                let input = if layer == 0 {
                    net.range(Region::DecIn)
                } else {
                    let a = plan.act(dec, (layer - 1) % 2);
                    a..a + l.cin * len
                };
                // The last layer writes the decoded sequence's region.
                let act = if layer + 1 == n {
                    net.range(Region::Dec).start
                } else {
                    plan.act(dec, layer % 2)
                };
                Task::Layer {
                    layer,
                    len,
                    blocks,
                    input,
                    output: act + rows.start * out_len..act + rows.end * out_len,
                }
            }
            _ => Task::Output {
                input: net.range(Region::Dec),
            },
        })
    }

    /// Runs a [`Task::Body`]: `tgt` `(30, frames_tgt)` learning space.
    pub fn run_body_task(
        &self,
        plan: &TaskPlan,
        tgt: &[f32],
        code: &mut [f32],
        scratch: &mut [f32],
    ) -> Result<()> {
        check_len(
            tgt.len(),
            LEARN_2D * plan.frames_tgt,
            "target must be (30, frames)",
        )?;
        check_finite(tgt, "target")?;
        let net = &plan.net;
        check_len(
            code.len(),
            net.range(Region::Body).len(),
            "body code region",
        )?;
        let seq = net.range(Region::BodySeq).len();
        check_len(
            scratch.len(),
            seq + net.range(Region::BodyScratch).len(),
            "body scratch region",
        )?;
        let (seq, scratch) = scratch.split_at_mut(seq);
        let x = Input::items(tgt, tgt.len());
        self.body_stage(net, x, 1, code, seq, scratch);
        Ok(())
    }

    /// Runs a [`Task::Source`]: `src` `(30, frames_src)` learning space.
    pub fn run_source_task(
        &self,
        plan: &TaskPlan,
        src: &[f32],
        motion: &mut [f32],
        view: &mut [f32],
        view_seq: &mut [f32],
        scratch: &mut [f32],
    ) -> Result<()> {
        check_len(
            src.len(),
            LEARN_2D * plan.frames_src,
            "source must be (30, frames)",
        )?;
        check_finite(src, "source")?;
        let net = &plan.net;
        for (got, r, what) in [
            (motion.len(), Region::Motion, "motion region"),
            (view.len(), Region::View, "view region"),
            (view_seq.len(), Region::ViewSeq, "view sequence region"),
            (scratch.len(), Region::Scratch, "source scratch region"),
        ] {
            check_len(got, net.range(r).len(), what)?;
        }
        let x = Input::items(src, src.len());
        self.source_stage(net, x, x, 1, motion, view, view_seq, scratch);
        Ok(())
    }

    /// Runs a [`Task::Concat`].
    pub fn run_concat_task(
        &self,
        plan: &TaskPlan,
        motion: &[f32],
        body: &[f32],
        view: &[f32],
        input: &mut [f32],
    ) -> Result<()> {
        let net = &plan.net;
        for (got, r, what) in [
            (input.len(), Region::DecIn, "decoder input region"),
            (motion.len(), Region::Motion, "motion region"),
            (body.len(), Region::Body, "body region"),
            (view.len(), Region::View, "view region"),
        ] {
            check_len(got, net.range(r).len(), what)?;
        }
        decoder_input(motion, body, view, input);
        Ok(())
    }

    /// Runs a [`Task::Layer`]: `input` and `output` are its two ranges of the workspace.
    pub fn run_layer_task(&self, task: &Task, input: &[f32], output: &mut [f32]) -> Result<()> {
        let Task::Layer {
            layer,
            len,
            blocks,
            input: ri,
            output: ro,
        } = task
        else {
            return Err(Error::InvalidArgument("not a decoder layer task"));
        };
        check_len(input.len(), ri.len(), "layer input region")?;
        check_len(output.len(), ro.len(), "layer output region")?;
        // A task is plain data (it may come from another plan or be built by hand): check it
        // against this model's layer before any kernel indexes with it.
        let Some(l) = self.arch.decoder.layers().get(*layer) else {
            return Err(Error::InvalidArgument("no such decoder layer"));
        };
        if blocks.start > blocks.end || blocks.end > l.cout.div_ceil(NB) {
            return Err(Error::InvalidArgument(
                "no such output blocks in this layer",
            ));
        }
        let lin = if self.arch.decoder.upsample {
            len.checked_mul(2)
        } else {
            Some(*len)
        };
        let len_out = lin.and_then(|n| crate::kernels::conv_out_len(n, l.k, l.stride, l.pad));
        let rows = (blocks.start * NB).min(l.cout)..(blocks.end * NB).min(l.cout);
        let want_in = if *layer == 0 {
            len.checked_mul(l.cin)
                .map(|_| self.arch.decoder.input_len(*len))
        } else {
            l.cin.checked_mul(*len)
        };
        let (Some(len_out), Some(want_in)) = (len_out, want_in) else {
            return Err(Error::InvalidArgument(
                "layer task length is not valid for this layer",
            ));
        };
        if *len == 0
            || input.len() != want_in
            || Some(output.len()) != rows.len().checked_mul(len_out)
        {
            return Err(Error::InvalidArgument(
                "layer task does not match this model's layer",
            ));
        }
        if !blocks.is_empty() {
            self.exec().run_layer(
                &self.arch.decoder,
                *layer,
                input,
                *len,
                blocks.clone(),
                output,
            );
        }
        Ok(())
    }

    /// Runs a [`Task::Output`]: writes `(30, frames_src)` into `out`.
    pub fn run_output_task(&self, plan: &TaskPlan, decoded: &[f32], out: &mut [f32]) -> Result<()> {
        check_len(decoded.len(), LEARN_3D * plan.frames_src, "decoded region")?;
        check_len(
            out.len(),
            LEARN_2D * plan.frames_src,
            "output must be (30, frames)",
        )?;
        drop_depth(decoded, plan.frames_src, out);
        Ok(())
    }
}
