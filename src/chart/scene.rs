//! The series the charts draw, prepared once per launch from the solved
//! models: which samples become vertices and dots, and over which window.
//! Pure data (no drawing, no physics of its own), so it is tested natively.

use crate::physics::analytic::Analytic;
use crate::physics::drag::f;
use crate::physics::numeric::{Numeric, Sample};
use crate::physics::roots::bisect;
use crate::physics::{vacuum, Launch, Models, Point, Trajectory};
use std::f64::consts::FRAC_PI_2;

/// How many analytic dots a curve gets.
pub const DOTS: usize = 60;
/// Vertices of a drawn RK4 curve.
pub const LINE_POINTS: usize = 400;
/// Angles of the "compare" overlay: the paper's Figure 2.
pub const COMPARE_ANGLES: [f64; 3] = [20.0, 50.0, 80.0];

/// A flight the student kept, drawn faded behind the current one.
#[derive(Debug, Clone, PartialEq)]
pub struct Kept {
    /// Its launch (V0, theta0, k, g, h0).
    pub values: crate::schema::Values,
    /// Its RK4 polyline (x, y).
    pub numeric: Vec<(f64, f64)>,
    /// Its ground, y = -h0.
    pub ground: f64,
}

impl Kept {
    /// The current flight of a scene, to keep.
    pub fn of(scene: &Scene) -> Self {
        Kept {
            values: *scene.launch.values(),
            numeric: scene.main.numeric.clone(),
            ground: scene.ground,
        }
    }
}

/// How many kept flights the trajectory chart shows (the oldest goes first).
pub const MAX_KEPT: usize = 5;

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
    /// The two-term (6)-(8) trajectory at the RK4 samples' angles (empty
    /// unless asked for).
    pub two_term: Vec<(f64, f64)>,
    /// Whether the trajectory chart shows the descent (far below the launch).
    pub descent: bool,
    /// x_as by (11), RK4 and quadrature.
    pub asymptote: (f64, f64, f64),
    /// Apex and impact (RK4).
    pub apex: Point,
    /// Impact x (RK4).
    pub impact_x: f64,
    /// The ground's y = -h0, m (0 for a launch from the ground).
    pub ground: f64,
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
    /// V(t) by RK4: (t, V), over [`Scene::speed_window`].
    pub speed_numeric: Vec<(f64, f64)>,
    /// V(t) by the analytic model: (t(theta) by (10), V(theta) by (2)).
    pub speed_analytic: Vec<(f64, f64)>,
    /// The time axis of the speed chart, s: past the impact until V is
    /// within 2 % of V_term (at most 3 T or 2.5 V_term/g), so the approach shows.
    pub speed_window: f64,
    /// Apex (t_a, V(0)) and impact (T, V(theta_d)), RK4.
    pub speed_events: [(f64, f64); 2],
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
    /// The two-term approximation (6)-(8) continued below theta1.
    pub twoterm: bool,
    /// The descent view: the trajectory chart reaches far below the launch.
    pub descent: bool,
}

impl Overlays {
    /// The overlays named by the schema's flags that `on` reports set.
    pub fn from_flags(on: impl Fn(&str) -> bool) -> Self {
        Overlays {
            vacuum: on("vacuum"),
            compare: on("compare"),
            twoterm: on("twoterm"),
            descent: on("descent"),
        }
    }
}

impl Scene {
    /// Builds every series from solved models.
    pub fn new(models: &Models, overlays: Overlays) -> Self {
        let l = models.launch;
        let (a, n) = (&models.analytic, &models.numeric);
        let main = Curve::new(a, n);
        let two_term = if overlays.twoterm {
            polyline(&n.samples)
                .map(|s| {
                    let p = a.state_two_term(s.theta);
                    (p[0], p[1])
                })
                .collect()
        } else {
            Vec::new()
        };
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
            // Over the drag trajectory's own x range (to 1.06 x_as, the chart's
            // right edge): in vacuum the ball would fly far past it.
            let x_end = (1.06 * n.asymptote.max(a.asymptote_11())).min(1.3 * vacuum::range(&l));
            vacuum::parabola(&l, x_end, 100)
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
        // (f increases with theta, so f < target is the side below the floor.)
        let f_floor = {
            let target = 4.0 * f(a.theta1());
            bisect(|th| f(th) < target, -89.5f64.to_radians(), a.theta1(), 60)
                .to_degrees()
                .min(theta1 - 0.5)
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
        let (speed_numeric, speed_analytic, speed_window, speed_events) = speed(models);
        Scene {
            launch: l,
            main,
            compare,
            vacuum,
            two_term,
            descent: overlays.descent,
            asymptote: (a.asymptote_11(), n.asymptote, models.exact.asymptote()),
            apex: n.apex,
            impact_x: n.impact.x,
            ground: -l.h0(),
            angle_numeric,
            angle_analytic,
            f_exact: curve(f_floor, th0d, 200, &f),
            f2: curve(theta1, th0d, 40, &|r| a.f_approx(r.max(a.theta1()))),
            f3: curve(f_floor, theta1, 12, &|r| {
                a.f_approx(r.min(a.theta1() - 1e-12))
            }),
            theta1,
            f_floor,
            speed_numeric,
            speed_analytic,
            speed_window,
            speed_events,
        }
    }
}

/// The speed chart's series: V(t) by RK4 and by the analytic model, the
/// window and the events (see the fields of [`Scene`]).
type SpeedSeries = (Vec<(f64, f64)>, Vec<(f64, f64)>, f64, [(f64, f64); 2]);

fn speed(models: &Models) -> SpeedSeries {
    let (n, a, l) = (&models.numeric, &models.analytic, &models.launch);
    let v_term = l.v_term();
    let end = n.samples.last().map_or(0.0, |s| s.t);
    let near = n
        .samples
        .iter()
        .find(|s| s.t > n.impact.t && (s.v - v_term).abs() < 0.02 * v_term)
        .map_or(end, |s| s.t);
    // At most 3 T, or 2.5 V_term/g (the time scale of reaching V_term) if longer.
    let cap = (3.0 * n.impact.t).max(2.5 * v_term / l.g());
    let window = near.max(1.15 * n.impact.t).min(cap).min(end).max(1e-9);
    let inside: Vec<Sample> = n
        .samples
        .iter()
        .copied()
        .filter(|s| s.t <= window)
        .collect();
    let line = polyline(&inside).map(|s| (s.t, s.v)).collect();
    let dots = spaced(&inside, DOTS)
        .map(|s| (a.state(s.theta)[2], models.exact.speed(s.theta)))
        .filter(|p| p.0 <= window)
        .collect();
    // The speed at RK4's events, by the closed form (2) at their slope angles.
    let events = [
        (n.apex.t, models.exact.speed(0.0)),
        (n.impact.t, models.exact.speed(n.impact.theta.to_radians())),
    ];
    (line, dots, window, events)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scene_has_every_series() {
        let m = Models::new(&Launch::figure_4());
        let s = Scene::new(
            &m,
            Overlays {
                vacuum: true,
                compare: true,
                twoterm: true,
                descent: false,
            },
        );
        assert_eq!(s.compare.len(), 3);
        assert_eq!(s.two_term.len(), s.main.numeric.len());
        assert!(!s.vacuum.is_empty() && !s.f2.is_empty() && !s.f3.is_empty());
        assert!((50..=70).contains(&s.main.analytic.len()));
        assert!(s.f_floor < s.theta1 && s.f_floor > -89.5);
        // V(t): from V0, through the apex minimum-ish, towards V_term = 40 m/s.
        assert_eq!(s.speed_numeric[0], (0.0, 120.0));
        let last = s.speed_numeric.last().unwrap();
        assert!(
            last.0 <= s.speed_window && (last.1 - 40.0).abs() < 0.03 * 40.0,
            "{last:?}"
        );
        assert!(s.speed_window > m.numeric.impact.t);
        assert!(s.speed_analytic.len() > 40);
        for &(t, v) in &s.speed_analytic {
            assert!(t >= 0.0 && v > 0.0 && t <= s.speed_window);
        }
    }
}
