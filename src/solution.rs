//! The one serializable result shared by `examples/solve` (JSON on stdout) and
//! the widget's JavaScript `solve()` (a plain JS object): same type, same schema.
//!
//! With air (`model: "drag"`):
//!
//! ```text
//! {"model":"drag",
//!  "params":{"v0","theta0","k","g","h0"},
//!  "asymptote":{"analytic","numeric","exact","formula12","formula13","formula13Bound"},
//!  "apex":{"analytic":{"x","y","t"},"numeric":{..},"exact":{..}},
//!  "impact":{"analytic":{"x","t","theta"},"numeric":{..},"exact":{..}},
//!  "at":[{"theta","analytic":{"x","y","t"},"exact":{"x","y","t"}}, ..],
//!  "working":{"alpha1", .., "B3"},
//!  "optimum":{"analytic":{"theta0","range"},"exact":{"theta0","range"}},
//!  "formula13":{"apex":{"x","y"},"impact"?:{"x","t","theta"}},
//!  "speed":{"apex","impact","terminal"},
//!  "models":{"paper11","formula12","chudinov2014","warburton2010","bestAngleFit":
//!            {"h"?,"xA"?,"l"?,"t"?,"thetaD"?,"xAs"?,"bestTheta0"?,"claimed","breaks":[..]}},
//!  "ball"?:{"mass","diameter","cd","rho","altitude"?,"air","viscosity","soundSpeed",
//!           "area","k","vterm","regime":{"reynolds","mach","notes"}}}
//! ```
//!
//! With no air (`rho: 0` in ball mode, or a world without air such as
//! `air: "moon"`, with a ball or without k), the drag-free parabola's closed
//! forms (`model: "vacuum"`), `ball` only when one was given:
//! no asymptote, drag models, coefficients or terminal speed, which have no
//! meaning there:
//!
//! ```text
//! {"model":"vacuum",
//!  "params":{"v0","theta0","k":0,"g","h0"},
//!  "vacuum":{"apex":{"x","y","t"},"impact":{"x","t","theta"}},
//!  "optimum":{"theta0","range"},
//!  "ball"?:{"mass","diameter","cd","rho":0,"air","viscosity"?,"soundSpeed"?,"area","k":0}}
//! ```
//!
//! (`?`: absent where it has no value; `viscosity` and `soundSpeed` are a
//! world's air's, absent where the world has none.)
//!
//! Units: metres, seconds, degrees.
//!
//! `asymptote.formula13` is `null` in JSON (`undefined` from the wasm's
//! `solve()`) where (13) is not valid: where its log term puts x_as at or
//! before its own range L. `asymptote.formula13Bound`, in every result, is the
//! V0 sqrt(k) below which that happens at this theta0 (0.072-0.095, see
//! `physics::literature`): (13) is valid exactly where V0 sqrt(k) exceeds it.
//!
//! `models.<name>` is what each model of `physics::approx::MODELS` gives
//! (`?`: only what it gives; L, T and thetaD only from the ground), whether
//! the launch lies inside its paper's claim of validity (`claimed`), and the
//! quantities whose formula breaks here (`breaks`: `"h"`, `"l"`, `"t"`,
//! `"xAs"`; a broken value is kept where finite, e.g. (13)'s x_as at or before
//! its own L). docs/physics.md, "The literature's models side by side".
//! `models` is in every native result (`examples/solve`) and in a wasm built
//! with the `models` feature; the default page's module leaves it out (it
//! would add 3,137 B gzipped to a page at its budget): the page's `solve()`
//! (`www/widget.js`) adds it from the on-demand module (`lab/`'s `models()`,
//! the same [`Estimates`]), with air only, as here (not in the self-contained
//! builds, which carry no on-demand module).

use crate::physics::analytic::Coefficients;
use crate::physics::approx::{Estimate, MODELS};
use crate::physics::ball::{BallError, Regime, Resolved};
use crate::physics::literature::{bound_13, formula_12, formula_13};
use crate::physics::optimum::{Best, Optimum};
use crate::physics::params::InMessage;
use crate::physics::vacuum::Vacuum;
use crate::physics::{Impact, Launch, Models, ParamError, Point, Reason, Trajectory};
use crate::schema::{Interval, Values};
use serde::Serialize;
use std::fmt;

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
    /// Formula (13); `None` (JSON `null`) where it is not valid.
    pub formula13: Option<f64>,
    /// The V0 sqrt(k) below which (13) is not valid at this theta0.
    #[serde(rename = "formula13Bound")]
    pub formula13_bound: f64,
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

/// Which model a result holds: `"drag"` (the three drag models) or
/// `"vacuum"` (no air: the parabola's closed forms).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Model {
    /// Quadratic drag: the paper's formulas, RK4 and the quadrature.
    Drag,
    /// No air: the drag-free parabola.
    Vacuum,
}

/// A `solve()` or `Widget.set()` result: with air or without.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Answer {
    /// With air (`model: "drag"`).
    Drag(Box<Solution>),
    /// With no air (`model: "vacuum"`).
    Vacuum(Box<VacuumSolution>),
}

/// The whole result.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Solution {
    /// Always [`Model::Drag`].
    pub model: Model,
    /// The launch, every parameter of the schema (theta0 in degrees).
    pub params: Values,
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
    /// The launch angle that maximises L for this V0, k, g and h0. Always in `solve()`;
    /// undefined in the first `Widget.set()` of a page until `Widget.settle()` gives it
    /// (the widget computes it after the first paint: `Core::defer`).
    pub optimum: Option<Optimum>,
    /// The simple closed forms of (13) for H, x_a, L, T and theta_d (from the
    /// ground: with h0 > 0 its L, T and theta_d are where y = 0, so absent).
    pub formula13: Simple13,
    /// The speeds V(theta) of (2) at the apex and at the exact impact, and V_term.
    pub speed: Speeds,
    /// Each literature model's estimate, `models.<name>`: natively, and in
    /// a wasm built with the `models` feature (not the default page's).
    #[cfg(any(not(target_arch = "wasm32"), feature = "models"))]
    pub models: Estimates,
    /// The ball and its air, when k came from them.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub ball: Option<BallReport>,
}

/// Every model of `physics::approx::MODELS` by its key (a JSON object in
/// the registry's order).
#[derive(Debug, Clone, PartialEq)]
pub struct Estimates(pub Vec<(&'static str, Estimate)>);

impl Estimates {
    /// Every model's estimate for `launch`.
    pub fn of(launch: &Launch) -> Self {
        Estimates(
            MODELS
                .iter()
                .map(|m| (m.key(), m.estimate(launch)))
                .collect(),
        )
    }
}

impl Serialize for Estimates {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        use serde::ser::SerializeMap;
        let mut map = s.serialize_map(Some(self.0.len()))?;
        for (k, v) in &self.0 {
            map.serialize_entry(k, v)?;
        }
        map.end()
    }
}

/// (13)'s closed forms (section 6): H = V0^2 sin^2 / (g (2 + k V0^2 sin)), ...
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Simple13 {
    /// x_a, H (no t: (13) gives none).
    pub apex: Apex13,
    /// L, T, theta_d (degrees); absent from a height.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub impact: Option<Impact>,
}

/// The apex by (13).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Apex13 {
    /// x_a, m.
    pub x: f64,
    /// H, m.
    pub y: f64,
}

/// Speeds of the flight, m/s.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Speeds {
    /// V(0): at the apex.
    pub apex: f64,
    /// V(theta_d) at the exact impact.
    pub impact: f64,
    /// V_term = 1/sqrt(k).
    pub terminal: f64,
}

/// Where k came from: the ball, its air, and the regime at launch.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct BallReport {
    /// m, kg.
    pub mass: f64,
    /// d, m.
    pub diameter: f64,
    /// c_d.
    pub cd: f64,
    /// rho, kg/m^3.
    pub rho: f64,
    /// The altitude rho came from (standard atmosphere), m.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub altitude: Option<f64>,
    /// The world whose air gives mu and a (a planet's id).
    pub air: &'static str,
    /// mu, Pa s; absent for a world without air.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub viscosity: Option<f64>,
    /// a, m/s; absent for a world without air.
    #[serde(rename = "soundSpeed", skip_serializing_if = "Option::is_none")]
    pub sound_speed: Option<f64>,
    /// A = pi d^2 / 4, m^2.
    pub area: f64,
    /// k = rho c_d A / (2 m g), s^2/m^2.
    pub k: f64,
    /// 1 / sqrt(k), m/s; absent in vacuum.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub vterm: Option<f64>,
    /// Re and Ma at launch; absent in vacuum.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub regime: Option<Regime>,
}

impl BallReport {
    /// The report of a ball launched at `v0` under gravity `g`, in the air of
    /// the world `air` (its id).
    pub fn new(r: &Resolved, air: &'static str, g: f64, v0: f64) -> BallReport {
        let k = r.ball.drag_factor(r.rho, g);
        let drag = r.rho > 0.0;
        BallReport {
            mass: r.ball.mass,
            diameter: r.ball.diameter,
            cd: r.ball.cd,
            rho: r.rho,
            altitude: r.altitude,
            air,
            viscosity: r.air.map(|a| a.viscosity),
            sound_speed: r.air.map(|a| a.sound_speed),
            area: r.ball.area(),
            k,
            vterm: drag.then(|| 1.0 / k.sqrt()),
            regime: match r.air {
                Some(a) if drag => Some(Regime::of(&r.ball, r.rho, &a, v0)),
                _ => None,
            },
        }
    }
}

/// The flight where there is no air (rho = 0 in ball mode, or a world
/// without air): the parabola's closed forms in place of the three drag models.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct VacuumSolution {
    /// Always [`Model::Vacuum`].
    pub model: Model,
    /// The launch, k = 0.
    pub params: Values,
    /// Apex and impact by the closed forms of `physics::vacuum`.
    pub vacuum: VacuumFlight,
    /// The best launch angle for this V0, g and h0: 45 deg from the ground.
    pub optimum: Best,
    /// The ball (its k is 0), in ball mode.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub ball: Option<BallReport>,
}

/// Apex and impact in vacuum.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct VacuumFlight {
    /// x_a, H, t_a.
    pub apex: Point,
    /// L, T, theta_d.
    pub impact: Impact,
}

impl VacuumSolution {
    /// The summary of a drag-free flight.
    pub fn new(v: &Vacuum, ball: Option<BallReport>) -> Self {
        VacuumSolution {
            model: Model::Vacuum,
            params: *v.values(),
            vacuum: VacuumFlight {
                apex: v.apex(),
                impact: v.impact(),
            },
            optimum: v.best(),
            ball,
        }
    }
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
    /// More angles than [`MAX_AT`] were asked for.
    TooMany {
        /// How many were given.
        given: usize,
    },
}

/// The most angles one `solve()` evaluates.
pub const MAX_AT: usize = 1000;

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
                "at[{index}] must be in (-90, {}] degrees (theta0), got {}",
                InMessage(*theta0),
                InMessage(*value)
            ),
            SolveError::TooMany { given } => {
                write!(f, "at must hold at most {MAX_AT} angles, got {given}")
            }
        }
    }
}

impl std::error::Error for SolveError {}

/// An error as data: the fields of the JS `Error` the boundary throws
/// (`param`, `reason`, `value`, `min`, `max`, `minOpen`, `maxOpen`, besides
/// its `message`), so that no caller reads the message to decide anything.
#[derive(Debug, Clone, PartialEq)]
pub struct Fault {
    /// The parameter at fault (`v0`, `at`, `params`, an unknown name, ...).
    pub param: String,
    /// Why.
    pub reason: Reason,
    /// The value refused, if it was a number (for `too-many`: how many).
    pub value: Option<f64>,
    /// Where it had to be.
    pub allowed: Option<Interval>,
    /// The English message.
    pub message: String,
    /// In ball mode, the drag factor k the ball gave when the launch refused it
    /// (directly, or through V0 sqrt(k)), s^2/m^2: JS receives it as `k`.
    pub ball_k: Option<f64>,
}

impl Fault {
    /// A fault with no number attached.
    pub fn new(param: &str, reason: Reason, message: String) -> Self {
        Fault {
            param: param.to_string(),
            reason,
            value: None,
            allowed: None,
            message,
            ball_k: None,
        }
    }
}

impl From<&ParamError> for Fault {
    fn from(e: &ParamError) -> Self {
        Fault {
            param: e.param().name().to_string(),
            reason: e.reason(),
            value: Some(e.value()),
            allowed: Some(e.allowed()),
            message: e.to_string(),
            ball_k: None,
        }
    }
}

impl From<&BallError> for Fault {
    fn from(e: &BallError) -> Self {
        use crate::physics::ball::BallError as B;
        let (reason, value, allowed) = match *e {
            B::NotFinite { param, value } => {
                (Reason::NotFinite, Some(value), Some(param.spec().domain))
            }
            B::OutOfRange { param, value } => {
                (Reason::OutOfRange, Some(value), Some(param.spec().domain))
            }
            B::Missing { .. } => (Reason::Required, None, None),
            B::Both { .. } | B::AltitudeOffEarth => (Reason::Conflict, None, None),
            B::UnknownAir => (Reason::Unknown, None, None),
            B::Airless { value, .. } => (Reason::Conflict, Some(value), None),
        };
        Fault {
            param: e.param().to_string(),
            reason,
            value,
            allowed,
            message: e.to_string(),
            ball_k: None,
        }
    }
}

impl From<&SolveError> for Fault {
    fn from(e: &SolveError) -> Self {
        match *e {
            SolveError::Param(ref p) => p.into(),
            SolveError::At { value, theta0, .. } => Fault {
                param: "at".into(),
                reason: if value.is_finite() {
                    Reason::OutOfRange
                } else {
                    Reason::NotFinite
                },
                value: Some(value),
                allowed: Some(Interval {
                    min: -90.0,
                    max: theta0,
                    min_open: true,
                    max_open: false,
                }),
                message: e.to_string(),
                ball_k: None,
            },
            SolveError::TooMany { given } => Fault {
                param: "at".into(),
                reason: Reason::TooMany,
                value: Some(given as f64),
                allowed: Some(Interval::closed(0.0, MAX_AT as f64)),
                message: e.to_string(),
                ball_k: None,
            },
        }
    }
}

impl From<ParamError> for SolveError {
    fn from(e: ParamError) -> Self {
        SolveError::Param(e)
    }
}

impl Solution {
    /// The serializable summary, with x, y, t at the angles `at` (degrees).
    ///
    /// # Errors
    /// [`SolveError::At`] if an angle is not in (-90, theta0].
    pub fn of(models: &Models, at: &[f64]) -> Result<Solution, SolveError> {
        Solution::with_optimum(models, at, Some(Optimum::new(&models.launch)))
    }

    /// As [`Solution::of`], with the best angle already known (it depends on V0,
    /// k, g and h0 only: the widget keeps it across theta0 steps), or `None`: not yet.
    ///
    /// # Errors
    /// As [`Solution::of`].
    pub fn with_optimum(
        models: &Models,
        at: &[f64],
        optimum: Option<Optimum>,
    ) -> Result<Solution, SolveError> {
        if at.len() > MAX_AT {
            return Err(SolveError::TooMany { given: at.len() });
        }
        let th0 = models.launch.theta0_deg();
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
                        analytic: point(&models.analytic, th),
                        exact: point(&models.exact, th),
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
            model: Model::Drag,
            params: *models.launch.values(),
            asymptote: Asymptotes {
                analytic: models.analytic.asymptote(),
                numeric: models.numeric.asymptote,
                exact: models.exact.asymptote(),
                formula12: formula_12(&models.launch),
                formula13: {
                    let f = formula_13(&models.launch);
                    f.is_valid().then_some(f.x_as)
                },
                formula13_bound: bound_13(models.launch.theta0_deg()),
            },
            apex: ByModel {
                analytic: models.analytic.apex(),
                numeric: models.numeric.apex,
                exact: models.exact.apex(),
            },
            impact: ByModel {
                analytic: models.analytic.impact(),
                numeric: models.numeric.impact,
                exact: models.exact.impact(),
            },
            at,
            working: models.analytic.coefficients(),
            optimum,
            formula13: {
                let f = formula_13(&models.launch);
                Simple13 {
                    apex: Apex13 { x: f.x_a, y: f.h },
                    impact: (models.launch.h0() == 0.0).then_some(Impact {
                        x: f.l,
                        t: f.t,
                        theta: f.theta_d.to_degrees(),
                    }),
                }
            },
            speed: {
                let v = crate::physics::drag::Drag::new(&models.launch);
                Speeds {
                    apex: v.speed(0.0),
                    impact: v.speed(models.exact.impact().theta.to_radians()),
                    terminal: models.launch.v_term(),
                }
            },
            #[cfg(any(not(target_arch = "wasm32"), feature = "models"))]
            models: Estimates::of(&models.launch),
            ball: None,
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
    Solution::of(&Models::new(&launch), at)
}
