// Line charts on uPlot, with vertical marks where a parameter was changed.
import uPlot from '/static/vendor/uplot-1.6.32/uPlot.esm.js';
import { SERIES_COLOURS as PALETTE, MARK_COLOUR } from '/static/js/colormap.js';

function markPlugin(marks) {
  return {
    hooks: {
      draw: [(u) => {
        const { ctx } = u;
        ctx.save();
        // Black and dashed, where every series is coloured and solid.
        ctx.strokeStyle = MARK_COLOUR;
        ctx.fillStyle = MARK_COLOUR;
        ctx.lineWidth = devicePixelRatio;
        ctx.setLineDash([4, 3]);
        ctx.font = `${12 * devicePixelRatio}px system-ui`;
        for (const mark of marks) {
          const at = u.valToPos(mark.x, 'x', true);
          if (at < u.bbox.left || at > u.bbox.left + u.bbox.width) continue;
          // On a pixel's centre (inside the plot), so that the thin line is black, not smeared grey.
          const x = Math.min(Math.round(at), u.bbox.left + u.bbox.width - 1) + 0.5;
          ctx.beginPath();
          ctx.moveTo(x, u.bbox.top);
          ctx.lineTo(x, u.bbox.top + u.bbox.height);
          ctx.stroke();
          ctx.fillText(mark.label, x + 3, u.bbox.top + 12 * devicePixelRatio);
        }
        ctx.restore();
      }],
    },
  };
}

const lastOf = (column) => column.findLast((v) => v !== null && v !== undefined) ?? null;

// A chart in words, for a screen reader: what it plots against what, and where each series is
// now (the chart's legend holds the values under the pointer).
function describe(plot, title) {
  const [xs, ...columns] = plot.data;
  const ends = plot.series.slice(1)
    .map((series, i) => [series.label, lastOf(columns[i] || [])])
    .filter(([, value]) => value !== null)
    .map(([label, value]) => `${label} ${+value.toPrecision(3)}`);
  const canvas = plot.ctx.canvas;
  canvas.setAttribute('role', 'img');
  canvas.setAttribute('aria-label', xs.length ? `${title}: ${xs.length} points against ${plot.series[0].label}, the last at ${+lastOf(xs).toPrecision(4)}: ${ends.join(', ')}` : `${title}: nothing yet`);
}

// The titled box a chart lives in, added to `container`.
function chartBox(container, title, className) {
  const box = document.createElement('div');
  box.className = className;
  box.dataset.chart = title;
  const heading = document.createElement('h3');
  heading.textContent = title;
  box.append(heading);
  container.append(box);
  return box;
}

// A chart of one or more series against env steps.
export function createChart(container, title, seriesNames, xLabel = 'env steps') {
  const box = chartBox(container, title, 'chart');
  const data = [[], ...seriesNames.map(() => [])];
  const marks = [];
  const plot = new uPlot({
    width: 330, height: 180,
    scales: { x: { time: false } },
    legend: { show: seriesNames.length > 1 },
    series: [{ label: xLabel }, ...seriesNames.map((name, i) => ({ label: name, stroke: PALETTE[i % PALETTE.length], width: 2 }))],
    plugins: [markPlugin(marks)],
  }, data, box);
  // The plotted data, for tests that compare what is drawn with the server's numbers.
  box.plot = plot;
  let pending = false;
  const redraw = () => {
    if (pending) return;
    pending = true;
    requestAnimationFrame(() => { pending = false; plot.setData(data); describe(plot, title); });
  };
  describe(plot, title);
  return {
    element: box,
    marks,
    points: () => data[0].length,
    push(x, values) {
      data[0].push(x);
      values.forEach((v, i) => data[i + 1].push(v ?? null));
      box.dataset.points = String(data[0].length);
      redraw();
    },
    mark(x, label) {
      marks.push({ x, label });
      box.dataset.marks = String(marks.length);
      redraw();
    },
    clear() {
      data.forEach((column) => { column.length = 0; });
      marks.length = 0;
      box.dataset.marks = '0';
      redraw();
    },
  };
}

// Shaded x-ranges behind a chart's lines, each [from, to], from `ranges()` at every draw.
function shadePlugin(ranges, colour) {
  return {
    hooks: {
      drawAxes: [(u) => {
        const { ctx } = u;
        ctx.save();
        ctx.fillStyle = colour;
        for (const [from, to] of ranges()) {
          const left = Math.max(u.bbox.left, u.valToPos(from, 'x', true));
          const right = Math.min(u.bbox.left + u.bbox.width, u.valToPos(to, 'x', true));
          if (right > left) ctx.fillRect(left, u.bbox.top, right - left, u.bbox.height);
        }
        ctx.restore();
      }],
    },
  };
}

// A chart of whole curves against any x (a step size, a horizon, a ratio), replaced at once by
// `set`. Options: `logX`, `logY` (values <= 0 left out), `bars` (a histogram), `points` (markers without lines),
// `shade: { colour, ranges: () => [[from, to], ...] }` and `yRange: () => [min, max]` (for a
// series that would otherwise flatten the others).
// Tick labels to two significant digits: uPlot's own round 0.0001 (on a log axis) or steps of
// 1e-8 (a parameter such as adam_eps) to 0.
const READABLE_LABELS = { values: (u, splits) => splits.map((v) => (v == null ? '' : String(+v.toPrecision(2)))) };

export function createXYChart(container, title, xLabel, seriesNames, options = {}) {
  const box = chartBox(container, title, 'chart');
  const path = options.bars ? uPlot.paths.bars({ size: [0.95] }) : undefined;
  const series = seriesNames.map((name, i) => ({
    label: name,
    stroke: PALETTE[i % PALETTE.length],
    width: options.points ? 0 : 2,
    ...(path ? { paths: path, fill: `${PALETTE[i % PALETTE.length]}88` } : {}),
    ...(options.points ? { paths: () => null, points: { show: true, size: 7 } } : {}),
  }));
  const plot = new uPlot({
    width: 330, height: 200,
    scales: {
      x: { time: false, ...(options.logX ? { distr: 3 } : {}) },
      ...(options.yRange ? { y: { range: () => options.yRange() } } : {}),
      ...(options.logY ? { y: { distr: 3 } } : {}),
    },
    axes: [READABLE_LABELS, READABLE_LABELS],
    series: [{ label: xLabel }, ...series],
    plugins: options.shade ? [shadePlugin(options.shade.ranges, options.shade.colour)] : [],
  }, [[], ...seriesNames.map(() => [])], box);
  box.plot = plot;
  describe(plot, title);
  return {
    element: box,
    set(xs, columns) {
      plot.setData([xs, ...columns]);
      describe(plot, title);
      box.dataset.points = String(xs.length);
    },
  };
}

// Median and interquartile band per group of runs, against env steps: one line and one shaded
// band per configuration of a comparison or seed sweep.
export function createBandChart(container, title, groupNames) {
  const box = chartBox(container, title, 'chart wide');
  const series = [{ label: 'env steps' }];
  const bands = [];
  groupNames.forEach((name, g) => {
    const colour = PALETTE[g % PALETTE.length];
    const base = series.length;
    series.push({ label: `${name} (median)`, stroke: colour, width: 2 },
      { label: `${name} q1`, stroke: 'transparent', show: true }, { label: `${name} q3`, stroke: 'transparent' });
    bands.push({ series: [base + 2, base + 1], fill: `${colour}33` });
  });
  const plot = new uPlot({ width: 680, height: 260, scales: { x: { time: false } }, series, bands }, [[]], box);
  box.plot = plot;
  describe(plot, title);
  // runs[g][seed] = [[steps, value], ...]
  const runs = groupNames.map(() => []);
  let pending = false;
  const redraw = () => {
    if (pending) return;
    pending = true;
    requestAnimationFrame(() => {
      pending = false;
      const data = aggregate(runs);
      plot.setData(data);
      describe(plot, title);
      box.dataset.points = String(data[0].length);
    });
  };
  return {
    element: box,
    push(group, seed, x, value) {
      (runs[group][seed] ||= []).push([x, value]);
      redraw();
    },
  };
}

function quantile(sorted, q) {
  if (!sorted.length) return null;
  const position = q * (sorted.length - 1);
  const [lo, hi] = [Math.floor(position), Math.ceil(position)];
  return sorted[lo] + (sorted[hi] - sorted[lo]) * (position - lo);
}

// Aligns every run on the env-step grid of the union of their points (each run holds its last
// value between its own points) and takes the quartiles across seeds at each step.
function aggregate(runs) {
  const xs = [...new Set(runs.flat().flat().map(([x]) => x))].sort((a, b) => a - b);
  const columns = [xs];
  for (const group of runs) {
    const [median, q1, q3] = [[], [], []];
    for (const x of xs) {
      const values = group.filter(Boolean).map((points) => latestAt(points, x)).filter((v) => v !== null).sort((a, b) => a - b);
      median.push(quantile(values, 0.5));
      q1.push(quantile(values, 0.25));
      q3.push(quantile(values, 0.75));
    }
    columns.push(median, q1, q3);
  }
  return columns;
}

function latestAt(points, x) {
  let value = null;
  for (const [px, pv] of points) {
    if (px > x) break;
    value = pv;
  }
  return value;
}
