// The probe: one point of the flight read by pointer, touch or the probe slider,
// shown in the probe panel and marked on the trajectory chart (by the wasm).
import { fmtAngle, fmtMeasure, getPath, isNum } from "./format.js";

export class Probe {
  /** `widget()` returns the wasm Widget or null; `schedule()` asks for a frame. */
  constructor(scope, text, widget, schedule) {
    this.scope = scope;
    this.text = text;
    this.widget = widget;
    this.schedule = schedule;
    this.theta = 0; // degrees (starts at the apex), or null when no probe is shown
    this.pendingPointer = null;
  }

  wire(canvas) {
    const slider = this.scope.slider("probe");
    if (!canvas || !slider) return;
    const onPointer = (ev) => {
      if (!this.widget()) return;
      const rect = canvas.getBoundingClientRect();
      if (rect.width < 1 || rect.height < 1) return;
      this.pendingPointer = {
        px: (ev.clientX - rect.left) * (canvas.width / rect.width),
        py: (ev.clientY - rect.top) * (canvas.height / rect.height),
      };
      this.schedule();
    };
    canvas.addEventListener("pointermove", onPointer);
    canvas.addEventListener("pointerdown", onPointer);
    slider.addEventListener("input", () => {
      const v = Number(slider.value);
      if (Number.isFinite(v)) this.set(v);
    });
    slider.addEventListener("keydown", (ev) => {
      if (ev.key === "Escape" && this.theta !== null) {
        ev.preventDefault();
        this.set(null);
      }
    });
  }

  /** Probe the RK4 point at slope angle `theta` (degrees); null clears the probe. */
  set(theta) {
    const w = this.widget();
    if (!w) return;
    let p;
    try {
      p = w.probe(theta === null ? undefined : theta);
    } catch {
      p = undefined;
    }
    this.theta = theta === null || !p ? null : theta;
    this.show(p);
  }

  /** The angle to draw with a launch of `theta0` (the probe stays within the flight), or undefined. */
  target(theta0) {
    return this.theta === null ? undefined : Math.min(this.theta, theta0);
  }

  /**
   * After a new launch, drawn with the probe at target(theta0) in the same pass: the
   * slider ends at theta0 and the panel shows that point (no second drawing).
   */
  relaunch(theta0) {
    const slider = this.scope.slider("probe");
    if (slider) slider.max = String(theta0);
    if (this.theta === null) {
      this.show(undefined);
      return;
    }
    this.theta = Math.min(this.theta, theta0);
    let p;
    try {
      p = this.widget().probe_reading();
    } catch {
      p = undefined; // no reading to show: draw the probe the usual way
    }
    if (p) this.show(p);
    else this.set(this.theta);
  }

  /** Redraw the marker after the charts were redrawn. */
  refresh() {
    if (this.theta !== null) this.set(this.theta);
  }

  show(p) {
    const panel = this.scope.$("[data-probe-panel]");
    if (!panel) return;
    const { text } = this;
    const slider = this.scope.slider("probe");
    const ok = p && typeof p === "object";
    const val = (key) => (ok ? getPath(p, key) : undefined);
    for (const el of panel.querySelectorAll("[data-probe]")) el.textContent = text.num(fmtMeasure(val(el.dataset.probe)));
    const theta = text.num(fmtAngle(val("theta")));
    panel.querySelector("[data-probe-status]").textContent = ok ? text.t("probe.status", { theta }) : text.t("probe.status_off");
    panel.querySelector("[data-probe-angle]").textContent = ok ? text.t("probe.angle", { theta }) : text.t("probe.angle_off");
    panel.classList.toggle("active", Boolean(ok));
    if (ok) {
      const th = val("theta");
      if (isNum(th) && document.activeElement !== slider) slider.value = String(th);
      const m = (key) => text.num(fmtMeasure(val(key)));
      slider.setAttribute("aria-valuetext", text.t("probe.valuetext", { theta, t: m("t"), x: m("x"), y: m("y"), v: m("v") }));
    } else {
      slider.setAttribute("aria-valuetext", text.t("probe.valuetext_off", { theta: text.num(fmtAngle(Number(slider.value))) }));
    }
  }

  /** Apply the last pointer position, if any (once per frame). */
  applyPointer() {
    const pt = this.pendingPointer;
    this.pendingPointer = null;
    const w = this.widget();
    if (!pt || !w) return;
    let theta;
    try {
      theta = w.probe_at(pt.px, pt.py);
    } catch {
      theta = undefined;
    }
    if (isNum(theta)) this.set(theta);
  }
}
