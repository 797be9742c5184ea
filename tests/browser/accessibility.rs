//! Every page for a person with a screen reader, only a keyboard, weak colour vision or a
//! projector at the back of a room: axe-core's WCAG 2 A and AA rules, the keyboard, the
//! heatmaps' legends and tables, and the large-type switch.

use super::*;

const AXE: &str = include_str!("vendor/axe-core-4.14.1/axe.min.js");

/// The home page and every page of this site it links to.
async fn every_page(server: &Server) -> Vec<String> {
    let home = reqwest::get(server.url("/"))
        .await
        .unwrap()
        .text()
        .await
        .unwrap();
    let linked: std::collections::BTreeSet<String> = home
        .split("href=\"")
        .skip(1)
        .filter_map(|rest| rest.split('"').next())
        .filter(|href| href.starts_with('/') && !href.starts_with("/static/"))
        .map(str::to_string)
        .collect();
    linked.into_iter().collect()
}

/// axe-core's serious and critical violations of the WCAG 2 A and AA rules on the page in
/// `client`: each rule's id with the elements it found.
async fn serious_violations(client: &Client) -> Vec<Value> {
    eval(client, &format!("{AXE}\nreturn true;")).await;
    let found = client
        .execute_async(
            "const done = arguments[arguments.length - 1];
             axe.run(document, { runOnly: { type: 'tag', values: ['wcag2a', 'wcag2aa'] } })
               .then((r) => done(r.violations.filter((v) => v.impact === 'serious' || v.impact === 'critical')
                 .map((v) => ({ rule: v.id, impact: v.impact, elements: v.nodes.map((n) => n.html.slice(0, 160)) }))))
               .catch((e) => done([{ rule: 'axe failed', elements: [String(e)] }]));",
            vec![],
        )
        .await
        .unwrap();
    found.as_array().unwrap().clone()
}

/// The canvases a person sees that say nothing to a screen reader: neither an image with a
/// label nor hidden from it as decoration.
const UNNAMED_DRAWINGS: &str = "
  return [...document.querySelectorAll('canvas')]
    .filter((c) => c.checkVisibility() && c.getAttribute('aria-hidden') !== 'true' && !(c.getAttribute('role') === 'img' && c.getAttribute('aria-label')))
    .map((c) => c.outerHTML.slice(0, 100));";

/// Pairs of boxes on the page that overlap, and whether the page is wider than the window.
/// A box is a control, a chart, a drawing, a heading or a paragraph; a box inside another is
/// no overlap.
const OVERLAPS: &str = "
  const boxes = [...document.querySelectorAll('main label, main button, main select, main input, main .slider, main .chart, main canvas, main figure, main h1, main h2, main h3, main p, main table, header a, header label')]
    .filter((e) => e.checkVisibility({ visibilityProperty: true, contentVisibilityAuto: true }));
  const rect = (e) => e.getBoundingClientRect();
  const overlapping = [];
  for (let i = 0; i < boxes.length; i++) for (let j = i + 1; j < boxes.length; j++) {
    const [a, b] = [boxes[i], boxes[j]];
    if (a.contains(b) || b.contains(a)) continue;
    const [p, q] = [rect(a), rect(b)];
    const x = Math.min(p.right, q.right) - Math.max(p.left, q.left);
    const y = Math.min(p.bottom, q.bottom) - Math.max(p.top, q.top);
    if (x > 1 && y > 1) overlapping.push(`${a.outerHTML.slice(0, 80)} / ${b.outerHTML.slice(0, 80)}`);
  }
  const too_wide = document.documentElement.scrollWidth > window.innerWidth + 1;
  const beyond = [...document.querySelectorAll('main *')].filter((e) => e.getBoundingClientRect().right > window.innerWidth + 1 && e.checkVisibility());
  return { overlapping: overlapping.slice(0, 5), count: overlapping.length, too_wide,
    beyond_the_window: too_wide ? beyond.slice(0, 3).map((e) => e.outerHTML.slice(0, 100)) : [] };";

const TAB: &str = "\u{e004}";
const ENTER: &str = "\u{e007}";
const SHIFT: &str = "\u{e008}";
const ARROW_RIGHT: &str = "\u{e014}";
const ARROW_DOWN: &str = "\u{e015}";

/// Types `keys` into whatever has the focus, as a person would: each key pressed and released,
/// but Shift, which is held from where it is first given to where it is given again.
async fn type_keys(client: &Client, keys: &str) {
    use fantoccini::actions::{KeyAction, KeyActions};
    let mut actions = KeyActions::new("keyboard".to_string());
    let mut shift_held = false;
    for key in keys.chars() {
        if key.to_string() == SHIFT {
            shift_held = !shift_held;
            actions = actions.then(if shift_held {
                KeyAction::Down { value: key }
            } else {
                KeyAction::Up { value: key }
            });
            continue;
        }
        actions = actions
            .then(KeyAction::Down { value: key })
            .then(KeyAction::Up { value: key });
    }
    client.perform_actions(actions).await.unwrap();
}

/// Numbers every control a person can see and use on the page (`data-reach`), and returns how
/// many there are.
const NUMBER_THE_CONTROLS: &str = "
  const controls = [...document.querySelectorAll('a[href], button, input, select, textarea, summary, [tabindex]:not([tabindex=\"-1\"])')]
    .filter((e) => !e.disabled && e.checkVisibility({ visibilityProperty: true, contentVisibilityAuto: true }));
  controls.forEach((e, i) => { e.dataset.reach = String(i); });
  return controls.length;";

/// What has the focus: its number, and whether a focus ring is drawn around it.
const FOCUSED: &str = "
  const e = document.activeElement;
  const style = getComputedStyle(e);
  return { reach: e.dataset.reach ?? null, ring: style.outlineStyle !== 'none' && parseFloat(style.outlineWidth) >= 2,
           html: e.outerHTML.slice(0, 100) };";

/// Tabs through the page from its top: the controls never reached, and those reached without a
/// visible focus ring.
async fn keyboard_gaps(client: &Client) -> (Vec<usize>, Vec<String>) {
    let controls = eval(client, NUMBER_THE_CONTROLS).await.as_u64().unwrap() as usize;
    eval(
        client,
        "document.activeElement?.blur(); window.scrollTo(0, 0); return true;",
    )
    .await;
    let mut reached = vec![false; controls];
    let mut no_ring = Vec::new();
    for _ in 0..controls + 5 {
        type_keys(client, TAB).await;
        let focused = eval(client, FOCUSED).await;
        let Some(reach) = focused["reach"].as_str() else {
            continue;
        };
        reached[reach.parse::<usize>().unwrap()] = true;
        if focused["ring"] != true {
            no_ring.push(focused["html"].as_str().unwrap().to_string());
        }
    }
    let missed = (0..controls).filter(|&i| !reached[i]).collect();
    (missed, no_ring)
}

/// The computed size of the page's body text and of its first control, in pixels.
async fn type_sizes(client: &Client) -> Value {
    eval(
        client,
        "const size = (e) => parseFloat(getComputedStyle(e).fontSize);
         return [size(document.querySelector('main p, main li') || document.body), size(document.querySelector('main select, main button, main input') || document.body)];",
    )
    .await
}

/// On every page, with normal and with large type: no serious or critical axe violation, and
/// every drawing named; every control reached by the Tab key, with a visible focus ring; and
/// under large type, bigger text and controls with no two boxes on top of each other and
/// nothing wider than the window.
#[tokio::test]
async fn every_page_passes_axe_works_from_the_keyboard_and_reflows_in_large_type() {
    let (_turn, server, _driver, client) = session().await.parts();
    let pages = every_page(&server).await;
    assert!(pages.len() > registry::LABS.len(), "{pages:?}");
    let mut problems = Vec::new();
    let mut normal_sizes = std::collections::BTreeMap::new();
    for large in [false, true] {
        for page in &pages {
            client.goto(&server.url(page)).await.unwrap();
            eval(
                &client,
                &format!(
                    "localStorage.setItem('policylab-large', '{}'); return true;",
                    u8::from(large)
                ),
            )
            .await;
            client.refresh().await.unwrap();
            settled(&client, Duration::from_millis(500)).await;
            let violations = serious_violations(&client).await;
            if !violations.is_empty() {
                problems.push(format!(
                    "{page} (large type {large}): {}",
                    Value::from(violations)
                ));
            }
            let layout = eval(&client, OVERLAPS).await;
            if layout["count"] != 0 || layout["too_wide"] == true {
                problems.push(format!("{page} (large type {large}): {layout}"));
            }
            let unnamed = eval(&client, UNNAMED_DRAWINGS).await;
            if unnamed != json!([]) {
                problems.push(format!(
                    "{page}: drawings with no text alternative: {unnamed}"
                ));
            }
            let sizes = numbers(&type_sizes(&client).await);
            if !large {
                let (missed, no_ring) = keyboard_gaps(&client).await;
                if !missed.is_empty() || !no_ring.is_empty() {
                    problems.push(format!("{page}: controls {missed:?} never reached by Tab; no focus ring on {no_ring:?}"));
                }
                normal_sizes.insert(page.clone(), sizes);
                continue;
            }
            let normal = &normal_sizes[page];
            if !(sizes[0] >= 1.3 * normal[0] && sizes[1] >= 1.3 * normal[1]) {
                problems.push(format!(
                    "{page}: large type sizes text and controls {sizes:?}, normal {normal:?}"
                ));
            }
            screenshot(&client, &format!("large-type{}", page.replace('/', "-"))).await;
        }
    }
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

/// A parameter moved with the arrow keys: its slider is named, says its value (not the slider's
/// position) and the page takes the new value.
#[tokio::test]
async fn a_slider_is_named_says_its_value_and_moves_from_the_keyboard() {
    let (_turn, server, _driver, client) = session().await.parts();
    client.goto(&server.url("/lab/ppo")).await.unwrap();
    wait_for(
        &client,
        "return !!document.querySelector('[data-param=clip_eps] input');",
        "the sliders",
    )
    .await;
    let slider = client
        .find(Locator::Css("[data-param=clip_eps] input"))
        .await
        .unwrap();
    let label = eval(&client, "const i = document.querySelector('[data-param=clip_eps] input'); return [...i.labels].map((l) => l.textContent);").await;
    assert_eq!(label, json!(["clip_eps"]));
    let described = eval(&client, "const i = document.querySelector('[data-param=clip_eps] input'); return document.getElementById(i.getAttribute('aria-describedby')).textContent;").await;
    assert!(described.as_str().unwrap().contains("clip"), "{described}");
    let before = text_of(&client, Locator::Css("[data-param=clip_eps] .value")).await;
    // Tab from the control before it, as a keyboard user arrives.
    eval(&client, "const all = [...document.querySelectorAll('input, select, button')]; const i = all.indexOf(document.querySelector('[data-param=clip_eps] input')); all[i - 1].focus(); return true;").await;
    type_keys(&client, TAB).await;
    assert_eq!(
        eval(&client, "return document.activeElement.name;").await,
        json!("clip_eps")
    );
    type_keys(&client, &ARROW_RIGHT.repeat(40)).await;
    let after = text_of(&client, Locator::Css("[data-param=clip_eps] .value")).await;
    assert!(
        after.parse::<f64>().unwrap() > before.parse::<f64>().unwrap(),
        "{before} -> {after}"
    );
    assert_eq!(
        slider.attr("aria-valuetext").await.unwrap().as_deref(),
        Some(after.as_str())
    );
    wait_for(
        &client,
        &format!("return new URLSearchParams(location.search).get('clip_eps') === '{after}';"),
        "the page to take the new clip_eps",
    )
    .await;
    finish(client, "keyboard-slider").await;
}

/// The map editor from the keyboard alone: the cursor moves with the arrows, space paints, a
/// tool is chosen with Enter, and the map saved is the one painted.
#[tokio::test]
async fn the_map_editor_paints_and_saves_from_the_keyboard() {
    let (_turn, server, _driver, client) = session().await.parts();
    client
        .goto(&server.url("/lab/editor?grid=S....|.....|.....|.....|....G"))
        .await
        .unwrap();
    let canvas = client.find(Locator::Id("editor-view")).await.unwrap();
    eval(
        &client,
        "document.getElementById('save').focus(); return true;",
    )
    .await;
    // From the save button, Tab reaches the map.
    type_keys(&client, TAB).await;
    assert_eq!(
        eval(&client, "return document.activeElement.id;").await,
        json!("editor-view")
    );
    type_keys(&client, &format!("{ARROW_DOWN}{ARROW_RIGHT} ")).await;
    assert_eq!(
        text_of(&client, Locator::Id("cursor")).await,
        "cursor at row 2, column 2: wall"
    );
    type_keys(
        &client,
        &format!("{SHIFT}{ARROW_RIGHT}{ARROW_RIGHT}{SHIFT}"),
    )
    .await;
    let label = canvas.attr("aria-label").await.unwrap().unwrap();
    assert!(label.contains("cursor at row 2, column 4: wall"), "{label}");
    // The goal tool, chosen with Enter, then painted at row 3, column 4.
    eval(
        &client,
        "document.querySelector('[data-tool=G]').focus(); return true;",
    )
    .await;
    type_keys(&client, ENTER).await;
    let pressed = eval(
        &client,
        "return document.querySelector('[data-tool=G]').getAttribute('aria-pressed');",
    )
    .await;
    assert_eq!(pressed, json!("true"));
    eval(
        &client,
        "document.getElementById('editor-view').focus(); return true;",
    )
    .await;
    type_keys(&client, &format!("{ARROW_DOWN} ")).await;
    eval(
        &client,
        "document.getElementById('name').focus(); return true;",
    )
    .await;
    type_keys(&client, "keyboard").await;
    type_keys(&client, TAB).await;
    type_keys(&client, ENTER).await;
    wait_for(
        &client,
        "return document.getElementById('status').textContent === 'saved \"keyboard\"';",
        "the map to be saved",
    )
    .await;
    let maps = server.get_json("/api/maps").await;
    let saved = maps["maps"]
        .as_array()
        .unwrap()
        .iter()
        .find(|m| m["name"] == "keyboard")
        .unwrap();
    assert_eq!(
        saved["rows"],
        json!(["S....", ".###.", "...G.", ".....", "....G"])
    );
    finish(client, "keyboard-editor").await;
}

/// A heatmap's numbers can be read: a numbered legend spanning them, and on demand a table of
/// every cell's number, the server's own, opened from the keyboard.
#[tokio::test]
async fn a_heatmap_has_a_numbered_legend_and_its_numbers_as_a_table() {
    let body = json!({"map": "small", "params": {"gamma": 0.9}, "seed": 0});
    let (session, engine) = theory_page(
        "/api/theory/surrogate",
        "/lab/theory/surrogate?map=small&gamma=0.9",
        ("improvement, surrogate and bound", 22),
        body,
    )
    .await;
    let client = session.client.clone();
    let values = numbers(&engine["values"]);
    let (lo, hi) = values
        .iter()
        .fold((0.0_f64, 0.0_f64), |(lo, hi), &v| (lo.min(v), hi.max(v)));
    let ticks = eval(&client, "return [...document.querySelectorAll('.map-readout .legend .ticks span')].map((t) => +t.textContent);").await;
    let ticks = numbers(&ticks);
    assert_eq!(ticks.len(), 5);
    assert!(
        (ticks[0] - lo).abs() <= 1e-3 * lo.abs().max(1e-9)
            && (ticks[4] - hi).abs() <= 1e-3 * hi.abs().max(1e-9),
        "legend {ticks:?}, values from {lo} to {hi}"
    );
    eval(
        &client,
        "document.querySelector('.map-table summary').focus(); return true;",
    )
    .await;
    type_keys(&client, ENTER).await;
    wait_for(
        &client,
        "return document.querySelectorAll('.map-table td').length > 0;",
        "the table to open",
    )
    .await;
    let cells = eval(
        &client,
        "return [...document.querySelectorAll('.map-table td')].map((td) => td.textContent);",
    )
    .await;
    let shown: Vec<f64> = cells
        .as_array()
        .unwrap()
        .iter()
        .map(|c| c.as_str().unwrap())
        .filter(|c| *c != "wall")
        .map(|c| c.rsplit(' ').next().unwrap().parse().unwrap())
        .collect();
    assert_eq!(shown.len(), values.len());
    for (state, (page, engine)) in shown.iter().zip(&values).enumerate() {
        assert!(
            (page - engine).abs() <= 5e-3 * engine.abs().max(1e-3),
            "state {state}: table {page}, server {engine}"
        );
    }
    let described = eval(&client, "return document.querySelector('canvas[role=img][aria-label*=gridworld]').getAttribute('aria-label');").await;
    assert!(
        described.as_str().unwrap().contains("in the table below"),
        "{described}"
    );
    finish(client, "heatmap-table").await;
}
