//! The lab's wasm boundary, a module of its own that the page loads on first use
//! (`www/js/lab.js`): `fit()`, `parseTable()` and `sample()` of
//! `projectile_widget::lab`. JS values in, the same JSON as `examples/fit` out;
//! errors are JS `Error`s with `reason`, `param`, `line`, `content`, `value`
//! ([`projectile_widget::lab::ErrorData`]).
//!
//! It depends on `projectile-widget` without its feature `page`, so none of the
//! widget's exports (`Widget`, `solve`) are linked into this module, and the
//! fit is not in the widget's module either (nothing there calls it).
//! The literature's models and their error map load here too ([`models`]).
#![cfg(target_arch = "wasm32")]

mod models;

use js_sys::{Array, Reflect};
use projectile_widget::lab::fit::{fit as run_fit, BallInput, FitInput};
use projectile_widget::lab::model::Param;
use projectile_widget::lab::parse::{parse, Decimal, Length, Options, Time};
use projectile_widget::lab::sample::sample_table;
use projectile_widget::lab::{ErrorData, LabError, Point};
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;

/// The most points `fit()` takes (the table's row limit).
const MAX_POINTS: u32 = projectile_widget::lab::parse::MAX_ROWS as u32;

fn put(target: &JsValue, key: &str, value: &JsValue) {
    let _ = Reflect::set(target, &JsValue::from_str(key), value);
}

fn js_error(e: &LabError) -> JsValue {
    let d = ErrorData::from(e);
    let err: JsValue = js_sys::Error::new(&d.message).into();
    put(&err, "reason", &JsValue::from_str(d.reason));
    put(&err, "param", &JsValue::from_str(&d.param));
    if let Some(line) = d.line {
        put(&err, "line", &JsValue::from_f64(line as f64));
    }
    if let Some(c) = &d.content {
        put(&err, "content", &JsValue::from_str(c));
    }
    if let Some(v) = d.value {
        put(&err, "value", &JsValue::from_f64(v));
    }
    err
}

fn to_js<T: serde::Serialize>(value: &T) -> Result<JsValue, JsValue> {
    value
        .serialize(&serde_wasm_bindgen::Serializer::json_compatible())
        .map_err(|e| JsValue::from(js_sys::Error::new(&e.to_string())))
}

fn get(obj: &JsValue, key: &str) -> JsValue {
    if obj.is_object() {
        Reflect::get(obj, &JsValue::from_str(key)).unwrap_or(JsValue::UNDEFINED)
    } else {
        JsValue::UNDEFINED
    }
}

fn bad(param: &'static str, value: f64) -> LabError {
    LabError::BadValue { param, value }
}

/// A number field: `None` if absent, an error if present but not a finite number.
fn number(obj: &JsValue, key: &str, param: &'static str) -> Result<Option<f64>, LabError> {
    let v = get(obj, key);
    if v.is_undefined() || v.is_null() {
        return Ok(None);
    }
    match v.as_f64() {
        Some(x) if x.is_finite() => Ok(Some(x)),
        Some(x) => Err(bad(param, x)),
        None => Err(bad(param, f64::NAN)),
    }
}

fn points(list: &JsValue) -> Result<Vec<Point>, LabError> {
    let Some(arr) = list.dyn_ref::<Array>() else {
        return Err(LabError::TooFewPoints { points: 0, need: 4 });
    };
    if arr.length() > MAX_POINTS {
        return Err(bad("points", arr.length() as f64));
    }
    let mut out = Vec::with_capacity(arr.length() as usize);
    for (i, p) in arr.iter().enumerate() {
        let mut v = [0.0; 4];
        for (j, field) in ["t", "x", "y", "w"].into_iter().enumerate() {
            let x = get(&p, field);
            v[j] = if field == "w" && x.is_undefined() {
                1.0
            } else {
                x.as_f64().unwrap_or(f64::NAN)
            };
            if !v[j].is_finite() || (field == "w" && v[j] <= 0.0) {
                return Err(LabError::BadPoint {
                    index: i,
                    field,
                    value: v[j],
                });
            }
        }
        out.push(Point {
            t: v[0],
            x: v[1],
            y: v[2],
            w: v[3],
        });
    }
    Ok(out)
}

fn question(q: &JsValue) -> Result<FitInput, LabError> {
    let fixed = get(q, "fixed");
    let g = number(&fixed, "g", "g")?.unwrap_or(9.81);
    let mut input = FitInput::new(points(&get(q, "points"))?, g);
    let free = get(q, "free");
    if !free.is_undefined() {
        let Some(arr) = free.dyn_ref::<Array>() else {
            return Err(LabError::Unknown {
                name: "free".into(),
            });
        };
        let mut list = Vec::new();
        for name in arr.iter().take(7) {
            let s = name.as_string().unwrap_or_default();
            list.push(Param::from_name(&s).ok_or(LabError::Unknown {
                name: format!("free: {s}"),
            })?);
        }
        input.free = list;
    }
    for p in Param::ALL {
        input.fixed[p as usize] = number(&fixed, p.name(), p.name())?;
    }
    let ball = get(q, "ball");
    if !ball.is_undefined() && !ball.is_null() {
        let need = |key: &str, param: &'static str| -> Result<f64, LabError> {
            match number(&ball, key, param)? {
                Some(x) if x > 0.0 => Ok(x),
                Some(x) => Err(bad(param, x)),
                None => Err(LabError::Missing { param }),
            }
        };
        input.ball = Some(BallInput {
            mass: need("mass", "ball.mass")?,
            diameter: need("diameter", "ball.diameter")?,
            rho: need("rho", "ball.rho")?,
        });
    }
    Ok(input)
}

/// `fit({points: [{t, x, y}, …], free: ["v0", "theta0", "k"], fixed: {g, h0}, ball})`:
/// the drag model and the vacuum parabola fitted (the JSON of `examples/fit`).
///
/// # Errors
/// A JS `Error` with `reason` and `param` (see [`ErrorData`]).
#[wasm_bindgen]
pub fn fit(question_: JsValue) -> Result<JsValue, JsValue> {
    let input = question(&question_).map_err(|e| js_error(&e))?;
    to_js(&run_fit(&input).map_err(|e| js_error(&e))?)
}

fn options(o: &JsValue) -> Result<Options, LabError> {
    let mut out = Options::default();
    if let Some(u) = get(o, "length").as_string() {
        out.length = Length::from_symbol(&u).ok_or(LabError::Unknown {
            name: format!("length: {u}"),
        })?;
    }
    if let Some(u) = get(o, "time").as_string() {
        out.time = Time::from_symbol(&u).ok_or(LabError::Unknown {
            name: format!("time: {u}"),
        })?;
    }
    out.decimal = match get(o, "decimal").as_string().as_deref() {
        None | Some("auto") => Decimal::Auto,
        Some("point") | Some(".") => Decimal::Point,
        Some("comma") | Some(",") => Decimal::Comma,
        Some(other) => {
            return Err(LabError::Unknown {
                name: format!("decimal: {other}"),
            })
        }
    };
    out.y_down = get(o, "yDown").as_bool().unwrap_or(false);
    out.keep_good = get(o, "keepGood").as_bool().unwrap_or(false);
    out.t_offset = number(o, "tOffset", "tOffset")?.unwrap_or(0.0);
    out.x_offset = number(o, "xOffset", "xOffset")?.unwrap_or(0.0);
    out.y_offset = number(o, "yOffset", "yOffset")?.unwrap_or(0.0);
    Ok(out)
}

/// `parseTable(text, {length, time, decimal, yDown, tOffset, xOffset, yOffset, keepGood})`:
/// `{format, track, separator, decimalComma, length, time, points, dropped}`.
///
/// # Errors
/// A JS `Error` naming the line (`line`, `content`, `reason`).
#[wasm_bindgen(js_name = parseTable)]
pub fn parse_table(text: &str, opts: JsValue) -> Result<JsValue, JsValue> {
    let o = options(&opts).map_err(|e| js_error(&e))?;
    let table = parse(text, &o).map_err(|e| js_error(&e))?;
    let out = to_js(&table)?;
    // Point's weight is not serialised; the points are {t, x, y}.
    Ok(out)
}

/// The "Try a sample" table: 40 synthetic points of the exact model with 0.5 % noise,
/// as plain CSV (`projectile_widget::lab::sample::sample_table`, what
/// `examples/fit --synthetic plain --seed 1` writes).
#[wasm_bindgen]
pub fn sample() -> String {
    sample_table("plain", 1).unwrap_or_default()
}

/// `n` points (at most 10,000) of the sample flight with its noise (`seed`), as
/// `[{t, x, y}, …]`: for the benchmark of `tests/e2e/bench-lab.mjs`.
///
/// # Errors
/// Never in practice (serialisation of plain numbers).
#[wasm_bindgen(js_name = samplePoints)]
pub fn sample_points(n: u32, seed: u32) -> Result<JsValue, JsValue> {
    to_js(&projectile_widget::lab::sample::sample_points(
        (n as usize).clamp(2, MAX_POINTS as usize),
        u64::from(seed),
    ))
}
