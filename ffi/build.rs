//! Tells the C test (`tests/c_api.rs`) which target it is built for, so the
//! `cc` crate picks the matching C compiler. Nothing is compiled here.
fn main() {
    for var in ["TARGET", "HOST"] {
        if let Ok(value) = std::env::var(var) {
            println!("cargo:rustc-env=RIDX_FFI_{var}={value}");
        }
    }
    println!("cargo:rerun-if-changed=build.rs");
}
