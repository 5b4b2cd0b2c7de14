// A stand-in for pkg/projectile_widget.js, served with page.route(), to test how the
// page copes with a misbehaving widget (thrown panics, NaN and missing fields).
// An error without `reason` (v0 = 250, a panic's message) is a trap to the page: it
// restarts the module (www/js/wasm.js), and the restart gets this stub again.
export const STUB_WIDGET = `
export default async function init() {}
export function solve() { return {}; }
export class Widget {
  constructor(c) { this.c = c; }
  set(p) {
    if (p.v0 === 250) throw new Error("RuntimeError: unreachable (panicked at src/chart/mod.rs:1:1: boom)");
    if (p.theta0 === 89.5) {
      // a typed error, as the wasm throws them: the page reads param/reason/min/max, never the message
      throw Object.assign(new Error("not shown"), { param: "theta0", reason: "out-of-range", value: 89.5, min: 0, max: 90, minOpen: true, maxOpen: true });
    }
    this.redraw();
    return {
      params: { v0: p.v0, theta0: p.theta0, k: p.k, g: p.g },
      asymptote: { analytic: p.v0, numeric: p.v0, exact: p.v0, formula12: NaN, formula13: Infinity },
      apex: { analytic: { x: null, y: undefined, t: "3" } },
      impact: {},
      working: { alpha1: NaN, b3: { re: NaN, im: 1 } },
    };
  }
  set_visible() { return false; }
  set_pixel_ratio() {}
  set_dark() {}
  defer() {}
  settle() { return undefined; }
  redraw() {
    for (const cv of Object.values(this.c)) {
      const x = cv.getContext("2d");
      x.fillStyle = "#fff"; x.fillRect(0, 0, cv.width, cv.height);
      x.fillStyle = "#000"; x.fillRect(0, 0, 10, 10);
    }
  }
  csv() { return "x,y\\n0,0\\n"; }
  free() {}
}
`;

export function useStub(page) {
  // Any query too: after a trap the page imports the glue again as projectile_widget.js?r=N.
  return page.route((url) => url.pathname.endsWith("/pkg/projectile_widget.js"), (route) =>
    route.fulfill({ status: 200, contentType: "text/javascript", body: STUB_WIDGET }));
}
