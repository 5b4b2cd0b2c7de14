// de: the words of i18n/de.js that the page shows only on first use, loaded with the
// code that shows them (js/text.js more()). The keys of i18n-more/en.js; strict JSON below.
export default {
  "kept.item": "{n}: V0 = {v0} m/s, θ0 = {theta0}°, k = {k} s²/m², g = {g} m/s², h0 = {h0} m; RK4: L = {l} m, H = {h} m, T = {t} s",
  "kept.item.vacuum": "{n}: V0 = {v0} m/s, θ0 = {theta0}°, g = {g} m/s², h0 = {h0} m, ohne Luft: L = {l} m, H = {h} m, T = {t} s",
  "export.png.launch": "V0 = {v0} m/s, θ0 = {theta0}°, k = {k} s²/m², g = {g} m/s², h0 = {h0} m",
  "export.png.ball": "V0 = {v0} m/s, θ0 = {theta0}°, Ball m = {m} kg, d = {d} m, c_d = {cd}, ρ = {rho} kg/m³ (k = {k} s²/m²), g = {g} m/s², h0 = {h0} m",
  "alert.csv.title": "CSV-Export fehlgeschlagen:",
  "alert.png.title": "PNG-Export fehlgeschlagen:",
  "alert.png.encode": "der Browser konnte das Diagramm nicht kodieren",
  "url.ignored.title": "Einige URL-Parameter wurden ignoriert:",
  "url.ignored.text": " Jeder davon war unbekannt oder hatte keinen gültigen Wert im unterstützten Bereich, daher gilt jeweils der Standardwert.",
  "url.empty": "{name}: leer, stattdessen gilt {default}",
  "url.not_a_number": "{name}: keine Zahl, stattdessen gilt {default}",
  "url.out_of_range": "{name}: nicht {range}, stattdessen gilt {default}",
  "url.flag": "{name}: 1 oder 0 erwartet, stattdessen gilt {default}",
  "url.embed": "embed: 1 oder 0 erwartet",
  "url.charts": "charts: kommagetrennte Teilmenge von {charts} erwartet, alle werden angezeigt",
  "url.unknown": "{name}: unbekannter Parameter",
  "url.locale": "locale: keiner der Werte {locales}, ignoriert",
  "url.more": "und {n} weitere",
  "embed.copied": "Einbettungscode in die Zwischenablage kopiert.",
  "embed.select": "Der Einbettungscode ist unten markiert: Drücken Sie Strg+C (⌘C auf dem Mac), um ihn zu kopieren.",
  "embed.title": "Schiefer Wurf mit quadratischem Luftwiderstand: interaktives Widget",
  "embed.file": "Diese Seite ist als Datei auf diesem Rechner geöffnet, ein iframe davon bliebe auf einer Kursseite leer: Legen Sie die Dateien des Widgets zuerst auf einen Webserver und kopieren Sie den Einbettungscode dort. Bis dahin steht hier das Element für eine Seite, die {file} bereitstellt.",
  "url.air": "air: eines von {airs} erwartet, es gilt earth"
};
