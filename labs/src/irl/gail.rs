//! Generative adversarial imitation learning (Ho and Ermon 2016).
//!
//! A discriminator D(s, a), the probability that a state-action pair is the expert's, learns to
//! tell the expert's pairs from the policy's: it maximises E_expert[log D] + E_pi[log(1 - D)].
//! The policy is trained by the PPO trainer on a reward made of D instead of the environment's,
//! so it learns to make pairs the discriminator takes for the expert's. Each step:
//! 1. one rollout of the policy;
//! 2. a few epochs of the discriminator on the rollout's pairs against the expert's, its
//!    logit kept smooth around the expert's pairs by a gradient penalty (R1, Mescheder et al.
//!    2018; Orsini et al. 2021 found such a penalty the regulariser that matters most);
//! 3. the rollout's rewards replaced by each pair's learned reward;
//! 4. one PPO-Clip update.
//!
//! The learned reward is -log(1 - D) on CartPole, as in the `imitation` library. It is always
//! positive, so besides imitating it pays an episode for lasting, which on CartPole is the
//! true task. On a gridworld, where the goal ends the episode, it is the logit
//! log D - log(1 - D) (the form AIRL uses): positive on pairs like the expert's, negative on the
//! others, so neither lasting nor ending pays by itself. The third form, log D, is always
//! negative and pays for ending an episode early: on the cliff the policy learns to jump. The
//! environment's own return is still measured, to judge the imitation by the true objective.

use crate::env::Env;
use crate::env::gridworld::Gridworld;
use crate::imitation::trajectory::{Demonstrated, Trajectory};
use crate::nn::adam::Adam;
use crate::nn::mlp::{Activation, Mlp, MlpConfig, Tape};
use crate::params::{ParamSpec, ParamValues};
use crate::pg::schema::Algorithm;
use crate::pg::trainer::{PolicyGradient, TrainError, UpdateReport};
use crate::{Rng, stream, stream_rng};
use nalgebra::DMatrix;
use rand::Rng as _;
use rand::seq::SliceRandom;
use serde::Serialize;

/// The PPO-Clip parameters of the environment (the gridworld's defaults on a gridworld), then
/// the expert's and the discriminator's.
pub fn schema(on_gridworld: bool) -> Vec<ParamSpec> {
    let mut specs = if on_gridworld {
        let ppo = Algorithm::PpoClip.gridworld_schema().into_iter();
        ppo.map(|spec| match spec.name {
            "total_steps" => spec.with_default(150_000.0),
            _ => spec,
        })
        .collect()
    } else {
        Algorithm::PpoClip.schema()
    };
    specs.extend([
        ParamSpec::integer(
            "expert_episodes",
            20.0,
            1.0,
            1000.0,
            "scripted expert episodes, when no demonstrations are given",
        ),
        ParamSpec::integer(
            "disc_hidden_layers",
            if on_gridworld { 0.0 } else { 1.0 },
            0.0,
            4.0,
            "hidden layers of the discriminator (0: logistic regression over the pair's features)",
        ),
        ParamSpec::integer(
            "disc_hidden_size",
            32.0,
            1.0,
            256.0,
            "units per hidden layer of the discriminator",
        ),
        ParamSpec::float(
            "disc_learning_rate",
            if on_gridworld { 0.01 } else { 1e-3 },
            0.0,
            1.0,
            "the discriminator's Adam learning rate",
        )
        .live(),
        ParamSpec::integer(
            "disc_epochs",
            if on_gridworld { 1.0 } else { 2.0 },
            1.0,
            50.0,
            "discriminator passes over each rollout",
        )
        .live(),
        ParamSpec::integer(
            "disc_minibatch",
            128.0,
            1.0,
            8192.0,
            "policy pairs per discriminator step (beside as many expert pairs)",
        ),
        // A network's logit, left alone, grows steep between the expert's pairs and the
        // policy's once it can tell them apart: on CartPole 7 seeds of 96 then fell from the
        // expert's return late in the run (1 of 288 with the penalty). A table of logits over
        // one-hot states has no nearby pairs to keep smooth: the penalty would only shrink it.
        ParamSpec::float(
            "disc_gradient_penalty",
            if on_gridworld { 0.0 } else { 1.0 },
            0.0,
            100.0,
            "weight of the R1 gradient penalty: the mean squared gradient of the logit in the expert's pairs (0: none)",
        )
        .live(),
        // On a gridworld the logit, of either sign: a reward that only pays (-log(1 - D))
        // makes wandering pay, one that only punishes (log D) makes the nearest pit pay.
        ParamSpec::integer(
            "reward_form",
            if on_gridworld { 2.0 } else { 0.0 },
            0.0,
            2.0,
            "the policy's reward: 0 = -log(1 - D) (positive: lasting pays), 1 = log D (negative: ending pays), 2 = log D - log(1 - D) (either sign)",
        )
        .live(),
        ParamSpec::integer(
            "evaluation_episodes",
            20.0,
            1.0,
            10_000.0,
            "greedy episodes that measure the final policy's true return",
        ),
    ]);
    if on_gridworld {
        specs.push(ParamSpec::float(
            "expert_noise",
            0.0,
            0.0,
            1.0,
            "chance that the scripted expert acts at random",
        ));
    }
    specs
}

/// Which function of D the policy is paid. The sign is a bias of its own: a positive reward
/// pays for lasting, so on a map whose goal ends the episode the policy learns to wander; a
/// negative one pays for ending, so it learns to jump into the nearest pit. The logit has
/// either sign (the form AIRL uses), and a gridworld's policy learns to follow the expert.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RewardForm {
    /// -log(1 - D).
    MinusLogOneMinusD,
    /// log D.
    LogD,
    /// log D - log(1 - D).
    Logit,
}

impl RewardForm {
    pub fn from_params(params: &ParamValues) -> Self {
        match params.usize("reward_form") {
            0 => RewardForm::MinusLogOneMinusD,
            1 => RewardForm::LogD,
            _ => RewardForm::Logit,
        }
    }

    /// The reward of a pair whose logit is z = log D - log(1 - D): -log(1 - D) = softplus(z),
    /// log D = -softplus(-z). Computed from z, neither overflows where D is 0 or 1 in floats.
    pub fn of_logit(self, z: f32) -> f32 {
        match self {
            RewardForm::MinusLogOneMinusD => softplus(z),
            RewardForm::LogD => -softplus(-z),
            RewardForm::Logit => z,
        }
    }
}

/// log(1 + e^z), without overflow.
fn softplus(z: f32) -> f32 {
    z.max(0.0) + (-z.abs()).exp().ln_1p()
}

fn sigmoid(z: f32) -> f32 {
    1.0 / (1.0 + (-z).exp())
}

/// How well the discriminator tells the pairs apart after fitting a rollout.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct DiscriminatorFit {
    /// The cross-entropy, the expert's pairs and the policy's weighted equally.
    pub loss: f64,
    /// The share it labels right (D > 1/2 on the expert's, D < 1/2 on the policy's), each
    /// side weighted equally: 1/2 is chance.
    pub accuracy: f64,
    /// Mean D on the expert's pairs and on the policy's; both tend to 1/2 as the policy's
    /// pairs become indistinguishable from the expert's.
    pub expert_d: f64,
    pub policy_d: f64,
    /// The mean squared slope |d logit / dx|^2 at the expert's pairs of the fit's minibatches,
    /// each before its step: what the gradient penalty keeps down. It grows as the logit turns
    /// into a cliff between the expert's pairs and the policy's.
    pub expert_slope: f64,
}

/// D(s, a) = sigmoid(f(x(s, a))), f an MLP (with no hidden layer, a linear function).
pub struct Discriminator {
    net: Mlp<f32>,
    adam: Adam<f32>,
    tape: Tape<f32>,
    grad: Vec<f32>,
    obs_dim: usize,
    /// The weight lambda of the R1 penalty lambda * mean_expert |d logit / dx|^2.
    gradient_penalty: f64,
}

impl Discriminator {
    pub fn new(obs_dim: usize, n_actions: usize, params: &ParamValues, rng: &mut Rng) -> Self {
        let hidden = params.usize("disc_hidden_size");
        let mut sizes = vec![(obs_dim + 1) * n_actions];
        sizes.extend(std::iter::repeat_n(
            hidden,
            params.usize("disc_hidden_layers"),
        ));
        sizes.push(1);
        let config = MlpConfig {
            sizes,
            activation: Activation::Tanh,
            hidden_gain: std::f64::consts::SQRT_2,
            output_gain: 1.0,
        };
        let net = Mlp::new(&config, rng);
        let adam = Adam::new(net.num_params(), params.get("disc_learning_rate"), 1e-8);
        Discriminator {
            grad: vec![0.0; net.num_params()],
            net,
            adam,
            tape: Tape::default(),
            obs_dim,
            gradient_penalty: params.get("disc_gradient_penalty"),
        }
    }

    fn width(&self) -> usize {
        self.net.input_size()
    }

    pub fn set_learning_rate(&mut self, learning_rate: f64) {
        self.adam.learning_rate = learning_rate;
    }

    /// The features x(s, a) of each pair, one pair after another: the observation and a
    /// constant 1 in the block of the action taken, zeros in the others. A linear discriminator
    /// then has its own weights for each action; on a gridworld's one-hot states, one logit
    /// per state and action.
    pub fn features(&self, obs: &[f32], actions: &[usize]) -> Vec<f32> {
        let (width, block) = (self.width(), self.obs_dim + 1);
        let mut features = vec![0.0; width * actions.len()];
        for ((x, o), &a) in features
            .chunks_exact_mut(width)
            .zip(obs.chunks_exact(self.obs_dim))
            .zip(actions)
        {
            x[a * block..a * block + self.obs_dim].copy_from_slice(o);
            x[a * block + self.obs_dim] = 1.0;
        }
        features
    }

    /// z = log D - log(1 - D) of each pair (features as `features` lays them out).
    pub fn logits(&mut self, features: &[f32]) -> Vec<f32> {
        let batch = features.len() / self.width();
        self.net.forward(features, batch, &mut self.tape);
        self.tape.output().to_vec()
    }

    /// `epochs` passes over the policy's pairs in shuffled minibatches, each beside as many of
    /// the expert's pairs drawn at random: Adam steps down the cross-entropy with the expert's
    /// pairs labelled 1 and the policy's 0.
    pub fn fit(
        &mut self,
        expert: &[f32],
        policy: &[f32],
        epochs: usize,
        minibatch: usize,
        rng: &mut Rng,
    ) -> DiscriminatorFit {
        let width = self.width();
        let n_expert = expert.len() / width;
        let mut order: Vec<usize> = (0..policy.len() / width).collect();
        let (mut batch, mut slopes) = (Vec::new(), Vec::new());
        for _ in 0..epochs {
            order.shuffle(rng);
            for chunk in order.chunks(minibatch) {
                batch.clear();
                for &i in chunk {
                    batch.extend_from_slice(&policy[i * width..(i + 1) * width]);
                }
                for _ in chunk {
                    let j = rng.random_range(0..n_expert);
                    batch.extend_from_slice(&expert[j * width..(j + 1) * width]);
                }
                slopes.push(self.descend(&batch, chunk.len()));
            }
        }
        let expert_slope = slopes.iter().sum::<f64>() / slopes.len().max(1) as f64;
        self.measure(expert, policy, expert_slope)
    }

    /// One step on `count` policy pairs followed by `count` expert pairs. The cross-entropy's
    /// derivative in a logit is sigmoid(z) - y; the gradient penalty adds its own. Returns the
    /// mean squared slope of the logit at the expert's pairs, before the step.
    fn descend(&mut self, batch: &[f32], count: usize) -> f64 {
        self.net.forward(batch, 2 * count, &mut self.tape);
        let scale = 1.0 / (2 * count) as f32;
        let d_logits: Vec<f32> = self
            .tape
            .output()
            .iter()
            .enumerate()
            .map(|(i, &z)| (sigmoid(z) - if i < count { 0.0 } else { 1.0 }) * scale)
            .collect();
        self.net.backward(&mut self.tape, &d_logits, &mut self.grad);
        let slope = self.penalise_slope(count);
        self.adam.step(&mut self.net.params, &self.grad);
        slope
    }

    /// The mean squared slope |d logit / dx|^2 at the taped minibatch's expert pairs, which
    /// follow its `count` policy pairs; with a penalty (R1: on the expert's pairs alone) its
    /// gradient times the penalty's weight is added to the step's. Without one the slope is
    /// still measured, for the chart (by the input-gradient pass alone).
    fn penalise_slope(&mut self, count: usize) -> f64 {
        let penalised = self.gradient_penalty > 0.0;
        let scale = if penalised {
            self.gradient_penalty
        } else {
            1.0
        };
        let weight = (scale / count as f64) as f32;
        let weights: Vec<f32> = (0..2 * count)
            .map(|i| if i < count { 0.0 } else { weight })
            .collect();
        let grad = penalised.then_some(&mut self.grad[..]);
        let penalty = self.net.input_gradient_penalty(&self.tape, &weights, grad);
        f64::from(penalty) / scale
    }

    /// How well the discriminator tells `expert` from `policy`, with the slope of its fit.
    fn measure(&mut self, expert: &[f32], policy: &[f32], expert_slope: f64) -> DiscriminatorFit {
        let (expert_z, policy_z) = (self.logits(expert), self.logits(policy));
        let mean = |z: &[f32], f: &dyn Fn(f32) -> f32| {
            z.iter().map(|&z| f64::from(f(z))).sum::<f64>() / z.len().max(1) as f64
        };
        let right = |z: f32, expert: bool| f32::from(u8::from((z > 0.0) == expert));
        DiscriminatorFit {
            loss: 0.5 * (mean(&expert_z, &|z| softplus(-z)) + mean(&policy_z, &softplus)),
            accuracy: 0.5
                * (mean(&expert_z, &|z| right(z, true)) + mean(&policy_z, &|z| right(z, false))),
            expert_d: mean(&expert_z, &sigmoid),
            policy_d: mean(&policy_z, &sigmoid),
            expert_slope,
        }
    }
}

/// What one GAIL step reports.
#[derive(Debug, Clone, Serialize)]
pub struct GailReport {
    /// The PPO update, its returns the environment's own.
    #[serde(flatten)]
    pub update: UpdateReport,
    pub discriminator: DiscriminatorFit,
    /// The mean learned reward of the rollout's steps, the reward PPO was given.
    pub learned_reward: f64,
    /// The demonstrations' mean return, for comparison.
    pub expert_return: f64,
}

pub struct Gail<E: Demonstrated> {
    trainer: PolicyGradient<E>,
    prototype: E,
    discriminator: Discriminator,
    /// The features of every demonstrated pair.
    expert_pairs: Vec<f32>,
    expert_return: f64,
    rng: Rng,
}

impl<E: Demonstrated> Gail<E> {
    /// GAIL imitating `demonstrations`, recorded as `prototype` records them: each recorded
    /// observation is turned into the one the policy sees before the discriminator compares
    /// them (a gridworld records the state's number, its policy sees the state's features).
    pub fn new(
        prototype: E,
        demonstrations: &[Trajectory],
        params: ParamValues,
        seed: u64,
    ) -> Result<Self, String> {
        let (obs, actions): (Vec<f32>, Vec<usize>) =
            demonstrations.iter().flat_map(Trajectory::pairs).fold(
                (Vec::new(), Vec::new()),
                |(mut obs, mut actions), (o, a)| {
                    obs.extend(prototype.observation_of(o));
                    actions.push(a);
                    (obs, actions)
                },
            );
        if actions.is_empty() {
            return Err("GAIL needs at least one demonstrated step".into());
        }
        let mut rng = stream_rng(seed, stream::DISCRIMINATOR);
        let discriminator = Discriminator::new(
            prototype.obs_dim(),
            prototype.n_actions(),
            &params,
            &mut rng,
        );
        let expert_return = demonstrations
            .iter()
            .map(Trajectory::episode_return)
            .sum::<f64>()
            / demonstrations.len() as f64;
        Ok(Gail {
            expert_pairs: discriminator.features(&obs, &actions),
            trainer: PolicyGradient::new(Algorithm::PpoClip, params, prototype.clone(), seed),
            prototype,
            discriminator,
            expert_return,
            rng,
        })
    }

    pub fn params(&self) -> &ParamValues {
        self.trainer.params()
    }

    pub fn trainer(&mut self) -> &mut PolicyGradient<E> {
        &mut self.trainer
    }

    pub fn set_param(&mut self, name: &str, value: f64) -> Result<(), crate::params::ParamError> {
        self.trainer.set_param(name, value)?;
        match name {
            "disc_learning_rate" => self.discriminator.set_learning_rate(value),
            "disc_gradient_penalty" => self.discriminator.gradient_penalty = value,
            _ => {}
        }
        Ok(())
    }

    /// One rollout, the discriminator fitted to it, its rewards replaced, one PPO update.
    pub fn step(&mut self) -> Result<GailReport, TrainError> {
        let params = self.trainer.params();
        let (epochs, minibatch) = (params.usize("disc_epochs"), params.usize("disc_minibatch"));
        let form = RewardForm::from_params(params);
        let Gail {
            trainer,
            discriminator,
            expert_pairs,
            rng,
            ..
        } = self;
        let mut fitted = None;
        let mut learned_reward = 0.0;
        let update = trainer.step_with_rewards(|rollout| {
            let pairs = discriminator.features(&rollout.obs, &rollout.actions);
            fitted = Some(discriminator.fit(expert_pairs, &pairs, epochs, minibatch, rng));
            for (reward, z) in rollout.rewards.iter_mut().zip(discriminator.logits(&pairs)) {
                *reward = form.of_logit(z);
            }
            learned_reward = rollout.rewards.iter().map(|&r| f64::from(r)).sum::<f64>()
                / rollout.rewards.len().max(1) as f64;
        })?;
        Ok(GailReport {
            update,
            discriminator: fitted.expect("the rollout was relabelled"),
            learned_reward,
            expert_return: self.expert_return,
        })
    }

    /// The greedy policy's mean true return over `evaluation_episodes` fresh episodes.
    pub fn evaluate(&mut self, seed: u64) -> Result<f64, String> {
        let episodes = self.trainer.params().usize("evaluation_episodes");
        self.trainer
            .evaluate(&self.prototype, episodes, seed)
            .map_err(|e| e.to_string())
    }
}

impl Gail<Gridworld> {
    /// The learned reward of every state and action, |S| x |A|, in the reward form in use.
    pub fn reward_table(&mut self) -> DMatrix<f64> {
        let grid = &self.prototype;
        let (n, n_actions, dim) = (grid.layout().n_states(), grid.n_actions(), grid.obs_dim());
        let mut obs = vec![0.0f32; n * n_actions * dim];
        for (i, out) in obs.chunks_mut(dim).enumerate() {
            grid.observe_state(i / n_actions, out);
        }
        let actions: Vec<usize> = (0..n * n_actions).map(|i| i % n_actions).collect();
        let logits = self
            .discriminator
            .logits(&self.discriminator.features(&obs, &actions));
        let form = RewardForm::from_params(self.trainer.params());
        DMatrix::from_fn(n, n_actions, |s, a| {
            f64::from(form.of_logit(logits[s * n_actions + a]))
        })
    }

    /// Each state's learned reward under the current policy, sum_a pi(a|s) r(s, a): what PPO
    /// is paid there, and the policy.
    pub fn reward_under_policy(&mut self) -> (Vec<f64>, DMatrix<f64>) {
        let rewards = self.reward_table();
        let policy = self.trainer.policy_table();
        let per_state = rewards
            .row_iter()
            .zip(policy.row_iter())
            .map(|(r, p)| r.dot(&p))
            .collect();
        (per_state, policy)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::env::gridworld::Features;
    use crate::env::maps;
    use crate::imitation::experts::GridExpert;

    #[test]
    fn both_reward_forms_are_their_function_of_d_even_where_d_rounds_to_0_or_1() {
        for z in [-8.0f32, -1.0, 0.0, 0.5, 3.0] {
            let d = f64::from(sigmoid(z));
            let minus_log = RewardForm::MinusLogOneMinusD.of_logit(z);
            let log_d = RewardForm::LogD.of_logit(z);
            assert!(
                (f64::from(minus_log) + (1.0 - d).ln()).abs() < 1e-5,
                "z = {z}"
            );
            assert!((f64::from(log_d) - d.ln()).abs() < 1e-5, "z = {z}");
            assert!(minus_log > 0.0 && log_d < 0.0);
        }
        // At z = 100, D is 1 in f32 and log(1 - D) would be -inf; the reward stays finite.
        assert!((RewardForm::MinusLogOneMinusD.of_logit(100.0) - 100.0).abs() < 1e-3);
        assert!((RewardForm::LogD.of_logit(-100.0) + 100.0).abs() < 1e-3);
    }

    fn gridworld_params() -> ParamValues {
        ParamValues::defaults(schema(true))
    }

    #[test]
    fn the_discriminator_learns_to_tell_apart_pairs_that_differ_only_in_the_action() {
        let mut rng = crate::seeded_rng(5);
        let mut discriminator = Discriminator::new(3, 2, &gridworld_params(), &mut rng);
        let obs: Vec<f32> = (0..200).flat_map(|i| [(i % 3) as f32, 1.0, -0.5]).collect();
        let expert = discriminator.features(&obs, &[0; 200]);
        let policy = discriminator.features(&obs, &[1; 200]);
        // Before any fit there is no slope of one to report.
        let before = discriminator.measure(&expert, &policy, f64::NAN);
        let after = discriminator.fit(&expert, &policy, 30, 32, &mut rng);
        assert!(after.loss < 0.5 * before.loss, "{before:?} -> {after:?}");
        assert_eq!(after.accuracy, 1.0);
        assert!(after.expert_d > 0.9 && after.policy_d < 0.1, "{after:?}");
    }

    /// The mean squared gradient of the logit in the expert's pairs, the quantity R1 penalises.
    fn expert_steepness(discriminator: &mut Discriminator, expert: &[f32]) -> f32 {
        let batch = expert.len() / discriminator.width();
        discriminator
            .net
            .forward(expert, batch, &mut discriminator.tape);
        let weights = vec![1.0 / batch as f32; batch];
        let tape = &discriminator.tape;
        discriminator
            .net
            .input_gradient_penalty(tape, &weights, None)
    }

    #[test]
    fn the_gradient_penalty_flattens_the_logit_around_the_experts_pairs() {
        let steepness_after_fitting = |penalty: f64| {
            let mut params = ParamValues::defaults(schema(false));
            params.set("disc_gradient_penalty", penalty).unwrap();
            let mut rng = crate::seeded_rng(5);
            let mut discriminator = Discriminator::new(3, 2, &params, &mut rng);
            let obs: Vec<f32> = (0..200).flat_map(|i| [(i % 3) as f32, 1.0, -0.5]).collect();
            let expert = discriminator.features(&obs, &[0; 200]);
            let policy = discriminator.features(&obs, &[1; 200]);
            let fit = discriminator.fit(&expert, &policy, 30, 32, &mut rng);
            (expert_steepness(&mut discriminator, &expert), fit)
        };
        let (steep, free_fit) = steepness_after_fitting(0.0);
        let (flat, penalised_fit) = steepness_after_fitting(10.0);
        assert!(
            flat < 0.25 * steep,
            "{flat} against {steep} without the penalty"
        );
        // The fit reports its minibatches' slope, with the penalty and without.
        assert!(
            penalised_fit.expert_slope < 0.25 * free_fit.expert_slope,
            "{penalised_fit:?}, {free_fit:?}"
        );
        // Flatter, it still tells the pairs apart, only less sharply.
        assert_eq!(penalised_fit.accuracy, 1.0, "{penalised_fit:?}");
        assert!(
            penalised_fit.loss > free_fit.loss,
            "{penalised_fit:?}, {free_fit:?}"
        );
    }

    /// What each form pays, over every state and action of the learned table and on average
    /// over the rollout PPO was given: the sign decides whether ending an episode pays.
    #[test]
    fn each_reward_form_pays_with_its_sign() {
        let grid = Gridworld::new(maps::named("small").unwrap(), Features::OneHot);
        let expert = GridExpert::new(grid.layout(), 0.99, 0.0).unwrap();
        let demonstrations = expert.demonstrate(&mut grid.clone(), 5, &mut crate::seeded_rng(1));
        let mut gail = Gail::new(grid, &demonstrations, gridworld_params(), 2).unwrap();
        let mut paid_under = |form: f64| {
            gail.set_param("reward_form", form).unwrap();
            let learned = gail.step().unwrap().learned_reward;
            (learned, gail.reward_table())
        };
        let (positive, table) = paid_under(0.0);
        assert!(positive > 0.0 && table.iter().all(|&r| r > 0.0));
        let (negative, table) = paid_under(1.0);
        assert!(negative < 0.0 && table.iter().all(|&r| r < 0.0));
        let (_, table) = paid_under(2.0);
        assert!(table.iter().any(|&r| r > 0.0) && table.iter().any(|&r| r < 0.0));
    }

    /// A gridworld records a demonstration's states by number; the discriminator must see them
    /// as the policy does, one-hot, or the expert's pairs are told apart by their layout alone.
    #[test]
    fn the_expert_pairs_are_the_policys_features_of_each_demonstrated_step() {
        let grid = Gridworld::new(maps::named("small").unwrap(), Features::OneHot);
        let expert = GridExpert::new(grid.layout(), 0.99, 0.0).unwrap();
        let demonstrations = expert.demonstrate(&mut grid.clone(), 3, &mut crate::seeded_rng(1));
        let steps: Vec<(usize, usize)> = demonstrations
            .iter()
            .flat_map(Trajectory::pairs)
            .map(|(obs, action)| (obs[0] as usize, action))
            .collect();
        let gail = Gail::new(grid.clone(), &demonstrations, gridworld_params(), 0).unwrap();
        let n = grid.layout().n_states();
        let width = (n + 1) * 4;
        assert_eq!(gail.expert_pairs.len(), steps.len() * width);
        for (pair, &(state, action)) in gail.expert_pairs.chunks(width).zip(&steps) {
            let ones: Vec<usize> = (0..width).filter(|&i| pair[i] != 0.0).collect();
            let block = action * (n + 1);
            assert_eq!(
                ones,
                [block + state, block + n],
                "state {state}, action {action}"
            );
        }
    }
}
