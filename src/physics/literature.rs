//! The asymptote formulas of section 6 that the paper compares with (11).
//!
//! (12), from reference [1] of the paper (heuristic), with e = 2.71828...:
//!
//! ```text
//! x_as = cos(theta0)/(g k) * ((sqrt(pi/2)/e)/(V0 sqrt k) + V0 sqrt k) / (1/(V0 sqrt k) + V0 sqrt k)
//!        * ln(1 + e V0 sqrt k)                                                    (12)
//! ```
//!
//! (13), from reference [2]:
//!
//! ```text
//! x_as = L + (1/(2 g k)) ln[ (e^2 V1/V2)^(cos theta_d) (V1 sqrt k)^(cos theta2) ]      (13)
//! L = Va T,  Va = V(0),  T = 2 sqrt(2H/g),  H = V0^2 sin^2(theta0) / (g (2 + k V0^2 sin theta0)),
//! x_a = sqrt(L H cot theta0),  theta_d = -arctan[L H / (L - x_a)^2],
//! V1 = V(theta_d),  theta2 = (theta_d - pi/2)/2,  V2 = V(theta2).
//! ```
//!
//! In (13) the exponent "theta1" of the paper is theta_d, the impact angle that (13)
//! itself computes (not the theta1 = -theta0/2 - pi/4 of section 4), and V is the
//! exact speed (2). The logarithm is expanded, `cos(theta_d) (2 + ln(V1/V2)) +
//! cos(theta2) ln(V1 sqrt k)`, so no power can overflow.

use super::drag::Drag;
use super::params::Launch;
use std::f64::consts::{E, FRAC_PI_2};

/// Formula (12).
pub fn formula_12(launch: &Launch) -> f64 {
    let (g, k) = (launch.g(), launch.k());
    let p = launch.speed_ratio();
    let ratio = ((FRAC_PI_2.sqrt() / E) / p + p) / (1.0 / p + p);
    launch.theta0().cos() / (g * k) * ratio * (E * p).ln_1p()
}

/// The intermediate quantities of (13), as the paper defines them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Formula13 {
    /// H, m.
    pub h: f64,
    /// T, s.
    pub t: f64,
    /// L, m.
    pub l: f64,
    /// x_a, m.
    pub x_a: f64,
    /// theta_d, radians.
    pub theta_d: f64,
    /// The asymptote by (13), m.
    pub x_as: f64,
}

/// Formula (13) with its intermediate quantities.
pub fn formula_13(launch: &Launch) -> Formula13 {
    let drag = Drag::new(launch);
    let (g, k, v0, th0) = (launch.g(), launch.k(), launch.v0(), launch.theta0());
    let s0 = th0.sin();
    let h = v0 * v0 * s0 * s0 / (g * (2.0 + k * v0 * v0 * s0));
    let t = 2.0 * (2.0 * h / g).sqrt();
    let l = drag.speed(0.0) * t;
    let x_a = (l * h / th0.tan()).sqrt();
    let theta_d = -(l * h / ((l - x_a) * (l - x_a))).atan();
    let v1 = drag.speed(theta_d);
    let theta2 = 0.5 * (theta_d - FRAC_PI_2);
    let v2 = drag.speed(theta2);
    let log = theta_d.cos() * (2.0 + (v1 / v2).ln()) + theta2.cos() * (v1 * k.sqrt()).ln();
    Formula13 {
        h,
        t,
        l,
        x_a,
        theta_d,
        x_as: l + log / (2.0 * g * k),
    }
}
