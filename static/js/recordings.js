// The recordings page: each run's recording, its configuration, date and size, with download,
// open-in-viewer and delete.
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

async function load() {
  const { recordings } = await (await fetch('/api/recordings')).json();
  const header = document.createElement('tr');
  header.append(...['recording', 'lab', 'configuration', 'started', 'size', ''].map((h) => Object.assign(document.createElement('th'), { textContent: h })));
  const rows = recordings.map(({ recording, bytes }) => {
    const row = document.createElement('tr');
    row.dataset.recording = recording.id;
    const file = `/recordings/${recording.id}.rrd`;
    const actions = document.createElement('span');
    actions.append(link('download', file));
    if (viewer) actions.append(' ', link('open in Rerun', `${viewer}/?url=${encodeURIComponent(location.origin + file)}`));
    const remove = Object.assign(document.createElement('button'), { textContent: 'delete' });
    remove.addEventListener('click', async () => {
      const response = await fetch(`/api/recordings/${recording.id}`, { method: 'DELETE' });
      if (response.ok) row.remove();
      else document.getElementById('status').textContent = (await response.json()).error;
    });
    actions.append(' ', remove);
    row.append(cell(recording.name), cell(recording.lab), cell(recording.config), cell(recording.started_at),
      cell(bytes === null ? 'missing' : `${(bytes / 1e6).toFixed(2)} MB`), cell(actions));
    return row;
  });
  table.replaceChildren(header, ...rows);
}

load();
