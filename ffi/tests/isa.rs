//! The header's `tm_model_isa()`: "the same choice the Rust crate makes". The C entry point
//! and the crate, on this CPU, name the same kernels.
extern crate transmomo as transmomo_ffi;

use core::ffi::CStr;

#[test]
fn c_isa_is_the_crates_choice() {
    let bytes = std::fs::read(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../fixtures/official_f16.safetensors"
    ))
    .unwrap();
    let mut model = core::ptr::null_mut();
    let mut name: *const core::ffi::c_char = core::ptr::null();
    // SAFETY: valid buffers of the stated lengths; the model is freed once.
    unsafe {
        let s = transmomo_ffi::tm_model_new(
            bytes.as_ptr(),
            bytes.len(),
            core::ptr::null_mut(),
            0,
            &mut model,
        );
        assert_eq!(s as u32, 0);
        assert_eq!(transmomo_ffi::tm_model_isa(model, &mut name) as u32, 0);
        let c = CStr::from_ptr(name).to_str().unwrap();
        assert_eq!(c, tm::kernels::Isa::best().name());
        transmomo_ffi::tm_model_free(model);
    }
}
