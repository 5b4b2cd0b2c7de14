//! Closed forms from the literature beside the paper's own, each checked
//! against the exact quadrature ([`super::exact::Exact`]).
//!
//! Every model is one file here and one entry in [`MODELS`]: it implements
//! [`Approximation`], which gives what the model gives (H, x_a, L, T,
//! theta_d, x_as, the best angle: [`Estimate`]), its paper's claim of validity
//! ([`Approximation::claimed`]), and, where the paper gives a whole path, y(x)
//! ([`Approximation::path`]). A value outside the claim is still computed and
//! marked (`claimed: false`); a formula that breaks (a value that is not
//! finite, or one the formula itself says is meaningless, as (13)'s x_as <= L)
//! is listed in [`Estimate::breaks`], never hidden and never NaN.
//!
//! The two whole trajectories here are y(x), not the analytic model's
//! [`Trajectory`] (x, y, t of theta down to an asymptote):
//! Chudinov 2014 gives y(x) with no t(x), and Warburton et al.'s x grows
//! without end (no asymptote, which `Trajectory::asymptote` would have to
//! report as infinity). So they give [`Approximation::path`].
//!
//! - [`paper`]: the paper's (11) (with its H, L, T) and (12), for the maps;
//! - [`chudinov2014`]: the simple closed forms of (13) and their y(x);
//! - [`warburton2010`]: the low-angle range by the Lambert W function;
//! - [`best_angle_fit`]: the quadratic fit of the best launch angle in k V0^2.
//!
//! Turkyilmazoglu 2016 (Eur. J. Phys. 37, 035001) is not here: its
//! coefficients could not be read from the paper (docs/physics.md).
//!
//! [`map`] computes the relative error of each over the sliders' plane
//! (V0 sqrt k, theta0), and the table of docs/physics.md.

pub mod best_angle_fit;
pub mod chudinov2014;
pub mod map;
pub mod paper;
pub mod warburton2010;

use super::exact::Exact;
use super::params::Launch;
use super::Trajectory;
use serde::Serialize;

/// A quantity a model may give, and the maps show.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum Quantity {
    /// The apex height H.
    #[serde(rename = "h")]
    H,
    /// The range L.
    #[serde(rename = "l")]
    L,
    /// The time of flight T.
    #[serde(rename = "t")]
    T,
    /// The vertical asymptote x_as.
    #[serde(rename = "xAs")]
    XAs,
}

impl Quantity {
    /// The four, in the maps' order.
    pub const ALL: [Quantity; 4] = [Quantity::L, Quantity::H, Quantity::T, Quantity::XAs];

    /// The symbol in the figures and the table.
    pub fn symbol(self) -> &'static str {
        match self {
            Quantity::H => "H",
            Quantity::L => "L",
            Quantity::T => "T",
            Quantity::XAs => "x_as",
        }
    }

    /// The file-name part of its map (`docs/figures/models-<file>.svg`).
    pub fn file(self) -> &'static str {
        match self {
            Quantity::H => "h",
            Quantity::L => "l",
            Quantity::T => "t",
            Quantity::XAs => "xas",
        }
    }

    /// The exact value: by the quadratures (3), from the ground.
    pub fn exact(self, e: &Exact) -> f64 {
        match self {
            Quantity::H => e.apex().y,
            Quantity::L => e.impact().x,
            Quantity::T => e.impact().t,
            Quantity::XAs => e.asymptote(),
        }
    }

    /// This quantity of an estimate.
    pub fn of(self, e: &Estimate) -> Option<f64> {
        match self {
            Quantity::H => e.h,
            Quantity::L => e.l,
            Quantity::T => e.t,
            Quantity::XAs => e.x_as,
        }
    }
}

/// What one model gives for one launch. `None`: the model does not give it
/// (or, listed in `breaks`, its formula gives no finite number here).
#[derive(Debug, Clone, PartialEq, Default, Serialize)]
pub struct Estimate {
    /// Apex height H, m.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub h: Option<f64>,
    /// Apex abscissa x_a, m.
    #[serde(rename = "xA", skip_serializing_if = "Option::is_none")]
    pub x_a: Option<f64>,
    /// Range L, m (from the ground).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub l: Option<f64>,
    /// Time of flight T, s.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub t: Option<f64>,
    /// Impact angle theta_d, degrees.
    #[serde(rename = "thetaD", skip_serializing_if = "Option::is_none")]
    pub theta_d: Option<f64>,
    /// Vertical asymptote x_as, m.
    #[serde(rename = "xAs", skip_serializing_if = "Option::is_none")]
    pub x_as: Option<f64>,
    /// The best launch angle for this V0, k, g, degrees.
    #[serde(rename = "bestTheta0", skip_serializing_if = "Option::is_none")]
    pub best_theta0: Option<f64>,
    /// Inside its paper's claim of validity.
    pub claimed: bool,
    /// The quantities whose formula breaks here (kept when finite, else `None`).
    pub breaks: Vec<Quantity>,
}

impl Estimate {
    /// Valid here: inside the claim, and no formula breaks.
    pub fn valid(&self) -> bool {
        self.claimed && self.breaks.is_empty()
    }

    /// Keeps `v` as `q` if finite; otherwise `None`, and `q` breaks.
    pub fn finite(&mut self, q: Quantity, v: f64) -> Option<f64> {
        if v.is_finite() {
            Some(v)
        } else {
            self.breaks.push(q);
            None
        }
    }

    /// The value of `q` and whether it is valid (claimed and not broken).
    pub fn value(&self, q: Quantity) -> Option<(f64, bool)> {
        q.of(self)
            .map(|v| (v, self.claimed && !self.breaks.contains(&q)))
    }
}

/// A closed form from the literature (module doc). One file and one entry
/// in [`MODELS`] each; its words are the catalog keys `model.<key>` and
/// `model.<key>.claim`.
pub trait Approximation: Sync {
    /// Its name in `solve()` (`models.<key>`) and in the catalogs.
    fn key(&self) -> &'static str;
    /// Its English name in the figures and the table (e.g. "Chudinov 2014").
    fn label(&self) -> &'static str;
    /// Its paper's claim of validity, in English, as the table states it.
    fn claim(&self) -> &'static str;
    /// Whether (V0 sqrt k, theta0 in degrees) lies inside that claim.
    fn claimed(&self, speed_ratio: f64, theta0_deg: f64) -> bool;
    /// What it gives for `launch` (from the ground; with h0 > 0 only what
    /// does not depend on where the ground is).
    fn estimate(&self, launch: &Launch) -> Estimate;
    /// Its trajectory y(x), m, for 0 <= x <= its L, where the paper gives one.
    fn path(&self, _launch: &Launch, _x: f64) -> Option<f64> {
        None
    }
}

/// Every model, in the order of the table, the figures and `solve()`.
pub const MODELS: &[&dyn Approximation] = &[
    &paper::Paper11,
    &paper::Formula12,
    &chudinov2014::Chudinov2014,
    &warburton2010::Warburton2010,
    &best_angle_fit::BestAngleFit,
];

/// The model named `key`.
pub fn by_key(key: &str) -> Option<&'static dyn Approximation> {
    MODELS.iter().copied().find(|m| m.key() == key)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keys_are_unique_and_camel_case() {
        for (i, m) in MODELS.iter().enumerate() {
            assert!(
                m.key().chars().all(|c| c.is_ascii_alphanumeric()),
                "{}",
                m.key()
            );
            assert!(m.key().starts_with(|c: char| c.is_ascii_lowercase()));
            assert!(MODELS[..i].iter().all(|o| o.key() != m.key()));
            assert!(by_key(m.key()).is_some());
        }
    }
}
