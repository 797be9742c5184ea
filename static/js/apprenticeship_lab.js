// Apprenticeship learning by projection (Abbeel and Ng 2004), exactly on a map: the margin t per
// iteration, the mixture of policies found, its feature expectations beside the
// demonstrations', and the feature-matching bound on random rewards with ||w||_inf <= 1.
import { createTheoryLab } from '/static/js/theory_lab.js';
import { createXYChart } from '/static/js/charts.js';
import { renderTex, tex } from '/static/js/equation.js';

const root = document.getElementById('theory-lab');
const part = (name) => root.querySelector(`.${name}`);
const charts = part('charts');
const margin = createXYChart(charts, 'margin t = ||mu_E - mu_bar||', 'iteration', ['t'], { logY: true });
const mixture = createXYChart(charts, 'the mixture: chance of each policy', 'policy (0: uniform)', ['lambda'], { bars: true });
const features = createXYChart(charts, 'feature expectations', 'feature', ['demonstrations', 'mixture'], { points: true });
const bound = createXYChart(charts, 'return gap on random rewards', 'random w', ['|w^T (mu_bar - mu_E)|', '||mu_bar - mu_E||_1'], { points: true });
// Row and column first: the features the page opens on (APPRENTICESHIP_OPENING in the engine).
const FEATURES = { features: [['coords', 'row and column'], ['onehot', 'one-hot'], ['celltype', 'cell type']] };

createTheoryLab(root, (result) => {
  const t = result.steps.map((s) => s.margin);
  margin.set(t.map((_, i) => i + 1), [t.map((v) => (v > 0 ? v : null))]);
  mixture.set(result.mixture.map((_, i) => i), [result.mixture]);
  features.set(result.expert_features.map((_, i) => i), [result.expert_features, result.mixture_features]);
  const gaps = [...result.bound_check].sort((a, b) => a - b);
  bound.set(gaps.map((_, i) => i + 1), [gaps, gaps.map(() => result.l1_gap)]);
  renderTex(part('equation'), String.raw`\begin{gathered}t_{${t.length}} = ${tex(t[t.length - 1])},\quad \lVert \bar\mu - \mu_E \rVert_1 = ${tex(result.l1_gap)} \\ `
    + String.raw`J(\text{mixture}) = ${tex(result.mixture_return)},\quad J(\text{demonstrations}) = ${tex(result.expert_return)}\end{gathered}`);
}, '', FEATURES);
