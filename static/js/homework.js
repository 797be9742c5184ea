// The homework: each task with the state the server gives it on this session's own work (to
// do, done with the work that did it, or a wrong answer with what was checked). A task that
// takes a number has a field for it; the server checks the number, the page never decides.
import { EVIDENCE_EVENT, postJson } from '/static/js/ws_client.js';

const STATUS_WORDS = { todo: 'To do', done: 'Done', wrong: 'Wrong answer' };

function element(tag, props = {}, ...children) {
  const node = Object.assign(document.createElement(tag), props);
  node.append(...children);
  return node;
}

function evidenceList(task) {
  const list = element('ul', { className: 'task-evidence' });
  for (const item of task.evidence) {
    const label = item.href ? element('a', { href: item.href, textContent: item.label }) : item.label;
    list.append(element('li', {}, label));
  }
  return list;
}

function answerForm(task, hooks) {
  const field = element('input', { type: 'text', inputMode: 'decimal', id: `answer-${task.id}`, name: 'value', autocomplete: 'off' });
  const label = element('label', { htmlFor: field.id, textContent: 'Your answer ' });
  const problem = element('span', { className: 'task-problem', role: 'alert' });
  const form = element('form', { className: 'task-answer' }, label, field, element('button', { type: 'submit', textContent: 'Check' }), problem);
  form.addEventListener('submit', async (e) => {
    e.preventDefault();
    const value = Number(field.value.trim());
    if (field.value.trim() === '' || !Number.isFinite(value)) {
      problem.textContent = 'Give a number, such as 0.95 or 3.2e-2.';
      return;
    }
    try {
      const checked = await postJson(`/api/homework/${task.id}/answer`, { value });
      hooks.announce(`${STATUS_WORDS[checked.status]}: ${checked.checked}.`);
    } catch (error) {
      problem.textContent = error.message;
      return;
    }
    await hooks.refresh();
    document.querySelector(`#task-${task.id} input, #task-${task.id} .task-status`)?.focus();
  });
  return form;
}

function taskItem(task, hooks) {
  const status = element('p', { className: 'task-status', tabIndex: -1 },
    element('strong', { textContent: `${STATUS_WORDS[task.status]}.` }), ` Checked: ${task.checked}.`);
  const item = element('li', { className: `task task-${task.status}`, id: `task-${task.id}` },
    element('p', { className: 'task-question' }, task.question, ' ', element('span', { className: 'task-points', textContent: `(${task.points} points)` })),
    status);
  item.dataset.task = task.id;
  item.dataset.status = task.status;
  if (task.evidence.length) item.append(evidenceList(task));
  if (task.answer && task.status !== 'done') item.append(answerForm(task, hooks));
  return item;
}

function taskList(tasks, hooks) {
  const list = element('ol', { className: 'task-list' });
  list.append(...tasks.map((task) => taskItem(task, hooks)));
  return list;
}

function summary(text, ...links) {
  return element('p', { className: 'task-summary', textContent: text }, ...links);
}

// The name the grade sheet shows for this session, and, once it has one, the zip a student
// working on their own machine hands in (it carries the name).
function submission(student, hooks) {
  const field = element('input', { type: 'text', id: 'student-name', maxLength: 60, value: student ?? '', autocomplete: 'name' });
  const label = element('label', { htmlFor: field.id, textContent: 'Your name, as the grade sheet shows it ' });
  const problem = element('span', { className: 'task-problem', role: 'alert' });
  const form = element('form', { className: 'task-name' }, label, field, element('button', { type: 'submit', textContent: 'Save name' }), problem);
  form.addEventListener('submit', async (e) => {
    e.preventDefault();
    const response = await fetch('/api/session', { method: 'PUT', headers: { 'content-type': 'application/json' }, body: JSON.stringify({ display_name: field.value.trim() }) });
    const data = await response.json().catch(() => ({}));
    if (!response.ok) {
      problem.textContent = data.error ? `${data.error} (allowed: ${data.allowed})` : response.statusText;
      return;
    }
    hooks.announce(`Saved: your name is ${data.display_name}.`);
    await hooks.refresh();
    document.getElementById('student-name')?.focus();
  });
  const rerun = ' Working on your own machine? Hand this zip in: your instructor\'s server reruns every run in it.';
  const handIn = student
    ? element('p', { className: 'task-submission' }, element('a', { href: '/api/homework/submission', textContent: `Download ${student}'s submission` }), '.', rerun)
    : element('p', { className: 'task-submission', textContent: `Save your name to download your submission.${rerun}` });
  return element('div', {}, form, handIn);
}

// The homework page: every task with its points, each linked to its lab.
function drawPage(content, hooks) {
  return (homework) => {
    const list = taskList(homework.tasks, hooks);
    homework.tasks.forEach((task, i) => {
      const link = element('a', { href: task.path, textContent: `Open ${task.lab_title}` });
      list.children[i].querySelector('.task-question').append(' ', link);
    });
    content.replaceChildren(element('h1', { textContent: homework.title }),
      summary(`${homework.points} of ${homework.total} points.`), submission(homework.student, hooks), list);
  };
}

// A lab page's panel, after its sheet: the tasks on this page.
function drawPanel(panel, content, hooks) {
  return (homework) => {
    const here = homework.tasks.filter((task) => task.path === location.pathname);
    panel.hidden = here.length === 0;
    const done = here.filter((task) => task.status === 'done').length;
    content.replaceChildren(element('h2', { id: 'homework-title', textContent: 'Homework on this lab' }),
      summary(`${done} of ${here.length} done on this page. `, element('a', { href: '/homework', textContent: 'All homework' })),
      taskList(here, hooks));
  };
}

// Draws the tasks into the homework page (`page`) or a panel after a lab's `sheet`, and again
// whenever the server may have new evidence. What an answer was found to be is announced in a
// live region that stays while the tasks are redrawn.
export function showHomework(sheet, page) {
  const container = page || element('section', { className: 'homework-panel', id: 'homework-panel', hidden: true });
  if (!page) {
    container.setAttribute('aria-labelledby', 'homework-title');
    sheet.after(container);
  }
  const content = element('div');
  const announcer = element('p', { className: 'task-announce', role: 'status' });
  container.replaceChildren(content, announcer);
  const hooks = {
    announce: (text) => { announcer.textContent = text; },
    refresh: async () => {
      const response = await fetch('/api/homework');
      if (response.ok) draw(await response.json());
    },
  };
  const draw = page ? drawPage(content, hooks) : drawPanel(container, content, hooks);
  window.addEventListener(EVIDENCE_EVENT, hooks.refresh);
  document.addEventListener('visibilitychange', () => { if (!document.hidden) hooks.refresh(); });
  hooks.refresh();
}
