// MaxEnt IRL as a run: the reward recovered from the demonstrations you tick (or from the map's
// optimal policy) iteration by iteration, beside the map's own reward, both over the floor (the
// engine's footing: 0 is any plain floor cell) on a diverging scale centred at zero, each with a
// numbered legend, with the soft-optimal policy as arrows; the demonstrations' expected
// visits beside the learner's; charts of the log-likelihood, the feature gap and the visit gap;
// and, when asked, the recovered reward taken to a changed map, its policy's true return there
// beside the behavioral clone's and the expert's.
import { createImitationLab, summaryLine } from '/static/js/imitation_run.js';
import { demonstrationsField, offerDemonstrations } from '/static/js/demonstration_picker.js';
import { createMapPanel } from '/static/js/grid_view.js';

const $ = (id) => document.getElementById(id);
const FEATURES = [['onehot', 'one-hot (a weight per cell)'], ['coords', 'row and column'], ['celltype', 'cell type']];

// The feature sets to tick: one or several side by side (the reward has each set's weights).
const featureBoxes = FEATURES.map(([value]) => Object.assign(document.createElement('input'), { type: 'checkbox', value }));
const featuresField = Object.assign(document.createElement('fieldset'), { id: 'features' });
featuresField.append(Object.assign(document.createElement('legend'), { textContent: 'features' }));
featureBoxes.forEach((box, i) => {
  const label = document.createElement('label');
  label.append(box, ` ${FEATURES[i][1]}`);
  featuresField.append(label);
});
$('source').before(featuresField);
const transfer = Object.assign(document.createElement('select'), { id: 'transfer' });
transfer.append(new Option('nowhere', ''), ...Object.keys(JSON.parse($('imitation-lab').dataset.maps)).map((name) => new Option(name, name)));
const transferField = document.createElement('label');
transferField.append('then take the reward to ', transfer);
featuresField.after(transferField);

// The maps the job declares (the recovered reward, the map's own, both visits and, when asked,
// the changed map's), in place of the single run view, titled as it names them.
const maps = Object.assign(document.createElement('div'), { className: 'map-view', id: 'irl-maps' });
$('env-view').after(maps);
let panels = new Map();
const ambiguity = Object.assign(document.createElement('div'), { className: 'map-view', id: 'irl-ambiguity' });
maps.after(ambiguity);

// Rewards under which the optimal demonstrator is optimal, beside MaxEnt's: each map with how
// far the demonstrator falls short of the best under it, and how likely it makes the
// demonstrations (MaxEnt's is the likeliest).
function showAmbiguity(candidates) {
  ambiguity.replaceChildren(Object.assign(document.createElement('h3'), { textContent: 'Which reward? Several make the optimal demonstrator optimal' }));
  candidates.forEach((candidate, i) => {
    const likelihood = candidate.log_likelihood === null ? 'n/a' : +candidate.log_likelihood.toPrecision(4);
    const title = `${candidate.name}: shortfall ${+candidate.expert_shortfall.toPrecision(3)}, log-likelihood ${likelihood}`;
    const panel = createMapPanel(ambiguity, title);
    panel.show(lab.rows(), { values: candidate.reward_map.flat().filter((v) => v !== null), diverging: true });
    ambiguity.lastChild.dataset.candidate = String(i);
  });
}

// The three returns on the changed map (its map is one of the job's views).
function showTransfer(moved) {
  summaryLine(`on ${lab.state.transfer}: the true return of the recovered reward's policy`, moved.irl_return, 'irl_return');
  summaryLine(`on ${lab.state.transfer}: the behavioral clone's`, moved.clone_return, 'clone_return');
  summaryLine(`on ${lab.state.transfer}: the expert's (optimal there)`, moved.expert_return, 'expert_return');
}

const lab = createImitationLab({
  gridworldOnly: true,
  defaults: { features: 'onehot', demos: '', transfer: '' },
  body: (state) => ({
    features: state.features,
    ...(state.transfer ? { transfer_map: state.transfer } : {}),
    ...demonstrationsField(state),
  }),
  onSetup(state) {
    const picked = state.features.split(',');
    for (const box of featureBoxes) box.checked = picked.includes(box.value);
    transfer.value = state.transfer;
    offerDemonstrations($('source'), state, () => lab.save(), {
      some: 'Learn from these saved demonstrations (none ticked: the optimal policy, episodes below):',
      none: 'No saved demonstrations of this map: the reward is recovered from the optimal policy.',
    });
  },
  onOutline(job) {
    maps.replaceChildren();
    panels = new Map(job.views.map((view) => [view.name, createMapPanel(maps, view.label)]));
  },
  onView(event) {
    // A reward has a sign: it is drawn about a white 0. A view on a changed map carries its rows.
    const { reward, visits, policy, rows } = event.view;
    const values = reward ?? visits;
    panels.get(event.name)?.show(rows ?? lab.rows(), { values, policy, diverging: !!reward });
  },
  onEnd(report) {
    summaryLine('iterations', report.summary.iterations, 'iterations');
    summaryLine('converged (visits matched to a thousandth of the horizon)', report.summary.converged ? 'yes' : 'no', 'converged');
    summaryLine('largest visit gap', report.visitation_gap, 'visitation_gap');
    summaryLine('feature gap ||mu_E - mu(pi)||', report.gradient_norm, 'gradient_norm');
    if (report.log_likelihood !== null) summaryLine('log-likelihood of a demonstration', report.log_likelihood, 'log_likelihood');
    if (report.summary.gap_to_exact_expert !== null) {
      summaryLine(`largest gap to the demonstrator's exact visits (what ${report.summary.demonstrations} episodes could not show)`,
        report.summary.gap_to_exact_expert, 'gap_to_exact_expert');
    }
    if (report.summary.transfer) showTransfer(report.summary.transfer);
    showAmbiguity(report.summary.ambiguity);
  },
});

for (const box of featureBoxes) {
  box.addEventListener('change', () => {
    // A reward needs one feature set at least: the last one stays ticked.
    if (!featureBoxes.some((b) => b.checked)) box.checked = true;
    lab.state.features = featureBoxes.filter((b) => b.checked).map((b) => b.value).join(',');
    lab.save();
  });
}
transfer.addEventListener('change', () => {
  lab.state.transfer = transfer.value;
  lab.save();
});
