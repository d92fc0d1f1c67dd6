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
extern "C" {}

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
    )) && model.isa() == transmomo::kernels::Isa::Generic
    {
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
    let need = model.pipeline_workspace_len(ns / 30, nt / 30, &opts).ok()?;
    model
        .retarget_pixels(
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
