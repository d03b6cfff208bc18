// The live KB view of `dialogs serve` (thesis 4.3.2, oro-view): the robot's model and each agent's as a
// graph (Cytoscape.js, served from static/vendor), a class tree and a statement table, redrawn from the
// server-sent snapshots of /v1/kb/view/events. Plain JS, no build step.
// Options in the URL: ?model=ID whose perspective to show; ?token=TOKEN (or #token=TOKEN) for a server with a token.
"use strict";

const $ = (id) => document.getElementById(id);
const params = new URLSearchParams(location.search);
const token = params.get("token") || new URLSearchParams(location.hash.slice(1)).get("token");
const MAX_ROWS = 500;

// Everything a test or a curious person may look at from the console.
const view = window.kbView = { snapshot: null, version: 0, model: params.get("model"), cy: null, offset: 0 };

function withToken(path) {
  return token ? `${path}${path.includes("?") ? "&" : "?"}token=${encodeURIComponent(token)}` : path;
}

const STYLE = [
  { selector: "node", style: {
    "label": "data(display)", "text-wrap": "wrap", "text-valign": "center", "font-size": 10,
    "shape": "round-rectangle", "width": "data(w)", "height": "data(h)",
    "background-color": "#e8e8e8", "border-width": 1, "border-color": "#999" } },
  { selector: "node.agent", style: { "shape": "ellipse", "background-color": "#cfe3ff" } },
  { selector: "node.action", style: { "shape": "cut-rectangle", "background-color": "#e6dcff" } },
  { selector: "node.active", style: { "underlay-color": "#ffb000", "underlay-padding": 12,
    "underlay-opacity": "data(heat)", "border-color": "#e08000", "border-width": 3 } },
  { selector: "node.only", style: { "border-style": "dashed", "border-color": "#c05", "border-width": 2 } },
  { selector: "node.picked", style: { "border-color": "#06c", "border-width": 4 } },
  { selector: "node.unknown", style: { "opacity": 0.3 } },
  { selector: "edge", style: {
    "curve-style": "bezier", "target-arrow-shape": "triangle", "label": "data(predicate)", "font-size": 8,
    "text-rotation": "autorotate", "text-background-color": "#fff", "text-background-opacity": 0.8,
    "line-color": "#888", "target-arrow-color": "#888", "width": 1.5 } },
  { selector: "edge.ownership", style: { "line-color": "#393", "target-arrow-color": "#393" } },
  { selector: "edge.attention", style: { "line-style": "dotted", "line-color": "#39c", "target-arrow-color": "#39c" } },
  { selector: "edge.action", style: { "line-style": "dashed", "line-color": "#96c", "target-arrow-color": "#96c" } },
  { selector: "edge.only", style: { "line-color": "#c05", "target-arrow-color": "#c05" } },
  { selector: "edge.unknown", style: { "opacity": 0.25 } },
];

function display(node) {
  const name = node.label && node.label !== node.id ? node.label : node.id;
  return node.classes.length ? `${name}\n${node.classes.join(", ")}` : name;
}

// A node's size from its text (10 px font): Cytoscape measures nothing itself.
function size(text) {
  const lines = text.split("\n");
  return { w: Math.max(...lines.map((l) => l.length)) * 6 + 18, h: lines.length * 13 + 14 };
}

// ------------------------------------------------------------------ which model, and what it lacks
function models(snap) {
  const robot = snap.models[snap.robot] || { nodes: [], edges: [], classes: {}, statements: [] };
  const chosen = snap.models[view.model] || robot;
  return { robot, chosen, perspective: chosen !== robot };
}

function marks(perspective, inChosen, inRobot, key) {
  if (!perspective) return [];
  if (!inChosen.has(key)) return ["unknown"];
  return inRobot.has(key) ? [] : ["only"];
}

// The union of the robot's model and the chosen one, each element marked by what the chosen model lacks.
function elements(snap) {
  const { robot, chosen, perspective } = models(snap);
  const out = new Map();
  const nodeIds = (m) => new Set(m.nodes.map((n) => n.id));
  const edgeIds = (m) => new Set(m.edges.map((e) => `${e.source}|${e.predicate}|${e.target}`));
  const [chosenNodes, robotNodes, chosenEdges, robotEdges] = [nodeIds(chosen), nodeIds(robot), edgeIds(chosen), edgeIds(robot)];
  for (const node of [...chosen.nodes, ...robot.nodes]) {
    if (out.has(node.id)) continue;
    const classes = [node.kind, ...marks(perspective, chosenNodes, robotNodes, node.id)];
    if (snap.active[node.id] !== undefined) classes.push("active");
    const text = display(node);
    out.set(node.id, { group: "nodes", data: { id: node.id, display: text, ...size(text), heat: 1, classes: node.classes },
                       classes });
  }
  for (const edge of [...chosen.edges, ...robot.edges]) {
    const id = `${edge.source}|${edge.predicate}|${edge.target}`;
    if (out.has(id) || !out.has(edge.source) || !out.has(edge.target)) continue;
    out.set(id, { group: "edges", data: { id, source: edge.source, target: edge.target, predicate: edge.predicate },
                  classes: [edge.family, ...marks(perspective, chosenEdges, robotEdges, id)] });
  }
  return out;
}

// ------------------------------------------------------------------ the graph
function drawGraph(snap) {
  const cy = view.cy;
  const wanted = elements(snap);
  const empty = cy.nodes().length === 0;
  let moved = false;
  cy.batch(() => {
    cy.elements().forEach((el) => { if (!wanted.has(el.id())) { el.remove(); moved = true; } });
    for (const [id, el] of wanted) {
      const existing = cy.getElementById(id);
      if (existing.nonempty()) {
        if (el.group === "nodes") {
          for (const key of ["display", "w", "h", "classes"]) existing.data(key, el.data[key]);
        }
        existing.classes(el.classes);
        continue;
      }
      if (el.group === "nodes") {
        const first = cy.nodes().first();
        const at = first.nonempty() ? first.position() : { x: 0, y: 0 };
        el.position = { x: at.x + Math.random() * 80 - 40, y: at.y + Math.random() * 80 - 40 };
      }
      cy.add(el);
      moved = true;
    }
  });
  if (moved) cy.layout({ name: "cose", animate: false, randomize: empty, fit: true, padding: 30,
                         nodeRepulsion: () => 9000, idealEdgeLength: () => 90 }).run();
  fade();
}

// Active concepts glow, less and less as the end of their lifespan nears; the next snapshot removes them.
function fade() {
  const snap = view.snapshot;
  if (!snap) return;
  const now = Date.now() / 1000 - view.offset;
  const list = $("active");
  list.replaceChildren();
  for (const [id, since] of Object.entries(snap.active)) {
    const left = Math.max(0, since + snap.active_lifespan - now);
    const node = view.cy.getElementById(id);
    if (node.nonempty()) node.data("heat", Math.max(0.15, left / snap.active_lifespan));
    const li = document.createElement("li");
    li.dataset.id = id;
    li.textContent = `${node.nonempty() ? node.data("display").split("\n")[0] : id} · ${Math.ceil(left)} s`;
    list.appendChild(li);
  }
  $("none-active").hidden = list.children.length > 0;
}

// ------------------------------------------------------------------ the class tree
function drawClasses(model) {
  const tree = model.classes;
  const children = {};
  const roots = [];
  for (const [cls, parents] of Object.entries(tree)) {
    const known = parents.filter((p) => p in tree);
    if (!known.length) roots.push(cls);
    for (const p of known) (children[p] = children[p] || []).push(cls);
  }
  const direct = {};
  for (const node of model.nodes) for (const cls of node.classes) (direct[cls] = direct[cls] || []).push(node);
  const members = {};
  const under = (cls) => {
    if (!members[cls]) {
      members[cls] = new Set((direct[cls] || []).map((n) => n.id));
      for (const child of children[cls] || []) for (const id of under(child)) members[cls].add(id);
    }
    return members[cls];
  };
  const branch = (cls, depth) => {
    const li = document.createElement("li");
    const name = document.createElement("span");
    name.textContent = cls;
    name.dataset.class = cls;
    name.addEventListener("click", () => pick(under(cls)));
    const count = document.createElement("span");
    count.className = "count";
    const own = (direct[cls] || []).map((n) => n.label || n.id);
    count.textContent = ` ${under(cls).size}${own.length ? ": " + own.join(", ") : ""}`;
    li.append(name, count);
    const kids = (children[cls] || []).sort();
    if (kids.length && depth < 12) {
      const ul = document.createElement("ul");
      for (const kid of kids) ul.appendChild(branch(kid, depth + 1));
      li.appendChild(ul);
    }
    return li;
  };
  const top = document.createElement("ul");
  for (const root of roots.sort()) top.appendChild(branch(root, 0));
  $("classes").replaceChildren(top);
}

function pick(ids) {
  view.cy.nodes().removeClass("picked");
  view.cy.nodes().filter((n) => ids.has(n.id())).addClass("picked");
}

// ------------------------------------------------------------------ the statement table
function drawStatements() {
  const snap = view.snapshot;
  if (!snap) return;
  const { robot, chosen, perspective } = models(snap);
  const have = new Set(chosen.statements);
  const base = new Set(robot.statements);
  const rows = chosen.statements.map((s) => [s, perspective && !base.has(s) ? "only" : ""]);
  if (perspective) for (const s of robot.statements) if (!have.has(s)) rows.push([s, "unknown"]);
  rows.sort((a, b) => (a[0] < b[0] ? -1 : a[0] > b[0] ? 1 : 0));
  const words = $("filter").value.toLowerCase().split(/\s+/).filter(Boolean);
  const shown = rows.filter(([s]) => words.every((w) => s.toLowerCase().includes(w)));
  const body = document.createElement("tbody");
  for (const [statement, cls] of shown.slice(0, MAX_ROWS)) {
    const tr = document.createElement("tr");
    tr.className = cls;
    const td = document.createElement("td");
    td.textContent = statement;
    tr.appendChild(td);
    body.appendChild(tr);
  }
  $("statements").replaceChildren(body);
  const cut = shown.length > MAX_ROWS ? `, the first ${MAX_ROWS} shown: refine the filter` : "";
  $("count").textContent = `(${shown.length} of ${rows.length}${cut})`;
}

// ------------------------------------------------------------------ the model selector
function drawSelector(snap) {
  const select = $("model");
  const ids = Object.keys(snap.models);
  if (!ids.includes(view.model)) view.model = snap.robot;
  const robotNodes = new Map((snap.models[snap.robot] || { nodes: [] }).nodes.map((n) => [n.id, n]));
  const text = (id) => {
    const node = robotNodes.get(id);
    const name = node && node.label !== id ? `${node.label} (${id})` : id;
    return id === snap.robot ? `${name}, the robot` : name;
  };
  const current = [...select.options].map((o) => o.value).join(" ");
  if (current !== ids.join(" ")) {
    select.replaceChildren(...ids.map((id) => new Option(text(id), id)));
  }
  select.value = view.model;
}

function draw() {
  const snap = view.snapshot;
  drawSelector(snap);
  drawGraph(snap);
  drawClasses(models(snap).chosen);
  drawStatements();
  $("truncated").hidden = !models(snap).chosen.truncated;
}

view.select = (model) => {
  view.model = model;
  const url = new URL(location.href);
  url.searchParams.set("model", model);
  history.replaceState(null, "", url);
  if (view.snapshot) draw();
};

// ------------------------------------------------------------------ live updates
function connect() {
  const events = new EventSource(withToken("v1/kb/view/events"));
  events.addEventListener("open", () => { $("status").textContent = "live"; });
  events.addEventListener("error", () => { $("status").textContent = "reconnecting…"; });
  events.addEventListener("snapshot", (event) => {
    const snap = JSON.parse(event.data);
    view.offset = Date.now() / 1000 - snap.time;
    view.snapshot = snap;
    view.version = snap.version;
    draw();
    const n = Object.keys(snap.models).length;
    $("status").textContent = `live · snapshot ${snap.version} · ${n} model${n > 1 ? "s" : ""}`;
  });
}

view.cy = cytoscape({ container: $("graph"), style: STYLE, minZoom: 0.2, maxZoom: 3 });
$("model").addEventListener("change", (event) => view.select(event.target.value));
let typing = null;
$("filter").addEventListener("input", () => { clearTimeout(typing); typing = setTimeout(drawStatements, 150); });
$("chat-link").href = withToken("./");
setInterval(fade, 250);
connect();
