// The instructor's grade sheet: a row per student, a column per task with the points the
// server gave and links to the work that earned them, and the import of a submission from a
// student's own machine (verified by the server, which reruns its runs).
const $ = (id) => document.getElementById(id);

function cellText(tag, text) {
  return Object.assign(document.createElement(tag), { textContent: text });
}

function taskCell(cell) {
  const td = document.createElement('td');
  td.dataset.task = cell.id;
  td.dataset.status = cell.status;
  td.title = cell.checked;
  td.append(cell.status === 'done' ? String(cell.earned) : (cell.status === 'wrong' ? '0 (wrong)' : '–'));
  for (const item of cell.evidence) {
    td.append(' ');
    td.append(item.href ? Object.assign(document.createElement('a'), { href: item.href, textContent: item.kind, title: item.label }) : cellText('span', item.kind));
  }
  return td;
}

function draw(sheet) {
  const table = $('gradebook');
  const head = document.createElement('tr');
  head.append(cellText('th', 'student'), ...sheet.tasks.map((t) => {
    const th = cellText('th', `${t.id} (${t.points})`);
    th.scope = 'col';
    return th;
  }), cellText('th', `total (${sheet.total})`));
  const rows = sheet.students.map((student) => {
    const row = document.createElement('tr');
    const name = cellText('th', student.name);
    name.scope = 'row';
    if (student.refused.length) name.title = student.refused.join('\n');
    row.append(name, ...student.cells.map(taskCell), cellText('td', String(student.points)));
    return row;
  });
  table.replaceChildren(head, ...rows);
}

async function refresh() {
  const response = await fetch('/api/instructor/gradebook');
  if (response.ok) draw(await response.json());
}

$('import-submission').addEventListener('submit', async (e) => {
  e.preventDefault();
  const file = $('submission-file').files[0];
  if (!file) return;
  $('import-status').textContent = `rerunning the runs of ${file.name}…`;
  const response = await fetch('/api/instructor/submissions', { method: 'POST', headers: { 'content-type': 'application/zip' }, body: file });
  const report = await response.json().catch(() => ({}));
  $('import-status').textContent = !response.ok ? `not imported: ${report.error}`
    : report.verified ? `${report.student}: verified, ${report.points} of ${report.total} points`
      : `${report.student}: refused: ${report.refused.join('; ')}`;
  await refresh();
});

refresh();
setInterval(refresh, 10000);
