//! Shared test helpers: the launch grid that covers the supported domain.
#![allow(dead_code)]

use projectile_widget::physics::Launch;

/// V0 sqrt(k) over the supported 0.003..100 (the page's sliders reach 0.0032).
pub const SPEED_RATIOS: [f64; 10] = [0.003, 0.01, 0.03, 0.1, 0.3, 1.0, 3.0, 10.0, 30.0, 100.0];
/// theta0 over the supported 0.5..89.5 degrees, edges included.
pub const ANGLES: [f64; 11] = [
    0.5, 2.0, 10.0, 20.0, 30.0, 45.0, 60.0, 75.0, 85.0, 89.0, 89.5,
];
/// g over the supported 0.1..100.
pub const GRAVITIES: [f64; 3] = [0.1, 9.81, 100.0];

/// Every launch of the grid (k fixed at the paper's baseball value: the
/// problem depends on k only through V0 sqrt(k) and the length scale 1/(g k)).
pub fn grid() -> Vec<Launch> {
    let k: f64 = 0.000625;
    let mut out = Vec::new();
    for r in SPEED_RATIOS {
        for th in ANGLES {
            for g in GRAVITIES {
                out.push(Launch::new(r / k.sqrt(), th, k, g).expect("grid launch is valid"));
            }
        }
    }
    out
}

/// |a - b| / |b|.
pub fn rel(a: f64, b: f64) -> f64 {
    ((a - b) / b).abs()
}
