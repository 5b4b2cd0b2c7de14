//! Launch parameters, validated once at construction.
//!
//! After [`Launch::new`] returns `Ok`, every model may assume
//! `V0 > 0`, `0 < theta0 < pi/2`, `k > 0`, `g > 0`, all finite.

use std::fmt;

/// One of the four launch parameters, named as in the paper and the URL.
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
}

impl Param {
    /// All parameters, in the order the UI shows them.
    pub const ALL: [Param; 4] = [Param::V0, Param::Theta0, Param::K, Param::G];

    /// The name used in messages, JSON and the URL.
    pub fn name(self) -> &'static str {
        match self {
            Param::V0 => "v0",
            Param::Theta0 => "theta0",
            Param::K => "k",
            Param::G => "g",
        }
    }

    /// The allowed range, in words with the unit.
    pub fn range(self) -> &'static str {
        match self {
            Param::V0 => "> 0 m/s",
            Param::Theta0 => "in (0, 90) degrees",
            Param::K => "> 0 s^2/m^2",
            Param::G => "> 0 m/s^2",
        }
    }

    fn accepts(self, value: f64) -> bool {
        match self {
            Param::Theta0 => value > 0.0 && value < 90.0 && value.to_radians() > 0.0, // 5e-324 deg is 0 rad
            _ => value > 0.0,
        }
    }
}

impl fmt::Display for Param {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// Why a launch was rejected. The message names the parameter, its value
/// and the allowed range, e.g. `theta0 must be in (0, 90) degrees, got 95`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ParamError {
    /// The value is NaN or infinite.
    NotFinite {
        /// Which parameter.
        param: Param,
        /// The value given.
        value: f64,
    },
    /// The value is finite but outside the allowed range.
    OutOfRange {
        /// Which parameter.
        param: Param,
        /// The value given.
        value: f64,
    },
    /// V0 sqrt(k) = V0/V_term outside [1e-4, 1e4]: physically valid, but the
    /// models are not computed for it in f64 (a property of v0 and k together).
    SpeedRatio {
        /// V0, m/s.
        v0: f64,
        /// k, s^2/m^2.
        k: f64,
        /// V0 sqrt(k).
        ratio: f64,
    },
    /// Physically valid, but outside what the models are computed for in
    /// f64: theta0 within 1e-6 deg of 0 or 90 (alpha1, alpha2 and the RK4
    /// apex lose every digit), or k or g
    /// outside [1e-50, 1e50] (lengths such as 1/(g k) and the products in (13)
    /// would overflow).
    Unsupported {
        /// Which parameter.
        param: Param,
        /// The value given.
        value: f64,
        /// The supported range, in words.
        range: &'static str,
    },
}

impl ParamError {
    /// The parameter at fault.
    pub fn param(&self) -> Param {
        match *self {
            ParamError::NotFinite { param, .. }
            | ParamError::OutOfRange { param, .. }
            | ParamError::Unsupported { param, .. } => param,
            ParamError::SpeedRatio { .. } => Param::V0,
        }
    }
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            ParamError::NotFinite { param, value } | ParamError::OutOfRange { param, value } => {
                write!(
                    f,
                    "{} must be {}, got {}",
                    param,
                    param.range(),
                    Shown(value)
                )
            }
            ParamError::Unsupported {
                param,
                value,
                range,
            } => write!(
                f,
                "{param} = {} is outside the supported range: {range}",
                Shown(value)
            ),
            ParamError::SpeedRatio { v0, k, ratio } => write!(
                f,
                "v0 = {} m/s with k = {} s^2/m^2 gives v0 * sqrt(k) = V0/V_term = {}, \
                 outside the supported range [1e-4, 1e4]",
                Shown(v0),
                Shown(k),
                Shown(ratio)
            ),
        }
    }
}

impl std::error::Error for ParamError {}

/// A value as messages show it: `95`, `-5`, `NaN`, `1e-100` (not 100 digits).
struct Shown(f64);

impl fmt::Display for Shown {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let a = self.0.abs();
        if a.is_finite() && a != 0.0 && !(1e-4..1e6).contains(&a) {
            write!(f, "{:e}", self.0)
        } else {
            write!(f, "{}", self.0)
        }
    }
}

/// A validated launch: V0 (m/s), theta0 (degrees as given, and radians), k (s^2/m^2), g (m/s^2).
///
/// The angle is kept in both units: `to_radians().to_degrees()` does not
/// round-trip (30 comes back as 29.999999999999996), and the API echoes and
/// compares the value the user gave.
///
/// # Examples
/// ```
/// use projectile_widget::physics::Launch;
/// let l = Launch::new(120.0, 45.0, 0.000625, 9.81).unwrap();
/// assert!((l.v_term() - 40.0).abs() < 1e-12);
/// let e = Launch::new(120.0, 95.0, 0.000625, 9.81).unwrap_err();
/// assert_eq!(e.to_string(), "theta0 must be in (0, 90) degrees, got 95");
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Launch {
    v0: f64,
    theta0: f64,
    theta0_deg: f64,
    k: f64,
    g: f64,
}

impl Launch {
    /// The paper's Figure 4 launch (baseball): V0 = 120 m/s, theta0 = 45 deg,
    /// k = 0.000625 s^2/m^2, g = 9.81 m/s^2.
    pub const FIGURE_4: (f64, f64, f64, f64) = (120.0, 45.0, 0.000625, 9.81);

    /// Validates and builds a launch. `theta0_deg` is in degrees.
    ///
    /// # Errors
    /// [`ParamError`] for the first parameter (in the order v0, theta0, k, g)
    /// that is not finite or not in its range.
    pub fn new(v0: f64, theta0_deg: f64, k: f64, g: f64) -> Result<Self, ParamError> {
        for (param, value) in [
            (Param::V0, v0),
            (Param::Theta0, theta0_deg),
            (Param::K, k),
            (Param::G, g),
        ] {
            check(param, value)?;
        }
        supported(v0, theta0_deg, k, g)?;
        Ok(Launch {
            v0,
            theta0: theta0_deg.to_radians(),
            theta0_deg,
            k,
            g,
        })
    }

    /// The paper's Figure 4 launch.
    pub fn figure_4() -> Self {
        let (v0, th, k, g) = Self::FIGURE_4;
        Launch {
            v0,
            theta0: th.to_radians(),
            theta0_deg: th,
            k,
            g,
        }
    }

    /// The same launch with another angle (degrees).
    ///
    /// # Errors
    /// As [`Launch::new`], for theta0.
    pub fn with_theta0(&self, theta0_deg: f64) -> Result<Self, ParamError> {
        Launch::new(self.v0, theta0_deg, self.k, self.g)
    }

    /// Initial speed V0, m/s.
    pub fn v0(&self) -> f64 {
        self.v0
    }
    /// Launch angle theta0, radians.
    pub fn theta0(&self) -> f64 {
        self.theta0
    }
    /// Launch angle theta0, degrees.
    pub fn theta0_deg(&self) -> f64 {
        self.theta0_deg
    }
    /// Drag factor k, s^2/m^2.
    pub fn k(&self) -> f64 {
        self.k
    }
    /// Gravity g, m/s^2.
    pub fn g(&self) -> f64 {
        self.g
    }
    /// Terminal speed V_term = 1/sqrt(k), m/s.
    pub fn v_term(&self) -> f64 {
        1.0 / self.k.sqrt()
    }
    /// The dimensionless launch speed V0 sqrt(k) = V0 / V_term.
    pub fn speed_ratio(&self) -> f64 {
        self.v0 * self.k.sqrt()
    }
}

/// The limits of [`ParamError::Unsupported`].
pub const THETA0_MARGIN_DEG: f64 = 1e-6;
/// V0 sqrt(k) is kept in [1/SPEED_RATIO_LIMIT, SPEED_RATIO_LIMIT].
pub const SPEED_RATIO_LIMIT: f64 = 1e4;
/// k and g are kept in [1/SCALE_LIMIT, SCALE_LIMIT].
pub const SCALE_LIMIT: f64 = 1e50;

fn supported(v0: f64, theta0_deg: f64, k: f64, g: f64) -> Result<(), ParamError> {
    let unsupported = |param, value, range| {
        Err(ParamError::Unsupported {
            param,
            value,
            range,
        })
    };
    if !(THETA0_MARGIN_DEG..=90.0 - THETA0_MARGIN_DEG).contains(&theta0_deg) {
        return unsupported(Param::Theta0, theta0_deg, "[1e-6, 89.999999] degrees");
    }
    for (param, value) in [(Param::K, k), (Param::G, g)] {
        if !(1.0 / SCALE_LIMIT..=SCALE_LIMIT).contains(&value) {
            return unsupported(param, value, "[1e-50, 1e50]");
        }
    }
    let ratio = v0 * k.sqrt();
    if !(1.0 / SPEED_RATIO_LIMIT..=SPEED_RATIO_LIMIT).contains(&ratio) {
        return Err(ParamError::SpeedRatio { v0, k, ratio });
    }
    Ok(())
}

/// Checks one parameter on its own (the UI validates fields one at a time).
///
/// # Errors
/// [`ParamError`] if `value` is not finite or not in the range of `param`.
pub fn check(param: Param, value: f64) -> Result<f64, ParamError> {
    if !value.is_finite() {
        Err(ParamError::NotFinite { param, value })
    } else if !param.accepts(value) {
        Err(ParamError::OutOfRange { param, value })
    } else {
        Ok(value)
    }
}
