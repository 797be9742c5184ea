// Behavioral cloning: a clone trained on saved demonstrations (ticked in the list) or on the
// scripted expert's, epoch by epoch; at the end its return beside the demonstrations', and on a
// gridworld its exact value beside the expert's and the states it reaches that no
// demonstration covered (where it acts at random), framed on the map and listed.
import { createImitationLab, summaryLine, fillTable } from '/static/js/imitation_run.js';
import { cellsOf } from '/static/js/grid_view.js';
import { chosenDemonstrations, showDemonstrationPicker } from '/static/js/demonstration_picker.js';

const source = document.getElementById('source');

function showUncovered(report) {
  const cells = cellsOf(lab.rows());
  fillTable(['cell (row, column)', 'expected visits in an episode'], report.uncovered.map((u) => [
    `(${cells[u.state].join(', ')})`, u.visits,
  ]));
}

const lab = createImitationLab({
  defaults: { demos: '' },
  body: (state) => (chosenDemonstrations(state).length ? { demonstrations: chosenDemonstrations(state) } : {}),
  onSetup: (state) => showDemonstrationPicker(source, state, () => lab.save(), {
    some: 'Learn from these saved demonstrations (none ticked: the scripted expert):',
    none: 'No saved demonstrations of this environment and map: the clone learns from the scripted expert.',
  }).catch((error) => { source.textContent = error.message; }),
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
