//! The one thin wasm boundary: JS values in, Rust out, JS values back; and the
//! canvases. The state, its checks and its drawing are [`crate::widget`]'s: `solve()`
//! is `widget::input::solve`, and every `Widget` method is the [`Core`] method of its name.
//! Invalid input throws a JS `Error` with `param`, `reason` and, where they
//! apply, `value`, `min`, `max`, `minOpen`, `maxOpen` ([`js_error`], the one
//! conversion); the widget keeps its previous state.

mod canvas;

use crate::chart::ChartKind;
use crate::physics::Reason;
use crate::solution::{Fault, MAX_AT};
use crate::widget::input::{self, Fields, Value};
use crate::widget::{draw_failed, Canvases, Core};
use canvas::{CanvasBackend, WebContext};
use js_sys::{Array, Object, Reflect};
use plotters::coord::Shift;
use plotters::prelude::*;
use wasm_bindgen::prelude::*;
use wasm_bindgen::JsCast;
use web_sys::HtmlCanvasElement;

/// The allocator: talc rather than std's dlmalloc, which was 7,218 B of the wasm before
/// `wasm-opt` (talc: 1,943 B): the wasm 109,469 -> 107,009 B gzipped, the slider steps
/// and solve() as fast (`cargo xtask dist`, docs/performance.md). Single-threaded wasm,
/// the memory grown as needed and freed blocks reused, as with dlmalloc.
#[cfg(not(target_feature = "atomics"))]
#[global_allocator]
static TALC: talc::wasm::WasmDynamicTalc = talc::wasm::new_wasm_dynamic_allocator();

/// Installs the panic hook, so a bug shows a message instead of a dead canvas.
#[wasm_bindgen(start)]
pub fn start() {
    console_error_panic_hook::set_once();
}

fn put(target: &JsValue, key: &str, value: &JsValue) {
    let _ = Reflect::set(target, &JsValue::from_str(key), value); // a fresh Error's property
}

/// The one conversion of a Rust error into a JS `Error` carrying its data, set by hand:
/// through serde (a `Serialize` for `Fault` and `Object.assign`) the wasm is 227 B gzipped
/// larger (`cargo xtask dist`, 2026-12-24).
pub fn js_error(f: &Fault) -> JsValue {
    let e: JsValue = js_sys::Error::new(&f.message).into();
    put(&e, "param", &JsValue::from_str(&f.param));
    put(&e, "reason", &JsValue::from_str(f.reason.name()));
    let i = f.allowed;
    let numbers = [
        ("value", f.value),
        ("min", i.map(|i| i.min)),
        ("max", i.map(|i| i.max)),
        ("k", f.ball_k), // a ball's k that the launch refused (Fault::ball_k)
    ];
    for (key, x) in numbers {
        if let Some(x) = x {
            put(&e, key, &x.into());
        }
    }
    if let Some(i) = i {
        put(&e, "minOpen", &i.min_open.into());
        put(&e, "maxOpen", &i.max_open.into());
    }
    e
}

fn fault(param: &str, reason: Reason, message: &str) -> JsValue {
    js_error(&Fault::new(param, reason, message.into()))
}

fn js<T>(r: Result<T, Fault>) -> Result<T, JsValue> {
    r.map_err(|f| js_error(&f))
}

fn to_js<T: serde::Serialize>(value: &T) -> Result<JsValue, JsValue> {
    serde_wasm_bindgen::to_value(value)
        .map_err(|e| fault("result", Reason::WrongType, &e.to_string()))
}

/// A JS value as the parameters read it.
fn value(v: JsValue) -> Value {
    if let Some(x) = v.as_f64() {
        Value::Number(x)
    } else if let Some(s) = v.as_string() {
        Value::Text(s)
    } else if let Some(b) = v.as_bool() {
        Value::Bool(b)
    } else if v.is_undefined() {
        Value::Undefined
    } else if v.is_null() {
        Value::Null
    } else if let Some(list) = v.dyn_ref::<Array>() {
        let items = list.iter().take(MAX_AT + 1).map(value).collect();
        Value::List(list.length() as usize, items)
    } else {
        Value::Other
    }
}

/// A JS value's fields.
struct JsFields<'a>(&'a JsValue);

impl Fields for JsFields<'_> {
    fn is_object(&self) -> bool {
        self.0.is_object()
    }
    fn field(&self, name: &str) -> Value {
        value(Reflect::get(self.0, &name.into()).unwrap_or(JsValue::UNDEFINED))
    }
    fn keys(&self, n: usize) -> Vec<String> {
        let keys = Object::keys(self.0.unchecked_ref::<Object>());
        keys.iter().take(n).filter_map(|k| k.as_string()).collect()
    }
}

/// Solves one launch and returns the schema of `examples/solve` as a JS object
/// (with no air, the vacuum flight: `model: "vacuum"`).
///
/// # Errors
/// A JS `Error` naming the first invalid parameter (see [`js_error`]).
#[wasm_bindgen]
pub fn solve(params: JsValue) -> Result<JsValue, JsValue> {
    to_js(&js(input::solve(&JsFields(&params)))?)
}

/// The page's canvases, by chart.
struct Page<'a>(&'a [(ChartKind, HtmlCanvasElement)]);

impl Canvases for Page<'_> {
    type Backend<'b>
        = CanvasBackend
    where
        Self: 'b;
    fn area(
        &mut self,
        kind: ChartKind,
    ) -> Result<Option<DrawingArea<CanvasBackend, Shift>>, Fault> {
        let Some((_, canvas)) = self.0.iter().find(|(k, _)| *k == kind) else {
            return Ok(None);
        };
        if canvas.width() == 0 || canvas.height() == 0 {
            return Ok(None);
        }
        let backend = WebContext::backend(canvas)
            .ok_or_else(|| draw_failed(kind, "the canvas has no 2D context"))?;
        Ok(Some(backend.into_drawing_area()))
    }
}

/// A widget: owns its canvases; its state is a [`Core`].
#[wasm_bindgen]
pub struct Widget {
    canvases: Vec<(ChartKind, HtmlCanvasElement)>,
    core: Core,
}

impl Widget {
    /// Runs `f` on the state with the page's canvases.
    fn with<T>(
        &mut self,
        f: impl FnOnce(&mut Core, &mut Page) -> Result<T, Fault>,
    ) -> Result<T, JsValue> {
        js(f(&mut self.core, &mut Page(&self.canvases)))
    }
}

/// `Widget` methods that are the [`Core`] method of their name (see its doc), with its
/// answer as a JS value: `draw` ones draw on the page's canvases, `read` ones only read,
/// and `mut` ones change the state only, with no answer.
macro_rules! forward {
    () => {};
    ($(#[$m:meta])* draw $name:ident($($a:ident: $t:ty),*); $($rest:tt)*) => {
        #[wasm_bindgen]
        impl Widget {
            $(#[$m])*
            pub fn $name(&mut self, $($a: $t),*) -> Result<JsValue, JsValue> {
                to_js(&self.with(|c, p| c.$name($($a,)* p))?)
            }
        }
        forward!($($rest)*);
    };
    ($(#[$m:meta])* mut $name:ident($($a:ident: $t:ty),*); $($rest:tt)*) => {
        #[wasm_bindgen]
        impl Widget {
            $(#[$m])*
            pub fn $name(&mut self, $($a: $t),*) {
                self.core.$name($($a),*)
            }
        }
        forward!($($rest)*);
    };
    ($(#[$m:meta])* read $name:ident($($a:ident: $t:ty),*); $($rest:tt)*) => {
        #[wasm_bindgen]
        impl Widget {
            $(#[$m])*
            pub fn $name(&self, $($a: $t),*) -> Result<JsValue, JsValue> {
                to_js(&self.core.$name($($a),*))
            }
        }
        forward!($($rest)*);
    };
}

#[wasm_bindgen]
impl Widget {
    /// `canvases`: a `<canvas>` by chart name, any may be missing; `text`: the page's catalog.
    ///
    /// # Errors
    /// If a given entry is not a canvas.
    #[wasm_bindgen(constructor)]
    pub fn new(canvases: JsValue, text: JsValue) -> Result<Widget, JsValue> {
        if !canvases.is_object() {
            let message = "canvases must be an object of <canvas> elements by chart name";
            return Err(fault("canvases", Reason::WrongType, message));
        }
        let mut list = Vec::new();
        for kind in ChartKind::ALL {
            let v = Reflect::get(&canvases, &kind.name().into()).unwrap_or(JsValue::UNDEFINED);
            if !(v.is_undefined() || v.is_null()) {
                let message = format!("{} must be a <canvas> element", kind.name());
                let bad = |_| fault(kind.name(), Reason::WrongType, &message);
                list.push((kind, v.dyn_into::<HtmlCanvasElement>().map_err(bad)?));
            }
        }
        let charts = list.iter().map(|(k, _)| *k).collect();
        let core = Core::new(charts, input::catalog(&JsFields(&text)));
        Ok(Widget {
            core,
            canvases: list,
        })
    }

    /// Validates, recomputes, redraws; returns the solve() object. On an error
    /// the previous state stays, drawn.
    pub fn set(&mut self, params: JsValue) -> Result<JsValue, JsValue> {
        let s = js(input::setting(&JsFields(&params)))?;
        to_js(&self.with(|c, p| c.set(s.launched, s.overlays, s.probe, p))?)
    }

    /// The words of the charts: the page's catalog (its `chart.*` and `number.*` keys).
    pub fn set_text(&mut self, text: JsValue) {
        self.core.text = input::catalog(&JsFields(&text));
    }

    /// Keeps the current flight, redraws; returns the kept launches, oldest first.
    pub fn keep(&mut self) -> Result<JsValue, JsValue> {
        self.with(|c, p| c.keep(p))?;
        self.kept_list()
    }
}

forward! {
    mut set_pixel_ratio(dpr: f64);
    mut set_dark(dark: bool);
    mut defer();
    #[cfg(feature = "test-hooks")]
    mut fail_next_draw();
    #[cfg(feature = "test-hooks")]
    mut panic_next_draw();
    draw settle();
    draw probe(theta_deg: Option<f64>);
    draw redraw();
    draw zoom(factor: f64, px: Option<f64>, py: Option<f64>);
    draw pan(dpx: f64, dpy: f64);
    draw reset_view();
    draw set_visible(name: &str, visible: bool);
    draw draw_stale();
    draw clear_kept();
    read zoomed();
    read probe_at(px: f64, py: f64);
    read csv(below: bool);
    read csv_name();
    read kept_list();
    read flight_at(t: f64);
    read probe_reading();
    read points(n: usize);
}
