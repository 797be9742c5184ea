//! The page's colour scales (static/js/colormap.js and grid_view.js), for the recording's
//! images: a map reads the same in Rerun as on the lab page.

/// Viridis (perceptually uniform, colour-blind safe), sampled at 9 stops and interpolated.
const VIRIDIS: [[u8; 3]; 9] = [
    [68, 1, 84],
    [71, 44, 122],
    [59, 81, 139],
    [44, 113, 142],
    [33, 144, 141],
    [39, 173, 129],
    [92, 200, 99],
    [170, 220, 50],
    [253, 231, 37],
];

/// Blue, white, red (ColorBrewer's RdBu, reversed): for signed values, white at zero.
const DIVERGING: [[u8; 3]; 7] = [
    [33, 102, 172],
    [103, 169, 207],
    [209, 229, 240],
    [247, 247, 247],
    [253, 219, 199],
    [239, 138, 98],
    [178, 24, 43],
];

fn interpolate(stops: &[[u8; 3]], t: f64) -> [u8; 3] {
    let x = if t.is_finite() {
        t.clamp(0.0, 1.0)
    } else {
        0.0
    } * (stops.len() - 1) as f64;
    let i = (x.floor() as usize).min(stops.len() - 2);
    let f = x - i as f64;
    let (a, b) = (stops[i], stops[i + 1]);
    std::array::from_fn(|k| {
        (f64::from(a[k]) + (f64::from(b[k]) - f64::from(a[k])) * f).round() as u8
    })
}

/// How a layer's numbers become colours.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Scale {
    /// Viridis from the least to the greatest value, 0 included.
    Sequential { low: f64, high: f64 },
    /// Blue below zero, white at it, red above, symmetric about 0.
    Diverging { extent: f64 },
}

impl Scale {
    /// The scale the page draws `values` with.
    pub fn of(values: &[f64], diverging: bool) -> Scale {
        let finite = values.iter().copied().filter(|v| v.is_finite());
        let (low, high) = finite.fold((0.0f64, 0.0f64), |(lo, hi), v| (lo.min(v), hi.max(v)));
        if diverging {
            Scale::Diverging {
                extent: high.max(-low),
            }
        } else {
            Scale::Sequential { low, high }
        }
    }

    pub fn colour(self, value: f64) -> [u8; 3] {
        match self {
            Scale::Sequential { low, high } => {
                let t = if high > low {
                    (value - low) / (high - low)
                } else {
                    0.5
                };
                interpolate(&VIRIDIS, t)
            }
            Scale::Diverging { extent } => {
                let t = if extent > 0.0 { value / extent } else { 0.0 };
                interpolate(&DIVERGING, (t + 1.0) / 2.0)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_diverging_scale_is_white_at_zero_and_blue_and_red_at_its_ends() {
        let scale = Scale::of(&[-2.0, 0.5, 1.0], true);
        assert_eq!(scale, Scale::Diverging { extent: 2.0 });
        assert_eq!(scale.colour(0.0), [247, 247, 247]);
        assert_eq!(scale.colour(-2.0), DIVERGING[0]);
        assert_eq!(scale.colour(2.0), DIVERGING[6]);
    }

    #[test]
    fn a_sequential_scale_spans_zero_to_the_greatest_value() {
        let scale = Scale::of(&[1.0, 3.0, f64::NAN], false);
        assert_eq!(
            scale,
            Scale::Sequential {
                low: 0.0,
                high: 3.0
            }
        );
        assert_eq!(scale.colour(0.0), VIRIDIS[0]);
        assert_eq!(scale.colour(3.0), VIRIDIS[8]);
        assert_eq!(scale.colour(1.5), VIRIDIS[4]);
    }
}
