// What every feature loaded on first use (the lab, and the panels after it) shares: its
// own word catalogs and its own few styles. This module is itself loaded on first use,
// with the first such feature; the default page does not carry it.

/**
 * The words of a feature in language `code`: `catalogs` maps each language to a loader of
 * its catalog module (one literal import() each, so esbuild makes each a chunk and shares
 * no glob helper with the page); `en` must be there. Returns `t(key, args)`: the text, with
 * `{name}` replaced by `args.name`, English where the language lacks the key, the key where
 * English does too. Plain text: callers set it with textContent.
 */
export async function featureWords(catalogs, code) {
  const { default: en } = await catalogs.en();
  const own = code !== "en" && Object.hasOwn(catalogs, code) ? (await catalogs[code]()).default : en;
  return (key, args = {}) => String(Object.hasOwn(own, key) ? own[key] : Object.hasOwn(en, key) ? en[key] : key)
    .replace(/\{(\w+)\}/g, (m, k) => (Object.hasOwn(args, k) ? String(args[k]) : m));
}

const adopted = new Set();

/**
 * Adds `css` to the document once, as a constructed stylesheet (no request; the page's CSP
 * allows it). Where constructed sheets are missing, the feature is unstyled but works.
 */
export function adoptStyle(css) {
  if (adopted.has(css) || typeof CSSStyleSheet !== "function" || !("adoptedStyleSheets" in document)) return;
  const sheet = new CSSStyleSheet();
  sheet.replaceSync(css);
  document.adoptedStyleSheets = [...document.adoptedStyleSheets, sheet];
  adopted.add(css);
}

/** An element with attributes `attrs` and, if given, text `text` (never HTML). */
export function el(tag, attrs = {}, text) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (text !== undefined) e.textContent = text;
  return e;
}
