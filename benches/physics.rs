//! Cost of each model, for the Figure 4 launch unless noted.
//!
//! `cargo bench --bench physics`. The headline comparison is
//! "analytic vs RK4 at the same plotted resolution": `rk4_same_resolution_500`
//! / `analytic_trajectory_500`. RK4 cannot skip steps, so drawing 500 points
//! of its trajectory costs a full integration to the asymptote plus a
//! resampling; the analytic model evaluates (10) at the 500 angles directly.

// criterion is a native-only dev-dependency; on wasm32 (clippy --all-targets
// --target wasm32-unknown-unknown) this bench is an empty program.
#[cfg(not(target_arch = "wasm32"))]
mod native {
    use criterion::{criterion_group, Criterion};
    use projectile_widget::physics::analytic::Analytic;
    use projectile_widget::physics::exact::Exact;
    use projectile_widget::physics::numeric::{Numeric, Sample};
    use projectile_widget::physics::optimum::Optimum;
    use projectile_widget::physics::sweep::{self, Method, Sweep, SWEEP_POINTS, SWEEP_TOLERANCE};
    use projectile_widget::physics::{Launch, Models, Trajectory};
    use projectile_widget::solution::solve;
    use std::f64::consts::FRAC_PI_2;
    use std::hint::black_box;
    use std::time::Duration;

    /// Points per plotted trajectory.
    const POINTS: usize = 500;

    /// `POINTS` angles from theta0 down to -pi/2 + 1e-6.
    fn thetas(l: &Launch) -> Vec<f64> {
        let (hi, lo) = (l.theta0(), -FRAC_PI_2 + 1e-6);
        (0..POINTS)
            .map(|i| hi + (lo - hi) * i as f64 / (POINTS - 1) as f64)
            .collect()
    }

    /// Linear interpolation of (x, y, t) at each angle of `thetas` (descending)
    /// along the RK4 samples (theta decreasing in time); angles past the last
    /// sample take the last sample.
    fn resample(samples: &[Sample], thetas: &[f64]) -> Vec<[f64; 3]> {
        let mut out = Vec::with_capacity(thetas.len());
        let mut i = 0;
        for &th in thetas {
            while i + 2 < samples.len() && samples[i + 1].theta > th {
                i += 1;
            }
            let (a, b) = (&samples[i], &samples[i + 1]);
            let s = ((a.theta - th) / (a.theta - b.theta)).clamp(0.0, 1.0);
            out.push([
                a.x + s * (b.x - a.x),
                a.y + s * (b.y - a.y),
                a.t + s * (b.t - a.t),
            ]);
        }
        out
    }

    fn analytic_trajectory(c: &mut Criterion) {
        let l = Launch::figure_4();
        let th = thetas(&l);
        c.bench_function("analytic_trajectory_500", |b| {
            b.iter(|| {
                let a = Analytic::new(black_box(&l));
                th.iter()
                    .map(|&t| a.state(black_box(t)))
                    .collect::<Vec<_>>()
            })
        });
        // The widget's own resolution: 60 analytic dots per curve (chart::scene::DOTS).
        let dots: Vec<f64> = th.iter().step_by(POINTS.div_ceil(60)).copied().collect();
        c.bench_function("analytic_trajectory_60", |b| {
            b.iter(|| {
                let a = Analytic::new(black_box(&l));
                dots.iter()
                    .map(|&t| a.state(black_box(t)))
                    .collect::<Vec<_>>()
            })
        });
    }

    fn rk4(c: &mut Criterion) {
        let l = Launch::figure_4();
        let th = thetas(&l);
        c.bench_function("rk4_to_asymptote", |b| {
            b.iter(|| Numeric::solve(black_box(&l)))
        });
        c.bench_function("rk4_same_resolution_500", |b| {
            b.iter(|| {
                let n = Numeric::solve(black_box(&l));
                resample(&n.samples, &th)
            })
        });
    }

    /// One `Models::new` (what each widget `set()` solves) at the slow slider
    /// corner of issue 14 (V0 1, theta0 89.5, k 1e-5: RK4 ran into its
    /// 200,001-step cap) and at the slider corner with the most RK4 steps
    /// (`rk4_step_count_is_bounded_on_the_slider_grid`: V0 300, theta0 80,
    /// k 0.1, g 0.1, h0 1000). Budget: 5 ms.
    fn corners(c: &mut Criterion) {
        let slow = Launch::new(1.0, 89.5, 1e-5, 9.81).unwrap();
        c.bench_function("models_slow_corner", |b| {
            b.iter(|| Models::new(black_box(&slow)))
        });
        let most = Launch::new(300.0, 80.0, 0.1, 0.1)
            .unwrap()
            .with_h0(1000.0)
            .unwrap();
        c.bench_function("models_most_steps_corner", |b| {
            b.iter(|| Models::new(black_box(&most)))
        });
    }

    fn exact(c: &mut Criterion) {
        let l = Launch::figure_4();
        c.bench_function("exact_asymptote", |b| {
            b.iter(|| Exact::new(black_box(&l)).asymptote())
        });
    }

    fn sweeps(c: &mut Criterion) {
        let l = Launch::figure_4();
        // The sweep the widget's fourth chart runs when V0, k or g change.
        c.bench_function("widget_sweep", |b| b.iter(|| Sweep::widget(black_box(&l))));
        // Its pieces, one method at a time, at the widget's grid and tolerance.
        let grid = sweep::theta0_grid(SWEEP_POINTS);
        let mut group = c.benchmark_group("sweep_91");
        for (name, method) in [
            ("exact", Method::Exact),
            ("analytic", Method::Analytic),
            ("numeric", Method::Numeric),
            ("formula12", Method::Formula12),
            ("formula13", Method::Formula13),
        ] {
            group.bench_function(name, |b| {
                b.iter(|| {
                    sweep::sweep(black_box(&l), black_box(&grid), method, SWEEP_TOLERANCE).unwrap()
                })
            });
        }
        group.finish();
    }

    fn optimum(c: &mut Criterion) {
        // The best angle of the Figure 4 launch, by both models (kept across theta0 steps).
        let l = Launch::figure_4();
        c.bench_function("optimum", |b| b.iter(|| Optimum::new(black_box(&l))));
    }

    fn solve_full(c: &mut Criterion) {
        c.bench_function("solve_full", |b| {
            b.iter(|| {
                solve(
                    black_box(120.0),
                    black_box(45.0),
                    black_box(0.000625),
                    black_box(9.81),
                    &[],
                )
                .unwrap()
            })
        });
    }

    criterion_group! {
        name = physics;
        config = Criterion::default()
            .warm_up_time(Duration::from_secs(1))
            .measurement_time(Duration::from_secs(3))
            .sample_size(30);
        targets = analytic_trajectory, rk4, corners, exact, sweeps, optimum, solve_full
    }

    /// The work-precision diagram (issue 13 item 7): for each launch of
    /// [`work_precision::CASES`], the relative error of x_as and of T against a
    /// tighter quadrature (1e-15) versus the median time of one launch, for
    /// the analytic formulas (one point), RK4 at several step factors and the
    /// quadrature at several tolerances. Written to docs/work-precision.svg.
    pub mod work_precision {
        use plotters::prelude::*;
        use projectile_widget::physics::analytic::Analytic;
        use projectile_widget::physics::drag::Drag;
        use projectile_widget::physics::numeric::{Numeric, STEP_FRACTION};
        use projectile_widget::physics::quadrature::integrate;
        use projectile_widget::physics::{Launch, Trajectory};
        use std::f64::consts::FRAC_PI_2;
        use std::hint::black_box;
        use std::path::Path;
        use std::time::Instant;

        /// (name, V0 m/s, theta0 deg, k s^2/m^2, g m/s^2).
        pub const CASES: [(&str, f64, f64, f64, f64); 3] = [
            (
                "Fig. 4: V0 120, θ0 45°, k 0.000625",
                120.0,
                45.0,
                0.000625,
                9.81,
            ),
            ("slow corner: V0 1, θ0 89.5°, k 1e-5", 1.0, 89.5, 1e-5, 9.81),
            ("high drag: V0 300, θ0 45°, k 0.1", 300.0, 45.0, 0.1, 9.81),
        ];
        /// RK4 step factors (times the default step rule; 1 is the widget's).
        const FACTORS: [f64; 8] = [16.0, 8.0, 4.0, 2.0, 1.0, 0.5, 0.25, 0.125];
        /// Quadrature relative tolerances (1e-13 is the widget's).
        const TOLERANCES: [f64; 6] = [1e-2, 1e-4, 1e-6, 1e-8, 1e-10, 1e-13];
        /// The reference's tolerance.
        const REFERENCE: f64 = 1e-15;
        /// Errors below this are drawn on it (the plot's floor).
        const FLOOR: f64 = 1e-16;

        /// The exact model's quadratures (3), as in `physics::exact`, to a
        /// relative tolerance `tol` (exact.rs fixes 1e-13).
        struct Quad {
            drag: Drag,
            phi0: f64,
            scale: f64,
            tol: f64,
        }

        impl Quad {
            fn new(l: &Launch, tol: f64) -> Self {
                Quad {
                    drag: Drag::new(l),
                    phi0: l.theta0().tan().asinh(),
                    scale: 1.0 / (l.g() * l.k()),
                    tol,
                }
            }
            fn q(&self, f: impl FnMut(f64) -> f64, a: f64, b: f64) -> f64 {
                integrate(f, a, b, 0.0, self.tol, 4000).value
            }
            fn rise(&self, phi: f64) -> f64 {
                let d = &self.drag;
                self.scale * self.q(|p| p.tanh() / d.d_phi(p), phi, self.phi0)
            }
        }

        impl Trajectory for Quad {
            fn launch(&self) -> &Launch {
                self.drag.launch()
            }
            fn x(&self, theta: f64) -> f64 {
                let d = &self.drag;
                let th0 = self.launch().theta0();
                self.scale * self.q(|th| 1.0 / d.d(th), theta.max(-FRAC_PI_2), th0)
            }
            fn y(&self, theta: f64) -> f64 {
                let phi = theta.tan().asinh();
                if phi >= 0.0 {
                    return self.rise(phi);
                }
                let d = &self.drag;
                self.rise(0.0) - self.scale * self.q(|p| -p.tanh() / d.d_phi(p), phi, 0.0)
            }
            fn t(&self, theta: f64) -> f64 {
                let d = &self.drag;
                let l = self.launch();
                self.q(|p| 1.0 / d.d_phi(p).sqrt(), theta.tan().asinh(), self.phi0)
                    / (l.g() * l.k().sqrt())
            }
            fn dy_dtheta(&self, theta: f64) -> f64 {
                let v = self.drag.speed(theta);
                -v * v * theta.tan() / self.launch().g()
            }
            fn asymptote(&self) -> f64 {
                self.x(-FRAC_PI_2)
            }
        }

        /// Median seconds per call of `f` over 21 batches of at least 3 ms.
        fn median_time(mut f: impl FnMut() -> f64) -> f64 {
            let start = Instant::now();
            black_box(f());
            let once = start.elapsed().as_secs_f64().max(1e-8);
            let reps = ((3e-3 / once).ceil() as usize).clamp(1, 1_000_000);
            let mut times: Vec<f64> = (0..21)
                .map(|_| {
                    let t0 = Instant::now();
                    for _ in 0..reps {
                        black_box(f());
                    }
                    t0.elapsed().as_secs_f64() / reps as f64
                })
                .collect();
            times.sort_by(f64::total_cmp);
            times[times.len() / 2]
        }

        /// One point of the diagram: cost (s), relative error, and whether
        /// it is the widget's own setting.
        #[derive(Clone, Copy)]
        struct Point {
            cost: f64,
            error: f64,
            widget: bool,
        }

        /// The three methods' points for one quantity of one launch.
        struct Panel {
            title: String,
            analytic: Point,
            rk4: Vec<Point>,
            quad: Vec<Point>,
        }

        fn rel(value: f64, reference: f64) -> f64 {
            ((value - reference) / reference).abs().max(FLOOR)
        }

        fn panels(name: &str, l: &Launch) -> [Panel; 2] {
            let reference = Quad::new(l, REFERENCE);
            let (x_ref, t_ref) = (reference.asymptote(), reference.impact().t);
            println!("{name}: reference x_as = {x_ref:.12} m, T = {t_ref:.12} s");
            let analytic = |quantity: fn(&Analytic) -> f64, reference: f64| Point {
                cost: median_time(|| quantity(&Analytic::new(black_box(l)))),
                error: rel(quantity(&Analytic::new(l)), reference),
                widget: true,
            };
            let rk4 = |quantity: fn(&Numeric) -> f64, reference: f64| -> Vec<Point> {
                FACTORS
                    .iter()
                    .map(|&f| Point {
                        cost: median_time(|| quantity(&Numeric::solve_with_step(black_box(l), f))),
                        error: rel(quantity(&Numeric::solve_with_step(l, f)), reference),
                        widget: f == 1.0,
                    })
                    .filter(|p| p.error.is_finite())
                    .collect()
            };
            let quad = |quantity: fn(&Quad) -> f64, reference: f64| -> Vec<Point> {
                TOLERANCES
                    .iter()
                    .map(|&tol| Point {
                        cost: median_time(|| quantity(&Quad::new(black_box(l), tol))),
                        error: rel(quantity(&Quad::new(l, tol)), reference),
                        widget: tol == 1e-13,
                    })
                    .filter(|p| p.error.is_finite())
                    .collect()
            };
            [
                Panel {
                    title: format!("x_as · {name}"),
                    analytic: analytic(|a| a.asymptote_11(), x_ref),
                    rk4: rk4(|n| n.asymptote, x_ref),
                    quad: quad(|q| q.asymptote(), x_ref),
                },
                Panel {
                    title: format!("T · {name}"),
                    analytic: analytic(|a| a.impact().t, t_ref),
                    rk4: rk4(|n| n.impact.t, t_ref),
                    quad: quad(|q| q.impact().t, t_ref),
                },
            ]
        }

        fn print(p: &Panel) {
            println!("  {}", p.title);
            let row = |method: &str, setting: String, q: &Point| {
                println!(
                    "    {method:<9} {setting:<14} {:>10.2} µs  error {:.1e}{}",
                    q.cost * 1e6,
                    q.error,
                    if q.widget { "  (widget)" } else { "" }
                )
            };
            row("analytic", "(11) / (10)".into(), &p.analytic);
            for (f, q) in FACTORS.iter().zip(&p.rk4) {
                row("RK4", format!("step × {f}"), q);
            }
            for (t, q) in TOLERANCES.iter().zip(&p.quad) {
                row("quadrature", format!("tol {t:.0e}"), q);
            }
        }

        /// "1e-8" style labels for powers of ten, nothing between them.
        fn power_label(v: f64) -> String {
            let e = v.log10().round();
            if (v.log10() - e).abs() > 1e-6 {
                return String::new();
            }
            match e as i32 {
                0 => "1".into(),
                1 => "10".into(),
                2 => "100".into(),
                3 => "1000".into(),
                -1 => "0.1".into(),
                n => format!("1e{n}"),
            }
        }

        fn draw(path: &Path, panels: &[Panel]) -> Result<(), String> {
            let e = |e: &dyn std::fmt::Display| e.to_string();
            let root = SVGBackend::new(path, (1260, 820)).into_drawing_area();
            root.fill(&WHITE).map_err(|x| e(&x))?;
            let (head, body) = root.split_vertically(54);
            head.draw(&Text::new(
                "Work-precision: relative error against a 1e-15 quadrature vs. median time per launch (native, release)",
                (16, 10),
                ("sans-serif", 19).into_font(),
            ))
            .map_err(|x| e(&x))?;
            head.draw(&Text::new(
                "Top: x_as alone; bottom: the flight time T (impact). RK4 step × 16 … × 0.125 of the widget's rule; quadrature tolerance 1e-2 … 1e-13; large markers: the widget's settings; errors ≤ 1e-16 drawn at 1e-16",
                (16, 34),
                ("sans-serif", 14).into_font().color(&RGBColor(80, 80, 80)),
            ))
            .map_err(|x| e(&x))?;
            let all = panels
                .iter()
                .flat_map(|p| std::iter::once(&p.analytic).chain(&p.rk4).chain(&p.quad));
            let (mut c_lo, mut c_hi, mut e_lo) = (f64::MAX, 0f64, f64::MAX);
            for q in all {
                c_lo = c_lo.min(q.cost);
                c_hi = c_hi.max(q.cost);
                e_lo = e_lo.min(q.error);
            }
            let decade_down = |v: f64| 10f64.powf(v.log10().floor());
            let decade_up = |v: f64| 10f64.powf(v.log10().ceil());
            let (x_lo, x_hi) = (decade_down(c_lo * 1e6), decade_up(c_hi * 1e6));
            let (y_lo, y_hi) = (decade_down(e_lo) / 10.0, 1.0);
            let cells = body.split_evenly((2, panels.len() / 2));
            // Column-major panels (x_as, T per launch) into row-major cells.
            let columns = panels.len() / 2;
            let rk4_colour = RGBColor(31, 119, 180);
            let quad_colour = RGBColor(44, 160, 44);
            let analytic_colour = RGBColor(214, 39, 40);
            for (i, cell) in cells.iter().enumerate() {
                let (row, column) = (i / columns, i % columns);
                let p = &panels[column * 2 + row];
                let mut chart = ChartBuilder::on(cell)
                    .caption(&p.title, ("sans-serif", 15))
                    .margin(8)
                    .x_label_area_size(40)
                    .y_label_area_size(56)
                    .build_cartesian_2d((x_lo..x_hi).log_scale(), (y_lo..y_hi).log_scale())
                    .map_err(|x| e(&x))?;
                chart
                    .configure_mesh()
                    .x_desc("median time for one launch, µs")
                    .y_desc("relative error")
                    .x_label_formatter(&|v| power_label(*v))
                    .y_label_formatter(&|v| power_label(*v))
                    .label_style(("sans-serif", 13))
                    .axis_desc_style(("sans-serif", 13))
                    .light_line_style(RGBColor(238, 238, 238))
                    .draw()
                    .map_err(|x| e(&x))?;
                let us = |q: &Point| (q.cost * 1e6, q.error);
                for (points, colour, label) in [
                    (&p.rk4, rk4_colour, "RK4 (step factor)"),
                    (&p.quad, quad_colour, "G7-K15 quadrature (tolerance)"),
                ] {
                    chart
                        .draw_series(LineSeries::new(
                            points.iter().map(us),
                            colour.stroke_width(2),
                        ))
                        .map_err(|x| e(&x))?
                        .label(label)
                        .legend(move |(x, y)| {
                            PathElement::new(vec![(x, y), (x + 18, y)], colour.stroke_width(2))
                        });
                    chart
                        .draw_series(points.iter().map(|q| {
                            Circle::new(us(q), if q.widget { 6 } else { 3 }, colour.filled())
                        }))
                        .map_err(|x| e(&x))?;
                }
                chart
                    .draw_series(std::iter::once(TriangleMarker::new(
                        us(&p.analytic),
                        8,
                        analytic_colour.filled(),
                    )))
                    .map_err(|x| e(&x))?
                    .label("analytic formulas (11), (10)")
                    .legend(move |(x, y)| {
                        TriangleMarker::new((x + 9, y), 6, analytic_colour.filled())
                    });
                // The empty corner of the slow corner's T panel.
                if i == columns + 1 {
                    chart
                        .configure_series_labels()
                        .position(SeriesLabelPosition::UpperRight)
                        .background_style(WHITE.mix(0.9))
                        .border_style(RGBColor(180, 180, 180))
                        .label_font(("sans-serif", 13))
                        .draw()
                        .map_err(|x| e(&x))?;
                }
            }
            root.present().map_err(|x| e(&x))?;
            Ok(())
        }

        /// Measures every point, prints them and writes the diagram.
        pub fn run() -> Result<(), String> {
            println!(
                "work-precision (RK4 default step fraction {STEP_FRACTION}; errors floored at {FLOOR:e}):"
            );
            let mut all = Vec::new();
            for (name, v0, theta0, k, g) in CASES {
                let l = Launch::new(v0, theta0, k, g).map_err(|e| e.to_string())?;
                for p in panels(name, &l) {
                    print(&p);
                    all.push(p);
                }
            }
            let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("docs/work-precision.svg");
            draw(&path, &all)?;
            println!("wrote {}", path.display());
            Ok(())
        }
    }
}

/// criterion's `criterion_main!`, with the work-precision diagram first when
/// no filter is given (or the filter is `work_precision`), not in `--test` mode.
#[cfg(not(target_arch = "wasm32"))]
fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let filters: Vec<&String> = args.iter().filter(|a| !a.starts_with('-')).collect();
    let test_mode = args.iter().any(|a| a == "--test" || a == "--list");
    if !test_mode && (filters.is_empty() || filters.iter().any(|f| *f == "work_precision")) {
        if let Err(e) = native::work_precision::run() {
            eprintln!("work-precision diagram: {e}");
            std::process::exit(1);
        }
    }
    native::physics();
    criterion::Criterion::default()
        .configure_from_args()
        .final_summary();
}

#[cfg(target_arch = "wasm32")]
fn main() {}
