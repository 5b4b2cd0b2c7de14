//! The page's canvas backend: [`chart::batch::Batched`] on the browser's
//! `CanvasRenderingContext2D`.
//!
//! Shapes of one paint go into one path, painted once; a property is set
//! only when it changes; dashed lines use `setLineDash`, one path per series
//! (see `chart::batch` and `chart::dash`). Text is measured with
//! `measureText` in the font it is drawn in: plotters' own measurement on
//! wasm32 appends a `<span style=...>` to the document and reads its
//! offsetWidth (plotters 0.3.7, `style/font/web.rs`), which forces a layout
//! per label and is blocked by a strict Content-Security-Policy
//! (`style-src 'self'`).
//!
//! [`chart::batch::Batched`]: crate::chart::batch::Batched

use crate::chart::batch::{Batched, CanvasError, Context2d};
use js_sys::{Array, JSON};
use wasm_bindgen::{JsCast, JsValue};
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

/// The backend every chart of the page draws on.
pub type MeasuredCanvas = Batched<WebContext>;

/// A canvas and its 2D context.
pub struct WebContext {
    canvas: HtmlCanvasElement,
    context: CanvasRenderingContext2d,
}

impl Batched<WebContext> {
    /// The backend for a canvas; `None` if it has no 2D context.
    pub fn new(canvas: &HtmlCanvasElement) -> Option<Self> {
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

/// A JS exception as a [`CanvasError`].
fn error(e: JsValue) -> CanvasError {
    CanvasError(
        JSON::stringify(&e)
            .map(String::from)
            .unwrap_or_else(|_| "unknown".into()),
    )
}

impl Context2d for WebContext {
    fn size(&self) -> (u32, u32) {
        (self.canvas.width(), self.canvas.height())
    }
    fn begin_path(&self) {
        self.context.begin_path();
    }
    fn move_to(&self, x: f64, y: f64) {
        self.context.move_to(x, y);
    }
    fn line_to(&self, x: f64, y: f64) {
        self.context.line_to(x, y);
    }
    fn close_path(&self) {
        self.context.close_path();
    }
    fn rect(&self, x: f64, y: f64, w: f64, h: f64) {
        self.context.rect(x, y, w, h);
    }
    fn arc(&self, x: f64, y: f64, r: f64) -> Result<(), CanvasError> {
        self.context
            .arc(x, y, r, 0.0, std::f64::consts::TAU)
            .map_err(error)
    }
    fn stroke(&self) {
        self.context.stroke();
    }
    fn fill(&self) {
        self.context.fill();
    }
    fn set_stroke_style(&self, css: &str) {
        self.context.set_stroke_style_str(css);
    }
    fn set_fill_style(&self, css: &str) {
        self.context.set_fill_style_str(css);
    }
    fn set_line_width(&self, width: f64) {
        self.context.set_line_width(width);
    }
    fn set_line_dash(&self, segments: &[f64]) -> Result<(), CanvasError> {
        let list: Array = segments.iter().map(|&s| JsValue::from_f64(s)).collect();
        self.context.set_line_dash(&list).map_err(error)
    }
    fn set_font(&self, font: &str) {
        self.context.set_font(font);
    }
    fn set_text_align(&self, align: &str) {
        self.context.set_text_align(align);
    }
    fn set_text_baseline(&self, baseline: &str) {
        self.context.set_text_baseline(baseline);
    }
    fn fill_text(&self, text: &str, x: f64, y: f64) -> Result<(), CanvasError> {
        self.context.fill_text(text, x, y).map_err(error)
    }
    fn save(&self) {
        self.context.save();
    }
    fn restore(&self) {
        self.context.restore();
    }
    fn translate(&self, x: f64, y: f64) -> Result<(), CanvasError> {
        self.context.translate(x, y).map_err(error)
    }
    fn rotate(&self, radians: f64) -> Result<(), CanvasError> {
        self.context.rotate(radians).map_err(error)
    }
    fn measure_text(&self, text: &str) -> Option<f64> {
        self.context.measure_text(text).ok().map(|m| m.width())
    }
}
