// Behavioral cloning: a clone trained on saved demonstrations (ticked in the list) or on the
// scripted expert's, epoch by epoch; at the end its return beside the demonstrations', and on a
// gridworld its exact value beside the expert's and the states it reaches that no
// demonstration covered (where it acts at random), framed on the map and listed; on CartPole
// the clone's episodes played back, marked from the step each leaves the demonstrated states.
import { createImitationLab, summaryLine, fillTable } from '/static/js/imitation_run.js';
import { cellsOf } from '/static/js/grid_view.js';
import { createCartPoleView } from '/static/js/cartpole_view.js';
import { demonstrationsField, offerDemonstrations } from '/static/js/demonstration_picker.js';

const source = document.getElementById('source');
const CARTPOLE_HZ = 50;
let replaying = null;

// The clone's CartPole episodes one after another at 50 Hz, marked from the moment each
// leaves the box of demonstrated states.
function playReplays(replays) {
  const canvas = document.getElementById('env-view');
  canvas.hidden = false;
  canvas.height = 260;
  const view = createCartPoleView(canvas);
  const frames = replays.flatMap((replay, e) => replay.states.map((state, t) => ({
    state, step: t + 1, episode: e + 1,
    note: replay.leaves_at !== null && t >= replay.leaves_at ? `outside the demonstrated states since step ${replay.leaves_at + 1}` : '',
  })));
  let next = 0;
  const timer = setInterval(() => {
    if (next < frames.length) view.show(frames[next++]);
    else stopReplays();
  }, 1000 / CARTPOLE_HZ);
  replaying = { timer, view };
}

function stopReplays() {
  if (!replaying) return;
  clearInterval(replaying.timer);
  replaying.view.destroy();
  replaying = null;
}

function showUncovered(report) {
  const cells = cellsOf(lab.rows());
  fillTable(['cell (row, column)', 'expected visits in an episode'], report.uncovered.map((u) => [
    `(${cells[u.state].join(', ')})`, u.visits,
  ]));
}

const lab = createImitationLab({
  defaults: { demos: '' },
  body: demonstrationsField,
  onStart: stopReplays,
  onSetup(state) {
    stopReplays();
    offerDemonstrations(source, state, () => lab.save(), {
      some: 'Learn from these saved demonstrations (none ticked: the scripted expert):',
      none: 'No saved demonstrations of this environment and map: the clone learns from the scripted expert.',
    });
  },
  onEnd(report) {
    summaryLine("the clone's return", report.clone_return, 'clone_return');
    summaryLine("the demonstrations' return", report.demonstrator_return, 'demonstrator_return');
    summaryLine('disagreement with the expert on its own states', report.disagreement, 'disagreement');
    summaryLine('labels learned from', report.labels, 'labels');
    if (report.replays) {
      report.replays.forEach((replay, e) => summaryLine(`replay ${e + 1}: steps (first outside the demonstrated states)`,
        `${replay.states.length - 1} (${replay.leaves_at === null ? 'never' : replay.leaves_at + 1})`, `replay_${e + 1}`));
      playReplays(report.replays);
    }
    if (report.clone_value === undefined) return;
    summaryLine("the clone's exact value", report.clone_value, 'clone_value');
    summaryLine("the expert's exact value", report.expert_value, 'expert_value');
    summaryLine('states it reaches that no demonstration covered (framed)', report.uncovered.length, 'uncovered');
    showUncovered(report);
  },
});
