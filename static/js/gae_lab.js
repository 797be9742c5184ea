// The GAE calculator: edit a short rollout, see delta_t and A_t for several lambdas at once.
// The numbers come from the engine (POST /api/gae), the same code `policylab gae` runs.
import { postJson } from '/static/js/ws_client.js';
import { readState, writeState } from '/static/js/url_state.js';
import { renderObjective } from '/static/js/equation.js';

const LAMBDAS = [0, 0.5, 0.95, 1];
const $ = (id) => document.getElementById(id);
const table = $('gae-table');

let state = readState({ gamma: '0.99', last_value: '0', rewards: '1,0,0,1,0', values: '0,0,0,0,0', ends: '.,.,T,.,.', final: '0,0,0,0,0' });
const list = (text, parse) => text.split(',').map(parse);
let steps = [];

function load() {
  const rewards = list(state.rewards, Number);
  const values = list(state.values, Number);
  const ends = list(state.ends, String);
  const finals = list(state.final, Number);
  steps = rewards.map((reward, t) => ({ reward, value: values[t] ?? 0, end: ends[t] ?? '.', final: finals[t] ?? 0 }));
  $('gamma').value = state.gamma;
  $('last-value').value = state.last_value;
}

function save() {
  state = {
    gamma: $('gamma').value, last_value: $('last-value').value,
    rewards: steps.map((s) => s.reward).join(','), values: steps.map((s) => s.value).join(','),
    ends: steps.map((s) => s.end).join(','), final: steps.map((s) => s.final).join(','),
  };
  writeState(state);
}

function rollout(lambda) {
  return {
    rewards: steps.map((s) => s.reward), values: steps.map((s) => s.value),
    terminated: steps.map((s) => s.end === 'T'), truncated: steps.map((s) => s.end === 'C'),
    final_value: steps.map((s) => s.final), last_value: +$('last-value').value,
    gamma: +$('gamma').value, lambda,
  };
}

// A cell of the table that the student edits, named by its column and step for a screen reader.
function cellInput(name, value, onChange, step = '0.1') {
  const input = document.createElement('input');
  input.setAttribute('aria-label', name);
  input.type = 'number';
  input.step = step;
  input.value = value;
  input.addEventListener('change', () => onChange(+input.value));
  return input;
}

function endSelect(step, t) {
  const select = document.createElement('select');
  select.setAttribute('aria-label', `how step ${t} ends`);
  for (const [value, text] of [['.', 'continues'], ['T', 'terminated'], ['C', 'truncated']]) select.append(new Option(text, value));
  select.value = step.end;
  select.addEventListener('change', () => { step.end = select.value; update(); });
  return select;
}

async function update() {
  save();
  renderObjective($('equation'), 'gae', { gamma: +$('gamma').value, lambda: '\\lambda' });
  try {
    const results = await Promise.all(LAMBDAS.map((lambda) => postJson('/api/gae', rollout(lambda))));
    draw(results);
    $('status').textContent = '';
    $('status').classList.remove('error');
  } catch (error) {
    $('status').textContent = error.message;
    $('status').classList.add('error');
  }
}

function draw(results) {
  const head = ['t', 'reward', 'V(s_t)', 'end', 'V(final)', 'delta_t', ...LAMBDAS.map((l) => `A_t, lambda=${l}`)];
  const header = document.createElement('tr');
  header.append(...head.map((h) => Object.assign(document.createElement('th'), { scope: 'col', textContent: h })));
  const rows = steps.map((step, t) => {
    const row = document.createElement('tr');
    const cells = [
      String(t),
      cellInput(`reward at step ${t}`, step.reward, (v) => { step.reward = v; update(); }),
      cellInput(`V(s_${t})`, step.value, (v) => { step.value = v; update(); }),
      endSelect(step, t),
      cellInput(`V(final) of step ${t}`, step.final, (v) => { step.final = v; update(); }),
      results[0].deltas[t].toFixed(3),
      ...results.map((r) => r.advantages[t].toFixed(3)),
    ];
    row.append(...cells.map((c) => {
      const td = document.createElement('td');
      td.append(c);
      return td;
    }));
    row.dataset.step = String(t);
    return row;
  });
  table.replaceChildren(header, ...rows);
}

$('gamma').addEventListener('change', update);
$('last-value').addEventListener('change', update);
$('add-step').addEventListener('click', () => { steps.push({ reward: 0, value: 0, end: '.', final: 0 }); update(); });
load();
update();
