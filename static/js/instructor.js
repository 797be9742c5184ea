// The instructor's page: every session's runs with stop and show-to-class buttons, and the
// class in one chart (each run's parameter against its last mean return).
import { createXYChart } from '/static/js/charts.js';
import { postJson } from '/static/js/ws_client.js';
import { describeRun, everyFewSeconds, shownRun } from '/static/js/shown_run.js';

const $ = (id) => document.getElementById(id);
const HEADERS = ['student', 'algorithm', 'environment', 'state', 'updates', 'last mean return', ''];
const OVER = ['finished', 'stopped', 'failed'];

async function act(url, body, done) {
  try {
    await postJson(url, body);
    $('status').textContent = done;
    await refresh();
  } catch (error) {
    $('status').textContent = String(error);
  }
}

function button(text, onClick, disabled = false) {
  const b = Object.assign(document.createElement('button'), { type: 'button', textContent: text, disabled });
  b.addEventListener('click', onClick);
  return b;
}

// A run's row, made once and filled in place at every refresh, so that a click between two
// refreshes lands on the button it was aimed at.
function runRow(id) {
  const row = document.createElement('tr');
  row.dataset.run = id;
  row.append(...HEADERS.slice(1).map(() => document.createElement('td')));
  row.show = button('show to the class', () => (row.dataset.showing === '1'
    ? act('/api/instructor/show', { run: null }, 'nothing is shown to the class')
    : act('/api/instructor/show', { run: id }, `showing ${id} to the class`)));
  row.end = button('end run', () => act(`/api/instructor/runs/${id}/stop`, {}, `ended ${id}`));
  const actions = document.createElement('td');
  actions.append(row.show, row.end);
  row.append(actions);
  return row;
}

function fillRunRow(row, run, shownId) {
  const mean = typeof run.mean_return === 'number' ? String(+run.mean_return.toPrecision(4)) : '';
  const texts = [run.student ?? '(no name)', run.algo, run.env, run.state, run.updates, mean];
  texts.forEach((text, i) => { row.cells[i].textContent = String(text); });
  const showing = run.id === shownId;
  row.dataset.showing = showing ? '1' : '0';
  row.show.textContent = showing ? 'stop showing' : 'show to the class';
  row.end.disabled = OVER.includes(run.state);
}

// The class's runs, oldest first: new ones are appended and gone ones removed; the rest stay.
function fillRuns(shownId) {
  const table = $('class-runs');
  if (!table.rows.length) {
    const head = document.createElement('tr');
    head.append(...HEADERS.map((h) => Object.assign(document.createElement('th'), { textContent: h })));
    table.append(head);
  }
  const rows = new Map([...table.querySelectorAll('tr[data-run]')].map((row) => [row.dataset.run, row]));
  for (const [id, row] of rows) if (!runs.some((run) => run.id === id)) row.remove();
  for (const run of runs) {
    const row = rows.get(run.id) ?? table.appendChild(runRow(run.id));
    fillRunRow(row, run, shownId);
  }
}

function fillSelect(select, options) {
  const kept = select.value;
  select.replaceChildren(...options.map((o) => Object.assign(document.createElement('option'), { value: o, textContent: o })));
  if (options.includes(kept)) select.value = kept;
}

// The points of the aggregate chart: one per run of the chosen algorithm with both numbers.
function aggregatePoints(runs, algo, param) {
  return runs
    .filter((r) => r.algo === algo && typeof r.params[param] === 'number' && typeof r.mean_return === 'number')
    .map((r) => [r.params[param], r.mean_return])
    .sort((a, b) => a[0] - b[0]);
}

let runs = [];
let drawn = '';

function drawAggregate() {
  const [algo, param] = [$('aggregate-algo').value, $('aggregate-param').value];
  const points = aggregatePoints(runs, algo, param);
  // Redrawn only when a point changed, so the chart stays still between refreshes.
  const key = JSON.stringify([algo, param, points]);
  if (key === drawn) return;
  drawn = key;
  $('aggregate').replaceChildren();
  if (!param) return;
  const chart = createXYChart($('aggregate'), `last mean return against ${param} (${algo})`, param, ['last mean return'], { points: true });
  chart.set(points.map((p) => p[0]), [points.map((p) => p[1])]);
}

// The parameter the runs differ in most (the most distinct values), the first name on a tie.
function mostVaried(runsOfAlgo, names) {
  const distinct = (name) => new Set(runsOfAlgo.map((r) => r.params[name])).size;
  return names.reduce((best, name) => (distinct(name) > distinct(best) ? name : best), names[0]);
}

// Until the instructor picks a parameter, the chart follows the one the class's runs vary.
let paramPicked = false;

function offerAggregates() {
  fillSelect($('aggregate-algo'), [...new Set(runs.map((r) => r.algo))]);
  const ofAlgo = runs.filter((r) => r.algo === $('aggregate-algo').value);
  const numeric = ofAlgo.flatMap((r) => Object.entries(r.params).filter(([, v]) => typeof v === 'number').map(([k]) => k));
  const names = [...new Set(numeric)].sort();
  fillSelect($('aggregate-param'), names);
  if (!paramPicked && names.length) $('aggregate-param').value = mostVaried(ofAlgo, names);
}

async function refresh() {
  const [listed, shown] = await Promise.all([fetch('/api/instructor/runs').then((r) => r.json()), shownRun()]);
  runs = listed.runs;
  $('showing').textContent = shown ? `Showing the class ${describeRun(shown)}.` : 'Nothing is shown to the class.';
  fillRuns(shown?.id);
  offerAggregates();
  drawAggregate();
  await listShared();
  await listHoldings();
}

// The shared demonstrations, each with a box; the ticks survive a refresh.
async function listShared() {
  const { demonstrations } = await (await fetch('/api/instructor/demonstrations')).json();
  const ticked = new Set([...document.querySelectorAll('#shared-demonstrations input:checked')].map((box) => box.value));
  const head = document.createElement('tr');
  head.append(...['', 'student', 'name', 'environment', 'map', 'steps', 'return'].map((h) => Object.assign(document.createElement('th'), { textContent: h })));
  const rows = demonstrations.map((d) => {
    const row = document.createElement('tr');
    const box = Object.assign(document.createElement('input'), { type: 'checkbox', value: String(d.id), checked: ticked.has(String(d.id)) });
    const texts = [d.student ?? '(no name)', d.name, d.env, d.map_name ?? '', d.steps, +d.episode_return.toFixed(3)];
    row.append(...[box, ...texts].map((content) => {
      const cell = document.createElement('td');
      cell.append(typeof content === 'object' ? content : String(content));
      return cell;
    }));
    return row;
  });
  $('shared-demonstrations').replaceChildren(head, ...rows);
}

const HOLDINGS = [
  ['student', (h) => h.display_name ?? '(no name)'],
  ['runs in memory', (h) => h.runs_in_memory],
  ['recordings', (h) => h.recordings],
  ['recorded MiB', (h) => +(h.recording_bytes / 2 ** 20).toFixed(1)],
  ['demonstrations', (h) => h.demonstrations],
  ['shared', (h) => h.shared_demonstrations],
  ['maps', (h) => h.maps],
  ['presets', (h) => h.presets],
];

async function listHoldings() {
  const { sessions } = await (await fetch('/api/instructor/sessions')).json();
  const head = document.createElement('tr');
  head.append(...HOLDINGS.map(([h]) => Object.assign(document.createElement('th'), { textContent: h })));
  const rows = sessions.map((held) => {
    const row = document.createElement('tr');
    row.append(...HOLDINGS.map(([, value]) => Object.assign(document.createElement('td'), { textContent: String(value(held)) })));
    return row;
  });
  $('holdings').replaceChildren(head, ...rows);
}

function classRun(algo) {
  const ids = [...document.querySelectorAll('#shared-demonstrations input:checked')].map((box) => Number(box.value));
  act('/api/instructor/class-run', { algo, demonstrations: ids }, `the class's ${algo} run is shown to the class`);
}

$('class-bc').addEventListener('click', () => classRun('bc'));
$('class-irl').addEventListener('click', () => classRun('irl'));
$('aggregate-algo').addEventListener('change', () => { offerAggregates(); drawAggregate(); });
$('aggregate-param').addEventListener('change', () => {
  paramPicked = true;
  drawAggregate();
});
everyFewSeconds(refresh);
