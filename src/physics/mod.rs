//! Pure physics: no browser, no drawing. Built and tested natively.
//!
//! The model is system (1) of Chudinov, Eltyshev and Barykin, "Analytical
//! construction of the projectile motion trajectory in midair":
//!
//! ```text
//! dV/dt = -g sin(theta) - g k V^2,   dtheta/dt = -g cos(theta)/V,
//! dx/dt = V cos(theta),              dy/dt = V sin(theta)                    (1)
//! ```
//!
//! (drag R = m g k V^2, k = 1/V_term^2). Three solutions are offered, all as
//! functions of the slope angle theta on (-pi/2, theta0]:
//!
//! - [`analytic::Analytic`]: the paper's closed forms (6)-(11);
//! - [`numeric::Numeric`]: classic RK4 on (1) in time, with event location;
//! - [`exact::Exact`]: the quadratures (3) of the exact V(theta) (2), by adaptive
//!   Gauss-Kronrod to about 1e-13: the yardstick for the other two.
//!
//! [`models::Models`] holds all three for one launch. [`literature`] holds
//! the asymptote formulas (12) and (13) of section 6, [`sweep`] the x_as(theta0)
//! curves of Figures 5-7, and [`vacuum`] the drag-free parabola.

pub mod analytic;
pub mod drag;
pub mod exact;
pub mod literature;
pub mod models;
pub mod numeric;
pub mod params;
pub mod quadratic;
pub mod quadrature;
pub mod roots;
pub mod sweep;
pub mod vacuum;

pub use crate::schema::Param;
pub use models::Models;
pub use params::{Launch, ParamError, Reason};

use serde::Serialize;
use std::f64::consts::FRAC_PI_2;

/// A point of the trajectory: position (m) and time (s).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Point {
    /// Horizontal distance, m.
    pub x: f64,
    /// Height, m.
    pub y: f64,
    /// Time since launch, s.
    pub t: f64,
}

/// The impact on the launch level y = 0.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Impact {
    /// Range L, m.
    pub x: f64,
    /// Flight time T, s.
    pub t: f64,
    /// Impact angle theta_d, degrees (negative).
    pub theta: f64,
}

/// A solution given as functions of theta: the analytic and exact models.
pub trait Trajectory {
    /// The launch.
    fn launch(&self) -> &Launch;
    /// x(theta), m.
    fn x(&self, theta: f64) -> f64;
    /// y(theta), m.
    fn y(&self, theta: f64) -> f64;
    /// t(theta), s.
    fn t(&self, theta: f64) -> f64;
    /// dy/dtheta, for Newton's method on y(theta_d) = 0.
    fn dy_dtheta(&self, theta: f64) -> f64;
    /// The vertical asymptote x_as = x(-pi/2), m.
    fn asymptote(&self) -> f64;

    /// The apex: H = y(0), x_a = x(0), t_a = t(0) (section 6).
    fn apex(&self) -> Point {
        Point {
            x: self.x(0.0),
            y: self.y(0.0),
            t: self.t(0.0),
        }
    }

    /// The impact angle theta_d (radians) from y(theta_d) = 0 on (-pi/2, 0).
    ///
    /// y(0) = H > 0 and y -> -inf as theta -> -pi/2, so a bracket exists; it is
    /// found by stepping theta towards -pi/2, then refined by safeguarded Newton.
    fn impact_angle(&self) -> f64 {
        let mut lo = -FRAC_PI_2 + 0.5;
        let mut gap = 0.5;
        while self.y(lo) > 0.0 && gap > 1e-15 {
            gap *= 0.1;
            lo = -FRAC_PI_2 + gap;
        }
        roots::newton_bracketed(|th| (self.y(th), self.dy_dtheta(th)), lo, 0.0, 1e-15).unwrap_or(lo)
    }

    /// The impact: theta_d, then L = x(theta_d) and T = t(theta_d).
    fn impact(&self) -> Impact {
        let th = self.impact_angle();
        Impact {
            x: self.x(th),
            t: self.t(th),
            theta: th.to_degrees(),
        }
    }
}
