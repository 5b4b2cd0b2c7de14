//! The exact reference: the quadratures (3) of the closed-form V(theta) (2).
//!
//! ```text
//! x = -(1/g) int_{theta0}^{theta} V^2 dtheta,   y = -(1/g) int V^2 tan(theta) dtheta,
//! t = -(1/g) int V / cos(theta) dtheta                                                 (3)
//! ```
//!
//! With `V^2 = 1/(k D)` (see [`super::drag`]):
//!
//! - x is integrated in theta: `x = (1/(g k)) int_theta^theta0 dtheta / D(theta)`; the
//!   integrand tends to 1/(g k) at -pi/2, so x_as = x(-pi/2) is a proper integral.
//! - y and t are integrated in `phi = asinh(tan theta)` (`dphi = dtheta / cos theta`):
//!   `y = (1/(g k)) int_phi^phi0 tanh(phi)/D dphi`, `t = (1/(g sqrt k)) int_phi^phi0 dphi/sqrt(D)`.
//!   Both integrands stay bounded as theta -> -pi/2 (phi -> -inf), where y and t
//!   diverge only because the interval grows like ln(1/cos theta).
//!
//! Each integral is adaptive Gauss-Kronrod (G7-K15) to 1e-13 relative, with an
//! y is split at the apex so that each integrand keeps one sign.

use super::drag::Drag;
use super::params::Launch;
use super::quadrature::integrate;
use super::Trajectory;
use std::cell::OnceCell;
use std::f64::consts::FRAC_PI_2;

const REL_TOL: f64 = 1e-13;
const MAX_INTERVALS: usize = 4000;

/// The exact model for one launch.
#[derive(Debug, Clone)]
pub struct Exact {
    drag: Drag,
    phi0: f64,
    /// V_term^2 / g = 1/(g k): the length scale.
    scale: f64,
    /// The apex height H = y(0), computed on first use.
    height: OnceCell<f64>,
    /// x_as, computed on first use (the readouts and the charts both ask).
    x_as: OnceCell<f64>,
}

impl Exact {
    /// Prepares the quadratures for a launch.
    pub fn new(launch: &Launch) -> Self {
        Exact {
            drag: Drag::new(launch),
            phi0: launch.theta0().tan().asinh(),
            scale: 1.0 / (launch.g() * launch.k()),
            height: OnceCell::new(),
            x_as: OnceCell::new(),
        }
    }

    /// The speed law (2).
    pub fn drag(&self) -> &Drag {
        &self.drag
    }

    /// V(theta), m/s.
    pub fn speed(&self, theta: f64) -> f64 {
        self.drag.speed(theta)
    }

    fn phi(theta: f64) -> f64 {
        theta.tan().asinh()
    }

    /// `(1/(g k)) int_phi^phi0 tanh/D dphi` for phi >= 0 (one sign).
    fn rise(&self, phi: f64) -> f64 {
        let d = &self.drag;
        self.scale
            * integrate(
                |p| p.tanh() / d.d_phi(p),
                phi,
                self.phi0,
                0.0,
                REL_TOL,
                MAX_INTERVALS,
            )
            .value
    }
}

impl Trajectory for Exact {
    fn launch(&self) -> &Launch {
        self.drag.launch()
    }

    fn x(&self, theta: f64) -> f64 {
        let d = &self.drag;
        let th0 = self.launch().theta0();
        self.scale
            * integrate(
                |th| 1.0 / d.d(th),
                theta.max(-FRAC_PI_2),
                th0,
                0.0,
                REL_TOL,
                MAX_INTERVALS,
            )
            .value
    }

    /// Split at the apex: `y = H - (1/(g k)) int_phi^0 (-tanh phi)/D dphi` below
    /// it. Each integrand keeps one sign, so relative tolerance is reachable;
    /// one integral across the apex is near 0 close to the impact, and a
    /// relative test on it never converges (it used every interval: 74 ms
    /// a call at V0 sqrt(k) = 100).
    fn y(&self, theta: f64) -> f64 {
        let phi = Self::phi(theta);
        if phi >= 0.0 {
            return self.rise(phi);
        }
        let d = &self.drag;
        let descent = integrate(
            |p| -p.tanh() / d.d_phi(p),
            phi,
            0.0,
            0.0,
            REL_TOL,
            MAX_INTERVALS,
        )
        .value;
        *self.height.get_or_init(|| self.rise(0.0)) - self.scale * descent
    }

    fn t(&self, theta: f64) -> f64 {
        let d = &self.drag;
        let l = self.launch();
        integrate(
            |p| 1.0 / d.d_phi(p).sqrt(),
            Self::phi(theta),
            self.phi0,
            0.0,
            REL_TOL,
            MAX_INTERVALS,
        )
        .value
            / (l.g() * l.k().sqrt())
    }

    /// `dy/dtheta = -V^2 tan(theta)/g`, exactly.
    fn dy_dtheta(&self, theta: f64) -> f64 {
        let v = self.speed(theta);
        -v * v * theta.tan() / self.launch().g()
    }

    fn asymptote(&self) -> f64 {
        *self.x_as.get_or_init(|| self.x(-FRAC_PI_2))
    }
}

impl Exact {
    /// x_as to a looser relative tolerance `rel_tol`: for plotting sweeps,
    /// where 1e-7 is far below a pixel and costs a fraction of 1e-13.
    pub fn asymptote_to(&self, rel_tol: f64) -> f64 {
        let d = &self.drag;
        self.scale
            * integrate(
                |th| 1.0 / d.d(th),
                -FRAC_PI_2,
                self.launch().theta0(),
                0.0,
                rel_tol,
                MAX_INTERVALS,
            )
            .value
    }
}
