#![cfg(not(target_arch = "wasm32"))]
//! The paper's printed formulas, transcribed literally in complex arithmetic,
//! against the real forms of `physics::analytic` and the exact reference.
//!
//! Every piece below is written exactly as printed in sections 3-5 (the
//! additive constants x0, y0, t0 are dropped: they cancel in the differences
//! of (10)), with the complex coefficients b3, b4, d2, A1..A3, B1, B3 of
//! `Analytic::coefficients()`. The only choices made are where the printed
//! text is ambiguous in complex arithmetic:
//!
//! - `ln|...|` is read as the logarithm of the modulus (`norm().ln()`).
//! - `arccot z` in (11) is read as `arctan(1/z)`; see `arccot` below.
//! - `arctan` is num-complex's principal branch, `(ln(1+iz) - ln(1-iz))/(2i)`,
//!   whose cuts are the imaginary axis beyond +-i. See `x2` and `y2` for where
//!   a printed argument lands on the cut, and why that is harmless.
//!
//! Findings (all asserted below):
//!
//! 1. b3 = sqrt(-1 - 4 b1 b2) is imaginary for every launch, so a real f64
//!    transcription gives NaN (paper-notes trap 1). In complex arithmetic
//!    A1 arctan(w/b3) = -2/(g k alpha1 |b3|) artanh(w/|b3|), real because
//!    |w| < |b3| wherever q1 < 0, i.e. on the whole of [0, theta0].
//! 2. x1, x2, y1, y2, t1, t2, x3, t3 and (11) as printed equal the real
//!    forms to 1e-9: imaginary parts vanish, real parts match.
//! 3. y3 as printed has the wrong sign on its logarithm: it misses the exact
//!    y by far more than 10 % near -85 deg and makes y rise again towards
//!    -90 deg; with the sign flipped it tracks the exact y within 2 % and
//!    equals the real form to 1e-9. (Measured: the printed increment from
//!    theta1 to -85 deg has the wrong sign, about 200 % off, for all five
//!    launches; the corrected one is 0.07-1.7 % off, the approximation error
//!    of f3.)
//! 4. Branch cuts: only x2 and y2 land on a cut (when b4 is imaginary), and
//!    harmlessly (see `Printed::x2`). The second argument of (11) is then
//!    `i |b4| z2` with `|b4 z2| < 1`, off the cut. d2 is real over the whole
//!    supported domain (checked on a 41 x 90 grid of V0 sqrt(k) and theta0),
//!    so x3, y3 and the arccot of (11) are real-valued as printed.

mod common;

use common::rel;
use num_complex::Complex64;
use projectile_widget::physics::analytic::{Analytic, Coefficients, Complex};
use projectile_widget::physics::exact::Exact;
use projectile_widget::physics::{Launch, Trajectory};
use std::f64::consts::FRAC_PI_2;

/// The launches of the comparison: Figure 4 (baseball), the tennis ball at
/// 30 deg (b4 imaginary: the printed x2, y2 and the second term of (11) are
/// complex), the tennis ball at 70 deg, Figure 6 (baseball, b4 imaginary) and
/// Figure 7 (shuttlecock).
const LAUNCHES: [(f64, f64, f64, f64); 5] = [
    (120.0, 45.0, 0.000625, 9.81),
    (70.0, 30.0, 0.002, 9.81),
    (70.0, 70.0, 0.002, 9.81),
    (55.0, 30.0, 0.000625, 9.81),
    (117.0, 60.0, 0.022, 9.81),
];

const TOLERANCE: f64 = 1e-9;

fn c(z: Complex) -> Complex64 {
    Complex64::new(z.re, z.im)
}

fn r(x: f64) -> Complex64 {
    Complex64::new(x, 0.0)
}

/// `ln|z|`, as printed in y1, y2, t2 and t3.
fn ln_abs(z: Complex64) -> Complex64 {
    r(z.norm().ln())
}

/// `arccot z = arctan(1/z)`.
///
/// For real z > 0 this is also pi/2 - arctan z. The term of (11) it appears
/// in is `x3(-pi/2) - x3(theta1) = A3 [pi/2 + arctan(w1/d2)]` with
/// `w1 = 2 d1 tan(theta1) - 1 < 0`; for real d2 both readings agree. Were d2
/// imaginary (it is real on the whole supported domain), `pi/2 - arctan`
/// would leave `A3 pi/2` in the imaginary part, while `arctan(1/z)` is
/// `i artanh(|d2|/|w1|)` off the cut and gives the real (1/s) ln ratio of
/// the integral.
fn arccot(z: Complex64) -> Complex64 {
    z.inv().atan()
}

/// The printed formulas for one launch. Every function takes u = tan(theta).
#[allow(non_snake_case)]
struct Printed {
    k: Coefficients,
    g: f64,
    kd: f64,
    /// tan(theta0), tan(theta1).
    u0: f64,
    u1: f64,
}

#[allow(non_snake_case)]
impl Printed {
    fn new(l: &Launch) -> (Self, Analytic) {
        let a = Analytic::new(l);
        let p = Printed {
            k: a.coefficients(),
            g: l.g(),
            kd: l.k(),
            u0: l.theta0().tan(),
            u1: a.theta1().tan(),
        };
        (p, a)
    }

    /// Section 3: `x1 = A1 arctan((2 b2 tan(theta) + 1)/b3)`.
    fn x1(&self, u: f64) -> Complex64 {
        let k = &self.k;
        c(k.A1) * (r(2.0 * k.b2 * u + 1.0) / c(k.b3)).atan()
    }

    /// Section 3: `x2 = -A2 arctan((2 b2 tan(theta) - 1)/b4)`.
    ///
    /// Branch cut: when b4 = i s is imaginary (the tennis ball at 30 deg,
    /// Figure 6), the argument is `-i w/s` with `|w| > s` (q2 > 0 on
    /// [theta1, 0] means w^2 + b4^2 > 0), which is ON the cut of arctan. The
    /// value there has real part +-pi/2 (the side is fixed by the signed zero
    /// that complex division leaves in the real part) and imaginary part
    /// `-artanh(s/w)`. Since w = 2 b2 u - 1 <= -1 < 0 over the whole interval,
    /// every evaluation falls on the same side of the cut: the +-pi/2 cancels
    /// in x2(theta) - x2(0), and what remains, `-A2 (-i)(artanh(s/w) -
    /// artanh(s/w0))`, is real and equal to the integral. The tests confirm
    /// it to 1e-9; no branch adjustment is needed.
    fn x2(&self, u: f64) -> Complex64 {
        let k = &self.k;
        -c(k.A2) * (r(2.0 * k.b2 * u - 1.0) / c(k.b4)).atan()
    }

    /// Section 3: `y1 = -B1 arctan((1 + 2 b2 tan)/b3) + B2 ln|-b1 + tan + b2 tan^2|`.
    fn y1(&self, u: f64) -> Complex64 {
        let k = &self.k;
        -c(k.B1) * (r(1.0 + 2.0 * k.b2 * u) / c(k.b3)).atan()
            + r(k.B2) * ln_abs(r(-k.b1 + u + k.b2 * u * u))
    }

    /// Section 3: `y2 = -B3 arctan((-1 + 2 b2 tan)/b4) - B2 ln|b1 - tan + b2 tan^2|`.
    /// The arctangent is that of x2, with the same branch-cut remark.
    fn y2(&self, u: f64) -> Complex64 {
        let k = &self.k;
        -c(k.B3) * (r(-1.0 + 2.0 * k.b2 * u) / c(k.b4)).atan()
            - r(k.B2) * ln_abs(r(k.b1 - u + k.b2 * u * u))
    }

    /// `1/(g sqrt(k alpha2))`, the prefactor of t1 and t2.
    fn t12_scale(&self) -> f64 {
        1.0 / (self.g * (self.kd * self.k.alpha2).sqrt())
    }

    /// Section 3:
    /// `t1 = 1/(g sqrt(k alpha2)) arctan[(1 + 2 b2 tan) sqrt(b1 - tan - b2 tan^2)
    ///       / (2 sqrt(b2) (-b1 + tan + b2 tan^2))]`.
    /// Everything here is real on [0, theta0] (b1 - u - b2 u^2 = -q1 > 0).
    fn t1(&self, u: f64) -> Complex64 {
        let k = &self.k;
        let num = r(1.0 + 2.0 * k.b2 * u) * r(k.b1 - u - k.b2 * u * u).sqrt();
        let den = r(2.0) * r(k.b2).sqrt() * r(-k.b1 + u + k.b2 * u * u);
        r(self.t12_scale()) * (num / den).atan()
    }

    /// Section 3: `t2 = -1/(g sqrt(k alpha2)) ln|-1 + 2 b2 tan + 2 sqrt(b2) sqrt(b1 - tan + b2 tan^2)|`.
    fn t2(&self, u: f64) -> Complex64 {
        let k = &self.k;
        let arg =
            r(-1.0 + 2.0 * k.b2 * u) + r(2.0) * r(k.b2).sqrt() * r(k.b1 - u + k.b2 * u * u).sqrt();
        -r(self.t12_scale()) * ln_abs(arg)
    }

    /// Section 4: `x3 = x0 - A3 arctan((2 d1 tan - 1)/d2)`.
    fn x3(&self, u: f64) -> Complex64 {
        let k = &self.k;
        -c(k.A3) * (r(2.0 * k.d1 * u - 1.0) / c(k.d2)).atan()
    }

    /// Section 4, `y3 = y0 - {1/(g k beta2 d2) arctan((2 d1 tan - 1)/d2)
    ///                        + sign/(2 g k beta2) ln(d0 - tan + d1 tan^2)}`.
    /// `sign = -1` is the printed formula, `+1` the corrected one.
    fn y3_with_sign(&self, u: f64, sign: f64) -> Complex64 {
        let k = &self.k;
        let gkb2 = self.g * self.kd * k.beta2;
        let atan = (r(2.0 * k.d1 * u - 1.0) / c(k.d2)).atan();
        let log = r(k.d0 - u + k.d1 * u * u).ln();
        -(r(1.0) / (r(gkb2) * c(k.d2)) * atan + r(sign / (2.0 * gkb2)) * log)
    }

    /// y3 exactly as printed (`- 1/(2 g k beta2) ln(...)`).
    fn y3_printed(&self, u: f64) -> Complex64 {
        self.y3_with_sign(u, -1.0)
    }

    /// y3 with the sign of the logarithm corrected.
    fn y3_corrected(&self, u: f64) -> Complex64 {
        self.y3_with_sign(u, 1.0)
    }

    /// Section 4: `t3 = t0 - 1/(g sqrt(k beta2)) ln|1 - 2 d1 tan - 2 sqrt(d1) sqrt(d0 - tan + d1 tan^2)|`.
    ///
    /// Correct, but it cancels as tan(theta) -> -infinity: the two large
    /// terms `1 - 2 d1 u` and `2 sqrt(d1 q3)` nearly cancel (their difference
    /// is d2^2/(their sum)). Down to theta = -90 deg + 1e-3 (u = -1000) the
    /// loss is at most 2e-11 relative (measured), within the 1e-9 tolerance used here.
    fn t3(&self, u: f64) -> Complex64 {
        let k = &self.k;
        let arg =
            r(1.0 - 2.0 * k.d1 * u) - r(2.0) * r(k.d1).sqrt() * r(k.d0 - u + k.d1 * u * u).sqrt();
        -r(1.0 / (self.g * (self.kd * k.beta2).sqrt())) * ln_abs(arg)
    }

    /// Formula (11):
    /// `x_as = A1 arctan(b3/(2 b1 cot(theta0) - 1)) + A2 arctan(b4/(1 - 2 b1 cot(theta1)))
    ///       + A3 arccot((1 - 2 d1 tan(theta1))/d2)`.
    fn asymptote_11(&self) -> Complex64 {
        let k = &self.k;
        let (cot0, cot1) = (1.0 / self.u0, 1.0 / self.u1);
        c(k.A1) * (c(k.b3) / r(2.0 * k.b1 * cot0 - 1.0)).atan()
            + c(k.A2) * (c(k.b4) / r(1.0 - 2.0 * k.b1 * cot1)).atan()
            + c(k.A3) * arccot(r(1.0 - 2.0 * k.d1 * self.u1) / c(k.d2))
    }

    /// x_as as the sum of the printed differences of (10) at theta = -pi/2
    /// (tan(-pi/2) = -infinity is passed as -1e300: arctan is then -pi/2 to
    /// rounding).
    fn asymptote_10(&self) -> Complex64 {
        self.x1(0.0) - self.x1(self.u0) + self.x2(self.u1) - self.x2(0.0) + self.x3(-1e300)
            - self.x3(self.u1)
    }
}

/// The printed difference `d` matches the real increment `want` of the
/// analytic model: imaginary part ~0, real part within 1e-9 relative.
fn assert_matches(d: Complex64, want: f64, what: &str) {
    let scale = want.abs();
    assert!(
        d.im.abs() <= TOLERANCE * scale,
        "{what}: imaginary part {} (real {})",
        d.im,
        d.re
    );
    assert!(
        (d.re - want).abs() <= TOLERANCE * scale,
        "{what}: printed {} vs analytic {want} (rel {:e})",
        d.re,
        rel(d.re, want)
    );
}

/// theta at `j/n` of the way from `hi` to `lo`, j = 1..=n.
fn interior(hi: f64, lo: f64, n: usize) -> impl Iterator<Item = f64> {
    (1..=n).map(move |j| hi + (lo - hi) * j as f64 / n as f64)
}

fn launches() -> impl Iterator<Item = Launch> {
    LAUNCHES
        .iter()
        .map(|&(v0, th, k, g)| Launch::new(v0, th, k, g).unwrap())
}

#[test]
fn naive_real_b3_is_nan() {
    // Trap 1: b3 = sqrt(-1 - 4 b1 b2) in plain f64 is NaN for every launch
    // (b1, b2 > 0), and so is everything built on it.
    for l in launches() {
        let k = Analytic::new(&l).coefficients();
        assert!(k.b1 > 0.0 && k.b2 > 0.0);
        let b3 = (-1.0 - 4.0 * k.b1 * k.b2).sqrt();
        assert!(b3.is_nan(), "{l:?}: real b3 = {b3}");
        let a1 = 2.0 / (l.g() * l.k() * k.alpha1 * b3);
        let x1 = a1 * ((2.0 * k.b2 * 0.1 + 1.0) / b3).atan();
        assert!(x1.is_nan());
        // The coefficient report has it as a purely imaginary number.
        assert_eq!(k.b3.re, 0.0);
        assert!(k.b3.im > 0.0);
    }
}

#[test]
fn printed_x1_y1_t1_match_on_zero_to_theta0() {
    for l in launches() {
        let (p, a) = Printed::new(&l);
        for th in interior(l.theta0(), 0.0, 6) {
            let (u, s) = (th.tan(), a.state(th));
            let at = |what: &str| format!("{l:?} {what} at {:.2} deg", th.to_degrees());
            assert_matches(p.x1(u) - p.x1(p.u0), s[0], &at("x1"));
            assert_matches(p.y1(u) - p.y1(p.u0), s[1], &at("y1"));
            assert_matches(p.t1(u) - p.t1(p.u0), s[2], &at("t1"));
        }
    }
}

#[test]
fn printed_x2_y2_t2_match_on_theta1_to_zero() {
    for l in launches() {
        let (p, a) = Printed::new(&l);
        let s0 = a.state(0.0);
        for th in interior(0.0, a.theta1(), 6) {
            let (u, s) = (th.tan(), a.state(th));
            let at = |what: &str| format!("{l:?} {what} at {:.2} deg", th.to_degrees());
            assert_matches(p.x2(u) - p.x2(0.0), s[0] - s0[0], &at("x2"));
            assert_matches(p.y2(u) - p.y2(0.0), s[1] - s0[1], &at("y2"));
            assert_matches(p.t2(u) - p.t2(0.0), s[2] - s0[2], &at("t2"));
        }
    }
}

#[test]
fn printed_x3_t3_and_corrected_y3_match_below_theta1() {
    for l in launches() {
        let (p, a) = Printed::new(&l);
        let s1 = a.state(a.theta1());
        for th in interior(a.theta1(), -FRAC_PI_2 + 1e-3, 6) {
            let (u, s) = (th.tan(), a.state(th));
            let at = |what: &str| format!("{l:?} {what} at {:.4} deg", th.to_degrees());
            assert_matches(p.x3(u) - p.x3(p.u1), s[0] - s1[0], &at("x3"));
            assert_matches(
                p.y3_corrected(u) - p.y3_corrected(p.u1),
                s[1] - s1[1],
                &at("corrected y3"),
            );
            assert_matches(p.t3(u) - p.t3(p.u1), s[2] - s1[2], &at("t3"));
        }
    }
}

#[test]
fn printed_formula_11_equals_the_real_form_and_the_sum_of_10() {
    for l in launches() {
        let (p, a) = Printed::new(&l);
        let want = a.asymptote_11();
        assert_matches(p.asymptote_11(), want, &format!("{l:?} (11)"));
        assert_matches(p.asymptote_10(), want, &format!("{l:?} (10) at -90 deg"));
        assert!(rel(a.asymptote_piecewise(), want) < TOLERANCE);
    }
    // Figure 4: (11) gives 293.9 m.
    let (p, _) = Printed::new(&Launch::figure_4());
    assert_eq!(format!("{:.1}", p.asymptote_11().re), "293.9");
}

#[test]
fn printed_y3_is_wrong_and_the_corrected_sign_matches_exact() {
    // Erratum of section 4: against the exact quadrature, the increment of y
    // from theta1 to -85 deg is far off with the printed sign of the log term
    // and within 2 % with it flipped.
    let theta = (-85f64).to_radians();
    for l in launches() {
        let (p, a) = Printed::new(&l);
        let e = Exact::new(&l);
        let th1 = a.theta1();
        let exact = e.y(theta) - e.y(th1);
        let (u, u1) = (theta.tan(), p.u1);
        let printed = p.y3_printed(u) - p.y3_printed(u1);
        let corrected = p.y3_corrected(u) - p.y3_corrected(u1);
        assert!(printed.im.abs() < 1e-9 * exact.abs());
        assert!(
            rel(printed.re, exact) > 0.10,
            "{l:?}: printed y3 increment {} vs exact {exact}",
            printed.re
        );
        assert!(
            rel(corrected.re, exact) < 0.02,
            "{l:?}: corrected y3 increment {} vs exact {exact}",
            corrected.re
        );
        // With the printed sign the projectile rises again as theta -> -90 deg.
        let (y_a, y_b, y_c) = (
            p.y3_printed((-FRAC_PI_2 + 1e-3).tan()).re,
            p.y3_printed((-FRAC_PI_2 + 1e-6).tan()).re,
            p.y3_printed((-FRAC_PI_2 + 1e-9).tan()).re,
        );
        assert!(
            y_a < y_b && y_b < y_c,
            "{l:?}: printed y3 does not rise: {y_a} {y_b} {y_c}"
        );
        // ... while the corrected one falls, as y must.
        let (y_a, y_b) = (
            p.y3_corrected((-FRAC_PI_2 + 1e-3).tan()).re,
            p.y3_corrected((-FRAC_PI_2 + 1e-6).tan()).re,
        );
        assert!(y_b < y_a, "{l:?}: corrected y3 does not fall");
    }
}

/// The trap of (13): x_as = L + ln[(e^2 V1/V2)^cos(theta1) (V1 sqrt k)^cos(theta2)]/(2 g k)
/// writes theta1 in the exponent, but V1 = V(theta_d) and theta2 = (theta_d - pi/2)/2
/// say that this theta1 is the impact angle theta_d, not section 4's
/// theta1 = -theta0/2 - 45 deg. At Fig. 4, (13) as meant gives 257.65 m; with
/// section 4's theta1 in the exponent, 270.76 m (-8.1 % against 294.74 exact).
#[test]
fn formula_13_with_section_4s_theta1_is_the_trap() {
    use projectile_widget::physics::drag::Drag;
    use projectile_widget::physics::literature::formula_13;
    let l = Launch::figure_4();
    let (g, k) = (l.g(), l.k());
    let f = formula_13(&l);
    let drag = Drag::new(&l);
    let v1 = drag.speed(f.theta_d);
    let theta2 = 0.5 * (f.theta_d - FRAC_PI_2);
    let v2 = drag.speed(theta2);
    let with_exponent = |theta1: f64| {
        let log = theta1.cos() * (2.0 + (v1 / v2).ln()) + theta2.cos() * (v1 * k.sqrt()).ln();
        f.l + log / (2.0 * g * k)
    };
    assert_eq!(format!("{:.2}", with_exponent(f.theta_d)), "257.65");
    assert_eq!(format!("{:.2}", f.x_as), "257.65");
    let trap = with_exponent(-l.theta0() / 2.0 - std::f64::consts::FRAC_PI_4);
    assert_eq!(format!("{trap:.2}"), "270.76");
    assert_eq!(format!("{:.1}", 100.0 * (trap / 294.7416 - 1.0)), "-8.1");
}
