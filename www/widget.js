// Projectile motion with quadratic drag: the embeddable widget (ES module, no dependencies).
//
//   import { mount } from "./widget.js";
//   const w = mount(document.querySelector("#here"), { v0: 120, theta0: 45, charts: ["trajectory", "sweep"] });
//   w.set({ theta0: 60 });  w.get();  w.destroy();
//
// The public API: mount(), solve() and <projectile-widget> (defined on import). A widget
// (js/instance.js) composes the page's modules (js/): the parameters from the Rust schema,
// the markup and the words from the catalog, the controls, the probe, the readouts,
// export, and the surface (sizes, pixel ratio, theme, frame loop). Every widget builds
// its own DOM inside its element and owns its own wasm `Widget`, so several can live on
// one page (no global ids). Nothing from the URL, an input or the caller ever becomes
// HTML: values are written with textContent.
import { defineElement } from "./js/element.js";
import { mount } from "./js/mount.js";

export { CHARTS, DEFAULTS, FLAGS, PARAM_NAMES, fit, mount, solve } from "./js/mount.js";

// Importing this module defines <projectile-widget> (js/element.js).
defineElement(mount);
