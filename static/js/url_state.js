// A page's configuration lives in its URL, so a copied address reproduces the lab.
export function readState(defaults) {
  const query = new URLSearchParams(location.search);
  const state = { ...defaults };
  for (const [key, value] of query) state[key] = value;
  return state;
}

export function writeState(state) {
  const query = new URLSearchParams();
  for (const [key, value] of Object.entries(state)) {
    if (value !== undefined && value !== null && value !== '') query.set(key, String(value));
  }
  history.replaceState(null, '', `${location.pathname}?${query}`);
}
