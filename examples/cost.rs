//! `cargo build --release --example cost && valgrind --tool=callgrind
//! target/release/examples/cost` : where the time of "analytic vs RK4" goes
//! (instruction counts, repeatable on a shared machine). Runs the Figure 4
//! launch: the analytic trajectory at 500 angles, then RK4 to the asymptote,
//! 100 times each; `callgrind_annotate` then attributes the instructions.

use projectile_widget::physics::analytic::Analytic;
use projectile_widget::physics::numeric::Numeric;
use projectile_widget::physics::Launch;
use std::f64::consts::FRAC_PI_2;
use std::hint::black_box;

#[inline(never)]
fn analytic_500(l: &Launch) -> f64 {
    let a = Analytic::new(l);
    let (hi, lo) = (l.theta0(), -FRAC_PI_2 + 1e-6);
    (0..500)
        .map(|i| a.state(hi + (lo - hi) * i as f64 / 499.0)[1])
        .sum()
}

#[inline(never)]
fn rk4(l: &Launch) -> f64 {
    Numeric::solve(l).asymptote
}

fn main() {
    let l = Launch::figure_4();
    let mut acc = 0.0;
    for _ in 0..100 {
        acc += analytic_500(black_box(&l));
        acc += rk4(black_box(&l));
    }
    println!("{acc}");
}
