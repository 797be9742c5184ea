//! The networks being trained: a policy MLP with a categorical head and a separate value MLP
//! (as in the rl-zoo CartPole configuration), their Adam optimisers and reusable buffers.

use crate::Rng;
use crate::nn::adam::Adam;
use crate::nn::categorical;
use crate::nn::grad_clip::clip_grad_norm;
use crate::nn::mlp::{Activation, Mlp, MlpConfig, Tape};
use crate::params::ParamValues;

pub struct Learner {
    pub policy: Mlp<f32>,
    pub value: Mlp<f32>,
    pub policy_adam: Adam<f32>,
    pub value_adam: Adam<f32>,
    /// The activations of the last forward pass, of either network: each backward pass (and
    /// TRPO's Fisher-vector products) reads its own network's forward before the other network
    /// runs, and one set of buffers keeps a minibatch's working set in a 512 KiB L2 cache (a
    /// tape each took 2% longer in a training run on a Zen 3).
    pub tape: Tape<f32>,
    pub policy_grad: Vec<f32>,
    pub value_grad: Vec<f32>,
    pub n_actions: usize,
}

impl Learner {
    pub fn new(obs_dim: usize, n_actions: usize, params: &ParamValues, rng: &mut Rng) -> Self {
        let hidden = vec![params.usize("hidden_size"); params.usize("hidden_layers")];
        let activation = if params.flag("relu") {
            Activation::Relu
        } else {
            Activation::Tanh
        };
        let sizes = |out: usize| [vec![obs_dim], hidden.clone(), vec![out]].concat();
        let gain = 2f64.sqrt();
        let policy = Mlp::new(
            &MlpConfig {
                sizes: sizes(n_actions),
                activation,
                hidden_gain: gain,
                output_gain: 0.01,
            },
            rng,
        );
        let value = Mlp::new(
            &MlpConfig {
                sizes: sizes(1),
                activation,
                hidden_gain: gain,
                // A linear critic (a table, over one-hot states) starts at V = 0 as tabular TD
                // does: random initial values send the policy after rewards that are not there.
                output_gain: if hidden.is_empty() { 0.0 } else { 1.0 },
            },
            rng,
        );
        let (lr, eps) = (params.get("learning_rate"), params.get("adam_eps"));
        Learner {
            policy_adam: Adam::new(policy.num_params(), lr, eps),
            value_adam: Adam::new(value.num_params(), lr, eps),
            policy_grad: vec![0.0; policy.num_params()],
            value_grad: vec![0.0; value.num_params()],
            policy,
            value,
            tape: Tape::default(),
            n_actions,
        }
    }

    /// log pi(. | s) for a batch of observations, `n_actions` per sample.
    pub fn log_probs(&mut self, obs: &[f32], batch: usize, out: &mut [f32]) {
        self.policy.forward(obs, batch, &mut self.tape);
        categorical::log_softmax(self.tape.output(), self.n_actions, out);
    }

    pub fn values(&mut self, obs: &[f32], batch: usize, out: &mut [f32]) {
        self.value.forward(obs, batch, &mut self.tape);
        out.copy_from_slice(self.tape.output());
    }

    pub fn value_of(&mut self, obs: &[f32]) -> f32 {
        let mut out = [0.0];
        self.values(obs, 1, &mut out);
        out[0]
    }

    /// Clips the gradients of both networks together, takes the Adam steps, and returns the
    /// norm before clipping.
    pub fn apply_gradients(
        &mut self,
        learning_rate: f64,
        max_grad_norm: f64,
        policy: bool,
        value: bool,
    ) -> f64 {
        let mut groups: Vec<&mut [f32]> = Vec::with_capacity(2);
        if policy {
            groups.push(&mut self.policy_grad);
        }
        if value {
            groups.push(&mut self.value_grad);
        }
        let limit = if max_grad_norm > 0.0 {
            max_grad_norm
        } else {
            f64::INFINITY
        };
        let norm = clip_grad_norm(&mut groups, limit);
        if policy {
            self.policy_adam.learning_rate = learning_rate;
            self.policy_adam
                .step(&mut self.policy.params, &self.policy_grad);
        }
        if value {
            self.value_adam.learning_rate = learning_rate;
            self.value_adam
                .step(&mut self.value.params, &self.value_grad);
        }
        norm
    }
}
