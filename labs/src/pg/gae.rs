//! Advantage estimation over one environment's stretch of a rollout (Schulman et al. 2016).
//!
//! TD residual: delta_t = r_t + gamma V(s_{t+1}) - V(s_t), where V(s_{t+1}) is
//!   0 after `terminated` (nothing follows a terminal state),
//!   V(true final observation) after `truncated` (the time limit is not part of the MDP),
//!   V(next observation) at the rollout's cut, and values[t+1] otherwise.
//! k-step estimator: A^(k)_t = sum_{l<k} gamma^l delta_{t+l}, stopping at the episode's end.
//! GAE: A_t = sum_l (gamma lambda)^l delta_{t+l} = (1 - lambda) sum_k lambda^(k-1) A^(k)_t.
//! Returns (the value targets) are A_t + V(s_t).

use serde::{Deserialize, Serialize};

/// One environment's rewards and value estimates over a rollout, in the shape of the
/// Stable-Baselines3 reference cases.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RolloutSegment {
    pub rewards: Vec<f64>,
    pub values: Vec<f64>,
    pub terminated: Vec<bool>,
    pub truncated: Vec<bool>,
    /// V(true final observation) where `truncated[t]`; ignored elsewhere.
    pub final_value: Vec<f64>,
    /// V(observation after the last step), for bootstrapping at the rollout's cut.
    pub last_value: f64,
    pub gamma: f64,
    pub lambda: f64,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct AdvantageEstimate {
    pub advantages: Vec<f64>,
    pub returns: Vec<f64>,
    pub deltas: Vec<f64>,
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SegmentError {
    #[error("{field} has {got} entries, but rewards has {expected}")]
    Length {
        field: &'static str,
        got: usize,
        expected: usize,
    },
    #[error("{name} must be in [0, 1], got {value}")]
    OutOfRange { name: &'static str, value: f64 },
    #[error("{field}[{index}] is {value}, but must be a finite number")]
    NotFinite {
        field: &'static str,
        index: usize,
        value: f64,
    },
    #[error("step {index} is marked both terminated and truncated")]
    BothEnds { index: usize },
}

impl RolloutSegment {
    /// The calculator on a JSON text: the command line's and the web lab's entry point.
    pub fn calculate_json(text: &str) -> Result<String, String> {
        let segment: RolloutSegment = serde_json::from_str(text)
            .map_err(|e| format!("the rollout JSON is not valid: {e}"))?;
        segment.validate().map_err(|e| e.to_string())?;
        Ok(serde_json::to_string(&segment.gae()).expect("estimates serialise"))
    }

    pub fn validate(&self) -> Result<(), SegmentError> {
        let expected = self.rewards.len();
        let lengths = [
            ("values", self.values.len()),
            ("terminated", self.terminated.len()),
            ("truncated", self.truncated.len()),
            ("final_value", self.final_value.len()),
        ];
        for (field, got) in lengths {
            if got != expected {
                return Err(SegmentError::Length {
                    field,
                    got,
                    expected,
                });
            }
        }
        for (name, value) in [("gamma", self.gamma), ("lambda", self.lambda)] {
            if !(0.0..=1.0).contains(&value) {
                return Err(SegmentError::OutOfRange { name, value });
            }
        }
        let numbers = [
            ("rewards", &self.rewards),
            ("values", &self.values),
            ("final_value", &self.final_value),
        ];
        for (field, list) in numbers {
            if let Some((index, &value)) = list.iter().enumerate().find(|(_, v)| !v.is_finite()) {
                return Err(SegmentError::NotFinite {
                    field,
                    index,
                    value,
                });
            }
        }
        if !self.last_value.is_finite() {
            return Err(SegmentError::NotFinite {
                field: "last_value",
                index: 0,
                value: self.last_value,
            });
        }
        if let Some(index) = (0..expected).find(|&t| self.terminated[t] && self.truncated[t]) {
            return Err(SegmentError::BothEnds { index });
        }
        Ok(())
    }

    fn episode_ends_at(&self, t: usize) -> bool {
        self.terminated[t] || self.truncated[t]
    }

    /// V(s_{t+1}) as the TD residual at t sees it.
    fn next_value(&self, t: usize) -> f64 {
        if self.terminated[t] {
            0.0
        } else if self.truncated[t] {
            self.final_value[t]
        } else if t + 1 == self.rewards.len() {
            self.last_value
        } else {
            self.values[t + 1]
        }
    }

    pub fn td_residuals(&self) -> Vec<f64> {
        (0..self.rewards.len())
            .map(|t| self.rewards[t] + self.gamma * self.next_value(t) - self.values[t])
            .collect()
    }

    /// A^(k)_t for every t: the first k TD residuals, discounted, cut at the episode's end.
    pub fn n_step_advantages(&self, k: usize) -> Vec<f64> {
        let deltas = self.td_residuals();
        (0..deltas.len())
            .map(|t| {
                let (mut sum, mut discount) = (0.0, 1.0);
                for l in 0..k {
                    let u = t + l;
                    if u >= deltas.len() {
                        break;
                    }
                    sum += discount * deltas[u];
                    discount *= self.gamma;
                    if self.episode_ends_at(u) {
                        break;
                    }
                }
                sum
            })
            .collect()
    }

    /// GAE(gamma, lambda) by the backward recursion A_t = delta_t + gamma lambda A_{t+1},
    /// restarted at every episode end.
    pub fn gae(&self) -> AdvantageEstimate {
        let deltas = self.td_residuals();
        let mut advantages = vec![0.0; deltas.len()];
        let mut following = 0.0;
        for t in (0..deltas.len()).rev() {
            if self.episode_ends_at(t) {
                following = 0.0;
            }
            following = deltas[t] + self.gamma * self.lambda * following;
            advantages[t] = following;
        }
        let returns = advantages
            .iter()
            .zip(&self.values)
            .map(|(a, v)| a + v)
            .collect();
        AdvantageEstimate {
            advantages,
            returns,
            deltas,
        }
    }
}

/// GAE on a float32 rollout buffer laid out `[step][env]`, for the trainers: the same recursion
/// as `RolloutSegment::gae`, without copying each environment's stretch out.
#[allow(clippy::too_many_arguments)]
pub fn gae_in_place(
    num_envs: usize,
    rewards: &[f32],
    values: &[f32],
    next_values: &[f32],
    episode_ended: &[bool],
    gamma: f32,
    lambda: f32,
    advantages: &mut [f32],
    returns: &mut [f32],
) {
    let steps = rewards.len() / num_envs;
    for env in 0..num_envs {
        let mut following = 0.0f32;
        for t in (0..steps).rev() {
            let i = t * num_envs + env;
            if episode_ended[i] {
                following = 0.0;
            }
            let delta = rewards[i] + gamma * next_values[i] - values[i];
            following = delta + gamma * lambda * following;
            advantages[i] = following;
            returns[i] = following + values[i];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::seeded_rng;
    use rand::Rng as _;

    #[derive(Deserialize)]
    struct Reference {
        cases: Vec<ReferenceCase>,
    }

    #[derive(Deserialize)]
    struct ReferenceCase {
        #[serde(flatten)]
        segment: RolloutSegment,
        advantages: Vec<f64>,
        returns: Vec<f64>,
    }

    #[test]
    fn reproduces_stable_baselines3_to_1e4() {
        let reference: Reference =
            serde_json::from_str(include_str!("../../testdata/gae_sb3.json")).unwrap();
        assert_eq!(reference.cases.len(), 30);
        for (i, case) in reference.cases.iter().enumerate() {
            case.segment.validate().unwrap();
            let estimate = case.segment.gae();
            for t in 0..estimate.advantages.len() {
                assert!(
                    (estimate.advantages[t] - case.advantages[t]).abs() < 1e-4,
                    "case {i} A[{t}]"
                );
                assert!(
                    (estimate.returns[t] - case.returns[t]).abs() < 1e-4,
                    "case {i} R[{t}]"
                );
            }
        }
    }

    fn random_segment(rng: &mut crate::Rng, gamma: f64, lambda: f64) -> RolloutSegment {
        let n = 40;
        let ends: Vec<u8> = (0..n)
            .map(|_| {
                if rng.random::<f64>() < 0.1 {
                    rng.random_range(1..3)
                } else {
                    0
                }
            })
            .collect();
        RolloutSegment {
            rewards: (0..n).map(|_| rng.random_range(-1.0..1.0)).collect(),
            values: (0..n).map(|_| rng.random_range(-2.0..2.0)).collect(),
            terminated: ends.iter().map(|&e| e == 1).collect(),
            truncated: ends.iter().map(|&e| e == 2).collect(),
            final_value: (0..n).map(|_| rng.random_range(-2.0..2.0)).collect(),
            last_value: rng.random_range(-2.0..2.0),
            gamma,
            lambda,
        }
    }

    #[test]
    fn lambda_zero_is_the_td_residual() {
        let mut rng = seeded_rng(1);
        for _ in 0..20 {
            let segment = random_segment(&mut rng, 0.97, 0.0);
            let estimate = segment.gae();
            assert_eq!(estimate.advantages, estimate.deltas);
            assert_eq!(estimate.advantages, segment.n_step_advantages(1));
        }
    }

    #[test]
    fn lambda_one_is_the_monte_carlo_advantage() {
        let mut rng = seeded_rng(2);
        for _ in 0..20 {
            let s = random_segment(&mut rng, 0.9, 1.0);
            let estimate = s.gae();
            for t in 0..s.rewards.len() {
                // Discounted rewards to the episode's end, plus the bootstrap value there.
                let (mut ret, mut discount, mut u) = (0.0, 1.0, t);
                loop {
                    ret += discount * s.rewards[u];
                    discount *= s.gamma;
                    if s.terminated[u] {
                        break;
                    }
                    if s.truncated[u] {
                        ret += discount * s.final_value[u];
                        break;
                    }
                    if u + 1 == s.rewards.len() {
                        ret += discount * s.last_value;
                        break;
                    }
                    u += 1;
                }
                assert!(
                    (estimate.advantages[t] - (ret - s.values[t])).abs() < 1e-9,
                    "t = {t}"
                );
            }
        }
    }

    #[test]
    fn gae_is_the_lambda_weighted_average_of_n_step_estimators() {
        let mut rng = seeded_rng(3);
        for lambda in [0.3, 0.8, 0.95] {
            let s = random_segment(&mut rng, 0.99, lambda);
            let gae = s.gae().advantages;
            let horizon = s.rewards.len();
            // (1 - lambda) sum_{k=1}^{K} lambda^(k-1) A^(k) + lambda^K A^(K): beyond K = the
            // segment length every A^(k) equals A^(K), and their weights sum to lambda^K.
            let mut mixture = vec![0.0; horizon];
            for k in 1..=horizon {
                let weight = (1.0 - lambda) * lambda.powi(k as i32 - 1);
                for (m, a) in mixture.iter_mut().zip(s.n_step_advantages(k)) {
                    *m += weight * a;
                }
            }
            for (m, a) in mixture.iter_mut().zip(s.n_step_advantages(horizon)) {
                *m += lambda.powi(horizon as i32) * a;
            }
            for t in 0..horizon {
                assert!(
                    (gae[t] - mixture[t]).abs() < 1e-9,
                    "lambda {lambda} t {t}: {} vs {}",
                    gae[t],
                    mixture[t]
                );
            }
        }
    }

    #[test]
    fn in_place_buffer_version_matches_the_segment_version() {
        let mut rng = seeded_rng(4);
        let segments: Vec<RolloutSegment> = (0..3)
            .map(|_| random_segment(&mut rng, 0.98, 0.8))
            .collect();
        let (num_envs, steps) = (3, 40);
        let at = |t: usize, e: usize| t * num_envs + e;
        let mut rewards = vec![0.0; steps * num_envs];
        let mut values = rewards.clone();
        let mut next_values = rewards.clone();
        let mut ended = vec![false; steps * num_envs];
        for (e, s) in segments.iter().enumerate() {
            for t in 0..steps {
                rewards[at(t, e)] = s.rewards[t] as f32;
                values[at(t, e)] = s.values[t] as f32;
                next_values[at(t, e)] = s.next_value(t) as f32;
                ended[at(t, e)] = s.episode_ends_at(t);
            }
        }
        let (mut adv, mut ret) = (vec![0.0; steps * num_envs], vec![0.0; steps * num_envs]);
        gae_in_place(
            num_envs,
            &rewards,
            &values,
            &next_values,
            &ended,
            0.98,
            0.8,
            &mut adv,
            &mut ret,
        );
        for (e, s) in segments.iter().enumerate() {
            let estimate = s.gae();
            for t in 0..steps {
                assert!((f64::from(adv[at(t, e)]) - estimate.advantages[t]).abs() < 1e-4);
                assert!((f64::from(ret[at(t, e)]) - estimate.returns[t]).abs() < 1e-4);
            }
        }
    }

    #[test]
    fn inconsistent_segments_are_rejected_by_name() {
        let mut s = random_segment(&mut seeded_rng(5), 0.99, 0.95);
        s.values.pop();
        assert_eq!(
            s.validate(),
            Err(SegmentError::Length {
                field: "values",
                got: 39,
                expected: 40
            })
        );
        let mut s = random_segment(&mut seeded_rng(5), 0.99, 1.5);
        assert_eq!(
            s.validate(),
            Err(SegmentError::OutOfRange {
                name: "lambda",
                value: 1.5
            })
        );
        s.lambda = 0.5;
        s.terminated[3] = true;
        s.truncated[3] = true;
        assert_eq!(s.validate(), Err(SegmentError::BothEnds { index: 3 }));
    }
}
