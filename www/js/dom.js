// The scope one widget works in: its root, lookups inside it, per-instance ids,
// and listeners and timers that all go away with destroy().

let instanceCount = 0;

export class Scope {
  constructor(root) {
    this.root = root;
    this.uid = `pw${++instanceCount}`;
    this.cleanups = [];
    this.timers = new Set();
    this.destroyed = false;
  }
  $(sel) {
    return this.root.querySelector(sel);
  }
  $$(sel) {
    return Array.from(this.root.querySelectorAll(sel));
  }
  id(name) {
    return `${this.uid}-${name}`;
  }
  /** The typed field of a parameter: `input[name=p]` that is not its slider. */
  numberField(name) {
    return this.$(`input[type=text][name=${name}]`);
  }
  slider(name) {
    return this.$(`input[type=range][name=${name}]`);
  }
  checkbox(name) {
    return this.$(`input[type=checkbox][name=${name}]`);
  }
  listen(target, type, fn, opts) {
    target.addEventListener(type, fn, opts);
    this.cleanups.push(() => target.removeEventListener(type, fn, opts));
  }
  later(fn, ms) {
    const t = setTimeout(() => {
      this.timers.delete(t);
      if (!this.destroyed) fn();
    }, ms);
    this.timers.add(t);
    return t;
  }
  cancel(t) {
    if (t) {
      clearTimeout(t);
      this.timers.delete(t);
    }
  }
  destroy() {
    this.destroyed = true;
    for (const t of this.timers) clearTimeout(t);
    this.timers.clear();
    for (const f of this.cleanups.splice(0)) f();
  }
}

/** The message of anything thrown, for a user. */
export function errorText(e, text) {
  if (e && typeof e.message === "string" && e.message) return e.message;
  const s = String(e);
  return s && s !== "[object Object]" ? s : text.t("alert.unknown_error");
}

/**
 * Back to the event loop: what follows runs as a task of its own, so that the page's start
 * is several short tasks rather than one long one (scheduler.yield() where the browser has it).
 */
export function nextTask() {
  if (typeof globalThis.scheduler?.yield === "function") return globalThis.scheduler.yield();
  return new Promise((ok) => {
    const channel = new MessageChannel();
    channel.port1.onmessage = () => ok();
    channel.port2.postMessage(0);
  });
}

/**
 * After the next frame's style and layout (a task after its requestAnimationFrame), or after
 * `ms` when no frame comes (a hidden page): what reads sizes then finds the layout done.
 */
export function afterFrame(ms = 100) {
  return new Promise((ok) => {
    requestAnimationFrame(() => setTimeout(ok, 0));
    setTimeout(ok, ms);
  });
}
