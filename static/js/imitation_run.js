// A behavioral-cloning or DAgger page: the environment, map, seed and the lab's parameters from
// the URL, one run on the server per start, a chart per group of the scalars the job declares
// (against its epochs or rounds), and its gridworld view (the learner's policy, states framed).
import { readState, writeState, bindFields } from '/static/js/url_state.js';
import { createRunSession, showStarted } from '/static/js/run_session.js';
import { createChart } from '/static/js/charts.js';
import { createControl } from '/static/js/sliders.js';
import { createGridView } from '/static/js/grid_view.js';
import { downloadBundle } from '/static/js/export.js';

const $ = (id) => document.getElementById(id);

// `lab` hooks: `defaults` (more URL keys), `body(state)` (more of the run request),
// `onSetup(state)` (the form changed), `onStart()`, `onReport(report, progress)`,
// `onEnd(report)` (the last report of a finished run); optionally `schema(state)` (other
// parameters than the run's) and `startsItself(state)` with `start(params)` (the start button
// begins something else than a run), `onOutline(job)` (what the run's job declares, as it
// starts), `onView(event)` (the page draws the job's views itself) and `gridworldOnly`.
export function createImitationLab(lab) {
  const root = $('imitation-lab');
  const schemas = JSON.parse(root.dataset.schemas);
  const maps = JSON.parse(root.dataset.maps);
  const state = readState({ env: 'gridworld', map: root.dataset.defaultMap, seed: '0', ...lab.defaults });
  if (lab.gridworldOnly) {
    state.env = 'gridworld';
    $('env').closest('label').hidden = true;
  }
  const session = createRunSession();
  let run = null;
  let charts = [];
  let view = null;
  let last = null;

  const schema = () => lab.schema?.(state) ?? schemas[state.env];
  const params = () => Object.fromEntries(schema().map((spec) => [spec.name, state[spec.name] !== undefined ? +state[spec.name] : spec.default]));

  function setStatus(text, isError = false) {
    $('status').textContent = text;
    $('status').classList.toggle('error', isError);
  }

  function onParam(name, value) {
    state[name] = value;
    writeState(state);
    const said = session.changeParam(run?.id, schema().find((s) => s.name === name), value);
    if (said) setStatus(said);
  }

  function buildView() {
    const canvas = $('env-view');
    view?.destroy();
    view = null;
    // A page that draws the job's views itself has no use for the single run view.
    canvas.hidden = state.env !== 'gridworld' || !!lab.onView;
    if (canvas.hidden) return;
    const rows = maps[state.map];
    canvas.height = Math.round(canvas.width * rows.length / rows[0].length);
    view = createGridView(canvas, { rows });
    view.showValues({ values: null, policy: null });
  }

  // One chart per scalar group the job declared, its series in declaration order.
  function buildCharts(outline) {
    const groups = new Map();
    for (const scalar of outline.scalars) {
      if (!groups.has(scalar.group)) groups.set(scalar.group, []);
      groups.get(scalar.group).push(scalar);
    }
    $('charts').replaceChildren();
    charts = [...groups].map(([group, scalars]) => ({
      chart: createChart($('charts'), group, scalars.map((s) => s.label), outline.progress),
      names: scalars.map((s) => s.name),
    }));
  }

  const handlers = {
    hello(event) {
      buildCharts(event.job);
      lab.onOutline?.(event.job);
      setStatus(`run ${event.run.id}: ${event.run.state}`);
    },
    metrics(event) {
      for (const { chart, names } of charts) chart.push(event.progress, names.map((n) => event.scalars[n]));
      last = event.report;
      root.dataset.updates = String(event.index);
      lab.onReport?.(event.report, event.progress);
    },
    view(event) {
      if (lab.onView) lab.onView(event);
      else if (view && event.view.kind === 'grid') view.showValues(event.view);
    },
    param(event) { setStatus(`${event.name} set to ${event.value} after ${event.update}`); },
    error(event) { setStatus(event.message, true); },
    state(event) {
      setStatus(event.message ? `${event.state}: ${event.message}` : event.state, event.state === 'failed');
      const over = ['stopped', 'finished', 'failed'].includes(event.state);
      $('stop').disabled = over;
      if (event.state === 'finished' && last) {
        lab.onEnd?.(last);
        root.dataset.finished = run ? run.id : '';
      }
    },
  };

  async function start() {
    stop();
    if (lab.startsItself?.(state)) {
      lab.start(params());
      return;
    }
    lab.onStart?.();
    buildView();
    last = null;
    $('summary').replaceChildren();
    $('details').replaceChildren();
    delete root.dataset.finished;
    try {
      const body = { env: state.env, algo: root.dataset.lab, seed: +state.seed, params: params(), ...lab.body(state) };
      if (state.env === 'gridworld') body.map = state.map;
      const created = await session.start(body, handlers);
      run = { id: created.id };
      $('stop').disabled = false;
      showStarted(root, created);
    } catch (error) {
      setStatus(error.message, true);
    }
  }

  // A page runs one run at a time.
  function stop() {
    session.stopAll();
    run = null;
  }

  function loadForm() {
    $('env').value = state.env;
    $('seed').value = state.seed;
    $('map').replaceChildren(...Object.keys(maps).map((name) => new Option(name, name)));
    $('map').value = state.map;
    $('map-field').hidden = state.env !== 'gridworld';
    $('sliders').replaceChildren();
    const values = params();
    for (const spec of schema()) createControl($('sliders'), spec, values[spec.name], onParam);
    buildView();
    lab.onSetup?.(state);
  }

  bindFields(['env', 'map', 'seed'], state, loadForm);
  $('start').addEventListener('click', start);
  $('stop').addEventListener('click', stop);
  $('export').addEventListener('click', () => {
    if (root.dataset.run) downloadBundle([root.dataset.run], $('charts')).catch((error) => setStatus(error.message, true));
  });
  $('train-delay').addEventListener('change', () => { if (run) session.control(run.id, 'train_delay_ms', +$('train-delay').value); });

  loadForm();
  writeState(state);
  return {
    state,
    rows: () => maps[state.map],
    save: () => writeState(state),
    // The form again, after the page changed `state` itself.
    refresh: loadForm,
  };
}

// A line of the page's summary: a label and its number, the number in a span tests can read.
export function summaryLine(label, value, key) {
  const line = document.createElement('p');
  const number = document.createElement('span');
  number.className = 'number';
  number.dataset.key = key;
  number.textContent = typeof value === 'number' ? String(+value.toPrecision(4)) : String(value);
  line.append(`${label}: `, number);
  $('summary').append(line);
}

// The table under the charts: a header row and one row per entry.
export function fillTable(headers, rows) {
  const table = $('details');
  const head = document.createElement('tr');
  head.append(...headers.map((h) => Object.assign(document.createElement('th'), { textContent: h })));
  table.replaceChildren(head, ...rows.map((cells) => {
    const row = document.createElement('tr');
    row.append(...cells.map((c) => Object.assign(document.createElement('td'), { textContent: typeof c === 'number' ? String(+c.toPrecision(4)) : String(c) })));
    return row;
  }));
}
