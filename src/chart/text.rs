//! The words the charts draw: titles of series, axis labels and value labels,
//! looked up by key in the page's text catalog (`www/i18n/<locale>.js`, keys
//! `chart.*` and `number.decimal`) and filled with named placeholders:
//!
//! ```text
//! "chart.trajectory.apex": "apex H = {h} m"   ->   apex H = 144.3 m
//! ```
//!
//! The page hands the catalog to the wasm `Widget`; natively (figures, tests)
//! [`Text::english`] reads the English catalog itself. A key the catalog lacks
//! is drawn as the key, so a gap is visible rather than silent, and
//! `tests/catalog` checks that every key in [`KEYS`] is present.

use std::collections::HashMap;

/// Every catalog key the charts use.
pub const KEYS: &[&str] = &[
    "number.decimal",
    "chart.rk4",
    "chart.analytic10",
    "chart.axis.x",
    "chart.axis.y",
    "chart.axis.theta",
    "chart.axis.theta0",
    "chart.axis.f",
    "chart.axis.xas",
    "chart.trajectory.apex",
    "chart.trajectory.impact",
    "chart.trajectory.asymptote",
    "chart.trajectory.asymptote_label",
    "chart.trajectory.vacuum",
    "chart.trajectory.compare",
    "chart.trajectory.compare_angle",
    "chart.angle.asymptote",
    "chart.approximation.f",
    "chart.approximation.f2",
    "chart.approximation.f3",
    "chart.approximation.theta1",
    "chart.sweep.exact",
    "chart.sweep.f11",
    "chart.sweep.f12",
    "chart.sweep.f13",
    "chart.sweep.marker",
];

/// A catalog of chart words.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Text {
    entries: HashMap<String, String>,
}

impl Text {
    /// A catalog from `(key, text)` pairs.
    pub fn new(entries: HashMap<String, String>) -> Self {
        Text { entries }
    }

    /// The text of `key`, or the key itself if the catalog lacks it.
    pub fn get<'a>(&'a self, key: &'a str) -> &'a str {
        self.entries.get(key).map_or(key, String::as_str)
    }

    /// The text of `key` with each `{name}` replaced by its value.
    pub fn fill(&self, key: &str, args: &[(&str, &str)]) -> String {
        let mut out = self.get(key).to_string();
        for (name, value) in args {
            out = out.replace(&format!("{{{name}}}"), value);
        }
        out
    }

    /// `x` with `decimals` decimals and the catalog's decimal separator.
    pub fn num(&self, x: f64, decimals: usize) -> String {
        let s = format!("{x:.decimals$}");
        match self.entries.get("number.decimal") {
            Some(sep) if sep != "." => s.replace('.', sep),
            _ => s,
        }
    }

    /// The keys of [`KEYS`] this catalog lacks.
    pub fn missing(&self) -> Vec<&'static str> {
        KEYS.iter()
            .copied()
            .filter(|k| !self.entries.contains_key(*k))
            .collect()
    }

    /// Parses a catalog module: `export default { "key": "text", ... };`
    /// whose object is strict JSON (the catalog files keep to that, checked
    /// by the node unit tests). Only the `chart.*` and `number.*` keys are kept.
    ///
    /// # Errors
    /// A message if the object cannot be found or parsed.
    #[cfg(not(target_arch = "wasm32"))]
    pub fn from_module(source: &str) -> Result<Text, String> {
        let start = source
            .find("export default")
            .and_then(|i| source[i..].find('{').map(|j| i + j))
            .ok_or("no `export default {` in the catalog")?;
        let end = source.rfind('}').ok_or("no closing `}` in the catalog")?;
        let all: HashMap<String, String> =
            serde_json::from_str(&source[start..=end]).map_err(|e| e.to_string())?;
        Ok(Text::new(
            all.into_iter()
                .filter(|(k, _)| k.starts_with("chart.") || k.starts_with("number."))
                .collect(),
        ))
    }

    /// The English catalog, `www/i18n/en.js`, compiled in (native builds only:
    /// the page passes its catalog to the wasm).
    #[cfg(not(target_arch = "wasm32"))]
    pub fn english() -> Text {
        Text::from_module(include_str!("../../www/i18n/en.js")).unwrap_or_default()
    }
}

#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests {
    use super::*;

    #[test]
    fn the_english_catalog_has_every_chart_key() {
        let en = Text::english();
        assert_eq!(en.missing(), Vec::<&str>::new());
        assert_eq!(
            en.fill("chart.trajectory.apex", &[("h", &en.num(144.26, 1))]),
            "apex H = 144.3 m"
        );
    }

    #[test]
    fn placeholders_and_separators() {
        let t = Text::new(HashMap::from([
            ("a".to_string(), "x = {x} m, {x}".to_string()),
            ("number.decimal".to_string(), ",".to_string()),
        ]));
        assert_eq!(t.fill("a", &[("x", &t.num(2.5, 2))]), "x = 2,50 m, 2,50");
        assert_eq!(t.get("nope"), "nope");
    }
}
