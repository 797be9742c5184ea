// Importance sampling over horizons: the trajectory weight prod_t pi'(a_t|s_t) / pi(a_t|s_t)
// sampled under pi, its exact mean (1) and variance, the effective sample size, the share of the
// top 1% of samples, PPO's single-step ratio beside it, and J(pi') estimated three ways.
import { createTheoryLab } from '/static/js/theory_lab.js';
import { createXYChart } from '/static/js/charts.js';
import { createGridView } from '/static/js/grid_view.js';
import { renderTex, tex } from '/static/js/equation.js';

const root = document.getElementById('theory-lab');
const part = (name) => root.querySelector(`.${name}`);
const charts = part('charts');
const variance = createXYChart(charts, 'log variance of the weight', 'horizon T',
  ['trajectory (sampled)', 'trajectory (exact)', 'single step (sampled)']);
const mean = createXYChart(charts, 'mean of the weight', 'horizon T', ['trajectory', 'single step']);
const ess = createXYChart(charts, 'effective sample size', 'horizon T', ['trajectory', 'single step']);
const top = createXYChart(charts, 'share of the weight in the top 1%', 'horizon T', ['trajectory', 'single step']);
const estimates = createXYChart(charts, "T-step return of pi'", 'horizon T',
  ['exact', 'trajectory IS', 'per-decision IS']);
const spread = createXYChart(charts, 'standard error of the estimates', 'horizon T',
  ['trajectory IS', 'per-decision IS']);
let view = null;
let shownRows = null;

createTheoryLab(root, (result, { params, rows }) => {
  const h = result.horizons;
  const xs = h.map((r) => r.horizon);
  const of = (field, stat) => h.map((r) => r[field][stat]);
  variance.set(xs, [of('trajectory', 'log_variance'), h.map((r) => (r.exact_variance > 0 ? Math.log(r.exact_variance) : null)), of('single_step', 'log_variance')]);
  mean.set(xs, [of('trajectory', 'mean'), of('single_step', 'mean')]);
  ess.set(xs, [of('trajectory', 'effective_sample_size'), of('single_step', 'effective_sample_size')]);
  top.set(xs, [of('trajectory', 'top_percent_share'), of('single_step', 'top_percent_share')]);
  estimates.set(xs, [h.map((r) => r.exact_return), of('trajectory_estimate', 'mean'), of('per_decision_estimate', 'mean')]);
  spread.set(xs, [of('trajectory_estimate', 'standard_error'), of('per_decision_estimate', 'standard_error')]);
  if (rows !== shownRows) {
    const canvas = Object.assign(document.createElement('canvas'), { width: 520, height: 320 });
    part('map-view').replaceChildren(canvas);
    view = createGridView(canvas, { rows });
    shownRows = rows;
  }
  view.showValues({ values: null, policy: result.target_policy });
  const last = h[h.length - 1];
  renderTex(part('equation'), String.raw`\begin{gathered}w_{${last.horizon}} = \prod_{t=0}^{${last.horizon - 1}} \frac{\pi'(a_t \mid s_t)}{\pi(a_t \mid s_t)},\quad \pi' = (1 - ${params.mix})\,\pi + ${params.mix}\,\pi^* \\ `
    + String.raw`\mathbb{E}_\pi[w] = 1,\ \ \widehat{\mathbb{E}}[w] = ${tex(last.trajectory.mean)},\ \ \mathrm{Var}[w] = ${tex(last.exact_variance)},\ \ `
    + String.raw`\overline{D}_{\mathrm{KL}}(\pi' \,\|\, \pi) = ${tex(result.mean_kl)}\end{gathered}`);
});
