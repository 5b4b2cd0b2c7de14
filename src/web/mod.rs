//! The one thin wasm boundary: JS values in, validated Rust types, JS values out.
//! Everything below it (physics, scene, charts) is plain Rust, tested natively.
//!
//! JS API (wasm-bindgen `--target web`):
//!
//! ```text
//! solve({v0, theta0, k, g?, at?}) -> object     // the schema of crate::solution
//! new Widget({trajectory?, angle?, approximation?, sweep?})   // HTMLCanvasElements
//! widget.set({v0, theta0, k, g?, vacuum?, compare?}) -> object  // validates, redraws
//! widget.set_pixel_ratio(dpr); widget.set_dark(bool); widget.redraw()
//! widget.csv() -> string; widget.csv_name() -> string
//! ```
//!
//! Invalid input throws a JS `Error` whose message names the parameter, its
//! value and the allowed range; the widget keeps its previous state.

mod canvas;

use crate::chart::scene::{probe, rows, Overlays, Scene, Sweep};
use crate::chart::trajectory::{nearest_theta, Frame};
use crate::chart::{angle, approximation, sweep, trajectory, Style};
use crate::export::{csv_file_name, trajectory_csv};
use crate::physics::Launch;
use crate::solution::{Models, Solution};
use js_sys::{Array, Reflect};
use plotters::prelude::*;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::HtmlCanvasElement;

/// Installs the panic hook, so a bug shows a message instead of a dead canvas.
#[wasm_bindgen(start)]
pub fn start() {
    console_error_panic_hook::set_once();
}

fn field(obj: &JsValue, name: &str) -> Result<JsValue, JsError> {
    if !obj.is_object() {
        return Err(JsError::new(
            "parameters must be an object like {v0, theta0, k, g}",
        ));
    }
    Reflect::get(obj, &JsValue::from_str(name))
        .map_err(|_| JsError::new(&format!("cannot read {name}")))
}

fn describe(v: &JsValue) -> String {
    if let Some(s) = v.as_string() {
        format!("{s:?}")
    } else if v.is_null() {
        "null".into()
    } else if v.is_undefined() {
        "nothing".into()
    } else if let Some(b) = v.as_bool() {
        b.to_string()
    } else {
        "a non-number".into()
    }
}

fn number(obj: &JsValue, name: &str, unit: &str, default: Option<f64>) -> Result<f64, JsError> {
    let v = field(obj, name)?;
    if v.is_undefined() {
        if let Some(d) = default {
            return Ok(d);
        }
    }
    v.as_f64().ok_or_else(|| {
        JsError::new(&format!(
            "{name} must be a number ({unit}), got {}",
            describe(&v)
        ))
    })
}

fn flag(obj: &JsValue, name: &str) -> Result<bool, JsError> {
    Ok(field(obj, name)?.is_truthy())
}

fn launch(obj: &JsValue) -> Result<Launch, JsError> {
    let v0 = number(obj, "v0", "m/s", None)?;
    let theta0 = number(obj, "theta0", "degrees", None)?;
    let k = number(obj, "k", "s^2/m^2", None)?;
    let g = number(obj, "g", "m/s^2", Some(9.81))?;
    Launch::new(v0, theta0, k, g).map_err(|e| JsError::new(&e.to_string()))
}

fn to_js(solution: &Solution) -> Result<JsValue, JsError> {
    serde_wasm_bindgen::to_value(solution).map_err(|e| JsError::new(&e.to_string()))
}

/// Solves one launch and returns the schema of `examples/solve` as a JS object.
///
/// # Errors
/// A JS `Error` naming the first invalid parameter.
#[wasm_bindgen]
pub fn solve(params: JsValue) -> Result<JsValue, JsError> {
    let l = launch(&params)?;
    let at_value = field(&params, "at")?;
    let mut at = Vec::new();
    if !at_value.is_undefined() && !at_value.is_null() {
        let list: Array = at_value
            .dyn_into()
            .map_err(|_| JsError::new("at must be an array of angles in degrees"))?;
        for (i, item) in list.iter().enumerate() {
            at.push(item.as_f64().ok_or_else(|| {
                JsError::new(&format!(
                    "at[{i}] must be a number (degrees), got {}",
                    describe(&item)
                ))
            })?);
        }
    }
    let solution = Models::new(&l)
        .solution(&at)
        .map_err(|e| JsError::new(&e.to_string()))?;
    to_js(&solution)
}

/// A widget: owns its canvases and its last good state.
#[wasm_bindgen]
pub struct Widget {
    canvases: [Option<HtmlCanvasElement>; 4],
    style: Style,
    overlays: Overlays,
    models: Option<Models>,
    scene: Option<Scene>,
    sweep: Option<Sweep>,
    probe_theta: Option<f64>,
    frame: Option<Frame>,
}

const CHARTS: [&str; 4] = ["trajectory", "angle", "approximation", "sweep"];

#[wasm_bindgen]
impl Widget {
    /// `canvases`: `{trajectory, angle, approximation, sweep}`, any may be missing.
    ///
    /// # Errors
    /// If a given entry is not a canvas.
    #[wasm_bindgen(constructor)]
    pub fn new(canvases: JsValue) -> Result<Widget, JsError> {
        let mut slots: [Option<HtmlCanvasElement>; 4] = Default::default();
        for (slot, name) in slots.iter_mut().zip(CHARTS) {
            let v = field(&canvases, name)?;
            if v.is_undefined() || v.is_null() {
                continue;
            }
            *slot = Some(
                v.dyn_into::<HtmlCanvasElement>()
                    .map_err(|_| JsError::new(&format!("{name} must be a <canvas> element")))?,
            );
        }
        Ok(Widget {
            canvases: slots,
            style: Style::default(),
            overlays: Overlays::default(),
            models: None,
            scene: None,
            sweep: None,
            probe_theta: None,
            frame: None,
        })
    }

    /// Validates, recomputes, redraws; returns the solve() object.
    ///
    /// # Errors
    /// A JS `Error` naming the invalid parameter; the previous state stays.
    pub fn set(&mut self, params: JsValue) -> Result<JsValue, JsError> {
        let l = launch(&params)?;
        let overlays = Overlays {
            vacuum: flag(&params, "vacuum")?,
            compare: flag(&params, "compare")?,
        };
        let models = Models::new(&l);
        let solution = models
            .solution(&[])
            .map_err(|e| JsError::new(&e.to_string()))?;
        let sweep = match self.sweep.take() {
            Some(s) if s.fits(&l) => Some(s),
            _ if self.canvases[3].is_some() => Some(Sweep::new(&l)),
            _ => None,
        };
        let previous = (
            self.scene.replace(Scene::new(&models, overlays)),
            self.models.replace(models),
            self.overlays,
        );
        self.sweep = sweep;
        self.overlays = overlays;
        if let Err(e) = self.redraw() {
            // Keep the state atomic: the charts, csv() and probe() go on
            // describing the last launch that was drawn.
            (self.scene, self.models, self.overlays) = previous;
            self.sweep = match (&self.models, &self.canvases[3]) {
                (Some(m), Some(_)) => Some(Sweep::new(&m.launch)),
                _ => None,
            };
            let _ = self.redraw();
            return Err(e);
        }
        to_js(&solution)
    }

    /// Device pixels per CSS pixel (fonts and lines scale with it).
    pub fn set_pixel_ratio(&mut self, dpr: f64) {
        if dpr.is_finite() && dpr > 0.0 {
            self.style.scale = dpr.clamp(0.5, 4.0);
        }
    }

    /// Dark or light chart colours.
    pub fn set_dark(&mut self, dark: bool) {
        self.style.dark = dark;
    }

    /// Redraws every chart at its canvas's current backing size.
    ///
    /// # Errors
    /// If a canvas cannot be drawn on.
    pub fn redraw(&mut self) -> Result<(), JsError> {
        let (Some(scene), Some(models)) = (&self.scene, &self.models) else {
            return Ok(());
        };
        let probed = self.probe_theta.and_then(|th| probe(models, th));
        for (i, canvas) in self.canvases.iter().enumerate() {
            let Some(canvas) = canvas else { continue };
            if canvas.width() == 0 || canvas.height() == 0 {
                continue;
            }
            let backend = canvas::MeasuredCanvas::new(canvas)
                .ok_or_else(|| JsError::new(&format!("{} canvas has no 2D context", CHARTS[i])))?;
            let root = backend.into_drawing_area();
            let drawn = match i {
                0 => trajectory::draw(&root, scene, probed.as_ref(), &self.style).map(|f| {
                    self.frame = Some(f);
                }),
                1 => angle::draw(&root, scene, &self.style),
                2 => approximation::draw(&root, scene, &self.style),
                _ => match &self.sweep {
                    Some(s) => sweep::draw(&root, s, scene, &self.style),
                    None => Ok(()),
                },
            };
            drawn.map_err(|e| JsError::new(&format!("{} chart: {e}", CHARTS[i])))?;
        }
        Ok(())
    }

    /// The RK4 state and the analytic x, y, t at slope angle `theta_deg`
    /// (clamped to the flight), marked on the trajectory chart; `undefined`
    /// clears the probe.
    ///
    /// # Errors
    /// If the chart cannot be redrawn.
    pub fn probe(&mut self, theta_deg: Option<f64>) -> Result<JsValue, JsError> {
        self.probe_theta = theta_deg.filter(|t| t.is_finite());
        self.redraw()?;
        let point = match (&self.models, self.probe_theta) {
            (Some(m), Some(th)) => probe(m, th),
            _ => None,
        };
        match point {
            Some(p) => serde_wasm_bindgen::to_value(&p).map_err(|e| JsError::new(&e.to_string())),
            None => Ok(JsValue::UNDEFINED),
        }
    }

    /// The slope angle (degrees) of the RK4 point nearest to backing-store
    /// pixel (px, py) of the trajectory canvas.
    pub fn probe_at(&self, px: f64, py: f64) -> Option<f64> {
        let (m, f) = (self.models.as_ref()?, self.frame.as_ref()?);
        if !(px.is_finite() && py.is_finite()) {
            return None;
        }
        nearest_theta(&m.numeric.samples, f, px, py)
    }

    /// `n` points evenly spaced along the RK4 trajectory, with the analytic
    /// x, y, t at the same theta: `[{t, x, y, v, theta, analytic_x, analytic_y, analytic_t}]`.
    ///
    /// # Errors
    /// Never in practice (serialisation of plain numbers).
    pub fn points(&self, n: usize) -> Result<JsValue, JsError> {
        let r = self.models.as_ref().map(|m| rows(m, n)).unwrap_or_default();
        serde_wasm_bindgen::to_value(&r).map_err(|e| JsError::new(&e.to_string()))
    }

    /// The current trajectory as CSV (see `crate::export`).
    pub fn csv(&self) -> String {
        self.models.as_ref().map(trajectory_csv).unwrap_or_default()
    }

    /// The CSV download name, e.g. `trajectory-v0-120-theta0-45.csv`.
    pub fn csv_name(&self) -> String {
        self.models
            .as_ref()
            .map(csv_file_name)
            .unwrap_or_else(|| "trajectory.csv".into())
    }
}
