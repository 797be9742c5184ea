//! PPO's clipped objective (Schulman et al. 2017, eq. 7) per sample:
//! L^CLIP(r) = min(r A, clip(r, 1 - eps, 1 + eps) A), a pessimistic bound on the unclipped r A.
//! Its gradient in r is zero where the clip is the smaller term: r > 1 + eps when A > 0 (no
//! gain from raising the probability further), r < 1 - eps when A < 0 (none from lowering it).

use serde::Serialize;

#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct CurvePoint {
    pub ratio: f64,
    pub unclipped: f64,
    pub clipped: f64,
    /// d L^CLIP / d r = 0 here.
    pub flat: bool,
}

pub fn clipped(ratio: f64, advantage: f64, eps: f64) -> f64 {
    (ratio * advantage).min(ratio.clamp(1.0 - eps, 1.0 + eps) * advantage)
}

/// Whether L^CLIP is flat in r at `ratio`.
pub fn is_flat(ratio: f64, advantage: f64, eps: f64) -> bool {
    (advantage > 0.0 && ratio > 1.0 + eps) || (advantage < 0.0 && ratio < 1.0 - eps)
}

/// L^CLIP and r A for `points` ratios evenly from 0 to 2.
pub fn curve(advantage: f64, eps: f64, points: usize) -> Vec<CurvePoint> {
    (0..points)
        .map(|i| {
            let ratio = 2.0 * i as f64 / (points - 1).max(1) as f64;
            CurvePoint {
                ratio,
                unclipped: ratio * advantage,
                clipped: clipped(ratio, advantage, eps),
                flat: is_flat(ratio, advantage, eps),
            }
        })
        .collect()
}

/// Ratios counted in equal bins over [0, 2] (values beyond go to the end bins), and the share
/// inside the band [1 - eps, 1 + eps].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RatioHistogram {
    pub edges: Vec<f64>,
    pub counts: Vec<f64>,
    pub inside_band: f64,
}

pub fn ratio_histogram(ratios: &[f64], eps: f64, bins: usize) -> RatioHistogram {
    let width = 2.0 / bins as f64;
    let mut counts = vec![0.0; bins];
    for &r in ratios {
        counts[((r / width) as usize).min(bins - 1)] += 1.0;
    }
    let inside = ratios.iter().filter(|&&r| (r - 1.0).abs() <= eps).count();
    RatioHistogram {
        edges: (0..=bins).map(|i| i as f64 * width).collect(),
        counts,
        inside_band: inside as f64 / ratios.len().max(1) as f64,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::env::cartpole::CartPole;
    use crate::pg::schema::Algorithm;
    use crate::pg::trainer::PolicyGradient;

    #[test]
    fn the_clipped_objective_is_a_lower_bound_flat_exactly_past_the_band() {
        for advantage in [1.0, -1.0, 2.5, -0.3] {
            for point in curve(advantage, 0.2, 201) {
                assert!(point.clipped <= point.unclipped + 1e-12, "{point:?}");
                let inside = (point.ratio - 1.0).abs() <= 0.2;
                if inside {
                    assert_eq!(point.clipped, point.unclipped);
                }
                // Flat means a small move of r leaves L^CLIP unchanged.
                let h = 1e-7;
                let slope = (clipped(point.ratio + h, advantage, 0.2)
                    - clipped(point.ratio - h, advantage, 0.2))
                    / (2.0 * h);
                let at_a_corner = ((point.ratio - 1.0).abs() - 0.2).abs() < 1e-6;
                if !at_a_corner {
                    assert_eq!(
                        slope.abs() < 1e-6,
                        point.flat,
                        "A {advantage}: {point:?}, slope {slope}"
                    );
                }
            }
        }
    }

    /// The spread of the ratios after ten updates of `algorithm` with 20 passes per batch.
    fn ratio_spread(algorithm: Algorithm, epochs: &str) -> (f64, f64) {
        let mut params = algorithm.default_params();
        params.assign("anneal_lr=0").unwrap();
        params.assign(epochs).unwrap();
        let mut trainer = PolicyGradient::new(algorithm, params, CartPole::default(), 0);
        let mut ratios = Vec::new();
        for _ in 0..10 {
            trainer.step().unwrap();
            ratios.extend(trainer.last_rollout_ratios());
        }
        let histogram = ratio_histogram(&ratios, 0.2, 40);
        let spread = ratios.iter().map(|r| (r - 1.0).abs()).sum::<f64>() / ratios.len() as f64;
        (histogram.inside_band, spread)
    }

    #[test]
    fn the_clip_keeps_ratios_near_one_where_unclipped_reuse_does_not() {
        let (ppo_inside, ppo_spread) = ratio_spread(Algorithm::PpoClip, "epochs=20");
        let (vpg_inside, vpg_spread) = ratio_spread(Algorithm::Vpg, "policy_epochs=20");
        // The clip removes the incentive, not the possibility: with 20 epochs some ratios
        // still leave the band (about a quarter here), but far fewer than without it.
        assert!(
            ppo_inside > vpg_inside + 0.2,
            "inside 1 +- 0.2: PPO-Clip {ppo_inside}, VPG {vpg_inside}"
        );
        assert!(
            vpg_spread > 2.0 * ppo_spread,
            "mean |r - 1|: VPG {vpg_spread}, PPO-Clip {ppo_spread}"
        );
    }
}
