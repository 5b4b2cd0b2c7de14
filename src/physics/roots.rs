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
