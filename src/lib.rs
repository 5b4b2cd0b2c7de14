//! Projectile trajectories under quadratic air drag, after Chudinov, Eltyshev and
//! Barykin, drawn on HTML canvases.
//!
//! Layers, from the bottom:
//! - [`physics`]: pure math (analytic formulas, RK4, exact quadrature), no browser;
//! - [`solution`]: the serde schema shared by `examples/solve` and the JS `solve()`.

pub mod physics;
pub mod solution;
