//! `ridx._ridx`: the Python extension of ridx (the package `ridx` in
//! `python/ridx/` re-exports it with its types and documentation).
//!
//! Every function here wraps the Rust API: the JSON shapes are the CLI's
//! (`ridx_cli`), the work is the library's. The only `unsafe` is in
//! `bulk.rs`, each block with why it is sound.
#![deny(unsafe_op_in_unsafe_fn)]

use pyo3::prelude::*;

mod bulk;
mod codec;
mod errors;
mod evaluation;
mod json;
mod receiving;

#[pymodule]
fn _ridx(m: &Bound<'_, PyModule>) -> PyResult<()> {
    errors::register(m)?;
    codec::register(m)?;
    bulk::register(m)?;
    receiving::register(m)?;
    evaluation::register(m)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
