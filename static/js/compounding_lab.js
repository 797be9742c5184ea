// The compounding-error experiment (Ross, Gordon and Bagnell 2011), exactly on a map: each
// clone's expected mistakes over T steps on its own state distribution, beside epsilon T and
// epsilon T^2 (epsilon: behavioral cloning's error on the expert's states), the mistakes over
// each clone's own epsilon T, the cost gap to the expert, the fitted exponents and their window,
// and the two clones' policies.
import { createTheoryLab } from '/static/js/theory_lab.js';
import { createXYChart } from '/static/js/charts.js';
import { createMapPanel } from '/static/js/grid_view.js';
import { renderTex, tex } from '/static/js/equation.js';

const root = document.getElementById('theory-lab');
const part = (name) => root.querySelector(`.${name}`);
const charts = part('charts');
const mistakes = createXYChart(charts, 'expected mistakes in T steps', 'horizon T',
  ['behavioral cloning', 'DAgger', 'epsilon T', 'epsilon T^2'], { logX: true, logY: true });
const ratio = createXYChart(charts, 'mistakes / (epsilon T): flat is linear growth', 'horizon T',
  ['behavioral cloning', 'DAgger'], { logX: true });
const gap = createXYChart(charts, 'cost gap to the expert over T steps', 'horizon T',
  ['behavioral cloning', 'DAgger'], { logX: true });
const bcMap = createMapPanel(part('map-view'), "behavioral cloning's policy");
const daggerMap = createMapPanel(part('map-view'), "DAgger's policy");

// A log axis cannot show 0 mistakes.
const positive = (values) => values.map((v) => (v > 0 ? v : null));

createTheoryLab(root, (result, { rows }) => {
  const { bc, dagger } = result;
  const xs = bc.horizons.map((p) => p.horizon);
  const column = (of, field) => of.horizons.map((p) => p[field]);
  mistakes.set(xs, [column(bc, 'mistakes'), column(dagger, 'mistakes'), column(bc, 'linear'), column(bc, 'quadratic')].map(positive));
  // Each clone's mistakes over its own epsilon T.
  const overLinear = (of) => of.horizons.map((p) => (p.linear > 0 ? p.mistakes / p.linear : null));
  ratio.set(xs, [overLinear(bc), overLinear(dagger)]);
  gap.set(xs, [column(bc, 'cost_gap'), column(dagger, 'cost_gap')]);
  bcMap.show(rows, { values: null, policy: result.bc_policy });
  daggerMap.show(rows, { values: null, policy: result.dagger_policy });
  const longest = xs[xs.length - 1];
  const last = (of) => of.horizons[of.horizons.length - 1].mistakes;
  renderTex(part('equation'), String.raw`\begin{gathered}\text{${result.labels} expert labels each:}\quad `
    + String.raw`\epsilon_{\mathrm{BC}} = ${tex(bc.epsilon)},\ \ \epsilon_{\mathrm{DAgger}} = ${tex(dagger.epsilon)} \\ `
    + String.raw`\text{mistakes in } T = ${longest} \text{ steps:}\ \ \mathrm{BC}\ ${tex(last(bc))} \propto T^{${tex(bc.exponent)}},\ \ `
    + String.raw`\mathrm{DAgger}\ ${tex(last(dagger))} \propto T^{${tex(dagger.exponent)}} \\ `
    + String.raw`\text{exponents fitted on } ${bc.fit_from} \le T \le ${longest}\end{gathered}`);
});
