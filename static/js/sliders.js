// Sliders bound to a parameter schema entry (name, kind, default, min, max, help, live).

function format(value) {
  const magnitude = Math.abs(value);
  return magnitude !== 0 && (magnitude < 0.01 || magnitude >= 1e4) ? value.toExponential(2) : String(+value.toFixed(4));
}

// The smallest value a log-scaled slider reaches above 0: the minimum, or for a range that
// starts at 0, the lesser of a ten-thousandth of the maximum and a tenth of the default.
function logFloor(spec) {
  if (spec.min > 0) return spec.min;
  return Math.min(spec.max * 1e-4, spec.default > 0 ? spec.default / 10 : Infinity);
}

// A range spanning two decades or more (from its minimum, or from its default when it starts
// at 0) moves on a log scale, so that every decade gets its share of the slider.
export function isLogScaled(spec) {
  const reference = spec.min > 0 ? spec.min : spec.default;
  return spec.kind !== 'flag' && (reference <= 0 || spec.max / reference >= 100) && spec.max > 0;
}

// Maps a slider position in [0, 1000] to a value of the parameter, and back. On a log scale
// that starts at 0, position 0 is 0 itself.
export function scaleFor(spec) {
  const clamp = (v) => Math.min(spec.max, Math.max(spec.min, v));
  const snap = spec.kind === 'float' ? clamp : (v) => clamp(Math.round(v));
  if (isLogScaled(spec)) {
    const [lo, hi] = [Math.log(logFloor(spec)), Math.log(spec.max)];
    const zeroNotch = spec.min === 0 ? 1 : 0;
    const span = 1000 - zeroNotch;
    return {
      toValue: (p) => (p < zeroNotch ? 0 : snap(Math.exp(lo + (hi - lo) * (p - zeroNotch) / span))),
      toPosition: (v) => (v <= 0 ? 0 : zeroNotch + span * Math.max(0, Math.log(v) - lo) / (hi - lo)),
    };
  }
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

// Numbers the sliders, so that each has its own id for its label (a page may show a parameter twice).
let sliders = 0;

function createSlider(container, spec, value, onChange) {
  const box = document.createElement('div');
  box.className = 'slider';
  box.dataset.param = spec.name;
  const scale = scaleFor(spec);
  const input = document.createElement('input');
  input.type = 'range';
  input.min = 0; input.max = 1000; input.step = 1;
  input.name = spec.name;
  sliders += 1;
  input.id = `param-${spec.name}-${sliders}`;
  const name = Object.assign(document.createElement('label'), { className: 'name', htmlFor: input.id });
  name.textContent = spec.name + (spec.live ? '' : ' (at start)');
  const label = Object.assign(document.createElement('output'), { className: 'value', htmlFor: input.id });
  const help = Object.assign(document.createElement('div'), { className: 'help', id: `${input.id}-help`, textContent: spec.help });
  input.setAttribute('aria-describedby', help.id);
  // The slider's own position (0 to 1000) means nothing to a listener: it announces the value.
  const show = (v) => { label.textContent = format(v); input.setAttribute('aria-valuetext', format(v)); };
  const set = (v) => { input.value = scale.toPosition(v); show(v); };
  set(value);
  input.addEventListener('input', () => show(scale.toValue(+input.value)));
  input.addEventListener('change', () => onChange(spec.name, scale.toValue(+input.value)));
  box.append(name, label, input, help);
  container.append(box);
  return { element: box, set, value: () => scale.toValue(+input.value) };
}
