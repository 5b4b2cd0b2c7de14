// The words of the audio trace, spoken results and the keys dialog (www/i18n-audio/), in the
// widget's language: one catalog module per language, loaded with the first of them used.
import { featureWords } from "./feature.js";

// One import each (not a template): esbuild then shares no glob helper with the page.
const CATALOGS = {
  en: () => import("../i18n-audio/en.js"),
  de: () => import("../i18n-audio/de.js"),
  es: () => import("../i18n-audio/es.js"),
  fr: () => import("../i18n-audio/fr.js"),
  ru: () => import("../i18n-audio/ru.js"),
};

const words = new Map();

/** `t(key, args)` of the audio catalogs in language `code`, loaded once per language. */
export function audioWords(code) {
  if (!words.has(code)) words.set(code, featureWords(CATALOGS, code));
  return words.get(code);
}
