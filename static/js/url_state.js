// A page's configuration lives in its URL, so a copied address reproduces the lab.
export function readState(defaults) {
  const query = new URLSearchParams(location.search);
  const state = { ...defaults };
  for (const [key, value] of query) state[key] = value;
  return state;
}

// Keys of the query that `state` does not name are kept: two parts of one page (the GAE
// calculator and its bias lab) each keep their own.
export function writeState(state) {
  const query = new URLSearchParams(location.search);
  for (const [key, value] of Object.entries(state)) {
    if (value !== undefined && value !== null && value !== '') query.set(key, String(value));
    else query.delete(key);
  }
  history.replaceState(null, '', `${location.pathname}?${query}`);
}

// The form fields with these ids write their value into `state` (and the URL) on a change,
// then call `onChange`.
export function bindFields(ids, state, onChange) {
  for (const id of ids) {
    document.getElementById(id).addEventListener('change', (event) => {
      state[id] = event.target.value;
      writeState(state);
      onChange();
    });
  }
}
