// The saved demonstrations of the page's environment and map, as boxes to tick. The ticked ids
// live in `state.demos` (comma-separated, so in the URL); `save()` writes the state back.
export const chosenDemonstrations = (state) => (state.demos ? state.demos.split(',').map(Number) : []);

// What a run request adds for them: the ticked ids, or nothing (the scripted expert's).
export function demonstrationsField(state) {
  const ids = chosenDemonstrations(state);
  return ids.length ? { demonstrations: ids } : {};
}

// The picker in `container`; if the list cannot be read, the container says why.
export function offerDemonstrations(container, state, save, texts) {
  showDemonstrationPicker(container, state, save, texts).catch((error) => { container.textContent = error.message; });
}

export async function showDemonstrationPicker(container, state, save, texts) {
  const response = await fetch('/api/demonstrations');
  const { demonstrations } = await response.json();
  const fitting = demonstrations.filter((d) => d.env === state.env && (state.env === 'cartpole' || d.map_name === state.map));
  const picked = new Set(chosenDemonstrations(state));
  const heading = document.createElement('p');
  heading.textContent = fitting.length ? texts.some : texts.none;
  const boxes = fitting.map((d) => {
    const box = Object.assign(document.createElement('input'), { type: 'checkbox', value: String(d.id), checked: picked.has(d.id) });
    box.dataset.demonstration = String(d.id);
    return box;
  });
  for (const box of boxes) {
    box.addEventListener('change', () => {
      state.demos = boxes.filter((b) => b.checked).map((b) => b.value).join(',');
      save();
    });
  }
  const labels = boxes.map((box, i) => {
    const d = fitting[i];
    const label = document.createElement('label');
    label.append(box, ` ${d.name} (${d.recorded_by}, ${d.steps} steps, return ${+d.episode_return.toFixed(3)})`);
    return label;
  });
  container.replaceChildren(heading, ...labels);
}
