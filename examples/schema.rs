//! `cargo run --example schema [-- --check]` (or `cargo xtask schema`): writes
//! `www/js/schema.js` from the Rust schema; `--check` only compares.

#[cfg(not(target_arch = "wasm32"))]
fn main() -> std::process::ExitCode {
    use projectile_widget::codegen::{schema_module, SCHEMA_PATH};
    use std::process::ExitCode;
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(SCHEMA_PATH);
    let text = schema_module();
    if std::env::args().any(|a| a == "--check") {
        let current = std::fs::read_to_string(&path).unwrap_or_default();
        if current == text {
            println!("{SCHEMA_PATH} is up to date");
            return ExitCode::SUCCESS;
        }
        eprintln!("{SCHEMA_PATH} is stale: run `cargo xtask schema`");
        return ExitCode::FAILURE;
    }
    match std::fs::write(&path, text) {
        Ok(()) => {
            println!("wrote {}", path.display());
            ExitCode::SUCCESS
        }
        Err(e) => {
            eprintln!("error: cannot write {}: {e}", path.display());
            ExitCode::FAILURE
        }
    }
}

#[cfg(target_arch = "wasm32")]
fn main() {}
