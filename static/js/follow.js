// The follow page: the run the instructor shows the class, live. Its charts are the run's own
// scalars against its progress; the page follows whichever run is shown, and nothing when none.
import { createChart } from '/static/js/charts.js';
import { openSocket } from '/static/js/ws_client.js';
import { describeRun, everyFewSeconds, shownRun } from '/static/js/shown_run.js';

const $ = (id) => document.getElementById(id);
const NOTHING_SHOWN = 'Nothing is being shown right now; this page follows the run as soon as your instructor shows one.';
let following = null;

function showParams(params) {
  const rows = Object.entries(params).map(([name, value]) => {
    const row = document.createElement('tr');
    row.append(...[name, value].map((text) => Object.assign(document.createElement('td'), { textContent: String(text) })));
    return row;
  });
  $('params').replaceChildren(...rows);
}

function follow(run) {
  $('charts').replaceChildren();
  $('about').textContent = `Following ${describeRun(run)}.`;
  const charts = new Map();
  return openSocket('/api/shown/ws', {
    hello(event) {
      showParams(event.run.params);
      for (const scalar of event.job.scalars) {
        charts.set(scalar.name, createChart($('charts'), scalar.label, [scalar.label], event.job.progress));
      }
    },
    metrics(event) {
      for (const [name, chart] of charts) chart.push(event.progress, [event.scalars[name]]);
    },
    state(event) { $('status').textContent = `The run is ${event.state}.`; },
  });
}

everyFewSeconds(async () => {
  const run = await shownRun();
  if ((run?.id ?? null) === (following?.id ?? null)) return;
  following?.socket.close();
  following = run ? { id: run.id, socket: follow(run) } : null;
  if (!run) {
    $('about').textContent = NOTHING_SHOWN;
    $('charts').replaceChildren();
    $('params').replaceChildren();
    $('status').textContent = '';
  }
});
