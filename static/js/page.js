// Shared by every page: the large-type switch for projectors, remembered across pages.
const box = document.getElementById('large-type');
const apply = (on) => document.documentElement.classList.toggle('large', on);
apply(localStorage.getItem('policylab-large') === '1');
if (box) {
  box.checked = document.documentElement.classList.contains('large');
  box.addEventListener('change', () => {
    localStorage.setItem('policylab-large', box.checked ? '1' : '0');
    apply(box.checked);
  });
}

// Labs with presets have a preset bar.
const presetBar = document.getElementById('preset-bar');
if (presetBar) {
  import('/static/js/presets.js').then(({ createPresetBar }) => createPresetBar(presetBar, presetBar.dataset.lab));
}

// A lab page shows its homework tasks below its sheet; the homework page lists them all.
const sheet = document.querySelector('details.sheet');
const homework = document.getElementById('homework');
if (sheet || homework) {
  import('/static/js/homework.js').then(({ showHomework }) => showHomework(sheet, homework));
}

// A link that carries a configuration (a preset, a copied address) opens straight on the lab:
// its sheet starts folded, one click away.
if (location.search) {
  for (const sheet of document.querySelectorAll('details.sheet')) sheet.open = false;
}

// When the instructor shows a run to the class, every page says so, but the follow page (which
// follows it) and the instructor's (which says what it shows).
const shownBanner = document.getElementById('shown-banner');
if (shownBanner && !['/follow', '/instructor'].includes(location.pathname)) {
  import('/static/js/shown_run.js').then(({ describeRun, everyFewSeconds, shownRun }) => everyFewSeconds(async () => {
    const run = await shownRun().catch(() => null);
    shownBanner.hidden = !run;
    if (!run) return;
    const link = Object.assign(document.createElement('a'), { href: '/follow', textContent: 'follow it live' });
    shownBanner.replaceChildren(`Your instructor is showing a run (${describeRun(run)}): `, link);
  }));
}
