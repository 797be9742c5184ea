// Behavioral cloning: a clone trained on saved demonstrations (ticked in the list) or on the
// scripted expert's, epoch by epoch; at the end its return beside the demonstrations', and on a
// gridworld its exact value beside the expert's and the states it reaches that no
// demonstration covered, framed on the map with the clone's action there.
import { createImitationLab, summaryLine, fillTable } from '/static/js/imitation_run.js';
import { cellsOf } from '/static/js/grid_view.js';

const source = document.getElementById('source');

const chosen = (state) => (state.demos ? state.demos.split(',').map(Number) : []);

async function listDemonstrations(state) {
  const response = await fetch('/api/demonstrations');
  const { demonstrations } = await response.json();
  const fitting = demonstrations.filter((d) => d.env === state.env && (state.env === 'cartpole' || d.map_name === state.map));
  const picked = new Set(chosen(state));
  const heading = document.createElement('p');
  heading.textContent = fitting.length
    ? 'Learn from these saved demonstrations (none ticked: the scripted expert):'
    : 'No saved demonstrations of this environment and map: the clone learns from the scripted expert.';
  const boxes = fitting.map((d) => {
    const box = Object.assign(document.createElement('input'), { type: 'checkbox', value: String(d.id), checked: picked.has(d.id) });
    box.dataset.demonstration = String(d.id);
    return box;
  });
  for (const box of boxes) {
    box.addEventListener('change', () => {
      state.demos = boxes.filter((b) => b.checked).map((b) => b.value).join(',');
      lab.save();
    });
  }
  const labels = boxes.map((box, i) => {
    const d = fitting[i];
    const label = document.createElement('label');
    label.append(box, ` ${d.name} (${d.recorded_by}, ${d.steps} steps, return ${+d.episode_return.toFixed(3)})`);
    return label;
  });
  source.replaceChildren(heading, ...labels);
}

function showUncovered(report) {
  const cells = cellsOf(lab.rows());
  fillTable(['cell (row, column)', 'expected visits in an episode'], report.uncovered.map((u) => [
    `(${cells[u.state].join(', ')})`, u.visits,
  ]));
}

const lab = createImitationLab({
  defaults: { demos: '' },
  body: (state) => (chosen(state).length ? { demonstrations: chosen(state) } : {}),
  onSetup: (state) => listDemonstrations(state).catch((error) => { source.textContent = error.message; }),
  onEnd(report) {
    summaryLine("the clone's return", report.clone_return, 'clone_return');
    summaryLine("the demonstrations' return", report.demonstrator_return, 'demonstrator_return');
    summaryLine('disagreement with the expert on its own states', report.disagreement, 'disagreement');
    summaryLine('labels learned from', report.labels, 'labels');
    if (report.clone_value === undefined) return;
    summaryLine("the clone's exact value", report.clone_value, 'clone_value');
    summaryLine("the expert's exact value", report.expert_value, 'expert_value');
    summaryLine('states it reaches that no demonstration covered (framed)', report.uncovered.length, 'uncovered');
    showUncovered(report);
  },
});
