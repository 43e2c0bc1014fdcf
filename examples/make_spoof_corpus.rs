//! Writes the spoof corpus, `tests/data/spoof/`: `cargo run --example make_spoof_corpus --features drip,capture`.
//! `tests/trust.rs` checks that the committed files are exactly what this writes.

#[path = "../tests/common/spoof_corpus.rs"]
mod spoof_corpus;

fn main() -> std::io::Result<()> {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/data/spoof");
    std::fs::create_dir_all(&dir)?;
    for (name, bytes) in spoof_corpus::files() {
        if let Some(parent) = dir.join(&name).parent() {
            std::fs::create_dir_all(parent)?;
        }
        std::fs::write(dir.join(&name), &bytes)?;
        println!("{name}: {} bytes", bytes.len());
    }
    Ok(())
}
