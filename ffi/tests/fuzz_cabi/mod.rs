//! The C-ABI fuzz target: arbitrary bytes drive the exported `tm_*` calls as a C caller
//! would, through raw pointers into one arena: lengths near (and off) the true ones, NULL,
//! misaligned and overlapping pointers, options structs of any declared size, NaN and huge
//! floats. Whatever the input, a call
//! - never panics (`TM_PANIC` is a finding, as is an abort or a crash),
//! - writes no byte of the arena outside the buffers it was given to write,
//! - refuses (does not return `TM_OK`) when a buffer it writes overlaps another of its buffers.
//!
//! `fuzz/` runs it under AFL++ (`tools/fuzz.sh`), `ffi/tests/fuzz_corpus.rs` replays its corpus.
#![allow(dead_code, clippy::too_many_lines)]

#[path = "../../../tests/fuzz_targets/bytes.rs"]
mod bytes;
use bytes::Bytes;
use std::ffi::c_void;
use std::sync::OnceLock;
use transmomo_ffi::*;

/// A model handle shared by every input (loaded once).
struct Handle(*mut tm_model);
// SAFETY: a model is immutable after loading and may be shared between threads (the header).
unsafe impl Send for Handle {}
unsafe impl Sync for Handle {}

fn load(bytes: &[u8]) -> *mut tm_model {
    let mut m = std::ptr::null_mut();
    // SAFETY: valid bytes and out-pointer.
    let s = unsafe { tm_model_new(bytes.as_ptr(), bytes.len(), std::ptr::null_mut(), 0, &mut m) };
    assert_eq!(s, tm_status::TM_OK, "fixture model loads");
    m
}

/// The small f32 fixture (fast) and the official f16 one (it streams).
fn models() -> (*mut tm_model, *mut tm_model) {
    static M: OnceLock<(Handle, Handle)> = OnceLock::new();
    let (a, b) = M.get_or_init(|| {
        (
            Handle(load(include_bytes!(
                "../../../fixtures/small_f32.safetensors"
            ))),
            Handle(load(include_bytes!(
                "../../../fixtures/official_f16.safetensors"
            ))),
        )
    });
    (a.0, b.0)
}

impl Bytes<'_> {
    fn f32(&mut self) -> f32 {
        let kind = self.u8();
        if kind < 220 {
            f32::from(self.u8()) * 4.0 + f32::from(kind) * 0.01
        } else {
            f32::from_le_bytes([self.u8(), self.u8(), self.u8(), self.u8()])
        }
    }
    fn f64(&mut self) -> f64 {
        match self.u8() {
            0..=219 => 100.0 + f64::from(self.u8()) * 8.0,
            220..=229 => f64::NAN,
            230..=239 => 1e300,
            240..=249 => -1.0,
            _ => 0.0,
        }
    }
    /// `n` give or take a little: mostly exact.
    fn near(&mut self, n: usize) -> usize {
        match self.u8() % 16 {
            15 => n.saturating_sub(1),
            14 => n + 1,
            13 => 0,
            12 => n / 2,
            11 => n + 64,
            _ => n,
        }
    }
}

/// One buffer argument: its declared length in elements, element size, whether the call
/// writes it, and where it went (`None`: passed as NULL).
#[derive(Clone, Copy)]
struct Buf {
    elems: usize,
    size: usize,
    written: bool,
    at: Option<usize>,
}

/// The arena every buffer of one call lives in, 16-aligned, with the input's floats.
struct Arena {
    words: Vec<u128>,
    bufs: Vec<Buf>,
}

impl Arena {
    fn base(&mut self) -> *mut u8 {
        self.words.as_mut_ptr().cast()
    }
    fn bytes(&self) -> &[u8] {
        // SAFETY: plain bytes of the arena's own words.
        unsafe { std::slice::from_raw_parts(self.words.as_ptr().cast(), self.words.len() * 16) }
    }
    fn ptr<T>(&mut self, k: usize) -> *mut T {
        match self.bufs[k].at {
            // SAFETY: every offset lies inside the arena (see `lay_out`).
            Some(o) => unsafe { self.base().add(o).cast() },
            None => std::ptr::null_mut(),
        }
    }
    fn len(&self, k: usize) -> usize {
        self.bufs[k].elems
    }
}

/// Places the buffers `(elems, size, written)` one after another in a fresh arena, each
/// sometimes NULL, misaligned, or on top of an earlier one; fills it with the input's
/// floats.
fn lay_out(b: &mut Bytes, specs: &[(usize, usize, bool)]) -> Arena {
    let mut bufs = Vec::with_capacity(specs.len());
    let mut end = 0usize;
    for &(elems, size, written) in specs {
        let bytes = elems * size;
        // (Zeros, as an exhausted input reads, lay the buffers out plainly.)
        let at = match b.u8() % 32 {
            31 => None,
            29 | 30 if !bufs.is_empty() => {
                // On an earlier buffer, somewhere inside it.
                let o: &Buf = &bufs[b.below(bufs.len())];
                o.at.map(|a| {
                    let inside = (o.elems * o.size).max(1);
                    (a + b.below(inside)) / size.max(1) * size.max(1)
                })
            }
            28 => Some(end.next_multiple_of(16) + [1, 2, 4][b.below(3)]),
            _ => Some(end.next_multiple_of(16)),
        };
        if let Some(a) = at {
            end = end.max(a + bytes);
        }
        bufs.push(Buf {
            elems,
            size,
            written,
            at,
        });
    }
    let mut a = Arena {
        words: vec![0u128; end.div_ceil(16) + 1],
        bufs,
    };
    let n = a.words.len() * 4;
    let f: &mut [f32] =
        // SAFETY: the arena's words as floats.
        unsafe { std::slice::from_raw_parts_mut(a.words.as_mut_ptr().cast(), n) };
    for (i, v) in f.iter_mut().enumerate() {
        *v = if i < 256 || !b.d.is_empty() {
            b.f32()
        } else {
            300.0 + (i % 97) as f32
        };
    }
    a
}

/// Writes a `tm_options` (or `tm_stream_options`) value into buffer `k`, its size field
/// drawn (most often the struct's own).
fn put_struct<T: Copy>(a: &mut Arena, k: usize, v: T, b: &mut Bytes) {
    let Some(at) = a.bufs[k].at else { return };
    let declared = a.bufs[k].elems * a.bufs[k].size;
    let n = std::mem::size_of::<T>().min(declared);
    // SAFETY: `n` bytes of a plain struct into the arena at a placed buffer.
    unsafe {
        std::ptr::copy_nonoverlapping((&v as *const T).cast::<u8>(), a.base().add(at), n);
        if n >= 8 && b.u8() % 8 == 7 {
            // Never more than the buffer holds: the size is a promise about the memory.
            let size = [0usize, 8, 48, 64, 72, declared][b.below(6)].min(declared);
            a.base().add(at).cast::<usize>().write_unaligned(size);
        }
        // The call reads as many bytes as the size field says: that is its buffer.
        if n >= 8 {
            let size = a.base().add(at).cast::<usize>().read_unaligned();
            a.bufs[k].elems = size.min(declared).div_ceil(a.bufs[k].size);
        }
    }
}

fn options(b: &mut Bytes) -> tm_options {
    let mut o = std::mem::MaybeUninit::<tm_options>::uninit();
    // SAFETY: the library writes the whole struct.
    let o = unsafe {
        tm_options_default(o.as_mut_ptr());
        o.assume_init()
    };
    tm_options {
        source_height: b.f64(),
        target_height: b.f64(),
        units: u32::from(b.u8() % 4),
        // Mostly one speed (the readings at several speeds cost up to 30 runs).
        reading: match b.u8() {
            0..=207 => u32::from(b.u8()) & 0x3,
            208..=239 => u32::from(b.u8()) & 0xf,
            _ => u32::from(b.u8()),
        },
        use_angles: u32::from(b.u8() % 4 == 3),
        official_length: u32::from(b.u8() % 6 == 5),
        angles: [b.f64() * 0.01, 0.0, b.f64() * 0.01],
        ..o
    }
}

/// Any overlap between a written buffer and another one of the call (`used`: the buffers
/// the call was given).
fn overlaps(bufs: &[Buf], used: &[usize]) -> bool {
    let span = |x: &Buf| {
        x.at.map(|a| (a, a + x.elems * x.size))
            .filter(|s| s.1 > s.0)
    };
    used.iter().any(|&i| {
        used.iter().any(|&j| {
            let (x, y) = (&bufs[i], &bufs[j]);
            i < j
                && (x.written || y.written)
                && match (span(x), span(y)) {
                    (Some((a0, a1)), Some((b0, b1))) => a0 < b1 && b0 < a1,
                    _ => false,
                }
        })
    })
}

/// The promises after one call: no panic, nothing written outside the buffers it writes,
/// no success with overlapping buffers.
fn check(name: &str, s: tm_status, a: &Arena, before: &[u8], used: &[usize]) {
    assert_ne!(s, tm_status::TM_PANIC, "{name}: the library panicked");
    if overlaps(&a.bufs, used) {
        assert_ne!(s, tm_status::TM_OK, "{name}: overlapping buffers accepted");
    }
    let after = a.bytes();
    let mut ok = vec![false; after.len()];
    for x in used.iter().map(|&k| &a.bufs[k]).filter(|x| x.written) {
        if let Some(at) = x.at {
            let e = (at + x.elems * x.size).min(ok.len());
            ok[at.min(e)..e].iter_mut().for_each(|v| *v = true);
        }
    }
    if let Some(i) = (0..after.len()).find(|&i| !ok[i] && after[i] != before[i]) {
        panic!("{name}: byte {i} of the arena written outside the call's output buffers");
    }
}

/// One call chosen by the input, then checked.
pub fn cabi(data: &[u8]) {
    let (small, official) = models();
    let mut b = Bytes { d: data };
    // Most inputs run one of the quick calls on the small model; a few the official model,
    // a stream, or a static model (each costs a thousand quick calls).
    const QUICK: [u8; 18] = [
        0, 1, 2, 3, 4, 5, 6, 7, 8, 10, 11, 12, 13, 14, 15, 16, 17, 18,
    ];
    let sel = b.u8();
    let (op, m) = match sel {
        0..=239 => (QUICK[usize::from(sel) % QUICK.len()], small),
        240..=247 => (9, official),
        248..=249 => (19, small),
        250..=251 => (20, official),
        _ => (QUICK[usize::from(sel) % 9], official),
    };
    // Up to 40 frames: every length class the calls treat apart (below the encoders'
    // windows, odd, past one motion length) at a few thousand executions a second.
    let ts = 1 + b.below(40);
    let tt = 1 + b.below(40);
    let o = options(&mut b);
    let os = std::mem::size_of::<tm_options>();
    let f = 4usize; // bytes of a float
    let z = std::mem::size_of::<usize>();
    let q = |g: &dyn Fn(*mut usize) -> tm_status| -> usize {
        let mut n = 0usize;
        if g(&mut n) == tm_status::TM_OK {
            n
        } else {
            64
        }
    };
    // SAFETY (every call below): each pointer is NULL or lies in the arena for the length
    // declared with it; the handles are live models and targets.
    unsafe {
        match op {
            0..=2 => {
                // Pixels to pixels, to 3D joints, and detector tracks.
                let ws = match op {
                    0 => q(&|n| tm_pipeline_workspace_size(m, ts, tt, &o, n)),
                    1 => q(&|n| tm_joints3d_workspace_size(m, ts, tt, &o, n)),
                    _ => q(&|n| tm_track_workspace_size(m, ts, tt, &o, n)),
                } / 4;
                let dims = if op == 1 { 45 } else { 30 };
                let specs = [
                    (30 * ts, f, false),
                    (30 * tt, f, false),
                    (os / 8, 8, false),
                    (b.near(dims * ts), f, true),
                    (b.near(ws), f, true),
                    (1, z, true),
                    (15 * ts, f, false),
                    (15 * tt, f, false),
                ];
                let mut a = lay_out(&mut b, &specs);
                put_struct(&mut a, 2, o, &mut b);
                let before = a.bytes().to_vec();
                let (src, tgt, opt) = (a.ptr(0), a.ptr(1), a.ptr::<tm_options>(2));
                let (out, wsp, fo) = (a.ptr(3), a.ptr(4), a.ptr(5));
                // The two runs take the same arguments.
                let run = if op == 0 {
                    tm_retarget_pixels
                } else {
                    tm_retarget_joints3d
                };
                let s = match op {
                    0 | 1 => run(
                        m,
                        src,
                        ts,
                        tgt,
                        tt,
                        opt,
                        out,
                        a.len(3),
                        wsp,
                        a.len(4) * 4,
                        fo,
                    ),
                    _ => {
                        // The confidences are read.
                        let (sc, tc) = (a.ptr(6), a.ptr(7));
                        let fill = u32::from(b.u8() % 3)
                            | if b.u8() % 2 == 1 { TM_FILL_DESPIKE } else { 0 };
                        tm_retarget_tracks(
                            m,
                            src,
                            sc,
                            ts,
                            tgt,
                            tc,
                            tt,
                            b.f32() * 0.001,
                            fill,
                            b.f64() * 0.001,
                            opt,
                            out,
                            a.len(3),
                            wsp,
                            a.len(4) * 4,
                            fo,
                        )
                    }
                };
                let used: &[usize] = if op == 2 {
                    &[0, 1, 2, 3, 4, 5, 6, 7]
                } else {
                    &[0, 1, 2, 3, 4, 5]
                };
                check("pixels", s, &a, &before, used);
            }
            3..=5 => {
                // Onto an encoded target: its own view, a given view, 3D.
                let mut t = std::ptr::null_mut();
                let tw = q(&|n| tm_target_workspace_size(m, tt, n));
                let mut tws = vec![0f32; tw / 4 + 1];
                let tgt: Vec<f32> = (0..30 * tt).map(|_| b.f32()).collect();
                if tm_target_new(
                    m,
                    tgt.as_ptr(),
                    tt,
                    b.f64(),
                    tws.as_mut_ptr().cast(),
                    tw,
                    &mut t,
                ) != tm_status::TM_OK
                {
                    return;
                }
                let mut info = std::mem::zeroed::<tm_model_info>();
                tm_model_get_info(m, &mut info);
                let ws = if op == 5 {
                    q(&|n| tm_source_joints3d_workspace_size(m, ts, &o, n))
                } else {
                    q(&|n| tm_source_workspace_size(m, ts, &o, n))
                } / 4;
                let dims = if op == 5 { 45 } else { 30 };
                let specs = [
                    (30 * ts, f, false),
                    (os / 8, 8, false),
                    (b.near(dims * ts), f, true),
                    (b.near(ws), f, true),
                    (1, z, true),
                    (b.near(info.view_channels), f, false),
                ];
                let mut a = lay_out(&mut b, &specs);
                put_struct(&mut a, 1, o, &mut b);
                let before = a.bytes().to_vec();
                let (src, opt, out, wsp, fo) = (a.ptr(0), a.ptr(1), a.ptr(2), a.ptr(3), a.ptr(4));
                // The own-view and 3D runs take the same arguments.
                let own = if op == 3 {
                    tm_target_retarget
                } else {
                    tm_target_retarget_joints3d
                };
                let (nout, nws) = (a.len(2), a.len(3) * 4);
                let s = match op {
                    4 => tm_target_retarget_view(
                        m,
                        t,
                        a.ptr(5),
                        a.len(5),
                        src,
                        ts,
                        opt,
                        out,
                        nout,
                        wsp,
                        nws,
                        fo,
                    ),
                    _ => own(m, t, src, ts, opt, out, nout, wsp, nws, fo),
                };
                let used: &[usize] = if op == 4 {
                    &[0, 1, 2, 3, 4, 5]
                } else {
                    &[0, 1, 2, 3, 4]
                };
                check("onto a target", s, &a, &before, used);
                tm_target_free(t);
            }
            6..=8 => {
                // The network in its learning space.
                let mut info = std::mem::zeroed::<tm_model_info>();
                tm_model_get_info(m, &mut info);
                let mut lm = 0;
                tm_code_len(m, 0, ts, &mut lm);
                let (ws, n_out) = match op {
                    6 => (
                        q(&|n| tm_encode_workspace_size(m, 0, ts, n)),
                        info.motion_channels * lm,
                    ),
                    7 => (q(&|n| tm_cross_workspace_size(m, ts, ts, ts, n)), 45 * ts),
                    _ => (q(&|n| tm_retarget_workspace_size(m, ts, tt, n)), 30 * ts),
                };
                let specs = [
                    (30 * ts, f, false),
                    (30 * tt, f, false),
                    (b.near(n_out), f, true),
                    (b.near(ws / 4), f, true),
                ];
                let mut a = lay_out(&mut b, &specs);
                let before = a.bytes().to_vec();
                let (x, y, out, wsp) = (a.ptr(0), a.ptr(1), a.ptr(2), a.ptr(3));
                let s = match op {
                    6 => tm_encode_motion(m, x, 1, ts, out, a.len(2), wsp, a.len(3) * 4),
                    7 => tm_reconstruct3d(m, x, 1, ts, out, a.len(2), wsp, a.len(3) * 4),
                    _ => tm_retarget(m, x, y, 1, ts, tt, out, a.len(2), wsp, a.len(3) * 4),
                };
                let used: &[usize] = if op == 8 { &[0, 1, 2, 3] } else { &[0, 2, 3] };
                check("network", s, &a, &before, used);
            }
            9 => {
                // A stream (the official model streams): init, pushes, a preview, a flush.
                let m = official;
                let mut t = std::ptr::null_mut();
                let tw = q(&|n| tm_target_workspace_size(m, 24, n));
                let mut tws = vec![0f32; tw / 4 + 1];
                let tgt: Vec<f32> = (0..30 * 24).map(|i| 200.0 + (i % 89) as f32).collect();
                if tm_target_new(
                    m,
                    tgt.as_ptr(),
                    24,
                    512.0,
                    tws.as_mut_ptr().cast(),
                    tw,
                    &mut t,
                ) != tm_status::TM_OK
                {
                    return;
                }
                let ss = q(&|n| tm_stream_state_size(m, n));
                let mut info = std::mem::zeroed::<tm_model_info>();
                tm_model_get_info(m, &mut info);
                let mut lat = 0;
                tm_stream_latency(m, &mut lat);
                let specs = [
                    (b.near(ss), 1, true),
                    (b.near(info.view_channels), f, false),
                    (30, f, false),
                    (15, f, false),
                    (b.near(30 * (lat + 9)), f, true),
                    (1, z, true),
                    (1, z, true),
                ];
                let mut a = lay_out(&mut b, &specs);
                let mut st: *mut tm_stream = std::ptr::null_mut();
                let before = a.bytes().to_vec();
                let s = tm_stream_init(
                    m,
                    t,
                    a.ptr(1),
                    a.len(1),
                    std::ptr::null(),
                    a.ptr(0),
                    a.len(0),
                    a.ptr(6),
                );
                check("stream init", s, &a, &before, &[0, 1, 6]);
                if s == tm_status::TM_OK {
                    st = *a.ptr::<*mut tm_stream>(6);
                }
                if !st.is_null() {
                    for _ in 0..1 + b.below(70) {
                        for k in 2..4 {
                            // New frames, unless they lie in the stream's memory (which the
                            // caller must leave untouched).
                            if overlaps(&a.bufs, &[0, k]) {
                                continue;
                            }
                            if let Some(at) = a.bufs[k].at {
                                // Possibly misaligned: written float by float, unaligned.
                                for i in 0..a.bufs[k].elems.min(30) {
                                    a.base()
                                        .add(at + 4 * i)
                                        .cast::<f32>()
                                        .write_unaligned(b.f32());
                                }
                            }
                        }
                        let before = a.bytes().to_vec();
                        let (s, used): (_, &[usize]) = match b.u8() % 8 {
                            0 => (
                                tm_stream_push_confidence(
                                    st,
                                    a.ptr(2),
                                    a.ptr(3),
                                    0.5,
                                    a.ptr(4),
                                    a.len(4),
                                    a.ptr(5),
                                ),
                                &[0, 2, 3, 4, 5],
                            ),
                            1 => (
                                tm_stream_provisional(
                                    st,
                                    b.below(60),
                                    a.ptr(4),
                                    a.len(4),
                                    a.ptr(5),
                                ),
                                &[0, 4, 5],
                            ),
                            2 => (
                                tm_stream_flush(st, a.ptr(4), a.len(4), a.ptr(5)),
                                &[0, 4, 5],
                            ),
                            _ => (
                                tm_stream_push(st, a.ptr(2), a.ptr(4), a.len(4), a.ptr(5)),
                                &[0, 2, 4, 5],
                            ),
                        };
                        check("stream", s, &a, &before, used);
                    }
                }
                tm_target_free(t);
            }
            10..=15 => {
                // Skeleton and geometry helpers.
                let n = 30 * ts;
                let specs = [
                    (b.near(n), f, false),
                    (b.near(n), f, true),
                    (8, 8, false),
                    (b.near(15 * ts), f, true),
                    (15, z, true),
                    (2, z, true),
                    (b.near(45 * ts), f, false),
                ];
                let mut a = lay_out(&mut b, &specs);
                let before = a.bytes().to_vec();
                let (x, out, d) = (a.ptr::<f32>(0), a.ptr::<f32>(1), a.ptr::<f64>(2));
                // Lengths the calls take as exact are given as declared (a short one is an
                // error the call must find, never memory it may read past).
                let (nx, n6) = (a.len(0), a.len(6));
                let (s, used): (_, &[usize]) = match op {
                    10 if nx == n => (tm_smooth(x, 2, ts, b.f64() * 0.01, out, a.len(1)), &[0, 1]),
                    11 if nx == n => (
                        tm_scale_limbs(x, 2, ts, b.f64() * 0.01, d, out, a.len(1)),
                        &[0, 1, 2],
                    ),
                    12 if nx == n && n6 >= n => {
                        // The call reads the target's (15, 2, ts) only: that is its buffer.
                        a.bufs[6].elems = n;
                        (tm_limb_norm(x, ts, a.ptr(6), ts, out, a.len(1)), &[0, 1, 6])
                    }
                    13 if nx == n => (
                        tm_median_filter(x, 2, ts, u32::from(b.u8() % 5), out, a.len(1)),
                        &[0, 1],
                    ),
                    14 if a.len(1) == n => (
                        tm_despike(
                            out,
                            ts,
                            b.f32() * 0.001,
                            a.ptr(3),
                            a.len(3),
                            a.ptr(4),
                            a.ptr(5),
                        ),
                        &[1, 3, 4, 5],
                    ),
                    15 if n6 == 45 * ts => {
                        a.bufs[2].elems = 3; // it reads three angles
                        (
                            tm_rotate_project(
                                a.ptr(6),
                                ts,
                                d,
                                u32::from(b.u8() % 2),
                                out,
                                a.len(1),
                            ),
                            &[6, 2, 1],
                        )
                    }
                    _ => return,
                };
                check("helpers", s, &a, &before, used);
            }
            16 => {
                let specs = [
                    (45 * ts, f, false),
                    (b.near(45 * ts), f, true),
                    (1, 8, true),
                ];
                let a = lay_out(&mut b, &specs);
                let mut a = a;
                let before = a.bytes().to_vec();
                let s = tm_joints3d_to_metres(
                    a.ptr(0),
                    ts,
                    b.f64() * 0.01,
                    a.ptr(1),
                    a.len(1),
                    a.ptr(2),
                );
                check("metres", s, &a, &before, &[0, 1, 2]);
            }
            17 => {
                // Size queries with options structs of any declared size.
                let specs = [(os / 8 + 1, 8, false), (1, z, true)];
                let mut a = lay_out(&mut b, &specs);
                put_struct(&mut a, 0, o, &mut b);
                let before = a.bytes().to_vec();
                let (opt, n) = (a.ptr::<tm_options>(0), a.ptr::<usize>(1));
                let s = match b.u8() % 5 {
                    0 => tm_pipeline_workspace_size(m, ts, tt, opt, n),
                    1 => tm_pipeline_output_frames(m, ts, tt, opt, n),
                    2 => tm_source_workspace_size(m, ts, opt, n),
                    3 => tm_joints3d_workspace_size(m, ts, tt, opt, n),
                    _ => tm_track_workspace_size(m, ts, tt, opt, n),
                };
                check("queries", s, &a, &before, &[0, 1]);
            }
            18 => {
                // A reading's name from the input (NUL-terminated inside the arena).
                let len = b.below(40);
                let specs = [(len + 1, 1, false), (1, 4, true)];
                let mut a = lay_out(&mut b, &specs);
                if let Some(at) = a.bufs[0].at {
                    let names = b"plain+recommended+flips+held-edges+two-speeds+chosen-speeds";
                    for i in 0..len {
                        let c = if b.u8() % 4 == 3 {
                            b.u8()
                        } else {
                            names[b.below(names.len())]
                        };
                        a.base().add(at + i).write(c);
                    }
                    a.base().add(at + len).write(0);
                }
                let before = a.bytes().to_vec();
                let s = tm_reading_parse(a.ptr(0), a.ptr(1));
                check("reading", s, &a, &before, &[0, 1]);
            }
            20 => {
                // A stream group (the official model streams): init, members joining, then
                // pushes (plain, with confidences), previews, flushes, leaves and joins.
                let m = official;
                let mut t = std::ptr::null_mut();
                let tw = q(&|n| tm_target_workspace_size(m, 24, n));
                let mut tws = vec![0f32; tw / 4 + 1];
                let tgt: Vec<f32> = (0..30 * 24).map(|i| 200.0 + (i % 89) as f32).collect();
                if tm_target_new(
                    m,
                    tgt.as_ptr(),
                    24,
                    512.0,
                    tws.as_mut_ptr().cast(),
                    tw,
                    &mut t,
                ) != tm_status::TM_OK
                {
                    return;
                }
                let (n, shared) = (1 + b.below(4), b.below(2) as u32);
                let gs = q(&|x| tm_stream_group_state_size(m, n, shared, x));
                let mut info = std::mem::zeroed::<tm_model_info>();
                tm_model_get_info(m, &mut info);
                let mut lat = 0;
                tm_stream_latency(m, &mut lat);
                let per = if shared == 1 { 1 } else { n };
                let stride = b.near(30 * (lat + 9));
                let specs = [
                    (b.near(gs), 1, true),
                    (b.near(info.view_channels), f, false),
                    (b.near(30 * per), f, false),
                    (b.near(15 * per), f, false),
                    (b.near(stride * n), f, true),
                    (b.near(n), z, true),
                    (1, z, true),
                    (1, z, true),
                ];
                let mut a = lay_out(&mut b, &specs);
                let before = a.bytes().to_vec();
                let s = tm_stream_group_init(m, n, shared, b.f64(), a.ptr(0), a.len(0), a.ptr(6));
                check("group init", s, &a, &before, &[0, 6]);
                if s != tm_status::TM_OK {
                    tm_target_free(t);
                    return;
                }
                let g: *mut tm_stream_group = *a.ptr::<*mut tm_stream_group>(6);
                let join = |a: &mut Arena, slot: usize, j3: u32| {
                    tm_stream_group_join(g, slot, t, a.ptr(1), a.len(1), std::ptr::null(), j3)
                };
                for slot in 0..n {
                    let before = a.bytes().to_vec();
                    let s = join(&mut a, slot, b.below(3) as u32);
                    check("group join", s, &a, &before, &[0, 1]);
                }
                for _ in 0..1 + b.below(70) {
                    for k in 2..4 {
                        // New frames and confidences, unless they lie in the group's memory.
                        if overlaps(&a.bufs, &[0, k]) {
                            continue;
                        }
                        if let Some(at) = a.bufs[k].at {
                            for i in 0..a.bufs[k].elems.min(120) {
                                a.base()
                                    .add(at + 4 * i)
                                    .cast::<f32>()
                                    .write_unaligned(b.f32());
                            }
                        }
                    }
                    let slot = b.below(n + 1);
                    let before = a.bytes().to_vec();
                    let (s, used): (_, &[usize]) = match b.u8() % 12 {
                        0 | 1 => (
                            tm_stream_group_push_confidence(
                                g,
                                a.ptr(2),
                                a.len(2),
                                a.ptr(3),
                                a.len(3),
                                0.5,
                                a.ptr(4),
                                a.len(4),
                                stride,
                                a.ptr(5),
                                a.len(5),
                            ),
                            &[0, 2, 3, 4, 5],
                        ),
                        2 => (
                            tm_stream_group_provisional_member(
                                g,
                                slot,
                                b.below(60),
                                a.ptr(4),
                                a.len(4),
                                a.ptr(7),
                            ),
                            &[0, 4, 7],
                        ),
                        3 => (
                            tm_stream_group_provisional(
                                g,
                                b.below(60),
                                a.ptr(4),
                                a.len(4),
                                stride,
                                a.ptr(5),
                                a.len(5),
                            ),
                            &[0, 4, 5],
                        ),
                        4 => (
                            tm_stream_group_flush_member(g, slot, a.ptr(4), a.len(4), a.ptr(7)),
                            &[0, 4, 7],
                        ),
                        5 => (
                            tm_stream_group_flush(
                                g,
                                a.ptr(4),
                                a.len(4),
                                stride,
                                a.ptr(5),
                                a.len(5),
                            ),
                            &[0, 4, 5],
                        ),
                        6 => (tm_stream_group_leave(g, slot), &[0]),
                        7 => (join(&mut a, slot, b.below(2) as u32), &[0, 1]),
                        8 => (tm_stream_group_failed(g, slot, a.ptr(7)), &[0, 7]),
                        _ => (
                            tm_stream_group_push(
                                g,
                                a.ptr(2),
                                a.len(2),
                                a.ptr(4),
                                a.len(4),
                                stride,
                                a.ptr(5),
                                a.len(5),
                            ),
                            &[0, 2, 4, 5],
                        ),
                    };
                    check("group", s, &a, &before, used);
                }
                tm_target_free(t);
            }
            _ => {
                // A model from the fixture's bytes, into caller memory.
                let bytes: &[u8] = include_bytes!("../../../fixtures/small_f32.safetensors");
                let mut need = 0;
                tm_model_storage_size(bytes.as_ptr(), bytes.len(), &mut need);
                let specs = [(b.near(need), 1, true), (64, 1, true), (1, z, true)];
                let mut a = lay_out(&mut b, &specs);
                let before = a.bytes().to_vec();
                let s = tm_model_init_static(
                    bytes.as_ptr(),
                    bytes.len(),
                    a.ptr::<c_void>(0),
                    a.len(0),
                    a.ptr(1),
                    a.len(1),
                    a.ptr(2),
                );
                check("static model", s, &a, &before, &[0, 1, 2]);
            }
        }
    }
}
