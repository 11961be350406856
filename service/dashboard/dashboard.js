// The dashboard's behaviour: hash routes (#runs, #run/<id>, #scenarios, #scenario/<suite>/<name>,
// #changes) drawn from the service's JSON API (docs/api.yaml), SVG trend charts with the history
// analysis's findings on them, and a self-test (#selftest) for service/tests/browser_dashboard_test.sh.
// Every string from the store reaches the page through textContent or an attribute, never as HTML:
// branch and scenario names come from CI runners.
"use strict";

// Collected from the first moment so the self-test can report any of them (as report.js does).
var sbErrors = [];
window.addEventListener("error", function (e) {
  var t = e.target;
  if (t && t !== window && t.tagName) sbErrors.push("failed to load " + t.tagName.toLowerCase() + " " + (t.src || t.href || ""));
  else sbErrors.push("script error: " + e.message + " at " + (e.filename || "?") + ":" + (e.lineno || "?"));
}, true);
window.addEventListener("unhandledrejection", function (e) { sbErrors.push("unhandled rejection: " + (e.reason && e.reason.message || e.reason)); });
document.addEventListener("securitypolicyviolation", function (e) { sbErrors.push("blocked by the page's policy: " + e.blockedURI); });
(function () {
  var original = console.error;
  console.error = function () {
    sbErrors.push("console.error: " + Array.prototype.join.call(arguments, " "));
    return original.apply(console, arguments);
  };
})();

const SB = {
  selftest: location.hash === "#selftest",
  details: new Map(),  // run id -> promise of GET api/runs/{id}: the runs table, the charts and the run view share them
  lastOpen: null,      // the latest openRun(), for the self-test to wait on
};

// --- small helpers -------------------------------------------------------------------------------

function el(tag, attrs, ...children) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs || {})) if (v !== undefined && v !== null) e.setAttribute(k, v);
  for (const c of children) if (c !== undefined && c !== null) e.append(c instanceof Node ? c : String(c));
  return e;
}

const SVG = "http://www.w3.org/2000/svg";
function svg(tag, attrs, text) {
  const e = document.createElementNS(SVG, tag);
  for (const [k, v] of Object.entries(attrs || {})) e.setAttribute(k, v);
  if (text !== undefined) e.textContent = text;
  return e;
}

function query(params) {
  const q = new URLSearchParams();
  for (const [k, v] of Object.entries(params)) if (v !== undefined && v !== null && String(v) !== "") q.set(k, v);
  const s = q.toString();
  return s ? "?" + s : "";
}

async function getJson(path) {
  const r = await fetch(path, { headers: { Accept: "application/json" } });
  const text = await r.text();
  let body = null;
  try { body = JSON.parse(text); } catch (e) { /* an error page that is not JSON: reported below */ }
  if (!r.ok || body === null) throw new Error(path + ": HTTP " + r.status + " " + (body && body.error || text.slice(0, 200)));
  return body;
}

const enc = encodeURIComponent;
// The API's scenario filter is an fnmatch glob; a scenario's own name must match only itself.
const globEscape = (s) => s.replace(/[\\*?[]/g, "\\$&");
const when = (iso) => (iso ? String(iso).slice(0, 19).replace("T", " ") : "");
function num(v) {
  if (v === null || v === undefined) return "—";
  if (!isFinite(v)) return v > 0 ? "∞" : "-∞";
  const a = Math.abs(v);
  return a !== 0 && (a < 1e-3 || a >= 1e6) ? v.toExponential(2) : String(Number(v.toPrecision(4)));
}
const percent = (v) => (v === null || v === undefined ? "—" : !isFinite(v) ? "∞" : (v > 0 ? "+" : "") + (v * 100).toFixed(1) + "%");
const pValue = (p) => (p < 1e-4 ? p.toExponential(1) : p.toPrecision(2));

function runDetail(id) {
  if (!SB.details.has(id)) {
    const p = getJson("api/runs/" + enc(id));
    p.catch(() => SB.details.delete(id));  // a failed read is tried again next time
    SB.details.set(id, p);
  }
  return SB.details.get(id);
}
const reportUrl = (id) => "api/runs/" + enc(id) + "/files/report.html";
const hasReport = (detail) => (detail.artefacts || []).includes("report.html");

// Where a run opens: its report.html when the store keeps one (uploaded runs), else its page here.
async function runTarget(id) {
  try {
    return hasReport(await runDetail(id)) ? reportUrl(id) : "#run/" + enc(id);
  } catch (e) {
    return "#run/" + enc(id);  // the run page says what went wrong
  }
}
// The self-test records the target instead of leaving the page.
function navigate(url) {
  if (SB.selftest) document.body.dataset.opened = url;
  else location.assign(url);
}
function openRun(id) { return (SB.lastOpen = runTarget(id).then(navigate)); }

// Runs `work` on each item, `width` at a time: the store serves one request at a time anyway.
async function pool(items, width, work) {
  let next = 0;
  const worker = async () => { while (next < items.length) await work(items[next++]); };
  await Promise.all(Array.from({ length: Math.min(width, items.length) }, worker));
}

function statusBadge(run) {
  if (!run.complete) return el("span", { class: "badge incomplete" }, "incomplete");
  const c = run.exit_code;
  const [cls, word] = c === 0 ? ["pass", "pass"] : c === 1 ? ["fail", "fail"] : c === 3 ? ["error", "error"] : ["incomplete", "exit"];
  return el("span", { class: "badge " + cls, title: "exit code " + c }, word + (c === 0 ? "" : " (" + c + ")"));
}

// A filter form whose values live in the hash, so a filtered view can be linked to.
function filterForm(base, fields, params) {
  const form = el("form", { class: "filters" });
  for (const [name, label, hint] of fields) {
    const input = el("input", { name, value: params.get(name) || "", placeholder: hint || "", list: "dl-" + name });
    form.append(el("label", {}, label, input), el("datalist", { id: "dl-" + name }));
  }
  form.append(el("button", { type: "submit" }, "apply"));
  form.addEventListener("submit", (e) => {
    e.preventDefault();
    const hash = base + query(Object.fromEntries(new FormData(form)));
    if (location.hash === hash) route();  // no hashchange: the reader asked to reload
    else location.hash = hash;
  });
  return form;
}
function suggest(form, name, values) {
  const dl = form.querySelector("#dl-" + name);
  for (const v of [...new Set(values.filter(Boolean))].sort()) dl.append(el("option", { value: v }));
}

function table(headers) {  // headers: null for a table of facts
  const tbody = el("tbody");
  return [el("table", {}, headers && el("thead", {}, el("tr", {}, ...headers.map((h) => el("th", {}, h)))), tbody), tbody];
}

// --- views ---------------------------------------------------------------------------------------

async function runsView(root, args, params) {
  const form = filterForm("#runs", [["suite", "suite"], ["branch", "branch"], ["device", "device"], ["cpu_model", "CPU model"],
                                    ["limit", "limit", "100"]], params);
  const card = el("section", { class: "card" }, el("h2", {}, "Recent runs"), form);
  root.append(card);
  const runs = await getJson("api/runs" + query(Object.fromEntries(params)));
  suggest(form, "suite", runs.flatMap((r) => r.suites));
  suggest(form, "branch", runs.map((r) => r.branch));
  suggest(form, "device", runs.map((r) => r.device.name));
  suggest(form, "cpu_model", runs.map((r) => r.cpu_model));
  if (runs.length === 0) {
    card.append(el("p", { class: "muted" }, "No runs match."));
    return;
  }
  const [tab, tbody] = table(["status", "start (UTC)", "run", "suites", "branch", "commit", "device", "CPU", "shard", "scenarios", "report"]);
  card.append(tab);
  const cells = runs.map((r) => {
    const scenarios = el("td", { class: "num" }, r.scenarios), report = el("td", { class: "report" }, "…");
    tbody.append(el("tr", { class: "run", "data-run": r.id }, el("td", {}, statusBadge(r)), el("td", { class: "num" }, when(r.start)),
                    el("td", { class: "mono" }, el("a", { href: "#run/" + enc(r.id) }, r.id)), el("td", {}, r.suites.join(", ")),
                    el("td", {}, r.branch || "—"), el("td", { class: "mono" }, r.commit ? r.commit.slice(0, 12) : "—"),
                    el("td", { title: r.device.driver + " " + r.device.driver_version + ", Mesa " + r.device.mesa_version }, r.device.name),
                    el("td", {}, r.cpu_model), el("td", { class: "num" }, r.shard), scenarios, report));
    return { run: r, scenarios, report };
  });
  document.getElementById("status").textContent = runs.length + " runs";
  // The table shows at once; each run's report link and scenario counts follow as its detail arrives.
  await pool(cells, 4, async ({ run, scenarios, report }) => {
    try {
      const d = await runDetail(run.id);
      const counts = {};
      for (const s of Object.values(d.scenario_statuses)) counts[s] = (counts[s] || 0) + 1;
      scenarios.textContent = Object.entries(counts).map(([s, n]) => n + " " + s).join(" · ") || "0";
      report.textContent = "";
      report.append(hasReport(d) ? el("a", { href: reportUrl(run.id), class: "report-link" }, "report.html") : el("span", { class: "muted" }, "none"));
    } catch (e) {
      report.textContent = "?";
      report.title = e.message;
    }
  });
}

async function runView(root, [id]) {
  const d = await runDetail(id);
  const card = el("section", { class: "card" }, el("h2", {}, "Run ", el("span", { class: "mono" }, d.id), " ", statusBadge(d)));
  root.append(card);
  const [facts, fbody] = table(null);
  const rows = [["start", when(d.start)], ["end", when(d.end)], ["group", d.group], ["suites", d.suites.join(", ")], ["branch", d.branch],
                ["commit", d.commit], ["host", d.host], ["CPU", d.cpu_model], ["shard", d.shard],
                ["device", d.device.name + " (" + d.device.driver + " " + d.device.driver_version + ", Mesa " + d.device.mesa_version + ")"]];
  for (const [k, v] of rows) fbody.append(el("tr", {}, el("th", {}, k), el("td", {}, v || "—")));
  const files = el("p", {}, el("a", { href: "api/runs/" + enc(id) }, "the run's JSON"));
  for (const a of d.artefacts) files.append(" · ", el("a", { href: "api/runs/" + enc(id) + "/files/" + a.split("/").map(enc).join("/") }, a));
  card.append(facts, el("h3", {}, "Files"), files, el("h3", {}, "Scenarios"));
  const [tab, tbody] = table(["status", "suite", "scenario", ""]);
  for (const [key, status] of Object.entries(d.scenario_statuses)) {
    const cut = key.indexOf("/"), suite = key.slice(0, cut), name = key.slice(cut + 1);
    tbody.append(el("tr", {}, el("td", {}, el("span", { class: "badge " + status }, status)), el("td", {}, suite), el("td", {}, name),
                    el("td", {}, el("a", { href: "#scenario/" + enc(suite) + "/" + enc(name) }, "trends"))));
  }
  card.append(tab);
}

async function scenariosView(root) {
  const card = el("section", { class: "card" }, el("h2", {}, "Scenarios"));
  root.append(card);
  const series = await getJson("api/series?runs=1");
  const byScenario = new Map();
  for (const s of series) {
    const k = s.suite + "/" + s.scenario;
    if (!byScenario.has(k)) byScenario.set(k, { suite: s.suite, scenario: s.scenario, series: 0, step: 0, drift: 0 });
    const e = byScenario.get(k);
    e.series++;
    for (const f of s.findings) e[f.kind]++;
  }
  if (byScenario.size === 0) return card.append(el("p", { class: "muted" }, "No series yet: a scenario needs a complete run."));
  const [tab, tbody] = table(["suite", "scenario", "series", "findings"]);
  for (const e of [...byScenario.values()].sort((a, b) => (a.suite + a.scenario).localeCompare(b.suite + b.scenario)))
    tbody.append(el("tr", { class: "scenario" }, el("td", {}, e.suite),
                    el("td", {}, el("a", { href: "#scenario/" + enc(e.suite) + "/" + enc(e.scenario) }, e.scenario)), el("td", { class: "num" }, e.series),
                    el("td", {}, e.step ? el("span", { class: "badge step" }, e.step + " step") : "", " ",
                       e.drift ? el("span", { class: "badge drift" }, e.drift + " drift") : "")));
  card.append(tab);
}

// pass_ms first (what a reader asks first), then its normalised twin, then the gated metrics.
const seriesOrder = (name) => (name.startsWith("pass_ms/") ? 0 : name.startsWith("pass_ratio/") ? 1 : 2);

async function scenarioView(root, [suite, name], params) {
  const form = filterForm("#scenario/" + enc(suite) + "/" + enc(name),
                          [["branch", "branch"], ["device", "device"], ["metric", "series (glob)"], ["runs", "runs", "200"]], params);
  const card = el("section", { class: "card" }, el("h2", {}, suite + " / " + name), form,
                  el("p", { class: "legend" }, "Each point is a run (click: its report). ", el("span", { class: "step" }, "┆ a step"),
                     " at the first run after it, with the levels on either side; ", el("span", { class: "drift" }, "╱ a drift"), " over the runs it spans; ",
                     el("span", { class: "threshold" }, "– – a gate's level"), " (a cost gate's: its minimum change above the median in view); ",
                     el("span", { class: "spread" }, "▒ the seed spread"), " (± one standard deviation over the run's seed offsets)."));
  root.append(card);
  const p = Object.fromEntries(params);
  const all = await getJson("api/series" + query({ suite, scenario: globEscape(name), runs: p.runs || 200, branch: p.branch, device: p.device, metric: p.metric }));
  suggest(form, "branch", all.map((s) => s.branch));
  suggest(form, "device", all.map((s) => s.device));
  if (all.length === 0) return card.append(el("p", { class: "muted" }, "No series match."));
  // One group per series key: a new driver, Mesa or CPU starts new series (docs/history.md).
  const groups = new Map();
  for (const s of all) {
    const k = ["branch " + s.branch, s.device, "driver " + s.driver_version, "Mesa " + s.mesa_version, s.cpu_model].join(" · ");
    if (!groups.has(k)) groups.set(k, []);
    groups.get(k).push(s);
  }
  for (const [k, list] of groups) {
    list.sort((a, b) => seriesOrder(a.series) - seriesOrder(b.series) || a.series.localeCompare(b.series));
    card.append(el("h3", {}, k), el("div", { class: "charts" }, ...list.map(chart)));
  }
}

// Where a gate on the series fails, as a level to draw: a fixed threshold where it is one; for a cost
// gate, its minimum change above the median of the runs in view (the gate also needs the run outside
// the history's spread, docs/harness.md). A quality gate against a baseline has no fixed level.
function gateLevels(s) {
  const absolute = { "<=": "≤", "<": "<", ">=": "≥", ">": ">" };
  const values = s.points.map((p) => p.value).sort((a, b) => a - b);
  const median = values.length ? (values[(values.length - 1) >> 1] + values[values.length >> 1]) / 2 : NaN;
  return (s.gates || []).flatMap((g) => {
    if (absolute[g.comparison]) return [{ gate: g.name, value: g.threshold, label: g.name + " " + absolute[g.comparison] + " " + num(g.threshold) }];
    if (g.comparison === "baseline" && s.series.startsWith("pass_ms/") && isFinite(median))
      return [{ gate: g.name, value: median * (1 + g.threshold), label: g.name + ": median +" + Math.round(g.threshold * 100) + "%" }];
    return [];
  });
}

// One series as an SVG line over its runs, evenly spaced (run order, not time: nights missed by CI
// would otherwise squeeze the runs around them), with its gates' levels, the seed spread as a band
// where the runs had several seed offsets, and its findings drawn where they lie.
function chart(s) {
  const W = 560, H = 190, L = 58, R = 12, T = 16, B = 28;
  const pts = s.points, n = pts.length, at = new Map(pts.map((p, i) => [p.run, i]));
  const shown = s.findings.filter((f) => at.has(f.run) && at.has(f.first_run) && at.has(f.last_run));
  const levels = gateLevels(s), spread = pts.map((p, i) => [i, p]).filter(([, p]) => isFinite(p.spread));
  const values = pts.map((p) => p.value).concat(shown.flatMap((f) => [f.before, f.after]), levels.map((l) => l.value),
                                                spread.flatMap(([, p]) => [p.value - p.spread, p.value + p.spread])).filter(isFinite);
  let lo = Math.min(...values), hi = Math.max(...values);
  const pad = hi > lo ? (hi - lo) * 0.08 : Math.abs(hi) * 0.05 || 1;
  lo -= pad;
  hi += pad;
  const x = (i) => L + (n > 1 ? (i * (W - L - R)) / (n - 1) : (W - L - R) / 2);
  const y = (v) => T + ((hi - v) / (hi - lo)) * (H - T - B);
  const f1 = (v) => v.toFixed(1);
  const g = svg("svg", { class: "chart", viewBox: "0 0 " + W + " " + H, role: "img", "aria-label": s.series + ", " + n + " runs" });
  g.append(svg("line", { class: "axis", x1: L, y1: T, x2: L, y2: H - B }), svg("line", { class: "axis", x1: L, y1: H - B, x2: W - R, y2: H - B }));
  for (const v of [hi - pad, (hi + lo) / 2, lo + pad]) g.append(svg("text", { x: L - 4, y: f1(y(v) + 3), "text-anchor": "end" }, num(v)));
  if (n) {
    g.append(svg("text", { x: L, y: H - 8 }, when(pts[0].start).slice(0, 10)));
    if (n > 1) g.append(svg("text", { x: W - R, y: H - 8, "text-anchor": "end" }, when(pts[n - 1].start).slice(0, 10)));
  }
  if (spread.length) {
    const upper = spread.map(([i, p]) => f1(x(i)) + " " + f1(y(p.value + p.spread)));
    const lower = spread.slice().reverse().map(([i, p]) => f1(x(i)) + " " + f1(y(p.value - p.spread)));
    g.append(svg("path", { class: "spread", d: "M" + upper.join(" L") + " L" + lower.join(" L") + " Z" }));
  }
  for (const l of levels)
    g.append(svg("line", { class: "threshold", x1: L, y1: f1(y(l.value)), x2: W - R, y2: f1(y(l.value)), "data-gate": l.gate }),
             svg("text", { class: "threshold-label", x: W - R - 2, y: f1(y(l.value) - 3), "text-anchor": "end" }, l.label));
  for (const f of shown) {
    const a = at.get(f.first_run), b = at.get(f.last_run), i = at.get(f.run), tag = { "data-kind": f.kind, "data-run": f.run };
    if (f.kind === "step") {
      g.append(svg("line", { class: "level", x1: f1(x(a)), y1: f1(y(f.before)), x2: f1(x(Math.max(a, i - 1))), y2: f1(y(f.before)) }),
               svg("line", { class: "level", x1: f1(x(i)), y1: f1(y(f.after)), x2: f1(x(b)), y2: f1(y(f.after)) }),
               svg("line", Object.assign({ class: "cp-step", x1: f1(x(i)), y1: T, x2: f1(x(i)), y2: H - B }, tag)),
               svg("text", { class: "cp-label", x: f1(x(i) + 3), y: T - 4 }, percent(f.relative)));
    } else {
      g.append(svg("line", Object.assign({ class: "drift", x1: f1(x(a)), y1: f1(y(f.before)), x2: f1(x(b)), y2: f1(y(f.after)) }, tag)),
               svg("text", { class: "drift-label", x: f1(x(a)), y: T - 4 }, percent(f.relative_slope_per_run) + "/run"));
    }
  }
  if (n) g.append(svg("path", { class: "line", d: pts.map((p, i) => (i ? "L" : "M") + f1(x(i)) + " " + f1(y(p.value))).join(" ") }));
  pts.forEach((p, i) => {
    // A real link, so a middle click or "open in new tab" still reaches the run's page.
    const a = svg("a", { href: "#run/" + enc(p.run) });
    a.append(svg("circle", { class: "point", cx: f1(x(i)), cy: f1(y(p.value)), r: n > 120 ? 2 : 3.5, "data-run": p.run }),
             svg("title", {}, p.run + "\n" + when(p.start) + "\n" + num(p.value)));
    a.addEventListener("click", (e) => {
      if (e.button || e.ctrlKey || e.metaKey || e.shiftKey) return;
      e.preventDefault();
      openRun(p.run);
    });
    g.append(a);
  });
  const hidden = s.findings.length - shown.length;
  const fig = el("figure", { class: "chart", "data-series": s.series },
                 el("figcaption", {}, s.series, " ", el("span", { class: "muted" }, n + " runs" + (hidden ? ", " + hidden + " older finding(s) not in view" : ""))), g);
  fig.sbSeries = s;
  return fig;
}

async function changesView(root, args, params) {
  const form = filterForm("#changes", [["suite", "suite"], ["scenario", "scenario (glob)"], ["metric", "series (glob)"], ["branch", "branch"],
                                       ["after", "after run"]], params);
  const card = el("section", { class: "card" }, el("h2", {}, "Regressions and improvements"), form);
  root.append(card);
  const found = await getJson("api/changes" + query(Object.fromEntries(params)));
  if (found.length === 0) return card.append(el("p", { class: "muted" }, "The history analysis found no step or drift."));
  const [tab, tbody] = table(["kind", "scenario", "series", "size", "before → after", "p-value", "run (first after a step, first of a drift)",
                              "commit", "start (UTC)", "branch · device"]);
  for (const f of found.slice().reverse()) {  // newest first: the API answers oldest first
    const size = f.kind === "drift" ? percent(f.relative_slope_per_run) + "/run (" + percent(f.relative) + ")" : percent(f.relative);
    const run = el("a", { href: "#run/" + enc(f.run), class: "mono" }, f.run);
    run.addEventListener("click", (e) => {
      if (e.button || e.ctrlKey || e.metaKey || e.shiftKey) return;
      e.preventDefault();
      openRun(f.run);
    });
    tbody.append(el("tr", { class: "finding", "data-kind": f.kind }, el("td", {}, el("span", { class: "badge " + f.kind }, f.kind)),
                    el("td", {}, el("a", { href: "#scenario/" + enc(f.suite) + "/" + enc(f.scenario) }, f.suite + "/" + f.scenario)),
                    el("td", { class: "mono" }, f.series), el("td", { class: "num" }, size),
                    el("td", { class: "num" }, num(f.before) + " → " + num(f.after)), el("td", { class: "num" }, pValue(f.p_value)),
                    el("td", {}, run), el("td", { class: "mono" }, (f.run_commit || "").slice(0, 12)), el("td", { class: "num" }, when(f.run_start)),
                    el("td", {}, f.branch + " · " + f.device)));
  }
  card.append(tab);
}

// --- routing -------------------------------------------------------------------------------------

const views = { runs: runsView, run: runView, scenarios: scenariosView, scenario: scenarioView, changes: changesView };

function parseHash(hash) {
  const h = hash.replace(/^#/, ""), q = h.indexOf("?");
  let parts;
  try { parts = (q < 0 ? h : h.slice(0, q)).split("/").map(decodeURIComponent); } catch (e) { parts = [""]; }
  return { view: views[parts[0]] ? parts[0] : "runs", args: parts.slice(1), params: new URLSearchParams(q < 0 ? "" : h.slice(q + 1)) };
}

// Each view draws into a fresh element: a slow view the reader already left draws into nothing.
function mount() {
  const root = el("div");
  document.getElementById("view").replaceChildren(root);
  return root;
}

async function show(view, args, params) {
  for (const a of document.querySelectorAll("header nav a")) a.classList.toggle("current", a.dataset.view === view.replace(/^(run|scenario)$/, "$&s"));
  document.getElementById("status").textContent = "";
  const root = mount();
  try {
    await views[view](root, args, params);
  } catch (e) {
    root.append(el("p", { class: "error" }, e.message));
    if (SB.selftest) throw e;
  }
  return root;
}

function route() {
  const r = parseHash(location.hash);
  return show(r.view, r.args, r.params);
}

// --- self-test -----------------------------------------------------------------------------------

// With #selftest: each view drawn in turn and checked; the verdict goes into the title and a
// #selftest-verdict element, for `chromium --dump-dom`.
async function selfTest() {
  const problems = [], notes = [];
  const check = (ok, message) => { if (!ok) problems.push(message); };
  try {
    let t = performance.now();
    let root = await show("runs", [], new URLSearchParams());
    const rows = root.querySelectorAll("tbody tr.run");
    // performance.now() counts from the navigation: the first number is the page's load time.
    notes.push(rows.length + " runs, " + root.querySelectorAll("a.report-link").length + " report links (drawn in " + Math.round(performance.now() - t) +
               " ms, " + Math.round(performance.now()) + " ms after the navigation began)");
    check(rows.length > 0, "the runs table has no rows");
    check(!root.querySelector("td.report:not(:has(*))"), "a run's report link never resolved");

    // The scenario to chart: one with a step when the data has one, so its marker can be checked.
    const changes = await getJson("api/changes");
    const step = changes.find((f) => f.kind === "step");
    const any = step || (await getJson("api/series?runs=1"))[0];
    check(any, "no scenario has a series to chart");
    if (any) {
      t = performance.now();
      root = await show("scenario", [any.suite, any.scenario], new URLSearchParams());
      const figures = [...root.querySelectorAll("figure.chart")];
      const drawn = figures.filter((f) => /^M[^L]*L/.test((f.querySelector("path.line") || { getAttribute: () => "" }).getAttribute("d") || ""));
      notes.push(any.suite + "/" + any.scenario + ": " + figures.length + " charts, " + drawn.length + " with a line, " +
                 root.querySelectorAll("line.cp-step").length + " step markers, " + root.querySelectorAll("line.drift").length + " drift markers (" +
                 Math.round(performance.now() - t) + " ms)");
      check(drawn.length > 0, "no chart drew a line through its points");
      for (const fig of figures)
        for (const f of fig.sbSeries.findings)
          if (fig.sbSeries.points.some((p) => p.run === f.run) && !fig.querySelector('line[data-kind="' + f.kind + '"][data-run="' + CSS.escape(f.run) + '"]'))
            problems.push(fig.dataset.series + ": its " + f.kind + " at run " + f.run + " has no marker");
      if (step) check(root.querySelector("line.cp-step"), "the data has a step but no chart marks one");
      for (const fig of figures) {
        for (const l of gateLevels(fig.sbSeries))
          if (!fig.querySelector('line.threshold[data-gate="' + CSS.escape(l.gate) + '"]')) problems.push(fig.dataset.series + ": has no line for its gate " + l.gate);
        if (fig.sbSeries.points.some((p) => isFinite(p.spread)) && !fig.querySelector("path.spread"))
          problems.push(fig.dataset.series + ": its runs have a seed spread but it has no seed-spread band");
      }
      notes.push(root.querySelectorAll("line.threshold").length + " threshold lines, " + root.querySelectorAll("path.spread").length + " seed-spread bands");
      const point = root.querySelector("circle.point");
      check(point, "no chart has a point to click");
      if (point) {
        delete document.body.dataset.opened;
        SB.lastOpen = null;
        point.dispatchEvent(new MouseEvent("click", { bubbles: true, cancelable: true }));
        check(SB.lastOpen, "clicking a chart point did nothing");
        if (SB.lastOpen) await SB.lastOpen;
        const expected = await runTarget(point.dataset.run);
        check(document.body.dataset.opened === expected, "clicking the point of run " + point.dataset.run + " opened " +
              document.body.dataset.opened + ", expected " + expected);
        notes.push("a click on run " + point.dataset.run + " opens " + document.body.dataset.opened);
      }
    }

    root = await show("changes", [], new URLSearchParams());
    const found = root.querySelectorAll("tbody tr.finding").length;
    notes.push(found + " findings listed");
    check(found === changes.length, "the changes table lists " + found + " findings of " + changes.length);
  } catch (e) {
    problems.push("the self-test stopped: " + e.message);
  }
  const all = problems.concat(sbErrors);
  const verdict = all.length === 0 ? "pass" : "fail";
  document.title = "SELFTEST " + verdict.toUpperCase();
  const out = el("pre", { id: "selftest-verdict", "data-verdict": verdict },
                 "SELFTEST " + verdict.toUpperCase() + "\n" + notes.join("\n") + (all.length ? "\nproblems:\n" + all.join("\n") : ""));
  document.body.append(out);
}

document.addEventListener("DOMContentLoaded", () => {
  if (SB.selftest) return void selfTest();
  window.addEventListener("hashchange", route);
  route();
});
