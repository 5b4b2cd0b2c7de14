//! The literature's models on the page (issue 24), in this on-demand module beside the
//! lab: `models()` is `solve().models` (the same [`Estimates`] as `examples/solve`),
//! `modelPath()` a model's y(x) for the trajectory chart's overlay, and `mapAxes()` /
//! `mapCells()` the error map, a few cells a call, so that the page computes it in slices
//! ([`map::cell`]: each cell solved exactly and by every model of [`MODELS`]).
//! `www/js/models.js` calls them.

use js_sys::{Array, Float64Array, Object};
use projectile_widget::physics::approx::map::{self, RATIO_RANGE, THETA0_RANGE};
use projectile_widget::physics::approx::{Quantity, MODELS};
use projectile_widget::physics::{Launch, ParamError};
use projectile_widget::schema::{Param, Values};
use projectile_widget::solution::Estimates;
use wasm_bindgen::prelude::*;

use crate::{get, put, to_js};

fn param_error(e: &ParamError) -> JsValue {
    let err: JsValue = js_sys::Error::new(&e.to_string()).into();
    put(&err, "param", &JsValue::from_str(e.param().name()));
    put(&err, "reason", &JsValue::from_str(e.reason().name()));
    put(&err, "value", &JsValue::from_f64(e.value()));
    err
}

/// A launch from `{v0, theta0, k, g, h0}` (`solve().params`; a missing one at its default).
fn launch(values: &JsValue) -> Result<Launch, JsValue> {
    let mut v = Values::defaults();
    for p in Param::ALL {
        if let Some(x) = get(values, p.name()).as_f64() {
            v = v.with(p, x);
        }
    }
    Launch::from_values(v).map_err(|e| param_error(&e))
}

/// `models({v0, theta0, k, g, h0})`: `solve().models`, each model's estimate by its key
/// (`{h?, xA?, l?, t?, thetaD?, xAs?, bestTheta0?, claimed, breaks}`).
///
/// # Errors
/// A JS `Error` with `param`, `reason` and `value` for a launch outside the domain.
#[wasm_bindgen]
pub fn models(values: JsValue) -> Result<JsValue, JsValue> {
    to_js(&Estimates::of(&launch(&values)?))
}

/// `modelList()`: `[{key, path}]`, every model in `MODELS`' order; `path` where it gives y(x).
#[wasm_bindgen(js_name = modelList)]
pub fn model_list() -> Array {
    let probe = Launch::figure_4();
    MODELS
        .iter()
        .map(|m| {
            let o = Object::new();
            put(&o, "key", &JsValue::from_str(m.key()));
            put(
                &o,
                "path",
                &JsValue::from_bool(m.path(&probe, 0.0).is_some()),
            );
            JsValue::from(o)
        })
        .collect()
}

/// `modelPath(values, key, n)`: model `key`'s y(x) at `n` + 1 points from x = 0 to its own
/// range L (from the launch point's level), as `[x0, y0, x1, y1, …]` in metres; empty
/// where the model gives no path or no finite L. A point the formula gives no finite y at
/// is left out.
///
/// # Errors
/// As [`models`].
#[wasm_bindgen(js_name = modelPath)]
pub fn model_path(values: JsValue, key: &str, n: u32) -> Result<Vec<f64>, JsValue> {
    let launch = launch(&values)?;
    let Some(m) = projectile_widget::physics::approx::by_key(key) else {
        return Ok(Vec::new());
    };
    let level = launch.with_h0(0.0).map_err(|e| param_error(&e))?;
    let Some(l) = m.estimate(&level).l.filter(|l| *l > 0.0) else {
        return Ok(Vec::new());
    };
    let n = n.clamp(2, 4000);
    let mut out = Vec::with_capacity(2 * n as usize + 2);
    for i in 0..=n {
        let x = l * f64::from(i) / f64::from(n);
        if let Some(y) = m.path(&launch, x) {
            out.extend([x, y]);
        }
    }
    Ok(out)
}

/// Per cell, per model: one number per quantity of [`Quantity::ALL`], then `claimed`.
const PER_MODEL: usize = Quantity::ALL.len() + 1;
/// The code of a quantity the model does not give at a cell.
const NONE: f64 = -1.0;
/// The code of a quantity whose formula breaks at a cell.
const BREAKS: f64 = -2.0;

/// `mapAxes(nRatio, nAngle)`: `{ratios, angles, models, quantities}`: the columns' V0√k
/// (log-spaced over the sliders' range), the rows' θ0 (degrees), the model keys and the
/// quantity names (`"l"`, `"h"`, `"t"`, `"xAs"`) in the order of `mapCells`' numbers.
#[wasm_bindgen(js_name = mapAxes)]
pub fn map_axes(n_ratio: u32, n_angle: u32) -> Result<JsValue, JsValue> {
    let o: JsValue = Object::new().into();
    let ratios = map::axis(n_ratio.max(2) as usize, RATIO_RANGE, true);
    let angles = map::axis(n_angle.max(2) as usize, THETA0_RANGE, false);
    put(&o, "ratios", &Float64Array::from(&ratios[..]));
    put(&o, "angles", &Float64Array::from(&angles[..]));
    put(
        &o,
        "models",
        &MODELS
            .iter()
            .map(|m| JsValue::from_str(m.key()))
            .collect::<Array>(),
    );
    put(&o, "quantities", &to_js(&Quantity::ALL)?);
    put(&o, "perModel", &JsValue::from_f64(PER_MODEL as f64));
    Ok(o)
}

/// `mapCells(nRatio, nAngle, start, out)`: fills `out` (a Float64Array, written in place:
/// no new array a call) with the cells from `start` on, as many as fit in it, of the map
/// in column order (cell `i * nAngle + j` is column i, V0√k, and row j, θ0: along a
/// column a cell costs about what its neighbour does, so that the page can size its
/// calls by the last one), each as `MODELS.len()` groups of [`Quantity::ALL`]'s relative
/// errors against the exact model (>= 0; -1 where the model does not give the quantity,
/// -2 where its formula breaks) followed by 1 if the cell is inside the model's claim,
/// else 0. Never NaN: a cell outside the domain is all -1. Returns the cells written.
#[wasm_bindgen(js_name = mapCells)]
pub fn map_cells(n_ratio: u32, n_angle: u32, start: u32, out: &mut [f64]) -> u32 {
    let (n, m) = (n_ratio.max(2) as usize, n_angle.max(2) as usize);
    let ratios = map::axis(n, RATIO_RANGE, true);
    let angles = map::axis(m, THETA0_RANGE, false);
    let stride = MODELS.len() * PER_MODEL;
    let mut written = 0;
    for (c, slot) in (start as usize..n * m).zip(out.chunks_exact_mut(stride)) {
        written += 1;
        let Some(cell) = map::cell(ratios[c / m], angles[c % m]) else {
            slot.fill(NONE);
            continue;
        };
        for ((k, e), group) in cell
            .models
            .iter()
            .enumerate()
            .zip(slot.chunks_exact_mut(PER_MODEL))
        {
            for (q, v) in Quantity::ALL.into_iter().zip(group.iter_mut()) {
                *v = if e.breaks.contains(&q) {
                    BREAKS
                } else {
                    match cell.error(k, q) {
                        Some((err, _)) if err.is_finite() => err,
                        Some(_) => BREAKS,
                        None => NONE,
                    }
                };
            }
            group[PER_MODEL - 1] = if e.claimed { 1.0 } else { 0.0 };
        }
    }
    written
}
