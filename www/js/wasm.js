// The wasm module, loaded once per page and shared by every widget, and the
// widget stylesheet, added once if the page lacks it.
//
// In the self-contained builds (dist/standalone/, the offline page, the H5P package,
// the npm package; xtask/npm/bundle.mjs) the bundler defines __PW_INLINE_WASM__ (the
// wasm as base64) and __PW_INLINE_CSS__ (widget.css): nothing is fetched then.
/* global __PW_INLINE_WASM__, __PW_INLINE_CSS__ */
const INLINE_WASM = typeof __PW_INLINE_WASM__ === "string" ? __PW_INLINE_WASM__ : null;
const INLINE_CSS = typeof __PW_INLINE_CSS__ === "string" ? __PW_INLINE_CSS__ : null;

let wasmPromise = null;

/** The initialised wasm-bindgen module (a failed load may be retried by a later call). */
export function loadWasm(text) {
  if (!wasmPromise) {
    wasmPromise = (async () => {
      if (typeof WebAssembly !== "object" || typeof WebAssembly.instantiate !== "function") {
        throw new Error(text.t("alert.no_wasm"));
      }
      const mod = await import("../pkg/projectile_widget.js");
      if (INLINE_WASM) {
        const bytes = Uint8Array.from(atob(INLINE_WASM), (c) => c.charCodeAt(0));
        await mod.default({ module_or_path: bytes });
      } else {
        await mod.default();
      }
      return mod;
    })();
    wasmPromise.catch(() => {
      wasmPromise = null;
    });
  }
  return wasmPromise;
}

const STYLE_URL = new URL("../widget.css", import.meta.url).href;
let adopted = false;

export function ensureStylesheet() {
  if (INLINE_CSS) {
    // A constructed stylesheet: no request, and no inline <style> for the page's CSP to refuse.
    if (!adopted && typeof CSSStyleSheet === "function" && "adoptedStyleSheets" in document) {
      const sheet = new CSSStyleSheet();
      sheet.replaceSync(INLINE_CSS);
      document.adoptedStyleSheets = [...document.adoptedStyleSheets, sheet];
      adopted = true;
    }
    return;
  }
  for (const link of document.querySelectorAll('link[rel="stylesheet"]')) {
    if (link.href === STYLE_URL) return;
  }
  const link = document.createElement("link");
  link.rel = "stylesheet";
  link.href = STYLE_URL;
  document.head.append(link);
}
