//! A policy-gradient run as a state machine: each `step()` collects one rollout, estimates
//! advantages with GAE, applies the algorithm's update and reports what happened. Parameters
//! may change between steps. The trainer owns no thread, clock, socket or file.

use super::learner::Learner;
use super::losses::Surrogate;
use super::minibatch::Minibatch;
use super::rollout::Rollout;
use super::schema::Algorithm;
use super::update::UpdateContext;
use super::{ppo, trpo, vpg};
use crate::env::gridworld::Gridworld;
use crate::env::vec_env::{FinishedEpisode, VecEnv};
use crate::env::{Env, EnvError};
use crate::job::ScalarSpec;
use crate::nn::categorical;
use crate::nn::schedule::LinearSchedule;
use crate::params::{ParamError, ParamValues};
use crate::{Rng, stream, stream_rng};
use nalgebra::DMatrix;
use serde::Serialize;
use std::collections::VecDeque;

/// Episodes that the reported mean return and length average over.
pub const RETURN_WINDOW: usize = 20;

/// Everything one update reports.
#[derive(Debug, Clone, PartialEq, Serialize, serde::Deserialize)]
pub struct UpdateReport {
    pub update: u64,
    pub env_steps: u64,
    pub episodes: u64,
    /// Mean return and length of the last `RETURN_WINDOW` finished episodes (None before any).
    pub mean_return: Option<f64>,
    pub mean_length: Option<f64>,
    pub policy_loss: f64,
    pub value_loss: f64,
    pub entropy: f64,
    pub approx_kl: f64,
    /// Exact mean KL(pi_old || pi_new) over the rollout's states, after the update.
    pub kl: f64,
    pub clip_fraction: f64,
    pub explained_variance: f64,
    pub grad_norm: f64,
    pub learning_rate: f64,
    pub clip_eps: Option<f64>,
    pub beta: Option<f64>,
    pub step_size: Option<f64>,
    pub line_search_accepted: Option<bool>,
    pub epochs_run: usize,
    /// Episodes that ended during this update's rollout.
    pub finished: Vec<EpisodeSummary>,
}

/// An update's scalar figures, in the order `UpdateReport::scalars` gives them: one list for
/// every table, chart and recording of the metrics.
pub const SCALARS: [ScalarSpec; 15] = [
    ScalarSpec::new("return", "mean return", "return"),
    ScalarSpec::new("episode_length", "episode length", "episode length"),
    ScalarSpec::new("episodes", "episodes finished", "episodes"),
    ScalarSpec::new("policy_loss", "policy loss", "losses"),
    ScalarSpec::new("value_loss", "value loss", "losses"),
    ScalarSpec::new("entropy", "entropy", "entropy"),
    ScalarSpec::new("approx_kl", "approx KL", "KL divergence"),
    ScalarSpec::new("kl", "exact KL", "KL divergence"),
    ScalarSpec::new("clip_fraction", "clip fraction", "clip fraction"),
    ScalarSpec::new(
        "explained_variance",
        "explained variance",
        "explained variance",
    ),
    ScalarSpec::new("grad_norm", "gradient norm", "gradient norm"),
    ScalarSpec::new("learning_rate", "learning rate", "coefficients"),
    ScalarSpec::new("clip_eps", "clip range", "coefficients"),
    ScalarSpec::new("beta", "KL coefficient beta", "coefficients"),
    ScalarSpec::new("step_size", "TRPO step size", "coefficients"),
];

/// Whether `algorithm`'s updates report `scalar`: each algorithm's own coefficient (PPO-Clip's
/// clip range, PPO-KL's beta, TRPO's step size) only it does; everything else every one does.
fn reports(algorithm: Algorithm, scalar: &ScalarSpec) -> bool {
    match scalar.name {
        "clip_eps" => algorithm == Algorithm::PpoClip,
        "beta" => algorithm == Algorithm::PpoKl,
        "step_size" => algorithm == Algorithm::Trpo,
        _ => true,
    }
}

/// The scalars `algorithm`'s updates report, in `SCALARS`' order: no chart, column or series
/// is declared that the run would leave empty.
pub fn scalars_of(algorithm: Algorithm) -> Vec<ScalarSpec> {
    SCALARS
        .into_iter()
        .filter(|scalar| reports(algorithm, scalar))
        .collect()
}

impl UpdateReport {
    /// The figures of `scalars_of(algorithm)`, in its order.
    pub fn scalars_for(&self, algorithm: Algorithm) -> Vec<Option<f64>> {
        SCALARS
            .iter()
            .zip(self.scalars())
            .filter(|(scalar, _)| reports(algorithm, scalar))
            .map(|(_, value)| value)
            .collect()
    }

    /// Each of `SCALARS`' figures; None where it does not apply (yet) or is not finite.
    pub fn scalars(&self) -> [Option<f64>; 15] {
        [
            self.mean_return,
            self.mean_length,
            Some(self.episodes as f64),
            Some(self.policy_loss),
            Some(self.value_loss),
            Some(self.entropy),
            Some(self.approx_kl),
            Some(self.kl),
            Some(self.clip_fraction),
            Some(self.explained_variance),
            Some(self.grad_norm),
            Some(self.learning_rate),
            self.clip_eps,
            self.beta,
            self.step_size,
        ]
        .map(|value| value.filter(|v| v.is_finite()))
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, serde::Deserialize)]
pub struct EpisodeSummary {
    pub episode_return: f64,
    pub length: u32,
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum TrainError {
    #[error("training diverged at update {update}: {what} is not finite")]
    Diverged { update: u64, what: &'static str },
    #[error(transparent)]
    Env(#[from] EnvError),
    #[error(transparent)]
    Param(#[from] ParamError),
}

pub struct PolicyGradient<E: Env> {
    algorithm: Algorithm,
    params: ParamValues,
    venv: VecEnv<E>,
    learner: Learner,
    rollout: Rollout,
    minibatch: Minibatch,
    rng: Rng,
    /// The KL variant's running penalty coefficient.
    beta: f64,
    env_steps: u64,
    updates: u64,
    episodes: u64,
    recent: VecDeque<EpisodeSummary>,
    finished: Vec<FinishedEpisode>,
}

impl<E: Env> PolicyGradient<E> {
    pub fn new(algorithm: Algorithm, params: ParamValues, prototype: E, seed: u64) -> Self {
        let mut rng = stream_rng(seed, stream::TRAINER);
        let venv = VecEnv::new(prototype, params.usize("num_envs"), seed);
        let learner = Learner::new(venv.obs_dim(), venv.n_actions(), &params, &mut rng);
        let beta = params.find("beta").unwrap_or(0.0);
        PolicyGradient {
            algorithm,
            params,
            venv,
            learner,
            rollout: Rollout::default(),
            minibatch: Minibatch::default(),
            rng,
            beta,
            env_steps: 0,
            updates: 0,
            episodes: 0,
            recent: VecDeque::with_capacity(RETURN_WINDOW),
            finished: Vec::new(),
        }
    }

    pub fn algorithm(&self) -> Algorithm {
        self.algorithm
    }

    pub fn params(&self) -> &ParamValues {
        &self.params
    }

    pub fn env_steps(&self) -> u64 {
        self.env_steps
    }

    pub fn learner(&mut self) -> &mut Learner {
        &mut self.learner
    }

    /// Changes a live parameter; it takes effect at the next update.
    pub fn set_param(&mut self, name: &str, value: f64) -> Result<(), ParamError> {
        self.params.set_live(name, value)?;
        if name == "beta" {
            self.beta = value;
        }
        Ok(())
    }

    /// Fraction of the run's `total_steps` done, for the linear schedules.
    fn progress(&self) -> f64 {
        self.env_steps as f64 / self.params.get("total_steps")
    }

    /// A parameter's value now: annealed linearly to 0 over the run when `flag` is set.
    fn annealed(&self, name: &str, flag: &str) -> f64 {
        let value = self.params.get(name);
        if self.params.flag(flag) {
            LinearSchedule::to_zero(value).at(self.progress())
        } else {
            value
        }
    }

    /// One rollout and one update.
    pub fn step(&mut self) -> Result<UpdateReport, TrainError> {
        self.step_with_rewards(|_| {})
    }

    /// One rollout and one update, the rollout's rewards first replaced by `relabel`: GAIL
    /// trains on a learned reward. The returns reported stay the environment's.
    pub fn step_with_rewards(
        &mut self,
        relabel: impl FnOnce(&mut Rollout),
    ) -> Result<UpdateReport, TrainError> {
        let params = &self.params;
        let learning_rate = self.annealed("learning_rate", "anneal_lr");
        let num_envs = self.venv.num_envs();
        self.finished.clear();
        self.rollout.collect(
            &mut self.venv,
            &mut self.learner,
            params.usize("num_steps"),
            &mut self.rng,
            &mut self.finished,
        )?;
        relabel(&mut self.rollout);
        self.rollout.compute_advantages(
            num_envs,
            self.params.get("gamma") as f32,
            self.params.get("gae_lambda") as f32,
        );
        let explained_variance = self.rollout.explained_variance();
        let clip_eps = (self.algorithm == Algorithm::PpoClip)
            .then(|| self.annealed("clip_eps", "anneal_clip"));
        let beta = (self.algorithm == Algorithm::PpoKl).then_some(self.beta);
        let mut context = UpdateContext {
            params: &self.params,
            learning_rate,
            ent_coef: self.annealed("ent_coef", "anneal_ent"),
            rng: &mut self.rng,
        };
        let (learner, rollout, minibatch) = (&mut self.learner, &self.rollout, &mut self.minibatch);
        let stats = match self.algorithm {
            Algorithm::Vpg => vpg::update(learner, rollout, minibatch, &mut context),
            Algorithm::PpoClip => ppo::update(
                learner,
                rollout,
                minibatch,
                &mut context,
                Surrogate::Clipped {
                    eps: clip_eps.unwrap(),
                },
            ),
            Algorithm::PpoKl => ppo::update(
                learner,
                rollout,
                minibatch,
                &mut context,
                Surrogate::KlPenalty { beta: self.beta },
            ),
            Algorithm::Trpo => trpo::update(learner, rollout, minibatch, &mut context),
        };
        let kl = self.kl_to_behaviour_policy();
        if let Some(current) = beta
            && self.params.flag("adaptive_beta")
        {
            self.beta = ppo::adapt_beta(current, kl, self.params.get("d_targ"));
        }
        self.env_steps += self.rollout.len() as u64;
        self.updates += 1;
        let finished = self.record_episodes();
        let report = UpdateReport {
            update: self.updates,
            env_steps: self.env_steps,
            episodes: self.episodes,
            mean_return: self.mean_recent(|e| e.episode_return),
            mean_length: self.mean_recent(|e| f64::from(e.length)),
            policy_loss: stats.policy_loss,
            value_loss: stats.value_loss,
            entropy: stats.entropy,
            approx_kl: stats.approx_kl,
            kl,
            clip_fraction: stats.clip_fraction,
            explained_variance,
            grad_norm: stats.grad_norm,
            learning_rate,
            clip_eps,
            beta,
            step_size: stats.step_size,
            line_search_accepted: stats.line_search_accepted,
            epochs_run: stats.epochs_run,
            finished,
        };
        self.check_finite(&report)?;
        Ok(report)
    }

    fn record_episodes(&mut self) -> Vec<EpisodeSummary> {
        let finished: Vec<EpisodeSummary> = self
            .finished
            .iter()
            .map(|e| EpisodeSummary {
                episode_return: e.episode_return,
                length: e.length,
            })
            .collect();
        for &episode in &finished {
            if self.recent.len() == RETURN_WINDOW {
                self.recent.pop_front();
            }
            self.recent.push_back(episode);
        }
        self.episodes += finished.len() as u64;
        finished
    }

    fn mean_recent(&self, field: impl Fn(&EpisodeSummary) -> f64) -> Option<f64> {
        (!self.recent.is_empty())
            .then(|| self.recent.iter().map(field).sum::<f64>() / self.recent.len() as f64)
    }

    /// r_t = pi_new(a_t|s_t) / pi_old(a_t|s_t) for every sample of the last rollout, after its
    /// update: how far the update moved each ratio.
    pub fn last_rollout_ratios(&mut self) -> Vec<f64> {
        let (n, a) = (self.rollout.len(), self.rollout.n_actions);
        let mut new_log_probs = vec![0.0; n * a];
        self.learner
            .log_probs(&self.rollout.obs, n, &mut new_log_probs);
        (0..n)
            .map(|i| {
                let new = new_log_probs[i * a + self.rollout.actions[i]];
                f64::from(new - self.rollout.log_prob_taken[i]).exp()
            })
            .collect()
    }

    /// Exact mean KL(pi_old || pi_new) over the rollout's states.
    fn kl_to_behaviour_policy(&mut self) -> f64 {
        let (n, a) = (self.rollout.len(), self.rollout.n_actions);
        let mut new_log_probs = vec![0.0; n * a];
        self.learner
            .log_probs(&self.rollout.obs, n, &mut new_log_probs);
        let rollout = &self.rollout;
        categorical::mean_kl(rollout.log_probs(), rollout.probs(), &new_log_probs, a)
    }

    fn check_finite(&self, report: &UpdateReport) -> Result<(), TrainError> {
        let update = report.update;
        let checks = [
            ("the policy loss", report.policy_loss),
            ("the value loss", report.value_loss),
            ("the entropy", report.entropy),
            ("the KL divergence", report.kl),
        ];
        for (what, value) in checks {
            if !value.is_finite() {
                return Err(TrainError::Diverged { update, what });
            }
        }
        if self
            .learner
            .policy
            .params
            .iter()
            .chain(&self.learner.value.params)
            .any(|p| !p.is_finite())
        {
            return Err(TrainError::Diverged {
                update,
                what: "a network parameter",
            });
        }
        Ok(())
    }

    /// Mean return of `episodes` episodes with the greedy (most probable) action, on fresh
    /// environments drawn from the evaluation stream of `seed`; training state is untouched.
    pub fn evaluate(&mut self, prototype: &E, episodes: usize, seed: u64) -> Result<f64, EnvError> {
        let mut rng = stream_rng(seed, stream::EVALUATION);
        let mut env = prototype.clone();
        let (mut obs, mut log_probs) = (vec![0.0; env.obs_dim()], vec![0.0; env.n_actions()]);
        let mut total = 0.0;
        for _ in 0..episodes {
            env.reset(&mut rng);
            loop {
                env.write_obs(&mut obs);
                self.learner.log_probs(&obs, 1, &mut log_probs);
                let outcome = env.step(categorical::argmax(&log_probs), &mut rng)?;
                total += outcome.reward;
                if outcome.episode_ended() {
                    break;
                }
            }
        }
        Ok(total / episodes as f64)
    }
}

impl PolicyGradient<Gridworld> {
    /// Every state's observation, one after another.
    fn all_state_observations(&self) -> Vec<f32> {
        let grid = &self.venv.envs()[0];
        let (n, dim) = (grid.layout().n_states(), self.venv.obs_dim());
        let mut obs = vec![0.0f32; n * dim];
        for (s, out) in obs.chunks_mut(dim).enumerate() {
            grid.observe_state(s, out);
        }
        obs
    }

    /// How many samples of the last rollout were in each state (one-hot observations only).
    pub fn rollout_visits(&self) -> Vec<u32> {
        let dim = self.venv.obs_dim();
        let mut visits = vec![0u32; self.venv.envs()[0].layout().n_states()];
        for obs in self.rollout.obs.chunks(dim) {
            if let Some(state) = obs
                .iter()
                .position(|&x| x == 1.0)
                .filter(|&s| s < visits.len())
            {
                visits[state] += 1;
            }
        }
        visits
    }

    /// The value network's estimate for every state.
    pub fn state_values(&mut self) -> Vec<f32> {
        let obs = self.all_state_observations();
        let mut values = vec![0.0f32; obs.len() / self.venv.obs_dim()];
        self.learner.values(&obs, values.len(), &mut values);
        values
    }

    /// The current policy as an |S| x |A| table, for exact evaluation against the model.
    pub fn policy_table(&mut self) -> DMatrix<f64> {
        let obs = self.all_state_observations();
        let (n_actions, n) = (self.venv.n_actions(), obs.len() / self.venv.obs_dim());
        let mut log_probs = vec![0.0f32; n * n_actions];
        self.learner.log_probs(&obs, n, &mut log_probs);
        let mut table = DMatrix::from_fn(n, n_actions, |s, a| {
            f64::from(log_probs[s * n_actions + a]).exp()
        });
        // float32 probabilities sum to 1 only to float32 precision.
        for mut row in table.row_iter_mut() {
            let sum = row.sum();
            row /= sum;
        }
        table
    }
}
