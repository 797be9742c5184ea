// An exact lab: sliders from the lab's schema, a map chooser when it computes on a map, and one
// POST per change (/api/theory/{lab}, /api/imitation/compounding), the same computation as the
// command line's. Only
// the answer to the latest request is drawn, so dragging a slider never shows a stale result.
import { postJson } from '/static/js/ws_client.js';
import { readState, writeState } from '/static/js/url_state.js';
import { createControl } from '/static/js/sliders.js';
import { showRecordingLink } from '/static/js/rerun_link.js';

// `root` carries data-endpoint (where it POSTs), data-schema and, for labs on a map, data-maps
// ({name: rows}) and data-default-map (the map it opens on);
// `prefix` keeps this lab's keys apart in a URL it shares with another part of the page;
// `choices` adds selects whose values go into the request as they are.
// `draw(result, { params, rows })` shows an answer.
export function createTheoryLab(root, draw, prefix = '', choices = {}) {
  const schema = JSON.parse(root.dataset.schema);
  const maps = root.dataset.maps ? JSON.parse(root.dataset.maps) : null;
  const key = (name) => prefix + name;
  const defaults = Object.fromEntries(schema.map((spec) => [key(spec.name), String(spec.default)]));
  const state = readState({ ...defaults, [key('seed')]: '0', ...(maps ? { [key('map')]: root.dataset.defaultMap } : {}) });
  const controls = root.querySelector('.theory-controls');
  const status = root.querySelector('.status');
  let latest = 0;

  const params = () => Object.fromEntries(schema.map((spec) => [spec.name, +state[key(spec.name)]]));

  async function compute() {
    writeState(state);
    const request = ++latest;
    const chosen = Object.fromEntries(Object.keys(choices).map((name) => [name, state[key(name)]]));
    const body = { params: params(), seed: +state[key('seed')], ...(maps ? { map: state[key('map')] } : {}), ...chosen };
    status.textContent = 'computing…';
    status.classList.remove('error');
    try {
      const result = await postJson(root.dataset.endpoint, body);
      if (request !== latest) return;
      draw(result, { params: body.params, rows: maps && maps[body.map] });
      status.textContent = '';
      root.dataset.request = JSON.stringify(body);
    } catch (error) {
      if (request !== latest) return;
      status.textContent = error.message;
      status.classList.add('error');
    }
  }

  function field(text, input) {
    const label = document.createElement('label');
    label.append(`${text} `, input);
    controls.append(label);
    input.addEventListener('change', () => { state[key(input.name)] = input.value; compute(); });
  }

  if (maps) {
    const select = document.createElement('select');
    select.name = 'map';
    for (const name of Object.keys(maps)) select.append(new Option(name, name));
    select.value = state[key('map')];
    field('map', select);
  }
  const seed = Object.assign(document.createElement('input'), { type: 'number', min: 0, step: 1, name: 'seed', value: state[key('seed')] });
  field('seed', seed);
  // Choices that are not numbers (a feature set): { name: [[value, text], ...] }, first the default.
  for (const [name, options] of Object.entries(choices)) {
    if (state[key(name)] === undefined) state[key(name)] = options[0][0];
    const select = document.createElement('select');
    select.name = name;
    for (const [value, text] of options) select.append(new Option(text, value));
    select.value = state[key(name)];
    field(name, select);
  }
  const sliders = document.createElement('div');
  controls.append(sliders);
  for (const spec of schema) {
    createControl(sliders, spec, +state[key(spec.name)], (name, value) => { state[key(name)] = value; compute(); });
  }
  offerRecording(root, status);
  compute();
}

// "record this": the answer on the page (its latest request) recorded for Rerun, on the labs
// whose answers are recorded, and a link to the recording.
function offerRecording(root, status) {
  const button = root.querySelector('.record-this');
  if (!button) return;
  button.addEventListener('click', async () => {
    button.disabled = true;
    status.textContent = 'recording…';
    status.classList.remove('error');
    try {
      const { recording } = await postJson(`/api/recordings/exact/${root.dataset.lab}`, JSON.parse(root.dataset.request));
      await showRecordingLink(root.querySelector('.recording-link'), recording);
      status.textContent = '';
    } catch (error) {
      status.textContent = error.message;
      status.classList.add('error');
    } finally {
      button.disabled = false;
    }
  });
}
