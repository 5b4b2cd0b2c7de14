// H5P.ProjectileWidget: the H5P runnable of the projectile widget (library.json's only
// preloadedJs). H5P hosts load library JS as classic scripts, so this file is one: it
// defines the constructor H5P expects, and attach() imports the widget's ES module
// (projectile-widget.js beside this file: the wasm as base64, the CSS, every catalog)
// and mount()s it with the content's parameters (semantics.json: launch, charts, locale).
// Copied into the package by xtask/npm/h5p.mjs, which checks LIBRARY against library.json.
(function () {
  "use strict";
  var H5P = (window.H5P = window.H5P || {});
  var LIBRARY = "H5P.ProjectileWidget-1.0";
  var MODULE = "projectile-widget.js";
  // Only set while this script runs: captured now, the fallback when H5P.getLibraryPath is
  // missing. (Hosts that aggregate library JS serve this file from a cache folder, so the
  // library path comes first.)
  var scriptSrc = document.currentScript ? document.currentScript.src : document.baseURI;

  function moduleUrl() {
    // getLibraryPath may be relative to the page ("workspace/H5P.ProjectileWidget-1.0"); an
    // import() in a classic script would resolve it against this script's URL, so resolve it
    // against the document here.
    var dir = typeof H5P.getLibraryPath === "function" ? H5P.getLibraryPath(LIBRARY) + "/" : scriptSrc;
    return new URL(MODULE, new URL(dir, document.baseURI)).href;
  }

  /** `obj`'s own property `name` (never one of Object.prototype's, such as "constructor"). */
  function own(obj, name) {
    return obj && typeof obj === "object" && Object.prototype.hasOwnProperty.call(obj, name) ? obj[name] : undefined;
  }

  /** mount() options from the content's parameters; names and lists come from the module. */
  function optionsOf(params, mod) {
    var launch = own(params, "launch") || {};
    var shown = own(params, "charts") || {};
    var options = {};
    mod.PARAM_NAMES.forEach(function (name) {
      var v = own(launch, name);
      if (typeof v === "number" && isFinite(v)) options[name] = v;
    });
    mod.FLAGS.forEach(function (name) {
      if (typeof own(launch, name) === "boolean") options[name] = own(launch, name);
    });
    var charts = mod.CHARTS.filter(function (c) {
      return own(shown, c) !== false;
    });
    // Every box unticked would leave no chart at all: show them all instead.
    options.charts = charts.length ? charts : mod.CHARTS.slice();
    var locale = own(params, "locale");
    if (typeof locale === "string" && locale) options.locale = locale;
    var task = taskOf(own(params, "task"));
    if (task) options.task = task;
    var lock = own(params, "lock") || {};
    options.lock = mod.PARAM_NAMES.filter(function (name) {
      return own(lock, name) === true;
    });
    return options;
  }

  /** mount()'s task settings (docs/challenges.md) from the editor's task group, or null for none. */
  function taskOf(group) {
    var kind = own(group, "task");
    if (["hit", "predict", "best-angle"].indexOf(kind) < 0) return null;
    var task = { task: kind };
    ["given", "quantity", "tries", "pass"].forEach(function (name) {
      var v = own(group, name);
      if (typeof v === "string" || typeof v === "number") task[name] = v;
    });
    if (kind === "hit") {
      var target = own(group, "target") || {};
      if (own(group, "random") === false) task.target = [own(target, "x"), own(target, "y"), own(target, "r")].join(",");
      else if (typeof own(group, "seed") === "number") task.seed = own(group, "seed");
    } else {
      var bands = own(group, "bands") || {};
      var limits = [own(bands, "band3"), own(bands, "band2"), own(bands, "band1")];
      // all three, or the task's own (2, 5, 10 % to predict; 0.5, 1, 2° for the best angle)
      if (limits.every(function (b) { return typeof b === "number"; })) task.bands = limits.join(",");
    }
    return task;
  }

  /** "PT12.34S": milliseconds as an xAPI (ISO 8601) duration. */
  function isoDuration(ms) {
    return "PT" + Math.max(0, Math.round(ms / 10) / 100) + "S";
  }

  /**
   * mount() with the content's options; a launch value mount() refuses (out of the page's
   * range) falls back to its default, as a URL parameter does, and is named in `ignored`
   * ("v0: not between 1 and 300, using 120", the words of the page's URL note).
   */
  function mountWithFallback(el, options, mod, ignored) {
    for (;;) {
      try {
        return mod.mount(el, options);
      } catch (err) {
        var name = err && typeof err.param === "string" ? err.param : "";
        if (mod.PARAM_NAMES.indexOf(name) < 0 || !(name in options)) throw err;
        delete options[name];
        var range = typeof err.min === "number" && typeof err.max === "number" ? "between " + err.min + " and " + err.max : "valid";
        ignored.push(name + ": not " + range + ", using " + mod.DEFAULTS[name]);
      }
    }
  }

  /** The note above the widget naming the values that fell back to their defaults. */
  function ignoredNote(ignored) {
    var p = document.createElement("p");
    p.className = "h5p-projectile-widget-note";
    p.setAttribute("role", "note");
    p.textContent = "Some values of this content were ignored: " + ignored.join("; ") +
      ". Each was not a valid value in the supported range, so the default is used.";
    return p;
  }

  function ProjectileWidget(params, contentId, extras) {
    if (H5P.EventDispatcher) H5P.EventDispatcher.call(this);
    this.params = params || {};
    this.contentId = contentId;
    this.extras = extras || {};
    this.handle = null;
    this.observer = null;
    this.attached = 0;
    this.answer = null; // the last "projectile-score" of the task: its score, duration, response
    this.root = null;
    var self = this;
    // triggerXAPIScored() sets the score; the statement's duration, response and kind of
    // interaction are added here, before H5P hands it on (to the LMS).
    if (typeof this.on === "function") {
      this.on("xAPI", function (event) {
        if (!self.answer || !event.getVerb || event.getVerb() !== "answered") return;
        self.describe(event);
      });
    }
  }
  if (H5P.EventDispatcher) {
    ProjectileWidget.prototype = Object.create(H5P.EventDispatcher.prototype);
    ProjectileWidget.prototype.constructor = ProjectileWidget;
  }

  /** An "answered" statement's result and object completed from the last answer. */
  ProjectileWidget.prototype.describe = function (event) {
    var statement = event.data.statement;
    statement.result = statement.result || {};
    statement.result.duration = isoDuration(this.answer.duration);
    statement.result.response = this.answer.response;
    var object = statement.object || (statement.object = {});
    var definition = object.definition || (object.definition = {});
    definition.interactionType = "other";
    definition.type = "http://adlnet.gov/expapi/activities/cmi.interaction";
    return event;
  };

  // H5P's question contract (what Question Set, Course Presentation and the LMS's report ask).
  ProjectileWidget.prototype.getScore = function () {
    return this.answer ? this.answer.score : 0;
  };
  ProjectileWidget.prototype.getMaxScore = function () {
    return this.answer ? this.answer.maxScore : 3;
  };
  ProjectileWidget.prototype.getAnswerGiven = function () {
    return Boolean(this.answer);
  };
  /** The task's own solution, in its panel. */
  ProjectileWidget.prototype.showSolutions = function () {
    if (this.root) this.root.dispatchEvent(new CustomEvent("projectile-task", { detail: "solution" }));
  };
  /** Every try again, nothing answered. */
  ProjectileWidget.prototype.resetTask = function () {
    this.answer = null;
    if (this.root) this.root.dispatchEvent(new CustomEvent("projectile-task", { detail: "reset" }));
  };
  /** The last answer as an xAPI statement (for a Question Set's report). */
  ProjectileWidget.prototype.getXAPIData = function () {
    var event = this.createXAPIEventTemplate("answered");
    if (this.answer) {
      event.setScoredResult(this.answer.score, this.answer.maxScore, this, this.answer.completed, this.answer.success);
      this.describe(event);
    }
    return { statement: event.data.statement };
  };

  /** An answer of the task: kept for the contract above, and sent as xAPI "answered". */
  ProjectileWidget.prototype.scored = function (detail) {
    this.answer = detail;
    if (typeof this.triggerXAPIScored === "function") this.triggerXAPIScored(detail.score, detail.maxScore, "answered", detail.completed, detail.success);
  };

  /** H5P's runnable API: draw the widget into $container (a jQuery object). */
  ProjectileWidget.prototype.attach = function ($container) {
    var self = this;
    var container = $container && $container.jquery ? $container.get(0) : $container;
    self.detach();
    var attempt = ++self.attached; // H5P may attach again; only the latest one mounts
    container.classList.add("h5p-projectile-widget");
    var el = document.createElement("div");
    container.replaceChildren(el);
    self.root = el;
    el.addEventListener("projectile-score", function (ev) {
      self.scored(ev.detail);
    });
    var resize = function () {
      if (typeof self.trigger === "function") self.trigger("resize"); // iframe embeds: refit the frame
    };
    if (typeof ResizeObserver === "function") {
      self.observer = new ResizeObserver(resize);
      self.observer.observe(el);
    }
    import(moduleUrl())
      .then(function (mod) {
        if (attempt !== self.attached) return false;
        var ignored = [];
        self.handle = mountWithFallback(el, optionsOf(self.params, mod), mod, ignored);
        if (ignored.length) container.insertBefore(ignoredNote(ignored), el);
        return self.handle.ready;
      })
      .then(resize)
      .catch(function (err) {
        // A module that did not load or parameters mount() refused: say so in the content.
        var p = document.createElement("p");
        p.className = "h5p-projectile-widget-error";
        p.setAttribute("role", "alert");
        p.textContent = "The projectile widget could not start: " + (err && err.message ? err.message : String(err));
        container.replaceChildren(p);
        if (window.console) console.error(err);
      });
  };

  /** Release the widget (its DOM, listeners and wasm Widget) and the size observer. */
  ProjectileWidget.prototype.detach = function () {
    this.attached++; // a module still loading for an earlier attach() will not mount
    if (this.observer) this.observer.disconnect();
    if (this.handle) this.handle.destroy();
    this.observer = null;
    this.handle = null;
  };

  H5P.ProjectileWidget = ProjectileWidget;
})();
