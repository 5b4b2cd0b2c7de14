// Main page: URL state, embed mode and the embed code around one mount()ed widget.
//
// Rule: nothing from the URL ever becomes HTML. Every value is validated before
// it reaches the widget; messages are written with textContent.
import {
  CHARTS, DEFAULTS, FLAGS, PARAM_NAMES, checkValue, fmtPlain, mount, parseFlag, parseNumber, rangeText,
} from "./widget.js";

const KNOWN = new Set([...PARAM_NAMES, ...FLAGS, "embed", "charts"]);
const MAX_SHOWN = 60; // characters of an ignored parameter's name shown in the alert

/** Read the query string: {values, charts, embed, ignored: ["name: reason", …]}. */
function readUrl(search) {
  const out = { values: {}, charts: null, embed: false, ignored: [] };
  let params;
  try {
    params = new URLSearchParams(search);
  } catch {
    return out;
  }
  const shortName = (n) => (n.length > MAX_SHOWN ? `${n.slice(0, MAX_SHOWN)}…` : n);
  const seen = new Set();
  for (const [name, raw] of params) {
    if (seen.has(name)) continue; // the first occurrence wins, like URLSearchParams.get
    seen.add(name);
    if (PARAM_NAMES.includes(name)) {
      const value = parseNumber(raw);
      if (checkValue(name, value, raw)) {
        const why = raw.trim() === "" ? "empty" : Number.isNaN(value) ? "not a number" : `not ${rangeText(name)}`;
        out.ignored.push(`${name}: ${why}, using ${fmtPlain(DEFAULTS[name])}`);
      } else {
        out.values[name] = value;
      }
    } else if (FLAGS.includes(name)) {
      const v = parseFlag(raw);
      if (v === null) out.ignored.push(`${name}: expected 1 or 0, using ${DEFAULTS[name] ? 1 : 0}`);
      else out.values[name] = v;
    } else if (name === "embed") {
      const v = parseFlag(raw);
      if (v === null) out.ignored.push("embed: expected 1 or 0");
      else out.embed = v;
    } else if (name === "charts") {
      const list = raw.split(",").map((s) => s.trim()).filter(Boolean);
      if (list.length && list.every((c) => CHARTS.includes(c))) out.charts = CHARTS.filter((c) => list.includes(c));
      else out.ignored.push(`charts: expected a comma-separated subset of ${CHARTS.join(", ")}, showing all`);
    } else {
      out.ignored.push(`${shortName(name)}: unknown parameter`);
    }
  }
  return out;
}

/** Query string for a state (only known parameters, in a fixed order). */
function queryFor(values, { embed = false, charts = null } = {}) {
  const q = new URLSearchParams();
  for (const name of PARAM_NAMES) q.set(name, String(values[name]));
  for (const name of FLAGS) if (values[name]) q.set(name, "1");
  if (charts && charts.length < CHARTS.length) q.set("charts", charts.join(","));
  if (embed) q.set("embed", "1");
  return q.toString();
}

function showIgnored(items) {
  const box = document.getElementById("app-alert");
  const wrap = document.createElement("div");
  const p = document.createElement("p");
  const strong = document.createElement("strong");
  strong.textContent = "Some URL parameters were ignored:";
  p.append(strong, " each was unknown, or not a valid value in the supported range, so the default is used.");
  const ul = document.createElement("ul");
  for (const item of items) {
    const li = document.createElement("li");
    li.textContent = item;
    ul.append(li);
  }
  const b = document.createElement("button");
  b.type = "button";
  b.textContent = "Dismiss";
  b.addEventListener("click", () => {
    box.hidden = true;
    box.replaceChildren();
  });
  wrap.append(p, ul, b);
  box.replaceChildren(wrap);
  box.hidden = false;
}

// ---------------------------------------------------------------------------

const url = readUrl(window.location.search);
const embed = url.embed;
const charts = url.charts;
document.documentElement.classList.toggle("embed", embed);
if (url.ignored.length) showIgnored(url.ignored);

let current = { ...DEFAULTS, ...url.values };
let urlTimer = 0;

function writeUrl() {
  try {
    const query = queryFor(current, { embed, charts });
    if (`?${query}` !== window.location.search) {
      history.replaceState(history.state, "", `${window.location.pathname}?${query}${window.location.hash}`);
    }
  } catch {
    // e.g. a sandboxed iframe with an opaque origin: the URL simply stays as it is
  }
}

// ----- embed code -----
const escapeAttr = (s) => s.replace(/&/g, "&amp;").replace(/"/g, "&quot;").replace(/</g, "&lt;").replace(/>/g, "&gt;");

function embedSnippet() {
  const src = new URL(window.location.pathname, window.location.origin);
  src.search = queryFor(current, { embed: true, charts });
  return `<iframe src="${escapeAttr(src.href)}" width="100%" height="900" ` +
    `title="Projectile motion with quadratic drag: interactive widget" loading="lazy" style="border:0"></iframe>`;
}

const embedBox = document.querySelector("[data-embed-box]");
const embedCode = document.getElementById("embed-code");
const embedStatus = document.getElementById("embed-status");

function refreshEmbed() {
  if (embedBox && !embedBox.hidden) embedCode.value = embedSnippet();
}

async function copyEmbed() {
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
  embedStatus.textContent = copied
    ? "Embed code copied to the clipboard."
    : "The embed code is selected below: press Ctrl+C (⌘C on a Mac) to copy it.";
}

document.querySelector('[data-action="copy-embed"]')?.addEventListener("click", () => {
  copyEmbed().catch(() => {});
});

// ----- the widget -----
const root = document.querySelector("[data-widget-root]");
const handle = mount(root, {
  ...current,
  ...(charts ? { charts } : {}),
  onChange({ params }) {
    current = { ...params };
    clearTimeout(urlTimer);
    urlTimer = setTimeout(writeUrl, 250);
    refreshEmbed();
  },
});
handle.ready.then((ok) => {
  document.documentElement.dataset.app = ok ? "ready" : "error";
  writeUrl(); // replace hostile/invalid query parameters right away
});
