// The chat page of `dialogs serve`: one session, a message list, clarification choices,
// and the statements the last turn changed. Plain JS over the REST API, no build step.
// Options in the URL: ?speaker=ID picks who you are; ?token=TOKEN (or #token=TOKEN) is sent as a Bearer token.
"use strict";

const $ = (id) => document.getElementById(id);
const params = new URLSearchParams(location.search);
const token = params.get("token") || new URLSearchParams(location.hash.slice(1)).get("token");
let sessionId = null;
let busy = false;

async function api(method, path, body) {
  const headers = { "Content-Type": "application/json" };
  if (token) headers["Authorization"] = "Bearer " + token;
  const response = await fetch(path, { method, headers, body: body === undefined ? undefined : JSON.stringify(body) });
  const data = response.status === 204 ? null : await response.json().catch(() => null);
  if (!response.ok) {
    const detail = data && data.detail;
    const reason = typeof detail === "string" ? detail
      : Array.isArray(detail) ? detail.map((d) => d.msg).join("; ") : response.statusText;
    const error = new Error(`${response.status}: ${reason}`);
    error.status = response.status;
    throw error;
  }
  return data;
}

function show(text, cls) {
  const li = document.createElement("li");
  li.className = cls;
  li.textContent = text;
  $("messages").appendChild(li);
  li.scrollIntoView({ block: "end" });
  return li;
}

function setStatus(text) { $("status").textContent = text; }

async function startSession() {
  const speaker = $("speaker").value.trim();
  const created = await api("POST", "v1/sessions", speaker ? { speaker } : {});
  sessionId = created.session_id;
  $("speaker").value = created.speaker;
  setStatus(`session ${sessionId} as ${created.speaker}`);
  linkKnowledgeView(created.speaker);
  show(`You are talking to the robot as ${created.speaker}.`, "note");
  if (created.warning) show(`Note: ${created.warning}.`, "note");
}

// The live KB view (/kb), from this speaker's point of view; the token goes along when the page got one.
function linkKnowledgeView(speaker) {
  const query = new URLSearchParams({ model: speaker });
  if (token) query.set("token", token);
  $("kb-link").href = `kb?${query}`;
}

function showClarification(clarification) {
  const box = $("clarification");
  const choices = $("candidates");
  choices.replaceChildren();
  if (!clarification) { box.hidden = true; return; }
  $("question").textContent = clarification.question;
  for (const candidate of clarification.candidates) {
    const button = document.createElement("button");
    button.type = "button";
    button.className = "candidate";
    button.dataset.id = candidate.id;
    button.textContent = candidate.text;
    button.addEventListener("click", () => send(candidate.text));
    choices.appendChild(button);
  }
  box.hidden = false;
}

function showChanges(reply) {
  const list = $("added");
  list.replaceChildren();
  for (const [changes, cls] of [[reply.added, "added"], [reply.removed, "removed"]]) {
    for (const [model, statements] of Object.entries(changes || {})) {
      for (const statement of statements) {
        const li = document.createElement("li");
        li.className = cls;
        li.textContent = `[${model}] ${statement}`;
        list.appendChild(li);
      }
    }
  }
  $("nothing-added").textContent = "nothing";
  $("nothing-added").hidden = list.children.length > 0;
}

async function send(text) {
  if (busy || !text.trim()) return;
  busy = true;
  $("send").disabled = true;
  show(text, "user");
  try {
    if (!sessionId) await startSession();
    let reply;
    try {
      reply = await api("POST", `v1/sessions/${sessionId}/messages`, { text });
    } catch (error) {
      if (error.status !== 404) throw error;
      show("(the session had expired: starting a new one)", "note");
      await startSession();
      reply = await api("POST", `v1/sessions/${sessionId}/messages`, { text });
    }
    show(reply.text, `robot ${reply.kind}`);
    showClarification(reply.clarification);
    showChanges(reply);
  } catch (error) {
    show(`(error ${error.message})`, "note");
  } finally {
    busy = false;
    $("send").disabled = false;
    $("input").focus();
  }
}

$("composer").addEventListener("submit", (event) => {
  event.preventDefault();
  const text = $("input").value;
  $("input").value = "";
  send(text);
});

$("restart").addEventListener("click", async () => {
  $("messages").replaceChildren();
  showClarification(null);
  try { await startSession(); } catch (error) { show(`(error ${error.message})`, "note"); }
});

$("speaker").value = params.get("speaker") || "";
startSession().catch((error) => show(`(error ${error.message})`, "note"));
