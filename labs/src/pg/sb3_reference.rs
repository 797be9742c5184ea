//! Test fixtures read from `testdata/ppo_sb3.json` and `testdata/trpo_sb3.json`: a batch and
//! the networks' parameters, as Stable-Baselines3 saw them (written by
//! `scripts/make_sb3_references.py`).

use super::learner::Learner;
use super::rollout::Rollout;
use super::schema::Algorithm;
use crate::params::ParamValues;
use crate::seeded_rng;
use serde::Deserialize;
use serde::de::DeserializeOwned;

/// The cases of a reference file (`{"source", "layout", "cases": [...]}`).
pub fn read_cases<T: DeserializeOwned>(json: &str) -> Vec<T> {
    #[derive(Deserialize)]
    struct Reference<T> {
        cases: Vec<T>,
    }
    serde_json::from_str::<Reference<T>>(json).unwrap().cases
}

/// The parameters of both networks in the engine's flat layout.
#[derive(Deserialize)]
pub struct Networks {
    pub policy: Vec<f32>,
    pub value: Vec<f32>,
}

/// The fixed batch SB3 trained on, and the networks it started from.
#[derive(Deserialize)]
pub struct Batch {
    pub initial_parameters: Networks,
    pub obs: Vec<f32>,
    pub actions: Vec<usize>,
    pub log_probs: Vec<f32>,
    pub log_prob_taken: Vec<f32>,
    pub values: Vec<f32>,
    pub advantages: Vec<f32>,
    pub returns: Vec<f32>,
}

impl Batch {
    /// `algorithm`'s defaults with `settings` applied, and a learner holding SB3's initial
    /// networks.
    pub fn learner(
        &self,
        algorithm: Algorithm,
        settings: &[(&str, f64)],
    ) -> (Learner, ParamValues) {
        let mut params = algorithm.default_params();
        params
            .set("minibatch_size", self.actions.len() as f64)
            .unwrap();
        for &(name, value) in settings {
            params.set(name, value).unwrap();
        }
        let mut learner = Learner::new(4, 2, &params, &mut seeded_rng(0));
        assert_eq!(
            learner.policy.params.len(),
            self.initial_parameters.policy.len()
        );
        assert_eq!(
            learner.value.params.len(),
            self.initial_parameters.value.len()
        );
        learner
            .policy
            .params
            .clone_from(&self.initial_parameters.policy);
        learner
            .value
            .params
            .clone_from(&self.initial_parameters.value);
        (learner, params)
    }

    pub fn rollout(&self) -> Rollout {
        let mut rollout = Rollout::default();
        rollout.obs_dim = 4;
        rollout.n_actions = 2;
        rollout.obs.clone_from(&self.obs);
        rollout.actions.clone_from(&self.actions);
        rollout.set_log_probs(&self.log_probs);
        rollout.log_prob_taken.clone_from(&self.log_prob_taken);
        rollout.values.clone_from(&self.values);
        rollout.advantages.clone_from(&self.advantages);
        rollout.returns.clone_from(&self.returns);
        rollout
    }
}

pub fn assert_close(what: &str, ours: f64, theirs: f64, relative: f64) {
    assert!(
        (ours - theirs).abs() <= 1e-7 + relative * theirs.abs(),
        "{what}: policylab {ours}, Stable-Baselines3 {theirs}"
    );
}

pub fn largest_difference(ours: &[f32], theirs: &[f32]) -> f32 {
    assert_eq!(ours.len(), theirs.len());
    ours.iter()
        .zip(theirs)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f32::max)
}
