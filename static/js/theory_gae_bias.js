// GAE's bias and variance on a map: every GAE(lambda) and k-step estimate of the uniform
// policy's advantages, against the exact ones, with a value estimate V^pi + bias + noise.
import { createTheoryLab } from '/static/js/theory_lab.js';
import { createXYChart } from '/static/js/charts.js';
import { renderTex, tex } from '/static/js/equation.js';

const root = document.getElementById('gae-bias-lab');
const part = (name) => root.querySelector(`.${name}`);
const charts = part('charts');
const SERIES = ['bias^2', 'variance', 'MSE'];
const byLambda = createXYChart(charts, 'GAE(lambda): error against the exact advantage', 'lambda', SERIES);
const byK = createXYChart(charts, 'k-step estimates: error against the exact advantage', 'k', SERIES, { logX: true });

const columns = (entries) => [entries.map((e) => e.error.bias_squared), entries.map((e) => e.error.variance), entries.map((e) => e.error.mse)];

createTheoryLab(root, (result, { params }) => {
  byLambda.set(result.lambdas.map((e) => e.lambda), columns(result.lambdas));
  byK.set(result.n_steps.map((e) => e.k), columns(result.n_steps));
  const best = result.lambdas.reduce((a, b) => (b.error.mse < a.error.mse ? b : a));
  renderTex(part('equation'), String.raw`\hat V(s) = V^\pi(s) + ${params.value_bias} + ${params.value_noise}\,\xi_s,\quad `
    + String.raw`\mathrm{MSE} = \mathrm{bias}^2 + \mathrm{variance},\quad \text{least MSE at}\ \lambda = ${best.lambda}\ (${tex(best.error.mse)})`);
}, 'bias_');
