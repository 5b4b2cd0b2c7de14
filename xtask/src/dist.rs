//! `cargo xtask dist`: build the wasm package and assemble `dist/`.

use std::fs;
use std::io::{self, Write};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};

use crate::tools::{self, WASM_TARGET};
use crate::util::{self, Result};

const CRATE: &str = "projectile-widget";
const WASM_FILE: &str = "projectile_widget.wasm";
/// The lab's module (`lab/`: fit(), parseTable(), and the literature's models), a wasm
/// of its own that the page loads on first use, built without the widget's exports (docs/lab.md).
const LAB_CRATE: &str = "projectile-lab";
const LAB_WASM_FILE: &str = "projectile_lab.wasm";
/// The C math functions that `src/math.rs` makes calls of the browser's `Math.NAME` on
/// wasm32 (its `browser_math!` list; a test below compares the two). Their wasm exports
/// are removed before `wasm-opt` (so that it inlines them) and their imports in the glue
/// are bound to `Math.NAME` itself ([`bind_math_directly`]).
const BROWSER_MATH: &[&str] = &["sin", "cos", "tan", "atan", "atan2", "log", "pow"];
/// The passes (measured on the widget's wasm, gzipped, 2026-12-24; docs/performance.md):
/// `-Oz --converge` (repeats until the module stops shrinking: 116,044 -> 115,357 B when
/// it was added); `--low-memory-unused` (rustc's stack is the first MiB of memory, so no
/// pointer plus offset lands in its lowest KiB: load and store offsets fold, -1,362 B).
/// `--flatten --rereloop -Oz` after them was -213 B on branch wasm-size alone and +91 B
/// on the merged main (137,875 against 137,784 B for the page): not kept.
const WASM_OPT_PASSES: &[&str] = &["--low-memory-unused", "-Oz", "--converge"];
const WASM_OPT_FEATURES: &[&str] = &[
    "--enable-bulk-memory",
    "--enable-nontrapping-float-to-int",
    "--enable-sign-ext",
    "--enable-mutable-globals",
    // rustc >= 1.82 enables these two for wasm32 by default.
    "--enable-reference-types",
    "--enable-multivalue",
];

/// Scripts in `xtask/npm` that package dist/standalone/ for course platforms:
/// the H5P content type and the npm module (each run with dist/ as argument).
const PACKAGERS: &[&str] = &["h5p.mjs", "npm-package.mjs"];

/// The `dist/` directory in the workspace root.
pub fn dist_dir() -> PathBuf {
    util::root().join("dist")
}

/// The static page sources: `www/`, or `$XTASK_WWW_DIR` if set (handy for
/// trying the pipeline with a throwaway page).
fn www_dir() -> PathBuf {
    std::env::var_os("XTASK_WWW_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| util::root().join("www"))
}

fn target_dir() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| util::root().join("target"))
}

/// Builds everything into `dist/` and prints the file sizes.
pub fn dist() -> Result<()> {
    tools::ensure_wasm_target()?;
    tools::ensure_wasm_bindgen_cli()?;

    // The widget's module, and the lab's: a build of its own (so that the widget's feature
    // `page` is not unified into it), bound and optimised like the widget's.
    let modules = [(CRATE, WASM_FILE), (LAB_CRATE, LAB_WASM_FILE)];
    for (krate, _) in modules {
        util::run(util::cargo().args([
            "build",
            "--release",
            "--lib",
            "--target",
            WASM_TARGET,
            "-p",
            krate,
        ]))?;
    }

    let dist = dist_dir();
    if dist.exists() {
        fs::remove_dir_all(&dist).map_err(|e| format!("cannot clear {}: {e}", dist.display()))?;
    }
    let pkg = dist.join("pkg");
    fs::create_dir_all(&pkg)?;

    for (_, file) in modules {
        let wasm = target_dir().join(WASM_TARGET).join("release").join(file);
        util::run(
            Command::new("wasm-bindgen")
                .args(["--target", "web", "--no-typescript", "--out-dir"])
                .arg(&pkg)
                .arg(&wasm),
        )?;
        let stem = file.trim_end_matches(".wasm");
        bind_math_directly(&pkg.join(format!("{stem}.js")))?;
        optimize(&pkg.join(format!("{stem}_bg.wasm")))?;
    }

    let www = www_dir();
    if www.is_dir() {
        copy_dir(&www, &dist).map_err(|e| format!("copying {}: {e}", www.display()))?;
        let scripts = ["bundle.mjs", "pack.mjs", "minify.mjs"].map(tools::esbuild_script);
        match scripts {
            [Some(mut bundle), Some(mut pack), Some(mut minify)] => {
                // In this order: the self-contained builds from the single modules, then
                // the page's bundles (index.html loads js/page.js), then the minifier.
                util::run(bundle.arg(&dist))?;
                util::run(pack.arg(&dist))?;
                util::run(minify.arg(&dist))?;
                // The course-platform packages, made from dist/standalone/.
                for script in PACKAGERS {
                    let path = util::root().join("xtask/npm").join(script);
                    if path.is_file() {
                        util::run(Command::new("node").arg(&path).arg(&dist))?;
                    }
                }
            }
            _ => println!(
                "warning: esbuild unavailable; dist/ is not minified and has no self-contained builds"
            ),
        }
    } else {
        println!(
            "note: {} does not exist; dist/ holds only pkg/",
            www.display()
        );
    }

    precompress(&dist)?;
    print_sizes(&dist)?;
    println!("dist ready: {}", dist.display());
    Ok(())
}

/// Binds each import of the glue `js` that only calls `Math.NAME` ([`BROWSER_MATH`]) to
/// `Math.NAME` itself: wasm-bindgen writes `__wbg_sin_…: function(arg0) { const ret =
/// Math.sin(arg0); return ret; }`, which V8 calls as any JS function; imported as
/// `Math.sin`, V8 calls its own sin from the wasm without entering JS. Prints how many.
fn bind_math_directly(js: &Path) -> Result<()> {
    let glue = fs::read_to_string(js).map_err(|e| format!("reading {}: {e}", js.display()))?;
    let (out, bound) = direct_math(&glue);
    if bound > 0 {
        fs::write(js, out)?;
    }
    println!("{}: {bound} imports bound to Math directly", js.display());
    Ok(())
}

/// [`bind_math_directly`]'s rewrite of the glue's text, and how many imports it bound.
/// A wrapper is four lines: `KEY: function(ARGS) {`, `const ret = Math.NAME(ARGS);`,
/// `return ret;`, `}` or `},`; anything else is kept as it is.
fn direct_math(glue: &str) -> (String, usize) {
    let lines: Vec<&str> = glue.split_inclusive('\n').collect();
    let (mut out, mut bound, mut i) = (String::with_capacity(glue.len()), 0, 0);
    while i < lines.len() {
        if let Some(line) = lines.get(i..i + 4).and_then(math_wrapper) {
            out.push_str(&line);
            bound += 1;
            i += 4;
        } else {
            out.push_str(lines[i]);
            i += 1;
        }
    }
    (out, bound)
}

/// The one line that replaces four lines of a `Math.NAME` wrapper, if they are one.
fn math_wrapper(lines: &[&str]) -> Option<String> {
    let [head, call, ret, close] = lines else {
        return None;
    };
    let (key, args) = head
        .trim_end()
        .strip_suffix(") {")?
        .split_once(": function(")?;
    let name = call.trim().strip_prefix("const ret = Math.")?;
    let name = name.strip_suffix(&format!("({args});"))?;
    let comma = match close.trim() {
        "}," => ",",
        "}" => "",
        _ => return None,
    };
    (BROWSER_MATH.contains(&name) && ret.trim() == "return ret;")
        .then(|| format!("{key}: Math.{name}{comma}\n"))
}

/// Runs `wasm-opt` with [`WASM_OPT_PASSES`] in place if wasm-opt is available, without
/// the producers section, after removing the exports of [`BROWSER_MATH`]. A wasm-opt failure keeps the unoptimised file and prints a warning.
fn optimize(wasm: &Path) -> Result<()> {
    let Some(mut cmd) = tools::wasm_opt() else {
        return Ok(());
    };
    let tmp = wasm.with_extension("opt.wasm");
    cmd.arg("--remove-exports")
        .arg(format!(
            "--pass-arg=remove-exports@{}",
            BROWSER_MATH.join(",")
        ))
        .args(WASM_OPT_PASSES)
        .arg("--strip-producers")
        .args(WASM_OPT_FEATURES)
        .arg(wasm)
        .arg("-o")
        .arg(&tmp);
    let result = util::run(&mut cmd);
    match result {
        Ok(()) => fs::rename(&tmp, wasm)?,
        Err(err) => {
            let _ = fs::remove_file(&tmp);
            println!("warning: {err}; keeping the unoptimised wasm");
        }
    }
    Ok(())
}

/// Writes `FILE.gz` (gzip, level 9) beside each compressible file of `dist` where it is
/// smaller: `cargo xtask serve` sends it to a browser that accepts gzip. Not below `h5p/`
/// and `npm/`, which are packages: their folders hold exactly their files.
fn precompress(dist: &Path) -> Result<()> {
    const TYPES: &[&str] = &[
        "html", "js", "mjs", "css", "wasm", "json", "svg", "csv", "txt",
    ];
    for path in files(dist)? {
        let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("");
        let rel = path.strip_prefix(dist).unwrap_or(&path);
        if !TYPES.contains(&ext) || rel.starts_with("h5p") || rel.starts_with("npm") {
            continue;
        }
        let data = fs::read(&path)?;
        let mut gz = flate2::write::GzEncoder::new(Vec::new(), flate2::Compression::best());
        gz.write_all(&data)?;
        let gz = gz.finish()?;
        if gz.len() < data.len() {
            let mut name = path.into_os_string();
            name.push(".gz");
            fs::write(name, gz)?;
        }
    }
    Ok(())
}

/// Recursively copies the contents of `from` into `to`.
fn copy_dir(from: &Path, to: &Path) -> io::Result<()> {
    fs::create_dir_all(to)?;
    for entry in fs::read_dir(from)? {
        let entry = entry?;
        let dest = to.join(entry.file_name());
        if entry.file_type()?.is_dir() {
            copy_dir(&entry.path(), &dest)?;
        } else {
            fs::copy(entry.path(), &dest)?;
        }
    }
    Ok(())
}

/// All files below `dir`, sorted.
fn files(dir: &Path) -> io::Result<Vec<PathBuf>> {
    let mut out = Vec::new();
    for entry in fs::read_dir(dir)? {
        let path = entry?.path();
        if path.is_dir() {
            out.extend(files(&path)?);
        } else {
            out.push(path);
        }
    }
    out.sort();
    Ok(out)
}

/// Size of `gzip -9 -c path`, or `None` if gzip is unavailable.
fn gzip_size(path: &Path) -> Option<u64> {
    let out = Command::new("gzip")
        .args(["-9", "-c"])
        .arg(path)
        .stderr(Stdio::null())
        .output()
        .ok()?;
    out.status.success().then_some(out.stdout.len() as u64)
}

fn print_sizes(dist: &Path) -> Result<()> {
    const SIZED: &[&str] = &["html", "css", "js", "mjs", "wasm"];
    println!("\n{:<40} {:>10} {:>10}", "file", "bytes", "gzip -9");
    let (mut raw_total, mut gz_total, mut gz_known) = (0, 0, true);
    for path in files(dist)? {
        let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("");
        if !SIZED.contains(&ext) {
            continue;
        }
        let raw = fs::metadata(&path)?.len();
        let gz = gzip_size(&path);
        raw_total += raw;
        match gz {
            Some(n) => gz_total += n,
            None => gz_known = false,
        }
        let name = path.strip_prefix(dist).unwrap_or(&path).display();
        println!("{:<40} {:>10} {:>10}", name.to_string(), raw, fmt_opt(gz));
    }
    let gz_total = gz_known.then_some(gz_total);
    println!(
        "{:<40} {:>10} {:>10}\n",
        "total",
        raw_total,
        fmt_opt(gz_total)
    );
    if let Some(page) = page_size(dist)? {
        println!(
            "{:<40} {:>10} {:>10}   (index.html, {})\n",
            "default English page",
            page.bytes,
            fmt_opt(page.gzipped),
            page.files.join(", ")
        );
    }
    Ok(())
}

/// What the default English page loads: `index.html` and [`page_loads`].
pub struct PageSize {
    /// The files besides index.html, as its head names them.
    pub files: Vec<String>,
    /// Their bytes, index.html included.
    pub bytes: u64,
    /// Gzipped (`gzip -9`, file by file), if gzip ran.
    pub gzipped: Option<u64>,
}

/// The size of what `dist/index.html` loads (`None` without an index.html).
pub fn page_size(dist: &Path) -> Result<Option<PageSize>> {
    let html = dist.join("index.html");
    let Ok(source) = fs::read_to_string(&html) else {
        return Ok(None);
    };
    let (mut bytes, mut gzipped) = (fs::metadata(&html)?.len(), gzip_size(&html));
    let files = page_loads(&source);
    for rel in &files {
        let path = dist.join(rel);
        bytes += fs::metadata(&path).map(|m| m.len()).unwrap_or(0);
        gzipped = gzipped.zip(gzip_size(&path)).map(|(a, b)| a + b);
    }
    Ok(Some(PageSize {
        files,
        bytes,
        gzipped,
    }))
}

/// The files `index.html` loads: its stylesheets, preloads and script, in order,
/// once each (an e2e test checks that the page loads exactly these).
fn page_loads(html: &str) -> Vec<String> {
    let mut out: Vec<String> = Vec::new();
    for tag in html
        .split('<')
        .filter(|t| t.starts_with("link ") || t.starts_with("script "))
    {
        let attr = if tag.starts_with("link ") {
            "href=\""
        } else {
            "src=\""
        };
        let Some(start) = tag.find(attr).map(|i| i + attr.len()) else {
            continue;
        };
        let Some(len) = tag[start..].find('"') else {
            continue;
        };
        let url = &tag[start..start + len];
        if !url.contains(':') && !out.iter().any(|u| u == url) {
            out.push(url.to_owned());
        }
    }
    out
}

fn fmt_opt(n: Option<u64>) -> String {
    n.map_or_else(|| "n/a".to_owned(), |n| n.to_string())
}

#[cfg(test)]
mod tests {
    /// A `.gz` beside each compressible file where it is smaller, none in the packages.
    #[test]
    fn precompress_writes_gz_beside_the_files() {
        let dir = std::env::temp_dir().join(format!("xtask-gz-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        let js = "export const x = 1;\n".repeat(100);
        for rel in ["a.js", "pkg/b.wasm", "h5p/c.js", "npm/d.js", "e.png"] {
            let path = dir.join(rel);
            std::fs::create_dir_all(path.parent().unwrap()).unwrap();
            std::fs::write(path, &js).unwrap();
        }
        std::fs::write(dir.join("tiny.css"), "a{}").unwrap();
        super::precompress(&dir).unwrap();
        let mut gz: Vec<String> = super::files(&dir)
            .unwrap()
            .iter()
            .map(|p| p.strip_prefix(&dir).unwrap().display().to_string())
            .filter(|p| p.ends_with(".gz"))
            .collect();
        gz.sort();
        assert_eq!(gz, ["a.js.gz", "pkg/b.wasm.gz"]);
        let mut text = String::new();
        std::io::Read::read_to_string(
            &mut flate2::read::GzDecoder::new(std::fs::File::open(dir.join("a.js.gz")).unwrap()),
            &mut text,
        )
        .unwrap();
        assert_eq!(text, js);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn the_page_loads_what_its_head_names() {
        let html = r#"<link rel="icon" href="data:,"><link rel="stylesheet" href="style.css">
<link rel="modulepreload" href="js/page.js"><link rel="preload" href="pkg/a.wasm" as="fetch">
<script type="module" src="js/page.js"></script>"#;
        assert_eq!(
            super::page_loads(html),
            ["style.css", "js/page.js", "pkg/a.wasm"]
        );
    }

    /// BROWSER_MATH is the list of `browser_math!` in src/math.rs, in its order.
    #[test]
    fn browser_math_lists_src_math() {
        let src = std::fs::read_to_string(crate::util::root().join("src/math.rs")).unwrap();
        let (_, list) = src.split_once("browser_math! {\n").unwrap();
        let (list, _) = list.split_once('}').unwrap();
        let names: Vec<&str> = list
            .lines()
            .filter_map(|l| l.trim().split_once('(').map(|(name, _)| name))
            .collect();
        assert_eq!(names, super::BROWSER_MATH);
    }

    /// The Math wrappers become `Math.NAME`; any other import is kept as it is.
    #[test]
    fn math_imports_are_bound_directly() {
        let glue = "        __wbg_atan2_8c: function(arg0, arg1) {
            const ret = Math.atan2(arg0, arg1);
            return ret;
        },
        __wbg_beginPath_ab: function(arg0) {
            arg0.beginPath();
        },
        __wbg_random_1: function() {
            const ret = Math.random();
            return ret;
        },
        __wbg_sin_02: function(arg0) {
            const ret = Math.sin(arg0);
            return ret;
        }
";
        let (out, bound) = super::direct_math(glue);
        assert_eq!(bound, 2);
        assert_eq!(
            out,
            "        __wbg_atan2_8c: Math.atan2,
        __wbg_beginPath_ab: function(arg0) {
            arg0.beginPath();
        },
        __wbg_random_1: function() {
            const ret = Math.random();
            return ret;
        },
        __wbg_sin_02: Math.sin
"
        );
    }
}
