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
}

#[cfg(not(target_arch = "wasm32"))]
criterion::criterion_main!(native::physics);

#[cfg(target_arch = "wasm32")]
fn main() {}
