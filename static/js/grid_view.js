// Draws a gridworld: the value of each state as a viridis heatmap (or, for signed values such as
// a reward, `diverging`: blue below zero, white at it, red above), the policy as arrows whose
// length is the action's probability, highlighted states framed, and the agent of the animation.
import { viridis, diverging } from '/static/js/colormap.js';

const ARROWS = [[0, -1], [1, 0], [0, 1], [-1, 0]]; // up, right, down, left

// The [row, column] of each state: states number the non-wall cells row by row.
export function cellsOf(rows) {
  const cells = [];
  rows.forEach((row, r) => [...row].forEach((c, col) => { if (c !== '#') cells.push([r, col]); }));
  return cells;
}

// `layout` is { rows: ["S..", ...] }.
export function createGridView(canvas, layout) {
  const ctx = canvas.getContext('2d');
  const cells = cellsOf(layout.rows);
  const view = { values: null, policy: null, highlighted: [], diverging: false, agent: null, frames: 0 };
  const draw = () => render(ctx, canvas, layout, cells, view);
  return {
    showValues(event) {
      view.values = event.values;
      view.policy = event.policy;
      view.highlighted = event.highlighted || [];
      view.diverging = !!event.diverging;
      canvas.dataset.highlighted = String(view.highlighted.length);
      draw();
    },
    showAgent(frame) { view.agent = frame.state; view.frames += 1; canvas.dataset.frames = String(view.frames); draw(); },
  };
}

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
      ctx.strokeStyle = '#f18f01';
      ctx.lineWidth = Math.max(3, size * 0.08);
      ctx.strokeRect(x + 2, y + 2, size - 5, size - 5);
    }
    if (view.agent === s) {
      ctx.fillStyle = '#d1495b';
      ctx.beginPath();
      ctx.arc(x + size / 2, y + size / 2, size * 0.18, 0, 2 * Math.PI);
      ctx.fill();
    }
  });
}

const LEGEND_WIDTH = 340;
const LEGEND_TICKS = 5;

// A numbered colour bar of the scale the map's values are drawn on: its ends, and for a
// diverging scale the 0 at its middle.
function drawLegend(legend, values, isDiverging) {
  const { colour, range: [lo, hi] } = scaleOf(values, isDiverging);
  const bar = legend.querySelector('canvas');
  const ctx = bar.getContext('2d');
  for (let x = 0; x < bar.width; x += 1) {
    ctx.fillStyle = colour(lo + ((hi - lo) * x) / (bar.width - 1));
    ctx.fillRect(x, 0, 1, bar.height);
  }
  const ticks = Array.from({ length: LEGEND_TICKS }, (_, i) => lo + ((hi - lo) * i) / (LEGEND_TICKS - 1));
  legend.querySelector('.ticks').replaceChildren(...ticks.map((v) => Object.assign(document.createElement('span'), { textContent: String(+v.toPrecision(3)) })));
  legend.hidden = values.length === 0;
}

// A titled map in `container` that draws `show(rows, layers)`, with a numbered legend of its
// colours, making a new canvas when the map changes: for pages whose map follows a chooser.
export function createMapPanel(container, title) {
  const figure = document.createElement('figure');
  const caption = document.createElement('figcaption');
  caption.textContent = title;
  const legend = Object.assign(document.createElement('div'), { className: 'legend', hidden: true });
  legend.append(Object.assign(document.createElement('canvas'), { width: LEGEND_WIDTH, height: 10 }), Object.assign(document.createElement('div'), { className: 'ticks' }));
  figure.append(caption);
  container.append(figure);
  let shown = null;
  let view = null;
  return {
    show(rows, layers) {
      if (rows !== shown) {
        const canvas = Object.assign(document.createElement('canvas'), { width: 340, height: Math.round(340 * rows.length / rows[0].length) });
        figure.replaceChildren(caption, canvas, legend);
        view = createGridView(canvas, { rows });
        shown = rows;
      }
      view.showValues(layers);
      drawLegend(legend, layers.values || [], !!layers.diverging);
    },
  };
}
