//! The crate's loops, built with the plugin, against the Fastpow runtime
//! bit for bit: where the guard holds (a base not NaN, 0 < s < 65536) the
//! runtime's `fastpowf_fmul`, elsewhere libm's `powf`, which the guard calls.
//! Only meaningful with the plugin loaded (README.md); without the runtime
//! (FASTPOW_RUNTIME_DIR unset) there is nothing to compare with.
#![cfg(fastpow_runtime)]

use fastpow_example::{row, row_const, row_per_element};

extern "C" {
    fn fastpowf_fmul(base: f32, s: f32) -> f32;
    fn powf(x: f32, y: f32) -> f32;
}

/// The references through pointers the optimizer cannot see through, so
/// that the plugin does not replace the test's own calls.
fn reference(x: f32, s: f32) -> f32 {
    let fmul: unsafe extern "C" fn(f32, f32) -> f32 = std::hint::black_box(fastpowf_fmul);
    let libm: unsafe extern "C" fn(f32, f32) -> f32 = std::hint::black_box(powf);
    unsafe {
        if !x.is_nan() && s > 0.0 && s < 65536.0 {
            fmul(x, s)
        } else {
            libm(x, s)
        }
    }
}

struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u32 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545F4914F6CDD1D) >> 32) as u32
    }
}

const N: usize = 1_000_003;

fn inputs() -> (Vec<f32>, Vec<f32>) {
    let mut r = Rng(0x9E3779B97F4A7C15);
    let x = (0..N)
        .map(|i| match i % 64 {
            0 => f32::NAN,
            1 => -0.0,
            2 => 1.0,
            _ => (r.next() % 1_400_001) as f32 / 1e6 - 0.2, // [-0.2, 1.2]
        })
        .collect();
    let s = (0..N)
        .map(|i| match i % 16 {
            0 => 0.0,
            1 => 70000.0,
            _ => (r.next() % 25600) as f32 / 100.0,
        })
        .collect();
    (x, s)
}

fn check(name: &str, got: &[f32], want: impl Fn(usize) -> f32) -> usize {
    let mut bad = 0;
    for (i, &g) in got.iter().enumerate() {
        let w = want(i);
        if g.to_bits() != w.to_bits() {
            bad += 1;
            if bad <= 10 {
                println!("MISMATCH {name}[{i}]: got {g:e} ({:#x}) want {w:e} ({:#x})", g.to_bits(), w.to_bits());
            }
        }
    }
    bad
}

#[test]
fn loops_give_the_runtimes_bits() {
    let (x, s) = inputs();
    let mut out = vec![0.0f32; N];
    let mut bad = 0;
    for shininess in [23.7f32, 1.0, 0.5, 200.0, 0.0] {
        row(&mut out, &x, shininess);
        bad += check("row", &out, |i| reference(x[i].clamp(0.0, 1.0), shininess));
    }
    row_per_element(&mut out, &x, &s);
    bad += check("row_per_element", &out, |i| reference(x[i].max(0.0).min(1.0), s[i]));
    row_const(&mut out, &x);
    bad += check("row_const", &out, |i| reference(x[i].clamp(0.0, 1.0), 10.5));
    println!("rust: {} results checked against the runtime, {bad} mismatches", 7 * N);
    assert_eq!(bad, 0);
}
