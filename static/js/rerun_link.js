// "Open in Rerun": the web viewer this server hosts. On the server's own machine it connects to
// the live proxy, named with the run's recording id (the run id); elsewhere it opens the run's
// recording file, whose key keeps it private (the proxy would show every session's runs).
const links = fetch('/api/rerun').then((response) => response.json()).catch(() => null);

// A recording file of this server; the key opens it without the cookie, since the viewer, on
// another port, fetches it with none.
export const recordingFile = (id, key) => `/recordings/${id}.rrd${key ? `?key=${key}` : ''}`;

// The viewer opening that file.
export function recordingInViewer(viewer, id, key) {
  return `${viewer}/?url=${encodeURIComponent(location.origin + recordingFile(id, key))}`;
}

async function recordingKey(runId) {
  const { recordings } = await (await fetch('/api/recordings')).json();
  return recordings.find((r) => r.recording.id === runId)?.recording.key;
}

export async function showRerunLink(anchor, runId) {
  const rerun = await links;
  if (!rerun) {
    anchor.hidden = true;
    return;
  }
  anchor.href = rerun.live
    ? `${rerun.viewer}/?url=${encodeURIComponent(rerun.proxy)}&recording_id=${encodeURIComponent(runId)}`
    : recordingInViewer(rerun.viewer, runId, await recordingKey(runId));
  anchor.dataset.recordingId = runId;
  anchor.title = rerun.live ? `recording ${runId} on ${rerun.proxy}` : `the recording of ${runId}`;
  anchor.hidden = false;
}

// A finished recording (an exact lab's answer): the viewer opening its file, or the file itself
// when this server hosts no viewer.
export async function showRecordingLink(anchor, recording) {
  const rerun = await links;
  anchor.href = rerun ? recordingInViewer(rerun.viewer, recording.id, recording.key) : recordingFile(recording.id, recording.key);
  anchor.textContent = rerun ? `open “${recording.name}” in Rerun` : `download “${recording.name}”`;
  anchor.dataset.recordingId = recording.id;
  anchor.hidden = false;
}
