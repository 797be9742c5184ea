// Compare: two to four configurations side by side, each over a sweep of seeds, shown as the
// median and interquartile band of each metric as the runs train.
import { readState, writeState } from '/static/js/url_state.js';
import { createRunSession } from '/static/js/run_session.js';
import { createBandChart } from '/static/js/charts.js';
import { downloadBundle } from '/static/js/export.js';
import { showRerunLink } from '/static/js/rerun_link.js';

const $ = (id) => document.getElementById(id);
const METRICS = [['mean return', (r) => r.mean_return], ['approx KL', (r) => r.approx_kl], ['clip fraction', (r) => r.clip_fraction]];

let state = readState({ env: 'cartpole', algo: 'ppo-clip', seeds: '3', configs: 'clip_eps=0.1|clip_eps=0.3', total_steps: '60000' });
const session = createRunSession();
let runIds = [];

// "clip_eps=0.1, gae_lambda=0.9" -> { clip_eps: 0.1, gae_lambda: 0.9 }
function parseConfig(line) {
  return Object.fromEntries(line.split(',').map((s) => s.trim()).filter(Boolean).map((pair) => {
    const [name, value] = pair.split('=').map((s) => s.trim());
    return [name, Number(value)];
  }));
}

function load() {
  $('env').value = state.env;
  $('algo').value = state.algo;
  $('seeds').value = state.seeds;
  $('total-steps').value = state.total_steps;
  $('configs').value = state.configs.split('|').join('\n');
}

function save() {
  state = {
    env: $('env').value, algo: $('algo').value, seeds: $('seeds').value, total_steps: $('total-steps').value,
    configs: $('configs').value.split('\n').map((l) => l.trim()).filter(Boolean).join('|'),
  };
  writeState(state);
}

async function start() {
  save();
  session.stopAll();
  runIds = [];
  const lines = state.configs.split('|');
  if (lines.length < 2 || lines.length > 4) {
    $('status').textContent = 'give two to four configurations, one a line';
    $('status').classList.add('error');
    return;
  }
  $('status').classList.remove('error');
  const box = $('charts');
  box.replaceChildren();
  const charts = METRICS.map(([title, pick]) => ({ chart: createBandChart(box, title, lines), pick }));
  const seeds = Math.max(1, Math.min(8, +state.seeds));
  let started = 0;
  try {
    for (const [group, line] of lines.entries()) {
      for (let seed = 0; seed < seeds; seed += 1) {
        const params = { total_steps: +state.total_steps, ...parseConfig(line) };
        const run = await session.start({ env: state.env, algo: state.algo, seed, params, map: 'small' }, {
          metrics({ report }) {
            for (const { chart, pick } of charts) chart.push(group, seed, report.env_steps, pick(report));
          },
        });
        started += 1;
        runIds.push(run.id);
        if (runIds.length === 1) showRerunLink($('open-rerun'), run.id);
        $('export').disabled = false;
      }
    }
    $('status').textContent = `${started} runs started (${lines.length} configurations x ${seeds} seeds)`;
    $('compare-lab').dataset.runs = String(started);
  } catch (error) {
    $('status').textContent = `configuration ${started % lines.length + 1}: ${error.message}`;
    $('status').classList.add('error');
  }
}

$('start').addEventListener('click', start);
$('export').addEventListener('click', () => downloadBundle(runIds, $('charts')).catch((error) => { $('status').textContent = error.message; }));
load();
