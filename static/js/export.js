// Export: the runs of a page and a PNG of its charts, downloaded as one zip bundle.
const TILE = { width: 360, height: 230 };

// Draws every chart canvas under `container` into one image, with its title.
function chartsImage(container) {
  const charts = [...container.querySelectorAll('.chart')];
  const columns = Math.min(3, Math.max(1, charts.length));
  const image = document.createElement('canvas');
  image.width = columns * TILE.width;
  image.height = Math.ceil(charts.length / columns) * TILE.height;
  const ctx = image.getContext('2d');
  ctx.fillStyle = 'white';
  ctx.fillRect(0, 0, image.width, image.height);
  charts.forEach((chart, i) => {
    const [x, y] = [(i % columns) * TILE.width, Math.floor(i / columns) * TILE.height];
    ctx.fillStyle = 'black';
    ctx.font = '15px system-ui';
    ctx.fillText(chart.dataset.chart, x + 8, y + 18);
    const plot = chart.querySelector('canvas');
    if (plot) ctx.drawImage(plot, x, y + 24, TILE.width - 10, TILE.height - 30);
  });
  return image.toDataURL('image/png');
}

export async function downloadBundle(runIds, chartsContainer) {
  const response = await fetch('/api/bundle', {
    method: 'POST', headers: { 'content-type': 'application/json' },
    body: JSON.stringify({ runs: runIds, charts_png: chartsImage(chartsContainer) }),
  });
  if (!response.ok) {
    const error = await response.json().catch(() => ({}));
    throw new Error(error.error || response.statusText);
  }
  const blob = await response.blob();
  const link = document.createElement('a');
  link.href = URL.createObjectURL(blob);
  link.download = /filename="([^"]+)"/.exec(response.headers.get('content-disposition') || '')?.[1] || 'policylab.zip';
  link.click();
  URL.revokeObjectURL(link.href);
}
