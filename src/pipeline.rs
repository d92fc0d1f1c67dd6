//! From pixels to pixels: the official `infer_pair.py` flow (preprocess both sequences,
//! `cross2d(source, target, source)`, postprocess), generalised to any lengths, units and
//! an optional novel view.
//!
//! Lengths: the output has the source's length, and the target's body code is pooled over
//! its whole clip. A source whose length the motion encoder and decoder do not map onto
//! itself (the official model: not a multiple of 8, or under 16) is extended to the next
//! valid length by mirroring its learning-space frames (the reflection the network itself
//! pads with), run, and cropped back; a source or target shorter than the view or body
//! encoder can take (22 frames for the official model) is mirrored up to that length for
//! that encoder. Equal lengths that are multiples of 8 from 24 up run unpadded and give the
//! official numbers. Nothing is cut unless [`Options::official_length`] asks for
//! `infer_pair`'s cut to `8·⌊min(Ts, Tt, 120) / 8⌋` leading frames.

#![forbid(unsafe_code)]

use crate::error::{check_len, Error, Result};
use crate::geometry::rotate_and_project;
use crate::model::{drop_depth, Model};
use crate::skeleton::{
    postprocess, preprocess_prefix, unit_for_height, HIP, JOINTS, LEARN_2D, LEARN_3D,
};

/// Units of the retargeted output.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Units {
    /// What the official `infer_pair.py` returns: the source's 512-px-high units.
    #[default]
    Official,
    /// Source-frame pixels.
    Source,
    /// Target-frame pixels, the hip track starting at the target's first hip position.
    Target,
}

/// How to run [`Model::retarget_pixels`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Options {
    /// Height in pixels of the source's frame (its scale is `512 / height`).
    pub source_height: f64,
    /// Height in pixels of the target's frame.
    pub target_height: f64,
    /// Units of the output.
    pub units: Units,
    /// Novel view: angles `(ax, ay, az)` in radians relative to the body basis (official
    /// `rotate_and_maybe_project_world`; `az` turns about the vertical, `ay` is ignored).
    /// The hip track starts where it does without a view.
    pub angles: Option<[f64; 3]>,
    /// Cut both sequences to `8·⌊min(Ts, Tt, 120) / 8⌋` leading frames, as `infer_pair` does.
    pub official_length: bool,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            source_height: 512.0,
            target_height: 512.0,
            units: Units::Official,
            angles: None,
            official_length: false,
        }
    }
}

/// The lengths one pipeline run works with.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Plan {
    /// Source and target frames used (and output frames = `source`).
    pub source: usize,
    pub target: usize,
    /// Lengths the motion, view and body encoders run on after mirroring.
    pub motion: usize,
    pub view: usize,
    pub body: usize,
}

/// Mirror-extends `(C, len)` rows to `(C, len2)` (`len2 ≥ len`), reflecting without
/// repeating the edge frame, as `ReflectionPad1d` does, as often as needed.
fn extend_reflect(src: &[f32], len: usize, dst: &mut [f32], len2: usize) {
    let period = 2 * (len - 1);
    for (s, d) in src.chunks_exact(len).zip(dst.chunks_exact_mut(len2)) {
        for (t, v) in d.iter_mut().enumerate() {
            let m = if period == 0 { 0 } else { t % period };
            *v = s[if m < len { m } else { period - m }];
        }
    }
}

impl<S: AsRef<[f32]>> Model<S> {
    /// The lengths [`Model::retarget_pixels`] uses for a source of `ts` and a target of `tt`.
    pub fn plan(&self, ts: usize, tt: usize, opts: &Options) -> Result<Plan> {
        if ts == 0 || tt == 0 {
            return Err(Error::SequenceTooShort {
                frames: ts.min(tt),
                min: 1,
            });
        }
        let (source, target) = if opts.official_length {
            let l = 8 * (ts.min(tt).min(120) / 8);
            if l == 0 {
                return Err(Error::SequenceTooShort {
                    frames: ts.min(tt),
                    min: 8,
                });
            }
            (l, l)
        } else {
            (ts, tt)
        };
        Ok(Plan {
            source,
            target,
            motion: self.motion_frames_at_least(source)?,
            view: source.max(self.arch().view.min_frames()),
            body: target.max(self.arch().body.min_frames()),
        })
    }

    /// Workspace (`f32`s) of [`Model::retarget_pixels`].
    pub fn pipeline_workspace_len(&self, ts: usize, tt: usize, opts: &Options) -> Result<usize> {
        let p = self.plan(ts, tt, opts)?;
        let inputs = LEARN_2D * (p.motion + p.view + p.body);
        let decoded = LEARN_3D * p.motion.max(p.body);
        let view = if opts.angles.is_some() {
            2 * LEARN_3D * p.source
        } else {
            0
        };
        Ok(inputs + decoded + view + self.cross_workspace_len(p.motion, p.body, p.view)?)
    }

    /// Retargets raw pixel sequences: `source` `(15, 2, ts)`, `target` `(15, 2, tt)` →
    /// `out` `(15, 2, plan.source)` (`ts` frames unless `official_length`). Returns the
    /// number of frames written.
    #[allow(clippy::too_many_arguments)]
    pub fn retarget_pixels(
        &self,
        source: &[f32],
        ts: usize,
        target: &[f32],
        tt: usize,
        opts: &Options,
        out: &mut [f32],
        ws: &mut [f32],
    ) -> Result<usize> {
        let p = self.plan(ts, tt, opts)?;
        let needed = self.pipeline_workspace_len(ts, tt, opts)?;
        if ws.len() < needed {
            return Err(Error::WorkspaceTooSmall {
                needed,
                got: ws.len(),
            });
        }
        check_len(
            source.len(),
            JOINTS * 2 * ts,
            "source must be (15, 2, frames)",
        )?;
        check_len(
            target.len(),
            JOINTS * 2 * tt,
            "target must be (15, 2, frames)",
        )?;
        check_len(
            out.len(),
            JOINTS * 2 * p.source,
            "output must be (15, 2, source frames)",
        )?;
        let su = unit_for_height(opts.source_height)?;
        let tu = unit_for_height(opts.target_height)?;
        if let Some(a) = opts.angles {
            if a.iter().any(|v| !v.is_finite()) {
                return Err(Error::NonFinite("angles"));
            }
        }
        let stats = self.stats();

        let (src_m, rest) = ws.split_at_mut(LEARN_2D * p.motion);
        let (src_v, rest) = rest.split_at_mut(LEARN_2D * p.view);
        let (tgt_b, rest) = rest.split_at_mut(LEARN_2D * p.body);
        let (dec, rest) = rest.split_at_mut(LEARN_3D * p.motion.max(p.body));
        let (view_ws, rest) = rest.split_at_mut(if opts.angles.is_some() {
            2 * LEARN_3D * p.source
        } else {
            0
        });

        let tmp = &mut dec[..LEARN_2D * p.source];
        let start = preprocess_prefix(source, ts, p.source, su, stats, tmp)?;
        extend_reflect(tmp, p.source, src_m, p.motion);
        extend_reflect(tmp, p.source, src_v, p.view);
        let tmp = &mut dec[..LEARN_2D * p.target];
        let tgt_start = preprocess_prefix(target, tt, p.target, tu, stats, tmp)?;
        extend_reflect(tmp, p.target, tgt_b, p.body);

        let dec = &mut dec[..LEARN_3D * p.motion];
        self.cross3d(
            src_m,
            tgt_b,
            src_v,
            1,
            [p.motion, p.body, p.view],
            dec,
            rest,
        )?;

        let n = p.source;
        let crop = |dst: &mut [f32], rows: usize, dec: &[f32]| {
            for (r, row) in dst.chunks_exact_mut(n).enumerate().take(rows) {
                row.copy_from_slice(&dec[r * p.motion..][..n]);
            }
        };
        match opts.angles {
            None => {
                let full = &mut src_m[..LEARN_2D * p.motion];
                drop_depth(dec, p.motion, full);
                let learn = &mut src_v[..LEARN_2D * n];
                crop(learn, LEARN_2D, full);
                postprocess(learn, 2, n, [start[0], start[1], 0.0], 1.0, stats, out)?;
            }
            Some(angles) => {
                let (learn, world) = view_ws.split_at_mut(LEARN_3D * n);
                crop(learn, LEARN_3D, dec);
                postprocess(learn, 3, n, [0.0; 3], 1.0, stats, world)?;
                rotate_and_project(world, n, angles, true, out)?;
                // Start the hip track where the plain 2D result starts: start + v[0].
                let v0 = |col: usize| {
                    let (m, s) = (stats.mean[14 * 3 + col], stats.std[14 * 3 + col]);
                    f64::from(learn[(3 * 14 + col) * n]) * f64::from(s) + f64::from(m)
                };
                let want = [start[0] + v0(0), start[1] + v0(2)];
                for c in 0..2 {
                    let shift = want[c] - f64::from(out[(HIP * 2 + c) * n]);
                    for j in 0..JOINTS {
                        for v in &mut out[(j * 2 + c) * n..][..n] {
                            *v = (f64::from(*v) + shift) as f32;
                        }
                    }
                }
            }
        }

        match opts.units {
            Units::Official => {}
            Units::Source => out
                .iter_mut()
                .for_each(|v| *v = (f64::from(*v) / su) as f32),
            Units::Target => {
                for c in 0..2 {
                    let hip0 = f64::from(out[(HIP * 2 + c) * n]);
                    let anchor = tgt_start[c] / tu;
                    for j in 0..JOINTS {
                        for v in &mut out[(j * 2 + c) * n..][..n] {
                            *v = ((f64::from(*v) - hip0) / tu + anchor) as f32;
                        }
                    }
                }
            }
        }
        Ok(n)
    }
}
