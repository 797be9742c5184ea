// The runs a page starts: create, connect, control, stop. Leaving or reloading the page stops
// every run it started, unless the user ticked the page's "keep running" box (#keep-runs).
import { connectRun, postJson } from '/static/js/ws_client.js';
import { showRerunLink } from '/static/js/rerun_link.js';

function stopOnServer(id) {
  // keepalive lets the request finish while the page unloads.
  return fetch(`/api/runs/${id}/control`, {
    method: 'POST', headers: { 'content-type': 'application/json' }, body: '{"action":"stop"}', keepalive: true,
  }).catch(() => {});
}

export function createRunSession() {
  const sockets = new Map();
  const keep = document.getElementById('keep-runs');
  window.addEventListener('pagehide', () => {
    if (keep && keep.checked) return;
    for (const id of sockets.keys()) stopOnServer(id);
  });
  return {
    // Starts a run of `body`, at the page's chosen training speed (#train-delay) from its first
    // step, and dispatches its events to `handlers` by type.
    async start(body, handlers) {
      const delay = document.getElementById('train-delay');
      const paced = delay ? { ...body, train_delay_ms: +delay.value } : body;
      const created = await postJson('/api/runs', paced);
      sockets.set(created.id, connectRun(created.id, handlers));
      return created;
    },
    control(id, action, value) {
      sockets.get(id)?.send(value === undefined ? { action } : { action, value });
    },
    setParam(id, name, value) {
      sockets.get(id)?.send({ action: 'set', name, value });
    },
    // A slider moved while run `id` trains (none: no run): a live parameter goes to the run at
    // once, any other waits for the next run. What happened, for the page's status line.
    changeParam(id, spec, value) {
      if (!id) return '';
      if (!spec.live) return `${spec.name} applies to the next run`;
      this.setParam(id, spec.name, value);
      return `asking to set ${spec.name} = ${value}`;
    },
    stop(id) {
      const socket = sockets.get(id);
      if (!socket) return;
      stopOnServer(id);
      socket.close();
      sockets.delete(id);
    },
    stopAll() {
      for (const id of [...sockets.keys()]) this.stop(id);
    },
    ids() { return [...sockets.keys()]; },
  };
}

// What a lab page shows once its run is created: the run id on `root`, the bundle button
// (#export) and the "Open in Rerun" link (#open-rerun).
export function showStarted(root, created) {
  root.dataset.run = created.id;
  document.getElementById('export').disabled = false;
  showRerunLink(document.getElementById('open-rerun'), created.id);
}
