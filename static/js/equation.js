// The objective being maximised, written out with the live parameter values, on KaTeX.
// KaTeX ships its ES module unminified (603 KB); its minified build (273 KB) is a classic
// script, which the page loads deferred, ahead of its modules, and which defines `katex`.
const { katex } = globalThis;

const OBJECTIVES = {
  'vpg': () => String.raw`g = \hat{\mathbb{E}}_t\left[\nabla_\theta \log \pi_\theta(a_t \mid s_t)\,\hat{A}_t\right]`,
  'ppo-clip': (p) => String.raw`L^{\mathrm{CLIP}} = \hat{\mathbb{E}}_t\left[\min\left(r_t \hat{A}_t,\ \mathrm{clip}(r_t,\ 1 - ${p.clip_eps},\ 1 + ${p.clip_eps})\,\hat{A}_t\right)\right]`,
  'ppo-kl': (p) => String.raw`L = \hat{\mathbb{E}}_t\left[r_t \hat{A}_t\right] - ${p.beta}\ \overline{D}_{\mathrm{KL}}(\pi_{\theta_k} \,\|\, \pi_\theta)` + (p.adaptive_beta ? String.raw`,\quad\allowbreak d_{\mathrm{targ}} = ${p.d_targ}` : ''),
  'trpo': (p) => String.raw`\max_\theta\ \hat{\mathbb{E}}_t\left[r_t \hat{A}_t\right]\ \text{s.t.}\ \overline{D}_{\mathrm{KL}}(\pi_{\theta_k} \,\|\, \pi_\theta) \le ${p.max_kl}`,
  'gae': (p) => String.raw`\hat{A}_t = \sum_{l \ge 0} (${p.gamma} \cdot ${p.lambda})^l\,\delta_{t+l},\quad\allowbreak \delta_t = r_t + ${p.gamma}\,V(s_{t+1}) - V(s_t)`,
};

function round(value) {
  return typeof value === 'number' ? +value.toPrecision(3) : value;
}

export function renderObjective(element, algorithm, params) {
  const rounded = Object.fromEntries(Object.entries(params).map(([k, v]) => [k, round(v)]));
  const tex = OBJECTIVES[algorithm](rounded) + (algorithm === 'gae' ? '' : String.raw`,\quad\allowbreak \hat{A}_t = \mathrm{GAE}(${rounded.gamma}, ${rounded.gae_lambda})`);
  renderTex(element, tex);
}

// Any formula of a lab, with its live values already written in. Display-sized but set as inline
// maths, which KaTeX breaks after a relation or an operator: large type on a narrow screen wraps
// the formula instead of pushing it off the page.
export function renderTex(element, tex) {
  katex.render(String.raw`\displaystyle ${tex}`, element, { throwOnError: false });
}

// A number as an equation shows it: three significant digits.
export function tex(value) {
  return String(round(value));
}
