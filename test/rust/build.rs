// Links the Fastpow runtime (libfastpow_runtime.a) the tests compare the
// compiled loops with, from FASTPOW_RUNTIME_DIR.
fn main() {
    println!("cargo:rerun-if-env-changed=FASTPOW_RUNTIME_DIR");
    if let Ok(dir) = std::env::var("FASTPOW_RUNTIME_DIR") {
        println!("cargo:rustc-link-search=native={dir}");
        println!("cargo:rustc-link-lib=static=fastpow_runtime");
        println!("cargo:rustc-cfg=fastpow_runtime");
    }
    println!("cargo::rustc-check-cfg=cfg(fastpow_runtime)");
}
