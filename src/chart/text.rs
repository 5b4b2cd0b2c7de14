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
//! the unit test below and tests/unit/text.test.mjs check that every key of [`KEYS`] is in the English catalog.

#[cfg(not(target_arch = "wasm32"))]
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
    "chart.trajectory.apex_rk4",
    "chart.trajectory.impact_rk4",
    "chart.trajectory.impact",
    "chart.trajectory.asymptote",
    "chart.trajectory.asymptote_label",
    "chart.trajectory.vacuum",
    "chart.trajectory.ground",
    "chart.trajectory.kept",
    "chart.trajectory.twoterm",
    "chart.trajectory.compare",
    "chart.trajectory.compare_angle",
    "chart.vacuum.parabola",
    "chart.noair.title",
    "chart.noair.fit",
    "chart.vacuum.speed",
    "chart.vacuum.angle",
    "chart.vacuum.range",
    "chart.axis.l",
    "chart.angle.asymptote",
    "chart.approximation.f",
    "chart.approximation.f2",
    "chart.approximation.f3",
    "chart.approximation.theta1",
    "chart.sweep.exact",
    "chart.sweep.f11",
    "chart.sweep.f12",
    "chart.sweep.f13",
    "chart.sweep.f13.invalid",
    "chart.sweep.marker",
    "chart.sweep.range",
    "chart.sweep.best",
    "chart.axis.t",
    "chart.axis.v",
    "chart.speed.vterm",
    "chart.speed.apex",
    "chart.speed.impact",
];

/// A catalog of chart words: the text of each key of [`KEYS`] it has. (A
/// short list searched in order: no hash map, which would add 10 KB of wasm.)
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Text {
    entries: Vec<(&'static str, String)>,
}

impl Text {
    /// A catalog from a lookup of each key of [`KEYS`].
    pub fn from_lookup(mut lookup: impl FnMut(&str) -> Option<String>) -> Self {
        Text {
            entries: KEYS
                .iter()
                .filter_map(|&k| lookup(k).map(|v| (k, v)))
                .collect(),
        }
    }

    fn entry(&self, key: &str) -> Option<&str> {
        self.entries
            .iter()
            .find(|(k, _)| *k == key)
            .map(|(_, v)| v.as_str())
    }

    /// The text of `key`, or the key itself if the catalog lacks it.
    pub fn get<'a>(&'a self, key: &'a str) -> &'a str {
        self.entry(key).unwrap_or(key)
    }

    /// The text of `key` with each `{name}` replaced by its value (one pass,
    /// by hand: `str::replace` would pull a substring searcher into the wasm).
    pub fn fill(&self, key: &str, args: &[(&str, &str)]) -> String {
        let template = self.get(key);
        let mut out = String::with_capacity(template.len() + 16);
        let mut rest = template;
        while let Some((before, after)) = rest.split_once('{') {
            out.push_str(before);
            let value = after.split_once('}').and_then(|(name, tail)| {
                args.iter().find(|(n, _)| *n == name).map(|a| (a.1, tail))
            });
            match value {
                Some((v, tail)) => {
                    out.push_str(v);
                    rest = tail;
                }
                None => {
                    out.push('{');
                    rest = after;
                }
            }
        }
        out.push_str(rest);
        out
    }

    /// `x` with `decimals` decimals and the catalog's decimal separator.
    pub fn num(&self, x: f64, decimals: usize) -> String {
        self.decimal(crate::digits::fixed(x, decimals))
    }

    /// A measured value (m, s, m/s) rounded to its own scale, as the page's
    /// readouts are ([`measure_decimals`]): 109.2, 25.25, 0.0255; a small
    /// positive height never reads 0.0.
    pub fn measure(&self, x: f64) -> String {
        self.num(x, measure_decimals(x))
    }

    /// A formatted number with its decimal point as the catalog's separator.
    pub fn decimal(&self, s: String) -> String {
        match (self.entry("number.decimal"), s.split_once('.')) {
            (Some(sep), Some((int, frac))) if sep != "." => [int, sep, frac].concat(),
            _ => s,
        }
    }

    /// The keys of [`KEYS`] this catalog lacks.
    pub fn missing(&self) -> Vec<&'static str> {
        KEYS.iter()
            .copied()
            .filter(|k| self.entry(k).is_none())
            .collect()
    }

    /// Parses a catalog module: `export default { "key": "text", ... };`
    /// whose object is strict JSON (the catalog files keep to that, checked
    /// by the node unit tests). Only the keys of [`KEYS`] are kept.
    ///
    /// # Errors
    /// A message if the object cannot be found or parsed.
    #[cfg(not(target_arch = "wasm32"))]
    pub fn from_module(source: &str) -> Result<Text, String> {
        let all = catalog_object(source)?;
        Ok(Text::from_lookup(|k| all.get(k).cloned()))
    }

    /// A catalog module (`www/i18n/<locale>.js`, read at run time): the
    /// figures can be drawn in any language.
    ///
    /// # Errors
    /// A message if the file cannot be read or parsed.
    #[cfg(not(target_arch = "wasm32"))]
    pub fn from_file(path: &std::path::Path) -> Result<Text, String> {
        let source =
            std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
        Text::from_module(&source)
    }

    /// The English catalog, `www/i18n/en.js`, compiled in (native builds only:
    /// the page passes its catalog to the wasm).
    #[cfg(not(target_arch = "wasm32"))]
    pub fn english() -> Text {
        Text::from_module(include_str!("../../www/i18n/en.js")).unwrap_or_default()
    }
}

/// The decimals of [`Text::measure`], the page's rule for lengths and times
/// (`fmtMeasure` in www/js/format.js): 4 significant digits, at least 1
/// decimal and at most 4, except that a positive value under 0.00005 gets
/// the decimals it needs (up to 12) rather than reading 0.0000.
pub fn measure_decimals(x: f64) -> usize {
    let a = x.abs();
    if !(a > 0.0 && a.is_finite()) {
        return 1;
    }
    // 3 - floor(log10 a), counted (no libm log10 in the wasm)
    let (mut wanted, mut limit) = (3i32, 1.0);
    while a >= 10.0 * limit && wanted > 1 {
        wanted -= 1;
        limit *= 10.0;
    }
    while a < limit && wanted < 12 {
        wanted += 1;
        limit /= 10.0;
    }
    let wanted = wanted as usize;
    if a < 0.5e-4 {
        wanted
    } else {
        wanted.min(4)
    }
}

/// Every entry of a catalog module's `export default {...}` (strict JSON).
#[cfg(not(target_arch = "wasm32"))]
fn catalog_object(source: &str) -> Result<HashMap<String, String>, String> {
    let start = source
        .find("export default")
        .and_then(|i| source[i..].find('{').map(|j| i + j))
        .ok_or("no `export default {` in the catalog")?;
    let end = source.rfind('}').ok_or("no closing `}` in the catalog")?;
    serde_json::from_str(&source[start..=end]).map_err(|e| e.to_string())
}

/// One entry of a catalog module, if it parses and has the key.
#[cfg(not(target_arch = "wasm32"))]
pub fn catalog_entry(source: &str, key: &str) -> Option<String> {
    catalog_object(source).ok()?.remove(key)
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
        let t = Text::from_lookup(|k| match k {
            "chart.axis.x" => Some("x = {x} m, {x}".to_string()),
            "number.decimal" => Some(",".to_string()),
            _ => None,
        });
        assert_eq!(
            t.fill("chart.axis.x", &[("x", &t.num(2.5, 2))]),
            "x = 2,50 m, 2,50"
        );
        assert_eq!(t.get("nope"), "nope");
        // Four significant digits, at least one decimal: no 0.0 for a positive value.
        assert_eq!(t.measure(109.24), "109,2");
        assert_eq!(t.measure(25.254), "25,25");
        assert_eq!(t.measure(0.025484), "0,0255");
        assert_eq!(t.measure(0.0000123), "0,00001230");
        assert_eq!(t.measure(1234.56), "1234,6");
        assert_eq!(t.measure(0.0), "0,0");
        assert_eq!(t.measure(-3.5), "-3,500");
        assert_eq!(t.missing().len(), KEYS.len() - 2);
    }
}
