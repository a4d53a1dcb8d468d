//! Specular loops as a Rust renderer writes them: `f32::powf` on clamped
//! bases, with a run-time, a per-material and a constant exponent. Built
//! with the Fastpow plugin (README.md), each loop's `powf` is replaced by
//! the sequence and the loop vectorized; without it, each is a libm call.
//! The functions are `#[no_mangle] extern "C"` so that the benchmark can
//! call two builds of them side by side.

/// `out[i] = clamp(x[i], 0, 1)^s`, the exponent known at run time.
#[no_mangle]
pub extern "C" fn fastpow_example_row(out: *mut f32, x: *const f32, s: f32, n: usize) {
    let (out, x) = unsafe { (std::slice::from_raw_parts_mut(out, n), std::slice::from_raw_parts(x, n)) };
    row(out, x, s);
}

/// `out[i] = clamp(x[i], 0, 1)^s[i]`: an exponent per element (per material).
#[no_mangle]
pub extern "C" fn fastpow_example_row_per_element(out: *mut f32, x: *const f32, s: *const f32, n: usize) {
    let (out, x, s) = unsafe {
        (std::slice::from_raw_parts_mut(out, n), std::slice::from_raw_parts(x, n), std::slice::from_raw_parts(s, n))
    };
    row_per_element(out, x, s);
}

/// `out[i] = clamp(x[i], 0, 1)^10.5`.
#[no_mangle]
pub extern "C" fn fastpow_example_row_const(out: *mut f32, x: *const f32, n: usize) {
    let (out, x) = unsafe { (std::slice::from_raw_parts_mut(out, n), std::slice::from_raw_parts(x, n)) };
    row_const(out, x);
}

pub fn row(out: &mut [f32], x: &[f32], s: f32) {
    for (o, &v) in out.iter_mut().zip(x) {
        *o = v.clamp(0.0, 1.0).powf(s);
    }
}

pub fn row_per_element(out: &mut [f32], x: &[f32], s: &[f32]) {
    for ((o, &v), &e) in out.iter_mut().zip(x).zip(s) {
        *o = v.max(0.0).min(1.0).powf(e);
    }
}

pub fn row_const(out: &mut [f32], x: &[f32]) {
    for (o, &v) in out.iter_mut().zip(x) {
        *o = v.clamp(0.0, 1.0).powf(10.5);
    }
}
