//! Readings of one launch for the page: the probed point and the rows of
//! the data table. Pure data from the solved models (no drawing).

use crate::physics::{clamp, Models};
use serde::Serialize;

/// A probed point: the RK4 state at a slope angle, and the analytic (10) x, y, t there.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Probe {
    /// Time, s.
    pub t: f64,
    /// x, m.
    pub x: f64,
    /// y, m.
    pub y: f64,
    /// Speed, m/s.
    pub v: f64,
    /// Slope angle, degrees.
    pub theta: f64,
    /// The analytic model at the same theta.
    pub analytic: ProbeAnalytic,
}

/// The analytic side of a probe: x, y, t by (10), and V by the closed form (2),
/// which the analytic model takes as exact (only f(theta) is approximated).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ProbeAnalytic {
    /// m
    pub x: f64,
    /// m
    pub y: f64,
    /// s
    pub t: f64,
    /// m/s
    pub v: f64,
}

/// The RK4 state at slope angle `theta_deg`, linearly interpolated between the
/// two steps around it (theta decreases monotonically along the flight), and
/// clamped to the integrated flight.
pub fn probe(models: &Models, theta_deg: f64) -> Option<Probe> {
    let s = &models.numeric.samples;
    let (first, last) = (s.first()?, s.last()?);
    let th = clamp(theta_deg.to_radians(), last.theta, first.theta);
    let i = s.partition_point(|p| p.theta > th).clamp(1, s.len() - 1);
    let (a, b) = (&s[i - 1], &s[i]);
    let w = if a.theta == b.theta {
        0.0
    } else {
        (a.theta - th) / (a.theta - b.theta)
    };
    let lerp = |p: f64, q: f64| p + w * (q - p);
    let an = models.analytic.state(th);
    Some(Probe {
        t: lerp(a.t, b.t),
        x: lerp(a.x, b.x),
        y: lerp(a.y, b.y),
        v: lerp(a.v, b.v),
        // The angle as given unless it was clamped (no radian round trip).
        theta: if th == theta_deg.to_radians() {
            theta_deg
        } else {
            th.to_degrees()
        },
        analytic: ProbeAnalytic {
            x: an[0],
            y: an[1],
            t: an[2],
            v: models.exact.speed(th),
        },
    })
}

/// One row of the data-table view.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Row {
    /// s
    pub t: f64,
    /// m
    pub x: f64,
    /// m
    pub y: f64,
    /// m/s
    pub v: f64,
    /// degrees
    pub theta: f64,
    /// m, by (10)
    pub analytic_x: f64,
    /// m, by (10)
    pub analytic_y: f64,
    /// s, by (10)
    pub analytic_t: f64,
}

/// `n` rows for a lab-report table: the RK4 steps nearest to `n` times evenly
/// spaced from the launch to the impact (actual integration steps, not
/// interpolations), with the analytic x, y, t at the same theta.
pub fn rows(models: &Models, n: usize) -> Vec<Row> {
    let s = &models.numeric.samples;
    let n = n.clamp(2, 1000);
    let end = models.numeric.impact.t;
    let mut out: Vec<Row> = Vec::with_capacity(n);
    let mut i = 0;
    for j in 0..n {
        let target = end * j as f64 / (n - 1) as f64;
        while i + 1 < s.len() && (s[i + 1].t - target).abs() <= (s[i].t - target).abs() {
            i += 1;
        }
        let p = &s[i];
        if out.last().is_some_and(|r| r.t == p.t) {
            continue;
        }
        let a = models.analytic.state(p.theta);
        out.push(Row {
            t: p.t,
            x: p.x,
            y: p.y,
            v: p.v,
            theta: p.theta.to_degrees(),
            analytic_x: a[0],
            analytic_y: a[1],
            analytic_t: a[2],
        });
    }
    out
}

/// The RK4 state at time `t` (s), linearly interpolated between the two steps
/// around it and clamped to [0, T]: the flight in motion. Returns
/// `(x, y, vx, vy)`, m and m/s.
pub fn at_time(models: &Models, t: f64) -> Option<(f64, f64, f64, f64)> {
    let s = &models.numeric.samples;
    let end = models.numeric.impact.t;
    let t = clamp(t, 0.0, if end.is_finite() { end } else { 0.0 });
    let i = s
        .partition_point(|p| p.t < t)
        .clamp(1, s.len().checked_sub(1)?);
    let (a, b) = (&s[i - 1], &s[i]);
    let w = if b.t > a.t {
        (t - a.t) / (b.t - a.t)
    } else {
        0.0
    };
    let lerp = |p: f64, q: f64| p + w * (q - p);
    let (v, th) = (lerp(a.v, b.v), lerp(a.theta, b.theta));
    Some((lerp(a.x, b.x), lerp(a.y, b.y), v * th.cos(), v * th.sin()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::{Launch, Trajectory};

    #[test]
    fn probe_interpolates_and_clamps() {
        let m = Models::new(&Launch::figure_4());
        let apex = probe(&m, 0.0).unwrap();
        assert!((apex.y - m.numeric.apex.y).abs() < 1e-3, "{apex:?}");
        assert!((apex.analytic.y - m.analytic.apex().y).abs() < 1e-9);
        let top = probe(&m, 80.0).unwrap();
        assert_eq!((top.x, top.y, top.t), (0.0, 0.0, 0.0));
    }

    #[test]
    fn the_flight_in_time_starts_at_the_launch_and_ends_on_the_ground() {
        let m = Models::new(&Launch::figure_4());
        let (x, y, vx, vy) = at_time(&m, 0.0).unwrap();
        let c = 45f64.to_radians().cos();
        assert_eq!((x, y), (0.0, 0.0));
        assert!((vx - 120.0 * c).abs() < 1e-9 && (vy - 120.0 * c).abs() < 1e-9);
        let end = at_time(&m, 1e9).unwrap();
        assert!(
            (end.0 - m.numeric.impact.x).abs() < 0.05 && end.1.abs() < 0.05,
            "{end:?}"
        );
        let apex = at_time(&m, m.numeric.apex.t).unwrap();
        assert!(
            apex.3.abs() < 0.05 && (apex.1 - m.numeric.apex.y).abs() < 1e-3,
            "{apex:?}"
        );
    }

    #[test]
    fn rows_run_from_launch_to_impact() {
        let m = Models::new(&Launch::figure_4());
        let r = rows(&m, 25);
        assert_eq!(r.len(), 25);
        assert!(r.windows(2).all(|w| w[1].t > w[0].t && w[1].x > w[0].x));
        assert_eq!((r[0].t, r[0].x, r[0].y), (0.0, 0.0, 0.0));
        let last = r[24];
        assert!((last.t - m.numeric.impact.t).abs() < 0.05, "{last:?}");
        assert!(last.y.abs() < 2.0, "{last:?}");
    }
}
