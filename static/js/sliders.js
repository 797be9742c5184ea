// Sliders bound to a parameter schema entry (name, kind, default, min, max, help, live).
const LOG_SCALED = new Set(['learning_rate', 'beta', 'd_targ', 'max_kl', 'target_kl']);

function format(value) {
  const magnitude = Math.abs(value);
  return magnitude !== 0 && (magnitude < 0.01 || magnitude >= 1e4) ? value.toExponential(2) : String(+value.toFixed(4));
}

// Maps a slider position in [0, 1000] to a value of the parameter, and back.
function scaleFor(spec) {
  if (LOG_SCALED.has(spec.name) && spec.min > 0) {
    const [lo, hi] = [Math.log(spec.min), Math.log(spec.max)];
    return { toValue: (p) => Math.exp(lo + (hi - lo) * p / 1000), toPosition: (v) => 1000 * (Math.log(v) - lo) / (hi - lo) };
  }
  const snap = spec.kind === 'float' ? (v) => v : Math.round;
  return {
    toValue: (p) => snap(spec.min + (spec.max - spec.min) * p / 1000),
    toPosition: (v) => 1000 * (v - spec.min) / (spec.max - spec.min),
  };
}

// A checkbox for a flag (0 or 1).
function createCheckbox(container, spec, value, onChange) {
  const box = document.createElement('label');
  box.className = 'slider';
  box.dataset.param = spec.name;
  const input = document.createElement('input');
  input.type = 'checkbox';
  input.name = spec.name;
  input.checked = value === 1;
  input.addEventListener('change', () => onChange(spec.name, input.checked ? 1 : 0));
  box.append(input, ` ${spec.name}${spec.live ? '' : ' (at start)'}: ${spec.help}`);
  container.append(box);
  return { element: box, set: (v) => { input.checked = v === 1; }, value: () => (input.checked ? 1 : 0) };
}

// A control for `spec`, starting at `value`; `onChange(name, value)` fires when it is released.
export function createControl(container, spec, value, onChange) {
  return spec.kind === 'flag' ? createCheckbox(container, spec, value, onChange) : createSlider(container, spec, value, onChange);
}

function createSlider(container, spec, value, onChange) {
  const box = document.createElement('div');
  box.className = 'slider';
  box.dataset.param = spec.name;
  const scale = scaleFor(spec);
  const input = document.createElement('input');
  input.type = 'range';
  input.min = 0; input.max = 1000; input.step = 1;
  input.name = spec.name;
  const label = document.createElement('span');
  label.className = 'value';
  const set = (v) => { input.value = scale.toPosition(v); label.textContent = format(v); };
  set(value);
  input.addEventListener('input', () => { label.textContent = format(scale.toValue(+input.value)); });
  input.addEventListener('change', () => onChange(spec.name, scale.toValue(+input.value)));
  const name = document.createElement('span');
  name.className = 'name';
  name.textContent = spec.name + (spec.live ? '' : ' (at start)');
  const help = document.createElement('div');
  help.className = 'help';
  help.textContent = spec.help;
  box.append(name, label, input, help);
  container.append(box);
  return { element: box, set, value: () => scale.toValue(+input.value) };
}
