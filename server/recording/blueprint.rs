//! The default layout of a recording, built from what the job declares: one time-series chart
//! per scalar group, and a panel per view of the kind it is (no gridworld panels for CartPole,
//! no CartPole view for a gridworld), beside the text log.

use labs::job::JobOutline;
use labs::job::ViewKind;
use rerun::blueprint::{
    Blueprint, ContainerLike, Grid, Horizontal, Spatial2DView, TensorView, TextLogView,
    TimeSeriesView, Vertical,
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
    let mut panels: Vec<ContainerLike> = Vec::new();
    for view in &outline.views {
        let origin = format!("/{}", view.name);
        panels.push(
            Spatial2DView::new(view.label)
                .with_origin(origin.as_str())
                .into(),
        );
        if view.kind == ViewKind::Grid {
            panels.push(
                TensorView::new(format!("{} values", view.label))
                    .with_origin(format!("{origin}/value"))
                    .into(),
            );
        }
    }
    panels.push(TextLogView::new("log").with_origin("/log").into());
    Blueprint::new(Horizontal::new(vec![
        charts.into(),
        Vertical::new(panels).into(),
    ]))
}
