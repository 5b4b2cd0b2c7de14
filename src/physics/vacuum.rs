//! The drag-free parabola, for comparison (k = 0):
//!
//! ```text
//! y(x) = x tan(theta0) - g x^2 / (2 V0^2 cos^2(theta0)),   range = V0^2 sin(2 theta0) / g
//! ```

use super::params::Launch;

/// The vacuum range V0^2 sin(2 theta0) / g, m.
pub fn range(launch: &Launch) -> f64 {
    let v0 = launch.v0();
    v0 * v0 * (2.0 * launch.theta0()).sin() / launch.g()
}

/// `n + 1` points (x, y) of the vacuum parabola for x evenly spaced on [0, x_end].
pub fn parabola(launch: &Launch, x_end: f64, n: usize) -> Vec<(f64, f64)> {
    let (v0, th, g) = (launch.v0(), launch.theta0(), launch.g());
    let (c, t) = (th.cos(), th.tan());
    let n = n.max(1);
    (0..=n)
        .map(|i| {
            let x = x_end * i as f64 / n as f64;
            (x, x * t - g * x * x / (2.0 * v0 * v0 * c * c))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_parabola_lands_at_the_vacuum_range() {
        let l = Launch::figure_4();
        let r = range(&l);
        assert!((r - 120.0 * 120.0 / 9.81).abs() < 1e-9);
        let p = parabola(&l, r, 10);
        assert!(p[10].1.abs() < 1e-9 && p[0] == (0.0, 0.0));
        assert!((p[5].1 - r / 4.0).abs() < 1e-9, "apex r/4 at 45 deg");
    }
}
