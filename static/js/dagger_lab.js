// DAgger, round by round. With the scripted expert it is a run: the learner's return beside
// behavioral cloning on as many expert labels, its disagreement with the expert on its own
// states, the labels gathered and beta; on a gridworld the learner's policy with every labelled
// state framed. With you as the expert it is a session on the server: round 1 is your ticked
// demonstrations, and each later round shows you the states the learner visited, one at a time,
// for you to answer with a key. Each answer is saved as you give it; the session's id is in the
// address, so reopening it resumes at the same state.
import { createImitationLab, summaryLine, fillTable } from '/static/js/imitation_run.js';
import { chosenDemonstrations, showDemonstrationPicker } from '/static/js/demonstration_picker.js';
import { actionOfKey } from '/static/js/action_keys.js';
import { createGridView } from '/static/js/grid_view.js';
import { createCartPoleView } from '/static/js/cartpole_view.js';
import { postJson } from '/static/js/ws_client.js';

const $ = (id) => document.getElementById(id);
const root = $('imitation-lab');
const studentSchemas = JSON.parse(root.dataset.studentSchemas);
const KEYS = { gridworld: 'the arrow keys or WASD (up, right, down, left)', cartpole: 'left or right (or A / D)' };

// The expert chooser, and the place where you label.
const expert = Object.assign(document.createElement('select'), { id: 'expert' });
expert.append(new Option('the scripted expert', 'scripted'), new Option('you', 'you'));
const expertField = document.createElement('label');
expertField.append('expert ', expert);
$('source').before(expertField);
const exportLink = Object.assign(document.createElement('a'), { id: 'export-session', hidden: true, textContent: 'export this session (for policylab dagger --student FILE)' });
$('source').after(exportLink);
const labelling = Object.assign(document.createElement('section'), { id: 'labelling', hidden: true });
const prompt = Object.assign(document.createElement('p'), { id: 'prompt' });
const stateView = Object.assign(document.createElement('canvas'), { id: 'label-view', width: 520, height: 260 });
labelling.append(prompt, stateView);
$('summary').before(labelling);

const scriptedRounds = [];
let session = null;
let drawer = null;
let busy = false;

const studentMode = (state) => state.expert === 'you';

function setStatus(text, isError = false) {
  $('status').textContent = text;
  $('status').classList.toggle('error', isError);
}

function showRounds(rows) {
  fillTable(['round', 'beta', 'labels asked', 'dataset size', "learner's return", 'BC of the scripted expert on as many labels', 'disagreement'],
    rows.map((r) => [r.round, r.beta, r.labels, r.dataset_size, r.learner_return, r.bc_return, r.disagreement]));
}

function drawState(obs) {
  if (session.env === 'gridworld') {
    if (!drawer) {
      const rows = lab.rows();
      stateView.height = Math.round(stateView.width * rows.length / rows[0].length);
      drawer = createGridView(stateView, { rows });
    }
    drawer.showAgent({ state: obs[0] });
  } else {
    drawer = drawer || createCartPoleView(stateView);
    drawer.show({ state: obs, step: 0, episode: 1 });
  }
}

// The session as the server shows it: its rounds, and the state waiting for your answer.
function showSession(shown) {
  session = shown;
  lab.state.session = String(shown.id);
  lab.save();
  root.dataset.session = String(shown.id);
  Object.assign(exportLink, { href: `/api/dagger/${shown.id}/export`, download: `dagger-session-${shown.id}.json`, hidden: false });
  showRounds(shown.rounds);
  const pending = shown.pending;
  labelling.hidden = !pending;
  $('summary').replaceChildren();
  if (!pending) {
    const last = shown.rounds[shown.rounds.length - 1];
    summaryLine("the learner's return after the last round", last.learner_return, 'learner_return');
    summaryLine('behavioral cloning of the scripted expert on as many labels', last.bc_return, 'bc_return');
    summaryLine("your demonstrations' return", last.demonstrator_return, 'demonstrator_return');
    summaryLine('labels gathered', last.dataset_size, 'dataset_size');
    setStatus(`session ${shown.id}: every round done`);
    delete root.dataset.pending;
    return;
  }
  root.dataset.pending = `${pending.round}:${pending.position}`;
  prompt.textContent = `Round ${pending.round}: state ${pending.labelled + 1} of ${pending.asked} the learner visited. What should it do here? Answer with ${KEYS[shown.env]}.`;
  drawState(pending.obs);
  setStatus(`session ${shown.id}: ${pending.labelled} of ${pending.asked} labelled in round ${pending.round}, each saved`);
}

async function startSession(params) {
  const demonstrations = chosenDemonstrations(lab.state);
  if (!demonstrations.length) {
    setStatus('tick the demonstrations round 1 starts from (record some on the demonstration page)', true);
    return;
  }
  drawer = null;
  try {
    showSession(await postJson('/api/dagger', { demonstrations, params, seed: +lab.state.seed }));
  } catch (error) {
    setStatus(error.message, true);
  }
}

async function resume(id) {
  const response = await fetch(`/api/dagger/${id}`);
  const shown = await response.json();
  if (!response.ok) {
    setStatus(`session ${id}: ${shown.error}`, true);
    return;
  }
  lab.state.env = shown.env;
  if (shown.map_name) lab.state.map = shown.map_name;
  lab.refresh();
  showSession(shown);
}

document.addEventListener('keydown', async (event) => {
  if (!session?.pending || event.target.matches('input, select') || event.repeat) return;
  const action = actionOfKey(event, session.env);
  if (action === null) return;
  event.preventDefault();
  if (busy) return;
  busy = true;
  const { round, position } = session.pending;
  try {
    showSession(await postJson(`/api/dagger/${session.id}/labels`, { round, position, action }));
  } catch (error) {
    setStatus(error.message, true);
  } finally {
    busy = false;
  }
});

const lab = createImitationLab({
  defaults: { expert: 'scripted', demos: '' },
  schema: (state) => (studentMode(state) ? studentSchemas[state.env] : undefined),
  startsItself: studentMode,
  start: startSession,
  body: () => ({}),
  onSetup(state) {
    expert.value = state.expert;
    scriptedRounds.length = 0;
    drawer = null;
    labelling.hidden = true;
    exportLink.hidden = !(studentMode(state) && session);
    $('source').hidden = !studentMode(state);
    // You label in the panel above; the map below is the scripted run's.
    if (studentMode(state)) $('env-view').hidden = true;
    if (!studentMode(state)) return;
    showDemonstrationPicker($('source'), state, () => lab.save(), {
      some: 'Round 1 learns from the demonstrations you tick:',
      none: 'Record demonstrations of this environment and map first: round 1 learns from them.',
    }).catch((error) => { $('source').textContent = error.message; });
  },
  onReport(report) {
    if (report.round === 1) scriptedRounds.length = 0;
    scriptedRounds.push(report);
    showRounds(scriptedRounds);
  },
  onEnd(report) {
    summaryLine("the learner's return after the last round", report.learner_return, 'learner_return');
    summaryLine('behavioral cloning on as many labels', report.bc_return, 'bc_return');
    summaryLine('labels gathered', report.dataset_size, 'dataset_size');
  },
});

expert.addEventListener('change', () => {
  Object.assign(lab.state, { expert: expert.value, session: '' });
  session = null;
  lab.save();
  lab.refresh();
});
if (studentMode(lab.state) && lab.state.session) resume(lab.state.session);
