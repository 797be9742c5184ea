// A WebSocket of this server at `path`: JSON messages in, dispatched by their type; JSON out.
export function openSocket(path, handlers) {
  const scheme = location.protocol === 'https:' ? 'wss' : 'ws';
  const socket = new WebSocket(`${scheme}://${location.host}${path}`);
  socket.addEventListener('message', (message) => {
    const event = JSON.parse(message.data);
    const handler = handlers[event.type];
    if (handler) handler(event);
  });
  socket.addEventListener('close', () => handlers.closed && handlers.closed());
  // Controls sent while the socket still connects wait for it, in order: a page may send one
  // the moment its run is created.
  const waiting = [];
  socket.addEventListener('open', () => {
    for (const text of waiting.splice(0)) socket.send(text);
    if (handlers.opened) handlers.opened();
  });
  return {
    send(control) {
      const text = JSON.stringify(control);
      if (socket.readyState === WebSocket.CONNECTING) waiting.push(text);
      else if (socket.readyState === WebSocket.OPEN) socket.send(text);
    },
    close() { socket.close(); },
  };
}

// Announced on the window when the server may hold new evidence for homework (a run ended,
// something was saved): the homework panel checks its tasks again.
export const EVIDENCE_EVENT = 'policylab:evidence';
const evidenceChanged = () => window.dispatchEvent(new Event(EVIDENCE_EVENT));

export async function postJson(url, body) {
  const response = await fetch(url, { method: 'POST', headers: { 'content-type': 'application/json' }, body: JSON.stringify(body) });
  const data = await response.json().catch(() => ({}));
  if (!response.ok) throw new Error(data.error ? `${data.field}: ${data.error} (allowed: ${data.allowed})` : response.statusText);
  evidenceChanged();
  return data;
}

const OVER = ['finished', 'stopped', 'failed'];

// The WebSocket of one run: events in, dispatched by type; controls out.
export function connectRun(runId, handlers) {
  const state = (event) => {
    if (OVER.includes(event.state)) evidenceChanged();
    if (handlers.state) handlers.state(event);
  };
  return openSocket(`/api/runs/${runId}/ws`, { ...handlers, state });
}
