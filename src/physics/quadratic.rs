//! Definite integrals over a quadratic `q(u) = a u^2 + b u + c`, in real,
//! cancellation-free forms. These are the building blocks of (6)-(8) and (10).
//!
//! With `w = 2 a u + b` and the discriminant `Delta = 4ac - b^2`, we have
//! `4 a q = w^2 + Delta` and:
//!
//! ```text
//! int du / q      = (2/sqrt(Delta)) [atan(w/sqrt(Delta))]        (Delta > 0)
//!                 = (1/s) [ln |(w - s)/(w + s)|],  s = sqrt(-Delta)  (Delta < 0)
//! ```
//!
//! The paper writes the first form for both signs (b3 = sqrt(-1 - 4 b1 b2) is
//! imaginary for every launch): `atan(i y)/i = atanh(y)` makes the two agree.
//! Here the difference of two arctangents is folded into one,
//!
//! ```text
//! atan(wb/r) - atan(wa/r) = atan(r (wb - wa) / (r^2 + wa wb))          (r^2 + wa wb > 0)
//! ```
//!
//! and `atan(r z)/r = z atanc(r^2 z^2)` with `atanc(x) = atan(sqrt x)/sqrt x`
//! (continued to `atanh(sqrt(-x))/sqrt(-x)` for x < 0 and by its series near 0).
//! One formula then serves either sign of Delta, stays accurate as Delta -> 0, and
//! accepts an infinite endpoint (u = tan(-pi/2)).

/// `q(u) = a u^2 + b u + c`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Quadratic {
    /// u^2 coefficient.
    pub a: f64,
    /// u coefficient.
    pub b: f64,
    /// constant.
    pub c: f64,
}

/// `atanc(x) = atan(sqrt x)/sqrt x`, real-analytic through x = 0:
/// `atanh(sqrt(-x))/sqrt(-x)` for x < 0, `1 - x/3 + x^2/5 - ...` near 0.
pub fn atanc(x: f64) -> f64 {
    if x.abs() < 1e-4 {
        // Series to x^4: truncation < 1e-20 relative.
        1.0 + x * (-1.0 / 3.0 + x * (1.0 / 5.0 + x * (-1.0 / 7.0 + x / 9.0)))
    } else if x > 0.0 {
        let r = x.sqrt();
        r.atan() / r
    } else {
        let r = (-x).sqrt();
        r.atanh() / r
    }
}

impl Quadratic {
    /// The discriminant `Delta = 4ac - b^2`.
    pub fn delta(&self) -> f64 {
        4.0 * self.a * self.c - self.b * self.b
    }

    /// q(u).
    pub fn at(&self, u: f64) -> f64 {
        (self.a * u + self.b) * u + self.c
    }

    fn w(&self, u: f64) -> f64 {
        2.0 * self.a * u + self.b
    }

    /// The real roots `p <= r` when Delta < 0, computed without cancellation
    /// (Numerical Recipes, section 5.6): `t = -(b + sign(b) sqrt(D))/2`,
    /// roots `t/a` and `c/t`; and `sqrt(D) = sqrt(-Delta)`.
    fn roots(&self) -> Option<(f64, f64, f64)> {
        let d = self.b * self.b - 4.0 * self.a * self.c;
        if d <= 0.0 || self.a == 0.0 {
            return None;
        }
        let sd = d.sqrt();
        let t = -0.5 * (self.b + self.b.signum() * sd);
        let (r1, r2) = (t / self.a, self.c / t);
        Some((r1.min(r2), r1.max(r2), sd))
    }

    /// `int_{ua}^{ub} du / q(u)` over an interval where q has no zero.
    /// `ub` may be infinite. See [`Anchored`].
    pub fn int_recip(&self, ua: f64, ub: f64) -> f64 {
        Anchored::new(*self, ua).recip(ub).0
    }

    /// `int_{ua}^{ub} u du / q(u)`. Infinite if `ub` is. See [`Anchored`].
    pub fn int_u_recip(&self, ua: f64, ub: f64) -> f64 {
        Anchored::new(*self, ua).recip(ub).1
    }

    /// `int_{ua}^{ub} du / sqrt(-q(u))` for `a > 0` where `q < 0`. See [`Anchored`].
    pub fn int_rsqrt_neg(&self, ua: f64, ub: f64) -> f64 {
        Anchored::new(*self, ua).rsqrt_neg(ub)
    }

    /// `int_{ua}^{ub} du / sqrt(q(u))` for `a > 0` where `q > 0` and
    /// `w = 2au + b < 0`. See [`Anchored`].
    pub fn int_rsqrt_left(&self, ua: f64, ub: f64) -> f64 {
        Anchored::new(*self, ua).rsqrt_left(ub)
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum Form {
    /// Delta < 0: real roots p < r, `sd = sqrt(-Delta)`, `dp = ua - p`, `dr = ua - r`.
    Roots {
        p: f64,
        r: f64,
        sd: f64,
        dp: f64,
        dr: f64,
    },
    /// Delta >= 0: the folded arctangent.
    Atan { delta: f64, wa: f64 },
}

/// The integrals over `q` from a fixed lower limit `ua` to any `ub`, with
/// everything that depends only on `ua` computed once (the analytic model
/// evaluates each piece of (10) from its fixed joint at hundreds of angles).
///
/// - `int du/q`, Delta >= 0: `(2/sqrt(Delta)) [atan(w/sqrt(Delta))]`, folded into
///   one arctangent `2 z atanc(Delta z^2)`, `z = (wb - wa)/(Delta + wa wb)`.
/// - `int du/q`, Delta < 0 (real roots p < r): `(1/sqrt(-Delta)) [ln|(u - r)/(u - p)|]`,
///   each logarithm of a ratio taken as `ln_1p((ub - ua)/(ua - root))`. That stays
///   accurate as a -> 0 (one root runs off to infinity), where `w` crowds against
///   `sqrt(-Delta)` and the arctangent form loses every digit (theta0 = 1e-6 deg at
///   V0 sqrt(k) = 1e4 gave NaN).
/// - `int u du/q`: `[ln|q|]/(2a) - (b/2a) int du/q` for Delta >= 0, and by partial
///   fractions `(1/sqrt(-Delta)) [r ln|u - r| - p ln|u - p|]` for Delta < 0, which
///   avoids dividing a difference of O(1) terms by a tiny a.
/// - `int du/sqrt(-q)` (a > 0, q < 0): `[asin(w/s)]/sqrt(a)`, with
///   `asin(w/s) = atan2(w, sqrt(-4 a q))`.
/// - `int du/sqrt(q)` (a > 0, q > 0, w < 0): `[-ln(R - w)]/sqrt(a)`,
///   `R = sqrt(w^2 + Delta) = 2 sqrt(a q)`. `R - w` is a sum of positive terms, so
///   nothing cancels as u -> -inf (the printed `ln|w + R|` loses every digit there).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Anchored {
    q: Quadratic,
    ua: f64,
    form: Form,
    /// q(ua)
    qa: f64,
    /// asin(w/s) at ua, for `rsqrt_neg`.
    angle_a: f64,
    /// R - w at ua, for `rsqrt_left`.
    left_a: f64,
    /// 1/sqrt(a)
    inv_sqrt_a: f64,
}

impl Anchored {
    /// Prepares the integrals from `ua`.
    pub fn new(q: Quadratic, ua: f64) -> Self {
        let form = match q.roots() {
            Some((p, r, sd)) => Form::Roots {
                p,
                r,
                sd,
                dp: ua - p,
                dr: ua - r,
            },
            None => Form::Atan {
                delta: q.delta(),
                wa: q.w(ua),
            },
        };
        let mut an = Anchored {
            q,
            ua,
            form,
            qa: q.at(ua),
            angle_a: 0.0,
            left_a: 0.0,
            inv_sqrt_a: 1.0 / q.a.sqrt(),
        };
        an.angle_a = an.angle(ua);
        an.left_a = an.left(ua);
        an
    }

    fn angle(&self, u: f64) -> f64 {
        let q = &self.q;
        q.w(u).atan2((-4.0 * q.a * q.at(u)).max(0.0).sqrt())
    }

    fn left(&self, u: f64) -> f64 {
        let q = &self.q;
        2.0 * (q.a * q.at(u)).max(0.0).sqrt() - q.w(u)
    }

    /// `(int_{ua}^{ub} du/q, int_{ua}^{ub} u du/q)`.
    pub fn recip(&self, ub: f64) -> (f64, f64) {
        let ua = self.ua;
        if ua == ub {
            return (0.0, 0.0);
        }
        if ub.is_finite() && self.root_distance(0.5 * (ua + ub)) > 4.0 * (ub - ua).abs() {
            return self.recip_gauss(ub);
        }
        match self.form {
            Form::Roots { p, r, sd, dp, dr } => {
                if ub.is_infinite() {
                    // The u/q integral diverges like ln|u|/a.
                    let i1 = (ub - ua).signum() * self.q.a.signum() * f64::INFINITY;
                    return ((dp / dr).abs().ln() / sd, i1);
                }
                let (lr, lp) = (((ub - ua) / dr).ln_1p(), ((ub - ua) / dp).ln_1p());
                ((lr - lp) / sd, (r * lr - p * lp) / sd)
            }
            Form::Atan { delta, wa } => {
                let wb = self.q.w(ub);
                let i0 = if delta > 0.0 && (delta + wa * wb) <= 0.0 {
                    // The arctangents have opposite signs: no cancellation, and
                    // the folded form would need a branch shift.
                    let r = delta.sqrt();
                    2.0 / r * ((wb / r).atan() - (wa / r).atan())
                } else {
                    // z = (wb - wa)/(Delta + wa wb), arranged to survive |wb| = inf.
                    let (num, den) = if wb.abs() > wa.abs() {
                        (1.0 - wa / wb, delta / wb + wa)
                    } else {
                        (wb / wa - 1.0, delta / wa + wb)
                    };
                    let z = num / den;
                    2.0 * z * atanc(delta * z * z)
                };
                let log_ratio = (self.q.at(ub) / self.qa).abs().ln();
                (i0, (log_ratio - self.q.b * i0) / (2.0 * self.q.a))
            }
        }
    }

    /// Distance from `u` to the nearest root of q, real or complex
    /// (`-b/2a +- i sqrt(Delta)/2a` when Delta > 0).
    fn root_distance(&self, u: f64) -> f64 {
        match self.form {
            Form::Roots { p, r, .. } => (u - p).abs().min((u - r).abs()),
            Form::Atan { delta, .. } => {
                let two_a = 2.0 * self.q.a;
                (u + self.q.b / two_a).hypot(delta.max(0.0).sqrt() / two_a)
            }
        }
    }

    /// Both integrals by 8-point Gauss-Legendre, for an interval much shorter
    /// than its distance to the roots of q. There the closed forms subtract
    /// nearly equal terms (at V0 sqrt(k) = 0.003, theta0 = 0.5 deg the u/q
    /// integral lost 6 digits), while 1/q and u/q are analytic in a disc
    /// 8 half-lengths wide, where the rule's error is below 1e-18 (its error
    /// shrinks like rho^-16 with rho the Bernstein-ellipse parameter, here > 15).
    fn recip_gauss(&self, ub: f64) -> (f64, f64) {
        const X: [f64; 4] = [
            0.183_434_642_495_649_8,
            0.525_532_409_916_329,
            0.796_666_477_413_626_7,
            0.960_289_856_497_536_3,
        ];
        const W: [f64; 4] = [
            0.362_683_783_378_362,
            0.313_706_645_877_887_3,
            0.222_381_034_453_374_5,
            0.101_228_536_290_376_3,
        ];
        let (mid, half) = (0.5 * (self.ua + ub), 0.5 * (ub - self.ua));
        let (mut i0, mut i1) = (0.0, 0.0);
        for (x, w) in X.iter().zip(W) {
            for u in [mid - half * x, mid + half * x] {
                let r = w / self.q.at(u);
                i0 += r;
                i1 += r * u;
            }
        }
        (i0 * half, i1 * half)
    }

    /// `int_{ua}^{ub} du / sqrt(-q)` (a > 0, q < 0 between the roots).
    pub fn rsqrt_neg(&self, ub: f64) -> f64 {
        (self.angle(ub) - self.angle_a) * self.inv_sqrt_a
    }

    /// `int_{ua}^{ub} du / sqrt(q)` (a > 0, q > 0, left of the vertex).
    pub fn rsqrt_left(&self, ub: f64) -> f64 {
        (self.left_a / self.left(ub)).ln() * self.inv_sqrt_a
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::quadrature::integrate;

    fn check(q: Quadratic, ua: f64, ub: f64) {
        let num = |g: &dyn Fn(f64) -> f64| integrate(g, ua, ub, 0.0, 1e-14, 400).value;
        let r0 = num(&|u| 1.0 / q.at(u));
        let r1 = num(&|u| u / q.at(u));
        let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * b.abs().max(1e-300);
        assert!(
            close(q.int_recip(ua, ub), r0),
            "{q:?} recip {} {r0}",
            q.int_recip(ua, ub)
        );
        assert!(
            close(q.int_u_recip(ua, ub), r1),
            "{q:?} u/q {} {r1}",
            q.int_u_recip(ua, ub)
        );
    }

    #[test]
    fn reciprocal_integrals_match_quadrature_for_every_discriminant_sign() {
        check(
            Quadratic {
                a: 1.0,
                b: 1.0,
                c: 2.0,
            },
            -3.0,
            4.0,
        ); // Delta > 0, branch case
        check(
            Quadratic {
                a: 1.0,
                b: 1.0,
                c: 2.0,
            },
            0.5,
            4.0,
        ); // Delta > 0, folded
        check(
            Quadratic {
                a: 0.3,
                b: 1.0,
                c: -1.4,
            },
            0.0,
            1.0,
        ); // Delta < 0, q < 0
        check(
            Quadratic {
                a: 0.3,
                b: -1.0,
                c: 1.4,
            },
            -5.0,
            0.0,
        ); // Delta > 0
        check(
            Quadratic {
                a: 0.25,
                b: -1.0,
                c: 1.0 + 1e-9,
            },
            -5.0,
            0.0,
        ); // Delta ~ 0
        check(
            Quadratic {
                a: 0.2,
                b: -1.0,
                c: 1.0,
            },
            -5.0,
            0.0,
        ); // Delta < 0, q > 0
    }

    #[test]
    fn short_intervals_use_gauss_legendre_and_keep_every_digit() {
        // Nearly constant q over the interval: the closed forms cancel; the
        // 8-point rule must be exact for these (degree <= 15 polynomials in
        // disguise) to rounding. Reference: direct adaptive quadrature.
        let q = Quadratic {
            a: 0.0029,
            b: 1.0,
            c: -1.1e5,
        };
        let (ua, ub) = (0.0087, 0.0);
        let an = Anchored::new(q, ua);
        let (i0, i1) = an.recip(ub);
        let r0 = integrate(|u| 1.0 / q.at(u), ua, ub, 0.0, 1e-15, 100).value;
        let r1 = integrate(|u| u / q.at(u), ua, ub, 0.0, 1e-15, 100).value;
        assert!((i0 - r0).abs() <= 1e-14 * r0.abs(), "{i0} {r0}");
        assert!((i1 - r1).abs() <= 1e-13 * r1.abs(), "{i1} {r1}");
        // Where both are well conditioned (roots at +-5, interval [-0.6, 0.6],
        // just inside the switch-over), the rule agrees with the closed forms:
        // a wrong node or weight in the table would show here.
        let q = Quadratic {
            a: 1.0,
            b: 0.0,
            c: -25.0,
        };
        let an = Anchored::new(q, -0.6);
        assert!(an.root_distance(0.0) > 4.0 * 1.2);
        let (g0, g1) = an.recip_gauss(0.6);
        let (c0, c1) = match an.form {
            Form::Roots { p, r, sd, dp, dr } => {
                let (lr, lp) = ((1.2 / dr).ln_1p(), (1.2 / dp).ln_1p());
                ((lr - lp) / sd, (r * lr - p * lp) / sd)
            }
            Form::Atan { .. } => unreachable!("real roots"),
        };
        assert!((g0 - c0).abs() <= 1e-15 * c0.abs(), "{g0} {c0}");
        assert!((g1 - c1).abs() <= 1e-15, "{g1} {c1}"); // exactly 0 by symmetry
    }

    #[test]
    fn infinite_endpoint_gives_the_limit() {
        let q = Quadratic {
            a: 0.3,
            b: -1.0,
            c: 1.4,
        };
        let r = (q.delta()).sqrt();
        // int_{-inf}^{0} du/q = (2/r)(atan(b/r)... ) : reverse of 0 -> -inf.
        let limit = -(2.0 / r) * ((q.b / r).atan() + std::f64::consts::FRAC_PI_2);
        assert!((q.int_recip(0.0, f64::NEG_INFINITY) - limit).abs() < 1e-14);
    }

    #[test]
    fn root_integrals_match_quadrature() {
        let q = Quadratic {
            a: 0.3,
            b: 1.0,
            c: -1.4,
        };
        let r = integrate(|u| 1.0 / (-q.at(u)).sqrt(), 0.2, 1.0, 0.0, 1e-14, 400).value;
        assert!((q.int_rsqrt_neg(0.2, 1.0) - r).abs() < 1e-13 * r);
        let q = Quadratic {
            a: 0.3,
            b: -1.0,
            c: 1.4,
        };
        let r = integrate(|u| 1.0 / q.at(u).sqrt(), -50.0, 0.0, 0.0, 1e-14, 400).value;
        assert!((q.int_rsqrt_left(-50.0, 0.0) - r).abs() < 1e-13 * r);
        // Far left, where ln|w + R| would cancel completely.
        let big = q.int_rsqrt_left(-1e12, -1e11);
        assert!((big - 10f64.ln() / 0.3f64.sqrt()).abs() < 1e-9);
    }
}
