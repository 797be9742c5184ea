// Line charts on uPlot, with vertical marks where a parameter was changed.
import uPlot from '/static/vendor/uplot-1.6.32/uPlot.esm.js';

const PALETTE = ['#0b62a4', '#d1495b', '#2e933c', '#edae49', '#6a4c93'];

function markPlugin(marks) {
  return {
    hooks: {
      draw: [(u) => {
        const { ctx } = u;
        ctx.save();
        ctx.strokeStyle = '#d1495b';
        ctx.fillStyle = '#d1495b';
        ctx.setLineDash([4, 3]);
        ctx.font = `${12 * devicePixelRatio}px system-ui`;
        for (const mark of marks) {
          const x = u.valToPos(mark.x, 'x', true);
          if (x < u.bbox.left || x > u.bbox.left + u.bbox.width) continue;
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

// A chart of one or more series against env steps.
export function createChart(container, title, seriesNames) {
  const box = document.createElement('div');
  box.className = 'chart';
  box.dataset.chart = title;
  const heading = document.createElement('h3');
  heading.textContent = title;
  box.append(heading);
  container.append(box);
  const data = [[], ...seriesNames.map(() => [])];
  const marks = [];
  const plot = new uPlot({
    width: 330, height: 180,
    scales: { x: { time: false } },
    legend: { show: seriesNames.length > 1 },
    series: [{ label: 'env steps' }, ...seriesNames.map((name, i) => ({ label: name, stroke: PALETTE[i % PALETTE.length], width: 2 }))],
    plugins: [markPlugin(marks)],
  }, data, box);
  let pending = false;
  const redraw = () => {
    if (pending) return;
    pending = true;
    requestAnimationFrame(() => { pending = false; plot.setData(data); });
  };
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
