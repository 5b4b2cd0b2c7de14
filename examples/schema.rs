//! `cargo run --example schema [-- --check]` (or `cargo xtask schema`): writes
//! `www/js/schema.js` from the Rust schema and `www/js/locales.js` from the
//! catalogs in `www/i18n/`; `--check` only compares.

#[cfg(not(target_arch = "wasm32"))]
fn main() -> std::process::ExitCode {
    use projectile_widget::codegen::{
        locales_module, schema_module, CATALOG_DIR, LOCALES_PATH, SCHEMA_PATH,
    };
    use std::process::ExitCode;
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR"));
    let locales = match locales_module(&root.join(CATALOG_DIR)) {
        Ok(text) => text,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::FAILURE;
        }
    };
    let check = std::env::args().any(|a| a == "--check");
    let mut ok = true;
    for (rel, text) in [(SCHEMA_PATH, schema_module()), (LOCALES_PATH, locales)] {
        let path = root.join(rel);
        if check {
            if std::fs::read_to_string(&path).unwrap_or_default() == text {
                println!("{rel} is up to date");
            } else {
                eprintln!("{rel} is stale: run `cargo xtask schema`");
                ok = false;
            }
        } else if let Err(e) = std::fs::write(&path, text) {
            eprintln!("error: cannot write {}: {e}", path.display());
            ok = false;
        } else {
            println!("wrote {}", path.display());
        }
    }
    if ok {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    }
}

#[cfg(target_arch = "wasm32")]
fn main() {}
