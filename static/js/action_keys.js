// The keys that choose an action: on a gridworld the arrows or WASD (up, right, down, left), on
// CartPole left and right (or A and D). `actionOfKey` normalises letters to lower case.
export const GRID_KEYS = { ArrowUp: 0, w: 0, ArrowRight: 1, d: 1, ArrowDown: 2, s: 2, ArrowLeft: 3, a: 3 };
export const CARTPOLE_KEYS = { ArrowLeft: 0, a: 0, ArrowRight: 1, d: 1 };

export function actionOfKey(event, env) {
  const key = event.key.length === 1 ? event.key.toLowerCase() : event.key;
  const keys = env === 'gridworld' ? GRID_KEYS : CARTPOLE_KEYS;
  return key in keys ? keys[key] : null;
}
