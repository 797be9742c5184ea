// Recording demonstrations by hand: the server steps the environment (GET /api/play/ws), the
// page sends the keys, draws what comes back, and keeps or discards each finished episode.
import { openSocket, postJson } from '/static/js/ws_client.js';
import { readState, writeState } from '/static/js/url_state.js';
import { createGridView } from '/static/js/grid_view.js';
import { createCartPoleView } from '/static/js/cartpole_view.js';
import { GRID_KEYS, CARTPOLE_KEYS } from '/static/js/action_keys.js';

const root = document.getElementById('demonstrate-lab');
const maps = JSON.parse(root.dataset.maps);
const $ = (id) => document.getElementById(id);
const CARTPOLE_HZ = 50;

let state = readState({ env: 'gridworld', map: 'small', seed: '0', speed: '0.25' });
let socket = null;
let view = null;
let finished = null;
let held = null;
let lastAction = 1;
let ticker = null;

function setStatus(text, isError = false) {
  $('status').textContent = text;
  $('status').classList.toggle('error', isError);
}

function onState(event) {
  const { view: frame, steps, episode_return: total, ended } = event;
  if (frame.kind === 'agent') view.showAgent({ state: frame.state });
  else view.show({ state: frame.state, step: steps, episode: 1 });
  $('episode').textContent = `${steps} steps, return ${+total.toFixed(3)}${ended ? ': the episode is over. Keep it or discard it.' : ''}`;
  $('episode').dataset.steps = String(steps);
  finished = ended ? event.trajectory : null;
  $('keep').disabled = !ended;
  $('discard').disabled = !ended;
  if (ended) stopTicker();
}

function stopTicker() {
  clearInterval(ticker);
  ticker = null;
}

function connect() {
  writeState(state);
  if (socket) socket.close();
  stopTicker();
  if (view && view.destroy) view.destroy();
  const canvas = $('play-view');
  const gridworld = state.env === 'gridworld';
  view = gridworld ? createGridView(canvas, { rows: maps[state.map] }) : createCartPoleView(canvas);
  $('map-field').hidden = !gridworld;
  $('speed-field').hidden = gridworld;
  $('keys').textContent = gridworld ? 'Arrow keys or WASD: one step per press.' : 'Hold left or right (or A / D); press a key to start.';
  const query = new URLSearchParams({ env: state.env, seed: state.seed, ...(gridworld ? { map: state.map } : {}) });
  socket = openSocket(`/api/play/ws?${query}`, {
    state: onState,
    error: (event) => setStatus(event.error, true),
    closed: () => setStatus('the connection to the server closed'),
  });
  setStatus('');
}

// CartPole runs at 50 Hz times the chosen speed while the episode lasts.
function startTicker() {
  if (ticker || finished) return;
  ticker = setInterval(() => {
    socket.send({ type: 'step', action: held ?? lastAction });
  }, 1000 / (CARTPOLE_HZ * +state.speed));
}

document.addEventListener('keydown', (event) => {
  if (event.target.matches('input, select')) return;
  const key = event.key.length === 1 ? event.key.toLowerCase() : event.key;
  if (state.env === 'gridworld') {
    if (!(key in GRID_KEYS) || event.repeat || finished) return;
    event.preventDefault();
    socket.send({ type: 'step', action: GRID_KEYS[key] });
  } else if (key in CARTPOLE_KEYS) {
    event.preventDefault();
    held = CARTPOLE_KEYS[key];
    lastAction = held;
    startTicker();
  }
});
document.addEventListener('keyup', (event) => {
  const key = event.key.length === 1 ? event.key.toLowerCase() : event.key;
  if (CARTPOLE_KEYS[key] === held) held = null;
});

async function keep() {
  const demonstration = { ...finished, name: `${state.env === 'gridworld' ? state.map : 'cartpole'} by hand`, recorded_by: $('recorded-by').value };
  try {
    await postJson('/api/demonstrations', { env: state.env, ...(state.env === 'gridworld' ? { map: state.map } : {}), trajectories: [demonstration] });
    setStatus('saved');
    socket.send({ type: 'reset' });
    await list();
  } catch (error) {
    setStatus(error.message, true);
  }
}

// Renames a demonstration or shares it with the class; `done` says what happened.
async function change(id, body, done) {
  const response = await fetch(`/api/demonstrations/${id}`, { method: 'PATCH', headers: { 'content-type': 'application/json' }, body: JSON.stringify(body) });
  const answer = await response.json().catch(() => ({}));
  if (response.ok) setStatus(done);
  else setStatus(`${answer.field}: ${answer.error} (allowed: ${answer.allowed})`, true);
  await list();
}

const rename = (id, name) => change(id, { name }, `renamed to ${name}`);
const share = (id, shared) => change(id, { shared }, shared ? 'shared with the class' : 'no longer shared');

// The demonstrations of an imitation-library npz, which does not say where they were recorded:
// on the environment and map chosen on this page.
async function postNpz(file) {
  const where = new URLSearchParams({ env: state.env, ...(state.env === 'gridworld' ? { map: state.map } : {}) });
  const response = await fetch(`/api/demonstrations/npz?${where}`, { method: 'POST', headers: { 'content-type': 'application/octet-stream' }, body: file });
  const answer = await response.json();
  if (!response.ok) throw new Error(`${answer.field}: ${answer.error}`);
  return answer;
}

// An exported file (JSON, or an npz as the imitation library writes it) saved whole, or refused
// with the field at fault.
async function importFile(file) {
  try {
    const saved = file.name.endsWith('.npz') ? await postNpz(file) : await postJson('/api/demonstrations', JSON.parse(await file.text()));
    setStatus(`imported ${saved.saved.length}`);
    await list();
  } catch (error) {
    setStatus(`not imported: ${error.message}`, true);
  }
}

async function list() {
  const { demonstrations } = await (await fetch('/api/demonstrations')).json();
  const head = ['name', 'recorded by', 'environment', 'map', 'steps', 'return', 'saved', 'shared with the class', '', ''];
  const header = document.createElement('tr');
  header.append(...head.map((h) => Object.assign(document.createElement('th'), { textContent: h })));
  const rows = demonstrations.map((d) => {
    const row = document.createElement('tr');
    row.dataset.id = String(d.id);
    const name = Object.assign(document.createElement('input'), { value: d.name, className: 'name', maxLength: 60 });
    name.addEventListener('change', () => rename(d.id, name.value));
    const cells = [name, d.recorded_by, d.env, d.map_name ?? '', String(d.steps), String(+d.episode_return.toFixed(3)), d.saved_at];
    const shared = Object.assign(document.createElement('input'), { type: 'checkbox', checked: d.shared, className: 'shared' });
    shared.addEventListener('change', () => share(d.id, shared.checked));
    const remove = Object.assign(document.createElement('button'), { textContent: 'delete' });
    remove.addEventListener('click', async () => {
      await fetch(`/api/demonstrations/${d.id}`, { method: 'DELETE' });
      await list();
    });
    const asJson = Object.assign(document.createElement('a'), { href: `/api/demonstrations/${d.id}`, download: `demonstration-${d.id}.json`, textContent: 'JSON' });
    const asNpz = Object.assign(document.createElement('a'), { href: `/api/demonstrations/${d.id}?format=npz`, download: `demonstration-${d.id}.npz`, textContent: 'npz' });
    for (const link of [asJson, asNpz]) link.setAttribute('aria-label', `export ${d.name} as ${link.textContent}`);
    const exports = document.createElement('span');
    exports.append('export ', asJson, ' ', asNpz);
    name.setAttribute('aria-label', `name of demonstration ${d.id}`);
    shared.setAttribute('aria-label', `share ${d.name} with the class`);
    remove.setAttribute('aria-label', `delete ${d.name}`);
    row.append(...[...cells, shared, remove, exports].map((content) => {
      const cell = document.createElement('td');
      cell.append(content);
      return cell;
    }));
    return row;
  });
  $('demonstrations').replaceChildren(header, ...rows);
}

for (const name of Object.keys(maps)) $('map').append(new Option(name, name));
for (const id of ['env', 'map', 'seed', 'speed']) {
  $(id).value = state[id];
  $(id).addEventListener('change', () => { state[id] = $(id).value; connect(); });
}
$('keep').addEventListener('click', keep);
$('import').addEventListener('change', () => { if ($('import').files[0]) importFile($('import').files[0]); });
$('discard').addEventListener('click', () => { socket.send({ type: 'reset' }); setStatus('discarded'); });
connect();
list();
