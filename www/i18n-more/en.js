// English: the words the page shows only on first use (the results panel, the working, the
// data table, kept flights, export, the embed code, the URL's ignored parameters), loaded with
// the code that shows them (js/text.js more()). Same rules as i18n/en.js; strict JSON below.
export default {
  "kept.item": "{n}: V0 = {v0} m/s, θ0 = {theta0}°, k = {k} s²/m², g = {g} m/s², h0 = {h0} m; RK4: L = {l} m, H = {h} m, T = {t} s",
  "kept.item.vacuum": "{n}: V0 = {v0} m/s, θ0 = {theta0}°, g = {g} m/s², h0 = {h0} m, no air: L = {l} m, H = {h} m, T = {t} s",
  "export.png.launch": "V0 = {v0} m/s, θ0 = {theta0}°, k = {k} s²/m², g = {g} m/s², h0 = {h0} m",
  "export.png.ball": "V0 = {v0} m/s, θ0 = {theta0}°, ball m = {m} kg, d = {d} m, c_d = {cd}, ρ = {rho} kg/m³ (k = {k} s²/m²), g = {g} m/s², h0 = {h0} m",
  "alert.csv.title": "CSV export failed:",
  "alert.png.title": "PNG export failed:",
  "alert.png.encode": "the browser could not encode the chart",
  "url.ignored.title": "Some URL parameters were ignored:",
  "url.ignored.text": " each was unknown, or not a valid value in the supported range, so the default is used.",
  "url.empty": "{name}: empty, using {default}",
  "url.not_a_number": "{name}: not a number, using {default}",
  "url.out_of_range": "{name}: not {range}, using {default}",
  "url.flag": "{name}: expected 1 or 0, using {default}",
  "url.embed": "embed: expected 1 or 0",
  "url.charts": "charts: expected a comma-separated subset of {charts}, showing all",
  "url.unknown": "{name}: unknown parameter",
  "url.locale": "locale: not one of {locales}, ignored",
  "url.more": "and {n} more",
  "embed.copied": "Embed code copied to the clipboard.",
  "embed.select": "The embed code is selected below: press Ctrl+C (⌘C on a Mac) to copy it.",
  "embed.title": "Projectile motion with quadratic drag: interactive widget",
  "embed.file": "This page is opened from a file on this computer, so an iframe of it would show nothing on a course page: put the widget's files on a web server first and copy the embed code there. Meanwhile, here is the element for a page that serves {file}.",
  "url.air": "air: expected one of {airs}, using earth"
};
