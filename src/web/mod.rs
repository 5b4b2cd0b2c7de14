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

/// Every answer of the boundary as a JS value: the serde schema written as JSON by
/// serde_json, `JSON.parse`d, then every `null` made `undefined` ([`undefine`]). So a
/// value is what serde-wasm-bindgen made of it: `None` an `undefined` field (present),
/// a number the same f64 (written by the browser's `String(x)`, which `JSON.parse` reads
/// back exactly). A NaN or an infinity, which JSON cannot hold (serde_json writes `null`),
/// is `undefined` where serde-wasm-bindgen gave the number: the page shows a dash for
/// either (`isNum` in `js/format.js`), and no answer holds one (the e2e checks). Why not
/// serde-wasm-bindgen: with it the wasm was 2,373 B gzipped larger (its serializer, its
/// field-name cache in a `HashMap`, and their imports; `cargo xtask dist`, 2026-12-24).
fn to_js<T: serde::Serialize>(value: &T) -> Result<JsValue, JsValue> {
    let mut out = Vec::new();
    let mut json = serde_json::Serializer::with_formatter(&mut out, JsNumbers);
    value
        .serialize(&mut json)
        .map_err(|_| fault("result", Reason::WrongType, "the result has no JSON form"))?;
    let parsed = js_sys::JSON::parse(&String::from_utf8_lossy(&out))?;
    if parsed.is_null() {
        return Ok(JsValue::UNDEFINED); // a `None` answer (`probe(None)`)
    }
    undefine(&parsed);
    Ok(parsed)
}

/// serde_json's JSON with each f64 as the browser writes it (shortest round trip), so
/// that no float printer is linked into the wasm (as `crate::digits`), and each integer
/// by core's `Display`, which the wasm has anyway (serde_json's own, itoa, is not linked).
struct JsNumbers;

/// `fn write_u32(...)` and its kin, by `Display`.
macro_rules! integers_by_display {
    ($($name:ident: $t:ty),+) => {
        $(
            fn $name<W: ?Sized + std::io::Write>(&mut self, w: &mut W, x: $t) -> std::io::Result<()> {
                w.write_all(x.to_string().as_bytes())
            }
        )+
    };
}

impl serde_json::ser::Formatter for JsNumbers {
    integers_by_display!(write_i8: i8, write_i16: i16, write_i32: i32, write_i64: i64,
        write_u8: u8, write_u16: u16, write_u32: u32, write_u64: u64);

    fn write_f64<W: ?Sized + std::io::Write>(&mut self, w: &mut W, x: f64) -> std::io::Result<()> {
        // Only finite numbers come here: serde_json writes `null` for the others.
        let text = js_sys::Number::from(x).to_string_with_radix(10);
        w.write_all(String::from(text.unwrap_or_default()).as_bytes())
    }
    fn write_f32<W: ?Sized + std::io::Write>(&mut self, w: &mut W, x: f32) -> std::io::Result<()> {
        self.write_f64(w, f64::from(x))
    }
}

/// Makes every `null` below `v` (an object's field, an array's element) `undefined`,
/// keeping the key: what serde-wasm-bindgen gave for `None` and `()`.
fn undefine(v: &JsValue) {
    if !v.is_object() {
        return;
    }
    for key in Object::keys(v.unchecked_ref::<Object>()).iter() {
        let field = Reflect::get(v, &key).unwrap_or(JsValue::UNDEFINED);
        if field.is_null() {
            let _ = Reflect::set(v, &key, &JsValue::UNDEFINED);
        } else {
            undefine(&field);
        }
    }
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
    ($($(#[$m:meta])* $kind:ident $name:ident($($a:ident: $t:ty),*);)*) => {$(
        #[wasm_bindgen]
        impl Widget {
            $(#[$m])*
            pub fn $name(&mut self, $($a: $t),*) -> forward!(@answer $kind) {
                forward!(@$kind self.$name($($a),*))
            }
        }
    )*};
    (@draw $s:ident.$name:ident($($a:ident),*)) => { to_js(&$s.with(|c, p| c.$name($($a,)* p))?) };
    (@read $s:ident.$name:ident($($a:ident),*)) => { to_js(&$s.core.$name($($a),*)) };
    (@mut $s:ident.$name:ident($($a:ident),*)) => { $s.core.$name($($a),*) };
    (@answer mut) => { () };
    (@answer $kind:ident) => { Result<JsValue, JsValue> };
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

#[cfg(test)]
mod tests {
    use super::*;
    use wasm_bindgen_test::wasm_bindgen_test;

    #[derive(serde::Serialize)]
    struct Odd {
        nan: f64,
        inf: f64,
        minus_inf: f64,
        none: Option<f64>,
        sum: f64,
        tiny: f64,
        count: u64,
        minus: i32,
        list: Vec<Option<f64>>,
        text: &'static str,
    }

    fn field(v: &JsValue, key: &str) -> JsValue {
        assert!(Reflect::has(v, &key.into()).unwrap(), "{key} is there");
        Reflect::get(v, &key.into()).unwrap()
    }

    /// What serde-wasm-bindgen gave, but NaN and the infinities (which JSON cannot hold):
    /// `undefined`.
    #[wasm_bindgen_test]
    fn to_js_keeps_the_numbers_and_makes_none_undefined() {
        let v = to_js(&Odd {
            nan: f64::NAN,
            inf: f64::INFINITY,
            minus_inf: f64::NEG_INFINITY,
            none: None,
            sum: 0.1 + 0.2,
            tiny: -5e-324,
            count: u64::MAX,
            minus: -42,
            list: vec![None, Some(2.5)],
            text: "a \"b\" 45°\n",
        })
        .unwrap();
        assert!(to_js(&None::<f64>).unwrap().is_undefined());
        assert!(field(&v, "nan").is_undefined());
        assert!(field(&v, "inf").is_undefined());
        assert!(field(&v, "minus_inf").is_undefined());
        assert!(field(&v, "none").is_undefined());
        assert_eq!(field(&v, "sum").as_f64(), Some(0.1 + 0.2));
        assert_eq!(field(&v, "tiny").as_f64(), Some(-5e-324));
        assert_eq!(field(&v, "count").as_f64(), Some(u64::MAX as f64));
        assert_eq!(field(&v, "minus").as_f64(), Some(-42.0));
        let list = field(&v, "list");
        assert_eq!(Array::from(&list).length(), 2);
        assert!(field(&list, "0").is_undefined());
        assert_eq!(field(&list, "1").as_f64(), Some(2.5));
        assert_eq!(
            field(&v, "text").as_string().as_deref(),
            Some("a \"b\" 45°\n")
        );
    }
}
