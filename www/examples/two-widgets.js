// Two independent widgets on one page through the JS API.
import { mount } from "../widget.js";

const a = mount(document.getElementById("widget-a"), {
  v0: 120, theta0: 45, k: 0.000625, charts: ["trajectory", "angle"],
});
const b = mount(document.getElementById("widget-b"), {
  v0: 117, theta0: 45, k: 0.022, charts: ["trajectory", "sweep"],
});

// for the e2e tests and for trying the API from the console
window.widgets = { a, b };

Promise.all([a.ready, b.ready]).then((ok) => {
  document.documentElement.dataset.app = ok.every(Boolean) ? "ready" : "error";
});
