//! Browser tests (wasm-bindgen-test in headless Chromium, run by `cargo xtask test`).
//! Thin on purpose: the physics is tested natively; here we check that the
//! boundary converts faithfully and that every chart really draws on a canvas.
#![cfg(target_arch = "wasm32")]

use js_sys::{Array, Error, Object, Reflect};
use projectile_widget::chart::ChartKind;
use projectile_widget::web::{solve, Widget};
use wasm_bindgen::{JsCast, JsValue};
use wasm_bindgen_test::*;
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement};

wasm_bindgen_test_configure!(run_in_browser);

/// Every chart's name, in the schema's order.
fn charts() -> Vec<&'static str> {
    ChartKind::ALL.iter().map(|k| k.name()).collect()
}

fn obj(pairs: &[(&str, JsValue)]) -> JsValue {
    let o = Object::new();
    for (k, v) in pairs {
        Reflect::set(&o, &JsValue::from_str(k), v).expect("setting a property on a fresh object");
    }
    o.into()
}

fn launch(v0: f64, theta0: f64) -> JsValue {
    obj(&[
        ("v0", v0.into()),
        ("theta0", theta0.into()),
        ("k", 0.000625.into()),
        ("g", 9.81.into()),
    ])
}

fn get(v: &JsValue, path: &str) -> JsValue {
    path.split('.').fold(v.clone(), |o, k| {
        Reflect::get(&o, &JsValue::from_str(k)).expect("reading a property")
    })
}

fn num(v: &JsValue, path: &str) -> f64 {
    get(v, path)
        .as_f64()
        .unwrap_or_else(|| panic!("{path} is not a number"))
}

fn canvas(w: u32, h: u32) -> HtmlCanvasElement {
    let doc = web_sys::window()
        .and_then(|w| w.document())
        .expect("a document");
    let c: HtmlCanvasElement = doc
        .create_element("canvas")
        .expect("create canvas")
        .dyn_into()
        .expect("a canvas element");
    c.set_width(w);
    c.set_height(h);
    doc.body()
        .expect("a body")
        .append_child(&c)
        .expect("append");
    c
}

fn pixels(c: &HtmlCanvasElement) -> Vec<u8> {
    let ctx: CanvasRenderingContext2d = c
        .get_context("2d")
        .expect("get_context")
        .expect("a 2d context")
        .dyn_into()
        .expect("a 2d context");
    ctx.get_image_data(0.0, 0.0, c.width() as f64, c.height() as f64)
        .expect("image data")
        .data()
        .to_vec()
}

/// Pixels that are not the (white) background.
fn inked(p: &[u8]) -> usize {
    p.chunks(4)
        .filter(|c| c[3] > 0 && (c[0] < 240 || c[1] < 240 || c[2] < 240))
        .count()
}

#[wasm_bindgen_test]
fn solve_returns_the_schema_and_the_native_numbers() {
    let s = solve(launch(120.0, 45.0)).expect("Figure 4 solves");
    assert_eq!(get(&s, "model").as_string().as_deref(), Some("drag"));
    for key in ["params", "asymptote", "apex", "impact", "at", "working"] {
        assert!(get(&s, key).is_object(), "missing {key}");
    }
    for path in [
        "asymptote.analytic",
        "asymptote.numeric",
        "asymptote.exact",
        "asymptote.formula12",
        "asymptote.formula13",
        "apex.analytic.y",
        "apex.numeric.x",
        "apex.exact.t",
        "impact.analytic.theta",
        "impact.numeric.x",
        "impact.exact.t",
        "working.alpha1",
        "working.b3.im",
    ] {
        assert!(num(&s, path).is_finite(), "{path}");
    }
    // The same Rust code, called directly (no JS boundary) ...
    let direct =
        projectile_widget::solution::solve(120.0, 45.0, 0.000625, 9.81, &[]).expect("solves");
    assert_eq!(num(&s, "asymptote.exact"), direct.asymptote.exact);
    assert_eq!(num(&s, "impact.numeric.x"), direct.impact.numeric.x);
    // ... and the values `cargo run --example solve -- 120 45 0.000625 9.81` prints natively.
    let close = |a: f64, b: f64| ((a - b) / b).abs() < 1e-12;
    assert!(close(num(&s, "asymptote.exact"), 294.741_601_157_188_65));
    assert!(close(num(&s, "asymptote.analytic"), 293.911_418_957_425_3));
    assert!(close(num(&s, "asymptote.numeric"), 294.741_600_441_647_1));
    assert_eq!(format!("{:.1}", num(&s, "asymptote.analytic")), "293.9");
}

/// The boundary's JSON (`web::to_js`) keeps what serde-wasm-bindgen gave: a `None` is a
/// field that is there and `undefined` (not JSON's `null`), and a number the same f64.
#[wasm_bindgen_test]
fn solve_gives_none_as_an_undefined_field() {
    // `cargo run --example solve -- 1 45 0.00001`: "asymptote": {..., "formula13": null}.
    let params = obj(&[
        ("v0", 1.0.into()),
        ("theta0", 45.0.into()),
        ("k", 0.00001.into()),
    ]);
    let s = solve(params).expect("solves");
    let asymptote = get(&s, "asymptote");
    assert!(Reflect::has(&asymptote, &"formula13".into()).unwrap());
    assert!(get(&s, "asymptote.formula13").is_undefined());
    assert!(num(&s, "asymptote.exact").is_finite());
    let direct = projectile_widget::solution::solve(1.0, 45.0, 0.00001, 9.81, &[]).expect("solves");
    assert_eq!(num(&s, "asymptote.exact"), direct.asymptote.exact);
    assert_eq!(num(&s, "apex.exact.t"), direct.apex.exact.t);
}

/// A world without air (`air: "moon"`) and rho = 0 are the vacuum flight, not
/// an error: L = V0^2 sin(2 theta0) / g = 100^2 / 1.62 = 6172.8 m.
#[wasm_bindgen_test]
fn solve_with_no_air_returns_the_vacuum_flight() {
    let ball = |extra: (&str, JsValue)| {
        obj(&[
            ("v0", 100.0.into()),
            ("theta0", 45.0.into()),
            ("g", 1.62.into()),
            ("mass", 0.145.into()),
            ("diameter", 0.074.into()),
            ("cd", 0.34.into()),
            extra,
        ])
    };
    for params in [ball(("air", "moon".into())), ball(("rho", 0.0.into()))] {
        let s = solve(params).expect("the vacuum flight");
        assert_eq!(get(&s, "model").as_string().as_deref(), Some("vacuum"));
        assert_eq!(format!("{:.1}", num(&s, "vacuum.impact.x")), "6172.8");
        assert!((num(&s, "vacuum.impact.x") - 1e4 / 1.62).abs() < 1e-9);
        assert!((num(&s, "vacuum.apex.y") - 1e4 / 4.0 / 1.62).abs() < 1e-9);
        assert_eq!((num(&s, "params.k"), num(&s, "ball.rho")), (0.0, 0.0));
        assert!(get(&s, "asymptote").is_undefined() && get(&s, "ball.vterm").is_undefined());
    }
    let s = solve(ball(("rho", 1.225.into()))).expect("with air");
    assert_eq!(get(&s, "model").as_string().as_deref(), Some("drag"));
    let e = solve(ball(("air", "venus".into()))).expect_err("no such world");
    assert_eq!(get(&e, "param").as_string().as_deref(), Some("air"));
}

#[wasm_bindgen_test]
fn solve_at_angles() {
    let p = launch(120.0, 45.0);
    let at = Array::of3(&30.0.into(), &0.0.into(), &(-80.0).into());
    Reflect::set(&p, &"at".into(), &at).expect("set at");
    let s = solve(p).expect("solves");
    let list: Array = get(&s, "at").dyn_into().expect("at is an array");
    assert_eq!(list.length(), 3);
    assert_eq!(num(&list.get(1), "theta"), 0.0);
    assert_eq!(num(&list.get(1), "exact.y"), num(&s, "apex.exact.y"));
}

fn message(e: JsValue) -> String {
    let err: Error = e.dyn_into().expect("a JS Error");
    String::from(err.message())
}

/// The page's English catalog (`www/i18n/en.js`), as the page hands it to the Widget.
fn english() -> JsValue {
    let src = include_str!("../www/i18n/en.js");
    let start = src.find("export default").expect("a default export");
    let body =
        &src[start + src[start..].find('{').expect("an object")..=src.rfind('}').expect("}")];
    js_sys::JSON::parse(body).expect("the catalog's object is JSON")
}

/// A `Widget` method's text answer (the CSV, its name).
fn text(v: Result<JsValue, JsValue>) -> String {
    v.expect("an answer").as_string().expect("a string")
}

fn widget(canvases: JsValue) -> Widget {
    Widget::new(canvases, english()).expect("a widget")
}

/// A widget with a 480x360 canvas for every chart, and those canvases in schema order.
fn widget_with_every_chart() -> (Widget, Vec<HtmlCanvasElement>) {
    let canvases: Vec<HtmlCanvasElement> = charts().iter().map(|_| canvas(480, 360)).collect();
    let spec = obj(&charts()
        .iter()
        .zip(&canvases)
        .map(|(n, c)| (*n, JsValue::from(c.clone())))
        .collect::<Vec<_>>());
    (widget(spec), canvases)
}

#[wasm_bindgen_test]
fn invalid_input_throws_an_error_naming_the_parameter() {
    let cases = [
        (
            launch(120.0, 95.0),
            "theta0 must be in (0, 90) degrees, got 95",
        ),
        (launch(-5.0, 45.0), "v0 must be > 0 m/s, got -5"),
        (launch(f64::NAN, 45.0), "v0 must be > 0 m/s, got NaN"),
        (
            obj(&[
                ("v0", "abc".into()),
                ("theta0", 45.0.into()),
                ("k", 0.001.into()),
            ]),
            "v0 must be a number (m/s), got \"abc\"",
        ),
        (
            obj(&[
                ("v0", "1\"\\\n\u{7}é".into()),
                ("theta0", 45.0.into()),
                ("k", 0.001.into()),
            ]),
            // As Rust's {:?} quotes it.
            "v0 must be a number (m/s), got \"1\\\"\\\\\\n\\u{7}é\"",
        ),
        (
            launch(1e-300, 45.0),
            "v0 = 1e-300 m/s with k = 0.000625 s^2/m^2 gives v0 * sqrt(k) = V0/V_term = 2.5e-302, \
             outside the supported range [1e-4, 1e4]",
        ),
        (
            obj(&[("v0", 120.0.into()), ("theta0", 45.0.into())]),
            "k must be a number (s^2/m^2), got nothing",
        ),
        (
            obj(&[
                ("v0", 120.0.into()),
                ("theta0", 45.0.into()),
                ("k", 0.001.into()),
                ("g", 0.0.into()),
            ]),
            "g must be > 0 m/s^2, got 0",
        ),
    ];
    for (input, expected) in cases {
        let err = solve(input).expect_err("invalid input must throw");
        assert_eq!(message(err), expected);
    }
    assert!(message(solve(JsValue::from(3)).expect_err("not an object")).contains("object"));
}

#[wasm_bindgen_test]
fn errors_carry_param_reason_value_and_range() {
    let e = solve(launch(120.0, 95.0)).expect_err("out of range");
    assert_eq!(get(&e, "param").as_string().as_deref(), Some("theta0"));
    assert_eq!(
        get(&e, "reason").as_string().as_deref(),
        Some("out-of-range")
    );
    assert_eq!(
        (num(&e, "value"), num(&e, "min"), num(&e, "max")),
        (95.0, 0.0, 90.0)
    );
    assert_eq!(get(&e, "minOpen").as_bool(), Some(true));

    let e = solve(launch(120.0, 1e-7)).expect_err("unsupported");
    assert_eq!(
        get(&e, "reason").as_string().as_deref(),
        Some("unsupported")
    );
    assert_eq!(num(&e, "min"), 1e-4);

    let e = solve(obj(&[("v0", 120.0.into()), ("theta0", 45.0.into())])).expect_err("k missing");
    assert_eq!(get(&e, "param").as_string().as_deref(), Some("k"));
    assert_eq!(get(&e, "reason").as_string().as_deref(), Some("required"));

    let mut p = launch(120.0, 45.0);
    Reflect::set(&p, &"bogus".into(), &1.into()).expect("set");
    let e = solve(p).expect_err("unknown field");
    assert_eq!(get(&e, "param").as_string().as_deref(), Some("bogus"));
    assert_eq!(get(&e, "reason").as_string().as_deref(), Some("unknown"));

    p = launch(120.0, 45.0);
    let many = Array::new();
    for _ in 0..1001 {
        many.push(&0.0.into());
    }
    Reflect::set(&p, &"at".into(), &many).expect("set at");
    let e = solve(p).expect_err("too many angles");
    assert_eq!(get(&e, "reason").as_string().as_deref(), Some("too-many"));
    assert_eq!((num(&e, "value"), num(&e, "max")), (1001.0, 1000.0));
}

#[wasm_bindgen_test]
fn every_chart_draws_and_changes_with_a_parameter() {
    let (mut w, canvases) = widget_with_every_chart();
    w.set(launch(120.0, 45.0)).expect("draws");
    let before: Vec<Vec<u8>> = canvases.iter().map(pixels).collect();
    for (name, p) in charts().iter().zip(&before) {
        assert!(
            inked(p) > 2000,
            "{name} is blank ({} inked pixels)",
            inked(p)
        );
    }
    // v0 changes every chart (theta0 alone would leave f(theta)'s exact curve... but not f2).
    w.set(launch(80.0, 30.0)).expect("draws");
    for ((name, c), b) in charts().iter().zip(&canvases).zip(&before) {
        assert_ne!(&pixels(c), b, "{name} did not change");
    }
    // A rejected update keeps the last good drawing.
    let kept: Vec<Vec<u8>> = canvases.iter().map(pixels).collect();
    assert!(w.set(launch(80.0, 95.0)).is_err());
    for ((name, c), k) in charts().iter().zip(&canvases).zip(&kept) {
        assert_eq!(&pixels(c), k, "{name} changed after an invalid update");
    }
    // The flight alone by default, ending at the impact; the fall below on request.
    let csv = text(w.csv(false));
    assert!(csv.lines().count() > 100 && csv.trim_end().ends_with(",impact"));
    assert!(text(w.csv(true)).lines().count() > csv.lines().count());
    assert_eq!(text(w.csv_name()), "trajectory-v0-80-theta0-30.csv");
}

#[wasm_bindgen_test]
fn probe_reports_and_marks_a_point() {
    let c = canvas(600, 450);
    let mut w = widget(obj(&[("trajectory", c.clone().into())]));
    w.set(launch(120.0, 45.0)).expect("draws");
    let plain = pixels(&c);
    let p = w.probe(Some(0.0)).expect("probe");
    assert!(
        (num(&p, "y") - 109.186).abs() < 0.01,
        "apex height {}",
        num(&p, "y")
    );
    assert!(num(&p, "analytic.y") > 100.0);
    assert_ne!(pixels(&c), plain, "probe marker not drawn");
    let th = w
        .probe_at(300.0, 200.0)
        .expect("probe_at")
        .as_f64()
        .expect("a nearest point");
    assert!((-90.0..=45.0).contains(&th));
    assert!(w.probe(None).expect("clear").is_undefined());
    assert_eq!(pixels(&c), plain);
    // set() can draw the probe in the same pass, and probe_reading() reads it back.
    let p = launch(120.0, 45.0);
    Reflect::set(&p, &"probe".into(), &0.0.into()).expect("set probe");
    w.set(p).expect("draws with the probe");
    assert_ne!(pixels(&c), plain, "the marker is drawn by set()");
    assert!((num(&w.probe_reading().expect("reading"), "y") - 109.186).abs() < 0.01);
}

#[wasm_bindgen_test]
fn pixel_ratio_scales_the_drawing() {
    let (a, b) = (canvas(400, 300), canvas(800, 600));
    let mut w1 = widget(obj(&[("angle", a.clone().into())]));
    let mut w2 = widget(obj(&[("angle", b.clone().into())]));
    w2.set_pixel_ratio(2.0);
    w1.set(launch(120.0, 45.0)).expect("draws");
    w2.set(launch(120.0, 45.0)).expect("draws");
    // Twice the pixels in each direction: about four times the ink.
    let ratio = inked(&pixels(&b)) as f64 / inked(&pixels(&a)) as f64;
    assert!((2.5..6.0).contains(&ratio), "ink ratio {ratio}");
}

/// A `set()` that fails while drawing (after the first chart is already
/// redrawn with the new launch) leaves the last drawing and state in place:
/// the same pixels on every canvas, the same CSV, name and probe.
#[cfg(feature = "test-hooks")]
#[wasm_bindgen_test]
fn a_failed_draw_rolls_back_to_the_last_drawing() {
    let (mut w, canvases) = widget_with_every_chart();
    w.set(launch(120.0, 45.0)).expect("draws");
    let probe_before = num(&w.probe(Some(0.0)).expect("probe"), "y");
    let before: Vec<Vec<u8>> = canvases.iter().map(pixels).collect();
    let (csv, name) = (text(w.csv(false)), text(w.csv_name()));

    w.fail_next_draw();
    let e = w.set(launch(80.0, 30.0)).expect_err("the injected failure");
    assert_eq!(message(e), "injected draw failure");
    for ((n, c), b) in charts().iter().zip(&canvases).zip(&before) {
        assert!(&pixels(c) == b, "{n} does not show the last good drawing");
    }
    assert_eq!((text(w.csv(false)), text(w.csv_name())), (csv, name));
    assert_eq!(num(&w.probe(Some(0.0)).expect("probe"), "y"), probe_before);
    // And the next good set() draws normally.
    w.set(launch(80.0, 30.0)).expect("draws");
    assert!(pixels(&canvases[0]) != before[0]);
}

/// A panic inside a draw (a bug in a chart) is a trap in wasm: the call ends in a
/// `WebAssembly.RuntimeError` whose message is "unreachable", which is what the
/// page (`www/js/wasm.js`) takes as the sign to drop this instance and start a
/// fresh one. The set() is called through JS so that the test sees the trap
/// instead of ending with it.
#[cfg(feature = "test-hooks")]
#[wasm_bindgen_test]
fn a_panic_inside_a_draw_traps_with_unreachable() {
    use wasm_bindgen::closure::Closure;
    let (mut w, _canvases) = widget_with_every_chart();
    w.set(launch(120.0, 45.0)).expect("draws");
    let call = Closure::once_into_js(move || {
        w.panic_next_draw();
        let _ = w.set(launch(80.0, 30.0));
    });
    let trampoline =
        js_sys::Function::new_with_args("f", "try { f(); return null; } catch (e) { return e; }");
    let e = trampoline
        .call1(&JsValue::NULL, &call)
        .expect("the trampoline returns");
    assert!(
        e.is_instance_of::<js_sys::WebAssembly::RuntimeError>(),
        "a trap, not a thrown error: {e:?}"
    );
    assert!(message(e).contains("unreachable"));
}

/// `digits` in the browser (JS's number printing) against Rust's own formatting,
/// whose output is written here: (x, `{x:.1}`, `{x:.6}`, `{x:.2e}`, `{x}`, `{x:e}`).
#[wasm_bindgen_test]
fn digits_print_as_rust_does() {
    use projectile_widget::digits::{fixed, sci, shortest, shortest_sci};
    let cases: [(f64, &str, &str, &str, &str, &str); 17] = [
        (0.0, "0.0", "0.000000", "0.00e0", "0", "0e0"),
        (-0.0, "-0.0", "-0.000000", "-0.00e0", "-0", "-0e0"),
        (1.0, "1.0", "1.000000", "1.00e0", "1", "1e0"),
        (95.0, "95.0", "95.000000", "9.50e1", "95", "9.5e1"),
        (-5.0, "-5.0", "-5.000000", "-5.00e0", "-5", "-5e0"),
        (
            0.1 + 0.2,
            "0.3",
            "0.300000",
            "3.00e-1",
            "0.30000000000000004",
            "3.0000000000000004e-1",
        ),
        (
            293.94,
            "293.9",
            "293.940000",
            "2.94e2",
            "293.94",
            "2.9394e2",
        ),
        (1e-7, "0.0", "0.000000", "1.00e-7", "0.0000001", "1e-7"),
        (
            -1.5e-7,
            "-0.0",
            "-0.000000",
            "-1.50e-7",
            "-0.00000015",
            "-1.5e-7",
        ),
        (
            2.5e7,
            "25000000.0",
            "25000000.000000",
            "2.50e7",
            "25000000",
            "2.5e7",
        ),
        (
            0.000625, "0.0", "0.000625", "6.25e-4", "0.000625", "6.25e-4",
        ),
        (
            123456.789,
            "123456.8",
            "123456.789000",
            "1.23e5",
            "123456.789",
            "1.23456789e5",
        ),
        (
            -0.004567,
            "-0.0",
            "-0.004567",
            "-4.57e-3",
            "-0.004567",
            "-4.567e-3",
        ),
        (
            144.26,
            "144.3",
            "144.260000",
            "1.44e2",
            "144.26",
            "1.4426e2",
        ),
        (40.0, "40.0", "40.000000", "4.00e1", "40", "4e1"),
        (5e-324, "0.0", "0.000000", "4.94e-324", TINY, "5e-324"),
        (f64::NAN, "NaN", "NaN", "NaN", "NaN", "NaN"),
    ];
    const TINY: &str = "0.000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000000005";
    for (x, f1, f6, e2, s, se) in cases {
        assert_eq!(
            [
                fixed(x, 1),
                fixed(x, 6),
                sci(x, 2),
                shortest(x),
                shortest_sci(x)
            ],
            [f1, f6, e2, s, se],
            "{x:e}"
        );
    }
    assert_eq!(shortest(1e21), "1000000000000000000000");
    assert_eq!(shortest_sci(f64::MAX), "1.7976931348623157e308");
    assert_eq!(
        [shortest(f64::INFINITY), fixed(f64::NEG_INFINITY, 1)],
        ["inf", "-inf"]
    );
}
