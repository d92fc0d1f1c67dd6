//! The retarget as tasks for an engine's job system (core: `transmomo::model::tasks`).

use crate::boundary::{claim, guard, handle, put, slice};
use crate::model::tm_model;
use crate::status::tm_status;
use std::ffi::c_void;
use tm::model::{Task, TaskPlan};

/// Most stages of a plan.
pub const TM_MAX_STAGES: usize = 16;

/// A retarget cut into tasks (tm_retarget_task_plan()). Stage `s` may start once every task
/// of stage `s - 1` has returned; the tasks of one stage may run concurrently, in any order,
/// on any threads, sharing one workspace (they touch disjoint parts of it). The result is
/// bit-identical to tm_retarget() with batch 1.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct tm_task_plan {
    /// Number of stages.
    pub stages: usize,
    /// Tasks in each stage (the first `stages` entries).
    pub tasks: [usize; TM_MAX_STAGES],
    /// Bytes of the workspace all tasks share.
    pub workspace_size: usize,
    /// What the plan was made for (checked again by tm_retarget_task_run()).
    pub frames_src: usize,
    pub frames_tgt: usize,
    pub parts: usize,
}

fn to_c(p: &TaskPlan) -> tm_task_plan {
    let mut tasks = [0; TM_MAX_STAGES];
    tasks[..p.stages].copy_from_slice(&p.tasks[..p.stages]);
    tm_task_plan {
        stages: p.stages,
        tasks,
        workspace_size: p.workspace_len * 4,
        frames_src: p.frames_src,
        frames_tgt: p.frames_tgt,
        parts: p.parts,
    }
}

/// ======================================================================================
/// A retarget cut into tasks for a job system (experimental)
/// ======================================================================================
///
/// tm_retarget_task_plan() :
/// Plans a learning-space retarget (as tm_retarget(), batch 1) of a source of `frames_src`
/// onto a target of `frames_tgt`, the clip cut in time into at most `parts` chunks (e.g. the
/// job system's worker count; at least 256 source frames a chunk, so clips under 512
/// frames are one chunk). Four stages: 0, a task a chunk (its encoders, each with a halo of
/// the clip around it); 1, one task (the codes gathered and pooled); 2, a task a chunk (its
/// decoder); 3, one task (the output). `plan_out->tasks[s]` says how many each has.
/// @return TM_OK, TM_NULL_PARAMETER, TM_INVALID_ARGUMENT (parts == 0), TM_INVALID_LENGTH or
///         TM_SEQUENCE_TOO_SHORT.
///
/// Pointers: `model` live; `plan_out` writable.
#[cfg(feature = "experimental")]
#[no_mangle]
pub unsafe extern "C" fn tm_retarget_task_plan(
    model: *const tm_model,
    frames_src: usize,
    frames_tgt: usize,
    parts: usize,
    plan_out: *mut tm_task_plan,
) -> tm_status {
    guard(|| {
        // SAFETY: forwarded contracts.
        let m = &unsafe { handle(model) }?.inner;
        let p = m.tasks().task_plan(frames_src, frames_tgt, parts)?;
        unsafe { put(plan_out, to_c(&p)) }
    })
}

/// tm_retarget_task_run() :
/// Runs task `task` of stage `stage`. `src` `(30, frames_src)` and `tgt` `(30, frames_tgt)`
/// are read by stage 0, `out` `(30, frames_src)` written by the last stage; other stages
/// ignore them (they may be NULL there). Never allocates.
/// @param workspace `plan->workspace_size` bytes, 4-byte aligned, shared by all tasks.
/// @return TM_OK, TM_NULL_PARAMETER, TM_INVALID_ARGUMENT (no such stage or task, or a plan
///         that differs from the one tm_retarget_task_plan() makes for this model with its
///         `frames_src`, `frames_tgt` and `parts`), TM_WORKSPACE_TOO_SMALL, TM_BUFFER_TOO_SMALL,
///         TM_MISALIGNED or TM_NON_FINITE.
///
/// Pointers: `model` live; `plan` from tm_retarget_task_plan() for this model; the buffers valid for
/// the sizes above; stages run in order (running a task before the previous stage has
/// finished is a data race).
#[cfg(feature = "experimental")]
#[no_mangle]
pub unsafe extern "C" fn tm_retarget_task_run(
    model: *const tm_model,
    plan: *const tm_task_plan,
    stage: usize,
    task: usize,
    src: *const f32,
    tgt: *const f32,
    out: *mut f32,
    out_len: usize,
    workspace: *mut c_void,
    workspace_size: usize,
) -> tm_status {
    guard(|| {
        // SAFETY: forwarded contracts.
        let m = &unsafe { handle(model) }?.inner;
        let c = &unsafe { slice(plan, 1) }?[0];
        // Recompute the plan: never trust offsets from caller memory. A plan this model
        // would not have made (another model's, or edited) is refused.
        let p = m.tasks().task_plan(c.frames_src, c.frames_tgt, c.parts)?;
        if to_c(&p) != *c {
            return Err(tm_status::TM_INVALID_ARGUMENT);
        }
        if workspace_size < p.workspace_len * 4 {
            return Err(tm_status::TM_WORKSPACE_TOO_SMALL);
        }
        if workspace.is_null() {
            return Err(tm_status::TM_NULL_PARAMETER);
        }
        let base = workspace.cast::<f32>();
        if !(base as usize).is_multiple_of(4) {
            return Err(tm_status::TM_MISALIGNED);
        }
        // The tasks of one stage touch disjoint ranges of the workspace (TaskPlan), so the
        // slices below never alias another running task's.
        // The whole shared workspace is recorded as written (other tasks write it while this
        // one runs): the task's inputs and output may not lie inside it.
        claim(base as usize, p.workspace_len * 4, true)?;
        // SAFETY: each range lies within the `workspace_size` bytes checked above.
        let ro = |r: &std::ops::Range<usize>| unsafe {
            std::slice::from_raw_parts(base.add(r.start), r.len())
        };
        #[allow(clippy::mut_from_ref)]
        let rw = |r: &std::ops::Range<usize>| unsafe {
            std::slice::from_raw_parts_mut(base.add(r.start), r.len())
        };
        // SAFETY: forwarded contracts (read only by the stages that use them).
        let input = |x: *const f32, n: usize| unsafe { slice(x, n) };
        match m.tasks().task(&p, stage, task)? {
            Task::Encode { chunk, area } => {
                let (s, t) = (
                    input(src, 30 * p.frames_src)?,
                    input(tgt, 30 * p.frames_tgt)?,
                );
                m.tasks().run_encode_task(&p, chunk, s, t, rw(&area))?;
            }
            Task::Gather { codes, areas } => {
                m.tasks().run_gather_task(&p, ro(&areas), rw(&codes))?
            }
            Task::Decode { chunk, codes, area } => {
                m.tasks()
                    .run_decode_task(&p, chunk, ro(&codes), rw(&area))?
            }
            Task::Output { areas } => {
                // SAFETY: forwarded contract.
                let o = unsafe { crate::run::output(out, out_len, 30 * p.frames_src) }?;
                m.tasks().run_output_task(&p, ro(&areas), o)?;
            }
        }
        Ok(())
    })
}
