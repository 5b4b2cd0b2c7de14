// Choosing the language: the URL's ?locale= (as PhET spells it), then mount()'s
// `locale` option, then the browser's languages, then English. Pure.
import { LOCALES } from "./locales.js";

const LOCALE_CODES = LOCALES.map((l) => l.code);

/** The catalog code for a language tag ("de", "de-AT", "DE" -> "de"), or null. */
export function localeOf(tag) {
  if (typeof tag !== "string" || tag.length > 35) return null;
  const primary = tag.trim().toLowerCase().split(/[-_]/)[0];
  return /^[a-z]{2,3}$/.test(primary) && LOCALE_CODES.includes(primary) ? primary : null;
}

/**
 * The first source that names a language the page has: {code, from}, where `from` is
 * "url", "option", "browser" or "default". Unknown tags are skipped.
 */
export function chooseLocale({ url = null, option = null, languages = [] } = {}) {
  for (const [tag, from] of [[url, "url"], [option, "option"]]) {
    const code = localeOf(tag);
    if (code) return { code, from };
  }
  for (const tag of Array.isArray(languages) ? languages : []) {
    const code = localeOf(tag);
    if (code) return { code, from: "browser" };
  }
  return { code: "en", from: "default" };
}
