// The gridworld editor: click or drag to paint cells (or, from the keyboard, move the cursor with
// the arrow keys and paint with space), set slip and rewards, save the map.
import { readState, writeState } from '/static/js/url_state.js';
import { createGridView } from '/static/js/grid_view.js';

const $ = (id) => document.getElementById(id);
const canvas = $('editor-view');
let state = readState({ grid: 'S....|.....|.....|.....|....G', slip: '0', step_reward: '0', name: '' });
let rows = state.grid.split('|').map((r) => [...r]);
let tool = '#';
let painting = false;
let cursor = [0, 0];
const KIND_NAMES = { '.': 'floor', '#': 'wall', S: 'start', G: 'goal', X: 'pit' };

function text() {
  return `slip = ${$('slip').value}\nstep_reward = ${$('step-reward').value}\n${rows.map((r) => r.join('')).join('\n')}\n`;
}

function draw() {
  canvas.height = Math.round(canvas.width * rows.length / rows[0].length);
  createGridView(canvas, { rows: rows.map((r) => r.join('')) }).showAgent({ state: -1 });
  drawCursor();
  state = { grid: rows.map((r) => r.join('')).join('|'), slip: $('slip').value, step_reward: $('step-reward').value, name: $('name').value };
  writeState(state);
  $('slip-value').textContent = $('slip').value;
}

// The keyboard's cursor, framed while the map has the focus, and said in words under the map.
function drawCursor() {
  cursor = cursor.map((v, i) => Math.min(v, (i === 0 ? rows.length : rows[0].length) - 1));
  const [r, c] = cursor;
  const where = `row ${r + 1}, column ${c + 1}: ${KIND_NAMES[rows[r][c]]}`;
  $('cursor').textContent = `cursor at ${where}`;
  canvas.setAttribute('aria-label', `map editor, ${rows.length} rows by ${rows[0].length} columns; cursor at ${where}; painting with ${KIND_NAMES[tool]}`);
  if (document.activeElement !== canvas) return;
  const size = Math.min(canvas.width / rows[0].length, canvas.height / rows.length);
  const ctx = canvas.getContext('2d');
  ctx.lineWidth = Math.max(3, size * 0.08);
  for (const [colour, dash] of [['#ffffff', []], ['#000000', [6, 6]]]) {
    ctx.strokeStyle = colour;
    ctx.setLineDash(dash);
    ctx.strokeRect(c * size + 2, r * size + 2, size - 5, size - 5);
  }
  ctx.setLineDash([]);
}

const MOVES = { ArrowUp: [-1, 0], ArrowDown: [1, 0], ArrowLeft: [0, -1], ArrowRight: [0, 1] };

function paintCursor() {
  const [r, c] = cursor;
  rows[r][c] = tool;
  draw();
}

// Arrows move the cursor, with Shift they paint as they go; space or Enter paints its cell.
function onKey(event) {
  const move = MOVES[event.key];
  if (move) {
    cursor = [Math.max(0, cursor[0] + move[0]), Math.max(0, cursor[1] + move[1])];
    if (event.shiftKey) paintCursor(); else draw();
  } else if (event.key === ' ' || event.key === 'Enter') {
    paintCursor();
  } else {
    return;
  }
  event.preventDefault();
}

function resize() {
  const [height, width] = [+$('rows').value, +$('cols').value];
  rows = Array.from({ length: height }, (_, r) => Array.from({ length: width }, (_, c) => rows[r]?.[c] ?? '.'));
  draw();
}

function cellAt(event) {
  const rect = canvas.getBoundingClientRect();
  const size = Math.min(canvas.width / rows[0].length, canvas.height / rows.length);
  const scale = canvas.width / rect.width;
  const [c, r] = [Math.floor((event.clientX - rect.left) * scale / size), Math.floor((event.clientY - rect.top) * scale / size)];
  return r >= 0 && r < rows.length && c >= 0 && c < rows[0].length ? [r, c] : null;
}

function paint(event) {
  const cell = cellAt(event);
  if (!cell || rows[cell[0]][cell[1]] === tool) return;
  rows[cell[0]][cell[1]] = tool;
  draw();
}

canvas.addEventListener('pointerdown', (event) => { painting = true; paint(event); });
canvas.addEventListener('pointermove', (event) => { if (painting) paint(event); });
window.addEventListener('pointerup', () => { painting = false; });
canvas.addEventListener('keydown', onKey);
canvas.addEventListener('focus', draw);
canvas.addEventListener('blur', draw);
for (const button of document.querySelectorAll('[data-tool]')) {
  button.addEventListener('click', () => {
    tool = button.dataset.tool;
    document.querySelectorAll('[data-tool]').forEach((b) => {
      b.classList.toggle('active', b === button);
      b.setAttribute('aria-pressed', String(b === button));
    });
    drawCursor();
  });
}
$('rows').addEventListener('change', resize);
$('cols').addEventListener('change', resize);
$('slip').addEventListener('input', draw);
$('step-reward').addEventListener('change', draw);
$('name').addEventListener('change', draw);
$('save').addEventListener('click', async () => {
  const name = $('name').value.trim();
  const response = await fetch(`/api/maps/${encodeURIComponent(name)}`, {
    method: 'PUT', headers: { 'content-type': 'application/json' }, body: JSON.stringify({ text: text() }),
  });
  const reply = await response.json();
  const status = $('status');
  status.classList.toggle('error', !response.ok);
  status.textContent = response.ok ? `saved "${name}"` : `${reply.field}: ${reply.error}`;
  $('train').hidden = !response.ok;
  $('train').href = `/lab/ppo?env=gridworld&map=${encodeURIComponent(name)}&algo=trpo&hidden_layers=0&learning_rate=0.05`;
});

$('slip').value = state.slip;
$('step-reward').value = state.step_reward;
$('name').value = state.name;
$('rows').value = rows.length;
$('cols').value = rows[0].length;
draw();
