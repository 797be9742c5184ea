// The preset bar of a lab: one click loads a prepared experiment; the current configuration
// can be saved under a name of one's own.
import { postJson } from '/static/js/ws_client.js';

export async function createPresetBar(container, lab) {
  const bar = document.createElement('div');
  bar.className = 'presets';
  container.append(bar);
  const response = await fetch(`/api/presets/${lab}`);
  const { presets } = await response.json();
  for (const preset of presets) {
    const link = document.createElement('a');
    link.href = `${location.pathname}?${preset.query}`;
    link.textContent = preset.name;
    link.className = preset.builtin ? 'preset builtin' : 'preset';
    bar.append(link);
  }
  const name = Object.assign(document.createElement('input'), { placeholder: 'name this setup', size: 16 });
  const save = Object.assign(document.createElement('button'), { textContent: 'save as preset' });
  const note = Object.assign(document.createElement('span'), { className: 'status' });
  save.addEventListener('click', async () => {
    try {
      await postJson(`/api/presets/${lab}`, { name: name.value, query: location.search.slice(1) });
      note.textContent = `saved "${name.value}"`;
    } catch (error) {
      note.textContent = error.message;
    }
  });
  bar.append(name, save, note);
}
