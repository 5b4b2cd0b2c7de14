//! The paper's Figures 2-7 as `cargo xtask figures` draws them (SVG in
//! `docs/figures/`, table in `docs/figures/README.md`): figure-only panels, so
//! the page's charts stay as they are.
//!
//! Each builder ([`fig2`], [`fig3`], [`fig4_trajectory`], [`fig5`],
//! [`fig6`], [`fig7`]) solves the paper's launches and returns a [`Figure`]:
//! panels of plain series ([`Panel`], [`Series`]), which [`draw`] puts on any
//! plotters backend. Curves are cut at the window's edge ([`clip_to_box`]) and
//! dots outside it are left out, so nothing is clamped to the border.
//!
//! The figures are English documentation, not part of the page: their own
//! words (captions, curve labels) are written here, not in the catalog; the
//! axis words and number formatting come from [`Text`].

use super::scene::spaced;
use super::text::Text;
use super::{clip_to_box, legend, Style, Swatch, GREEN, VERMILLION};
use super::{dashed, Axis, Dash, Dashes};
use crate::physics::analytic::{alphas, Analytic};
use crate::physics::drag::f;
use crate::physics::numeric::{Numeric, Sample, STEP_FRACTION};
use crate::physics::sweep::{sweep, Method};
use crate::physics::{Launch, Models, ParamError};
use plotters::coord::Shift;
use plotters::element::Text as Words;
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::ops::Range;

/// g of every figure, m/s^2.
pub const G: f64 = 9.81;
/// The baseball's k (the paper's Figures 2, 4, 5, 6), s^2/m^2.
pub const K_BASEBALL: f64 = 0.000625;
/// The tennis ball's k (Figure 5).
pub const K_TENNIS: f64 = 0.002;
/// The shuttlecock's k (Figures 5, 7).
pub const K_SHUTTLECOCK: f64 = 0.022;
/// The brown of the paper's formula (13) curves (not in Okabe-Ito; the
/// curve also differs by its dotted line).
pub const BROWN: RGBColor = RGBColor(140, 81, 10);

/// How a series is drawn.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Pen {
    /// A solid line: colour, width (px).
    Line(RGBColor, f64),
    /// A dashed line.
    Dashed(RGBColor, f64),
    /// A dotted line.
    Dotted(RGBColor, f64),
    /// Filled dots of this radius (px).
    Dots(RGBColor, f64),
    /// Open rings (markers labelled in the plot).
    Rings(RGBColor),
    /// Crosses.
    Crosses(RGBColor),
}

/// One series of a panel, in the panel's data coordinates.
#[derive(Debug, Clone, PartialEq)]
pub struct Series {
    /// Its legend entry, if any.
    pub label: Option<String>,
    /// The points (a polyline, or the dots / markers).
    pub points: Vec<(f64, f64)>,
    /// How it is drawn.
    pub pen: Pen,
}

/// A text in the plot, at a data point, shifted by (dx, dy) px.
#[derive(Clone)]
pub struct Label {
    /// The words.
    pub text: String,
    /// Where (data coordinates).
    pub at: (f64, f64),
    /// Shift, CSS px (right, down).
    pub shift: (f64, f64),
    /// Which side of the text sits at the point.
    pub anchor: (HPos, VPos),
}

/// One plot: a caption, a legend, axes and series.
#[derive(Clone)]
pub struct Panel {
    /// The line above the legend (what the panel shows, and how).
    pub caption: String,
    /// Data window.
    pub x: Range<f64>,
    /// Data window.
    pub y: Range<f64>,
    /// Axis descriptions.
    pub x_desc: String,
    /// Axis descriptions.
    pub y_desc: String,
    /// Custom y ticks (position, label) for a non-linear scale; empty: automatic.
    pub y_ticks: Vec<(f64, String)>,
    /// Drawn in order (later on top).
    pub series: Vec<Series>,
    /// The legend's order, as indices into `series` (empty: series order).
    pub legend: Vec<usize>,
    /// Texts in the plot.
    pub labels: Vec<Label>,
    /// Rectangles outlined in the plot (where a zoom panel looks).
    pub boxes: Vec<(Range<f64>, Range<f64>)>,
}

/// One SVG file: panels side by side.
#[derive(Clone)]
pub struct Figure {
    /// File name without `.svg`.
    pub name: &'static str,
    /// Size, px.
    pub size: (u32, u32),
    /// The panels, left to right, with their share of the width.
    pub panels: Vec<(Panel, f64)>,
}

fn series(label: Option<String>, points: Vec<(f64, f64)>, pen: Pen) -> Series {
    Series { label, points, pen }
}

fn label(text: String, at: (f64, f64), shift: (f64, f64), anchor: (HPos, VPos)) -> Label {
    Label {
        text,
        at,
        shift,
        anchor,
    }
}

/// `v` with `digits` decimals, the catalog's decimal sign and a true minus.
fn num(text: &Text, v: f64, digits: usize) -> String {
    text.num(v, digits).replacen('-', "−", 1)
}

/// Whether `v` is in the closed range (a window includes its edges).
fn within(r: &Range<f64>, v: f64) -> bool {
    v >= r.start && v <= r.end
}

fn launch(v0: f64, theta0: f64, k: f64) -> Result<Launch, ParamError> {
    Launch::new(v0, theta0, k, G)
}

/// RK4 samples inside y >= floor, plus the first one below (so a curve
/// reaches the window's floor and is cut there).
fn down_to(samples: &[Sample], floor: f64) -> &[Sample] {
    let n = samples
        .iter()
        .position(|s| s.y < floor)
        .map_or(samples.len(), |i| i + 1);
    &samples[..n]
}

/// A vertical line across the window.
fn vertical(x: f64, y: &Range<f64>) -> Vec<(f64, f64)> {
    vec![(x, y.start), (x, y.end)]
}

/// Figure 2: y(x) at theta0 = 20, 50, 80 deg, V0 = 80 m/s, baseball k: RK4
/// lines and the two-term (6)-(8) dots, with f2 used all the way down (the
/// paper's dots; below theta1 they drift off, as the paper says they do).
///
/// # Errors
/// Never for these launches ([`ParamError`] from [`Launch::new`]).
pub fn fig2(text: &Text) -> Result<Figure, ParamError> {
    let flights: Vec<Models> = [20.0, 50.0, 80.0]
        .iter()
        .map(|&th| launch(80.0, th, K_BASEBALL).map(|l| Models::new(&l)))
        .collect::<Result<_, _>>()?;
    let top = flights.iter().fold(0.0f64, |m, f| m.max(f.numeric.apex.y));
    // Two apex heights below the launch: deep enough that the drift of the
    // two-term dots below theta1 is plain for theta0 = 20 and 50 deg.
    let y = (-2.0 * top)..(1.15 * top);
    let mut x_end = 0.0f64;
    let mut rk4 = Vec::new();
    let mut dots = Vec::new();
    let mut joints = Vec::new();
    let mut labels = Vec::new();
    for m in &flights {
        let (a, n) = (&m.analytic, &m.numeric);
        let inside = down_to(&n.samples, y.start);
        let line: Vec<(f64, f64)> = spaced(inside, 400)
            .chain(inside.last())
            .map(|s| (s.x, s.y))
            .collect();
        x_end = x_end.max(inside.last().map_or(0.0, |s| s.x));
        for s in spaced(inside, 40) {
            let p = a.state_two_term(s.theta);
            if p[1] >= y.start {
                x_end = x_end.max(p[0]);
                dots.push((p[0], p[1]));
            }
        }
        let j = a.state(a.theta1());
        joints.push((j[0], j[1]));
        rk4.extend(line);
        rk4.push((f64::NAN, f64::NAN));
        labels.push(label(
            format!("θ0 = {}°", num(text, m.launch.theta0_deg(), 0)),
            (n.apex.x, n.apex.y),
            (0.0, -6.0),
            (HPos::Center, VPos::Bottom),
        ));
    }
    let x = 0.0..(1.04 * x_end);
    let muted = Style::default().muted();
    let panel = Panel {
        caption: "Fig. 2: V0 = 80 m/s, θ0 = 20°, 50°, 80°, k = 0.000625 s²/m², g = 9.81 m/s²"
            .into(),
        x: x.clone(),
        y: y.clone(),
        x_desc: text.get("chart.axis.x").into(),
        y_desc: text.get("chart.axis.y").into(),
        y_ticks: Vec::new(),
        legend: Vec::new(),
        series: vec![
            series(
                None,
                vec![(x.start, 0.0), (x.end, 0.0)],
                Pen::Line(muted, 1.0),
            ),
            series(
                Some(text.get("chart.rk4").into()),
                rk4,
                Pen::Line(Style::default().numeric(), 2.5),
            ),
            series(
                Some("(6)–(8), f2 all the way down (no f3)".into()),
                dots,
                Pen::Dots(VERMILLION, 2.5),
            ),
            series(
                Some("θ1 = −θ0/2 − 45°: below it (10) uses f3".into()),
                joints,
                Pen::Crosses(Style::default().foreground()),
            ),
        ],
        labels,
        boxes: Vec::new(),
    };
    Ok(Figure {
        name: "fig2-trajectories",
        size: (720, 520),
        panels: vec![(panel, 1.0)],
    })
}

/// f2 of (4) at theta (radians), continued on either side of its interval.
fn f2(theta0: f64, theta: f64) -> f64 {
    let (a1, a2) = alphas(theta0);
    let u = theta.tan();
    (a1 + a2 * u.abs()) * u
}

/// Ticks of an arsinh axis over [lo, hi] (arsinh units): 0 and the values
/// ±1, ±3, ±10, ±30, … that fall inside, labelled with the value itself.
fn arsinh_ticks(lo: f64, hi: f64, text: &Text) -> Vec<(f64, String)> {
    let mut ticks = Vec::new();
    if lo <= 0.0 && hi >= 0.0 {
        ticks.push((0.0, "0".to_string()));
    }
    for e in 0..8 {
        for m in [1.0, 3.0] {
            let v = m * 10f64.powi(e);
            for s in [-1.0, 1.0] {
                let p = (s * v).asinh();
                if (lo..=hi).contains(&p) {
                    ticks.push((p, num(text, s * v, 0)));
                }
            }
        }
    }
    ticks.sort_by(|a, b| a.0.total_cmp(&b.0));
    ticks
}

/// Figure 3: f(theta) with f2 on [theta1, theta0] and f3 below theta1 at
/// theta0 = 60 deg, in two panels: the paper's linear view down to where f
/// reaches 4 f(theta1), and (-90 deg, theta1] on an arsinh y scale, where the
/// matching points of (9) (theta1 and -89 deg) are marked.
///
/// # Errors
/// Never for this launch.
pub fn fig3(text: &Text) -> Result<Figure, ParamError> {
    let l = launch(120.0, 60.0, K_BASEBALL)?;
    let a = Analytic::new(&l);
    let (th0, th1) = (l.theta0(), a.theta1());
    let (d0, d1) = (l.theta0_deg(), th1.to_degrees());
    let curve = |lo: f64, hi: f64, m: usize, g: &dyn Fn(f64) -> f64| -> Vec<(f64, f64)> {
        (0..=m)
            .map(|i| {
                let d = hi - (hi - lo) * i as f64 / m as f64;
                (d, g(d.to_radians()))
            })
            .collect()
    };
    let (fg, muted) = (Style::default().foreground(), Style::default().muted());
    let (c2, c3) = (VERMILLION, Style::default().numeric());
    // Left: linear, down to where f = 4 f(theta1) (below, f plunges to -inf).
    let target = 4.0 * f(th1);
    let floor = crate::physics::roots::bisect(|t| f(t) < target, -89.5f64.to_radians(), th1, 60)
        .to_degrees();
    let f_left = curve(floor, d0, 200, &f);
    let lo = f_left.iter().fold(0.0f64, |m, p| m.min(p.1));
    let hi = f_left.iter().fold(0.0f64, |m, p| m.max(p.1));
    let pad = 0.05 * (hi - lo);
    let yl = (lo - pad)..(hi + pad);
    let theta1_label = format!("θ1 = {}°", num(text, d1, 1));
    let left = Panel {
        caption: format!(
            "Fig. 3, θ0 = 60°: linear y, θ from {}° (f = 4 f(θ1)) to θ0",
            num(text, floor, 1)
        ),
        x: floor..d0,
        y: yl.clone(),
        x_desc: text.get("chart.axis.theta").into(),
        y_desc: text.get("chart.axis.f").into(),
        y_ticks: Vec::new(),
        legend: Vec::new(),
        series: vec![
            series(None, vertical(d1, &yl), Pen::Dashed(muted, 1.0)),
            series(
                Some(text.get("chart.approximation.f").into()),
                f_left,
                Pen::Line(fg, 2.0),
            ),
            series(
                Some(text.get("chart.approximation.f2").into()),
                curve(d1, d0, 60, &|r| a.f_approx(r.max(th1))),
                Pen::Dashed(c2, 2.5),
            ),
            series(
                Some(text.get("chart.approximation.f3").into()),
                curve(floor, d1, 16, &|r| a.f_approx(r.min(th1 - 1e-12))),
                Pen::Dotted(c3, 3.0),
            ),
        ],
        labels: vec![label(
            theta1_label.clone(),
            (d1, yl.start + 0.5 * (yl.end - yl.start)),
            (4.0, 0.0),
            (HPos::Left, VPos::Center),
        )],
        boxes: Vec::new(),
    };
    // Right: (-90, theta1] on arsinh(f), to within 0.05 deg of -90.
    let end = -89.95;
    let f_right = curve(end, d1, 400, &|r| f(r).asinh());
    let f3_right = curve(end, d1, 400, &|r| a.f_approx(r.min(th1 - 1e-12)).asinh());
    let f2_right = curve(end, d1, 400, &|r| f2(th0, r).asinh());
    let worst = f_right
        .iter()
        .zip(&f3_right)
        .map(|(p, q)| (q.1.sinh() / p.1.sinh() - 1.0).abs())
        .fold(0.0f64, f64::max);
    let lo = f_right
        .iter()
        .chain(&f3_right)
        .fold(0.0f64, |m, p| m.min(p.1));
    let hi = f2_right.iter().fold(lo, |m, p| m.max(p.1));
    let pad = 0.04 * (hi - lo);
    let yr = (lo - pad)..(hi + pad);
    let m89 = (-89.0f64, f((-89f64).to_radians()));
    let at1 = (d1, f(th1));
    let right = Panel {
        caption: "(−90°, θ1]: a second panel, y on an arsinh scale (ticks: values of f)".into(),
        x: -90.0..d1,
        y: yr.clone(),
        x_desc: text.get("chart.axis.theta").into(),
        y_desc: "f(θ), arsinh scale".into(),
        y_ticks: arsinh_ticks(yr.start, yr.end, text),
        legend: vec![2, 3, 1],
        series: vec![
            series(None, vertical(-89.0, &yr), Pen::Dashed(muted, 1.0)),
            series(
                Some("f2 continued below θ1 (Fig. 2's dots)".into()),
                f2_right,
                Pen::Dashed(muted, 1.5),
            ),
            series(
                Some(text.get("chart.approximation.f").into()),
                f_right,
                Pen::Line(fg, 2.0),
            ),
            series(
                Some(text.get("chart.approximation.f3").into()),
                f3_right,
                Pen::Dotted(c3, 3.0),
            ),
            series(
                None,
                vec![(m89.0, m89.1.asinh()), (at1.0, at1.1.asinh())],
                Pen::Rings(fg),
            ),
        ],
        labels: vec![
            label(
                format!("(9): f3(−89°) = f(−89°) = {}", num(text, m89.1, 0)),
                (m89.0, m89.1.asinh()),
                (10.0, 4.0),
                (HPos::Left, VPos::Top),
            ),
            label(
                format!(
                    "(9): f3 = f, f3′ = f′ at θ1 = {}° (ring, top right: f = {})",
                    num(text, d1, 1),
                    num(text, at1.1, 1)
                ),
                (d1, (-300.0f64).asinh()),
                (-8.0, 0.0),
                (HPos::Right, VPos::Center),
            ),
            label(
                format!(
                    "|f3/f − 1| ≤ {} % on [{}°, θ1]",
                    num(text, 100.0 * worst, 2),
                    num(text, end, 2)
                ),
                (-82.5, yr.start + 0.1 * (yr.end - yr.start)),
                (0.0, 0.0),
                (HPos::Center, VPos::Center),
            ),
        ],
        boxes: Vec::new(),
    };
    Ok(Figure {
        name: "fig3-approximation",
        size: (1080, 520),
        panels: vec![(left, 0.55), (right, 0.45)],
    })
}

/// Figure 4, right: y(x) at V0 = 120 m/s, theta0 = 45 deg, baseball k, six
/// apex heights deep so the approach to the asymptote shows, with the
/// numerical asymptote (solid, as the paper draws it) and (11)'s beside it
/// (dashed); a second panel zooms in on the two.
///
/// # Errors
/// Never for this launch.
pub fn fig4_trajectory(text: &Text) -> Result<Figure, ParamError> {
    let m = Models::new(&Launch::figure_4());
    let (a, n) = (&m.analytic, &m.numeric);
    let (x_rk4, x11) = (n.asymptote, a.asymptote_11());
    let h = n.apex.y;
    let y = (-6.0 * h)..(1.15 * h);
    let x = 0.0..(1.06 * x_rk4.max(x11));
    let (fg, muted, blue) = (
        Style::default().foreground(),
        Style::default().muted(),
        Style::default().numeric(),
    );
    let inside = down_to(&n.samples, y.start);
    let line: Vec<(f64, f64)> = spaced(inside, 400)
        .chain(inside.last())
        .map(|s| (s.x, s.y))
        .collect();
    let dots_in = |xr: &Range<f64>, yr: &Range<f64>, count: usize| -> Vec<(f64, f64)> {
        let span = inside
            .iter()
            .filter(|s| within(xr, s.x) && within(yr, s.y))
            .copied()
            .collect::<Vec<_>>();
        spaced(&span, count)
            .map(|s| {
                let p = a.state(s.theta);
                (p[0], p[1])
            })
            .filter(|p| within(xr, p.0) && within(yr, p.1))
            .collect()
    };
    let rk4_text = format!("asymptote, RK4: {} m (paper: 294.7)", num(text, x_rk4, 1));
    let f11_text = format!("asymptote (11): {} m (paper: 293.9)", num(text, x11, 1));
    let pens = |yr: &Range<f64>| {
        vec![
            series(
                Some(rk4_text.clone()),
                vertical(x_rk4, yr),
                Pen::Line(fg, 1.5),
            ),
            series(
                Some(f11_text.clone()),
                vertical(x11, yr),
                Pen::Dashed(VERMILLION, 1.5),
            ),
        ]
    };
    // The zoom: the last metres before the asymptotes.
    let zx = (x11 - 5.0)..(x_rk4 + 2.5);
    let zy = y.start..(-0.5 * (-y.start));
    let mut main_series = vec![series(
        None,
        vec![(x.start, 0.0), (x.end, 0.0)],
        Pen::Line(muted, 1.0),
    )];
    main_series.extend(pens(&y));
    main_series.push(series(
        Some(text.get("chart.rk4").into()),
        line.clone(),
        Pen::Line(blue, 2.5),
    ));
    main_series.push(series(
        Some(text.get("chart.analytic10").into()),
        dots_in(&x, &y, 60),
        Pen::Dots(VERMILLION, 2.5),
    ));
    let main = Panel {
        caption: format!(
            "Fig. 4 (right): V0 = 120 m/s, θ0 = 45°, k = 0.000625; down to y = {} m (6 H)",
            num(text, y.start, 0)
        ),
        x: x.clone(),
        y: y.clone(),
        x_desc: text.get("chart.axis.x").into(),
        y_desc: text.get("chart.axis.y").into(),
        y_ticks: Vec::new(),
        legend: Vec::new(),
        series: main_series,
        labels: vec![label(
            "zoom →".into(),
            (zx.start, zy.end),
            (-4.0, -4.0),
            (HPos::Right, VPos::Bottom),
        )],
        boxes: vec![(zx.clone(), zy.clone())],
    };
    let mut zoom_series = pens(&zy);
    for s in &mut zoom_series {
        s.label = None;
    }
    zoom_series.push(series(None, line, Pen::Line(blue, 2.5)));
    zoom_series.push(series(
        None,
        dots_in(&zx, &zy, 24),
        Pen::Dots(VERMILLION, 3.0),
    ));
    let top = zy.end - 0.03 * (zy.end - zy.start);
    let zoom = Panel {
        caption: format!(
            "zoom: {} % apart ({} m)",
            num(text, 100.0 * (x_rk4 - x11) / x_rk4, 2),
            num(text, x_rk4 - x11, 2)
        ),
        x: zx,
        y: zy,
        x_desc: text.get("chart.axis.x").into(),
        y_desc: text.get("chart.axis.y").into(),
        y_ticks: Vec::new(),
        legend: Vec::new(),
        series: zoom_series,
        labels: vec![
            label(
                format!("← RK4 {}", num(text, x_rk4, 1)),
                (x_rk4, top),
                (4.0, 0.0),
                (HPos::Left, VPos::Top),
            ),
            label(
                format!("(11) {} →", num(text, x11, 1)),
                (x11, top),
                (-4.0, 0.0),
                (HPos::Right, VPos::Top),
            ),
        ],
        boxes: Vec::new(),
    };
    Ok(Figure {
        name: "fig4-trajectory",
        size: (1080, 560),
        panels: vec![(main, 0.66), (zoom, 0.34)],
    })
}

/// The launch angles of the x_as(theta0) figures: 0 to 90 deg every degree,
/// the ends moved in to 0.05 deg and 89.95 deg (the launch needs 0 < theta0 < 90).
pub fn theta0_axis() -> Vec<f64> {
    (0..=90).map(|i| (i as f64).clamp(0.05, 89.95)).collect()
}

/// x_as(theta0) by RK4 and by (11) for V0, k.
fn rk4_and_11(v0: f64, k: f64) -> Result<[Vec<(f64, f64)>; 2], ParamError> {
    let base = launch(v0, 45.0, k)?;
    let grid = theta0_axis();
    Ok([
        sweep(&base, &grid, Method::Numeric, 0.0)?,
        sweep(&base, &grid, Method::Analytic, 0.0)?,
    ])
}

fn scaled(points: Vec<(f64, f64)>, by: f64) -> Vec<(f64, f64)> {
    points.into_iter().map(|(a, b)| (a, b * by)).collect()
}

/// Figure 5: x_as(theta0) of the three balls on one plot, RK4 as lines and
/// (11) as dots, the shuttlecock's x_as multiplied by 10 as in the paper.
///
/// # Errors
/// Never for these launches.
pub fn fig5(text: &Text) -> Result<Figure, ParamError> {
    let fg = Style::default().foreground();
    let balls = [
        (
            "baseball, V0 = 120 m/s, k = 0.000625",
            120.0,
            K_BASEBALL,
            1.0,
        ),
        (
            "shuttlecock ×10, V0 = 100 m/s, k = 0.022",
            100.0,
            K_SHUTTLECOCK,
            10.0,
        ),
        ("tennis ball, V0 = 70 m/s, k = 0.002", 70.0, K_TENNIS, 1.0),
    ];
    let mut lines = Vec::new();
    let mut dots_red = Vec::new();
    let mut dots_green = Vec::new();
    let mut labels = Vec::new();
    let mut hi = 0.0f64;
    for (name, v0, k, by) in balls {
        let [rk4, f11] = rk4_and_11(v0, k)?;
        let (rk4, f11) = (scaled(rk4, by), scaled(f11, by));
        hi = rk4.iter().chain(&f11).fold(hi, |m, p| m.max(p.1));
        // The name above the curve's top.
        if let Some(&(th, x)) = rk4.iter().max_by(|a, b| a.1.total_cmp(&b.1)) {
            labels.push(label(
                name.to_string(),
                (th.max(12.0), x),
                (0.0, -8.0),
                (HPos::Left, VPos::Bottom),
            ));
        }
        lines.extend(rk4);
        lines.push((f64::NAN, f64::NAN));
        let every_2 = f11.into_iter().step_by(2);
        if by == 1.0 {
            dots_red.extend(every_2);
        } else {
            dots_green.extend(every_2);
        }
    }
    let panel = Panel {
        caption: "Fig. 5: x_as(θ0), g = 9.81 m/s²; the shuttlecock's x_as × 10, as in the paper"
            .into(),
        x: 0.0..90.0,
        y: 0.0..(1.12 * hi),
        x_desc: text.get("chart.axis.theta0").into(),
        y_desc: text.get("chart.axis.xas").into(),
        y_ticks: Vec::new(),
        legend: Vec::new(),
        series: vec![
            series(Some("RK4".into()), lines, Pen::Line(fg, 1.5)),
            series(
                Some("(11): baseball, tennis ball".into()),
                dots_red,
                Pen::Dots(VERMILLION, 2.5),
            ),
            series(
                Some("(11): shuttlecock × 10".into()),
                dots_green,
                Pen::Dots(GREEN, 2.5),
            ),
        ],
        labels,
        boxes: Vec::new(),
    };
    Ok(Figure {
        name: "fig5-xas",
        size: (720, 520),
        panels: vec![(panel, 1.0)],
    })
}

/// Figures 6 and 7: x_as(theta0) by (11) (solid), RK4 (dots), (12) and (13),
/// with theta0 = 45 deg marked on the (11) curve and labelled with (11)'s and
/// RK4's values there.
fn comparison(
    text: &Text,
    name: &'static str,
    caption: &str,
    (v0, k): (f64, f64),
) -> Result<Figure, ParamError> {
    let [rk4, f11] = rk4_and_11(v0, k)?;
    let base = launch(v0, 45.0, k)?;
    let grid = theta0_axis();
    let f12 = sweep(&base, &grid, Method::Formula12, 0.0)?;
    let f13 = sweep(&base, &grid, Method::Formula13, 0.0)?;
    let all = || rk4.iter().chain(&f11).chain(&f12).chain(&f13);
    let hi = all().fold(0.0f64, |m, p| m.max(p.1));
    let lo = all().fold(0.0f64, |m, p| m.min(p.1));
    let fg = Style::default().foreground();
    let x11 = Method::Analytic.asymptote(&base, 0.0);
    let x_rk4 = Numeric::solve_with(&base, STEP_FRACTION, false).asymptote;
    let panel = Panel {
        caption: caption.into(),
        x: 0.0..90.0,
        y: (lo - 0.05 * (hi - lo))..(hi + 0.1 * (hi - lo)),
        x_desc: text.get("chart.axis.theta0").into(),
        y_desc: text.get("chart.axis.xas").into(),
        y_ticks: Vec::new(),
        legend: vec![2, 3, 0, 1],
        series: vec![
            series(Some("(12)".into()), f12, Pen::Dashed(GREEN, 2.0)),
            series(Some("(13)".into()), f13, Pen::Dotted(BROWN, 2.5)),
            series(Some("(11)".into()), f11, Pen::Line(fg, 2.5)),
            series(
                Some("RK4".into()),
                rk4.into_iter().step_by(2).collect(),
                Pen::Dots(VERMILLION, 3.0),
            ),
            series(None, vec![(45.0, x11)], Pen::Rings(fg)),
        ],
        labels: vec![label(
            format!(
                "θ0 = 45°: (11) {} m, RK4 {} m",
                num(text, x11, 1),
                num(text, x_rk4, 1)
            ),
            (45.0, x11),
            (8.0, -6.0),
            (HPos::Left, VPos::Bottom),
        )],
        boxes: Vec::new(),
    };
    Ok(Figure {
        name,
        size: (720, 520),
        panels: vec![(panel, 1.0)],
    })
}

/// Figure 6: the baseball, V0 = 55 m/s.
///
/// # Errors
/// Never for this launch.
pub fn fig6(text: &Text) -> Result<Figure, ParamError> {
    comparison(
        text,
        "fig6-baseball",
        "Fig. 6: baseball, V0 = 55 m/s, k = 0.000625 s²/m² (V_term = 40 m/s)",
        (55.0, K_BASEBALL),
    )
}

/// Figure 7: the shuttlecock, V0 = 117 m/s.
///
/// # Errors
/// Never for this launch.
pub fn fig7(text: &Text) -> Result<Figure, ParamError> {
    comparison(
        text,
        "fig7-shuttlecock",
        "Fig. 7: shuttlecock, V0 = 117 m/s, k = 0.022 s²/m² (V_term = 6.7 m/s)",
        (117.0, K_SHUTTLECOCK),
    )
}

/// Every figure of this module.
///
/// # Errors
/// Never for the paper's launches.
pub fn all(text: &Text) -> Result<Vec<Figure>, ParamError> {
    Ok(vec![
        fig2(text)?,
        fig3(text)?,
        fig4_trajectory(text)?,
        fig5(text)?,
        fig6(text)?,
        fig7(text)?,
    ])
}

/// Draws a figure on `root`: its panels side by side.
///
/// # Errors
/// The backend's error.
pub fn draw<DB: Dashes>(
    root: &DrawingArea<DB, Shift>,
    figure: &Figure,
    style: &Style,
    text: &Text,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    root.fill(&style.background())?;
    let width = root.dim_in_pixel().0 as f64;
    let mut rest = root.clone();
    let count = figure.panels.len();
    for (i, (p, share)) in figure.panels.iter().enumerate() {
        if i + 1 == count {
            panel(&rest, p, style, text)?;
        } else {
            let (this, next) = rest.split_horizontally((share * width).round() as u32);
            panel(&this, p, style, text)?;
            rest = next;
        }
    }
    root.present()
}

fn swatch(pen: Pen) -> Swatch {
    match pen {
        Pen::Line(c, w) => Swatch::Line(c, w),
        Pen::Dashed(c, w) => Swatch::Dashed(c, w),
        Pen::Dotted(c, w) => Swatch::Dotted(c, w),
        Pen::Dots(c, _) | Pen::Rings(c) => Swatch::Dots(c),
        Pen::Crosses(c) => Swatch::Cross(c),
    }
}

/// The pieces of a polyline (NaN points separate curves) inside the window.
fn pieces(points: &[(f64, f64)], x: &Range<f64>, y: &Range<f64>) -> Vec<Vec<(f64, f64)>> {
    points
        .split(|p| p.0.is_nan() || p.1.is_nan())
        .flat_map(|run| clip_to_box(run, x, y))
        .collect()
}

fn panel<DB: Dashes>(
    area: &DrawingArea<DB, Shift>,
    p: &Panel,
    style: &Style,
    text: &Text,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let (band, rest) = area.split_vertically(style.px(24.0));
    band.draw(&Words::new(
        p.caption.clone(),
        (style.px(10.0) as i32, style.px(14.0) as i32),
        style.font(13.0).pos(Pos::new(HPos::Left, VPos::Center)),
    ))?;
    let order: Vec<usize> = if p.legend.is_empty() {
        (0..p.series.len()).collect()
    } else {
        p.legend.clone()
    };
    let entries: Vec<(String, Swatch)> = order
        .iter()
        .filter_map(|&i| p.series.get(i))
        .filter_map(|s| s.label.clone().map(|l| (l, swatch(s.pen))))
        .collect();
    let plot = legend(&rest, style, &entries)?;
    let custom = !p.y_ticks.is_empty();
    let mut chart = ChartBuilder::on(&plot)
        .margin(style.px(10.0))
        .x_label_area_size(style.px(40.0))
        .y_label_area_size(style.px(if custom { 84.0 } else { 56.0 }))
        .build_cartesian_2d(Axis::from(p.x.clone()), Axis::from(p.y.clone()))?;
    let fmt = |v: &f64| text.decimal(super::short(*v)).replacen('-', "−", 1);
    chart
        .configure_mesh()
        .x_desc(p.x_desc.as_str())
        .y_desc(p.y_desc.as_str())
        .x_labels(8)
        .y_labels(if custom { 0 } else { 7 })
        .x_label_formatter(&fmt)
        .y_label_formatter(&fmt)
        .label_style(style.font(12.0))
        .axis_desc_style(style.font(13.0))
        .axis_style(style.line(style.muted(), 1.0))
        .bold_line_style(style.line(style.grid(), 1.0))
        .light_line_style(TRANSPARENT)
        .set_all_tick_mark_size(style.px(4.0))
        .draw()?;
    // Custom y ticks: grid line, tick mark and label at each.
    let base = plot.get_base_pixel();
    for (v, l) in &p.y_ticks {
        chart.draw_series(LineSeries::new(
            [(p.x.start, *v), (p.x.end, *v)],
            style.line(style.grid(), 1.0),
        ))?;
        let (px, py) = chart.backend_coord(&(p.x.start, *v));
        let (px, py) = (px - base.0, py - base.1);
        let tick = style.px(4.0) as i32;
        plot.draw(&PathElement::new(
            vec![(px - tick, py), (px, py)],
            style.line(style.muted(), 1.0),
        ))?;
        plot.draw(&Words::new(
            l.clone(),
            (px - tick - style.px(3.0) as i32, py),
            style.font(12.0).pos(Pos::new(HPos::Right, VPos::Center)),
        ))?;
    }
    let (x, y) = (&p.x, &p.y);
    let inside = |q: &&(f64, f64)| within(x, q.0) && within(y, q.1);
    for s in &p.series {
        match s.pen {
            Pen::Line(c, w) => {
                for line in pieces(&s.points, x, y) {
                    chart.draw_series(LineSeries::new(line, style.line(c, w)))?;
                }
            }
            Pen::Dashed(c, w) | Pen::Dotted(c, w) => {
                let (on, off) = if matches!(s.pen, Pen::Dashed(..)) {
                    (7.0, 4.0)
                } else {
                    (2.0, 3.0)
                };
                for line in pieces(&s.points, x, y) {
                    dashed(
                        &mut chart,
                        line,
                        Dash::new(style.px(on), style.px(off)),
                        style.line(c, w),
                    )?;
                }
            }
            Pen::Dots(c, r) => {
                chart.draw_series(
                    s.points
                        .iter()
                        .filter(inside)
                        .map(|&q| Circle::new(q, style.px(r), c.filled())),
                )?;
            }
            Pen::Rings(c) => {
                chart.draw_series(
                    s.points
                        .iter()
                        .filter(inside)
                        .map(|&q| Circle::new(q, style.px(5.0), style.line(c, 2.0))),
                )?;
            }
            Pen::Crosses(c) => {
                chart.draw_series(
                    s.points
                        .iter()
                        .filter(inside)
                        .map(|&q| Cross::new(q, style.px(5.0) as i32, style.line(c, 2.0))),
                )?;
            }
        }
    }
    for (bx, by) in &p.boxes {
        chart.draw_series(std::iter::once(Rectangle::new(
            [(bx.start, by.start), (bx.end, by.end)],
            style.line(style.muted(), 1.0),
        )))?;
    }
    for l in &p.labels {
        if !(within(x, l.at.0) && within(y, l.at.1)) {
            continue;
        }
        let font = style.font(12.0).pos(Pos::new(l.anchor.0, l.anchor.1));
        let shift = |v: f64| (v * style.scale).round() as i32;
        chart.draw_series(std::iter::once(
            EmptyElement::at(l.at)
                + Words::new(l.text.clone(), (shift(l.shift.0), shift(l.shift.1)), font),
        ))?;
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn text() -> Text {
        Text::english()
    }

    fn named<'a>(p: &'a Panel, start: &str) -> &'a Series {
        p.series
            .iter()
            .find(|s| s.label.as_deref().is_some_and(|l| l.starts_with(start)))
            .unwrap()
    }

    #[test]
    fn every_panel_has_a_window_and_something_in_it() {
        for fig in all(&text()).unwrap() {
            for (p, share) in &fig.panels {
                assert!(*share > 0.0 && *share <= 1.0, "{}", fig.name);
                assert!(p.x.start < p.x.end && p.y.start < p.y.end, "{}", fig.name);
                for s in &p.series {
                    let shown = match s.pen {
                        Pen::Line(..) | Pen::Dashed(..) | Pen::Dotted(..) => {
                            !pieces(&s.points, &p.x, &p.y).is_empty()
                        }
                        _ => s
                            .points
                            .iter()
                            .any(|q| within(&p.x, q.0) && within(&p.y, q.1)),
                    };
                    assert!(shown, "{}: {:?} draws nothing", fig.name, s.label);
                }
            }
        }
    }

    #[test]
    fn fig2_dots_are_the_two_term_formulas_and_drift_below_theta1() {
        let fig = fig2(&text()).unwrap();
        let p = &fig.panels[0].0;
        let rk4 = &named(p, "RK4").points;
        let dots = &named(p, "(6)").points;
        let gap = |q: &(f64, f64)| {
            rk4.iter()
                .filter(|r| !r.0.is_nan())
                .map(|r| (r.0 - q.0).hypot(r.1 - q.1))
                .fold(f64::INFINITY, f64::min)
        };
        // Above the launch level they lie on RK4; far down they do not.
        let high = dots
            .iter()
            .filter(|q| q.1 > 0.0)
            .map(gap)
            .fold(0.0, f64::max);
        let low = dots
            .iter()
            .filter(|q| q.1 < 0.0)
            .map(gap)
            .fold(0.0, f64::max);
        assert!(high < 1.5, "{high}");
        assert!(low > 8.0, "{low}");
    }

    #[test]
    fn fig3_shows_the_minus_89_matching_point() {
        let fig = fig3(&text()).unwrap();
        let right = &fig.panels[1].0;
        let at = (-89f64).to_radians();
        let ring = right
            .series
            .iter()
            .find(|s| s.pen == Pen::Rings(Style::default().foreground()))
            .unwrap();
        let p = ring.points[0];
        assert_eq!(p.0, -89.0);
        assert!((p.1.sinh() - f(at)).abs() < 1e-9 * f(at).abs());
        assert!(within(&right.x, p.0) && within(&right.y, p.1));
        assert!(!right.y_ticks.is_empty());
    }

    #[test]
    fn fig4_draws_both_asymptotes_apart_in_the_zoom() {
        let fig = fig4_trajectory(&text()).unwrap();
        let zoom = &fig.panels[1].0;
        let xs: Vec<f64> = fig.panels[0]
            .0
            .series
            .iter()
            .filter(|s| {
                s.label
                    .as_deref()
                    .is_some_and(|l| l.starts_with("asymptote"))
            })
            .map(|s| s.points[0].0)
            .collect();
        assert_eq!(xs.len(), 2);
        assert!((xs[0] - 294.74).abs() < 0.01 && (xs[1] - 293.91).abs() < 0.01);
        assert!(xs.iter().all(|&x| within(&zoom.x, x)));
    }
}
