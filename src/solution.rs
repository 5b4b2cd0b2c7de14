//! The one serializable result shared by `examples/solve` (JSON on stdout) and
//! the widget's JavaScript `solve()` (a plain JS object): same type, same schema.
//!
//! ```text
//! {"params":{"v0","theta0","k","g"},
//!  "asymptote":{"analytic","numeric","exact","formula12","formula13"},
//!  "apex":{"analytic":{"x","y","t"},"numeric":{..},"exact":{..}},
//!  "impact":{"analytic":{"x","t","theta"},"numeric":{..},"exact":{..}},
//!  "at":[{"theta","analytic":{"x","y","t"},"exact":{"x","y","t"}}, ..],
//!  "working":{"alpha1", .., "B3"}}
//! ```
//!
//! Units: metres, seconds, degrees.

use crate::physics::analytic::{Analytic, Coefficients};
use crate::physics::exact::Exact;
use crate::physics::literature::{formula_12, formula_13};
use crate::physics::numeric::Numeric;
use crate::physics::{Impact, Launch, ParamError, Point, Trajectory};
use serde::Serialize;
use std::fmt;

/// The launch, in API units (theta0 in degrees).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Params {
    /// m/s
    pub v0: f64,
    /// degrees
    pub theta0: f64,
    /// s^2/m^2
    pub k: f64,
    /// m/s^2
    pub g: f64,
}

/// x_as by every method, m.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Asymptotes {
    /// Formula (11).
    pub analytic: f64,
    /// RK4.
    pub numeric: f64,
    /// Quadrature.
    pub exact: f64,
    /// Formula (12).
    pub formula12: f64,
    /// Formula (13).
    pub formula13: f64,
}

/// One quantity by the three models.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ByModel<T> {
    /// The paper's formulas.
    pub analytic: T,
    /// RK4.
    pub numeric: T,
    /// Quadrature.
    pub exact: T,
}

/// x, y, t at a requested theta by the analytic and exact models.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct AtTheta {
    /// degrees
    pub theta: f64,
    /// (10)
    pub analytic: Point,
    /// (3)
    pub exact: Point,
}

/// The whole result.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Solution {
    /// The launch.
    pub params: Params,
    /// x_as.
    pub asymptote: Asymptotes,
    /// H, x_a, t_a.
    pub apex: ByModel<Point>,
    /// L, T, theta_d.
    pub impact: ByModel<Impact>,
    /// Requested angles.
    pub at: Vec<AtTheta>,
    /// The coefficients behind (11), for the "working" panel.
    pub working: Coefficients,
}

/// Why `solve` failed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SolveError {
    /// A launch parameter is invalid.
    Param(ParamError),
    /// A requested angle is not in (-90, theta0] degrees.
    At {
        /// Position in the list.
        index: usize,
        /// The value given.
        value: f64,
        /// theta0, degrees.
        theta0: f64,
    },
}

impl fmt::Display for SolveError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SolveError::Param(e) => e.fmt(f),
            SolveError::At {
                index,
                value,
                theta0,
            } => write!(
                f,
                "at[{index}] must be in (-90, {theta0}] degrees (theta0), got {value}"
            ),
        }
    }
}

impl std::error::Error for SolveError {}

impl From<ParamError> for SolveError {
    fn from(e: ParamError) -> Self {
        SolveError::Param(e)
    }
}

/// The three models of one launch, computed once and shared by the readouts
/// and the charts.
#[derive(Debug, Clone)]
pub struct Models {
    /// The launch.
    pub launch: Launch,
    /// (6)-(11).
    pub analytic: Analytic,
    /// RK4.
    pub numeric: Numeric,
    /// (3).
    pub exact: Exact,
}

impl Models {
    /// Solves a launch by all three models.
    pub fn new(launch: &Launch) -> Self {
        Models {
            launch: *launch,
            analytic: Analytic::new(launch),
            numeric: Numeric::solve(launch),
            exact: Exact::new(launch),
        }
    }

    /// The serializable summary, with x, y, t at the angles `at` (degrees).
    ///
    /// # Errors
    /// [`SolveError::At`] if an angle is not in (-90, theta0].
    pub fn solution(&self, at: &[f64]) -> Result<Solution, SolveError> {
        let th0 = self.launch.theta0_deg();
        let point = |m: &dyn Trajectory, th: f64| Point {
            x: m.x(th),
            y: m.y(th),
            t: m.t(th),
        };
        let at = at
            .iter()
            .enumerate()
            .map(|(index, &value)| {
                if value.is_finite() && value > -90.0 && value <= th0 {
                    let th = value.to_radians();
                    Ok(AtTheta {
                        theta: value,
                        analytic: point(&self.analytic, th),
                        exact: point(&self.exact, th),
                    })
                } else {
                    Err(SolveError::At {
                        index,
                        value,
                        theta0: th0,
                    })
                }
            })
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Solution {
            params: Params {
                v0: self.launch.v0(),
                theta0: th0,
                k: self.launch.k(),
                g: self.launch.g(),
            },
            asymptote: Asymptotes {
                analytic: self.analytic.asymptote(),
                numeric: self.numeric.asymptote,
                exact: self.exact.asymptote(),
                formula12: formula_12(&self.launch),
                formula13: formula_13(&self.launch).x_as,
            },
            apex: ByModel {
                analytic: self.analytic.apex(),
                numeric: self.numeric.apex,
                exact: self.exact.apex(),
            },
            impact: ByModel {
                analytic: self.analytic.impact(),
                numeric: self.numeric.impact,
                exact: self.exact.impact(),
            },
            at,
            working: self.analytic.coefficients(),
        })
    }
}

/// Validates, solves and summarises in one call.
///
/// # Errors
/// [`SolveError`] naming the bad parameter.
///
/// # Examples
/// ```
/// use projectile_widget::solution::solve;
/// let s = solve(120.0, 45.0, 0.000625, 9.81, &[]).unwrap();
/// assert_eq!(format!("{:.1}", s.asymptote.analytic), "293.9");
/// assert_eq!(format!("{:.1}", s.asymptote.exact), "294.7");
/// ```
pub fn solve(v0: f64, theta0: f64, k: f64, g: f64, at: &[f64]) -> Result<Solution, SolveError> {
    let launch = Launch::new(v0, theta0, k, g)?;
    Models::new(&launch).solution(at)
}
