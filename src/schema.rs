//! The parameter schema: every launch parameter defined once, for every layer.
//!
//! Each [`Spec`] holds a parameter's name (as in the URL, `solve()` and the
//! `name` of its inputs), its symbol and SI unit, its default, how its slider
//! moves, and its ranges:
//!
//! ```text
//! page      what the sliders and the URL offer           (closed)
//! domain    what the physics means: v0 > 0, 0 < theta0 < 90 deg, ...
//! supported what Launch::new computes in f64 (closed, inside the domain)
//! ```
//!
//! `page` lies inside `supported`, which lies inside `domain` (unit test). The
//! physics ([`crate::physics::Launch`]) validates against `domain` and
//! `supported`; the page builds its sliders, number fields, URL parsing and
//! messages from the same table, which `cargo xtask schema` writes to
//! `www/js/schema.js` (committed; `tests/schema.rs` fails when it is stale).
//!
//! Adding a parameter: a [`Param`] variant, its [`Spec`] in [`SPECS`], its
//! label in the text catalog, and the physics that uses it (ARCHITECTURE.md).

use serde::ser::{Serialize, SerializeStruct, Serializer};
use std::fmt;
use std::ops::{Index, IndexMut};

/// One launch parameter, named as in the paper and the URL.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Param {
    /// Initial speed V0, m/s.
    V0,
    /// Launch angle theta0, degrees at the API.
    Theta0,
    /// Drag factor k = 1 / V_term^2, s^2/m^2.
    K,
    /// Gravitational acceleration g, m/s^2.
    G,
    /// Launch height h0 above the ground, m (the ground is at y = -h0).
    H0,
}

impl Param {
    /// How many parameters there are.
    pub const COUNT: usize = 5;
    /// Every parameter, in the order the page shows them and `Launch::new` checks them.
    pub const ALL: [Param; Param::COUNT] =
        [Param::V0, Param::Theta0, Param::K, Param::G, Param::H0];

    /// Its entry in the schema.
    pub fn spec(self) -> &'static Spec {
        &SPECS[self as usize]
    }

    /// The name used in messages, JSON, the URL and the inputs' `name`.
    pub fn name(self) -> &'static str {
        self.spec().name
    }

    /// The parameter with this name.
    pub fn from_name(name: &str) -> Option<Param> {
        Param::ALL.into_iter().find(|p| p.name() == name)
    }
}

impl fmt::Display for Param {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// An interval of the real line; `f64::INFINITY` for no upper bound.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Interval {
    /// Lower bound.
    pub min: f64,
    /// Upper bound.
    pub max: f64,
    /// Whether `min` itself is excluded.
    pub min_open: bool,
    /// Whether `max` itself is excluded.
    pub max_open: bool,
}

impl Interval {
    /// `[min, max]`.
    pub const fn closed(min: f64, max: f64) -> Self {
        Interval {
            min,
            max,
            min_open: false,
            max_open: false,
        }
    }

    /// `(min, max)`.
    pub const fn open(min: f64, max: f64) -> Self {
        Interval {
            min,
            max,
            min_open: true,
            max_open: true,
        }
    }

    /// Whether `x` lies in the interval (never for NaN).
    pub fn contains(&self, x: f64) -> bool {
        let above = if self.min_open {
            x > self.min
        } else {
            x >= self.min
        };
        let below = if self.max_open {
            x < self.max
        } else {
            x <= self.max
        };
        above && below
    }

    /// Whether `other` lies inside this interval.
    pub fn covers(&self, other: &Interval) -> bool {
        self.contains(other.min) && self.contains(other.max)
    }
}

/// Everything the layers need to know about one parameter.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Spec {
    /// The parameter.
    pub param: Param,
    /// Name in the URL, JSON, `solve()` and the inputs (`v0`).
    pub name: &'static str,
    /// Symbol as the paper writes it, in plain Unicode (`V0`, `θ0`).
    pub symbol: &'static str,
    /// SI unit in ASCII (`m/s`, `deg`, `s^2/m^2`); the catalog's `unit.*` key shows it.
    pub unit: &'static str,
    /// The default: the paper's Figure 4 launch.
    pub default: f64,
    /// Whether `solve()` and `Launch` need it given (otherwise the default is used).
    pub required: bool,
    /// What the sliders and the URL offer.
    pub page: Interval,
    /// Whether the slider moves in log10 of the value.
    pub log: bool,
    /// Slider step, in the slider's own units (log10 units when `log`).
    pub step: f64,
    /// What the physics means by the parameter.
    pub domain: Interval,
    /// What the models are computed for in f64 (inside `domain`).
    pub supported: Interval,
}

/// V0 sqrt(k) = V0 / V_term is kept in [1/SPEED_RATIO_LIMIT, SPEED_RATIO_LIMIT]
/// (a limit on v0 and k together, so it is not in either's [`Spec`]).
pub const SPEED_RATIO_LIMIT: f64 = 1e4;

/// The schema, indexed by `Param as usize`.
pub const SPECS: [Spec; Param::COUNT] = [
    Spec {
        param: Param::V0,
        name: "v0",
        symbol: "V0",
        unit: "m/s",
        default: 120.0,
        required: true,
        page: Interval::closed(1.0, 300.0),
        log: false,
        step: 1.0,
        domain: Interval::open(0.0, f64::INFINITY),
        supported: Interval::open(0.0, f64::INFINITY),
    },
    Spec {
        param: Param::Theta0,
        name: "theta0",
        symbol: "θ0",
        unit: "deg",
        default: 45.0,
        required: true,
        page: Interval::closed(0.5, 89.5),
        log: false,
        step: 0.5,
        domain: Interval::open(0.0, 90.0),
        // Within 1e-6 deg of 0 or 90, alpha1, alpha2 and the RK4 apex lose every digit.
        supported: Interval::closed(1e-6, 89.999999),
    },
    Spec {
        param: Param::K,
        name: "k",
        symbol: "k",
        unit: "s^2/m^2",
        default: 0.000625,
        required: true,
        page: Interval::closed(1e-5, 0.1),
        log: true,
        step: 0.01,
        domain: Interval::open(0.0, f64::INFINITY),
        // Lengths such as 1/(g k) and the products in (13) overflow outside.
        supported: Interval::closed(1e-50, 1e50),
    },
    Spec {
        param: Param::G,
        name: "g",
        symbol: "g",
        unit: "m/s^2",
        default: 9.81,
        required: false,
        page: Interval::closed(0.1, 100.0),
        log: false,
        step: 0.01,
        domain: Interval::open(0.0, f64::INFINITY),
        supported: Interval::closed(1e-50, 1e50),
    },
    Spec {
        param: Param::H0,
        name: "h0",
        symbol: "h0",
        unit: "m",
        default: 0.0,
        required: false,
        page: Interval::closed(0.0, 1000.0),
        log: false,
        step: 1.0,
        domain: Interval {
            min: 0.0,
            max: f64::INFINITY,
            min_open: false,
            max_open: true,
        },
        // Past its terminal speed the ball falls straight down, so any depth
        // is cheap (physics/numeric.rs); 1e50 keeps h0 + y finite.
        supported: Interval::closed(0.0, 1e50),
    },
];

/// One value per parameter, indexed by [`Param`]; serialises as
/// `{"v0": .., "theta0": .., ...}` in schema order.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Values([f64; Param::COUNT]);

impl Values {
    /// Every parameter at its default: the paper's Figure 4 launch.
    pub fn defaults() -> Self {
        Values(SPECS.map(|s| s.default))
    }

    /// The values given in schema order.
    pub fn from_array(values: [f64; Param::COUNT]) -> Self {
        Values(values)
    }

    /// These values with one changed.
    pub fn with(mut self, param: Param, value: f64) -> Self {
        self[param] = value;
        self
    }

    /// `(param, value)` in schema order.
    pub fn iter(&self) -> impl Iterator<Item = (Param, f64)> + '_ {
        Param::ALL.into_iter().map(|p| (p, self[p]))
    }
}

impl Default for Values {
    fn default() -> Self {
        Values::defaults()
    }
}

impl Index<Param> for Values {
    type Output = f64;
    fn index(&self, p: Param) -> &f64 {
        &self.0[p as usize]
    }
}

impl IndexMut<Param> for Values {
    fn index_mut(&mut self, p: Param) -> &mut f64 {
        &mut self.0[p as usize]
    }
}

/// As a struct, not a map: serde-wasm-bindgen turns maps into JS `Map`s, and
/// `solve().params` is a plain object.
impl Serialize for Values {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        let mut st = s.serialize_struct("Values", Param::COUNT)?;
        for (p, v) in self.iter() {
            st.serialize_field(p.name(), &v)?;
        }
        st.end()
    }
}

/// A named set of values: a button of the page.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Preset {
    /// `data-preset` / `data-gravity` value and catalog key.
    pub id: &'static str,
    /// The values it sets.
    pub values: &'static [(Param, f64)],
}

/// The paper's projectiles (section 5, Figures 5-7): k and the V0 it uses.
pub const PROJECTILES: [Preset; 3] = [
    Preset {
        id: "baseball",
        values: &[(Param::K, 0.000625), (Param::V0, 120.0)],
    },
    Preset {
        id: "tennis",
        values: &[(Param::K, 0.002), (Param::V0, 70.0)],
    },
    Preset {
        id: "badminton",
        values: &[(Param::K, 0.022), (Param::V0, 117.0)],
    },
];

/// Surface gravity, m/s^2.
pub const PLANETS: [Preset; 3] = [
    Preset {
        id: "earth",
        values: &[(Param::G, 9.81)],
    },
    Preset {
        id: "moon",
        values: &[(Param::G, 1.62)],
    },
    Preset {
        id: "mars",
        values: &[(Param::G, 3.71)],
    },
];

/// The page's on/off options (URL `1`/`0`, checkboxes, `set()` booleans).
pub const FLAGS: [&str; 4] = ["vacuum", "compare", "twoterm", "descent"];

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn specs_are_in_param_order_and_nested() {
        for (i, s) in SPECS.iter().enumerate() {
            assert_eq!(s.param as usize, i, "{}", s.name);
            assert_eq!(Param::from_name(s.name), Some(s.param));
            assert!(
                s.supported.covers(&s.page),
                "{}: page outside supported",
                s.name
            );
            assert!(s.domain.contains(s.supported.min) || s.supported.min_open);
            assert!(
                s.page.contains(s.default),
                "{}: default outside page",
                s.name
            );
            assert!(s.step > 0.0);
        }
    }

    #[test]
    fn values_serialise_in_schema_order() {
        let json = serde_json::to_string(&Values::defaults()).unwrap();
        assert_eq!(
            json,
            r#"{"v0":120.0,"theta0":45.0,"k":0.000625,"g":9.81,"h0":0.0}"#
        );
    }

    #[test]
    fn presets_are_inside_the_page_range() {
        for p in PROJECTILES.iter().chain(&PLANETS) {
            for &(param, v) in p.values {
                assert!(param.spec().page.contains(v), "{} {param} {v}", p.id);
            }
        }
    }
}
