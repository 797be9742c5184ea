// "Open in Rerun": the web viewer this server hosts, connected to its live proxy and named
// with the run's recording id (the run id).
const links = fetch('/api/rerun').then((response) => response.json()).catch(() => null);

export async function showRerunLink(anchor, runId) {
  const rerun = await links;
  if (!rerun) {
    anchor.hidden = true;
    return;
  }
  anchor.href = `${rerun.viewer}/?url=${encodeURIComponent(rerun.proxy)}&recording_id=${encodeURIComponent(runId)}`;
  anchor.dataset.recordingId = runId;
  anchor.title = `recording ${runId} on ${rerun.proxy}`;
  anchor.hidden = false;
}
