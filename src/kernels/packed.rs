#![allow(clippy::needless_range_loop)]
//! The SIMD path's weight layout and conv drivers (safe). Weights are repacked once at load
//! into blocks of [`NB`] output channels, `P[block][tap][in][NB]`: a microkernel walks the
//! input channels of one tap, so its weights are one sequential stream (what the prefetchers
//! follow best). Only the `k` kernel taps are stored, in the file's own 16-bit format when
//! it has one: the decoder's merged polyphase taps are summed in registers. (The same
//! weights from an F32 file, twice the bytes, run 20–25 % slower at T = 64.) The drivers
//! own everything irregular —
//! reflection borders, strides, the two upsampling phases, ragged tails — and express it
//! as a table of input indices per output time; the ISA microkernels see clean tiles only.
#![forbid(unsafe_code)]

use super::contract::Budget;
pub use super::contract::{Acc, Tile, WFormat, MAX_B, MAX_R, MAX_TAPS, NB, NO_TAP};
use super::generic::{leaky_relu, reflect, ConvShape, UpTaps};
pub use super::isa::Isa;
use super::isa::Kind;
use core::ops::Range;

/// Output blocks whose weights a driver keeps hot (in L2) while it walks all times.
const GROUP: usize = 4;

/// The portable fallback's budget ([`run_tile`] takes any shape; these keep its tiles to
/// the SIMD kernels' smallest).
const GENERIC: Budget = Budget::of(&[(1, 1), (2, 1), (3, 1), (4, 1), (5, 1), (6, 1)]);

impl Isa {
    /// The plug table: the budget of this ISA's microkernel, from the shape list its arch
    /// module compiles (one table per kernel, read here, never restated).
    #[inline(always)]
    pub fn budget(self) -> &'static Budget {
        match self.kind() {
            #[cfg(target_arch = "x86_64")]
            Kind::Avx2Fma => &super::x86_64::AVX2,
            #[cfg(target_arch = "x86_64")]
            Kind::Avx512 => &super::x86_64::AVX512,
            #[cfg(target_arch = "aarch64")]
            Kind::Neon => &super::aarch64::NEON,
            _ => &GENERIC,
        }
    }

    /// Output times per tile the ISA's microkernel keeps in registers.
    #[inline(always)]
    pub fn max_rows(self) -> usize {
        self.budget().rows
    }

    /// Most output blocks per tile of `nr` rows (the register budget).
    #[inline(always)]
    pub fn max_blocks(self, nr: usize) -> usize {
        self.budget().max_blocks(nr)
    }

    /// Blocks for a tile of `nr` rows with `left` blocks to go: as many as the registers
    /// allow (short tiles need several blocks to hide the FMA latency), among the kernel
    /// shapes instantiated.
    #[inline(always)]
    fn blocks(self, nr: usize, left: usize) -> usize {
        self.budget().blocks(nr, left)
    }
}

impl<'a> Tile<'a> {
    /// A tile over `cin` input channels of `x` (`len` samples each) and weights packed
    /// with `k` taps per block (strides follow from those), reading each kernel tap alone,
    /// one row, one block, no activation: drivers then set the rows, taps and blocks.
    fn new(x: &'a [f32], len: usize, cin: usize, w: &'a [f32], fmt: WFormat, k: usize) -> Self {
        Tile {
            x,
            len,
            cin,
            w,
            fmt,
            wstride: cin * NB,
            taps_total: k,
            taps: core::array::from_fn(single),
            ntaps: k,
            idx: [[0; MAX_TAPS]; MAX_R],
            nr: 1,
            nblk: 1,
            bstride: k * cin * NB,
            bias: &[],
            slope: None,
        }
    }
}

/// Rows for the next tile of a run of `left` rows: the run cut into equal tiles of at most
/// `maxr` (14 rows as 7 + 7, not 12 + 2, so no tile is left nearly empty).
fn balanced(left: usize, maxr: usize) -> usize {
    left.div_ceil(left.div_ceil(maxr))
}

/// A tap group holding kernel tap `j` alone.
fn single(j: usize) -> [u8; 4] {
    [j as u8, NO_TAP, NO_TAP, NO_TAP]
}

/// Floats of packed weights for a layer with `taps_total` taps per (out, in) pair.
pub fn packed_len(cout: usize, cin: usize, taps_total: usize) -> usize {
    cout.div_ceil(NB) * cin * taps_total * NB
}

/// Packs `(out, in, taps)` weights (`get(o, i, j)`) into `P[block][tap][in][NB]` in `fmt`,
/// zero-padding the last block.
pub fn pack(
    cout: usize,
    cin: usize,
    taps: usize,
    fmt: WFormat,
    get: impl Fn(usize, usize, usize) -> f32,
    out: &mut [f32],
) {
    let n = packed_len(cout, cin, taps);
    debug_assert_eq!(out.len(), fmt.slots(n));
    // Element `e` of the packed order is ((block * taps + tap) * cin + channel) * NB + lane:
    // walked in that order (no divisions), two 16-bit values to a slot.
    let mut e = 0usize;
    let mut lo = 0u32;
    let mut put = |v: f32| {
        match fmt {
            WFormat::F32 => out[e] = v,
            _ if e.is_multiple_of(2) => lo = fmt.bits(v),
            _ => out[e / 2] = f32::from_bits(lo | fmt.bits(v) << 16),
        }
        e += 1;
    };
    for ob in 0..cout.div_ceil(NB) {
        for j in 0..taps {
            for i in 0..cin {
                for c in 0..NB {
                    let o = ob * NB + c;
                    put(if o < cout { get(o, i, j) } else { 0.0 });
                }
            }
        }
    }
    debug_assert_eq!(e, n);
    if fmt != WFormat::F32 && n % 2 == 1 {
        out[n / 2] = f32::from_bits(lo);
    }
}

/// `cout` padded to whole blocks of `NB` channels: a packed bias's length.
pub const fn padded(cout: usize) -> usize {
    cout.div_ceil(NB) * NB
}

/// Pads `bias` to whole blocks.
pub fn pack_bias(bias: &[f32], out: &mut [f32]) {
    for (i, o) in out.iter_mut().enumerate() {
        *o = bias.get(i).copied().unwrap_or(0.0);
    }
}

fn run_tile(isa: Isa, t: &Tile<'_>, acc: &mut Acc) {
    #[cfg(target_arch = "x86_64")]
    if super::x86_64::tile(isa, t, acc) {
        return;
    }
    #[cfg(target_arch = "aarch64")]
    if super::aarch64::tile(isa, t, acc) {
        return;
    }
    // Portable fallback with the same arithmetic (used only if an ISA is unavailable).
    let _ = isa;
    for (b, block) in acc.iter_mut().enumerate().take(t.nblk) {
        for r in 0..t.nr {
            let mut a = [0f32; NB];
            a.copy_from_slice(&t.bias[b * NB..][..NB]);
            for j in 0..t.ntaps {
                for i in 0..t.cin {
                    let xv = t.x[i * t.len + t.idx[r][j] as usize];
                    let wt = |tap: u8, c: usize| {
                        t.fmt
                            .get(t.w, b * t.bstride + tap as usize * t.wstride + i * NB + c)
                    };
                    for c in 0..NB {
                        let group = t.taps[j].iter().take_while(|&&q| q != NO_TAP);
                        let w = group.fold(None, |acc: Option<f32>, &q| {
                            Some(acc.map_or(wt(q, c), |a| a + wt(q, c)))
                        });
                        a[c] += xv * w.unwrap_or(0.0);
                    }
                }
            }
            if let Some(s) = t.slope {
                leaky_relu(&mut a, s);
            }
            block[r] = a;
        }
    }
}

/// Writes a tile's rows into `y` at times `time(r)`. `y` holds output channels `row0..` of
/// a `(cout, ylen)` activation.
fn scatter(
    acc: &[[f32; NB]; MAX_R],
    nr: usize,
    ob: usize,
    cout: usize,
    ylen: usize,
    time: impl Fn(usize) -> usize,
    row0: usize,
    y: &mut [f32],
) {
    let nc = NB.min(cout - ob * NB);
    let mut t = [0usize; MAX_R];
    for (r, v) in t.iter_mut().enumerate().take(nr) {
        *v = time(r);
    }
    // Channel by channel (times may belong to different items: `time` adds their offsets).
    // Most tiles are evenly spaced times of one item (every time, or every other for an
    // upsampling phase): one bounds check per channel then.
    let t0 = t[0];
    let step = if nr > 1 { t[1].wrapping_sub(t0) } else { 1 };
    if (1..=2).contains(&step) && (1..nr).all(|r| t[r] == t0 + r * step) {
        for c in 0..nc {
            let dst = &mut y[(ob * NB + c - row0) * ylen + t0..][..(nr - 1) * step + 1];
            if step == 1 {
                // Straight from the accumulators: a column gathered on the stack first and
                // copied stalled on store forwarding, and a `memcpy` per channel was 3.5 %
                // of a retarget.
                for (v, row) in dst.iter_mut().zip(acc) {
                    *v = row[c];
                }
            } else {
                for (v, row) in dst.iter_mut().step_by(2).zip(acc) {
                    *v = row[c];
                }
            }
        }
        return;
    }
    for c in 0..nc {
        let base = (ob * NB + c - row0) * ylen;
        for r in 0..nr {
            y[base + t[r]] = acc[r][c];
        }
    }
}

/// Runs one tile over blocks `ob0..ob0 + count` (in kernel-sized groups) and scatters it.
#[allow(clippy::too_many_arguments)]
fn tiles_over_blocks<'a>(
    isa: Isa,
    tile: &mut Tile<'a>,
    packed: &'a [f32],
    bias: &'a [f32],
    ob0: usize,
    count: usize,
    cout: usize,
    ylen: usize,
    slope: Option<f32>,
    time: impl Fn(usize) -> usize + Copy,
    row0: usize,
    y: &mut [f32],
    acc: &mut Acc,
) {
    let bstride = tile.bstride;
    tile.slope = slope;
    let mut b0 = 0;
    while b0 < count {
        let nblk = isa.blocks(tile.nr, count - b0);
        let ob = ob0 + b0;
        tile.w = &packed[tile.fmt.slots(ob * bstride)..][..tile.fmt.slots(nblk * bstride)];
        tile.bias = &bias[ob * NB..][..nblk * NB];
        tile.nblk = nblk;
        run_tile(isa, tile, acc);
        for (b, block) in acc.iter().enumerate().take(nblk) {
            scatter(block, tile.nr, ob + b, cout, ylen, time, row0, y);
        }
        b0 += nblk;
    }
}

/// `out = bias + W x` for one time step: `x` holds `cin` rows of `len` samples and only
/// each row's first is read; `w` is a one-tap packed `f32` layer `(cout, cin)`; `out` and
/// `bias` hold whole blocks. (The decoder's folded bias: its constant channels times their
/// kernel sums.)
pub fn fold_constants(
    isa: Isa,
    x: &[f32],
    len: usize,
    cin: usize,
    w: &[f32],
    bias: &[f32],
    out: &mut [f32],
) {
    let nblk = out.len() / NB;
    assert!(out.len().is_multiple_of(NB) && bias.len() >= out.len() && len >= 1);
    assert!(x.len() >= cin * len && w.len() >= nblk * cin * NB);
    let mut tile = Tile::new(x, len, cin, w, WFormat::F32, 1);
    let mut acc = [[[0f32; NB]; MAX_R]; MAX_B];
    let mut b0 = 0;
    while b0 < nblk {
        let n = isa.blocks(1, nblk - b0);
        tile.w = &w[b0 * cin * NB..][..n * cin * NB];
        tile.bias = &bias[b0 * NB..][..n * NB];
        tile.nblk = n;
        run_tile(isa, &tile, &mut acc);
        for (b, block) in acc.iter().enumerate().take(n) {
            out[(b0 + b) * NB..][..NB].copy_from_slice(&block[0]);
        }
        b0 += n;
    }
}

/// Several sequences run by one conv call: tiles then mix rows of different items, so each
/// weight block is streamed once for the whole group instead of once per item.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Items {
    /// Number of items.
    pub n: usize,
    /// Floats between consecutive items' inputs and outputs.
    pub x_stride: usize,
    pub y_stride: usize,
}

impl Items {
    /// A single sequence.
    pub const ONE: Items = Items {
        n: 1,
        x_stride: 0,
        y_stride: 0,
    };
}

/// The strided reflection-padded conv of `generic::conv1d`, on packed weights, for each of
/// `items` (whose inputs start `items.x_stride` apart in `x`).
#[allow(clippy::too_many_arguments)]
pub fn conv1d(
    isa: Isa,
    s: &ConvShape,
    items: Items,
    x: &[f32],
    packed: &[f32],
    fmt: WFormat,
    bias: &[f32],
    slope: Option<f32>,
    blocks: Range<usize>,
    y: &mut [f32],
) {
    let (k, lo) = (s.k, s.len_out);
    let maxr = isa.max_rows();
    debug_assert!(blocks.end <= s.cout.div_ceil(NB));
    assert!(x.len() <= u32::MAX as usize, "inputs are indexed with u32");
    let row0 = blocks.start * NB;
    let total = items.n * lo;
    let mut acc = [[[0f32; NB]; MAX_R]; MAX_B];
    // One tile for the call, its index table rewritten in place for each run of rows (the
    // table is 1.8 KB: building a fresh one per tile measured 3 % of a retarget in copies).
    let mut tile = Tile::new(x, s.len, s.cin, packed, fmt, k);
    for g in blocks.clone().step_by(GROUP) {
        let count = GROUP.min(blocks.end - g);
        let mut q = 0;
        while q < total {
            let nr = balanced(total - q, maxr);
            let mut cols = [0usize; MAX_R];
            for (r, row) in tile.idx.iter_mut().enumerate().take(nr) {
                let (item, t) = ((q + r) / lo, (q + r) % lo);
                cols[r] = item * items.y_stride + t;
                for (kk, v) in row.iter_mut().enumerate().take(k) {
                    let j = reflect((s.stride * t + kk) as isize - s.pad as isize, s.len);
                    *v = (item * items.x_stride + j) as u32;
                }
            }
            tile.nr = nr;
            let time = move |r: usize| cols[r];
            tiles_over_blocks(
                isa, &mut tile, packed, bias, g, count, s.cout, lo, slope, time, row0, y, &mut acc,
            );
            q += nr;
        }
    }
}

/// The kernel taps making up each phase's merged taps (`UpTaps`), in kernel order (the
/// order `UpTaps::merge` adds them in, so the sums are the reference's bit for bit).
pub fn merged_groups(taps: &UpTaps, k: usize) -> [[[u8; 4]; MAX_TAPS]; 2] {
    let mut merged = [[[NO_TAP; 4]; MAX_TAPS]; 2];
    for (phase, m) in merged.iter_mut().enumerate() {
        for kk in 0..k {
            let slot = &mut m[taps.slot[phase][kk] as usize];
            let free = if slot[0] == NO_TAP { 0 } else { 1 };
            assert!(
                slot[free] == NO_TAP,
                "a merged tap sums at most two kernel taps"
            );
            slot[free] = kk as u8;
        }
    }
    merged
}

/// Taps per pair a packed upsampling layer stores in `fmt`: the `k` kernel taps, then, for
/// `f32`, each phase's merged taps already summed ([`premerged`]; a 16-bit layout sums them
/// in registers, as their sums would not be exact in 16 bits).
pub fn up_taps_total(taps: &UpTaps, k: usize, fmt: WFormat) -> usize {
    match fmt {
        WFormat::F32 => k + taps.n[0] + taps.n[1],
        _ => k,
    }
}

/// Packed tap `j` of one `(out, in)` pair from its kernel weights `w(kk)`: a kernel tap, or
/// (from `k` on) a merged tap of `groups` ([`premerged`]) summed as the kernels sum it.
pub fn packed_tap(
    groups: &[[u8; 4]; MAX_TAPS],
    k: usize,
    j: usize,
    w: impl Fn(usize) -> f32,
) -> f32 {
    match j.checked_sub(k) {
        None => w(j),
        Some(m) => group_sum(&groups[m], w),
    }
}

/// The kernel-tap groups of the merged taps a packed upsampling layer stores after its `k`
/// kernel taps, phase 0's then phase 1's: none when `taps_total == k` (the merged taps are
/// then summed in registers from the kernel taps, as a 16-bit layout must).
pub fn premerged(taps: &UpTaps, k: usize, taps_total: usize) -> [[u8; 4]; MAX_TAPS] {
    let mut g = [[NO_TAP; 4]; MAX_TAPS];
    if taps_total > k {
        debug_assert_eq!(taps_total, k + taps.n[0] + taps.n[1]);
        let merged = merged_groups(taps, k);
        g[..taps.n[0]].copy_from_slice(&merged[0][..taps.n[0]]);
        g[taps.n[0]..taps.n[0] + taps.n[1]].copy_from_slice(&merged[1][..taps.n[1]]);
    }
    g
}

/// The sum of the weights `w(q)` of a tap group, in the group's order: what the
/// microkernels form in registers (so a pre-summed weight gives the same bits).
pub fn group_sum(group: &[u8; 4], w: impl Fn(usize) -> f32) -> f32 {
    let mut it = group.iter().take_while(|&&q| q != NO_TAP);
    let first = it.next().map_or(0.0, |&q| w(q as usize));
    it.fold(first, |a, &q| a + w(q as usize))
}

/// The tap groups an upsampling layer's interior outputs of `phase` read: its merged
/// taps, stored already summed after the `k` kernel taps when `taps_total > k`
/// ([`premerged`]), else summed in registers from the kernel taps.
pub fn phase_taps(taps: &UpTaps, k: usize, taps_total: usize, phase: usize) -> [[u8; 4]; MAX_TAPS] {
    if taps_total > k {
        let first = k + if phase == 1 { taps.n[0] } else { 0 };
        core::array::from_fn(|j| single(first + j))
    } else {
        merged_groups(taps, k)[phase]
    }
}

/// The input sample each merged tap of an upsampled output of `phase` reads, given the
/// sample `col(kk)` its kernel tap `kk` reads (after reflection): `Some` when the kernel taps
/// of every merged tap read one sample, so the merged taps compute the output exactly (all
/// outputs away from the ends, and the border ones whose reflection keeps pairs together).
/// The batch drivers and the live stream both pick rows with it, so they sum alike.
pub fn merged_columns(
    taps: &UpTaps,
    k: usize,
    phase: usize,
    col: impl Fn(usize) -> usize,
) -> Option<[usize; MAX_TAPS]> {
    let mut at = [usize::MAX; MAX_TAPS];
    for kk in 0..k {
        let (j, c) = (taps.slot[phase][kk] as usize, col(kk));
        if at[j] == usize::MAX {
            at[j] = c;
        } else if at[j] != c {
            return None;
        }
    }
    Some(at)
}

/// One output of [`conv_rows`]: its column in the output and the input column each tap
/// reads.
#[derive(Clone, Copy, Debug)]
pub struct Row {
    pub col: usize,
    pub idx: [u32; MAX_TAPS],
}

/// Outputs given one by one, on packed weights (all output blocks; `taps_total` taps per
/// pair, as [`conv1d_up2`]): output `r` goes to
/// column `rows[r].col` of `y` `(cout, ylen)`, and its tap `j` reads column
/// `rows[r].idx[j]` of `x` `(cin, xlen)` weighed by the sum of the kernel taps in group
/// `taps[j]` (`ntaps` groups: single taps, or an upsampling phase's merged ones). The
/// drivers above are this with the index tables of whole sequences; the live stream
/// computes a few outputs at a time over ring buffers with it.
#[allow(clippy::too_many_arguments)]
pub fn conv_rows(
    isa: Isa,
    x: &[f32],
    xlen: usize,
    cin: usize,
    packed: &[f32],
    fmt: WFormat,
    taps_total: usize,
    bias: &[f32],
    slope: Option<f32>,
    taps: &[[u8; 4]; MAX_TAPS],
    ntaps: usize,
    rows: &[Row],
    cout: usize,
    ylen: usize,
    y: &mut [f32],
) {
    let row = |r: usize, idx: &mut [u32]| {
        idx.copy_from_slice(&rows[r].idx[..idx.len()]);
        rows[r].col
    };
    conv_rows_by(
        isa,
        x,
        xlen,
        cin,
        packed,
        fmt,
        taps_total,
        bias,
        slope,
        taps,
        ntaps,
        rows.len(),
        row,
        cout,
        ylen,
        y,
    );
}

/// Floats a row takes in a table for [`conv_rows_in`]: its column, then its taps' columns.
pub const ROW_FLOATS: usize = 1 + MAX_TAPS;

/// [`conv_rows`] with its `nrows` rows in a float table, [`ROW_FLOATS`] each (the column,
/// then each tap's input column, every one an integer stored as `f32::from_bits`): a
/// caller's float buffer can hold the table.
#[allow(clippy::too_many_arguments)]
pub fn conv_rows_in(
    isa: Isa,
    x: &[f32],
    xlen: usize,
    cin: usize,
    packed: &[f32],
    fmt: WFormat,
    taps_total: usize,
    bias: &[f32],
    slope: Option<f32>,
    taps: &[[u8; 4]; MAX_TAPS],
    ntaps: usize,
    table: &[f32],
    nrows: usize,
    cout: usize,
    ylen: usize,
    y: &mut [f32],
) {
    let table = &table[..nrows * ROW_FLOATS];
    let row = |r: usize, idx: &mut [u32]| {
        let t = &table[r * ROW_FLOATS..][..ROW_FLOATS];
        for (i, v) in idx.iter_mut().zip(&t[1..]) {
            *i = v.to_bits();
        }
        t[0].to_bits() as usize
    };
    conv_rows_by(
        isa, x, xlen, cin, packed, fmt, taps_total, bias, slope, taps, ntaps, nrows, row, cout,
        ylen, y,
    );
}

/// The body of [`conv_rows`]: row `r`'s taps' input columns written by `row(r, idx)`,
/// which returns its output column; every row is bounds-checked as it is read.
#[allow(clippy::too_many_arguments)]
fn conv_rows_by(
    isa: Isa,
    x: &[f32],
    xlen: usize,
    cin: usize,
    packed: &[f32],
    fmt: WFormat,
    taps_total: usize,
    bias: &[f32],
    slope: Option<f32>,
    taps: &[[u8; 4]; MAX_TAPS],
    ntaps: usize,
    nrows: usize,
    row: impl Fn(usize, &mut [u32]) -> usize,
    cout: usize,
    ylen: usize,
    y: &mut [f32],
) {
    assert!(x.len() >= cin * xlen && x.len() <= u32::MAX as usize);
    assert!(ntaps <= MAX_TAPS && y.len() >= cout * ylen);
    let (maxr, nb) = (isa.max_rows(), cout.div_ceil(NB));
    let mut acc = [[[0f32; NB]; MAX_R]; MAX_B];
    let mut tile = Tile {
        taps: *taps,
        ntaps,
        ..Tile::new(x, xlen, cin, packed, fmt, taps_total)
    };
    for g in (0..nb).step_by(GROUP) {
        let count = GROUP.min(nb - g);
        let mut q = 0;
        while q < nrows {
            let nr = balanced(nrows - q, maxr);
            let mut cols = [0usize; MAX_R];
            for r in 0..nr {
                let idx = &mut tile.idx[r][..ntaps];
                cols[r] = row(q + r, idx);
                // The kernels read `x` at these columns and write `y` at this one.
                assert!(cols[r] < ylen && idx.iter().all(|&i| (i as usize) < xlen));
            }
            tile.nr = nr;
            let time = move |r: usize| cols[r];
            tiles_over_blocks(
                isa, &mut tile, packed, bias, g, count, cout, ylen, slope, time, 0, y, &mut acc,
            );
            q += nr;
        }
    }
}

/// The upsample-folded conv of `generic::conv1d_up2`, on packed weights with `taps_total`
/// taps per pair (the `k` kernel taps, then maybe the merged ones: [`premerged`]): interior
/// outputs read each phase's merged taps (pre-summed, or summed in registers); a reflected
/// border output reads the kernel taps one by one. For each of `items`. Only the first `cin_used`
/// input channels are read, and `packed` holds just those (the decoder folds its
/// time-constant channels into the bias).
#[allow(clippy::too_many_arguments)]
pub fn conv1d_up2(
    isa: Isa,
    s: &ConvShape,
    taps: &UpTaps,
    taps_total: usize,
    items: Items,
    x: &[f32],
    packed: &[f32],
    fmt: WFormat,
    bias: &[f32],
    slope: Option<f32>,
    blocks: Range<usize>,
    cin_used: usize,
    y: &mut [f32],
) {
    let (len, k, pad) = (s.len, s.k, s.pad as isize);
    assert!(cin_used >= 1 && cin_used <= s.cin);
    assert!(taps_total == k || taps_total == k + taps.n[0] + taps.n[1]);
    let ulen = 2 * len;
    assert!(x.len() <= u32::MAX as usize, "inputs are indexed with u32");
    let merged = [0, 1].map(|phase| phase_taps(taps, k, taps_total, phase));
    let maxr = isa.max_rows();
    debug_assert!(blocks.end <= s.cout.div_ceil(NB));
    let row0 = blocks.start * NB;
    let total = items.n * len;
    // The samples output `2m + phase`'s merged taps read, when they compute it exactly:
    // every output whose window lies inside the upsampled signal, and the border ones whose
    // reflection keeps each merged pair on one sample.
    let inside = |phase: usize, m: usize| {
        let lo = (2 * m + phase) as isize - pad;
        lo >= 0 && lo + k as isize - 1 < ulen as isize
    };
    let merged_at = |phase: usize, m: usize| {
        merged_columns(taps, k, phase, |kk| {
            reflect((2 * m + phase + kk) as isize - pad, ulen) / 2
        })
    };
    let interior = |phase: usize, m: usize| inside(phase, m) || merged_at(phase, m).is_some();
    // One tile for the interior runs and one for the border outputs, their index tables
    // rewritten in place (as in `conv1d`).
    let mut tile = Tile::new(x, len, cin_used, packed, fmt, taps_total);
    let mut border = Tile {
        ntaps: k,
        ..Tile::new(x, len, cin_used, packed, fmt, taps_total)
    };
    let mut acc = [[[0f32; NB]; MAX_R]; MAX_B];
    for g in blocks.clone().step_by(GROUP) {
        let count = GROUP.min(blocks.end - g);
        // Interior outputs: each phase's merged taps, rows of any item in one tile.
        for phase in 0..2usize {
            tile.taps = merged[phase];
            tile.ntaps = taps.n[phase];
            let mut q = 0;
            while q < total {
                if !interior(phase, q % len) {
                    q += 1;
                    continue;
                }
                let mut run = 1;
                while q + run < total && interior(phase, (q + run) % len) {
                    run += 1;
                }
                let nr = balanced(run, maxr);
                let mut cols = [0usize; MAX_R];
                for (r, row) in tile.idx.iter_mut().enumerate().take(nr) {
                    let (item, m) = ((q + r) / len, (q + r) % len);
                    cols[r] = item * items.y_stride + 2 * m + phase;
                    let xi = item * items.x_stride;
                    if inside(phase, m) {
                        for (j, v) in row.iter_mut().enumerate().take(taps.n[phase]) {
                            *v = (xi as isize + m as isize + taps.off[phase][j]) as u32;
                        }
                    } else {
                        let Some(at) = merged_at(phase, m) else {
                            unreachable!("a run holds merged rows only")
                        };
                        for (v, &c) in row.iter_mut().zip(&at).take(taps.n[phase]) {
                            *v = (xi + c) as u32;
                        }
                    }
                }
                tile.nr = nr;
                let time = move |r: usize| cols[r];
                tiles_over_blocks(
                    isa, &mut tile, packed, bias, g, count, s.cout, ulen, slope, time, row0, y,
                    &mut acc,
                );
                q += nr;
            }
        }
        // Border outputs (a few at each end of each item, both phases) together, each
        // kernel tap reading its reflected sample: full tiles instead of one per output.
        let near_ends = (0..len.min(k)).chain(k.max(len.saturating_sub(k))..len);
        let mut rows = (0..items.n)
            .flat_map(|item| {
                let ends = near_ends.clone();
                ends.flat_map(move |m| [(item, m, 0), (item, m, 1)])
            })
            .filter(|&(_, m, phase)| !interior(phase, m))
            .peekable();
        while rows.peek().is_some() {
            let mut cols = [0usize; MAX_R];
            let mut nr = 0;
            for (item, m, phase) in rows.by_ref().take(maxr) {
                cols[nr] = item * items.y_stride + 2 * m + phase;
                for (kk, v) in border.idx[nr].iter_mut().enumerate().take(k) {
                    let xi = reflect((2 * m + phase + kk) as isize - pad, ulen) / 2;
                    *v = (item * items.x_stride + xi) as u32;
                }
                nr += 1;
            }
            border.nr = nr;
            let time = move |r: usize| cols[r];
            tiles_over_blocks(
                isa,
                &mut border,
                packed,
                bias,
                g,
                count,
                s.cout,
                ulen,
                slope,
                time,
                row0,
                y,
                &mut acc,
            );
        }
    }
}

#[cfg(test)]
mod tests {
    extern crate std;
    use super::*;
    use crate::kernels::generic::{self, conv_out_len};

    fn fill(v: &mut [f32], seed: u32) {
        let mut s = seed.wrapping_mul(2654435761).wrapping_add(12345);
        for x in v {
            s ^= s << 13;
            s ^= s >> 17;
            s ^= s << 5;
            *x = ((s % 2001) as f32 - 1000.0) / 1000.0;
        }
    }

    fn close(a: &[f32], b: &[f32], what: &str) {
        for (i, (x, y)) in a.iter().zip(b).enumerate() {
            assert!(
                (x - y).abs() <= 1e-4 * (1.0 + y.abs()),
                "{what}: at {i}: {x} vs {y}"
            );
        }
    }

    /// The official decoder's kernel (7 taps, padding 3): reflection splits a merged pair
    /// only for the two outputs at each end, so only those read single taps.
    #[test]
    fn merged_taps_are_exact_for_all_but_two_outputs_at_each_end() {
        let (k, pad) = (7, 3);
        let taps = UpTaps::new(k, pad).unwrap();
        for len in [4usize, 8, 33] {
            let ulen = 2 * len;
            let exact: std::vec::Vec<usize> = (0..ulen)
                .filter(|&o| {
                    let col = |kk: usize| reflect((o + kk) as isize - pad as isize, ulen) / 2;
                    merged_columns(&taps, k, o % 2, col).is_some()
                })
                .collect();
            assert_eq!(
                exact,
                (2..ulen - 2).collect::<std::vec::Vec<_>>(),
                "len {len}"
            );
        }
    }

    /// Every available ISA against the scalar reference, over channel counts around the
    /// block size, lengths from 1 past a tile, every stride/pad the SPEC uses.
    #[test]
    fn packed_convs_match_the_reference_on_every_isa() {
        let mut ran = 0;
        // GENERIC here is the packed path's portable microkernel (`run_tile`'s fallback,
        // what a non-x86 target runs through these drivers), tested like the SIMD ones.
        for isa in Isa::available() {
            std::println!("packed conv: testing {isa:?}");
            ran += 1;
            for &(cin, cout) in &[
                (1, 1),
                (3, 17),
                (30, 16),
                (28, 45),
                (5, 33),
                (30, 64),
                (64, 128),
            ] {
                for &(k, stride, pad) in &[
                    (8, 2, 3),
                    (7, 1, 2),
                    (7, 1, 3),
                    (3, 1, 1),
                    (1, 1, 0),
                    (5, 3, 2),
                ] {
                    for len in (1..30).chain([32, 64]) {
                        let Some(len_out) = conv_out_len(len, k, stride, pad) else {
                            continue;
                        };
                        let s = ConvShape {
                            cin,
                            cout,
                            k,
                            stride,
                            pad,
                            len,
                            len_out,
                        };
                        let mut x = std::vec![0f32; cin * len];
                        let mut w = std::vec![0f32; cout * cin * k];
                        let mut b = std::vec![0f32; cout];
                        fill(&mut x, len as u32);
                        fill(&mut w, (k * cin) as u32);
                        fill(&mut b, cout as u32);
                        // Weights exactly representable in the storage format under test.
                        let fmt = [WFormat::F32, WFormat::F16, WFormat::Bf16][len % 3];
                        for v in w.iter_mut() {
                            *v = fmt.get(&[f32::from_bits(fmt.bits(*v))], 0);
                        }
                        let mut want = std::vec![0f32; cout * len_out];
                        generic::conv1d(&s, &x, &w, &b, Some(0.2), &mut want);
                        let mut p = std::vec![0f32; fmt.slots(packed_len(cout, cin, k))];
                        pack(
                            cout,
                            cin,
                            k,
                            fmt,
                            |o, i, j| w[(o * cin + i) * k + j],
                            &mut p,
                        );
                        let mut pb = std::vec![0f32; padded(cout)];
                        pack_bias(&b, &mut pb);
                        let mut got = std::vec![f32::NAN; cout * len_out];
                        conv1d(
                            isa,
                            &s,
                            Items::ONE,
                            &x,
                            &p,
                            fmt,
                            &pb,
                            Some(0.2),
                            0..cout.div_ceil(NB),
                            &mut got,
                        );
                        close(
                            &got,
                            &want,
                            &std::format!(
                                "{isa:?} {fmt:?} conv {cin}->{cout} k{k} s{stride} p{pad} len{len}"
                            ),
                        );
                        // Three items in one call: rows of different items share tiles.
                        let mut x3 = std::vec![0f32; 3 * cin * len];
                        fill(&mut x3, 77 + len as u32);
                        let items = Items {
                            n: 3,
                            x_stride: cin * len,
                            y_stride: cout * len_out,
                        };
                        let mut got3 = std::vec![f32::NAN; 3 * cout * len_out];
                        conv1d(
                            isa,
                            &s,
                            items,
                            &x3,
                            &p,
                            fmt,
                            &pb,
                            Some(0.2),
                            0..cout.div_ceil(NB),
                            &mut got3,
                        );
                        for g in 0..3 {
                            let mut want = std::vec![0f32; cout * len_out];
                            generic::conv1d(
                                &s,
                                &x3[g * cin * len..][..cin * len],
                                &w,
                                &b,
                                Some(0.2),
                                &mut want,
                            );
                            close(
                                &got3[g * cout * len_out..][..cout * len_out],
                                &want,
                                "three items",
                            );
                        }
                        // The upsample-folded conv (stride 1).
                        if stride != 1 || conv_out_len(2 * len, k, 1, pad) != Some(2 * len) {
                            continue;
                        }
                        let Some(taps) = UpTaps::new(k, pad) else {
                            continue;
                        };
                        let width = taps.width();
                        let mut merged = std::vec![0f32; cout * cin * 2 * width];
                        for pair in 0..cout * cin {
                            taps.merge(
                                &w[pair * k..][..k],
                                &mut merged[pair * 2 * width..][..2 * width],
                            );
                        }
                        let s2 = ConvShape {
                            len_out: 2 * len,
                            ..s
                        };
                        // The kernel taps alone (merged taps summed in registers), and for
                        // f32 also with the merged taps stored summed after them.
                        let totals = if fmt == WFormat::F32 {
                            std::vec![k, up_taps_total(&taps, k, fmt)]
                        } else {
                            std::vec![k]
                        };
                        for total in totals {
                            let groups = premerged(&taps, k, total);
                            let mut pp = std::vec![0f32; fmt.slots(packed_len(cout, cin, total))];
                            let wt = |o: usize, i: usize, j: usize| {
                                packed_tap(&groups, k, j, |q| w[(o * cin + i) * k + q])
                            };
                            pack(cout, cin, total, fmt, wt, &mut pp);
                            let mut want = std::vec![0f32; cout * 2 * len];
                            generic::conv1d_up2(&s2, &taps, &x, &w, &merged, &b, None, &mut want);
                            let mut got = std::vec![f32::NAN; cout * 2 * len];
                            conv1d_up2(
                                isa,
                                &s2,
                                &taps,
                                total,
                                Items::ONE,
                                &x,
                                &pp,
                                fmt,
                                &pb,
                                None,
                                0..cout.div_ceil(NB),
                                cin,
                                &mut got,
                            );
                            close(
                                &got,
                                &want,
                                &std::format!(
                                    "{isa:?} {fmt:?} up2 {cin}->{cout} k{k} p{pad} len{len}"
                                ),
                            );
                            // Three items in one call (their border rows share tiles), with the
                            // activation, over the output blocks from the second on (a task's
                            // share of a layer).
                            let nb = cout.div_ceil(NB);
                            let b0 = usize::from(nb > 1);
                            let rows = (nb * NB).min(cout) - b0 * NB;
                            let items = Items {
                                n: 3,
                                x_stride: cin * len,
                                y_stride: rows * 2 * len,
                            };
                            let mut got3 = std::vec![f32::NAN; 3 * rows * 2 * len];
                            conv1d_up2(
                                isa,
                                &s2,
                                &taps,
                                total,
                                items,
                                &x3,
                                &pp,
                                fmt,
                                &pb,
                                Some(0.2),
                                b0..nb,
                                cin,
                                &mut got3,
                            );
                            for g in 0..3 {
                                let mut want = std::vec![0f32; cout * 2 * len];
                                let xg = &x3[g * cin * len..][..cin * len];
                                generic::conv1d_up2(
                                    &s2,
                                    &taps,
                                    xg,
                                    &w,
                                    &merged,
                                    &b,
                                    Some(0.2),
                                    &mut want,
                                );
                                close(
                                    &got3[g * rows * 2 * len..][..rows * 2 * len],
                                    &want[b0 * NB * 2 * len..],
                                    &std::format!("{isa:?} up2, three items, blocks {b0}..{nb}"),
                                );
                            }
                        }
                    }
                }
            }
        }
        if let Ok(req) = std::env::var("TRANSMOMO_REQUIRE_ISA") {
            for r in req.split(',').filter(|r| !r.is_empty()) {
                assert!(Isa::from_name(r).is_some(), "required ISA {r} missing");
            }
        }
        let skipped: std::vec::Vec<_> = crate::kernels::isa::NAMES
            .iter()
            .filter(|n| Isa::from_name(n).is_none())
            .collect();
        std::println!("packed conv: {ran} ISA(s) tested; not on this CPU: {skipped:?}");
    }
}
