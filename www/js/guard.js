// The guard around a wasm Widget: a typed error (param, reason) passes through; any
// other error (a trap, or the "recursive use" of a Widget a trap left borrowed) restarts
// the wasm for the whole page and is thrown as a typed `restarting` error, never shown
// (or, for QUIET methods, answered with undefined). A Widget that was replaced is never
// called again.
import { isTrap } from "./wasm.js";

/** Methods whose callers take `undefined` for "no answer" (the flight, the probe, the zoom button). */
export const QUIET = new Set(["flight_at", "probe_at", "probe_reading", "zoomed", "kept_list"]);

/**
 * `raw` behind a Proxy. `current()`: whether this Widget is still the widget's own;
 * `trapped()`: a call trapped (restart the wasm); `lost()`: the error to throw instead.
 */
export function guardWidget(raw, { current, trapped, lost }) {
  return new Proxy(raw, {
    get: (target, prop) => {
      const v = target[prop];
      if (typeof v !== "function" || typeof prop !== "string" || prop.startsWith("__")) return v;
      return (...args) => {
        if (!current() && prop !== "free") {
          if (QUIET.has(prop)) return undefined;
          throw lost();
        }
        try {
          return v.apply(target, args);
        } catch (e) {
          if (!isTrap(e) || prop === "free") throw e;
          trapped();
          if (QUIET.has(prop)) return undefined;
          throw lost();
        }
      };
    },
  });
}
