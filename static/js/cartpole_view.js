// Draws CartPole from streamed states, easing between frames so the motion looks smooth.
import { OKABE_ITO } from '/static/js/colormap.js';

const X_LIMIT = 2.4;
const POLE_LENGTH = 1.0; // twice Gymnasium's half-length

export function createCartPoleView(canvas) {
  const ctx = canvas.getContext('2d');
  canvas.setAttribute('role', 'img');
  canvas.setAttribute('aria-label', 'CartPole, not started');
  let shown = null;
  let target = null;
  let label = '';
  let note = '';
  let frame = null;
  const draw = () => {
    if (target) {
      shown = shown ? shown.map((v, i) => v + (target[i] - v) * 0.5) : target.slice();
      render(ctx, canvas, shown, label, note);
    }
    frame = requestAnimationFrame(draw);
  };
  frame = requestAnimationFrame(draw);
  return {
    frames: 0,
    // Ends the drawing loop, so a view that replaces this one has the canvas to itself.
    destroy() { cancelAnimationFrame(frame); },
    show(frame) {
      // A new episode starts from scratch rather than easing across the reset.
      if (frame.step === 1) shown = null;
      target = frame.state;
      label = `episode ${frame.episode}, step ${frame.step}`;
      note = frame.note || '';
      canvas.setAttribute('aria-label', describe(frame.state, label, note));
      this.frames += 1;
      canvas.dataset.frames = String(this.frames);
    },
  };
}

// What the drawing shows, for a screen reader.
function describe([x, , theta], label, note) {
  const degrees = (theta * 180) / Math.PI;
  return `CartPole, ${label}: the cart at ${x.toFixed(2)} (the track ends at ±${X_LIMIT}), the pole ${Math.abs(degrees).toFixed(1)} degrees ${degrees < 0 ? 'left' : 'right'} of upright. ${note}`.trim();
}

// `note`, when given, is drawn in red under the label: a moment the page wants seen.
function render(ctx, canvas, [x, , theta], label, note) {
  const { width, height } = canvas;
  const scale = width / (2 * X_LIMIT + 1);
  const groundY = height * 0.75;
  const cartX = width / 2 + x * scale;
  ctx.clearRect(0, 0, width, height);
  ctx.fillStyle = '#f3f4f8';
  ctx.fillRect(width / 2 - X_LIMIT * scale, groundY, 2 * X_LIMIT * scale, 4);
  ctx.fillStyle = OKABE_ITO.vermillion;
  for (const edge of [-X_LIMIT, X_LIMIT]) ctx.fillRect(width / 2 + edge * scale - 2, groundY - 30, 4, 34);
  ctx.fillStyle = '#1b2a3a';
  ctx.fillRect(cartX - 30, groundY - 22, 60, 24);
  ctx.strokeStyle = OKABE_ITO.orange;
  ctx.lineWidth = 8;
  ctx.lineCap = 'round';
  ctx.beginPath();
  ctx.moveTo(cartX, groundY - 22);
  ctx.lineTo(cartX + Math.sin(theta) * POLE_LENGTH * scale, groundY - 22 - Math.cos(theta) * POLE_LENGTH * scale);
  ctx.stroke();
  ctx.fillStyle = '#1b1b1f';
  ctx.font = '16px system-ui';
  ctx.fillText(label, 10, 22);
  if (note) {
    ctx.fillStyle = OKABE_ITO.vermillion;
    ctx.fillText(note, 10, 44);
  }
}
