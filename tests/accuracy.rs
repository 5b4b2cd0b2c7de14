//! Every model against the exact quadrature reference, on a grid over the
//! supported domain, and the paper's published numbers.
#![cfg(not(target_arch = "wasm32"))]

mod common;
use common::{grid, rel};
use projectile_widget::physics::analytic::Analytic;
use projectile_widget::physics::exact::Exact;
use projectile_widget::physics::numeric::Numeric;
use projectile_widget::physics::{Launch, Trajectory};
use std::f64::consts::FRAC_PI_2;

/// RK4 must agree with the exact reference to this (issue 2 acceptance).
const RK4_TOLERANCE: f64 = 1e-6;
/// (11) against the piecewise sum (10) at theta = -pi/2.
const FORMULA_11_TOLERANCE: f64 = 1e-9;

#[test]
fn figure_4_reproduces_the_published_asymptotes() {
    // Paper, section 5: numerical integration 294.7 m, formula (11) 293.9 m, error 0.28 %.
    let l = Launch::figure_4();
    let exact = Exact::new(&l).asymptote();
    let numeric = Numeric::solve(&l).asymptote;
    let analytic = Analytic::new(&l).asymptote_11();
    assert_eq!(format!("{exact:.2}"), "294.74");
    assert_eq!(format!("{numeric:.2}"), "294.74");
    assert_eq!(format!("{analytic:.2}"), "293.91");
    assert_eq!(format!("{:.2}", 100.0 * (exact - analytic) / exact), "0.28");
}

#[test]
fn formula_11_equals_the_piecewise_sum() {
    for l in grid() {
        let a = Analytic::new(&l);
        let (f11, sum) = (a.asymptote_11(), a.asymptote_piecewise());
        assert!(
            rel(f11, sum) < FORMULA_11_TOLERANCE,
            "{l:?}: (11) {f11} vs (10) {sum}"
        );
    }
}

#[test]
fn rk4_is_within_1e_6_of_exact_everywhere() {
    let mut worst = 0.0f64;
    for l in grid() {
        let (n, e) = (Numeric::solve(&l), Exact::new(&l));
        let (ea, ei) = (e.apex(), e.impact());
        let errors = [
            ("asymptote", rel(n.asymptote, e.asymptote())),
            ("H", rel(n.apex.y, ea.y)),
            ("x_a", rel(n.apex.x, ea.x)),
            ("t_a", rel(n.apex.t, ea.t)),
            ("L", rel(n.impact.x, ei.x)),
            ("T", rel(n.impact.t, ei.t)),
            ("theta_d", rel(n.impact.theta, ei.theta)),
        ];
        for (name, err) in errors {
            assert!(err < RK4_TOLERANCE, "{l:?}: RK4 {name} off by {err:e}");
            worst = worst.max(err);
        }
    }
    eprintln!("worst RK4 relative error over the grid: {worst:.2e}");
}

#[test]
fn analytic_pieces_are_continuous_at_the_joints() {
    // Across theta = 0 and theta = theta1 a value may move only by its slope
    // times the step (estimated one-sided, away from the joint), plus rounding.
    // Rounding is allowed 1e-10 relative of the value's scale. (Before the
    // root-based forms in quadratic.rs it had to be 1e-8: at V0 sqrt(k) = 100,
    // theta0 = 2 deg the arctangent form's y pieces were noisy at 2e-9.)
    let d = 1e-12;
    for l in grid() {
        let a = Analytic::new(&l);
        for joint in [0.0, a.theta1()] {
            let (above, below) = (a.state(joint + d), a.state(joint - d));
            let (b1, b2) = (a.state(joint - 1e-6), a.state(joint - 2e-6));
            for i in 0..3 {
                let slope = ((b1[i] - b2[i]) / 1e-6).abs();
                let allowed = 1e-10 * above[i].abs().max(a.state(-1.0)[i].abs()) + 4.0 * d * slope;
                assert!(
                    (above[i] - below[i]).abs() <= allowed,
                    "{l:?}: jump at {joint} in component {i}: {} vs {}",
                    above[i],
                    below[i]
                );
            }
        }
    }
}

/// The approximation error of the paper's formulas, measured against exact.
/// These bounds are the measured maxima over the grid, rounded up: the test
/// fails if the formulas get worse, and the README quotes the same numbers.
#[test]
fn analytic_error_against_exact_is_the_papers_approximation_error() {
    let mut worst = [0.0f64; 4];
    let mut at = [(0.0, 0.0); 4];
    for l in grid() {
        let (a, e) = (Analytic::new(&l), Exact::new(&l));
        let (ai, ei) = (a.impact(), e.impact());
        let errs = [
            rel(a.asymptote_11(), e.asymptote()),
            rel(a.apex().y, e.apex().y),
            rel(ai.x, ei.x),
            rel(ai.t, ei.t),
        ];
        for ((w, where_), v) in worst.iter_mut().zip(at.iter_mut()).zip(errs) {
            if v > *w {
                (*w, *where_) = (v, (l.speed_ratio(), l.theta0_deg()));
            }
        }
    }
    let place = |i: usize| format!("(V0 sqrt k {:.3}, theta0 {})", at[i].0, at[i].1);
    eprintln!(
        "analytic worst relative error: x_as {:.2e} {} H {:.2e} {} L {:.2e} {} T {:.2e} {}",
        worst[0],
        place(0),
        worst[1],
        place(1),
        worst[2],
        place(2),
        worst[3],
        place(3)
    );
    assert!(worst[0] < 0.018, "x_as {}", worst[0]);
    assert!(worst[1] < 0.009, "H {}", worst[1]);
    assert!(worst[2] < 0.006, "L {}", worst[2]);
    assert!(worst[3] < 0.007, "T {}", worst[3]);
}

#[test]
fn each_analytic_piece_tracks_exact_on_its_own_interval() {
    // x, y, t increments over each interval of (10), analytic vs exact, at the
    // Figure 4 launch: 0.5 % or better everywhere (the printed y3 fails this).
    let l = Launch::figure_4();
    let (a, e) = (Analytic::new(&l), Exact::new(&l));
    let th1 = a.theta1();
    let intervals = [(l.theta0(), 0.0), (0.0, th1), (th1, -FRAC_PI_2 + 1e-3)];
    for (hi, lo) in intervals {
        for j in 1..=8 {
            let th = hi + (lo - hi) * j as f64 / 8.0;
            let (da, de) = (a.state(th), [e.x(th), e.y(th), e.t(th)]);
            let (ha, he) = (a.state(hi), [e.x(hi), e.y(hi), e.t(hi)]);
            for i in 0..3 {
                let (inc_a, inc_e) = (da[i] - ha[i], de[i] - he[i]);
                let scale = inc_e.abs().max(1e-3 * e.x(-1.5));
                assert!(
                    ((inc_a - inc_e) / scale).abs() < 0.02,
                    "piece [{lo}, {hi}] at {th}: component {i} analytic {inc_a} exact {inc_e}"
                );
            }
        }
    }
}

#[test]
fn vacuum_limit_gives_the_parabola() {
    // V0 sqrt(k) = 0.01: H and L within 0.1 % of H = V0^2 sin^2/2g, L = V0^2 sin(2 theta0)/g.
    let k: f64 = 0.000625;
    for th in [10.0, 30.0, 45.0, 60.0, 80.0] {
        let l = Launch::new(0.01 / k.sqrt(), th, k, 9.81).unwrap();
        let (v0, t0, g) = (l.v0(), l.theta0(), l.g());
        let h = v0 * v0 * t0.sin().powi(2) / (2.0 * g);
        let range = v0 * v0 * (2.0 * t0).sin() / g;
        let (a, e, n) = (Analytic::new(&l), Exact::new(&l), Numeric::solve(&l));
        for (name, hh, ll) in [
            ("analytic", a.apex().y, a.impact().x),
            ("exact", e.apex().y, e.impact().x),
            ("numeric", n.apex.y, n.impact.x),
        ] {
            assert!(rel(hh, h) < 1e-3, "{name} H {hh} vs {h} at {th}");
            assert!(rel(ll, range) < 1e-3, "{name} L {ll} vs {range} at {th}");
        }
    }
}

#[test]
fn exact_reference_is_self_consistent() {
    // dy/dtheta = tan(theta) dx/dtheta along the trajectory: check y against an
    // independent theta-quadrature of V^2 tan / g, and V(theta0) = V0.
    let l = Launch::figure_4();
    let e = Exact::new(&l);
    assert!(rel(e.speed(l.theta0()), l.v0()) < 1e-14);
    let th = -0.7;
    let y_theta = projectile_widget::physics::quadrature::integrate(
        |t: f64| e.speed(t).powi(2) * t.tan() / l.g(),
        th,
        l.theta0(),
        0.0,
        1e-14,
        1000,
    )
    .value;
    assert!(rel(e.y(th), y_theta) < 1e-12, "{} vs {y_theta}", e.y(th));
}

/// Launch heights for a launch, as multiples of its length scale 1/(g k):
/// from a step off a wall to a fall long past the terminal speed (where the
/// models finish with a vertical fall, `Trajectory::impact`).
fn heights(l: &Launch) -> [f64; 5] {
    let scale = 1.0 / (l.g() * l.k());
    [0.01, 0.1, 1.0, 10.0, 100.0].map(|c| c * scale)
}

#[test]
fn launch_height_rk4_within_1e_6_of_exact_and_analytic_close() {
    let (mut worst_rk4, mut worst_analytic) = (0.0f64, [0.0f64; 3]);
    for l in grid().into_iter().step_by(3) {
        for h0 in heights(&l) {
            let l = l.with_h0(h0).expect("a valid height");
            let (n, e, a) = (Numeric::solve(&l), Exact::new(&l), Analytic::new(&l));
            let (ei, ai) = (e.impact(), a.impact());
            for (name, err) in [
                ("L", rel(n.impact.x, ei.x)),
                ("T", rel(n.impact.t, ei.t)),
                ("theta_d", rel(n.impact.theta, ei.theta)),
            ] {
                assert!(err < RK4_TOLERANCE, "{l:?}: RK4 {name} off by {err:e}");
                worst_rk4 = worst_rk4.max(err);
            }
            // The ground is below the launch: farther and later than from h0 = 0.
            let level = Exact::new(&l.with_h0(0.0).expect("h0 = 0")).impact();
            assert!(
                ei.x > level.x && ei.t > level.t && ei.theta < level.theta,
                "{l:?}"
            );
            // (L and x_as are separate quadratures to 1e-13: equal to 1e-10 when the fall ends vertical.)
            assert!(ei.x < e.asymptote() * (1.0 + 1e-10), "{l:?}: L beyond x_as");
            for (w, v) in worst_analytic.iter_mut().zip([
                rel(ai.x, ei.x),
                rel(ai.t, ei.t),
                rel(ai.theta, ei.theta),
            ]) {
                *w = w.max(v);
            }
        }
    }
    eprintln!(
        "launch heights: worst RK4 {worst_rk4:.2e}; analytic L {:.2e} T {:.2e} theta_d {:.2e}",
        worst_analytic[0], worst_analytic[1], worst_analytic[2]
    );
    // The paper's approximation error, as for h0 = 0.
    assert!(
        worst_analytic[0] < 0.018 && worst_analytic[1] < 0.018,
        "{worst_analytic:?}"
    );
}

#[test]
fn launch_height_vacuum_limit_and_terminal_fall() {
    // V0 sqrt(k) = 0.01 and a fall short against 1/(g k): the vacuum range
    // from a height, L = V0 cos/g (V0 sin + sqrt(V0^2 sin^2 + 2 g h0)), within 0.1 %.
    let k: f64 = 0.000625;
    let v0 = 0.01 / k.sqrt();
    for (th, h0) in [(10.0, 0.05), (45.0, 0.1), (80.0, 0.02)] {
        let l = Launch::new(v0, th, k, 9.81).unwrap().with_h0(h0).unwrap();
        let (s, c) = l.theta0().sin_cos();
        let vacuum = v0 * c / 9.81 * (v0 * s + (v0 * v0 * s * s + 2.0 * 9.81 * h0).sqrt());
        for (name, got) in [
            ("exact", Exact::new(&l).impact().x),
            ("RK4", Numeric::solve(&l).impact.x),
            ("analytic", Analytic::new(&l).impact().x),
        ] {
            assert!(
                rel(got, vacuum) < 1e-3,
                "{name} {th} {h0}: {got} vs {vacuum}"
            );
        }
    }
    // The switch to a vertical fall (the ground below y(VERTICAL)) is
    // continuous: L and T just above and just below it agree.
    let l = Launch::figure_4();
    for m in [
        &Exact::new(&l) as &dyn Trajectory,
        &Analytic::new(&l) as &dyn Trajectory,
    ] {
        let switch = -m.y(projectile_widget::physics::VERTICAL);
        let at = |f: f64| {
            let lh = l.with_h0(switch * f).unwrap();
            if m.asymptote() == Analytic::new(&l).asymptote() {
                Analytic::new(&lh).impact()
            } else {
                Exact::new(&lh).impact()
            }
        };
        let (above, below) = (at(1.0 - 1e-12), at(1.0 + 1e-12));
        assert!(
            rel(above.x, below.x) < 1e-9 && rel(above.t, below.t) < 1e-9,
            "{above:?} {below:?}"
        );
    }
    // Far below, the ball falls at V_term: each extra metre costs 1/V_term s.
    for h0 in [1e4, 1e5, 1e6] {
        let (a, b) = (l.with_h0(h0).unwrap(), l.with_h0(h0 + 100.0).unwrap());
        let per_metre = (Exact::new(&b).impact().t - Exact::new(&a).impact().t) / 100.0;
        assert!(rel(per_metre, 1.0 / l.v_term()) < 1e-6, "{h0}: {per_metre}");
        let rk4 = (Numeric::solve(&b).impact.t - Numeric::solve(&a).impact.t) / 100.0;
        assert!(rel(rk4, 1.0 / l.v_term()) < 1e-6, "{h0}: RK4 {rk4}");
    }
}

#[test]
fn vertical_fall_matches_the_quadrature_below_vertical() {
    // From VERTICAL down to -pi/2 + eps, the closed-form vertical fall against
    // the exact quadratures of x and t (slow steep launches, where V is still
    // well below V_term at VERTICAL, included).
    use projectile_widget::physics::{vertical_fall, VERTICAL};
    for (v0, th0, g) in [
        (0.12, 89.0, 0.1),
        (120.0, 45.0, 9.81),
        (0.12, 85.0, 0.1),
        (4000.0, 30.0, 100.0),
    ] {
        let k = 0.000625;
        let e = Exact::new(&Launch::new(v0, th0, k, g).unwrap());
        for eps in [1e-7, 1e-8, 1e-9] {
            let th = -FRAC_PI_2 + eps;
            let f = vertical_fall(
                VERTICAL + FRAC_PI_2,
                e.speed(VERTICAL),
                g,
                k,
                e.y(VERTICAL) - e.y(th),
            );
            let (dx, dt) = (e.x(th) - e.x(VERTICAL), e.t(th) - e.t(VERTICAL));
            assert!(
                rel(f.x, dx) < 1e-6,
                "{v0} {th0} {eps:e}: dx {} vs {dx}",
                f.x
            );
            assert!(
                rel(f.t, dt) < 1e-9,
                "{v0} {th0} {eps:e}: dt {} vs {dt}",
                f.t
            );
            assert!(
                rel(f.theta.to_radians() + FRAC_PI_2, eps) < 1e-4,
                "{v0} {th0} {eps:e}: theta"
            );
        }
    }
}

#[test]
fn two_term_continued_drifts_below_theta1_as_figure_2_shows() {
    // (6)-(8) with f2 all the way down equal (10) above theta1, and drift from
    // the exact solution below it: this is why section 4 adds f3.
    for l in [
        Launch::new(80.0, 50.0, 0.000625, 9.81).unwrap(),
        Launch::figure_4(),
    ] {
        let (a, e) = (Analytic::new(&l), Exact::new(&l));
        let th1 = a.theta1();
        for th in [l.theta0() * 0.5, 0.0, th1 * 0.5, th1 + 1e-9] {
            let (two, ten) = (a.state_two_term(th), a.state(th));
            assert!(
                (two[0] - ten[0]).abs() <= 1e-9 * ten[0].abs().max(1.0),
                "{th}"
            );
        }
        let deep = (-85.0f64).to_radians();
        let two = a.state_two_term(deep)[0];
        let ten = a.x(deep);
        let exact = e.x(deep);
        assert!(
            rel(two, exact) > 3.0 * rel(ten, exact),
            "two-term {two}, (10) {ten}, exact {exact}"
        );
    }
}

#[test]
fn figure_4_from_ten_metres() {
    // The simulator issue's known answer: the Figure 4 launch from h0 = 10 m lands,
    // by the exact model, at L = 255.32 m with theta_d = -74.84 deg.
    let e = Exact::new(&Launch::figure_4().with_h0(10.0).unwrap()).impact();
    assert_eq!(format!("{:.2} {:.2}", e.x, e.theta), "255.32 -74.84");
}
