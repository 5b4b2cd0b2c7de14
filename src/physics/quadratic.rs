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

    /// The real roots `p <= q` when Delta < 0, computed without cancellation
    /// (Numerical Recipes, section 5.6): `t = -(b + sign(b) sqrt(D))/2`,
    /// roots `t/a` and `c/t`.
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
    /// `ub` may be infinite.
    ///
    /// For Delta < 0 (real roots p < r) this is
    /// `(1/sqrt(-Delta)) [ln|(u - r)/(u - p)|]`, each logarithm of a ratio taken
    /// as `ln_1p((ub - ua)/(ua - root))`. That form stays accurate as a -> 0
    /// (one root runs off to infinity), where `w = 2au + b` crowds against
    /// `sqrt(-Delta)` and the arctangent form loses every digit (theta0 = 1e-6
    /// deg at V0 sqrt(k) = 1e4 gave NaN).
    pub fn int_recip(&self, ua: f64, ub: f64) -> f64 {
        if ua == ub {
            return 0.0;
        }
        if let Some((p, r, sd)) = self.roots() {
            if ub.is_infinite() {
                return ((ua - p) / (ua - r)).abs().ln() / sd;
            }
            let log_ratio = |root: f64| ((ub - ua) / (ua - root)).ln_1p();
            return (log_ratio(r) - log_ratio(p)) / sd;
        }
        let delta = self.delta();
        let (wa, wb) = (self.w(ua), self.w(ub));
        // z = (wb - wa) / (Delta + wa wb), arranged to survive |wb| = inf.
        let (num, den) = if wb.abs() > wa.abs() {
            (1.0 - wa / wb, delta / wb + wa)
        } else {
            (wb / wa - 1.0, delta / wa + wb)
        };
        if delta > 0.0 && (delta + wa * wb) <= 0.0 {
            // The arctangents have opposite signs: no cancellation, and the
            // folded form would need a branch shift.
            let r = delta.sqrt();
            return 2.0 / r * ((wb / r).atan() - (wa / r).atan());
        }
        let z = num / den;
        2.0 * z * atanc(delta * z * z)
    }

    /// `int_{ua}^{ub} u du / q(u) = [ln |q|]/(2a) - (b/2a) int du/q`.
    /// Infinite if `ub` is.
    ///
    /// For Delta < 0 it is `(1/sqrt(-Delta)) [r ln|u - r| - p ln|u - p|]`, by partial
    /// fractions, which avoids dividing a difference of O(1) terms by a tiny a.
    pub fn int_u_recip(&self, ua: f64, ub: f64) -> f64 {
        if ua == ub {
            return 0.0;
        }
        if let Some((p, r, sd)) = self.roots() {
            if ub.is_infinite() {
                // Diverges like ln|u|/a with the sign of (ub - ua)/a.
                return (ub - ua).signum() * self.a.signum() * f64::INFINITY;
            }
            let log_ratio = |root: f64| ((ub - ua) / (ua - root)).ln_1p();
            return (r * log_ratio(r) - p * log_ratio(p)) / sd;
        }
        let log_ratio = (self.at(ub) / self.at(ua)).abs().ln();
        (log_ratio - self.b * self.int_recip(ua, ub)) / (2.0 * self.a)
    }

    /// `int_{ua}^{ub} du / sqrt(-q(u))` for `a > 0` on an interval where
    /// `q < 0` (between the roots): `[asin(w/s)]/sqrt(a)`, `s^2 = -Delta`,
    /// with `asin(w/s) = atan2(w, sqrt(-4 a q))`.
    pub fn int_rsqrt_neg(&self, ua: f64, ub: f64) -> f64 {
        let angle = |u: f64| {
            self.w(u)
                .atan2((-4.0 * self.a * self.at(u)).max(0.0).sqrt())
        };
        (angle(ub) - angle(ua)) / self.a.sqrt()
    }

    /// `int_{ua}^{ub} du / sqrt(q(u))` for `a > 0` on an interval where `q > 0`
    /// and `w = 2au + b < 0` (left of the vertex):
    /// `[-ln(R - w)]/sqrt(a)`, `R = sqrt(w^2 + Delta) = 2 sqrt(a q)`.
    /// `R - w` is a sum of positive terms, so nothing cancels as u -> -inf
    /// (the printed `ln|w + R|` loses every digit there).
    pub fn int_rsqrt_left(&self, ua: f64, ub: f64) -> f64 {
        let p = |u: f64| 2.0 * (self.a * self.at(u)).sqrt() - self.w(u);
        (p(ua) / p(ub)).ln() / self.a.sqrt()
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
