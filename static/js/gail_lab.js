// GAIL as a run: PPO trained on a discriminator's reward instead of the environment's, imitating
// the demonstrations you tick (or the scripted expert's). Charts of the policy's true return
// beside the demonstrations', the discriminator's accuracy and its mean D on both sides, and the
// learned reward PPO is paid; on a gridworld the learned reward of each state under the policy
// (diverging around zero) with the policy's arrows; at the end the greedy policy's true return.
import { createImitationLab, summaryLine } from '/static/js/imitation_run.js';
import { demonstrationsField, offerDemonstrations } from '/static/js/demonstration_picker.js';
import { createMapPanel } from '/static/js/grid_view.js';

const $ = (id) => document.getElementById(id);

const maps = Object.assign(document.createElement('div'), { className: 'map-view', id: 'gail-maps' });
$('env-view').after(maps);
const rewardPanel = createMapPanel(maps, 'the learned reward under the policy, and the policy');

const lab = createImitationLab({
  defaults: { demos: '' },
  body: demonstrationsField,
  onSetup(state) {
    maps.hidden = state.env !== 'gridworld';
    offerDemonstrations($('source'), state, () => lab.save(), {
      some: 'Imitate these saved demonstrations (none ticked: the scripted expert):',
      none: 'No saved demonstrations of this environment and map: GAIL imitates the scripted expert.',
    });
  },
  onView(event) {
    // The view with a reward layer, whatever the job names it.
    if (event.view.reward) rewardPanel.show(lab.rows(), { values: event.view.reward, policy: event.view.policy, diverging: true });
  },
  onEnd(report) {
    summaryLine("the greedy policy's true return", report.evaluation.greedy_return, 'greedy_return');
    summaryLine("the demonstrations' return", report.evaluation.expert_return, 'expert_return');
    summaryLine('discriminator accuracy on the last rollout (0.5 is chance)', report.discriminator.accuracy, 'accuracy');
    summaryLine('mean learned reward a step', report.learned_reward, 'learned_reward');
  },
});
