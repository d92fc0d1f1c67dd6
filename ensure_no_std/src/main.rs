//! A `#![no_std]` program without `alloc`: everything lives on the stack.
#![no_std]
#![no_main]

use transmomo::loader::SafeTensors;
use transmomo::pipeline::{Options, Units};
use transmomo::Model;

static WEIGHTS: &[u8] = include_bytes!("../../fixtures/small_f32.safetensors");
static CASES: &[u8] = include_bytes!("../../fixtures/small_f32_cases.safetensors");

// Link the C runtime for `_start` and mem* (a no_std binary brings no libc of its own).
#[link(name = "c")]
extern "C" {
    fn getenv(name: *const core::ffi::c_char) -> *const core::ffi::c_char;
}

/// `TRANSMOMO_EXPECT_ISA`, the ISA `tools/test.sh` read from /proc/cpuinfo as this CPU's
/// best: without std, run-time detection must find it too.
fn expected_isa() -> Option<&'static [u8]> {
    // SAFETY: a NUL-terminated name; getenv returns NULL or a NUL-terminated string that
    // lives as long as the environment, which this program never changes.
    unsafe {
        let p = getenv(c"TRANSMOMO_EXPECT_ISA".as_ptr());
        (!p.is_null()).then(|| core::ffi::CStr::from_ptr(p).to_bytes())
    }
}

/// Never called with `panic = "abort"`; the prebuilt `core` still names it.
#[no_mangle]
pub extern "C" fn rust_eh_personality() {}

#[panic_handler]
fn panic(_: &core::panic::PanicInfo) -> ! {
    loop {}
}

fn read(st: &SafeTensors<'_>, name: &str, out: &mut [f32]) -> Option<usize> {
    let t = st.tensor(name).ok()??;
    let n = t.numel();
    t.read_f32(out.get_mut(..n)?).ok()?;
    Some(n)
}

fn check() -> Option<()> {
    let mut store = [0f32; 200_000];
    let n = transmomo::model::storage_len(WEIGHTS).ok()?;
    let model = Model::load(WEIGHTS, store.get_mut(..n)?).ok()?;
    // Built with AVX2 target features (CI's second build), the SIMD path must be selected
    // at compile time, without std's runtime detection.
    if cfg!(all(
        target_feature = "avx2",
        target_feature = "fma",
        target_feature = "f16c"
    )) && model.isa() == transmomo::kernels::Isa::GENERIC
    {
        return None;
    }
    if expected_isa().is_some_and(|e| e != model.isa().name().as_bytes()) {
        return None;
    }
    let cases = SafeTensors::parse(CASES).ok()?;
    let (mut src, mut tgt, mut want, mut out) =
        ([0f32; 1920], [0f32; 1440], [0f32; 1920], [0f32; 1920]);
    let ns = read(&cases, "p_units_target_src", &mut src)?;
    let nt = read(&cases, "p_units_target_tgt", &mut tgt)?;
    read(&cases, "p_units_target_out", &mut want)?;
    let opts = Options {
        source_height: 720.0,
        target_height: 1080.0,
        units: Units::Target,
        ..Options::default()
    };
    let mut ws = [0f32; 60_000];
    let need = model.pipeline().pipeline_workspace_len(ns / 30, nt / 30, &opts).ok()?;
    model
        .pipeline().retarget_pixels(
            &src[..ns],
            ns / 30,
            &tgt[..nt],
            nt / 30,
            &opts,
            &mut out[..ns],
            ws.get_mut(..need)?,
        )
        .ok()?;
    out[..ns]
        .iter()
        .zip(&want[..ns])
        .all(|(a, b)| (a - b).abs() < 1e-2)
        .then_some(())
}

#[no_mangle]
pub extern "C" fn main(_argc: i32, _argv: *const *const u8) -> i32 {
    match check() {
        Some(()) => 0,
        None => 1,
    }
}
