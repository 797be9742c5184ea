// Draws a gridworld: the value of each state as a viridis heatmap (or, for signed values such as
// a reward, `diverging`: blue below zero, white at it, red above), the policy as arrows whose
// length is the action's probability, highlighted states framed, and the agent of the animation.
import { viridis, diverging, OKABE_ITO } from '/static/js/colormap.js';

const ARROWS = [[0, -1], [1, 0], [0, 1], [-1, 0]]; // up, right, down, left

// The [row, column] of each state: states number the non-wall cells row by row.
export function cellsOf(rows) {
  const cells = [];
  rows.forEach((row, r) => [...row].forEach((c, col) => { if (c !== '#') cells.push([r, col]); }));
  return cells;
}

// `layout` is { rows: ["S..", ...] }. Beside the canvas, the view keeps its readout: a numbered
// legend of the colours and, on demand, the numbers as a table.
export function createGridView(canvas, layout) {
  const ctx = canvas.getContext('2d');
  const cells = cellsOf(layout.rows);
  const view = { values: null, policy: null, highlighted: [], diverging: false, agent: null, frames: 0 };
  const readout = readoutOf(canvas);
  canvas.setAttribute('role', 'img');
  const draw = () => {
    render(ctx, canvas, layout, cells, view);
    canvas.setAttribute('aria-label', describe(layout.rows, cells, view));
  };
  readout.table.onOpen = () => fillTable(readout.table, layout.rows, view.values);
  return {
    showValues(event) {
      view.values = event.values;
      view.policy = event.policy;
      view.highlighted = event.highlighted || [];
      view.diverging = !!event.diverging;
      canvas.dataset.highlighted = String(view.highlighted.length);
      draw();
      drawLegend(readout.legend, view.values || [], view.diverging);
      readout.table.hidden = !view.values?.length;
      if (readout.table.open) readout.table.onOpen();
    },
    showAgent(frame) { view.agent = frame.state; view.frames += 1; canvas.dataset.frames = String(view.frames); draw(); },
    // Takes the readout away with the view, when the canvas is given to another drawing.
    destroy() { readout.element.remove(); },
  };
}

// The map in words: its size, where the start and goals are, the range of its numbers and the
// agent's cell, for a screen reader (the table holds every number).
function describe(rows, cells, view) {
  const where = (kind) => cells.filter(([r, c]) => rows[r][c] === kind).map(([r, c]) => `row ${r + 1} column ${c + 1}`);
  const parts = [`gridworld of ${rows.length} rows and ${rows[0].length} columns`];
  const [starts, goals, pits] = [where('S'), where('G'), where('X')];
  if (starts.length) parts.push(`start at ${starts.join(', ')}`);
  if (goals.length) parts.push(`goal at ${goals.join(', ')}`);
  if (pits.length) parts.push(`pit at ${pits.join(', ')}`);
  if (view.values?.length) parts.push(`numbers from ${readable(Math.min(...view.values))} to ${readable(Math.max(...view.values))}, in the table below`);
  if (view.policy) parts.push("the policy's arrows drawn in each cell");
  if (view.highlighted.length) parts.push(`${view.highlighted.length} states framed`);
  if (Number.isInteger(view.agent) && cells[view.agent]) parts.push(`the agent at row ${cells[view.agent][0] + 1} column ${cells[view.agent][1] + 1}`);
  return parts.join('; ');
}

const readable = (v) => String(+v.toPrecision(3));

// The colour scale of `values`: viridis from the least to the greatest (0 included), or
// diverging, symmetric about 0 and white there; `range` is the [low, high] its legend spans.
function scaleOf(values, isDiverging) {
  const [lo, hi] = [Math.min(...values, 0), Math.max(...values, 0)];
  if (isDiverging) {
    const extent = Math.max(-lo, hi);
    return { colour: (v) => diverging(extent > 0 ? v / extent : 0), range: [-extent, extent] };
  }
  return { colour: (v) => viridis(hi > lo ? (v - lo) / (hi - lo) : 0.5), range: [lo, hi] };
}

function render(ctx, canvas, layout, cells, view) {
  const rows = layout.rows.length;
  const cols = layout.rows[0].length;
  const size = Math.min(canvas.width / cols, canvas.height / rows);
  ctx.clearRect(0, 0, canvas.width, canvas.height);
  const values = view.values || [];
  const { colour } = scaleOf(values, view.diverging);
  layout.rows.forEach((row, r) => [...row].forEach((c, col) => {
    ctx.fillStyle = c === '#' ? '#333' : '#ddd';
    ctx.fillRect(col * size, r * size, size - 1, size - 1);
  }));
  cells.forEach(([r, col], s) => {
    const x = col * size;
    const y = r * size;
    if (values.length) {
      ctx.fillStyle = colour(values[s]);
      ctx.fillRect(x, y, size - 1, size - 1);
    }
    const kind = layout.rows[r][col];
    if (kind !== '.') {
      ctx.fillStyle = 'white';
      ctx.font = `bold ${size * 0.35}px system-ui`;
      ctx.fillText(kind, x + 4, y + size * 0.38);
    }
    if (view.policy && kind !== 'G' && kind !== 'X') {
      ctx.strokeStyle = 'white';
      ctx.lineWidth = 2;
      view.policy[s].forEach((p, a) => {
        const [dx, dy] = ARROWS[a];
        const [cx, cy] = [x + size / 2, y + size / 2];
        const [tx, ty] = [cx + dx * p * size * 0.45, cy + dy * p * size * 0.45];
        ctx.beginPath();
        ctx.moveTo(cx, cy);
        ctx.lineTo(tx, ty);
        // A head on arrows long enough to read as a direction from the back of the room.
        if (p > 0.2) {
          const head = size * 0.08;
          ctx.moveTo(tx - dx * head - dy * head, ty - dy * head - dx * head);
          ctx.lineTo(tx, ty);
          ctx.lineTo(tx - dx * head + dy * head, ty - dy * head + dx * head);
        }
        ctx.stroke();
      });
    }
    if (view.highlighted.includes(s)) {
      ctx.strokeStyle = OKABE_ITO.orange;
      ctx.lineWidth = Math.max(3, size * 0.08);
      ctx.strokeRect(x + 2, y + 2, size - 5, size - 5);
    }
    if (view.agent === s) {
      ctx.fillStyle = OKABE_ITO.vermillion;
      ctx.beginPath();
      ctx.arc(x + size / 2, y + size / 2, size * 0.18, 0, 2 * Math.PI);
      ctx.fill();
    }
  });
}

const LEGEND_WIDTH = 340;
const LEGEND_TICKS = 5;

// The legend and table after `canvas`, made the first time a view draws on it.
function readoutOf(canvas) {
  const next = canvas.nextElementSibling;
  if (next?.classList.contains('map-readout')) return { element: next, legend: next.querySelector('.legend'), table: next.querySelector('details') };
  const legend = Object.assign(document.createElement('div'), { className: 'legend', hidden: true });
  const bar = Object.assign(document.createElement('canvas'), { width: LEGEND_WIDTH, height: 10 });
  bar.setAttribute('aria-hidden', 'true');
  legend.append(bar, Object.assign(document.createElement('div'), { className: 'ticks' }));
  const table = Object.assign(document.createElement('details'), { className: 'map-table', hidden: true });
  table.append(Object.assign(document.createElement('summary'), { textContent: "this map's numbers as a table" }), document.createElement('table'));
  table.addEventListener('toggle', () => { if (table.open) table.onOpen(); });
  const readout = Object.assign(document.createElement('div'), { className: 'map-readout' });
  readout.append(legend, table);
  canvas.after(readout);
  return { element: readout, legend, table };
}

// A numbered colour bar of the scale the map's values are drawn on: its ends, and for a
// diverging scale the 0 at its middle.
function drawLegend(legend, values, isDiverging) {
  legend.hidden = values.length === 0;
  if (legend.hidden) return;
  const { colour, range: [lo, hi] } = scaleOf(values, isDiverging);
  const bar = legend.querySelector('canvas');
  const ctx = bar.getContext('2d');
  for (let x = 0; x < bar.width; x += 1) {
    ctx.fillStyle = colour(lo + ((hi - lo) * x) / (bar.width - 1));
    ctx.fillRect(x, 0, 1, bar.height);
  }
  const ticks = Array.from({ length: LEGEND_TICKS }, (_, i) => lo + ((hi - lo) * i) / (LEGEND_TICKS - 1));
  legend.querySelector('.ticks').replaceChildren(...ticks.map((v) => Object.assign(document.createElement('span'), { textContent: readable(v) })));
}

// The map's numbers, a row of the table per row of the map; walls say so.
function fillTable(details, rows, values) {
  const table = details.querySelector('table');
  const head = document.createElement('tr');
  head.append(Object.assign(document.createElement('th'), { textContent: 'row' }), ...[...rows[0]].map((_, c) => Object.assign(document.createElement('th'), { scope: 'col', textContent: `column ${c + 1}` })));
  let state = 0;
  const body = rows.map((row, r) => {
    const tr = document.createElement('tr');
    tr.append(Object.assign(document.createElement('th'), { scope: 'row', textContent: String(r + 1) }));
    for (const kind of row) {
      const text = kind === '#' ? 'wall' : `${kind === '.' ? '' : `${kind} `}${readable(values[state++])}`;
      tr.append(Object.assign(document.createElement('td'), { textContent: text }));
    }
    return tr;
  });
  table.replaceChildren(head, ...body);
}

// A titled map in `container` that draws `show(rows, layers)`, making a new canvas when the map
// changes: for pages whose map follows a chooser.
export function createMapPanel(container, title) {
  const figure = document.createElement('figure');
  const caption = document.createElement('figcaption');
  caption.textContent = title;
  figure.append(caption);
  container.append(figure);
  let shown = null;
  let view = null;
  return {
    show(rows, layers) {
      if (rows !== shown) {
        const canvas = Object.assign(document.createElement('canvas'), { width: 340, height: Math.round(340 * rows.length / rows[0].length) });
        figure.replaceChildren(caption, canvas);
        view = createGridView(canvas, { rows });
        shown = rows;
      }
      view.showValues(layers);
    },
  };
}
