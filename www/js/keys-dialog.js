// The keyboard-shortcuts dialog (`?` or its button): every key of the widget, in the
// widget's language, as a modal dialog after the APG dialog pattern: a native <dialog>
// opened with showModal() (the rest of the page inert), labelled by its heading, focus on
// its first control when it opens, Tab and Shift+Tab kept inside, Escape or Close shuts it
// and focus goes back to what opened it.
import { audioWords } from "./audio-words.js";
import { adoptStyle, el } from "./feature.js";

/** The groups and their rows: keys.<row>.key (the keys) and keys.<row> (what they do). */
export const KEY_GROUPS = [
  ["widget", ["help", "audio", "tab", "press"]],
  ["sliders", ["step", "page", "ends"]],
  ["probe", ["probe"]],
  ["zoom", ["zoomin", "zoomout", "zoomreset", "pan"]],
  ["present", ["present"]],
  ["trace", ["trace.step", "trace.page", "trace.ends", "trace.play", "trace.volume", "trace.speed", "trace.mark"]],
  ["dialog", ["dialog.tab", "dialog.close"]],
];

const CSS = `.pw dialog.pw-keys{max-width:min(40rem,calc(100vw - 2rem));max-height:calc(100vh - 2rem);overflow:auto;padding:1rem;border:2px solid currentColor;border-radius:6px;background:var(--pw-surface);color:var(--pw-text)}
.pw dialog.pw-keys::backdrop{background:rgb(0 0 0/.5)}
.pw .pw-keys h2{margin:0 0 .5rem;font-size:1.25rem}
.pw .pw-keys h3{margin:1rem 0 .25rem;font-size:1rem}
.pw .pw-keys table{border-collapse:collapse;width:100%;table-layout:fixed}
.pw .pw-keys th,.pw .pw-keys td{text-align:left;padding:.2rem .5rem;border-bottom:1px solid var(--pw-rule);vertical-align:top}
.pw .pw-keys tr>:first-child{width:40%;font-weight:600}
.pw .pw-keys .keys-close{float:right}`;

const dialogs = new WeakMap();

/** Opens the keys dialog of widget `inst`; focus returns to `opener` when it closes. */
export async function showKeys(inst, opener) {
  let d = dialogs.get(inst);
  if (!d) {
    adoptStyle(CSS);
    d = build(inst, await audioWords(inst.text.code));
    dialogs.set(inst, d);
  }
  if (d.open) return d;
  d.opener = opener instanceof HTMLElement ? opener : document.activeElement;
  d.showModal();
  d.querySelector(".keys-close").focus();
  return d;
}

function build(inst, t) {
  const id = (n) => inst.scope.id(`keys-${n}`);
  const d = el("dialog", { class: "pw-keys", "aria-labelledby": id("h"), "aria-describedby": id("intro"), "data-keys-dialog": "" });
  const close = el("button", { type: "button", class: "small keys-close", "data-action": "keys-close" }, t("keys.close"));
  d.append(close, el("h2", { id: id("h") }, t("keys.title")), el("p", { id: id("intro") }, t("keys.intro")));
  for (const [group, rows] of KEY_GROUPS) {
    d.append(el("h3", { id: id(group) }, t(`keys.group.${group}`)));
    const table = el("table", { "aria-labelledby": id(group), "data-keys-group": group });
    const head = el("tr");
    head.append(el("th", { scope: "col" }, t("keys.col.key")), el("th", { scope: "col" }, t("keys.col.action")));
    const body = el("tbody");
    for (const row of rows) {
      const tr = el("tr", { "data-keys-row": row });
      tr.append(el("td", {}, t(`keys.${row}.key`)), el("td", {}, t(`keys.${row}`)));
      body.append(tr);
    }
    table.append(el("thead"), body);
    table.firstChild.append(head);
    d.append(table);
  }
  close.addEventListener("click", () => d.close());
  d.addEventListener("keydown", (ev) => {
    if (ev.key !== "Tab") return;
    const all = [...d.querySelectorAll("button, [href], input, select, textarea, [tabindex]:not([tabindex='-1'])")];
    const [first, last] = [all[0], all[all.length - 1]];
    if (ev.shiftKey ? document.activeElement === first : document.activeElement === last) {
      ev.preventDefault();
      (ev.shiftKey ? last : first).focus();
    }
  });
  d.addEventListener("close", () => {
    if (d.opener && d.opener.isConnected) d.opener.focus();
  });
  inst.root.append(d);
  return d;
}
