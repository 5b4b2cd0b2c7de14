//! The drag-free parabola (k = 0): for comparison, and as the whole model
//! where there is no air (the Moon, or rho = 0 in ball mode):
//!
//! ```text
//! y(x) = x tan(theta0) - g x^2 / (2 V0^2 cos^2(theta0)),   range = V0^2 sin(2 theta0) / g
//! t_a = V0 sin(theta0) / g,   H = V0^2 sin^2(theta0) / (2 g),   x_a = V0^2 sin(2 theta0) / (2 g)
//! from a height h0, with w = sqrt(V0^2 sin^2(theta0) + 2 g h0):
//! T = (V0 sin(theta0) + w) / g,   L = V0 cos(theta0) T,   theta_d = -atan(w / (V0 cos(theta0)))
//! ```

use super::params::{check, Launch, ParamError};
use super::{Impact, Point};
use crate::schema::{Param, Values};

/// The vacuum range V0^2 sin(2 theta0) / g, m.
pub fn range(launch: &Launch) -> f64 {
    let v0 = launch.v0();
    v0 * v0 * (2.0 * launch.theta0()).sin() / launch.g()
}

/// `n + 1` points (x, y) of the vacuum parabola for x evenly spaced on [0, x_end].
pub fn parabola(launch: &Launch, x_end: f64, n: usize) -> Vec<(f64, f64)> {
    let (v0, th, g) = (launch.v0(), launch.theta0(), launch.g());
    let (c, t) = (th.cos(), th.tan());
    let n = n.max(1);
    (0..=n)
        .map(|i| {
            let x = x_end * i as f64 / n as f64;
            (x, x * t - g * x * x / (2.0 * v0 * v0 * c * c))
        })
        .collect()
}

/// A drag-free launch: V0, theta0, g and h0 validated as [`Launch`] validates
/// them (k is not used), and its closed-form flight.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Vacuum {
    values: Values,
    theta0: f64,
}

impl Vacuum {
    /// Validates every parameter but k (which is set to 0 in [`Vacuum::values`]).
    ///
    /// # Errors
    /// [`ParamError`] for the first parameter that is not finite, not in its
    /// domain, or outside its supported range.
    pub fn from_values(values: Values) -> Result<Self, ParamError> {
        let given = || values.iter().filter(|(p, _)| *p != Param::K);
        for (param, value) in given() {
            check(param, value)?;
        }
        for (param, value) in given() {
            if !param.spec().supported.contains(value) {
                return Err(ParamError::Unsupported { param, value });
            }
        }
        Ok(Vacuum {
            values: values.with(Param::K, 0.0),
            theta0: values[Param::Theta0].to_radians(),
        })
    }

    /// The parameters, k = 0.
    pub fn values(&self) -> &Values {
        &self.values
    }

    fn parts(&self) -> (f64, f64, f64, f64, f64) {
        let v = &self.values;
        let (s, c) = self.theta0.sin_cos();
        (
            v[Param::V0] * s,
            v[Param::V0] * c,
            v[Param::G],
            v[Param::H0],
            s,
        )
    }

    /// The apex: x_a, H, t_a.
    pub fn apex(&self) -> Point {
        let (vy, vx, g, _, _) = self.parts();
        let t = vy / g;
        Point {
            x: vx * t,
            y: vy * vy / (2.0 * g),
            t,
        }
    }

    /// The impact on y = -h0: L, T, theta_d (degrees).
    pub fn impact(&self) -> Impact {
        let (vy, vx, g, h0, _) = self.parts();
        let w = (vy * vy + 2.0 * g * h0).sqrt();
        let t = (vy + w) / g;
        Impact {
            x: vx * t,
            t,
            theta: -(w / vx).atan().to_degrees(),
        }
    }

    /// Position (x, y) and velocity (vx, vy) at time `t`.
    pub fn at_time(&self, t: f64) -> (f64, f64, f64, f64) {
        let (vy, vx, g, _, _) = self.parts();
        (vx * t, vy * t - 0.5 * g * t * t, vx, vy - g * t)
    }

    /// `n + 1` samples (t, x, y, V, theta in degrees), evenly spaced in time
    /// from the launch to the impact.
    pub fn samples(&self, n: usize) -> Vec<[f64; 5]> {
        let n = n.max(1);
        let end = self.impact().t;
        (0..=n)
            .map(|i| {
                let t = end * i as f64 / n as f64;
                let (x, y, vx, vy) = self.at_time(t);
                [t, x, y, vx.hypot(vy), vy.atan2(vx).to_degrees()]
            })
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_closed_forms_agree_with_the_motion() {
        let v = Values::defaults()
            .with(Param::Theta0, 30.0)
            .with(Param::H0, 20.0);
        let f = Vacuum::from_values(v).unwrap();
        let (a, i) = (f.apex(), f.impact());
        // At 30 deg, V0 sin = 60: t_a = 60/g, H = 3600/(2g).
        assert!((a.t - 60.0 / 9.81).abs() < 1e-12);
        assert!((a.y - 1800.0 / 9.81).abs() < 1e-10);
        let (x, y, vx, vy) = f.at_time(i.t);
        assert!((y + 20.0).abs() < 1e-9, "lands on y = -h0: {y}");
        assert!((x - i.x).abs() < 1e-9);
        assert!((vy.atan2(vx).to_degrees() - i.theta).abs() < 1e-12);
        let (_, ya, _, vya) = f.at_time(a.t);
        assert!((ya - a.y).abs() < 1e-9 && vya.abs() < 1e-12);
        // Energy: V at impact^2 = V0^2 + 2 g h0.
        let vi = vx.hypot(vy);
        assert!((vi * vi - (120.0f64.powi(2) + 2.0 * 9.81 * 20.0)).abs() < 1e-8);
        assert_eq!(f.values()[Param::K], 0.0);
        // From the ground the range is the textbook V0^2 sin(2 theta0) / g.
        let ground = Vacuum::from_values(Values::defaults()).unwrap();
        let r = ground.impact().x;
        assert!((r - range(&Launch::figure_4())).abs() < 1e-9);
        assert!((ground.impact().theta + 45.0).abs() < 1e-12);
    }

    #[test]
    fn it_validates_all_but_k() {
        let bad = Values::defaults().with(Param::G, -1.0);
        assert_eq!(Vacuum::from_values(bad).unwrap_err().param(), Param::G);
        assert!(Vacuum::from_values(Values::defaults().with(Param::K, 0.0)).is_ok());
    }

    #[test]
    fn the_parabola_lands_at_the_vacuum_range() {
        let l = Launch::figure_4();
        let r = range(&l);
        assert!((r - 120.0 * 120.0 / 9.81).abs() < 1e-9);
        let p = parabola(&l, r, 10);
        assert!(p[10].1.abs() < 1e-9 && p[0] == (0.0, 0.0));
        assert!((p[5].1 - r / 4.0).abs() < 1e-9, "apex r/4 at 45 deg");
    }
}
