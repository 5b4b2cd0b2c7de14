// Main page: URL state, embed mode and the embed code around one mount()ed widget.
//
// Rule: nothing from the URL ever becomes HTML. Every value is validated before
// it reaches the widget (js/url.js); messages are written with textContent.
import { mount } from "./widget.js";
import { DEFAULTS } from "./js/params.js";
import { english as text, escapeHtml } from "./js/text.js";
import { queryFor, readUrl } from "./js/url.js";

function showIgnored(items) {
  const box = document.getElementById("app-alert");
  const wrap = document.createElement("div");
  const p = document.createElement("p");
  const strong = document.createElement("strong");
  strong.textContent = text.t("url.ignored.title");
  p.append(strong, text.t("url.ignored.text"));
  const ul = document.createElement("ul");
  for (const item of items) {
    const li = document.createElement("li");
    li.textContent = item;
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

const url = readUrl(window.location.search, text);
const { embed, charts } = url;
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
function embedSnippet() {
  const src = new URL(window.location.pathname, window.location.origin);
  src.search = queryFor(current, { embed: true, charts });
  return `<iframe src="${escapeHtml(src.href)}" width="100%" height="900" ` +
    `title="${escapeHtml(text.t("embed.title"))}" loading="lazy" style="border:0"></iframe>`;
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
  embedStatus.textContent = text.t(copied ? "embed.copied" : "embed.select");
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
