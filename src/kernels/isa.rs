//! Which kernels a model runs, and the CPU detection that decides it.
//!
//! [`Isa`] is a token: outside this module it can only be obtained from detection
//! ([`Isa::available`], [`Isa::best`], [`Isa::from_name`]) or as the portable
//! [`Isa::GENERIC`], so safe code can never run an AVX-512 kernel on a CPU without AVX-512.
//! Detection reads CPUID and the OS's enabled register state (XGETBV) through `core::arch`,
//! so `std` and `no_std` builds (the C library among them) choose the same kernels; a
//! target compiled with the features (`-C target-cpu=...`) skips the query.
//!
//! ```compile_fail
//! // The variants are private: an ISA cannot be named into existence.
//! let _ = transmomo::kernels::Isa::Avx512;
//! ```

/// The kernel families, private so that only detection creates an [`Isa`] holding one.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub(crate) enum Kind {
    /// The portable scalar reference (`kernels::generic`).
    Generic,
    /// x86_64 AVX2 + FMA + F16C.
    Avx2Fma,
    /// x86_64 AVX-512F.
    Avx512,
    /// aarch64 NEON (Advanced SIMD, part of every aarch64 CPU).
    Neon,
}

/// A kernel family this CPU can run (see the module docs for why it is a token).
#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub struct Isa(Kind);

impl core::fmt::Debug for Isa {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(self.name())
    }
}

impl core::fmt::Display for Isa {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.write_str(self.name())
    }
}

/// Every ISA name [`Isa::from_name`] knows, slowest first.
pub const NAMES: [&str; 4] = ["generic", "avx2", "avx512", "neon"];

impl Isa {
    /// The portable scalar kernels: every CPU runs them.
    pub const GENERIC: Isa = Isa(Kind::Generic);

    /// Every ISA this CPU can run, the scalar reference first, fastest last.
    pub fn available() -> impl Iterator<Item = Isa> {
        let f = Features::detect();
        [
            Some(Isa(Kind::Generic)),
            f.avx2_fma.then_some(Isa(Kind::Avx2Fma)),
            f.avx512f.then_some(Isa(Kind::Avx512)),
            f.neon.then_some(Isa(Kind::Neon)),
        ]
        .into_iter()
        .flatten()
    }

    /// The fastest ISA this CPU can run. With `std`, the environment variable
    /// `TRANSMOMO_ISA` (`generic`, `avx2`, `avx512`, `neon`) picks another available one.
    ///
    /// Measured (`transmomo bench`, official widths, f16 file, retarget T = 64, one thread,
    /// this project's 2-core Xeon VM, 2026-12-13): generic 16–18 ms, AVX2+FMA 0.48 ms,
    /// AVX-512 0.30 ms.
    pub fn best() -> Isa {
        #[cfg(feature = "std")]
        if let Some(isa) = std::env::var("TRANSMOMO_ISA")
            .ok()
            .and_then(|v| Isa::from_name(&v))
        {
            return isa;
        }
        Isa::available().last().unwrap_or(Isa::GENERIC)
    }

    /// Whether a model running on this ISA keeps a 16-bit (F16, BF16) file's weights in that
    /// format (half the bytes streamed per run, widened in registers) rather than widening
    /// them to `f32` once at load (twice the memory, no conversion in the kernels). The
    /// values are the same either way, so results are bit for bit the same; only speed
    /// differs. AMD's AVX-512 (Zen 4) converts a `zmm` of halves slowly: there the widened
    /// weights ran T = 64 12–20 % faster (2026-12-19, `transmomo bench`, EPYC VM), while on
    /// Intel's AVX-512 and on every AVX2 path the 16-bit weights are the faster ones. With
    /// `std`, `TRANSMOMO_WEIGHTS=f32` (always widen) or `=file` (never) overrides this.
    pub fn keeps_16bit_weights(self) -> bool {
        #[cfg(feature = "std")]
        match std::env::var("TRANSMOMO_WEIGHTS").as_deref().map(str::trim) {
            Ok("f32") => return false,
            Ok("file") => return true,
            _ => {}
        }
        !(self.0 == Kind::Avx512 && Features::detect().amd)
    }

    /// The ISA named `generic`, `avx2` or `avx512`, if this CPU can run it (`None` for an
    /// unknown name too: see [`NAMES`]).
    pub fn from_name(s: &str) -> Option<Isa> {
        let s = s.trim();
        Isa::available().find(|i| i.name() == s)
    }

    /// The name [`Isa::from_name`] takes, as `tm_model_isa()` reports it.
    pub fn name(self) -> &'static str {
        match self.0 {
            Kind::Generic => NAMES[0],
            Kind::Avx2Fma => NAMES[1],
            Kind::Avx512 => NAMES[2],
            Kind::Neon => NAMES[3],
        }
    }

    pub(crate) fn kind(self) -> Kind {
        self.0
    }
}

/// The SIMD features this CPU and OS support, as the kernels need them.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Features {
    /// AVX2, FMA and F16C, with the OS saving `ymm` state.
    pub avx2_fma: bool,
    /// AVX-512F (and AVX2+FMA+F16C, which its kernels use too), with the OS saving `zmm`
    /// and mask state.
    pub avx512f: bool,
    /// NEON (aarch64: always).
    pub neon: bool,
    /// An AMD CPU (CPUID vendor `AuthenticAMD`): see [`Isa::keeps_16bit_weights`].
    pub amd: bool,
}

impl Features {
    /// Queries the CPU: a few CPUID instructions the first time (each one traps to the
    /// hypervisor in a VM, microseconds), remembered after that.
    pub fn detect() -> Features {
        #[cfg(target_arch = "x86_64")]
        {
            use core::sync::atomic::{AtomicU8, Ordering};
            // Bit 7: known; bits 0-2: avx2_fma, avx512f, amd.
            static KNOWN: AtomicU8 = AtomicU8::new(0);
            let k = KNOWN.load(Ordering::Relaxed);
            if k & 0x80 != 0 {
                return Features {
                    avx2_fma: k & 1 != 0,
                    avx512f: k & 2 != 0,
                    neon: false,
                    amd: k & 4 != 0,
                };
            }
            let f = x86::detect();
            let bits =
                0x80 | u8::from(f.avx2_fma) | u8::from(f.avx512f) << 1 | u8::from(f.amd) << 2;
            KNOWN.store(bits, Ordering::Relaxed);
            f
        }
        #[cfg(target_arch = "aarch64")]
        {
            Features {
                neon: true,
                ..Features::default()
            }
        }
        #[cfg(not(any(target_arch = "x86_64", target_arch = "aarch64")))]
        {
            Features::default()
        }
    }
}

#[cfg(target_arch = "x86_64")]
mod x86 {
    use super::Features;
    use core::arch::x86_64::{__cpuid, __cpuid_count, _xgetbv, CpuidResult};

    /// XCR0 bits: SSE and AVX (`ymm` upper halves) state.
    const XCR0_YMM: u64 = 0b110;
    /// XCR0 bits: opmask, `zmm0-15` upper halves, `zmm16-31`.
    const XCR0_ZMM: u64 = 0b1110_0000;

    fn bit(r: u32, n: u32) -> bool {
        r >> n & 1 == 1
    }

    #[allow(unused_unsafe)] // `__cpuid` is safe on newer toolchains
    fn cpuid(leaf: u32, sub: u32) -> CpuidResult {
        // SAFETY: CPUID exists on every x86_64 CPU; it reads identification registers only.
        unsafe {
            if sub == 0 {
                __cpuid(leaf)
            } else {
                __cpuid_count(leaf, sub)
            }
        }
    }

    /// XCR0, the register state the OS saves on context switches.
    #[target_feature(enable = "xsave")]
    unsafe fn xcr0() -> u64 {
        _xgetbv(0)
    }

    pub fn detect() -> Features {
        // Compiled for these features already: the query cannot say otherwise.
        if cfg!(all(
            target_feature = "avx512f",
            target_feature = "avx2",
            target_feature = "fma",
            target_feature = "f16c"
        )) {
            return Features {
                avx2_fma: true,
                avx512f: true,
                neon: false,
                amd: amd(),
            };
        }
        let max_leaf = cpuid(0, 0).eax;
        if max_leaf < 1 {
            return Features::default();
        }
        let l1 = cpuid(1, 0);
        let (fma, osxsave, avx, f16c) = (
            bit(l1.ecx, 12),
            bit(l1.ecx, 27),
            bit(l1.ecx, 28),
            bit(l1.ecx, 29),
        );
        if !(osxsave && avx) {
            return Features::default();
        }
        // SAFETY: OSXSAVE set means the OS enabled XSAVE/XGETBV.
        let xcr0 = unsafe { xcr0() };
        let ymm = xcr0 & XCR0_YMM == XCR0_YMM;
        let zmm = ymm && xcr0 & XCR0_ZMM == XCR0_ZMM;
        let (avx2, avx512f) = if max_leaf >= 7 {
            let l7 = cpuid(7, 0);
            (bit(l7.ebx, 5), bit(l7.ebx, 16))
        } else {
            (false, false)
        };
        let avx2_fma = ymm && avx2 && fma && f16c;
        Features {
            avx2_fma,
            avx512f: avx2_fma && zmm && avx512f,
            neon: false,
            amd: amd(),
        }
    }

    /// CPUID leaf 0's vendor string is `AuthenticAMD` (in EBX, EDX, ECX).
    fn amd() -> bool {
        let l0 = cpuid(0, 0);
        (l0.ebx, l0.edx, l0.ecx) == (0x6874_7541, 0x6974_6e65, 0x444d_4163)
    }
}

#[cfg(all(test, feature = "std", target_arch = "x86_64"))]
mod tests {
    extern crate std;
    use super::*;

    /// Our `core`-only detection agrees with the standard library's (which the C library,
    /// built without std, cannot use).
    #[test]
    fn detection_matches_std() {
        let f = Features::detect();
        let std_avx2 = std::arch::is_x86_feature_detected!("avx2")
            && std::arch::is_x86_feature_detected!("fma")
            && std::arch::is_x86_feature_detected!("f16c");
        let std_avx512 = std_avx2 && std::arch::is_x86_feature_detected!("avx512f");
        assert_eq!(f.avx2_fma, std_avx2);
        assert_eq!(f.avx512f, std_avx512);
        std::println!("detected: {f:?}, best {}", Isa::best());
    }

    #[test]
    fn names_round_trip_and_only_name_what_runs() {
        for isa in Isa::available() {
            assert_eq!(Isa::from_name(isa.name()), Some(isa));
        }
        assert_eq!(Isa::from_name("generic"), Some(Isa::GENERIC));
        assert_eq!(Isa::from_name("sse9"), None);
        if !Features::detect().avx512f {
            assert_eq!(Isa::from_name("avx512"), None);
        }
    }
}
