// The wasm module, loaded once per page and shared by every widget, and the
// widget stylesheet, added once if the page lacks it.

let wasmPromise = null;

/** The initialised wasm-bindgen module (a failed load may be retried by a later call). */
export function loadWasm(text) {
  if (!wasmPromise) {
    wasmPromise = (async () => {
      if (typeof WebAssembly !== "object" || typeof WebAssembly.instantiate !== "function") {
        throw new Error(text.t("alert.no_wasm"));
      }
      const mod = await import("../pkg/projectile_widget.js");
      await mod.default();
      return mod;
    })();
    wasmPromise.catch(() => {
      wasmPromise = null;
    });
  }
  return wasmPromise;
}

const STYLE_URL = new URL("../widget.css", import.meta.url).href;

export function ensureStylesheet() {
  for (const link of document.querySelectorAll('link[rel="stylesheet"]')) {
    if (link.href === STYLE_URL) return;
  }
  const link = document.createElement("link");
  link.rel = "stylesheet";
  link.href = STYLE_URL;
  document.head.append(link);
}
