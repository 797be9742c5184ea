//! What every policy-gradient update shares: what it is given besides the networks and the
//! data, and what it measured. VPG, PPO and TRPO each implement one update on these.

use super::losses::PolicyStats;
use crate::Rng;
use crate::params::ParamValues;

/// What an update function is given besides the networks and the data.
pub struct UpdateContext<'a> {
    pub params: &'a ParamValues,
    pub learning_rate: f64,
    /// The entropy bonus's coefficient now (it may anneal over the run).
    pub ent_coef: f64,
    pub rng: &'a mut Rng,
}

/// What an update function measured, averaged over its gradient steps.
#[derive(Debug, Clone, Default)]
pub struct UpdateStats {
    pub policy_loss: f64,
    pub value_loss: f64,
    pub entropy: f64,
    pub approx_kl: f64,
    pub clip_fraction: f64,
    pub grad_norm: f64,
    pub epochs_run: usize,
    pub stopped_early: bool,
    pub step_size: Option<f64>,
    pub line_search_accepted: Option<bool>,
}

impl UpdateStats {
    pub fn add_policy(&mut self, policy: &PolicyStats) {
        self.policy_loss += policy.loss;
        self.entropy += policy.entropy;
        self.approx_kl += policy.approx_kl;
        self.clip_fraction += policy.clip_fraction;
    }

    pub fn average_over(&mut self, steps: usize) {
        let n = steps.max(1) as f64;
        for field in [
            &mut self.policy_loss,
            &mut self.value_loss,
            &mut self.entropy,
            &mut self.approx_kl,
            &mut self.clip_fraction,
            &mut self.grad_norm,
        ] {
            *field /= n;
        }
    }
}
