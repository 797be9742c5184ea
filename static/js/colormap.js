// Viridis (perceptually uniform, colour-blind safe), sampled at 9 stops and interpolated.
const VIRIDIS = [
  [68, 1, 84], [71, 44, 122], [59, 81, 139], [44, 113, 142], [33, 144, 141],
  [39, 173, 129], [92, 200, 99], [170, 220, 50], [253, 231, 37],
];

// Blue, white, red (ColorBrewer's RdBu, reversed): for signed values, white at zero.
const DIVERGING = [
  [33, 102, 172], [103, 169, 207], [209, 229, 240], [247, 247, 247],
  [253, 219, 199], [239, 138, 98], [178, 24, 43],
];

function interpolate(stops, t) {
  const x = Math.min(1, Math.max(0, Number.isFinite(t) ? t : 0)) * (stops.length - 1);
  const i = Math.min(stops.length - 2, Math.floor(x));
  const f = x - i;
  const [a, b] = [stops[i], stops[i + 1]];
  return `rgb(${a.map((c, k) => Math.round(c + (b[k] - c) * f)).join(',')})`;
}

// The colour of `t` in [0, 1].
export function viridis(t) {
  return interpolate(VIRIDIS, t);
}

// The colour of `t` in [-1, 1], white at 0.
export function diverging(t) {
  return interpolate(DIVERGING, (t + 1) / 2);
}

// Okabe and Ito's palette for categories (series, markers): told apart with any of the common
// colour-vision deficiencies. Black is kept out of it for marks that must not read as a series.
export const OKABE_ITO = {
  blue: '#0072B2', vermillion: '#D55E00', green: '#009E73', orange: '#E69F00',
  purple: '#CC79A7', sky: '#56B4E9', yellow: '#F0E442',
};
export const SERIES_COLOURS = ['blue', 'vermillion', 'green', 'orange', 'purple', 'sky'].map((name) => OKABE_ITO[name]);
export const MARK_COLOUR = '#000000';
