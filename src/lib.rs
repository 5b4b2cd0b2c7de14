//! Projectile trajectories under quadratic air drag, after Chudinov, Eltyshev and
//! Barykin, "Analytical construction of the projectile motion trajectory in
//! midair", drawn on HTML canvases.
//!
//! Layers, from the bottom (each uses only those above it in this list):
//! - `math` (wasm32 only): the C math functions (`sin`, `cos`, `pow`, ...) as the
//!   browser's `Math`, for size;
//! - [`digits`]: numbers as text (the browser's number printing on wasm32, for size);
//! - [`schema`]: every launch parameter defined once (name, unit, default, ranges);
//! - [`physics`]: pure math (analytic formulas, RK4, exact quadrature), no browser;
//! - [`presets`]: the paper's projectiles and the worlds, looked up by id;
//! - [`solution`]: the serde schema shared by `examples/solve` and the JS `solve()`;
//! - [`probe`], [`export`]: readings of one launch (probe, table rows, CSV);
//! - `lab`: a measured flight fitted (tables, the model with its sensitivities,
//!   Levenberg-Marquardt); natively, and in the lab's own wasm (`lab/`), not the widget's;
//! - [`chart`]: the charts, generic over any plotters backend; they only draw;
//! - [`widget`]: the widget's state (launch, flight, kept flights, zoom, caches,
//!   rollback) on any plotters backend, and the reading of JS parameters;
//! - [`codegen`] (native only): writes the schema for the page, `www/js/schema.js`;
//! - `web` (wasm32 only): the thin wasm-bindgen boundary: JS values and canvases.
#![cfg_attr(not(test), deny(clippy::unwrap_used, clippy::expect_used))]

pub mod chart;
#[cfg(not(target_arch = "wasm32"))]
pub mod codegen;
pub mod digits;
pub mod export;
mod math;
// Not in the widget's own wasm (feature `page`): the lab is a module of its own (lab/).
#[cfg(any(not(target_arch = "wasm32"), not(feature = "page")))]
pub mod lab;
pub mod physics;
pub mod presets;
pub mod probe;
pub mod schema;
pub mod solution;
#[cfg(all(target_arch = "wasm32", feature = "page"))]
pub mod web;
pub mod widget;
