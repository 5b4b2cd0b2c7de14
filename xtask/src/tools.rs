//! Checks for the external tools the tasks need, installing them when missing.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::atomic::{AtomicBool, Ordering};

use crate::util::{self, Result};

pub const WASM_TARGET: &str = "wasm32-unknown-unknown";
const CHROMIUM: &str = "/usr/bin/chromium";
const CHROMEDRIVER: &str = "/usr/bin/chromedriver";

/// Installs the wasm32 rustup target if it is not installed yet.
pub fn ensure_wasm_target() -> Result<()> {
    let installed = util::output(Command::new("rustup").args(["target", "list", "--installed"]));
    match installed {
        Some(list) if list.lines().any(|l| l.trim() == WASM_TARGET) => Ok(()),
        Some(_) => util::run(Command::new("rustup").args(["target", "add", WASM_TARGET])),
        None => {
            println!(
                "note: `rustup` not available; assuming the {WASM_TARGET} target is installed"
            );
            Ok(())
        }
    }
}

/// The version of the `wasm-bindgen` crate recorded in `Cargo.lock`.
pub fn locked_wasm_bindgen_version() -> Result<String> {
    let path = util::root().join("Cargo.lock");
    let lock = std::fs::read_to_string(&path)
        .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    parse_lock_version(&lock, "wasm-bindgen")
        .ok_or_else(|| format!("no `wasm-bindgen` package in {}", path.display()).into())
}

/// Finds `version = "..."` of the `[[package]]` entry called `name`.
fn parse_lock_version(lock: &str, name: &str) -> Option<String> {
    let wanted = format!("name = \"{name}\"");
    lock.split("[[package]]").find_map(|block| {
        let mut lines = block.lines().map(str::trim);
        if !lines.clone().any(|l| l == wanted) {
            return None;
        }
        lines.find_map(|l| {
            l.strip_prefix("version = \"")
                .and_then(|v| v.strip_suffix('"'))
                .map(str::to_owned)
        })
    })
}

/// Makes sure `wasm-bindgen` and `wasm-bindgen-test-runner` match the
/// `wasm-bindgen` version in `Cargo.lock`, installing them otherwise.
pub fn ensure_wasm_bindgen_cli() -> Result<()> {
    let version = locked_wasm_bindgen_version()?;
    let matches = |program: &str| {
        util::output(Command::new(program).arg("--version"))
            .is_some_and(|out| out.split_whitespace().nth(1) == Some(version.as_str()))
    };
    if matches("wasm-bindgen") && matches("wasm-bindgen-test-runner") {
        return Ok(());
    }
    println!("Installing wasm-bindgen-cli {version} (matches Cargo.lock; takes a few minutes)");
    util::run(util::cargo().args(["install", "wasm-bindgen-cli", "--version", &version]))?;
    if !matches("wasm-bindgen") {
        return Err(format!(
            "wasm-bindgen {version} was installed but `wasm-bindgen --version` does not \
             report it; is ~/.cargo/bin on PATH?"
        )
        .into());
    }
    Ok(())
}

static APT_UPDATED: AtomicBool = AtomicBool::new(false);

/// `apt-get install -y <packages>` (after one `apt-get update`), using sudo
/// when not running as root.
pub fn apt_install(packages: &[&str]) -> Result<()> {
    let is_root = util::output(Command::new("id").arg("-u")).is_some_and(|u| u.trim() == "0");
    let apt = |args: &[&str]| {
        let mut cmd = if is_root {
            Command::new("apt-get")
        } else {
            let mut sudo = Command::new("sudo");
            sudo.arg("apt-get");
            sudo
        };
        cmd.args(args).env("DEBIAN_FRONTEND", "noninteractive");
        cmd
    };
    if !APT_UPDATED.swap(true, Ordering::SeqCst) {
        util::run(&mut apt(&["update"]))?;
    }
    util::run(apt(&["install", "-y"]).args(packages))
}

/// Paths of the browser and driver used by the browser and e2e tests.
pub struct Browser {
    pub chromium: PathBuf,
    pub chromedriver: PathBuf,
}

/// Installs Debian's chromium and chromedriver if either is missing.
pub fn ensure_chromium() -> Result<Browser> {
    let browser = Browser {
        chromium: CHROMIUM.into(),
        chromedriver: CHROMEDRIVER.into(),
    };
    if !browser.chromium.exists() || !browser.chromedriver.exists() {
        println!("{CHROMIUM} or {CHROMEDRIVER} missing; installing with apt");
        apt_install(&["chromium", "chromium-driver"])?;
        for path in [&browser.chromium, &browser.chromedriver] {
            if !path.exists() {
                return Err(format!("{} still missing after apt install", path.display()).into());
            }
        }
    }
    Ok(browser)
}

/// A `wasm-opt` command, from npm's `binaryen` pinned in `xtask/npm/package.json`
/// (installed there with `npm ci` when missing), or `None` if npm cannot
/// provide it; optimisation is then skipped. Debian's binaryen (wasm-opt 108)
/// is not used: it accepts current wasm-bindgen output but breaks its externref
/// table, and the page then fails in `WebAssembly.Table.set()` at start-up.
pub fn wasm_opt() -> Option<Command> {
    let script = npm_tool("node_modules/binaryen/bin/wasm-opt")?;
    let mut cmd = Command::new("node");
    cmd.arg(script);
    Some(cmd)
}

/// `node xtask/npm/SCRIPT`, a build script on the pinned esbuild, or `None`
/// (dist/ then stays unbundled and unminified) if npm cannot provide esbuild:
/// `bundle.mjs` (the self-contained builds: dist/standalone/, the offline
/// page), `pack.mjs` (the page and widget.js as one module each), `minify.mjs`
/// (every JS and CSS file, one by one).
pub fn esbuild_script(script: &str) -> Option<Command> {
    npm_tool("node_modules/esbuild/package.json")?;
    let mut cmd = Command::new("node");
    cmd.arg(util::root().join("xtask/npm").join(script));
    Some(cmd)
}

/// The packages pinned in `xtask/npm/package.json`: `npm ci` runs when one is missing.
const BUILD_PACKAGES: &[&str] = &["binaryen", "esbuild", "fflate"];

/// A file of the build tools pinned in `xtask/npm`, installed with `npm ci`
/// when it or one of [`BUILD_PACKAGES`] is missing; `None` if npm cannot install them.
fn npm_tool(rel: &str) -> Option<std::path::PathBuf> {
    let dir = util::root().join("xtask/npm");
    let file = dir.join(rel);
    let packages = dir.join("node_modules");
    if !file.is_file() || BUILD_PACKAGES.iter().any(|p| !packages.join(p).is_dir()) {
        println!(
            "installing the build tools ({}) with npm in {}",
            BUILD_PACKAGES.join(", "),
            dir.display()
        );
        let mut npm = Command::new("npm");
        npm.args(["ci", "--no-audit", "--no-fund"])
            .current_dir(&dir);
        if let Err(err) = util::run(&mut npm) {
            println!("note: could not install the build tools ({err})");
            return None;
        }
    }
    file.is_file().then_some(file)
}

/// The packages `ensure_node_modules` checks for: the browser driver and the H5P player.
const E2E_PACKAGES: &[&str] = &["playwright-core", "h5p-standalone", "axe-core", "ajv"];

/// Runs `npm install --ignore-scripts` in `dir` unless every one of `E2E_PACKAGES` is in
/// its `node_modules`. No install script is needed, and h5p-standalone's preinstall
/// (`npx only-allow yarn`) would refuse npm.
pub fn ensure_node_modules(dir: &Path) -> Result<()> {
    let missing = || {
        E2E_PACKAGES
            .iter()
            .copied()
            .filter(|p| !dir.join("node_modules").join(p).is_dir())
            .collect::<Vec<_>>()
    };
    if missing().is_empty() {
        return Ok(());
    }
    let mut cmd = Command::new("npm");
    cmd.args(["install", "--ignore-scripts", "--no-audit", "--no-fund"])
        .current_dir(dir);
    util::run(&mut cmd)?;
    let still = missing();
    if !still.is_empty() {
        return Err(format!(
            "{}/node_modules lacks {} after npm install; are they listed in package.json?",
            dir.display(),
            still.join(", ")
        )
        .into());
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::parse_lock_version;

    #[test]
    fn finds_exact_package_version() {
        let lock = r#"
[[package]]
name = "wasm-bindgen-macro"
version = "9.9.9"

[[package]]
name = "wasm-bindgen"
version = "0.2.130"
source = "registry+https://github.com/rust-lang/crates.io-index"
"#;
        assert_eq!(
            parse_lock_version(lock, "wasm-bindgen").as_deref(),
            Some("0.2.130")
        );
        assert_eq!(parse_lock_version(lock, "serde"), None);
    }
}
