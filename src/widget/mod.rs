//! The widget's state machine as plain Rust: what `Widget` in `src/web/`
//! shows, drawn onto any plotters backend through [`Canvases`], so that
//! `cargo test` reaches all of it (set and rollback, kept flights, zoom,
//! stale and visible charts, the readings) without a browser.
//!
//! [`Core`] holds the launch's [`Flight`] (with air: the three drag models and
//! their series; with no air: the parabola), the overlays, the kept flights,
//! the trajectory chart's zoomed window, which charts are on screen and which
//! are stale, and the caches (the x_as(theta0) sweep, the best angle).
//! [`Core::set`] is atomic: a failed draw restores and redraws the previous state.
//! [`input`] reads the parameters of `solve()` and `set()` from JS values;
//! `readings` holds what the readings return ([`At`], [`Points`]) and `hooks`
//! the test hooks ([`Hooks`]: the next drawing fails or panics).

#[cfg(any(test, feature = "test-hooks"))]
mod hooks;
pub mod input;
mod readings;
#[cfg(all(test, not(target_arch = "wasm32")))]
mod tests;

#[cfg(any(test, feature = "test-hooks"))]
use hooks::Hooked;
#[cfg(any(test, feature = "test-hooks"))]
pub use hooks::Hooks;
pub use readings::{At, Points, VacuumRow};

use crate::chart::scene::{Kept, Listed, Overlays, Scene, MAX_KEPT};
use crate::chart::text::Text;
use crate::chart::trajectory::{nearest_theta, View};
use crate::chart::{vacuum as vacuum_chart, ChartKind, Dashes, Frame, Input, Style};
use crate::export::{csv_file_name, trajectory_csv, vacuum_csv, vacuum_csv_name};
use crate::physics::optimum::Optimum;
use crate::physics::sweep::Sweep;
use crate::physics::vacuum::Vacuum;
use crate::physics::{clamp, Launch, Models, Reason};
use crate::probe::{at_time, probe, rows, Probe};
use crate::schema::{ButTheta0, Param};
use crate::solution::{Answer, BallReport, Fault, Solution, VacuumSolution};
use plotters::coord::Shift;
use plotters::prelude::DrawingArea;

/// A launch as read from the page, before it is solved.
#[derive(Debug, Clone)]
pub enum Launched {
    /// With air: k given, or from a ball (`ball`).
    Drag {
        /// The validated launch.
        launch: Launch,
        /// The ball and its air, when k came from them.
        ball: Option<BallReport>,
    },
    /// No air (a world without it, or a ball in rho = 0): the parabola.
    Vacuum {
        /// The validated drag-free launch.
        vacuum: Vacuum,
        /// The ball (its k is 0), in ball mode.
        ball: Option<BallReport>,
    },
}

/// A launch with air, solved: its models and the series the charts draw.
#[derive(Debug, Clone)]
pub struct Solved {
    /// The three models.
    pub models: Models,
    /// Their series, with the overlays.
    pub scene: Scene,
}

/// The flight the widget shows.
#[derive(Debug, Clone)]
pub enum Flight {
    /// With air: the paper's formulas, RK4 and the quadrature.
    Drag(Box<Solved>),
    /// With no air: the drag-free parabola.
    Vacuum(Vacuum),
}

/// Where the widget draws: a drawing area per chart.
pub trait Canvases {
    /// The plotters backend of every chart.
    type Backend<'a>: Dashes
    where
        Self: 'a;
    /// The area of chart `kind`; `None` when there is nothing to draw on
    /// (no such canvas, or one of no size).
    ///
    /// # Errors
    /// A [`Fault`] (`draw-failed`) when the canvas cannot be drawn on.
    fn area(
        &mut self,
        kind: ChartKind,
    ) -> Result<Option<DrawingArea<Self::Backend<'_>, Shift>>, Fault>;
}

impl<C: Canvases> Canvases for &mut C {
    type Backend<'a>
        = C::Backend<'a>
    where
        Self: 'a;
    fn area(
        &mut self,
        kind: ChartKind,
    ) -> Result<Option<DrawingArea<Self::Backend<'_>, Shift>>, Fault> {
        (**self).area(kind)
    }
}

/// A `draw-failed` fault of chart `kind`.
pub fn draw_failed(kind: ChartKind, why: &str) -> Fault {
    let message = format!("{} chart: {why}", kind.name());
    Fault::new(kind.name(), Reason::DrawFailed, message)
}

/// The widget's state: everything but the canvases.
#[derive(Debug)]
pub struct Core {
    charts: Vec<ChartKind>,
    /// Colours and sizes.
    pub style: Style,
    /// The charts' words.
    pub text: Text,
    overlays: Overlays,
    flight: Option<Flight>,
    sweep: Option<Sweep>,
    /// The best angle, kept across theta0 steps (it depends on every value but theta0).
    optimum: Option<(ButTheta0, Optimum)>,
    probe_theta: Option<f64>,
    frame: Option<Frame>,
    /// Flights kept for comparison, oldest first, at most `MAX_KEPT`.
    kept: Vec<Kept>,
    /// The trajectory chart's zoomed or panned window, and the chart's own
    /// window when zooming began (which bounds the zoom).
    view: Option<(View, View)>,
    /// Per chart: whether it is on screen; a chart off screen is not drawn, only marked stale.
    visible: Vec<bool>,
    /// Per chart: whether its drawing is older than the state.
    stale: Vec<bool>,
    /// While set, every chart counts as on screen ([`Core::draw_stale`]).
    all_visible: bool,
    /// The test hooks: the next drawing fails, or panics, at its second chart.
    #[cfg(any(test, feature = "test-hooks"))]
    pub hooks: Hooks,
    /// Between [`Core::defer`] and [`Core::settle`]: no new best angle, no sweep.
    deferring: bool,
}

/// What [`Core::set`] replaces, to restore after a failed draw (the sweep
/// follows the flight: [`Core::draw`] computes it again where it does not fit).
struct Before {
    flight: Option<Flight>,
    overlays: Overlays,
    optimum: Option<(ButTheta0, Optimum)>,
    probe_theta: Option<f64>,
    view: Option<(View, View)>,
}

impl Core {
    /// A widget drawing `charts` (those it has canvases for), with the words `text`.
    pub fn new(charts: Vec<ChartKind>, text: Text) -> Self {
        let n = charts.len();
        Core {
            charts,
            style: Style::default(),
            text,
            overlays: Overlays::default(),
            flight: None,
            sweep: None,
            optimum: None,
            probe_theta: None,
            frame: None,
            kept: Vec::new(),
            view: None,
            visible: vec![true; n],
            stale: vec![false; n],
            all_visible: false,
            #[cfg(any(test, feature = "test-hooks"))]
            hooks: Hooks::default(),
            deferring: false,
        }
    }

    /// Until [`Core::settle`], [`Core::set`] leaves out what the first picture does
    /// not show: a best angle not known yet (the solve() object has no `optimum`)
    /// and the charts that need the x_as(theta0) sweep (marked stale, the sweep not
    /// computed). The page defers its first drawing's extras until after it is painted.
    pub fn defer(&mut self) {
        self.deferring = true;
    }

    /// Computes what [`Core::defer`] left out and draws the stale charts on
    /// screen; returns the best angle of the flight shown (`None` with no air).
    ///
    /// # Errors
    /// If a chart cannot be drawn.
    pub fn settle(&mut self, canvases: &mut impl Canvases) -> Result<Option<Optimum>, Fault> {
        self.deferring = false;
        self.ensure_optimum();
        for j in 0..self.charts.len() {
            if self.stale[j] && self.visible[j] {
                self.draw(Some(self.charts[j]), canvases)?;
            }
        }
        Ok(match self.flight {
            Some(Flight::Drag(_)) => self.optimum.map(|(_, o)| o),
            _ => None,
        })
    }

    /// The best angle of the drag flight shown, computed if it is missing or old.
    fn ensure_optimum(&mut self) {
        let deferring = std::mem::replace(&mut self.deferring, false);
        if let Some(launch) = self.models().map(|m| m.launch) {
            self.optimum = self.optimum_of(&launch);
        }
        self.deferring = deferring;
    }

    /// The best angle of `launch`: the one kept if it fits, none while deferring, else computed.
    fn optimum_of(&self, launch: &Launch) -> Option<(ButTheta0, Optimum)> {
        let key = launch.but_theta0();
        match self.optimum {
            Some((k, o)) if k == key => Some((k, o)),
            _ if self.deferring => None,
            _ => Some((key, Optimum::new(launch))),
        }
    }

    /// The flight shown, if any.
    pub fn flight(&self) -> Option<&Flight> {
        self.flight.as_ref()
    }

    fn models(&self) -> Option<&Models> {
        match &self.flight {
            Some(Flight::Drag(s)) => Some(&s.models),
            _ => None,
        }
    }

    /// Device pixels per CSS pixel (fonts and lines scale with it), 0.5 to 4.
    pub fn set_pixel_ratio(&mut self, dpr: f64) {
        if dpr.is_finite() && dpr > 0.0 {
            self.style.scale = clamp(dpr, 0.5, 4.0);
        }
    }

    /// Dark or light chart colours.
    pub fn set_dark(&mut self, dark: bool) {
        self.style.dark = dark;
    }

    /// Test hook: the next drawing fails at its second chart, as a lost canvas would.
    #[cfg(any(test, feature = "test-hooks"))]
    pub fn fail_next_draw(&mut self) {
        self.hooks.fail = true;
    }

    /// Test hook: the next drawing panics at its second chart, as a bug would.
    #[cfg(any(test, feature = "test-hooks"))]
    pub fn panic_next_draw(&mut self) {
        self.hooks.panic = true;
    }

    /// Whether a chart that needs the x_as(theta0) sweep is to be drawn now
    /// (off screen, the sweep waits until it is shown: a V0 step saves it).
    fn wants_sweep(&self) -> bool {
        self.charts
            .iter()
            .zip(&self.visible)
            .any(|(k, on)| k.needs_sweep() && (*on || self.all_visible))
    }

    /// Computes the sweep if a chart shown needs it and it is missing or old.
    fn ensure_sweep(&mut self) {
        let Some(m) = self.models() else {
            return;
        };
        if self.deferring && !self.all_visible {
            return;
        }
        if !self.sweep.as_ref().is_some_and(|s| s.fits(&m.launch)) {
            self.sweep = self.wants_sweep().then(|| Sweep::widget(&m.launch));
        }
    }

    /// Shows a launch and redraws; returns the solve() object.
    ///
    /// # Errors
    /// A `draw-failed` [`Fault`]: the previous state is restored and redrawn,
    /// so the charts, the CSV and the probe go on describing the last launch drawn.
    pub fn set(
        &mut self,
        launched: Launched,
        overlays: Overlays,
        probe_theta: Option<f64>,
        canvases: &mut impl Canvases,
    ) -> Result<Answer, Fault> {
        let (flight, answer, optimum) = match launched {
            Launched::Drag { launch, ball } => {
                let models = Models::new(&launch);
                let optimum = self.optimum_of(&launch);
                let mut solution = Solution::with_optimum(&models, &[], optimum.map(|(_, o)| o))
                    .map_err(|e| Fault::from(&e))?;
                solution.ball = ball;
                let scene = Scene::new(&models, overlays);
                let flight = Flight::Drag(Box::new(Solved { models, scene }));
                (flight, Answer::Drag(Box::new(solution)), optimum)
            }
            Launched::Vacuum { vacuum, ball } => {
                let answer = Answer::Vacuum(Box::new(VacuumSolution::new(&vacuum, ball)));
                (Flight::Vacuum(vacuum), answer, self.optimum)
            }
        };
        let before = Before {
            flight: self.flight.replace(flight),
            overlays: self.overlays,
            optimum: std::mem::replace(&mut self.optimum, optimum),
            probe_theta: self.probe_theta,
            view: self.view.clone(),
        };
        if overlays.descent != self.overlays.descent {
            self.view = None; // the descent view is a window of its own
        }
        self.overlays = overlays;
        self.probe_theta = probe_theta;
        if let Err(e) = self.redraw(canvases) {
            self.flight = before.flight;
            self.overlays = before.overlays;
            self.optimum = before.optimum;
            self.probe_theta = before.probe_theta;
            self.view = before.view;
            let _ = self.redraw(canvases);
            return Err(e);
        }
        Ok(answer)
    }

    /// Redraws every chart.
    ///
    /// # Errors
    /// A `draw-failed` [`Fault`] when a chart cannot be drawn.
    pub fn redraw(&mut self, canvases: &mut impl Canvases) -> Result<(), Fault> {
        self.draw(None, canvases)
    }

    /// The charts to draw now: `only` that chart, or every one, of those on
    /// screen; the others selected are marked stale instead.
    fn pick(&mut self, only: Option<ChartKind>) -> Vec<ChartKind> {
        let mut picked = Vec::with_capacity(self.charts.len());
        for (j, kind) in self.charts.iter().enumerate() {
            if only.is_some_and(|o| o != *kind) {
                continue;
            }
            let deferred = self.deferring && kind.needs_sweep(); // its sweep and best angle wait
            self.stale[j] = !(self.all_visible || (self.visible[j] && !deferred));
            if !self.stale[j] {
                picked.push(*kind);
            }
        }
        picked
    }

    /// Draws every chart, or `only` that one (the probe marker lives on the
    /// trajectory chart: moving it redraws nothing else).
    fn draw(&mut self, only: Option<ChartKind>, canvases: &mut impl Canvases) -> Result<(), Fault> {
        self.ensure_sweep();
        let picked = self.pick(only);
        #[cfg(any(test, feature = "test-hooks"))]
        let canvases = &mut Hooked::new(canvases, &mut self.hooks);
        let Some(flight) = &self.flight else {
            return Ok(());
        };
        let probed = match (flight, self.probe_theta) {
            (Flight::Drag(s), Some(th)) => probe(&s.models, th),
            _ => None,
        };
        let (style, text) = (&self.style, &self.text);
        for kind in picked {
            let Some(area) = canvases.area(kind)? else {
                continue;
            };
            let drawn = match flight {
                Flight::Drag(s) => kind.draw(
                    &area,
                    &Input {
                        scene: &s.scene,
                        sweep: self.sweep.as_ref(),
                        optimum: self.optimum.as_ref().map(|(_, o)| o),
                        kept: &self.kept,
                        probe: probed.as_ref(),
                        style,
                        text,
                        view: self.view.as_ref().map(|(v, _)| v),
                    },
                ),
                Flight::Vacuum(v) => {
                    vacuum_chart::draw_chart(kind, &area, v, &self.kept, style, text)
                }
            }
            .map_err(|e| draw_failed(kind, &e.to_string()))?;
            if let Some(frame) = drawn {
                self.frame = Some(frame);
            }
        }
        Ok(())
    }

    /// Keeps the current flight, with drag or without (at most five: the
    /// oldest goes), and redraws the trajectory.
    ///
    /// # Errors
    /// If the chart cannot be redrawn.
    pub fn keep(&mut self, canvases: &mut impl Canvases) -> Result<(), Fault> {
        let kept = match &self.flight {
            Some(Flight::Drag(s)) => Kept::of(&s.scene),
            Some(Flight::Vacuum(v)) => Kept::vacuum(v),
            None => return Ok(()),
        };
        if self.kept.len() == MAX_KEPT {
            self.kept.remove(0);
        }
        self.kept.push(kept);
        self.draw(Some(ChartKind::Trajectory), canvases)
    }

    /// Forgets the kept flights and redraws the trajectory.
    ///
    /// # Errors
    /// If the chart cannot be redrawn.
    pub fn clear_kept(&mut self, canvases: &mut impl Canvases) -> Result<(), Fault> {
        self.kept.clear();
        self.draw(Some(ChartKind::Trajectory), canvases)
    }

    /// The kept launches, oldest first.
    pub fn kept_list(&self) -> Vec<Listed<'_>> {
        self.kept.iter().map(Kept::listed).collect()
    }

    /// The chart's own window: the one zooming began from, or the frame drawn now.
    fn home_of(&self, frame: &Frame) -> View {
        match &self.view {
            Some((_, home)) => home.clone(),
            None => View {
                x: frame.x.clone(),
                y: frame.y.clone(),
            },
        }
    }

    /// Shows `view` (if any) in the trajectory chart; returns whether it is zoomed or panned.
    fn show_view(
        &mut self,
        view: Option<View>,
        home: View,
        canvases: &mut impl Canvases,
    ) -> Result<bool, Fault> {
        if let Some(v) = view {
            self.view = Some((v, home));
            self.draw(Some(ChartKind::Trajectory), canvases)?;
        }
        Ok(self.view.is_some())
    }

    /// Zooms the trajectory chart by `factor` (> 1 zooms in) about backing-store
    /// pixel (px, py), the plot's centre when not given, and redraws it.
    /// Returns whether the chart is now zoomed or panned.
    ///
    /// # Errors
    /// If the chart cannot be redrawn.
    pub fn zoom(
        &mut self,
        factor: f64,
        px: Option<f64>,
        py: Option<f64>,
        canvases: &mut impl Canvases,
    ) -> Result<bool, Fault> {
        let Some(frame) = self.frame.clone() else {
            return Ok(false);
        };
        let home = self.home_of(&frame);
        let px = px.unwrap_or(f64::from(frame.px.start + frame.px.end) / 2.0);
        let py = py.unwrap_or(f64::from(frame.py.start + frame.py.end) / 2.0);
        let view = View::zoomed(&frame, &home, factor, px, py);
        self.show_view(view, home, canvases)
    }

    /// Moves the trajectory chart's window by (dpx, dpy) backing-store pixels
    /// (the picture follows the pointer) and redraws it; returns whether the
    /// chart is now zoomed or panned.
    ///
    /// # Errors
    /// If the chart cannot be redrawn.
    pub fn pan(&mut self, dpx: f64, dpy: f64, canvases: &mut impl Canvases) -> Result<bool, Fault> {
        let Some(frame) = self.frame.clone() else {
            return Ok(false);
        };
        let home = self.home_of(&frame);
        self.show_view(View::panned(&frame, dpx, dpy), home, canvases)
    }

    /// Back to the chart's own window; redraws the trajectory chart.
    ///
    /// # Errors
    /// If the chart cannot be redrawn.
    pub fn reset_view(&mut self, canvases: &mut impl Canvases) -> Result<(), Fault> {
        if self.view.take().is_some() {
            self.draw(Some(ChartKind::Trajectory), canvases)?;
        }
        Ok(())
    }

    /// Whether the trajectory chart shows a zoomed or panned window.
    pub fn zoomed(&self) -> bool {
        self.view.is_some()
    }

    /// Says whether chart `name` is on screen. A chart off screen is not drawn
    /// (only marked stale, and the sweep it needs is not computed); shown again,
    /// a stale chart is drawn at once. Returns whether it was drawn now.
    ///
    /// # Errors
    /// If the chart cannot be drawn.
    pub fn set_visible(
        &mut self,
        name: &str,
        visible: bool,
        canvases: &mut impl Canvases,
    ) -> Result<bool, Fault> {
        let Some(j) = self.charts.iter().position(|k| k.name() == name) else {
            return Ok(false);
        };
        self.visible[j] = visible;
        if visible && self.stale[j] {
            self.draw(Some(self.charts[j]), canvases)?;
            return Ok(true);
        }
        Ok(false)
    }

    /// The charts whose drawing is older than the state.
    pub fn stale(&self) -> Vec<ChartKind> {
        let stale = self.charts.iter().zip(&self.stale).filter(|(_, s)| **s);
        stale.map(|(k, _)| *k).collect()
    }

    /// Draws every stale chart, on screen or not: before printing, a PNG, or
    /// anything else that reads a chart's pixels.
    ///
    /// # Errors
    /// If a chart cannot be drawn.
    pub fn draw_stale(&mut self, canvases: &mut impl Canvases) -> Result<(), Fault> {
        if self.deferring {
            self.ensure_optimum(); // the sweep chart draws it
        }
        self.all_visible = true;
        let mut result = Ok(());
        for k in self.stale() {
            result = self.draw(Some(k), canvases);
            if result.is_err() {
                break;
            }
        }
        self.all_visible = false;
        result
    }

    /// The flight at time `t` (s, clamped to [0, T]) for the animation, on the
    /// trajectory chart's pixels, where `head` ends the velocity vector (drawn
    /// as the distance flown in `scale` s, 0.35 of the plot's width at V0) and
    /// `hx`, `hy` its components; `None` before the first drawing.
    pub fn flight_at(&self, t: f64) -> Option<At> {
        let f = self.frame.as_ref()?;
        let t = if t.is_finite() { t } else { 0.0 };
        let (v0, end, (x, y, vx, vy)) = match self.flight.as_ref()? {
            Flight::Vacuum(v) => {
                let end = v.impact().t;
                (v.values()[Param::V0], end, v.at_time(clamp(t, 0.0, end)))
            }
            Flight::Drag(s) => {
                let m = &s.models;
                (m.launch.v0(), m.numeric.impact.t, at_time(m, t)?)
            }
        };
        let scale = 0.35 * (f.x.end - f.x.start) / v0;
        let px = |a: f64, b: f64| {
            let (p, q) = f.to_pixel(a, b);
            [p, q]
        };
        Some(At {
            t: clamp(t, 0.0, end),
            x,
            y,
            vx,
            vy,
            v: vx.hypot(vy),
            ball: px(x, y),
            head: px(x + vx * scale, y + vy * scale),
            hx: px(x + vx * scale, y),
            hy: px(x, y + vy * scale),
            plot: [f.px.start, f.py.start, f.px.end, f.py.end],
        })
    }

    /// The probed point for the angle the last `set` or `probe` drew, without
    /// drawing anything; `None` when there is none (and with no air: the probe
    /// reads the drag models).
    pub fn probe_reading(&self) -> Option<Probe> {
        probe(self.models()?, self.probe_theta?)
    }

    /// Marks the RK4 state at slope angle `theta_deg` (clamped to the flight)
    /// on the trajectory chart (`None` clears it), and returns its reading.
    ///
    /// # Errors
    /// If the chart cannot be redrawn.
    pub fn probe(
        &mut self,
        theta_deg: Option<f64>,
        canvases: &mut impl Canvases,
    ) -> Result<Option<Probe>, Fault> {
        self.probe_theta = theta_deg.filter(|t| t.is_finite());
        self.draw(Some(ChartKind::Trajectory), canvases)?;
        Ok(self.probe_reading())
    }

    /// The slope angle (degrees) of the RK4 point nearest to backing-store
    /// pixel (px, py) of the trajectory canvas.
    pub fn probe_at(&self, px: f64, py: f64) -> Option<f64> {
        let (m, f) = (self.models()?, self.frame.as_ref()?);
        if !(px.is_finite() && py.is_finite()) {
            return None;
        }
        nearest_theta(&m.numeric.samples, f, px, py)
    }

    /// `n` points evenly spaced along the flight (RK4 with the analytic x, y, t
    /// at the same theta; with no air, the parabola evenly in time).
    pub fn points(&self, n: usize) -> Points {
        match &self.flight {
            Some(Flight::Vacuum(v)) => Points::Vacuum(
                v.samples(n.saturating_sub(1))
                    .into_iter()
                    .map(|[t, x, y, v, theta]| VacuumRow { t, x, y, v, theta })
                    .collect(),
            ),
            Some(Flight::Drag(s)) => Points::Drag(rows(&s.models, n)),
            None => Points::Drag(Vec::new()),
        }
    }

    /// The current trajectory as CSV, launch to impact (see `crate::export`;
    /// with no air, the parabola); `below` adds the fall below the ground.
    pub fn csv(&self, below: bool) -> String {
        match &self.flight {
            Some(Flight::Drag(s)) => trajectory_csv(&s.models, below),
            Some(Flight::Vacuum(v)) => vacuum_csv(v, below),
            None => String::new(),
        }
    }

    /// The CSV download name, e.g. `trajectory-v0-120-theta0-45.csv`
    /// (`trajectory-vacuum-…` with no air).
    pub fn csv_name(&self) -> String {
        match &self.flight {
            Some(Flight::Drag(s)) => csv_file_name(&s.models),
            Some(Flight::Vacuum(v)) => vacuum_csv_name(v),
            None => "trajectory.csv".into(),
        }
    }
}
