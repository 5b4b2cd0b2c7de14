// ru: the words of i18n/ru.js that the page shows only on first use, loaded with the
// code that shows them (js/text.js more()). The keys of i18n-more/en.js; strict JSON below.
export default {
  "kept.item": "{n}: V0 = {v0} м/с, θ0 = {theta0}°, k = {k} с²/м², g = {g} м/с², h0 = {h0} м; RK4: L = {l} м, H = {h} м, T = {t} с",
  "kept.item.vacuum": "{n}: V0 = {v0} м/с, θ0 = {theta0}°, g = {g} м/с², h0 = {h0} м, без воздуха: L = {l} м, H = {h} м, T = {t} с",
  "export.png.launch": "V0 = {v0} м/с, θ0 = {theta0}°, k = {k} с²/м², g = {g} м/с², h0 = {h0} м",
  "export.png.ball": "V0 = {v0} м/с, θ0 = {theta0}°, мяч m = {m} кг, d = {d} м, c_d = {cd}, ρ = {rho} кг/м³ (k = {k} с²/м²), g = {g} м/с², h0 = {h0} м",
  "alert.csv.title": "Не удалось экспортировать CSV:",
  "alert.png.title": "Не удалось экспортировать PNG:",
  "alert.png.encode": "браузеру не удалось закодировать график",
  "url.ignored.title": "Некоторые параметры URL проигнорированы:",
  "url.ignored.text": " каждый из них либо неизвестен, либо имеет недопустимое значение вне поддерживаемого диапазона, поэтому используется значение по умолчанию.",
  "url.empty": "{name}: пусто, используется {default}",
  "url.not_a_number": "{name}: не число, используется {default}",
  "url.out_of_range": "{name}: значение не в диапазоне {range}, используется {default}",
  "url.flag": "{name}: ожидается 1 или 0, используется {default}",
  "url.embed": "embed: ожидается 1 или 0",
  "url.charts": "charts: ожидается список через запятую из {charts}, показаны все",
  "url.unknown": "{name}: неизвестный параметр",
  "url.locale": "locale: не одно из значений {locales}, игнорируется",
  "url.more": "и ещё {n}",
  "embed.copied": "Код встраивания скопирован в буфер обмена.",
  "embed.select": "Код встраивания выделен ниже: нажмите Ctrl+C (⌘C на Mac), чтобы скопировать его.",
  "embed.title": "Движение тела с квадратичным сопротивлением воздуха: интерактивный виджет",
  "embed.file": "Эта страница открыта из файла на этом компьютере, поэтому её iframe на странице курса ничего не покажет: сначала разместите файлы виджета на веб-сервере и скопируйте код встраивания там. А пока вот элемент для страницы, которая отдаёт {file}.",
  "url.air": "air: ожидается одно из {airs}, используется earth"
};
