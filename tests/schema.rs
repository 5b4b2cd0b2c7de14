//! The schema is the one source of the parameters' facts: the generated page
//! module, the README's URL table and the tests' launch grid all agree with it.

#![cfg(not(target_arch = "wasm32"))]

mod common;

use projectile_widget::chart::text::catalog_entry;
use projectile_widget::chart::ChartKind;
use projectile_widget::codegen::{
    locales_module, schema_module, CATALOG_DIR, LOCALES_PATH, SCHEMA_PATH,
};
use projectile_widget::schema::{BallParam, Param, Spec, FLAGS};

fn repo_file(path: &str) -> String {
    let full = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(path);
    std::fs::read_to_string(&full).unwrap_or_else(|e| panic!("{}: {e}", full.display()))
}

#[test]
fn the_committed_page_schema_is_current() {
    assert!(
        repo_file(SCHEMA_PATH) == schema_module(),
        "{SCHEMA_PATH} is stale: run `cargo xtask schema` and commit it"
    );
}

#[test]
fn the_committed_list_of_languages_is_current() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(CATALOG_DIR);
    let expected = locales_module(&dir).expect("the catalogs parse");
    assert!(
        repo_file(LOCALES_PATH) == expected,
        "{LOCALES_PATH} is stale (a catalog was added or renamed): run `cargo xtask schema`"
    );
    assert!(expected.contains(r#"code: "en", name: "English""#));
}

/// The cells of the README's URL-parameter table row for `name`.
fn url_row(readme: &str, name: &str) -> Vec<String> {
    let start = format!("| `{name}` |");
    let line = readme
        .lines()
        .find(|l| l.starts_with(&start))
        .unwrap_or_else(|| panic!("README's URL table has no row for {name}"));
    line.trim_matches('|')
        .split('|')
        .map(|c| c.trim().to_string())
        .collect()
}

#[test]
fn the_readme_url_table_agrees_with_the_schema() {
    let readme = repo_file("README.md");
    let launch = Param::ALL.map(|p| (p.spec().name, p.spec().page, p.spec().default));
    let ball = BallParam::ALL.map(|p| (p.spec().name, p.spec().page, p.spec().default));
    for (name, page, default) in launch.into_iter().chain(ball) {
        let row = url_row(&readme, name);
        let range = format!("{} – {}", page.min, page.max);
        assert_eq!(row[2], range, "accepted range of {name}");
        assert_eq!(row[3], default.to_string(), "default of {name}");
    }
    for flag in FLAGS {
        url_row(&readme, flag);
    }
    let charts = url_row(&readme, "charts");
    let names: Vec<&str> = ChartKind::ALL.iter().map(|c| c.name()).collect();
    assert!(
        charts[1].contains(&format!("`{}`", names.join(","))),
        "{charts:?}"
    );
}

#[test]
fn the_test_grid_spans_the_page_ranges() {
    let page = |p: Param| p.spec().page;
    let (v0, k, th, g) = (
        page(Param::V0),
        page(Param::K),
        page(Param::Theta0),
        page(Param::G),
    );
    let lowest = v0.min * k.min.sqrt();
    let highest = v0.max * k.max.sqrt();
    let ratios = common::SPEED_RATIOS;
    assert!(
        ratios[0] <= lowest && *ratios.last().unwrap() >= highest,
        "{lowest} .. {highest}"
    );
    assert_eq!(
        (common::ANGLES[0], *common::ANGLES.last().unwrap()),
        (th.min, th.max)
    );
    assert_eq!(
        (common::GRAVITIES[0], *common::GRAVITIES.last().unwrap()),
        (g.min, g.max)
    );
}

/// Every key a JSON value holds, at any depth (not the items of arrays, nor
/// the coefficients in `working`, which solution.rs abbreviates "alpha1", .., "B3").
fn keys_of(v: &serde_json::Value, out: &mut Vec<String>) {
    if let Some(o) = v.as_object() {
        for (k, child) in o {
            out.push(k.clone());
            if k != "working" {
                keys_of(child, out);
            }
        }
    }
}

#[test]
fn the_solve_schema_in_solution_rs_is_what_solve_returns() {
    use projectile_widget::widget::input::{solve, Value};
    let doc = repo_file("src/solution.rs");
    let ball = |rho: f64| -> Vec<(&str, Value)> {
        vec![
            ("v0", 120.0.into()),
            ("theta0", 45.0.into()),
            ("mass", 0.145.into()),
            ("diameter", 0.074.into()),
            ("cd", 0.34.into()),
            ("rho", rho.into()),
            ("at", Value::List(1, vec![30.0.into()])),
        ]
    };
    for (rho, model) in [(1.225, "drag"), (0.0, "vacuum")] {
        let p = ball(rho);
        let json = serde_json::to_value(solve(&&p[..]).unwrap()).unwrap();
        assert_eq!(json["model"], model);
        let start = doc
            .find(&format!("{{\"model\":\"{model}\""))
            .unwrap_or_else(|| panic!("solution.rs documents model {model}"));
        let block = &doc[start..start + doc[start..].find("```").unwrap()];
        let mut keys = Vec::new();
        keys_of(&json, &mut keys);
        for key in keys {
            assert!(
                block.contains(&format!("\"{key}\"")),
                "solution.rs's {model} schema lacks {key:?}"
            );
        }
    }
}

/// One catalog module of the entries of both: `first`'s object with `more`'s entries added.
fn joined(first: &str, more: &str) -> String {
    let at = more.find("export default").expect("export default");
    let open = at + more[at..].find('{').expect("{");
    let inner = &more[open + 1..more.rfind('}').expect("}")];
    let end = first.rfind('}').expect("}");
    format!("{},{inner}}};\n", first[..end].trim_end())
}

/// Every catalog (`www/i18n/*.js`), by file name, each followed by the words of its
/// language that the page shows on first use (`www/i18n-more/`, the same file name).
fn catalogs() -> Vec<(String, String)> {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(CATALOG_DIR);
    let mut out: Vec<(String, String)> = std::fs::read_dir(&dir)
        .expect("the catalog folder")
        .map(|e| e.expect("a catalog").path())
        .filter(|p| p.extension().is_some_and(|x| x == "js"))
        .map(|p| {
            let name = p.file_name().unwrap().to_string_lossy().into_owned();
            let more = dir.with_file_name("i18n-more").join(&name);
            let more = std::fs::read_to_string(&more)
                .unwrap_or_else(|e| panic!("{}: {e}", more.display()));
            (name, joined(&std::fs::read_to_string(&p).unwrap(), &more))
        })
        .collect();
    out.sort();
    out
}

/// What a new `Param` needs besides its `Spec` (ARCHITECTURE.md, "Adding a
/// parameter"): its words in every catalog (label, spoken label, unit), its
/// place in the kept-flight text, its row in the README's URL table, and its
/// place in both of solve()'s documented `params`.
#[test]
fn every_parameter_has_its_words_its_row_and_its_place_in_solve() {
    let catalogs = catalogs();
    assert!(catalogs.len() >= 5, "{} catalogs", catalogs.len());
    let readme = repo_file("README.md");
    let doc = repo_file("src/solution.rs");
    let documented: Vec<&str> = doc.lines().filter(|l| l.contains("\"params\":{")).collect();
    assert_eq!(
        documented.len(),
        2,
        "solution.rs documents params for both models"
    );
    for p in Param::ALL {
        let Spec { name, unit, .. } = *p.spec();
        for (file, source) in &catalogs {
            let words = [
                format!("param.{name}.label"),
                format!("param.{name}.aria"),
                format!("unit.{unit}"),
                format!("unit.{unit}.words"),
                format!("unit.{unit}.spoken"),
            ];
            for key in words {
                let entry = catalog_entry(source, &key).unwrap_or_default();
                assert!(!entry.trim().is_empty(), "{file} has no words for {key}");
            }
            let slot = format!("{{{name}}}");
            let kept = catalog_entry(source, "kept.item").unwrap_or_default();
            assert!(kept.contains(&slot), "{file}: kept.item lacks {slot}");
            // With no air k is 0 and not shown.
            let vacuum = catalog_entry(source, "kept.item.vacuum").unwrap_or_default();
            assert!(
                p == Param::K || vacuum.contains(&slot),
                "{file}: kept.item.vacuum lacks {slot}"
            );
        }
        assert_eq!(url_row(&readme, name)[0], format!("`{name}`"));
        for line in &documented {
            assert!(
                line.contains(&format!("\"{name}\"")),
                "solution.rs: {line} lacks {name}"
            );
        }
    }
}
