//! Stream groups: every member's frames bit-identical to its own `Stream` pushed the same
//! frames, with members joining and leaving between pushes, slots reused, 2D and 3D, every
//! unit, on every instruction set; and one shared source onto several bodies.

mod common;

use common::{models_per_isa, Cases};
use transmomo::pipeline::{TargetInfo, Units};
use transmomo::stream::{MemberSlot, StreamOptions};
use transmomo::{Model, Part};

fn frame(x: &[f32], frames: usize, t: usize) -> [f32; 30] {
    core::array::from_fn(|i| x[i * frames + t])
}

fn prefix(x: &[f32], frames: usize, from: usize, t: usize) -> Vec<f32> {
    (0..30)
        .flat_map(|r| x[r * frames + from..r * frames + from + t].to_vec())
        .collect()
}

struct Codes {
    body: Vec<f32>,
    info: TargetInfo,
    view: Vec<f32>,
}

/// Body code of `tgt`'s first `tt` frames and view code of `src`'s first 64.
fn codes<S: AsRef<[f32]>>(
    m: &Model<S>,
    src: &[f32],
    ts: usize,
    tgt: &[f32],
    tall: usize,
    tt: usize,
) -> Codes {
    let t = prefix(tgt, tall, 0, tt);
    let mut body = vec![0f32; m.arch().code_channels(Part::Body)];
    let mut ws = vec![0f32; m.pipeline().target_workspace_len(tt).unwrap()];
    let info = m
        .pipeline()
        .encode_target(&t, tt, 720.0, &mut body, &mut ws)
        .unwrap();
    let s = prefix(src, ts, 0, 64);
    let mut view = vec![0f32; m.arch().code_channels(Part::View)];
    let mut vws = vec![0f32; m.pipeline().source_view_workspace_len(64).unwrap()];
    m.pipeline()
        .source_view_code(&s, 64, 1080.0, &mut view, &mut vws)
        .unwrap();
    Codes { body, info, view }
}

/// A member of the test: its slot, the pushes it joins at and ends at, the source frames it
/// replays (from `offset`), its target, units and output.
#[derive(Clone, Copy)]
struct Spec {
    slot: usize,
    join: usize,
    end: usize,
    flush: bool,
    offset: usize,
    target: usize,
    units: Units,
    joints3d: bool,
}

/// What the member's own stream returns for the same frames (with its flush if it has one).
fn alone<S: AsRef<[f32]>>(
    m: &Model<S>,
    c: &Codes,
    opts: &StreamOptions,
    sp: &Spec,
    src: &[f32],
    ts: usize,
) -> Vec<f32> {
    let mut state = vec![0f32; m.pipeline().stream_state_len().unwrap()];
    let mut st = if sp.joints3d {
        m.pipeline()
            .stream_joints3d(&c.body, &c.view, &c.info, opts, &mut state)
    } else {
        m.pipeline()
            .stream(&c.body, &c.view, &c.info, opts, &mut state)
    }
    .unwrap();
    let mut buf = vec![0f32; 45 * 64];
    let mut got = Vec::new();
    for t in 0..sp.end - sp.join {
        let n = st.push(&frame(src, ts, sp.offset + t), &mut buf).unwrap();
        got.extend_from_slice(&buf[..n * if sp.joints3d { 45 } else { 30 }]);
    }
    if sp.flush {
        let n = st.flush(&mut buf).unwrap();
        got.extend_from_slice(&buf[..n * if sp.joints3d { 45 } else { 30 }]);
    }
    got
}

fn opts_of(units: Units) -> StreamOptions {
    StreamOptions {
        source_height: 1080.0,
        units,
    }
}

#[test]
fn independent_members_equal_their_own_streams() {
    let c = Cases::new("official_f16");
    let (src, tgt) = (c.get("p_long_src"), c.get("p_long_tgt"));
    let (ts, tt) = (src.len() / 30, tgt.len() / 30);
    let specs = [
        Spec {
            slot: 0,
            join: 0,
            end: 120,
            flush: true,
            offset: 0,
            target: 0,
            units: Units::Official,
            joints3d: false,
        },
        Spec {
            slot: 1,
            join: 9,
            end: 140,
            flush: true,
            offset: 30,
            target: 1,
            units: Units::Target,
            joints3d: true,
        },
        Spec {
            slot: 2,
            join: 0,
            end: 61,
            flush: false,
            offset: 5,
            target: 2,
            units: Units::Source,
            joints3d: false,
        },
        Spec {
            slot: 2,
            join: 70,
            end: 140,
            flush: false,
            offset: 50,
            target: 0,
            units: Units::Target,
            joints3d: false,
        },
        Spec {
            slot: 4,
            join: 3,
            end: 100,
            flush: true,
            offset: 77,
            target: 1,
            units: Units::Official,
            joints3d: true,
        },
        Spec {
            slot: 5,
            join: 0,
            end: 3,
            flush: true,
            offset: 0,
            target: 2,
            units: Units::Official,
            joints3d: false,
        },
    ];
    for (isa, m) in models_per_isa("official_f16") {
        let targets: Vec<Codes> = [64, 100, 40]
            .iter()
            .map(|&n| codes(&m, &src, ts, &tgt, tt, n))
            .collect();
        let slots_n = 6;
        let mut slots = [MemberSlot::EMPTY; 6];
        let mut state = vec![0f32; m.pipeline().stream_group_state_len(slots_n, false).unwrap()];
        let mut g = m.pipeline().stream_group(&mut slots, &mut state).unwrap();
        let stride = 45 * 64;
        let mut outs = vec![0f32; stride * slots_n];
        let mut counts = [0usize; 6];
        let mut got: Vec<Vec<f32>> = vec![Vec::new(); specs.len()];
        for t in 0..=140 {
            for (i, sp) in specs.iter().enumerate() {
                if sp.end == t {
                    if sp.flush {
                        let n = g.flush_member(sp.slot, &mut outs[..stride]).unwrap();
                        got[i].extend_from_slice(&outs[..n * if sp.joints3d { 45 } else { 30 }]);
                    }
                    g.leave(sp.slot).unwrap();
                }
            }
            for sp in specs.iter().filter(|s| s.join == t) {
                let k = &targets[sp.target];
                g.join(
                    sp.slot,
                    &k.body,
                    &k.view,
                    &k.info,
                    &opts_of(sp.units),
                    sp.joints3d,
                )
                .unwrap();
            }
            let mut frames = vec![f32::NAN; 30 * slots_n];
            for sp in specs.iter().filter(|s| s.join <= t && t < s.end) {
                frames[30 * sp.slot..][..30].copy_from_slice(&frame(
                    &src,
                    ts,
                    sp.offset + t - sp.join,
                ));
            }
            if t == 140 {
                break;
            }
            g.push(&frames, &mut outs, stride, &mut counts).unwrap();
            for (i, sp) in specs.iter().enumerate() {
                if sp.join <= t && t < sp.end {
                    let fl = if sp.joints3d { 45 } else { 30 };
                    got[i].extend_from_slice(&outs[stride * sp.slot..][..counts[sp.slot] * fl]);
                }
            }
            assert_eq!(counts[3], 0, "a free slot returns nothing");
        }
        for (i, sp) in specs.iter().enumerate() {
            let k = &targets[sp.target];
            let want = alone(&m, k, &opts_of(sp.units), sp, &src, ts);
            assert!(
                !want.is_empty() || sp.end - sp.join < 40,
                "{isa}: member {i} returns frames"
            );
            assert_eq!(got[i].len(), want.len(), "{isa}: member {i}'s frame count");
            assert!(
                got[i] == want,
                "{isa}: member {i} differs from its own stream"
            );
        }
    }
}

#[test]
fn one_source_onto_many_bodies_equals_each_stream() {
    let c = Cases::new("official_f16");
    let (src, tgt) = (c.get("p_long_src"), c.get("p_long_tgt"));
    let (ts, tt) = (src.len() / 30, tgt.len() / 30);
    let frames_in = 150.min(ts);
    for (isa, m) in models_per_isa("official_f16") {
        let targets: Vec<Codes> = [64, 100, 40, 80]
            .iter()
            .map(|&n| codes(&m, &src, ts, &tgt, tt, n))
            .collect();
        let specs = [
            Spec {
                slot: 0,
                join: 0,
                end: frames_in,
                flush: true,
                offset: 0,
                target: 0,
                units: Units::Official,
                joints3d: false,
            },
            Spec {
                slot: 1,
                join: 0,
                end: frames_in,
                flush: true,
                offset: 0,
                target: 1,
                units: Units::Target,
                joints3d: true,
            },
            Spec {
                slot: 3,
                join: 0,
                end: 50,
                flush: false,
                offset: 0,
                target: 2,
                units: Units::Source,
                joints3d: false,
            },
            Spec {
                slot: 4,
                join: 0,
                end: frames_in,
                flush: true,
                offset: 0,
                target: 3,
                units: Units::Target,
                joints3d: false,
            },
        ];
        let n = 5;
        let mut slots = [MemberSlot::EMPTY; 5];
        let shared_len = m.pipeline().stream_group_state_len(n, true).unwrap();
        assert!(
            shared_len < m.pipeline().stream_group_state_len(n, false).unwrap(),
            "one encoder's rings"
        );
        let mut state = vec![0f32; shared_len];
        let mut g = m
            .pipeline()
            .stream_group_shared(&mut slots, &mut state, 1080.0)
            .unwrap();
        for sp in &specs {
            let k = &targets[sp.target];
            g.join(
                sp.slot,
                &k.body,
                &k.view,
                &k.info,
                &opts_of(sp.units),
                sp.joints3d,
            )
            .unwrap();
        }
        let stride = 45 * 64;
        let mut outs = vec![0f32; stride * n];
        let mut counts = [0usize; 5];
        let mut got: Vec<Vec<f32>> = vec![Vec::new(); specs.len()];
        let collect = |got: &mut Vec<Vec<f32>>, outs: &[f32], counts: &[usize], t: usize| {
            for (i, sp) in specs.iter().enumerate() {
                if t < sp.end {
                    let fl = if sp.joints3d { 45 } else { 30 };
                    got[i].extend_from_slice(&outs[stride * sp.slot..][..counts[sp.slot] * fl]);
                }
            }
        };
        for t in 0..frames_in {
            if t == 50 {
                g.leave(3).unwrap();
                let k = &targets[0];
                assert!(
                    g.join(
                        3,
                        &k.body,
                        &k.view,
                        &k.info,
                        &opts_of(Units::Official),
                        false
                    )
                    .is_err(),
                    "{isa}: a member cannot join a shared source after its first push"
                );
            }
            g.push(&frame(&src, ts, t), &mut outs, stride, &mut counts)
                .unwrap();
            collect(&mut got, &outs, &counts, t);
        }
        g.flush_shared(&mut outs, stride, &mut counts).unwrap();
        collect(&mut got, &outs, &counts, 0);
        for (i, sp) in specs.iter().enumerate() {
            let want = alone(&m, &targets[sp.target], &opts_of(sp.units), sp, &src, ts);
            assert_eq!(got[i].len(), want.len(), "{isa}: member {i}'s frame count");
            assert!(
                got[i] == want,
                "{isa}: member {i} differs from its own stream"
            );
        }
    }
}

#[test]
fn one_source_onto_many_targets_offline_equals_each_run() {
    use transmomo::pipeline::Options;
    use transmomo::reading::Reading;
    let c = Cases::new("official_f16");
    let (src, tgt) = (c.get("p_long_src"), c.get("p_long_tgt"));
    let (ts, tt) = (src.len() / 30, tgt.len() / 30);
    for (isa, m) in models_per_isa("official_f16") {
        let targets: Vec<Codes> = [64, 100, 40]
            .iter()
            .map(|&n| codes(&m, &src, ts, &tgt, tt, n))
            .collect();
        let list: Vec<(&[f32], &TargetInfo)> =
            targets.iter().map(|k| (&k.body[..], &k.info)).collect();
        for (reading, units) in [
            (Reading::plain(), Units::Official),
            (Reading::plain(), Units::Target),
            (Reading::recommended(), Units::Source),
        ] {
            let opts = Options {
                source_height: 1080.0,
                units,
                reading,
                ..Options::default()
            };
            let mut ws = vec![0f32; m.pipeline().source_workspace_len(ts, &opts).unwrap()];
            let mut many = vec![0f32; 3 * 30 * ts];
            m.pipeline()
                .retarget_pixels_many(&src, ts, &list, &opts, &mut many, &mut ws)
                .unwrap();
            for (i, k) in targets.iter().enumerate() {
                let mut one = vec![0f32; 30 * ts];
                m.pipeline()
                    .retarget_pixels_with(&src, ts, &k.body, &k.info, &opts, &mut one, &mut ws)
                    .unwrap();
                assert!(
                    one == many[i * 30 * ts..][..30 * ts],
                    "{isa}: target {i} ({units:?}) differs from its own run"
                );
            }
            assert!(
                many[..30 * ts] != many[30 * ts..][..30 * ts],
                "{isa}: different bodies, different results"
            );
        }
    }
}

#[test]
fn confidence_pushes_equal_each_members_stream() {
    let c = Cases::new("official_f16");
    let (src, tgt) = (c.get("p_long_src"), c.get("p_long_tgt"));
    let (ts, tt) = (src.len() / 30, tgt.len() / 30);
    let m = common::model("official_f16");
    let k = codes(&m, &src, ts, &tgt, tt, 64);
    let opts = opts_of(Units::Official);
    // Member i's confidences at push t: joint 4 (a wrist) or 7 (an ankle) low now and then,
    // every joint confident at the first push; every 10th push a plain one for the group.
    let conf = |i: usize, t: usize| -> [f32; 15] {
        core::array::from_fn(|j| {
            let low = t > 0
                && ((i == 1 && j == 4 && t % 5 == 2)
                    || (i == 2 && j == 7 && t % 3 == 1)
                    || (i == 2 && j == 1));
            if low {
                0.1
            } else {
                0.9
            }
        })
    };
    let pushes = 130;
    for shared in [false, true] {
        let n = 3;
        let mut slots = [MemberSlot::EMPTY; 3];
        let mut state = vec![0f32; m.pipeline().stream_group_state_len(n, shared).unwrap()];
        let mut g = if shared {
            m.pipeline()
                .stream_group_shared(&mut slots, &mut state, 1080.0)
                .unwrap()
        } else {
            m.pipeline().stream_group(&mut slots, &mut state).unwrap()
        };
        for i in 0..n {
            g.join(i, &k.body, &k.view, &k.info, &opts, false).unwrap();
        }
        let stride = 30 * 64;
        let mut outs = vec![0f32; stride * n];
        let mut counts = [0usize; 3];
        let mut got = vec![Vec::new(); n];
        let who = |i: usize| if shared { 1 } else { i }; // a shared source: member 1's confidences
        for t in 0..pushes {
            let mut frames = Vec::new();
            let mut cf = Vec::new();
            for i in 0..if shared { 1 } else { n } {
                let mut f = frame(&src, ts, (t + 11 * i) % ts);
                let c = conf(who(i), t);
                for j in 0..15 {
                    if c[j] < 0.5 {
                        f[2 * j] = f32::NAN; // a missing joint's coordinates may hold anything
                    }
                }
                frames.extend_from_slice(&f);
                cf.extend_from_slice(&c);
            }
            if t % 10 == 9 {
                let plain: Vec<f32> = (0..if shared { 1 } else { n })
                    .flat_map(|i| frame(&src, ts, (t + 11 * i) % ts))
                    .collect();
                g.push(&plain, &mut outs, stride, &mut counts).unwrap();
            } else {
                g.push_with_confidence(&frames, &cf, 0.5, &mut outs, stride, &mut counts)
                    .unwrap();
            }
            for (i, g) in got.iter_mut().enumerate() {
                g.extend_from_slice(&outs[stride * i..][..30 * counts[i]]);
            }
        }
        for (i, got) in got.iter().enumerate() {
            let mut st_mem = vec![0f32; m.pipeline().stream_state_len().unwrap()];
            let mut st = m
                .pipeline()
                .stream(
                    &k.body,
                    &k.view,
                    &k.info,
                    &opts_of(Units::Official),
                    &mut st_mem,
                )
                .unwrap();
            let mut want = Vec::new();
            let mut buf = vec![0f32; 30 * 64];
            let i_src = if shared { 0 } else { i };
            for t in 0..pushes {
                let mut f = frame(&src, ts, (t + 11 * i_src) % ts);
                let nout = if t % 10 == 9 {
                    st.push(&f, &mut buf).unwrap()
                } else {
                    let c = conf(who(i_src), t);
                    for j in 0..15 {
                        if c[j] < 0.5 {
                            f[2 * j] = f32::NAN;
                        }
                    }
                    st.push_with_confidence(&f, &c, 0.5, &mut buf).unwrap()
                };
                want.extend_from_slice(&buf[..30 * nout]);
            }
            assert!(!want.is_empty());
            assert!(
                *got == want,
                "shared {shared}: member {i} differs from its own stream"
            );
        }
    }
}

#[test]
fn previews_equal_each_members_stream_and_change_nothing() {
    let c = Cases::new("official_f16");
    let (src, tgt) = (c.get("p_long_src"), c.get("p_long_tgt"));
    let (ts, tt) = (src.len() / 30, tgt.len() / 30);
    let m = common::model("official_f16");
    let ks = [
        codes(&m, &src, ts, &tgt, tt, 64),
        codes(&m, &src, ts, &tgt, tt, 100),
    ];
    let opts = opts_of(Units::Target);
    for shared in [false, true] {
        let mut slots = [MemberSlot::EMPTY; 2];
        let mut state = vec![0f32; m.pipeline().stream_group_state_len(2, shared).unwrap()];
        let mut g = if shared {
            m.pipeline()
                .stream_group_shared(&mut slots, &mut state, 1080.0)
                .unwrap()
        } else {
            m.pipeline().stream_group(&mut slots, &mut state).unwrap()
        };
        let mut mems: Vec<Vec<f32>> = (0..2)
            .map(|_| vec![0f32; m.pipeline().stream_state_len().unwrap()])
            .collect();
        let mut own: Vec<_> = mems
            .iter_mut()
            .zip(&ks)
            .map(|(mem, k)| {
                m.pipeline()
                    .stream(&k.body, &k.view, &k.info, &opts, mem)
                    .unwrap()
            })
            .collect();
        for (i, k) in ks.iter().enumerate() {
            g.join(i, &k.body, &k.view, &k.info, &opts, false).unwrap();
        }
        let stride = 30 * 128;
        let (mut outs, mut counts) = (vec![0f32; 2 * stride], [0usize; 2]);
        let (mut a, mut b) = (vec![0f32; stride], vec![0f32; stride]);
        let mut previews = 0;
        for t in 0..120 {
            let src_of = |i: usize| frame(&src, ts, (t + if shared { 0 } else { 17 * i }) % ts);
            let frames: Vec<f32> = (0..if shared { 1 } else { 2 }).flat_map(src_of).collect();
            g.push(&frames, &mut outs, stride, &mut counts).unwrap();
            for (i, s) in own.iter_mut().enumerate() {
                let n = s.push(&src_of(i), &mut a).unwrap();
                assert!(
                    outs[stride * i..][..30 * n] == a[..30 * n] && counts[i] == n,
                    "shared {shared}: push {t}"
                );
            }
            if t % 7 == 3 {
                for lag in [0, 4, 16] {
                    if shared {
                        g.provisional_shared(lag, &mut outs, stride, &mut counts)
                            .unwrap();
                    }
                    for (i, s) in own.iter_mut().enumerate() {
                        let n = s.provisional(lag, &mut a).unwrap();
                        let got = if shared {
                            b[..30 * counts[i]]
                                .copy_from_slice(&outs[stride * i..][..30 * counts[i]]);
                            counts[i]
                        } else {
                            g.provisional_member(i, lag, &mut b).unwrap()
                        };
                        assert!(
                            got == n && a[..30 * n] == b[..30 * n],
                            "shared {shared}: preview at {t}, lag {lag}"
                        );
                        previews += n;
                    }
                }
            }
        }
        assert!(previews > 1000, "previews return frames");
    }
}
