// The text catalog: every word the page shows or announces comes through here.
//
//   const text = makeText(en);   text.t("probe.status", { theta: "45.00" })   -> plain text
//                                text.html("param.v0.label")                   -> safe markup
//
// Catalog texts may use a tiny notation for math: *x* is italic and _{0} a subscript
// (^{2} a superscript). html() escapes the text first and only then turns that notation
// into <i>/<sub>/<sup>, and escapes every argument, so nothing from a catalog, the URL
// or an input can become other markup. t() drops the notation for aria labels,
// messages and textContent.
import en from "../i18n/en.js";

const PLACEHOLDER = /\{(\w+)\}/g;

/** Escape the five HTML-significant characters. */
export function escapeHtml(s) {
  return String(s).replace(/[&<>"']/g, (c) => ({ "&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;", "'": "&#39;" })[c]);
}

/** The math notation as markup (input already escaped). */
function notation(s) {
  return s
    .replace(/\*([^*]+)\*/g, "<i>$1</i>")
    .replace(/_\{([^}]*)\}/g, "<sub>$1</sub>")
    .replace(/\^\{([^}]*)\}/g, "<sup>$1</sup>");
}

/** The math notation dropped: "*V*_{0}" -> "V0". */
export function plainText(s) {
  return String(s).replace(/\*([^*]+)\*/g, "$1").replace(/[_^]\{([^}]*)\}/g, "$1");
}

function fill(template, args, map = String) {
  if (!args) return template;
  return template.replace(PLACEHOLDER, (whole, name) =>
    (Object.prototype.hasOwnProperty.call(args, name) ? map(args[name]) : whole));
}

/** Every {name} placeholder of a text, sorted and unique. */
export function placeholders(s) {
  return [...new Set([...String(s).matchAll(PLACEHOLDER)].map((m) => m[1]))].sort();
}

/**
 * Text functions over a catalog; keys missing from it fall back to `fallback`
 * (English), and a key missing from both is shown as the key itself.
 */
export function makeText(catalog, fallback = en) {
  const raw = (key) => {
    if (Object.prototype.hasOwnProperty.call(catalog, key)) return catalog[key];
    if (Object.prototype.hasOwnProperty.call(fallback, key)) return fallback[key];
    return key;
  };
  return Object.freeze({
    catalog,
    /** Plain text with the placeholders filled. */
    t: (key, args) => fill(plainText(raw(key)), args),
    /** Safe markup with the placeholders filled (arguments escaped). */
    html: (key, args) => fill(notation(escapeHtml(raw(key))), args, escapeHtml),
    /** Whether the catalog (or the fallback) has the key. */
    has: (key) => raw(key) !== key,
  });
}

export const english = makeText(en);
