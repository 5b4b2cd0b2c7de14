//! The crate's layers (ARCHITECTURE.md, "Layers"): no module of `src/` uses one
//! above it. Reads every `crate::` path of every file in `src/` (code only:
//! comments and `#[cfg(test)]` items are left out) and checks it against
//! [`LAYERS`].

#![cfg(not(target_arch = "wasm32"))]

use std::path::{Path, PathBuf};

/// The top-level modules, from the bottom: each may use only those before it.
const LAYERS: &[&str] = &[
    "math", "digits", "schema", "physics", "presets", "solution", "probe", "export", "lab",
    "chart", "widget", "codegen", "web",
];

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    for entry in std::fs::read_dir(dir).unwrap() {
        let path = entry.unwrap().path();
        if path.is_dir() {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// The source without comment lines, trailing `//` comments and the items
/// under `#[cfg(test)]` (a line, or a block up to its closing brace).
fn code_of(source: &str) -> String {
    let mut out = String::new();
    let mut lines = source.lines();
    while let Some(line) = lines.next() {
        let trimmed = line.trim_start();
        if trimmed.starts_with("#[cfg(test)]") {
            // Skip the next item: up to the brace that closes its first block,
            // or its first line ending in `;`.
            let (mut depth, mut opened) = (0i32, false);
            for item in lines.by_ref() {
                let code = strip_comment(item);
                depth += code.matches('{').count() as i32 - code.matches('}').count() as i32;
                opened |= code.contains('{');
                if (opened && depth <= 0) || (!opened && code.trim_end().ends_with(';')) {
                    break;
                }
            }
            continue;
        }
        out.push_str(strip_comment(line));
        out.push('\n');
    }
    out
}

fn strip_comment(line: &str) -> &str {
    // A `//` inside a string literal ("http://") is cut too; `crate::` paths are
    // not in strings.
    line.find("//").map_or(line, |i| &line[..i])
}

/// The first module of every `crate::` path in `code`, with `use crate::{a, b::c}`
/// giving `a` and `b`.
fn crate_paths(code: &str) -> Vec<String> {
    let ident = |s: &str| -> String {
        s.trim_start()
            .chars()
            .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
            .collect()
    };
    let mut out = Vec::new();
    for (at, _) in code.match_indices("crate::") {
        let before = code[..at].chars().next_back();
        if before.is_some_and(|c| c.is_ascii_alphanumeric() || c == '_') {
            continue; // `projectile_widget_crate::`, not ours
        }
        let rest = &code[at + "crate::".len()..];
        if let Some(group) = rest.strip_prefix('{') {
            // The top-level items of the group, up to its closing brace.
            let (mut depth, mut item) = (0, String::new());
            for c in group.chars() {
                match c {
                    '{' => depth += 1,
                    '}' if depth == 0 => break,
                    '}' => depth -= 1,
                    ',' if depth == 0 => {
                        out.push(ident(&item));
                        item.clear();
                        continue;
                    }
                    _ => {}
                }
                if depth == 0 {
                    item.push(c);
                }
            }
            out.push(ident(&item));
        } else {
            out.push(ident(rest));
        }
    }
    out.retain(|m| !m.is_empty());
    out
}

/// The top-level module a file of `src/` belongs to (`None`: lib.rs).
fn module_of(src: &Path, file: &Path) -> Option<String> {
    let rel = file.strip_prefix(src).unwrap();
    let first = rel.components().next()?.as_os_str().to_str()?.to_string();
    match first.strip_suffix(".rs") {
        Some("lib") => None,
        Some(name) => Some(name.to_string()),
        None => Some(first),
    }
}

#[test]
fn no_module_uses_one_above_it() {
    let src = Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files = Vec::new();
    rust_files(&src, &mut files);
    files.sort();
    let rank = |m: &str| LAYERS.iter().position(|l| *l == m);
    let mut violations = Vec::new();
    let mut edges = std::collections::BTreeSet::new();
    for file in &files {
        let Some(module) = module_of(&src, file) else {
            continue;
        };
        let Some(own) = rank(&module) else {
            violations.push(format!(
                "{}: module `{module}` has no place in LAYERS (tests/layers.rs, ARCHITECTURE.md)",
                file.display()
            ));
            continue;
        };
        let code = code_of(&std::fs::read_to_string(file).unwrap());
        for used in crate_paths(&code) {
            if used == module || used == "self" {
                continue;
            }
            match rank(&used) {
                Some(r) if r < own => {
                    edges.insert(format!("{module} -> {used}"));
                }
                _ => violations.push(format!(
                    "{}: `{module}` uses `crate::{used}`, which is not below it",
                    file.display()
                )),
            }
        }
    }
    assert!(violations.is_empty(), "{}", violations.join("\n"));
    // The reader sees the imports that are there.
    for edge in [
        "physics -> schema",
        "chart -> physics",
        "presets -> physics",
    ] {
        assert!(edges.contains(edge), "{edge} not found in {edges:?}");
    }
}

#[test]
fn the_schema_uses_nothing_of_the_crate() {
    let file = Path::new(env!("CARGO_MANIFEST_DIR")).join("src/schema.rs");
    let code = code_of(&std::fs::read_to_string(file).unwrap());
    assert_eq!(crate_paths(&code), Vec::<String>::new());
}

#[test]
fn the_reader_finds_paths_and_skips_tests_and_comments() {
    let source = "use crate::physics::ball::{Air, Ball};\n\
                  use crate::{chart::{text::Text, Frame}, digits};\n\
                  // use crate::web;\n\
                  fn f(p: crate::schema::Param) -> u8 { p as u8 } // crate::widget\n\
                  #[cfg(test)]\n\
                  use crate::codegen;\n\
                  #[cfg(test)]\n\
                  mod tests {\n    use crate::web;\n    fn g() { if true { } }\n}\n\
                  use crate::export;\n";
    assert_eq!(
        crate_paths(&code_of(source)),
        ["physics", "chart", "digits", "schema", "export"]
    );
}
