// fr: the words of i18n/fr.js that the page shows only on first use, loaded with the
// code that shows them (js/text.js more()). The keys of i18n-more/en.js; strict JSON below.
export default {
  "kept.item": "{n} : V0 = {v0} m/s, θ0 = {theta0}°, k = {k} s²/m², g = {g} m/s², h0 = {h0} m ; RK4 : L = {l} m, H = {h} m, T = {t} s",
  "kept.item.vacuum": "{n} : V0 = {v0} m/s, θ0 = {theta0}°, g = {g} m/s², h0 = {h0} m, sans air : L = {l} m, H = {h} m, T = {t} s",
  "export.png.launch": "V0 = {v0} m/s, θ0 = {theta0}°, k = {k} s²/m², g = {g} m/s², h0 = {h0} m",
  "export.png.ball": "V0 = {v0} m/s, θ0 = {theta0}°, balle m = {m} kg, d = {d} m, c_d = {cd}, ρ = {rho} kg/m³ (k = {k} s²/m²), g = {g} m/s², h0 = {h0} m",
  "alert.csv.title": "L'export CSV a échoué :",
  "alert.png.title": "L'export PNG a échoué :",
  "alert.png.encode": "le navigateur n'a pas pu encoder le graphique",
  "url.ignored.title": "Certains paramètres de l'URL ont été ignorés :",
  "url.ignored.text": " chacun était inconnu ou n'avait pas une valeur valide dans l'intervalle pris en charge ; la valeur par défaut est donc utilisée.",
  "url.empty": "{name} : vide, valeur par défaut {default} utilisée",
  "url.not_a_number": "{name} : n'est pas un nombre, valeur par défaut {default} utilisée",
  "url.out_of_range": "{name} : valeur non comprise {range}, valeur par défaut {default} utilisée",
  "url.flag": "{name} : 1 ou 0 attendu, valeur par défaut {default} utilisée",
  "url.embed": "embed : 1 ou 0 attendu",
  "url.charts": "charts : sous-ensemble de {charts} séparé par des virgules attendu ; tous les graphiques sont affichés",
  "url.unknown": "{name} : paramètre inconnu",
  "url.locale": "locale : n'est pas l'une des valeurs {locales}, paramètre ignoré",
  "url.more": "et {n} autres",
  "embed.copied": "Code d'intégration copié dans le presse-papiers.",
  "embed.select": "Le code d'intégration est sélectionné ci-dessous : appuyez sur Ctrl+C (⌘C sur Mac) pour le copier.",
  "embed.title": "Mouvement d'un projectile avec résistance quadratique de l'air : widget interactif",
  "embed.file": "Cette page est ouverte depuis un fichier de cet ordinateur : un iframe de celle-ci n'afficherait rien sur une page de cours. Placez d'abord les fichiers du widget sur un serveur web et copiez-y le code d'intégration. En attendant, voici l'élément pour une page qui sert {file}.",
  "url.air": "air : attendu l’un de {airs}, earth est utilisé"
};
