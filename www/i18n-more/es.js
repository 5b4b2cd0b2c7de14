// es: the words of i18n/es.js that the page shows only on first use, loaded with the
// code that shows them (js/text.js more()). The keys of i18n-more/en.js; strict JSON below.
export default {
  "kept.item": "{n}: V0 = {v0} m/s, θ0 = {theta0}°, k = {k} s²/m², g = {g} m/s², h0 = {h0} m; RK4: L = {l} m, H = {h} m, T = {t} s",
  "kept.item.vacuum": "{n}: V0 = {v0} m/s, θ0 = {theta0}°, g = {g} m/s², h0 = {h0} m, sin aire: L = {l} m, H = {h} m, T = {t} s",
  "export.png.launch": "V0 = {v0} m/s, θ0 = {theta0}°, k = {k} s²/m², g = {g} m/s², h0 = {h0} m",
  "export.png.ball": "V0 = {v0} m/s, θ0 = {theta0}°, pelota m = {m} kg, d = {d} m, c_d = {cd}, ρ = {rho} kg/m³ (k = {k} s²/m²), g = {g} m/s², h0 = {h0} m",
  "alert.csv.title": "Error al exportar el CSV:",
  "alert.png.title": "Error al exportar el PNG:",
  "alert.png.encode": "el navegador no pudo codificar el gráfico",
  "url.ignored.title": "Se han ignorado algunos parámetros de la URL:",
  "url.ignored.text": " cada uno era desconocido o no tenía un valor válido dentro del rango admitido, así que se usa el valor predeterminado.",
  "url.empty": "{name}: vacío, se usa {default}",
  "url.not_a_number": "{name}: no es un número, se usa {default}",
  "url.out_of_range": "{name}: no está {range}, se usa {default}",
  "url.flag": "{name}: se esperaba 1 o 0, se usa {default}",
  "url.embed": "embed: se esperaba 1 o 0",
  "url.charts": "charts: se esperaba un subconjunto de {charts} separado por comas; se muestran todos",
  "url.unknown": "{name}: parámetro desconocido",
  "url.locale": "locale: no es ninguno de {locales}; se ignora",
  "url.more": "y {n} más",
  "embed.copied": "Código de inserción copiado al portapapeles.",
  "embed.select": "El código de inserción está seleccionado abajo: pulse Ctrl+C (⌘C en un Mac) para copiarlo.",
  "embed.title": "Movimiento de proyectiles con resistencia cuadrática del aire: widget interactivo",
  "embed.file": "Esta página está abierta desde un archivo de este ordenador, así que un iframe suyo no mostraría nada en una página del curso: primero suba los archivos del widget a un servidor web y copie allí el código de inserción. Mientras tanto, aquí tiene el elemento para una página que sirva {file}.",
  "url.air": "air: se esperaba uno de {airs}; se usa earth"
};
