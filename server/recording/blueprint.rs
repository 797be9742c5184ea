//! The default layout of a recording, built from what the job declares: one time-series chart
//! per scalar group, and the panels of each view: a CartPole's one, a gridworld's one per
//! heatmap layer (the map beneath, the policy, the frames and the agent on top), or one when it
//! has no heatmap; the charts and the log on the left, the views in a grid on the right.
//! Nothing else: no gridworld panel on CartPole, no panel a view does not fill.

use super::grid;
use labs::job::{GridLayer, JobOutline, ViewKind, ViewSpec};
use re_sdk::blueprint::{
    Blueprint, ContainerLike, Grid, Horizontal, Spatial2DView, TextLogView, TimeSeriesView,
    Vertical,
};

pub fn for_job(outline: &JobOutline) -> Blueprint {
    let mut groups: Vec<(&str, Vec<String>)> = Vec::new();
    for scalar in &outline.scalars {
        let path = format!("/train/{}", scalar.name);
        match groups.iter_mut().find(|(group, _)| *group == scalar.group) {
            Some((_, paths)) => paths.push(path),
            None => groups.push((scalar.group, vec![path])),
        }
    }
    let charts = Grid::new(groups.into_iter().map(|(group, paths)| {
        ContainerLike::from(TimeSeriesView::new(group).with_contents(paths))
    }));
    let log = TextLogView::new("log").with_origin("/log");
    let panels: Vec<ContainerLike> = outline.views.iter().flat_map(panels_of).collect();
    if panels.is_empty() {
        return Blueprint::new(Horizontal::new(vec![charts.into(), log.into()]));
    }
    // The charts and the log on the left, the views on the right, side by side when there are
    // several: as large as the window lets them be.
    Blueprint::new(Horizontal::new(vec![
        Vertical::new(vec![charts.into(), log.into()]).into(),
        Grid::new(panels).into(),
    ]))
}

fn panels_of(view: &ViewSpec) -> Vec<ContainerLike> {
    let origin = format!("/{}", view.name);
    let layers = match view.kind {
        ViewKind::CartPole | ViewKind::CartPoleReplays => {
            return vec![Spatial2DView::new(view.label).with_origin(origin).into()];
        }
        ViewKind::Grid(layers) => layers,
    };
    let overlays: Vec<GridLayer> = layers.iter().copied().filter(|l| !l.is_heatmap()).collect();
    let heatmaps: Vec<GridLayer> = layers.iter().copied().filter(|l| l.is_heatmap()).collect();
    let panel = |name: String, heatmap: Option<GridLayer>| {
        let contents: Vec<String> = grid::GROUND
            .iter()
            .map(|ground| ground.to_string())
            .chain(
                heatmap
                    .into_iter()
                    .chain(overlays.iter().copied())
                    .flat_map(grid::drawn_entities),
            )
            .map(|entity| format!("{origin}/{entity}"))
            .collect();
        ContainerLike::from(
            Spatial2DView::new(name)
                .with_origin(origin.as_str())
                .with_contents(contents),
        )
    };
    match heatmaps.as_slice() {
        [] => vec![panel(view.label.to_string(), None)],
        [only] => vec![panel(view.label.to_string(), Some(*only))],
        several => several
            .iter()
            .map(|&layer| {
                let entity = grid::heatmap_entity(layer).unwrap_or_default();
                panel(format!("{}: {entity}", view.label), Some(layer))
            })
            .collect(),
    }
}
