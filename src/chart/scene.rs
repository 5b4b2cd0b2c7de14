//! Everything the four charts draw, computed once per launch from the models.
//! Pure data (no drawing), so it is tested natively.

use crate::physics::analytic::Analytic;
use crate::physics::drag::f;
use crate::physics::exact::Exact;
use crate::physics::literature::{formula_12, formula_13};
use crate::physics::numeric::{Numeric, Sample};
use crate::physics::sweep::theta0_grid;
use crate::physics::{Launch, Point, Trajectory};
use crate::solution::Models;
use std::f64::consts::FRAC_PI_2;

/// How many analytic dots a curve gets.
pub const DOTS: usize = 60;
/// Vertices of a drawn RK4 curve.
pub const LINE_POINTS: usize = 400;
/// Relative tolerance of the sweep's quadratures (a pixel is ~1e-3 of the axis).
pub const SWEEP_TOLERANCE: f64 = 1e-8;
/// Angles of the "compare" overlay: the paper's Figure 2.
pub const COMPARE_ANGLES: [f64; 3] = [20.0, 50.0, 80.0];
/// Launch angles of the x_as(theta0) sweep.
pub const SWEEP_POINTS: usize = 91;

/// One launch's curves for the trajectory chart.
#[derive(Debug, Clone, PartialEq)]
pub struct Curve {
    /// theta0, degrees.
    pub theta0: f64,
    /// RK4 (x, y), every step.
    pub numeric: Vec<(f64, f64)>,
    /// Analytic (x, y) at the angles of evenly spaced RK4 samples.
    pub analytic: Vec<(f64, f64)>,
}

impl Curve {
    /// RK4 polyline and analytic dots for one solved launch.
    pub fn new(analytic: &Analytic, numeric: &Numeric) -> Self {
        let line = polyline(&numeric.samples).map(|s| (s.x, s.y)).collect();
        let dots = spaced(&numeric.samples, DOTS)
            .map(|s| {
                let p = analytic.state(s.theta);
                (p[0], p[1])
            })
            .collect();
        Curve {
            theta0: analytic.launch().theta0_deg(),
            numeric: line,
            analytic: dots,
        }
    }
}

/// Vertices for drawing an RK4 curve: [`LINE_POINTS`] samples evenly spaced
/// in arc length, plus the last one. A step is far shorter than a pixel, and
/// a software canvas pays for every vertex of an antialiased path.
fn polyline(samples: &[Sample]) -> impl Iterator<Item = &Sample> {
    spaced(samples, LINE_POINTS).chain(samples.last())
}

/// `n` samples evenly spaced in normalised arc length (x and y each scaled by
/// their span), so dots are spread evenly along the drawn curve.
pub fn spaced(samples: &[Sample], n: usize) -> impl Iterator<Item = &Sample> {
    let (x0, x1) = span(samples.iter().map(|s| s.x));
    let (y0, y1) = span(samples.iter().map(|s| s.y.max(-(x1 - x0))));
    let (sx, sy) = (1.0 / (x1 - x0).max(1e-300), 1.0 / (y1 - y0).max(1e-300));
    let mut arc = Vec::with_capacity(samples.len());
    let mut total = 0.0;
    for w in samples.windows(2) {
        arc.push(total);
        total += ((w[1].x - w[0].x) * sx).hypot((w[1].y - w[0].y) * sy);
    }
    arc.push(total);
    let mut next = 0.0;
    let step = total / n as f64;
    samples
        .iter()
        .zip(arc)
        .filter(move |(_, a)| {
            if *a >= next {
                next += step;
                true
            } else {
                false
            }
        })
        .map(|(s, _)| s)
}

fn span(values: impl Iterator<Item = f64>) -> (f64, f64) {
    values.fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
        (lo.min(v), hi.max(v))
    })
}

/// x_as(theta0) by each method, for the sweep chart.
#[derive(Debug, Clone, PartialEq)]
pub struct Sweep {
    /// (V0, k, g) the sweep was computed for.
    pub key: (f64, f64, f64),
    /// (theta0 deg, x_as) by quadrature.
    pub exact: Vec<(f64, f64)>,
    /// By (11).
    pub analytic: Vec<(f64, f64)>,
    /// By (12).
    pub formula12: Vec<(f64, f64)>,
    /// By (13).
    pub formula13: Vec<(f64, f64)>,
}

impl Sweep {
    /// Computes the sweep for the launch's V0, k and g. RK4 is left out: the
    /// quadrature is the reference, and (11)-(13) are what the chart compares.
    pub fn new(launch: &Launch) -> Self {
        let mut s = Sweep {
            key: (launch.v0(), launch.k(), launch.g()),
            exact: Vec::new(),
            analytic: Vec::new(),
            formula12: Vec::new(),
            formula13: Vec::new(),
        };
        for th in theta0_grid(SWEEP_POINTS) {
            let Ok(l) = launch.with_theta0(th) else {
                continue;
            };
            s.exact
                .push((th, Exact::new(&l).asymptote_to(SWEEP_TOLERANCE)));
            s.analytic.push((th, Analytic::new(&l).asymptote_11()));
            s.formula12.push((th, formula_12(&l)));
            s.formula13.push((th, formula_13(&l).x_as));
        }
        s
    }

    /// Whether this sweep belongs to the launch (theta0 does not matter).
    pub fn fits(&self, launch: &Launch) -> bool {
        self.key == (launch.v0(), launch.k(), launch.g())
    }
}

/// All chart data for one launch.
#[derive(Debug, Clone)]
pub struct Scene {
    /// The launch.
    pub launch: Launch,
    /// The main trajectory.
    pub main: Curve,
    /// The compare overlay (empty unless asked for).
    pub compare: Vec<Curve>,
    /// The vacuum parabola (empty unless asked for).
    pub vacuum: Vec<(f64, f64)>,
    /// x_as by (11), RK4 and quadrature.
    pub asymptote: (f64, f64, f64),
    /// Apex and impact (RK4).
    pub apex: Point,
    /// Impact x (RK4).
    pub impact_x: f64,
    /// x(theta) by RK4: (theta deg, x).
    pub angle_numeric: Vec<(f64, f64)>,
    /// x(theta) by (10): (theta deg, x).
    pub angle_analytic: Vec<(f64, f64)>,
    /// f(theta) exact, (theta deg, f).
    pub f_exact: Vec<(f64, f64)>,
    /// f2 on [theta1, theta0].
    pub f2: Vec<(f64, f64)>,
    /// f3 on (-90, theta1].
    pub f3: Vec<(f64, f64)>,
    /// theta1, degrees.
    pub theta1: f64,
    /// Lowest angle shown on the approximation chart, degrees.
    pub f_floor: f64,
}

/// What to overlay.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Overlays {
    /// The vacuum parabola.
    pub vacuum: bool,
    /// theta0 = 20, 50, 80 degrees (Figure 2).
    pub compare: bool,
}

impl Scene {
    /// Builds every series from solved models.
    pub fn new(models: &Models, overlays: Overlays) -> Self {
        let l = models.launch;
        let (a, n) = (&models.analytic, &models.numeric);
        let main = Curve::new(a, n);
        let compare = if overlays.compare {
            COMPARE_ANGLES
                .iter()
                .filter_map(|&th| l.with_theta0(th).ok())
                .map(|c| Curve::new(&Analytic::new(&c), &Numeric::solve(&c)))
                .collect()
        } else {
            Vec::new()
        };
        let vacuum = if overlays.vacuum {
            let (v0, th, g) = (l.v0(), l.theta0(), l.g());
            // Over the drag trajectory's own x range (to 1.06 x_as, the chart's
            // right edge): in vacuum the ball would fly far past it.
            let range = v0 * v0 * (2.0 * th).sin() / g;
            let x_end = (1.06 * n.asymptote.max(a.asymptote_11())).min(1.3 * range);
            let (c, t) = (th.cos(), th.tan());
            (0..=100)
                .map(|i| {
                    let x = x_end * i as f64 / 100.0;
                    (x, x * t - g * x * x / (2.0 * v0 * v0 * c * c))
                })
                .collect()
        } else {
            Vec::new()
        };
        let angle_numeric = polyline(&n.samples)
            .map(|s| (s.theta.to_degrees(), s.x))
            .collect();
        let th0 = l.theta0();
        let angle_analytic = (0..=DOTS)
            .map(|i| {
                let th = th0 - (th0 + FRAC_PI_2 - 1e-6) * i as f64 / DOTS as f64;
                (th.to_degrees(), a.x(th))
            })
            .collect();
        let theta1 = a.theta1().to_degrees();
        // Show f3's interval down to where f reaches 4 f(theta1): below that
        // f plunges to -infinity and would squash the rest of the chart.
        let f_floor = {
            let target = 4.0 * f(a.theta1());
            let (mut lo, mut hi) = (-89.5f64.to_radians(), a.theta1());
            for _ in 0..60 {
                let mid = 0.5 * (lo + hi);
                if f(mid) < target {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            hi.to_degrees().min(theta1 - 0.5)
        };
        // m + 1 angles (degrees) from hi down to lo, and a function of theta on them.
        let curve = |lo: f64, hi: f64, m: usize, g: &dyn Fn(f64) -> f64| -> Vec<(f64, f64)> {
            (0..=m)
                .map(|i| {
                    let d = hi - (hi - lo) * i as f64 / m as f64;
                    (d, g(d.to_radians()))
                })
                .collect()
        };
        let th0d = l.theta0_deg();
        Scene {
            launch: l,
            main,
            compare,
            vacuum,
            asymptote: (a.asymptote_11(), n.asymptote, models.exact.asymptote()),
            apex: n.apex,
            impact_x: n.impact.x,
            angle_numeric,
            angle_analytic,
            f_exact: curve(f_floor, th0d, 200, &f),
            f2: curve(theta1, th0d, 40, &|r| a.f_approx(r.max(a.theta1()))),
            f3: curve(f_floor, theta1, 12, &|r| {
                a.f_approx(r.min(a.theta1() - 1e-12))
            }),
            theta1,
            f_floor,
        }
    }
}

/// A probed point: the RK4 state at a slope angle, and the analytic (10) x, y, t there.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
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
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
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
    let th = theta_deg.to_radians().clamp(last.theta, first.theta);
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
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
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

#[cfg(test)]
mod tests {
    use super::*;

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

    #[test]
    fn scene_has_every_series() {
        let m = Models::new(&Launch::figure_4());
        let s = Scene::new(
            &m,
            Overlays {
                vacuum: true,
                compare: true,
            },
        );
        assert_eq!(s.compare.len(), 3);
        assert!(!s.vacuum.is_empty() && !s.f2.is_empty() && !s.f3.is_empty());
        assert!((50..=70).contains(&s.main.analytic.len()));
        let sweep = Sweep::new(&m.launch);
        assert_eq!(sweep.exact.len(), SWEEP_POINTS);
        assert!(sweep.fits(&m.launch));
    }
}
