// The PPO lab: configure a run from the URL, train it on the server, and watch it live.
import { readState, writeState, bindFields } from '/static/js/url_state.js';
import { createRunSession, showStarted } from '/static/js/run_session.js';
import { createChart } from '/static/js/charts.js';
import { createControl } from '/static/js/sliders.js';
import { createCartPoleView } from '/static/js/cartpole_view.js';
import { createGridView } from '/static/js/grid_view.js';
import { renderObjective } from '/static/js/equation.js';
import { downloadBundle } from '/static/js/export.js';

const root = document.getElementById('ppo-lab');
const schemas = JSON.parse(root.dataset.schemas);
const maps = JSON.parse(root.dataset.maps);
const $ = (id) => document.getElementById(id);

// The parameters students move, in the order the sliders show them.
const SHOWN = ['clip_eps', 'beta', 'adaptive_beta', 'd_targ', 'max_kl', 'policy_epochs', 'gae_lambda', 'gamma',
  'learning_rate', 'anneal_lr', 'anneal_clip', 'ent_coef', 'epochs', 'minibatch_size', 'num_envs', 'num_steps', 'total_steps', 'hidden_layers'];

const CHARTS = [
  ['mean return', (r) => [r.mean_return]],
  ['episode length', (r) => [r.mean_length]],
  ['KL divergence', (r) => [r.approx_kl, r.kl]],
  ['clip fraction', (r) => [r.clip_fraction]],
  ['entropy', (r) => [r.entropy]],
  ['policy loss', (r) => [r.policy_loss]],
  ['value loss', (r) => [r.value_loss]],
  ['explained variance', (r) => [r.explained_variance]],
  ['beta', (r) => [r.beta]],
];
const SERIES = { 'KL divergence': ['approx KL', 'exact KL'] };

let state = readState({ env: 'cartpole', map: 'small', algo: 'ppo-clip', seed: '0' });
const session = createRunSession();
let run = null;
let charts = [];
let controls = {};
let view = null;
let lastUpdate = 0;
let lastSteps = 0;

// The parameters of the chosen algorithm, with their defaults on the chosen environment.
function schema() { return schemas[state.env][state.algo]; }

function paramValues() {
  return Object.fromEntries(schema().map((spec) => [spec.name, state[spec.name] !== undefined ? +state[spec.name] : spec.default]));
}

function setStatus(text, isError = false) {
  $('status').textContent = text;
  $('status').classList.toggle('error', isError);
}

function buildSliders() {
  const box = $('sliders');
  box.replaceChildren();
  controls = {};
  const values = paramValues();
  for (const spec of schema().filter((s) => SHOWN.includes(s.name))) {
    controls[spec.name] = createControl(box, spec, values[spec.name], onParam);
  }
  renderObjective($('objective'), state.algo, values);
}

function onParam(name, value) {
  state[name] = value;
  writeState(state);
  const said = session.changeParam(run?.id, schema().find((s) => s.name === name), value);
  if (said) setStatus(said);
  renderObjective($('objective'), state.algo, paramValues());
}

function buildCharts() {
  const box = $('charts');
  box.replaceChildren();
  charts = CHARTS.filter(([title]) => title !== 'beta' || state.algo === 'ppo-kl')
    .map(([title, pick]) => ({ chart: createChart(box, title, SERIES[title] || [title]), pick }));
}

function buildView() {
  (view?.cartpole || view?.grid)?.destroy();
  const canvas = $('env-view');
  if (state.env === 'gridworld') {
    const rows = maps[state.map];
    canvas.height = Math.round(canvas.width * rows.length / rows[0].length);
    view = { grid: createGridView(canvas, { rows }) };
  } else {
    canvas.height = 260;
    view = { cartpole: createCartPoleView(canvas) };
  }
}

const handlers = {
  hello(event) { setStatus(`run ${event.run.id}: ${event.run.state}`); },
  metrics({ report }) {
    if (report.update <= lastUpdate) return;
    lastUpdate = report.update;
    lastSteps = report.env_steps;
    for (const { chart, pick } of charts) chart.push(report.env_steps, pick(report));
    root.dataset.updates = String(lastUpdate);
    const live = { ...paramValues(), ...(report.beta !== null ? { beta: report.beta } : {}), ...(report.clip_eps !== null ? { clip_eps: report.clip_eps } : {}) };
    renderObjective($('objective'), state.algo, live);
  },
  param(event) {
    for (const { chart } of charts) chart.mark(lastSteps, `${event.name}=${+event.value.toPrecision(3)}`);
    controls[event.name]?.set(event.value);
    setStatus(`${event.name} set to ${event.value} after update ${event.update}`);
    root.dataset.changes = String(+(root.dataset.changes || 0) + 1);
  },
  ack(event) { if (event.action !== 'set') setStatus(`${event.action}: done`); },
  error(event) { setStatus(event.message, true); },
  state(event) {
    setStatus(event.message ? `${event.state}: ${event.message}` : event.state, event.state === 'failed');
    $('pause').textContent = event.state === 'paused' ? 'resume' : 'pause';
    const over = ['stopped', 'finished', 'failed'].includes(event.state);
    $('pause').disabled = over;
    $('step').disabled = over;
  },
  frame(frame) {
    if (view.cartpole && frame.env === 'cartpole') view.cartpole.show(frame);
    if (view.grid && frame.env === 'gridworld') view.grid.showAgent(frame);
  },
  view(event) { if (view.grid && event.view.kind === 'grid') view.grid.showValues(event.view); },
};

async function start() {
  stop();
  buildCharts();
  buildView();
  lastUpdate = 0;
  const body = { env: state.env, algo: state.algo, seed: +state.seed, params: paramValues() };
  if (state.env === 'gridworld') body.map = state.map;
  try {
    const created = await session.start(body, handlers);
    run = { id: created.id };
    $('pause').disabled = false;
    $('step').disabled = false;
    showStarted(root, created);
  } catch (error) {
    setStatus(error.message, true);
  }
}

function stop() {
  if (!run) return;
  session.stop(run.id);
  run = null;
}

function control(action, value) {
  if (run) session.control(run.id, action, value);
}

function loadForm() {
  $('env').value = state.env;
  $('algo').value = state.algo;
  $('seed').value = state.seed;
  $('map').replaceChildren(...Object.keys(maps).map((name) => new Option(name, name)));
  $('map').value = state.map;
  $('map-field').hidden = state.env !== 'gridworld';
  buildSliders();
  buildCharts();
  buildView();
}

bindFields(['env', 'algo', 'map', 'seed'], state, loadForm);
$('start').addEventListener('click', start);
$('reset').addEventListener('click', start);
$('new-seed').addEventListener('click', () => {
  state.seed = String(Math.floor(Math.random() * 1e6));
  $('seed').value = state.seed;
  writeState(state);
});
$('export').addEventListener('click', () => {
  if (run) downloadBundle([run.id], $('charts')).catch((error) => setStatus(error.message, true));
});
$('pause').addEventListener('click', () => control($('pause').textContent === 'pause' ? 'pause' : 'resume'));
$('step').addEventListener('click', () => control('step'));
$('train-delay').addEventListener('change', () => control('train_delay_ms', +$('train-delay').value));
$('animation-speed').addEventListener('change', () => control('animation_speed', +$('animation-speed').value));

loadForm();
writeState(state);
