// The run the instructor shows the class: what the server says it is, and how pages name it.
export async function shownRun() {
  const response = await fetch('/api/shown');
  if (!response.ok) return null;
  return (await response.json()).run;
}

// "ppo-clip on cartpole, Ada's run": what the run trains and whose it is.
export function describeRun(run) {
  const whose = run.student ? `, ${run.student}'s run` : '';
  return `${run.algo} on ${run.env}${whose}`;
}

// Calls `check` now and then every few seconds while the page is open.
export function everyFewSeconds(check) {
  check();
  return setInterval(check, 3000);
}
