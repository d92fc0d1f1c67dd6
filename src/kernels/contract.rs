//! The microkernel contract every SIMD module (x86_64, aarch64) implements and the safe
//! drivers in [`super::packed`] rely on: what a call is ([`Tile`], [`Acc`], [`WFormat`] and
//! the `MAX_*` limits), the checks a tile passes before any unchecked load, and the address
//! helpers the kernels form every address with. Both sides depend on this module, not on
//! each other: an arch module imports nothing of the drivers.
#![allow(dead_code)] // on targets without a SIMD module some helpers go unused

/// Output channels per block (one `zmm`, two `ymm`).
pub const NB: usize = 16;
/// Most output times per tile.
pub const MAX_R: usize = 14;
/// Most taps a tile reads per input channel (kernel size, or merged polyphase taps).
pub const MAX_TAPS: usize = 32;
/// Most 16-channel blocks one tile computes (more accumulators for short sequences).
pub const MAX_B: usize = 8;
/// How packed weights are stored: `f32`, or a 16-bit file's own format (exact: the values
/// came from it), two per `f32` slot, widened in registers. Halves the bytes a batch-1 run
/// streams for F16/BF16 weight files.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum WFormat {
    F32,
    F16,
    Bf16,
}

impl WFormat {
    /// `f32` slots holding `elems` weights.
    pub fn slots(self, elems: usize) -> usize {
        match self {
            WFormat::F32 => elems,
            _ => elems.div_ceil(2),
        }
    }

    /// Weight `e` of a packed slice.
    #[inline]
    pub fn get(self, w: &[f32], e: usize) -> f32 {
        let half = || (w[e / 2].to_bits() >> (16 * (e % 2))) as u16;
        match self {
            WFormat::F32 => w[e],
            WFormat::F16 => half::f16::from_bits(half()).to_f32(),
            WFormat::Bf16 => half::bf16::from_bits(half()).to_f32(),
        }
    }

    pub(super) fn bits(self, v: f32) -> u32 {
        match self {
            WFormat::F32 => v.to_bits(),
            WFormat::F16 => u32::from(half::f16::from_f32(v).to_bits()),
            WFormat::Bf16 => u32::from(half::bf16::from_f32(v).to_bits()),
        }
    }
}

/// Ends a tap group shorter than 4.
pub const NO_TAP: u8 = u8::MAX;

/// A tile's results: `[block][row][channel]`.
pub type Acc = [[[f32; NB]; MAX_R]; MAX_B];

/// One microkernel call: see `kernels::x86_64` for the formula.
pub struct Tile<'a> {
    /// Input `(cin, len)`.
    pub(crate) x: &'a [f32],
    pub(crate) len: usize,
    pub(crate) cin: usize,
    /// The output blocks' packed weights `(nblk, taps_total, cin_total, NB)` (in `fmt`;
    /// strides count weights, not slots). Only the first `cin` input channels are read.
    pub(crate) w: &'a [f32],
    pub(crate) fmt: WFormat,
    /// Weights per tap in `w` (`cin_total · NB`), and taps stored per block.
    pub(crate) wstride: usize,
    pub(crate) taps_total: usize,
    /// The taps read: tap `j` weighs with the sum of packed kernel taps `taps[j]` (up to 4,
    /// ended by [`NO_TAP`]). A merged polyphase tap sums two kernel taps; the sums are formed
    /// in registers, so only the `k` kernel taps are stored and streamed. (Reflected border
    /// outputs read single taps, several border rows to a tile: cheaper here than forming
    /// per-row sums.)
    pub(crate) taps: [[u8; 4]; MAX_TAPS],
    pub(crate) ntaps: usize,
    /// Input time of each (output row, tap). Every entry of rows `..nr` must be a valid
    /// index into `x`, the unused taps too (`contract::check` checks whole rows): drivers
    /// leave zeros or an earlier tile's indices into the same input there.
    pub(crate) idx: [[u32; MAX_TAPS]; MAX_R],
    /// Valid output rows.
    pub(crate) nr: usize,
    /// Output blocks computed, and floats between consecutive blocks' weights in `w`.
    pub(crate) nblk: usize,
    pub(crate) bstride: usize,
    /// The block's 16 biases.
    pub(crate) bias: &'a [f32],
    /// Leaky ReLU slope applied to the results, if any.
    pub(crate) slope: Option<f32>,
}

/// A kernel's plug-table entry: the tile shapes `(rows, blocks)` it is compiled for (each
/// arch module's single `kernels!` list), as the lookups the drivers and [`check`] make per
/// tile. Built at compile time by [`Budget::of`].
pub struct Budget {
    /// Most rows of any shape.
    pub rows: usize,
    /// `fit[nr][left]`: the most blocks, at most `left`, of a shape with `nr` rows (0: none).
    fit: [[u8; MAX_B + 1]; MAX_R + 1],
}

impl Budget {
    /// The budget of a shape list.
    pub const fn of(shapes: &[(usize, usize)]) -> Budget {
        let mut b = Budget {
            rows: 0,
            fit: [[0; MAX_B + 1]; MAX_R + 1],
        };
        let mut i = 0;
        while i < shapes.len() {
            let (r, n) = shapes[i];
            assert!(r >= 1 && r <= MAX_R && n >= 1 && n <= MAX_B);
            if r > b.rows {
                b.rows = r;
            }
            let mut left = n;
            while left <= MAX_B {
                if b.fit[r][left] < n as u8 {
                    b.fit[r][left] = n as u8;
                }
                left += 1;
            }
            i += 1;
        }
        b
    }

    /// Most blocks of a shape with `nr` rows (1 where none is listed: the portable path).
    #[inline(always)]
    pub fn max_blocks(&self, nr: usize) -> usize {
        self.blocks(nr, MAX_B)
    }

    /// The most blocks, at most `left` (at least 1), of a shape with `nr` rows.
    #[inline(always)]
    pub fn blocks(&self, nr: usize, left: usize) -> usize {
        match self.fit.get(nr).map(|f| f[left.clamp(1, MAX_B)]) {
            Some(b) if b > 0 => b as usize,
            _ => 1,
        }
    }

    /// Whether `nr` × `nblk` is one of the shapes.
    #[inline(always)]
    pub fn has(&self, nr: usize, nblk: usize) -> bool {
        nr <= MAX_R && (1..=MAX_B).contains(&nblk) && self.fit[nr][nblk] as usize == nblk
    }
}

/// Checks every index and length of `t` for a kernel of `budget`: after this, the
/// unchecked loads of the microkernels stay inside the tile's slices, and the tile's shape
/// is one the kernel is compiled for.
#[inline(always)] // so a SIMD module can compile it with its features (`x86_64::checked`)
pub(super) fn check(budget: &Budget, t: &Tile<'_>) {
    assert!(t.ntaps >= 1 && t.ntaps <= MAX_TAPS);
    assert!(budget.has(t.nr, t.nblk));
    assert!(t.x.len() >= t.cin * t.len && t.bias.len() >= t.nblk * NB);
    assert!(t.wstride >= t.cin * NB && t.bstride >= t.taps_total * t.wstride);
    for group in &t.taps[..t.ntaps] {
        assert!(group[0] != NO_TAP);
        assert!(group
            .iter()
            .all(|&q| q == NO_TAP || (q as usize) < t.taps_total));
    }
    assert!(t.taps_total >= 1);
    let last = (t.nblk - 1) * t.bstride + (t.taps_total - 1) * t.wstride + t.cin * NB;
    assert!(t.w.len() >= t.fmt.slots(last));
    // Reads reach `idx + (cin - 1) * len` (rows may belong to different items). Whole rows
    // are checked, the unused taps too (the drivers leave earlier tiles' indices into the
    // same input there): a fixed-length max the compiler vectorises, where a loop over
    // `ntaps` with an early exit was 1.5 % of a retarget.
    let limit = t.x.len() - (t.cin - 1) * t.len;
    let mut max = [0u32; MAX_TAPS];
    for row in &t.idx[..t.nr] {
        for (m, &i) in max.iter_mut().zip(row) {
            *m = (*m).max(i);
        }
    }
    assert!((max.into_iter().fold(0, u32::max) as usize) < limit);
}

/// A tap group's weight offsets (`wstride` weights per tap) and its size.
#[inline(always)]
pub(super) fn group(g: &[u8; 4], wstride: usize) -> ([usize; 4], usize) {
    let n = g.iter().take_while(|&&q| q != NO_TAP).count();
    let off = core::array::from_fn(|q| if q < n { g[q] as usize * wstride } else { 0 });
    (off, n)
}

pub(super) const F32: u8 = 0;
pub(super) const F16: u8 = 1;
pub(super) const BF16: u8 = 2;

/// The address of `s[i]`, where `n` elements are read from it. With the `checked-kernels`
/// feature every address the microkernels form is bounds-checked here (the stable stand-in
/// for Miri, which CI cannot install); without it the asserts of [`tile`] are the proof.
///
/// # Safety
/// `i + n <= s.len()`.
#[inline(always)]
pub(super) unsafe fn at<T>(s: &[T], i: usize, n: usize) -> *const T {
    #[cfg(feature = "checked-kernels")]
    assert!(
        i.checked_add(n).is_some_and(|e| e <= s.len()),
        "microkernel address {i}+{n} outside a slice of {}",
        s.len()
    );
    let _ = n;
    // SAFETY: the caller keeps `i` inside the slice.
    unsafe { s.as_ptr().add(i) }
}

/// The packed weights as 16-bit elements (two per `f32` slot).
#[inline(always)]
pub(super) fn halves(w: &[f32]) -> &[u16] {
    // SAFETY: `u16` has no invalid bit patterns and a smaller alignment than `f32`; the
    // view covers exactly the slice's bytes.
    unsafe { core::slice::from_raw_parts(w.as_ptr().cast::<u16>(), 2 * w.len()) }
}

/// The tile shapes a kernel is instantiated for, as its one table: the list becomes both
/// the budget the drivers and the checks read (`contract::Budget`) and the dispatch.
macro_rules! kernels {
    ($shapes:ident, $run:ident, $f:ident; $($r:literal, $b:literal);*) => {
        /// Every tile shape `(rows, blocks)` this kernel is compiled for, as a budget.
        pub const $shapes: Budget = Budget::of(&[$(($r, $b)),*]);

        /// Runs a tile of a shape in the table.
        ///
        /// # Safety
        /// The kernel's features must be available and `t` checked against the table.
        unsafe fn $run(t: &Tile<'_>, out: &mut Acc) {
            // SAFETY: forwarded contract.
            unsafe {
                match (t.nr, t.nblk, t.fmt) {
                    $(
                        ($r, $b, WFormat::F32) => $f::<$r, $b, F32>(t, out),
                        ($r, $b, WFormat::F16) => $f::<$r, $b, F16>(t, out),
                        ($r, $b, WFormat::Bf16) => $f::<$r, $b, BF16>(t, out),
                    )*
                    _ => unreachable!("tile shape checked against the table"),
                }
            }
        }
    };
}
