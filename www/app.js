// Main page: the language, URL state, embed mode and the embed code around one
// mount()ed widget.
//
// Rule: nothing from the URL ever becomes HTML. Every value is validated before
// it reaches the widget (js/url.js); messages are written with textContent, and the
// page's own words come from the catalog through text.html (escaped).
import { mount } from "./js/mount.js";
import { chooseLocale } from "./js/locale.js";
import { LOCALES } from "./js/locales.js";
import { DEFAULTS } from "./js/params.js";
import { escapeHtml, loadText } from "./js/text.js";
import { queryFor, readUrl, urlLocale } from "./js/url.js";

/** Ignored URL parameters listed one by one; the rest are counted. */
const MAX_LISTED = 20;

// First: the page's scripts run (style.css shows a notice while html[data-app] is "loading").
document.documentElement.dataset.app = "starting";

// ----- the language: ?locale=, then the browser's languages, then English -----
const chosen = chooseLocale({ url: urlLocale(window.location.search), languages: navigator.languages || [] });
const text = await loadText(chosen.code).catch(() => loadText("en"));
document.documentElement.lang = text.code;
for (const el of document.querySelectorAll("[data-text]")) {
  if (text.has(el.dataset.text)) el.innerHTML = text.html(el.dataset.text); // escaped catalog text
}
const picker = document.querySelector('[data-action="locale"]');
if (picker) {
  picker.replaceChildren(...LOCALES.map(({ code, name }) => {
    const o = document.createElement("option");
    o.value = code;
    o.textContent = name;
    o.lang = code;
    return o;
  }));
  picker.value = text.code;
  picker.addEventListener("change", () => {
    // A new language is a new page: the URL holds the state and now the choice.
    const q = new URLSearchParams(queryFor(current, { embed, charts, locale: picker.value, task, lock, origin }));
    window.location.assign(`${window.location.pathname}?${q}${window.location.hash}`);
  });
}

function showIgnored(items) {
  const box = document.getElementById("app-alert");
  const wrap = document.createElement("div");
  const p = document.createElement("p");
  const strong = document.createElement("strong");
  strong.textContent = text.t("url.ignored.title");
  p.append(strong, text.t("url.ignored.text"));
  const ul = document.createElement("ul");
  const listed = items.slice(0, MAX_LISTED);
  if (items.length > MAX_LISTED) listed.push(text.t("url.more", { n: items.length - MAX_LISTED }));
  for (const item of listed) {
    const li = document.createElement("li");
    li.textContent = text.num(item);
    ul.append(li);
  }
  const b = document.createElement("button");
  b.type = "button";
  b.textContent = text.t("action.dismiss");
  b.addEventListener("click", () => {
    box.hidden = true;
    box.replaceChildren();
  });
  wrap.append(p, ul, b);
  box.replaceChildren(wrap);
  box.hidden = false;
}

let url = readUrl(window.location.search, text);
if (url.ignored.length) url = await text.more().then(() => readUrl(window.location.search, text), () => url); // their words come on first use
const { embed, charts, task, lock, origin } = url;
// The URL keeps a language that was asked for (by the URL or the picker).
const locale = chosen.from === "url" ? text.code : null;
document.documentElement.classList.toggle("embed", embed);
if (url.ignored.length) showIgnored(url.ignored);

let current = { ...DEFAULTS, ...url.values };
let currentK = current.k; // the launch's k, also in ball mode (where the ball gives it)
let urlTimer = 0;

function writeUrl() {
  try {
    const query = queryFor(current, { embed, charts, locale, task, lock, origin });
    if (`?${query}` !== window.location.search) {
      history.replaceState(history.state, "", `${window.location.pathname}?${query}${window.location.hash}`);
    }
  } catch {
    // e.g. a sandboxed iframe with an opaque origin: the URL simply stays as it is
  }
}

// ----- embed code -----
/**
 * The embed frame's height in CSS px: the trajectory chart and the V0 and θ0 sliders in
 * every column width (widget.css; tests/e2e/layout.test.mjs measures it at 760 and 1000 px).
 */
const EMBED_HEIGHT = 800;

/** The one-file module that defines <projectile-widget> (dist/standalone/, xtask/npm/bundle.mjs). */
const ELEMENT_MODULE = "standalone/projectile-widget.js";

/** A page opened from a file: an iframe of it would show nothing on anyone else's page. */
const fromFile = window.location.protocol === "file:";

function embedSnippet() {
  if (fromFile) return elementSnippet();
  const src = new URL(window.location.href);
  src.hash = "";
  src.search = queryFor(current, { embed: true, charts, locale, task, lock });
  return `<iframe src="${escapeHtml(src.href)}" width="100%" height="${EMBED_HEIGHT}" ` +
    `title="${escapeHtml(text.t("embed.title"))}" loading="lazy" style="border:0"></iframe>`;
}

/** The <projectile-widget> of the current launch, for a page that hosts the widget's files. */
function elementSnippet() {
  // The element's attributes are the launch parameters and flags (k stands for a ball's).
  const q = new URLSearchParams(queryFor({ ...current, k: currentK, ball: false }, { charts, locale }));
  const attrs = [...q].map(([name, v]) => ` ${name}="${escapeHtml(v)}"`).join("");
  return `<script type="module" src="${ELEMENT_MODULE}"></script>\n<projectile-widget${attrs}></projectile-widget>`;
}

const embedBox = document.querySelector("[data-embed-box]");
const embedCode = document.getElementById("embed-code");
const embedStatus = document.getElementById("embed-status");

function refreshEmbed() {
  if (embedBox && !embedBox.hidden) embedCode.value = embedSnippet();
}

async function copyEmbed() {
  await text.more().catch(() => {}); // the embed code's words (i18n-more/)
  embedCode.value = embedSnippet();
  embedBox.hidden = false;
  embedCode.focus();
  embedCode.select();
  let copied = false;
  try {
    if (navigator.clipboard && typeof navigator.clipboard.writeText === "function") {
      await navigator.clipboard.writeText(embedCode.value);
      copied = true;
    }
  } catch {
    copied = false; // no permission / insecure context: the selected text is there to copy
  }
  const done = text.t(copied ? "embed.copied" : "embed.select");
  embedStatus.textContent = fromFile ? `${text.t("embed.file", { file: ELEMENT_MODULE })} ${done}` : done;
}

document.querySelector('[data-action="copy-embed"]')?.addEventListener("click", () => {
  copyEmbed().catch(() => {});
});

// ----- the widget -----
const root = document.querySelector("[data-widget-root]");
const handle = mount(root, {
  ...current,
  locale: text.code,
  ...(charts ? { charts } : {}),
  ...(task ? { task } : {}),
  lock,
  onChange({ params, result }) {
    current = { ...params };
    currentK = result && result.ball ? result.ball.k : params.k ?? currentK;
    clearTimeout(urlTimer);
    urlTimer = setTimeout(writeUrl, 250);
    refreshEmbed();
  },
});
// A score goes to the page that embeds this one, only to the origin it named (?origin=
// https://lms.example; never "*"; one that is not an origin is refused by postMessage).
if (origin && origin !== "*" && window.parent !== window) {
  root.addEventListener("projectile-score", (ev) => {
    try {
      window.parent.postMessage({ type: "projectile-score", ...ev.detail }, origin);
    } catch {
      // not an origin: nothing is sent
    }
  });
}
handle.ready.then((ok) => {
  document.documentElement.dataset.app = ok ? "ready" : "error";
  writeUrl(); // replace hostile/invalid query parameters right away
});
