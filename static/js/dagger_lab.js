// DAgger with the scripted expert, round by round: the learner's return beside behavioral
// cloning on as many expert labels, its disagreement with the expert on its own states, the
// labels gathered and beta; on a gridworld the learner's policy with every labelled state framed.
import { createImitationLab, summaryLine, fillTable } from '/static/js/imitation_run.js';

const rounds = [];

createImitationLab({
  defaults: {},
  body: () => ({}),
  onSetup: () => { rounds.length = 0; },
  onReport(report) {
    if (report.round === 1) rounds.length = 0;
    rounds.push(report);
    fillTable(['round', 'beta', 'labels asked', 'dataset size', "learner's return", 'BC on as many labels', 'disagreement'],
      rounds.map((r) => [r.round, r.beta, r.labels, r.dataset_size, r.learner_return, r.bc_return, r.disagreement]));
  },
  onEnd(report) {
    summaryLine("the learner's return after the last round", report.learner_return, 'learner_return');
    summaryLine('behavioral cloning on as many labels', report.bc_return, 'bc_return');
    summaryLine('labels gathered', report.dataset_size, 'dataset_size');
  },
});
