//! The page's canvas backend: [`chart::batch::Batched`] on the browser's
//! `CanvasRenderingContext2D` (text measured by `measureText`, see
//! [`Context2d::measure_text`]).
//!
//! [`chart::batch::Batched`]: crate::chart::batch::Batched

use crate::chart::batch::{Batched, CanvasError, Context2d};
use js_sys::Array;
use wasm_bindgen::{JsCast, JsValue};
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

/// The backend every chart of the page draws on.
pub type CanvasBackend = Batched<WebContext>;

/// A canvas and its 2D context.
pub struct WebContext {
    canvas: HtmlCanvasElement,
    context: CanvasRenderingContext2d,
}

impl WebContext {
    /// The backend for a canvas; `None` if it has no 2D context.
    pub fn backend(canvas: &HtmlCanvasElement) -> Option<CanvasBackend> {
        let context = canvas
            .get_context("2d")
            .ok()
            .flatten()?
            .dyn_into::<CanvasRenderingContext2d>()
            .ok()?;
        Some(Batched::on(WebContext {
            canvas: canvas.clone(),
            context,
        }))
    }
}

/// A JS exception as a [`CanvasError`]: its message (a DOMException's `JSON.stringify`
/// is "{}"; `format!("{e:?}")` would link 282 B gzipped of formatting).
fn error(e: JsValue) -> CanvasError {
    let message = e.dyn_ref::<js_sys::Error>().map(js_sys::Error::message);
    CanvasError(message.map_or_else(|| "unknown".into(), String::from))
}

/// Context calls by the same name: ones that cannot fail, and ones that throw.
macro_rules! calls {
    ($($name:ident($($a:ident: $t:ty),*);)*) => {
        $(fn $name(&self, $($a: $t),*) { self.context.$name($($a),*); })*
    };
}
macro_rules! throwing {
    ($($name:ident($($a:ident: $t:ty),*);)*) => {
        $(fn $name(&self, $($a: $t),*) -> Result<(), CanvasError> {
            self.context.$name($($a),*).map_err(error)
        })*
    };
}

impl Context2d for WebContext {
    calls! {
        begin_path(); move_to(x: f64, y: f64); line_to(x: f64, y: f64); close_path();
        rect(x: f64, y: f64, w: f64, h: f64); stroke(); fill(); set_line_width(width: f64);
        set_font(font: &str); set_text_align(align: &str); set_text_baseline(baseline: &str);
        save(); restore();
    }
    throwing! {
        fill_text(text: &str, x: f64, y: f64); translate(x: f64, y: f64); rotate(radians: f64);
    }
    fn size(&self) -> (u32, u32) {
        (self.canvas.width(), self.canvas.height())
    }
    fn arc(&self, x: f64, y: f64, r: f64) -> Result<(), CanvasError> {
        let full = std::f64::consts::TAU;
        self.context.arc(x, y, r, 0.0, full).map_err(error)
    }
    fn set_stroke_style(&self, css: &str) {
        self.context.set_stroke_style_str(css);
    }
    fn set_fill_style(&self, css: &str) {
        self.context.set_fill_style_str(css);
    }
    fn set_line_dash(&self, segments: &[f64]) -> Result<(), CanvasError> {
        let list: Array = segments.iter().map(|&s| JsValue::from_f64(s)).collect();
        self.context.set_line_dash(&list).map_err(error)
    }
    fn measure_text(&self, text: &str) -> Option<f64> {
        self.context.measure_text(text).ok().map(|m| m.width())
    }
}
