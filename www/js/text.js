// The text catalog: every word the page shows or announces comes through here.
//
//   const text = makeText(en);   text.t("probe.status", { theta: "45.00" })   -> plain text
//                                text.html("param.v0.label")                   -> safe markup
//
// Catalog texts may use a tiny notation for math: *x* is italic and _{0} a subscript
// (^{2} a superscript, `x` code). html() escapes the text first and only then turns that
// notation into <i>/<sub>/<sup>/<code>, and escapes every argument, so nothing from a
// catalog, the URL or an input can become other markup. t() drops the notation for aria
// labels, messages and textContent. num() writes a number string in the reader's format
// (the catalog's number.decimal). English is built in; loadText() imports another catalog.
// The words the first view does not show (www/i18n-more/<code>.js) come with the code that
// shows them: `await text.more()` before it uses them (docs/performance.md, Size).
import en from "../i18n/en.js";
import { LOCALES } from "./locales.js";

const PLACEHOLDER = /\{(\w+)\}/g;

/** Escape the five HTML-significant characters. */
export function escapeHtml(s) {
  return String(s).replace(/[&<>"']/g, (c) => ({ "&": "&amp;", "<": "&lt;", ">": "&gt;", '"': "&quot;", "'": "&#39;" })[c]);
}

/** The math notation as markup (input already escaped). */
function notation(s) {
  return s
    .replace(/`([^`]+)`/g, "<code>$1</code>")
    .replace(/\*([^*]+)\*/g, "<i>$1</i>")
    .replace(/_\{([^}]*)\}/g, "<sub>$1</sub>")
    .replace(/\^\{([^}]*)\}/g, "<sup>$1</sup>");
}

/** Language-neutral math in the catalogs' notation, as safe markup ("*b*_{3}" -> <i>b</i><sub>3</sub>). */
export function mathHtml(s) {
  return notation(escapeHtml(s));
}

/** The math notation dropped: "*V*_{0}" -> "V0". */
export function plainText(s) {
  return String(s).replace(/`([^`]+)`/g, "$1").replace(/\*([^*]+)\*/g, "$1").replace(/[_^]\{([^}]*)\}/g, "$1");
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
export function makeText(catalog, fallback = en, code = "en") {
  // The first-use words once more() has them: the language's, then English's.
  const later = [{}, {}];
  let loading = null;
  const decimal = typeof catalog["number.decimal"] === "string" ? catalog["number.decimal"] : ".";
  /** Every decimal point of a number in `s` (a dot between two digits) as the catalog's separator. */
  const num = decimal === "." ? (s) => String(s) : (s) => String(s).replace(/(\d)\.(\d)/g, `$1${decimal}$2`);
  const raw = (key) => {
    for (const c of [catalog, later[0], fallback, later[1]]) if (Object.prototype.hasOwnProperty.call(c, key)) return c[key];
    return key;
  };
  return Object.freeze({
    catalog,
    code,
    decimal,
    num,
    /** Plain text with the placeholders filled. */
    t: (key, args) => fill(plainText(raw(key)), args),
    /** Safe markup with the placeholders filled (arguments escaped). */
    html: (key, args) => fill(notation(escapeHtml(raw(key))), args, escapeHtml),
    /** Language-neutral math in the catalogs' notation, as safe markup (mathHtml). */
    math: mathHtml,
    /** Whether the catalog (or the fallback) has the key. */
    has: (key) => raw(key) !== key,
    /** Loads the first-use words (once; a failed load is tried again on the next call). */
    more: () => {
      loading ||= Promise.all([code, "en"].map(moreWords)).then((got) => got.forEach((c, i) => Object.assign(later[i], c)));
      loading.catch(() => {
        loading = null;
      });
      return loading;
    },
  });
}

export const english = makeText(en);

/** The language codes the page has catalogs for (www/js/locales.js). */
export const LOCALE_CODES = Object.freeze(LOCALES.map((l) => l.code));

/** The first-use words of a language of LOCALES (www/i18n-more/), or of English. */
async function moreWords(code) {
  if (!LOCALE_CODES.includes(code)) code = "en";
  // Only codes from the generated list reach the import: no path from the URL.
  return (await import(`../i18n-more/${code}.js`)).default;
}

/** The text functions of a language of LOCALES (English for anything else). */
export async function loadText(code) {
  if (code === "en" || !LOCALE_CODES.includes(code)) return english;
  // Only codes from the generated list reach the import: no path from the URL.
  const { default: catalog } = await import(`../i18n/${code}.js`);
  return makeText(catalog, en, code);
}
