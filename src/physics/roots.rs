//! A bracketed, safeguarded Newton iteration for the events y(theta) = 0.
//!
//! Newton steps use the exact derivative; any step that leaves the bracket (or
//! fails to shrink it fast enough) is replaced by bisection, so convergence is
//! guaranteed once `f(lo)` and `f(hi)` differ in sign (Numerical Recipes, `rtsafe`).

/// Finds `x` in `[lo, hi]` with `f(x) = 0`, where `fdf(x) = (f(x), f'(x))` and
/// `f(lo)`, `f(hi)` have opposite signs. Returns `None` if they do not.
///
/// # Examples
/// ```
/// use projectile_widget::physics::roots::newton_bracketed;
/// let r = newton_bracketed(|x: f64| (x * x - 2.0, 2.0 * x), 0.0, 2.0, 1e-15).unwrap();
/// assert!((r - 2f64.sqrt()).abs() < 1e-15);
/// ```
pub fn newton_bracketed(
    mut fdf: impl FnMut(f64) -> (f64, f64),
    lo: f64,
    hi: f64,
    x_tol: f64,
) -> Option<f64> {
    let (flo, _) = fdf(lo);
    let (fhi, _) = fdf(hi);
    if flo == 0.0 {
        return Some(lo);
    }
    if fhi == 0.0 {
        return Some(hi);
    }
    if !(flo.is_finite() && fhi.is_finite()) || flo.signum() == fhi.signum() {
        return None;
    }
    // Orient so that f(neg) < 0 < f(pos).
    let (mut neg, mut pos) = if flo < 0.0 { (lo, hi) } else { (hi, lo) };
    let mut x = 0.5 * (lo + hi);
    let mut dx_old = (hi - lo).abs();
    for _ in 0..200 {
        let (fx, dfx) = fdf(x);
        if fx == 0.0 {
            return Some(x);
        }
        if fx < 0.0 {
            neg = x;
        } else {
            pos = x;
        }
        let newton = x - fx / dfx;
        let inside = (newton - neg) * (newton - pos) < 0.0;
        let (next, dx) = if inside && dfx.is_finite() && (fx / dfx).abs() < 0.5 * dx_old {
            (newton, (fx / dfx).abs())
        } else {
            let mid = 0.5 * (neg + pos);
            (mid, (pos - neg).abs() * 0.5)
        };
        dx_old = dx;
        x = next;
        if dx <= x_tol * (1.0 + x.abs()) || (pos - neg).abs() <= x_tol * (1.0 + x.abs()) {
            return Some(x);
        }
    }
    Some(x)
}

/// Bisection for the boundary of a monotone predicate: `below(lo)` is true,
/// `below(hi)` false; returns `hi` after `iterations` halvings (an upper
/// bound within `(hi - lo) / 2^iterations` of the boundary).
///
/// # Examples
/// ```
/// use projectile_widget::physics::roots::bisect;
/// let r = bisect(|x| x * x < 2.0, 0.0, 2.0, 60);
/// assert!((r - 2f64.sqrt()).abs() < 1e-15);
/// ```
pub fn bisect(below: impl Fn(f64) -> bool, mut lo: f64, mut hi: f64, iterations: u32) -> f64 {
    for _ in 0..iterations {
        let mid = 0.5 * (lo + hi);
        if below(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    hi
}

/// The maximum of a unimodal `f` on `[lo, hi]`, to `x_tol` in x, by Brent's
/// method (golden-section steps with parabolic interpolation; Numerical
/// Recipes, `brent`, applied to -f). Returns `(x, f(x))`.
///
/// # Examples
/// ```
/// use projectile_widget::physics::roots::maximize;
/// let (x, y) = maximize(|x: f64| (2.0 * x).sin(), 0.0, 1.5, 1e-10);
/// assert!((x - std::f64::consts::FRAC_PI_4).abs() < 1e-8 && (y - 1.0).abs() < 1e-15);
/// ```
pub fn maximize(f: impl Fn(f64) -> f64, lo: f64, hi: f64, x_tol: f64) -> (f64, f64) {
    const GOLD: f64 = 0.381_966_011_250_105_1; // (3 - sqrt 5) / 2
    let g = |x: f64| -f(x);
    let (mut a, mut b) = (lo.min(hi), lo.max(hi));
    let mut x = a + GOLD * (b - a);
    let (mut w, mut v) = (x, x);
    let mut fx = g(x);
    let (mut fw, mut fv) = (fx, fx);
    let (mut d, mut e) = (0.0f64, 0.0f64);
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        let tol = x_tol + 1e-12 * x.abs();
        if (x - m).abs() <= 2.0 * tol - 0.5 * (b - a) {
            break;
        }
        let mut golden = true;
        if e.abs() > tol {
            // A parabola through x, w, v.
            let r = (x - w) * (fx - fv);
            let mut q = (x - v) * (fx - fw);
            let mut p = (x - v) * q - (x - w) * r;
            q = 2.0 * (q - r);
            if q > 0.0 {
                p = -p;
            }
            q = q.abs();
            if p.abs() < (0.5 * q * e).abs() && p > q * (a - x) && p < q * (b - x) {
                e = d;
                d = p / q;
                let u = x + d;
                if u - a < 2.0 * tol || b - u < 2.0 * tol {
                    d = if x < m { tol } else { -tol };
                }
                golden = false;
            }
        }
        if golden {
            e = if x < m { b - x } else { a - x };
            d = GOLD * e;
        }
        let u = if d.abs() >= tol {
            x + d
        } else {
            x + tol.copysign(d)
        };
        let fu = g(u);
        if fu <= fx {
            if u < x {
                b = x;
            } else {
                a = x;
            }
            (v, fv, w, fw, x, fx) = (w, fw, x, fx, u, fu);
        } else {
            if u < x {
                a = u;
            } else {
                b = u;
            }
            if fu <= fw || w == x {
                (v, fv, w, fw) = (w, fw, u, fu);
            } else if fu <= fv || v == x || v == w {
                (v, fv) = (u, fu);
            }
        }
    }
    (x, -fx)
}
