//! Numbers as text: the four ways the crate writes an `f64`.
//!
//! | function | as Rust's | example |
//! |---|---|---|
//! | [`fixed`]`(x, n)` | `{x:.n}` | `fixed(293.94, 1)` = `"293.9"` |
//! | [`sci`]`(x, n)` | `{x:.ne}` | `sci(0.000625, 2)` = `"6.25e-4"` |
//! | [`shortest`]`(x)` | `{x}` | `shortest(0.1 + 0.2)` = `"0.30000000000000004"` |
//! | [`shortest_sci`]`(x)` | `{x:e}` | `shortest_sci(1e-100)` = `"1e-100"` |
//!
//! Natively these are Rust's own formatting. On wasm32 they are the browser's
//! `Number.prototype.toFixed`, `toExponential` and `toString`, which give the
//! same digits (correctly rounded fixed and exponential forms; the shortest
//! digits that read back as `x`) and save the wasm core's float printing
//! (Grisu with a Dragon4 fallback and its bignums, and plotters' own float
//! printer: about 24 KB of code, 10 KB gzipped, against the page's size budget).
//! The differences, none of which the crate's numbers meet: an exact tie
//! (`fixed(0.125, 2)`) rounds half to even in Rust and up in JS, and `fixed`
//! of `|x| >= 1e21` is exponential in JS (`tests/web.rs` compares the rest).
//! The exponent is written as Rust writes it (`1e7`, not JS's `1e+7`).

/// `x` with `decimals` digits after the point: Rust's `{x:.decimals$}`.
///
/// ```
/// assert_eq!(projectile_widget::digits::fixed(2.0 / 3.0, 3), "0.667");
/// assert_eq!(projectile_widget::digits::fixed(45.0, 0), "45");
/// ```
pub fn fixed(x: f64, decimals: usize) -> String {
    imp::fixed(x, decimals.min(100))
}

/// `x` as `d.ddde±x` with `decimals` digits after the point: Rust's `{x:.decimals$e}`.
///
/// ```
/// assert_eq!(projectile_widget::digits::sci(0.000625, 2), "6.25e-4");
/// assert_eq!(projectile_widget::digits::sci(123456.0, 2), "1.23e5");
/// ```
pub fn sci(x: f64, decimals: usize) -> String {
    imp::sci(x, decimals.min(100))
}

/// The shortest digits that read back as `x`, without an exponent: Rust's `{x}`.
///
/// ```
/// assert_eq!(projectile_widget::digits::shortest(95.0), "95");
/// assert_eq!(projectile_widget::digits::shortest(-0.5), "-0.5");
/// ```
pub fn shortest(x: f64) -> String {
    imp::shortest(x)
}

/// The shortest digits that read back as `x`, as `d.ddde±x`: Rust's `{x:e}`.
///
/// ```
/// assert_eq!(projectile_widget::digits::shortest_sci(1e-100), "1e-100");
/// assert_eq!(projectile_widget::digits::shortest_sci(2.5e7), "2.5e7");
/// ```
pub fn shortest_sci(x: f64) -> String {
    imp::shortest_sci(x)
}

#[cfg(not(target_arch = "wasm32"))]
mod imp {
    pub fn fixed(x: f64, n: usize) -> String {
        format!("{x:.n$}")
    }
    pub fn sci(x: f64, n: usize) -> String {
        format!("{x:.n$e}")
    }
    pub fn shortest(x: f64) -> String {
        format!("{x}")
    }
    pub fn shortest_sci(x: f64) -> String {
        format!("{x:e}")
    }
}

#[cfg(target_arch = "wasm32")]
mod imp {
    use js_sys::Number;

    /// JS's spelling of what Rust spells otherwise: `inf`, and `e+7` for `e7`.
    fn rust_spelling(s: Result<js_sys::JsString, wasm_bindgen::JsValue>, x: f64) -> String {
        if x.is_infinite() {
            return if x > 0.0 { "inf" } else { "-inf" }.into();
        }
        let minus = if x == 0.0 && x.is_sign_negative() {
            "-"
        } else {
            ""
        };
        // toFixed/toExponential throw only for a digit count over 100 (clamped by the caller).
        let s = s.map(String::from).unwrap_or_default();
        // "1.5e+7" -> "1.5e7": the exponent's is the only '+' JS writes (and a char
        // filter links no substring searcher: 1.5 KB of wasm).
        let mut out = String::with_capacity(minus.len() + s.len());
        out.push_str(minus);
        out.extend(s.chars().filter(|&c| c != '+'));
        out
    }
    pub fn fixed(x: f64, n: usize) -> String {
        // toFixed spells |x| >= 1e21 with an exponent, and Rust with every digit:
        // no number the crate prints is that large, and both read back the same.
        rust_spelling(Number::from(x).to_fixed(n as u8), x)
    }
    pub fn sci(x: f64, n: usize) -> String {
        rust_spelling(Number::from(x).to_exponential(n as u8), x)
    }
    pub fn shortest(x: f64) -> String {
        match Shortest::of(x) {
            Ok(d) => d.plain(),
            Err(s) => s,
        }
    }
    pub fn shortest_sci(x: f64) -> String {
        match Shortest::of(x) {
            Ok(d) => d.sci(),
            Err(s) => s,
        }
    }

    /// The shortest round-trip digits of a finite, non-zero `x` (from JS's
    /// `String(x)`): the value is `0.digits x 10^point`, negated if `negative`.
    struct Shortest {
        negative: bool,
        digits: String,
        point: i32,
    }

    impl Shortest {
        /// The digits, or the whole text for NaN and the infinities (zero is `0 x 10^1`).
        fn of(x: f64) -> Result<Shortest, String> {
            if x == 0.0 {
                let negative = x.is_sign_negative();
                return Ok(Shortest {
                    negative,
                    digits: "0".into(),
                    point: 1,
                });
            }
            if !x.is_finite() {
                return Err(rust_spelling(Number::from(x).to_string_with_radix(10), x));
            }
            let s = String::from(Number::from(x).to_string_with_radix(10).unwrap_or_default());
            let (negative, s) = match s.strip_prefix('-') {
                Some(rest) => (true, rest),
                None => (false, s.as_str()),
            };
            let (mantissa, exp) = s.split_once('e').unwrap_or((s, "0"));
            let exp: i32 = exp.trim_start_matches('+').parse().unwrap_or(0);
            let (int, frac) = mantissa.split_once('.').unwrap_or((mantissa, ""));
            let all = [int, frac].concat();
            let lead = all.len() - all.trim_start_matches('0').len();
            let digits = all.trim_matches('0').to_string();
            Ok(Shortest {
                negative,
                digits,
                point: int.len() as i32 - lead as i32 + exp,
            })
        }

        /// Rust's `{x}`: every digit, no exponent.
        fn plain(&self) -> String {
            let (d, p) = (&self.digits, self.point);
            let mut out = String::from(if self.negative { "-" } else { "" });
            if p <= 0 {
                out.push_str("0.");
                out.extend(std::iter::repeat_n('0', (-p) as usize));
                out.push_str(d);
            } else if p as usize >= d.len() {
                out.push_str(d);
                out.extend(std::iter::repeat_n('0', p as usize - d.len()));
            } else {
                // ASCII digits, so this split never fails; `split_at_checked` rather than
                // `&d[..p]`, whose panic message (`str::slice_error_fail`, with char and
                // range `Debug` and the Unicode printable tables) would be linked.
                let (int, frac) = d.split_at_checked(p as usize).unwrap_or((d, ""));
                out.push_str(int);
                out.push('.');
                out.push_str(frac);
            }
            out
        }

        /// Rust's `{x:e}`: `d.ddde-x`.
        fn sci(&self) -> String {
            let (first, rest) = self.digits.split_at_checked(1).unwrap_or(("0", ""));
            let sign = if self.negative { "-" } else { "" };
            let dot = if rest.is_empty() { "" } else { "." };
            [sign, first, dot, rest, "e", &(self.point - 1).to_string()].concat()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn match_rusts_formatting_on_the_numbers_the_crate_prints() {
        assert_eq!(fixed(293.94, 1), "293.9");
        assert_eq!(fixed(-1.5e-7, 6), "-0.000000");
        assert_eq!(sci(6.25e-4, 1), "6.3e-4");
        assert_eq!(shortest(1e-7), "0.0000001");
        assert_eq!(shortest_sci(f64::MAX), "1.7976931348623157e308");
    }
}
