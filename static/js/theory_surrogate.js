// The surrogate objective and the improvement bound: along pi_alpha = (1 - alpha) pi + alpha g,
// the true improvement J(pi_alpha) - J(pi), the surrogate L_pi(pi_alpha) and the bound
// L - C sqrt(KL), exactly; the region where the bound guarantees improvement shaded; pi_alpha on
// the map; the same three along the path toward the worst actions, where the improvement is
// negative and the bound lies below it; and, when asked for, each PPO and TRPO update checked
// against the same bound.
import { createTheoryLab } from '/static/js/theory_lab.js';
import { createXYChart } from '/static/js/charts.js';
import { OKABE_ITO } from '/static/js/colormap.js';
import { createGridView } from '/static/js/grid_view.js';
import { renderTex, tex } from '/static/js/equation.js';

const root = document.getElementById('theory-lab');
const part = (name) => root.querySelector(`.${name}`);
let guaranteed = [];
// The bound falls far below zero away from pi; the y-axis follows the improvement and the
// surrogate, so that both stay readable, and the bound leaves the chart where it is useless.
let yRange = [-1, 1];
const path = createXYChart(part('charts'), 'improvement, surrogate and bound', 'alpha',
  ['J(pi_alpha) - J(pi)', 'L_pi(pi_alpha)', 'bound L - C sqrt(KL)'],
  { logX: true, shade: { colour: `${OKABE_ITO.green}33`, ranges: () => guaranteed }, yRange: () => yRange });
const kl = createXYChart(part('charts'), 'mean KL(pi_alpha || pi)', 'alpha', ['mean KL'], { logX: true });
const worse = createXYChart(part('charts'), 'toward the worst actions: improvement and bound', 'alpha',
  ['J(pi_alpha) - J(pi)', 'L_pi(pi_alpha)', 'bound L - C sqrt(KL)'], { logX: true });
const steps = createXYChart(part('charts'), 'trainer updates', 'update',
  ['PPO-Clip improvement', 'PPO-Clip bound', 'TRPO improvement', 'TRPO bound'], { points: true });
// Which pi_alpha the map and the equation show: one of the tenths the command line prints.
const alphaLabel = document.createElement('label');
const alpha = Object.assign(document.createElement('input'), { type: 'range', min: 0, max: 10, step: 1, value: 1, id: 'alpha' });
const alphaValue = Object.assign(document.createElement('span'), { className: 'value' });
alphaLabel.append('alpha shown on the map ', alpha, ' ', alphaValue);
part('controls').append(alphaLabel);
let latest = null;

// The alpha-ranges between neighbouring points where the bound is above zero.
function guaranteedRanges(curve) {
  const ranges = [];
  curve.forEach((point, i) => {
    if (point.bound > 0 && i + 1 < curve.length) ranges.push([point.alpha, curve[i + 1].alpha]);
  });
  return ranges;
}

function showCandidate() {
  if (!latest) return;
  const { result, rows } = latest;
  const i = +alpha.value;
  const c = result.candidates[i];
  alphaValue.textContent = String(c.alpha);
  if (!latest.view) {
    part('map-view').replaceChildren();
    const canvas = Object.assign(document.createElement('canvas'), { width: 520, height: 320 });
    part('map-view').append(canvas);
    latest.view = createGridView(canvas, { rows });
  }
  latest.view.showValues({ values: result.values, policy: result.policies[i] });
  renderTex(part('equation'), String.raw`\underbrace{${tex(c.improvement)}}_{J(\pi_{${c.alpha}}) - J(\pi)} \ \ge\ `
    + String.raw`\underbrace{${tex(c.surrogate)}}_{L_\pi(\pi_{${c.alpha}})} - \underbrace{${tex(result.penalties[i])}}_{C}\sqrt{\underbrace{${tex(c.mean_kl)}}_{\overline{D}_{\mathrm{KL}}}} = ${tex(c.bound)}`);
}

function drawTrainerSteps(result) {
  const ppo = result.trainer_steps['ppo-clip'] || [];
  const trpo = result.trainer_steps.trpo || [];
  const count = Math.max(ppo.length, trpo.length);
  const xs = Array.from({ length: count }, (_, i) => i + 1);
  const column = (records, field) => xs.map((_, i) => (records[i] ? records[i][field] : null));
  steps.set(xs, [column(ppo, 'improvement'), column(ppo, 'bound'), column(trpo, 'improvement'), column(trpo, 'bound')]);
  steps.element.hidden = count === 0;
}

createTheoryLab(root, (result, { rows }) => {
  const curve = result.curve;
  guaranteed = guaranteedRanges(curve);
  const readable = curve.flatMap((p) => [p.improvement, p.surrogate]);
  const [lo, hi] = [Math.min(0, ...readable), Math.max(0, ...readable)];
  yRange = [lo - 0.5 * (hi - lo), hi + 0.1 * (hi - lo)];
  const xs = curve.map((p) => p.alpha);
  path.set(xs, [curve.map((p) => p.improvement), curve.map((p) => p.surrogate), curve.map((p) => p.bound)]);
  kl.set(xs, [curve.map((p) => p.mean_kl)]);
  const down = result.worse_curve;
  worse.set(down.map((p) => p.alpha), [down.map((p) => p.improvement), down.map((p) => p.surrogate), down.map((p) => p.bound)]);
  drawTrainerSteps(result);
  const sameMap = latest && latest.rows === rows;
  latest = { result, rows, view: sameMap ? latest.view : null };
  showCandidate();
});
alpha.addEventListener('input', showCandidate);
