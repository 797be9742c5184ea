// The clipped objective: L^CLIP(r) = min(r A, clip(r, 1 - eps, 1 + eps) A) beside r A for
// A = +1 and A = -1, the ratios where its gradient is zero shaded, and the ratios real PPO-Clip
// updates on CartPole left behind, with the band 1 +- eps.
import { createTheoryLab } from '/static/js/theory_lab.js';
import { createXYChart } from '/static/js/charts.js';
import { OKABE_ITO } from '/static/js/colormap.js';
import { renderTex, tex } from '/static/js/equation.js';

const root = document.getElementById('theory-lab');
const part = (name) => root.querySelector(`.${name}`);
const charts = part('charts');
const shades = { positive: [], negative: [], band: [] };
const shade = (name) => ({ colour: `${OKABE_ITO.orange}44`, ranges: () => shades[name] });
const curves = {
  positive: createXYChart(charts, 'A > 0: objective against the ratio', 'ratio r', ['L^CLIP', 'r A'], { shade: shade('positive') }),
  negative: createXYChart(charts, 'A < 0: objective against the ratio', 'ratio r', ['L^CLIP', 'r A'], { shade: shade('negative') }),
};
const histograms = [
  createXYChart(charts, 'ratios after the first update', 'ratio r', ['samples'], { bars: true, shade: { colour: `${OKABE_ITO.green}33`, ranges: () => shades.band } }),
  createXYChart(charts, 'ratios after the last update', 'ratio r', ['samples'], { bars: true, shade: { colour: `${OKABE_ITO.green}33`, ranges: () => shades.band } }),
];

// The ratio ranges where the curve is flat (zero gradient), from consecutive flat points.
function flatRanges(points) {
  const ranges = [];
  points.forEach((p, i) => {
    if (p.flat && i + 1 < points.length && points[i + 1].flat) ranges.push([p.ratio, points[i + 1].ratio]);
  });
  return ranges;
}

createTheoryLab(root, (result) => {
  const eps = result.clip_eps;
  shades.band = [[1 - eps, 1 + eps]];
  for (const sign of ['positive', 'negative']) {
    const points = result.curves[sign];
    shades[sign] = flatRanges(points);
    curves[sign].set(points.map((p) => p.ratio), [points.map((p) => p.clipped), points.map((p) => p.unclipped)]);
  }
  histograms.forEach((chart, i) => {
    const entry = result.ratios[i];
    chart.element.hidden = !entry;
    if (!entry) return;
    const { edges, counts, inside_band: inside } = entry.histogram;
    chart.set(edges.slice(0, -1).map((e, j) => (e + edges[j + 1]) / 2), [counts]);
    chart.element.querySelector('h3').textContent = `ratios after update ${entry.update}: ${tex(100 * inside)}% inside 1 ± ${eps}`;
  });
  renderTex(part('equation'), String.raw`L^{\mathrm{CLIP}}(r) = \min\left(r A,\ \mathrm{clip}(r,\ ${tex(1 - eps)},\ ${tex(1 + eps)})\,A\right),\quad `
    + String.raw`\frac{\partial L^{\mathrm{CLIP}}}{\partial r} = 0\ \text{for}\ r > ${tex(1 + eps)}\ (A > 0)\ \text{and}\ r < ${tex(1 - eps)}\ (A < 0)`);
});
