//! x_as(theta0) for fixed V0, k, g: the data behind Figures 5-7.

use super::analytic::Analytic;
use super::exact::Exact;
use super::literature::{formula_12, formula_13};
use super::numeric::{Numeric, STEP_FRACTION};
use super::params::{Launch, ParamError};
use super::Trajectory;
use serde::Serialize;

/// How x_as is computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
pub enum Method {
    /// Formula (11).
    Analytic,
    /// RK4.
    Numeric,
    /// Quadrature of (3).
    Exact,
    /// Formula (12).
    Formula12,
    /// Formula (13).
    Formula13,
}

impl Method {
    /// Every method, in legend order.
    pub const ALL: [Method; 5] = [
        Method::Exact,
        Method::Analytic,
        Method::Numeric,
        Method::Formula12,
        Method::Formula13,
    ];

    /// x_as for one launch.
    pub fn asymptote(self, launch: &Launch) -> f64 {
        match self {
            Method::Analytic => Analytic::new(launch).asymptote_11(),
            Method::Numeric => Numeric::solve_with(launch, STEP_FRACTION, false).asymptote,
            Method::Exact => Exact::new(launch).asymptote(),
            Method::Formula12 => formula_12(launch),
            Method::Formula13 => formula_13(launch).x_as,
        }
    }
}

/// `n` launch angles evenly spaced over [0.5, 89.5] degrees (the supported range).
pub fn theta0_grid(n: usize) -> Vec<f64> {
    let n = n.max(2);
    (0..n)
        .map(|i| 0.5 + 89.0 * i as f64 / (n - 1) as f64)
        .collect()
}

/// `(theta0 in degrees, x_as)` over `grid` for the launch's V0, k and g.
///
/// # Errors
/// [`ParamError`] if a grid angle is not in (0, 90).
pub fn sweep(base: &Launch, grid: &[f64], method: Method) -> Result<Vec<(f64, f64)>, ParamError> {
    grid.iter()
        .map(|&th| Ok((th, method.asymptote(&base.with_theta0(th)?))))
        .collect()
}
