//! Projectile trajectories under quadratic air drag, after Chudinov, Eltyshev and
//! Barykin, "Analytical construction of the projectile motion trajectory in
//! midair", drawn on HTML canvases.
//!
//! Layers, from the bottom (each uses only those above it in this list):
//! - [`physics`]: pure math (analytic formulas, RK4, exact quadrature), no browser;
//! - [`solution`]: the serde schema shared by `examples/solve` and the JS `solve()`;
//! - [`export`]: CSV for lab reports;
//! - [`chart`]: the four charts, generic over any plotters backend;
//! - `web` (wasm32 only): the thin wasm-bindgen boundary.

pub mod chart;
pub mod export;
pub mod physics;
pub mod solution;
#[cfg(target_arch = "wasm32")]
pub mod web;
