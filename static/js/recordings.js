// The recordings page: each run's recording, its configuration, date and size, with download,
// open-in-viewer and delete.
import { recordingFile, recordingInViewer } from '/static/js/rerun_link.js';

const table = document.getElementById('recordings');
const viewer = table.dataset.viewer;

function cell(content) {
  const td = document.createElement('td');
  td.append(content);
  return td;
}

function link(text, href) {
  return Object.assign(document.createElement('a'), { textContent: text, href });
}

// SQLite's "YYYY-MM-DD HH:MM:SS" (UTC) as a Date.
const parseTime = (text) => new Date(`${text.replace(' ', 'T')}Z`);

function duration(recording) {
  if (!recording.ended_at) return 'running';
  const seconds = Math.round((parseTime(recording.ended_at) - parseTime(recording.started_at)) / 1000);
  return seconds < 120 ? `${seconds} s` : `${Math.round(seconds / 60)} min`;
}

// The name, with the configuration folded away beneath it.
function nameCell(recording) {
  const details = document.createElement('details');
  const summary = Object.assign(document.createElement('summary'), { textContent: recording.name });
  const config = Object.assign(document.createElement('pre'), { textContent: JSON.stringify(JSON.parse(recording.config), null, 1) });
  details.append(summary, config);
  return cell(details);
}

const COLUMNS = ['recording', 'lab', 'started', 'duration', 'steps', 'final return', 'size', ''];

async function load() {
  const { recordings } = await (await fetch('/api/recordings')).json();
  const header = document.createElement('tr');
  header.append(...COLUMNS.map((h) => Object.assign(document.createElement('th'), { textContent: h })));
  const rows = recordings.map(({ recording, bytes }) => {
    const row = document.createElement('tr');
    row.dataset.recording = recording.id;
    const file = recordingFile(recording.id, recording.key);
    const actions = document.createElement('span');
    actions.append(link('download', file));
    if (viewer) actions.append(' ', link('open in Rerun', recordingInViewer(viewer, recording.id, recording.key)));
    const remove = Object.assign(document.createElement('button'), { textContent: 'delete' });
    remove.addEventListener('click', async () => {
      const response = await fetch(`/api/recordings/${recording.id}`, { method: 'DELETE' });
      if (response.ok) row.remove();
      else document.getElementById('status').textContent = (await response.json()).error;
    });
    actions.append(' ', remove);
    const finalReturn = recording.final_return === null ? '' : recording.final_return.toFixed(1);
    row.append(nameCell(recording), cell(recording.lab), cell(recording.started_at), cell(duration(recording)),
      cell(recording.steps === null ? '' : String(recording.steps)), cell(finalReturn),
      cell(bytes === null ? 'missing' : `${(bytes / 1e6).toFixed(2)} MB`), cell(actions));
    return row;
  });
  table.replaceChildren(header, ...rows);
}

load();
