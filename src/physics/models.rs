//! The three models of one launch, solved once and shared by the readouts,
//! the charts, the probe and the export.

use super::analytic::Analytic;
use super::exact::Exact;
use super::numeric::Numeric;
use super::params::Launch;

/// One launch solved by the analytic formulas, RK4 and the quadrature.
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
}
