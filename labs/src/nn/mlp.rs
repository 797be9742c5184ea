//! A multilayer perceptron h_{l} = act(W_l h_{l-1} + b_l), with a linear output layer.
//!
//! Batches are column-major `features x batch`, one sample a column. All weights and biases
//! live in one flat vector (layer by layer, W column-major then b), so Adam, gradient clipping
//! and TRPO's conjugate gradient all work on plain slices.

use super::Float;
use super::linalg::{MatRef, affine, affine_tanh, gemm, product_times_tanh_derivative};
use super::{Scratch, vectorized_fn};
use crate::Rng;
use nalgebra::DMatrix;
use rand_distr::{Distribution, StandardNormal};

#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Activation {
    Tanh,
    Relu,
}

impl Activation {
    /// A hidden layer's outputs `h = act(w x + bias)`, `m x n` (tanh in the product's own
    /// pass where the tiles take it).
    fn layer_outputs<T: Float>(
        self,
        (w, x): (MatRef<T>, MatRef<T>),
        bias: &[T],
        h: &mut [T],
        (m, n): (usize, usize),
    ) {
        match self {
            Activation::Tanh => affine_tanh(w, x, bias, h, m, n),
            Activation::Relu => {
                affine(w, x, bias, h, m, n);
                relu_in_place(h);
            }
        }
    }

    /// act'(z) of each output h = act(z): 1 - h^2 for tanh, 1[h > 0] for ReLU.
    fn slopes<T: Float>(self, h: &[T]) -> Vec<T> {
        let mut slopes = vec![T::one(); h.len()];
        self.chain_through(&mut slopes, h);
        slopes
    }

    /// The derivative in z carried by a slope act'(z) that multiplied `d` and receives
    /// `adjoint`: adjoint * d * act''(z), which is -2 h (1 - h^2) for tanh and 0 for ReLU.
    fn through_slope<T: Float>(self, adjoint: &[T], d: &[T], h: &[T]) -> Vec<T> {
        let minus_two = T::of_f64(-2.0);
        adjoint
            .iter()
            .zip(d)
            .zip(h)
            .map(|((&a, &d), &h)| match self {
                Activation::Tanh => a * d * minus_two * h * (T::one() - h * h),
                Activation::Relu => T::zero(),
            })
            .collect()
    }

    /// Multiplies each derivative `d` by act'(z), computed from the output h = act(z):
    /// 1 - h^2 for tanh, 1[h > 0] for ReLU.
    fn chain_through<T: Float>(self, d: &mut [T], h: &[T]) {
        match self {
            Activation::Tanh => chain_through_tanh(d, h),
            Activation::Relu => chain_through_relu(d, h),
        }
    }
}

vectorized_fn! {
    fn relu_in_place<T: Float>(z: &mut [T]) {
        z.iter_mut().for_each(|v| *v = v.max(T::zero()));
    }
}

vectorized_fn! {
    fn chain_through_tanh<T: Float>(d: &mut [T], h: &[T]) {
        d.iter_mut().zip(h).for_each(|(d, &h)| *d *= T::one() - h * h);
    }
}

vectorized_fn! {
    fn chain_through_relu<T: Float>(d: &mut [T], h: &[T]) {
        d.iter_mut().zip(h).for_each(|(d, &h)| {
            if h <= T::zero() {
                *d = T::zero()
            }
        });
    }
}

vectorized_fn! {
    /// Sums the columns of `matrix` (column-major, `sum.len()` rows) into `sum`, each entry
    /// column by column in order. Blocks of 64, 8, 2 or 1 rows are summed in a local array,
    /// which stays in registers: summing into `sum` itself waits on a store and a load every
    /// column (four times slower for a 64 x 256 batch).
    fn sum_columns<T: Float>(matrix: &[T], sum: &mut [T]) {
        let rows = sum.len();
        let mut start = 0;
        while start < rows {
            let out = &mut sum[start..];
            start += match out.len() {
                64.. => sum_rows::<T, 64>(matrix, rows, start, out),
                8.. => sum_rows::<T, 8>(matrix, rows, start, out),
                2.. => sum_rows::<T, 2>(matrix, rows, start, out),
                _ => sum_rows::<T, 1>(matrix, rows, start, out),
            };
        }
    }
}

/// The column sums of rows `start..start + R` into the first R entries of `out`; returns R.
#[inline(always)]
fn sum_rows<T: Float, const R: usize>(
    matrix: &[T],
    rows: usize,
    start: usize,
    out: &mut [T],
) -> usize {
    let mut running = [T::zero(); R];
    for column in matrix.chunks_exact(rows) {
        let part: &[T; R] = column[start..start + R].try_into().unwrap();
        running.iter_mut().zip(part).for_each(|(s, &x)| *s += x);
    }
    out[..R].copy_from_slice(&running);
    R
}

impl std::str::FromStr for Activation {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "tanh" => Ok(Activation::Tanh),
            "relu" => Ok(Activation::Relu),
            other => Err(format!("unknown activation '{other}' (tanh, relu)")),
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct MlpConfig {
    /// Input size, hidden sizes..., output size.
    pub sizes: Vec<usize>,
    pub activation: Activation,
    /// Orthogonal-initialisation gain of hidden layers (sqrt 2 in the PPO implementations).
    pub hidden_gain: f64,
    /// Gain of the output layer: 0.01 for a policy (near-uniform start), 1 for a value head.
    pub output_gain: f64,
}

#[derive(Debug, Clone, Copy, PartialEq)]
struct Layer {
    inputs: usize,
    outputs: usize,
    /// Offset of W in the flat parameters; b follows it.
    offset: usize,
}

impl Layer {
    fn weights_len(&self) -> usize {
        self.inputs * self.outputs
    }
    fn bias_offset(&self) -> usize {
        self.offset + self.weights_len()
    }
    fn end(&self) -> usize {
        self.bias_offset() + self.outputs
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct Mlp<T: Float> {
    layers: Vec<Layer>,
    activation: Activation,
    pub params: Vec<T>,
}

/// What the forward pass keeps for the backward pass: every layer's output for a batch.
#[derive(Debug, Clone, Default)]
pub struct Tape<T> {
    batch: usize,
    /// `outputs[0]` is the input; `outputs[l + 1]` is layer l's output (activated for hidden
    /// layers, linear for the last).
    outputs: Vec<Vec<T>>,
    /// Scratch for backpropagated and forward-mode derivatives.
    delta: Scratch<T>,
    delta_next: Scratch<T>,
}

impl<T: Float> Tape<T> {
    pub fn output(&self) -> &[T] {
        self.outputs.last().expect("forward has run")
    }
    pub fn batch(&self) -> usize {
        self.batch
    }
}

impl<T: Float> Mlp<T> {
    /// A network with orthogonal weights (Saxe et al. 2014) scaled by the gains, zero biases.
    pub fn new(config: &MlpConfig, rng: &mut Rng) -> Self {
        assert!(
            config.sizes.len() >= 2,
            "an MLP needs an input and an output size"
        );
        let mut layers = Vec::new();
        let mut offset = 0;
        for pair in config.sizes.windows(2) {
            let layer = Layer {
                inputs: pair[0],
                outputs: pair[1],
                offset,
            };
            offset = layer.end();
            layers.push(layer);
        }
        let mut params = vec![T::zero(); offset];
        let last = layers.len() - 1;
        for (l, layer) in layers.iter().enumerate() {
            let gain = if l == last {
                config.output_gain
            } else {
                config.hidden_gain
            };
            let weights = orthogonal(layer.outputs, layer.inputs, gain, rng);
            for (p, &w) in params[layer.offset..layer.bias_offset()]
                .iter_mut()
                .zip(weights.as_slice())
            {
                *p = T::of_f64(w);
            }
        }
        Mlp {
            layers,
            activation: config.activation,
            params,
        }
    }

    pub fn input_size(&self) -> usize {
        self.layers[0].inputs
    }

    pub fn output_size(&self) -> usize {
        self.layers.last().unwrap().outputs
    }

    pub fn num_params(&self) -> usize {
        self.params.len()
    }

    /// Runs a batch (`input_size x batch`, column-major) forward; the output is `tape.output()`.
    pub fn forward(&self, input: &[T], batch: usize, tape: &mut Tape<T>) {
        assert_eq!(
            input.len(),
            self.input_size() * batch,
            "input is not input_size x batch"
        );
        tape.batch = batch;
        tape.outputs.resize_with(self.layers.len() + 1, Vec::new);
        tape.outputs[0].clear();
        tape.outputs[0].extend_from_slice(input);
        let last = self.layers.len() - 1;
        for (l, layer) in self.layers.iter().enumerate() {
            let (done, rest) = tape.outputs.split_at_mut(l + 1);
            let (h_in, z) = (&done[l], &mut rest[0]);
            z.resize(layer.outputs * batch, T::zero());
            let (w, x) = (self.weights(layer), MatRef::new(h_in, layer.inputs, batch));
            let bias = &self.params[layer.bias_offset()..layer.end()];
            if l == last {
                affine(w, x, bias, z, layer.outputs, batch);
            } else {
                let shape = (layer.outputs, batch);
                self.activation.layer_outputs((w, x), bias, z, shape);
            }
        }
    }

    /// Backpropagation: given dL/d(output) for the taped batch, writes dL/d(params) into
    /// `grad` (overwriting it).
    pub fn backward(&self, tape: &mut Tape<T>, d_output: &[T], grad: &mut [T]) {
        let batch = tape.batch;
        assert_eq!(d_output.len(), self.output_size() * batch);
        assert_eq!(grad.len(), self.params.len());
        tape.delta.get_mut(d_output.len()).copy_from_slice(d_output);
        let mut bias_summed = false;
        for (l, layer) in self.layers.iter().enumerate().rev() {
            let h_in = &tape.outputs[l];
            let delta = tape.delta.get(layer.outputs * batch);
            let dz = MatRef::new(delta, layer.outputs, batch);
            // dL/dW = dZ h_in^T, dL/db = dZ 1.
            let (below, grad_here) = grad.split_at_mut(layer.offset);
            let (dw, db) =
                grad_here[..layer.end() - layer.offset].split_at_mut(layer.weights_len());
            gemm(
                T::one(),
                dz,
                MatRef::new(h_in, layer.inputs, batch).t(),
                T::zero(),
                dw,
                layer.outputs,
                layer.inputs,
            );
            if !bias_summed {
                sum_columns(delta, db);
            }
            if l == 0 {
                break;
            }
            // dL/dh_in = W^T dZ, then through the previous layer's activation: for tanh, as
            // the tiles store the product where they take it, which also sums that layer's
            // bias gradient.
            let delta_next = tape.delta_next.get_mut(layer.inputs * batch);
            let (w_t, rows) = (self.weights(layer).t(), layer.inputs);
            let lower = &self.layers[l - 1];
            let lower_db = &mut below[lower.bias_offset()..lower.end()];
            let fused = self.activation == Activation::Tanh
                && product_times_tanh_derivative(
                    w_t,
                    dz,
                    h_in,
                    (delta_next, lower_db),
                    rows,
                    batch,
                );
            bias_summed = fused;
            if !fused {
                gemm(T::one(), w_t, dz, T::zero(), delta_next, rows, batch);
                self.activation.chain_through(delta_next, h_in);
            }
            std::mem::swap(&mut tape.delta, &mut tape.delta_next);
        }
    }

    /// Forward-mode derivative: how the taped batch's output moves along a parameter direction
    /// (the Jacobian-vector product J v that TRPO's Fisher-vector product needs).
    pub fn jvp(&self, tape: &mut Tape<T>, direction: &[T], out: &mut Vec<T>) {
        assert_eq!(direction.len(), self.params.len());
        let batch = tape.batch;
        let last = self.layers.len() - 1;
        // The input does not move with the parameters.
        tape.delta
            .get_mut(self.input_size() * batch)
            .fill(T::zero());
        for (l, layer) in self.layers.iter().enumerate() {
            let h_in = MatRef::new(&tape.outputs[l], layer.inputs, batch);
            let dh_in = MatRef::new(tape.delta.get(layer.inputs * batch), layer.inputs, batch);
            // dz = dW h_in + W dh_in + db.
            let delta_next = tape.delta_next.get_mut(layer.outputs * batch);
            let dw = MatRef::new(
                &direction[layer.offset..layer.bias_offset()],
                layer.outputs,
                layer.inputs,
            );
            affine(
                dw,
                h_in,
                &direction[layer.bias_offset()..layer.end()],
                delta_next,
                layer.outputs,
                batch,
            );
            gemm(
                T::one(),
                self.weights(layer),
                dh_in,
                T::one(),
                delta_next,
                layer.outputs,
                batch,
            );
            if l != last {
                self.activation
                    .chain_through(delta_next, &tape.outputs[l + 1]);
            }
            std::mem::swap(&mut tape.delta, &mut tape.delta_next);
        }
        out.clear();
        out.extend_from_slice(tape.delta.get(self.output_size() * batch));
    }

    /// The gradient penalty P = sum_b w_b |df/dx_b|^2 of a one-output network on the taped
    /// batch (x_b its column b, w_b its entry of `sample_weights`): returns P, and with `grad`
    /// adds dP/d(params) to it. A discriminator's regulariser: it keeps the logit from turning
    /// steeply between nearby pairs (Gulrajani et al. 2017; R1 of Mescheder et al. 2018 on the
    /// real samples alone).
    ///
    /// df/dx is itself a backward pass, delta_l = (W_{l+1}^T delta_{l+1}) * act'(a_l) from
    /// delta_L = 1 down to df/dx = W_1^T delta_1. P's derivative runs that pass in reverse, up
    /// the layers: each W appears in it directly, and each slope act'(a_l) moves with its
    /// pre-activation a_l, whose derivatives then go down an ordinary backward pass.
    pub fn input_gradient_penalty(
        &self,
        tape: &Tape<T>,
        sample_weights: &[T],
        grad: Option<&mut [T]>,
    ) -> T {
        assert_eq!(self.output_size(), 1, "a gradient penalty needs one output");
        assert_eq!(
            sample_weights.len(),
            tape.batch,
            "one weight per taped sample"
        );
        let slopes: Vec<Vec<T>> = (1..self.layers.len())
            .map(|l| self.activation.slopes(&tape.outputs[l]))
            .collect();
        let mut pass = self.input_gradient_pass(tape.batch, &slopes);
        let two = T::of_f64(2.0);
        let mut penalty = T::zero();
        let inputs = self.input_size();
        for (column, &weight) in pass.d_x.chunks_exact_mut(inputs).zip(sample_weights) {
            penalty += weight * column.iter().map(|&d| d * d).sum::<T>();
            // dP/d(df/dx_b), what the reverse pass starts from.
            column.iter_mut().for_each(|d| *d *= two * weight);
        }
        if let Some(grad) = grad {
            assert_eq!(grad.len(), self.params.len());
            let through_slopes = self.reverse_input_gradient_pass(tape, &slopes, &pass, grad);
            self.backward_from_pre_activations(tape, &slopes, &through_slopes, grad);
        }
        penalty
    }

    /// df/dx of every taped sample, with each hidden layer's df/dh_l and df/da_l on the way.
    fn input_gradient_pass(&self, batch: usize, slopes: &[Vec<T>]) -> InputGradientPass<T> {
        let hidden = self.layers.len() - 1;
        let mut d_pre = vec![Vec::new(); hidden + 1];
        d_pre[hidden] = vec![T::one(); batch];
        let mut d_out = vec![Vec::new(); hidden];
        for l in (1..=hidden).rev() {
            let layer = &self.layers[l];
            let delta = MatRef::new(&d_pre[l], layer.outputs, batch);
            let d_h = product(self.weights(layer).t(), delta, layer.inputs);
            d_pre[l - 1] = d_h
                .iter()
                .zip(&slopes[l - 1])
                .map(|(&d, &s)| d * s)
                .collect();
            d_out[l - 1] = d_h;
        }
        let first = &self.layers[0];
        let delta = MatRef::new(&d_pre[0], first.outputs, batch);
        let d_x = product(self.weights(first).t(), delta, first.inputs);
        InputGradientPass { d_pre, d_out, d_x }
    }

    /// The input-gradient pass in reverse, from `pass.d_x` holding dP/d(df/dx): adds each W's
    /// part to `grad` and returns, for each hidden layer, what its slopes pass on to its
    /// pre-activations.
    fn reverse_input_gradient_pass(
        &self,
        tape: &Tape<T>,
        slopes: &[Vec<T>],
        pass: &InputGradientPass<T>,
        grad: &mut [T],
    ) -> Vec<Vec<T>> {
        let batch = tape.batch;
        let hidden = self.layers.len() - 1;
        let first = &self.layers[0];
        // df/dx = W_1^T delta_1.
        let d_x = MatRef::new(&pass.d_x, first.inputs, batch);
        let delta = MatRef::new(&pass.d_pre[0], first.outputs, batch);
        self.add_weight_gradient(first, (delta, d_x.t()), grad);
        let mut adjoint = product(self.weights(first), d_x, first.outputs);
        let mut through_slopes = Vec::with_capacity(hidden);
        for (l, (slope, d_out)) in slopes.iter().zip(&pass.d_out).enumerate() {
            // delta_l = d_h_l * act'(a_l), then d_h_l = W_{l+1}^T delta_{l+1}.
            let h = &tape.outputs[l + 1];
            through_slopes.push(self.activation.through_slope(&adjoint, d_out, h));
            let d_h: Vec<T> = adjoint.iter().zip(slope).map(|(&a, &s)| a * s).collect();
            let above = &self.layers[l + 1];
            let d_h = MatRef::new(&d_h, above.inputs, batch);
            let delta = MatRef::new(&pass.d_pre[l + 1], above.outputs, batch);
            self.add_weight_gradient(above, (delta, d_h.t()), grad);
            if l + 1 < hidden {
                adjoint = product(self.weights(above), d_h, above.outputs);
            }
        }
        through_slopes
    }

    /// A backward pass of the forward one from derivatives that arrive at the hidden layers'
    /// pre-activations (`at_pre_activations`) rather than at the output, whose value P does
    /// not contain: adds each layer's weight and bias gradients to `grad`.
    fn backward_from_pre_activations(
        &self,
        tape: &Tape<T>,
        slopes: &[Vec<T>],
        at_pre_activations: &[Vec<T>],
        grad: &mut [T],
    ) {
        let batch = tape.batch;
        let hidden = self.layers.len() - 1;
        if hidden == 0 {
            return;
        }
        let mut d_h = vec![T::zero(); self.layers[hidden].inputs * batch];
        for l in (0..hidden).rev() {
            let layer = &self.layers[l];
            let d_a: Vec<T> = (d_h.iter().zip(&slopes[l]))
                .zip(&at_pre_activations[l])
                .map(|((&d, &s), &arriving)| d * s + arriving)
                .collect();
            let d_a = MatRef::new(&d_a, layer.outputs, batch);
            let h_in = MatRef::new(&tape.outputs[l], layer.inputs, batch);
            self.add_weight_gradient(layer, (d_a, h_in.t()), grad);
            let db = &mut grad[layer.bias_offset()..layer.end()];
            for column in d_a.data.chunks_exact(layer.outputs) {
                db.iter_mut().zip(column).for_each(|(g, &d)| *g += d);
            }
            if l > 0 {
                d_h = product(self.weights(layer).t(), d_a, layer.inputs);
            }
        }
    }

    /// Adds `left right` (an outputs x inputs product) to the layer's weight gradient.
    fn add_weight_gradient(
        &self,
        layer: &Layer,
        (left, right): (MatRef<T>, MatRef<T>),
        grad: &mut [T],
    ) {
        let dw = &mut grad[layer.offset..layer.bias_offset()];
        gemm(
            T::one(),
            left,
            right,
            T::one(),
            dw,
            layer.outputs,
            layer.inputs,
        );
    }

    fn weights(&self, layer: &Layer) -> MatRef<'_, T> {
        MatRef::new(
            &self.params[layer.offset..layer.bias_offset()],
            layer.outputs,
            layer.inputs,
        )
    }
}

/// What the input-gradient pass keeps for its reverse: each layer's df/da_l (the output's
/// is 1), each hidden layer's df/dh_l, and df/dx, each `size x batch`.
struct InputGradientPass<T> {
    d_pre: Vec<Vec<T>>,
    d_out: Vec<Vec<T>>,
    d_x: Vec<T>,
}

/// `a b` as a new column-major matrix of `rows` rows.
fn product<T: Float>(a: MatRef<T>, b: MatRef<T>, rows: usize) -> Vec<T> {
    let columns = if b.transposed { b.rows } else { b.cols };
    let mut c = vec![T::zero(); rows * columns];
    gemm(T::one(), a, b, T::zero(), &mut c, rows, columns);
    c
}

/// A `rows x cols` matrix with orthonormal rows or columns (whichever are fewer), times `gain`:
/// the QR factor of a Gaussian matrix with the signs fixed so the draw is uniform (Haar).
fn orthogonal(rows: usize, cols: usize, gain: f64, rng: &mut Rng) -> DMatrix<f64> {
    let (tall_rows, tall_cols) = (rows.max(cols), rows.min(cols));
    let gaussian = DMatrix::from_fn(tall_rows, tall_cols, |_, _| StandardNormal.sample(rng));
    let qr = gaussian.qr();
    let (mut q, r) = (qr.q(), qr.r());
    for j in 0..tall_cols {
        if r[(j, j)] < 0.0 {
            q.column_mut(j).neg_mut();
        }
    }
    let q = if rows >= cols { q } else { q.transpose() };
    q * gain
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::seeded_rng;

    fn config(sizes: &[usize], activation: Activation) -> MlpConfig {
        MlpConfig {
            sizes: sizes.to_vec(),
            activation,
            hidden_gain: 1.3,
            output_gain: 0.7,
        }
    }

    fn relative_error(a: f64, b: f64) -> f64 {
        (a - b).abs() / (a.abs() + b.abs()).max(1e-8)
    }

    /// A scalar loss of the output with a known gradient: L = sum_ij c_ij * y_ij.
    fn loss(net: &Mlp<f64>, x: &[f64], batch: usize, c: &[f64]) -> f64 {
        let mut tape = Tape::default();
        net.forward(x, batch, &mut tape);
        tape.output().iter().zip(c).map(|(y, c)| y * c).sum()
    }

    fn random_vec(n: usize, rng: &mut Rng) -> Vec<f64> {
        (0..n).map(|_| StandardNormal.sample(rng)).collect()
    }

    /// A network with non-zero biases, so that their gradients are exercised away from the
    /// initial point.
    fn away_from_its_start(sizes: &[usize], activation: Activation, rng: &mut Rng) -> Mlp<f64> {
        let mut net = Mlp::<f64>::new(&config(sizes, activation), rng);
        net.params.iter_mut().for_each(|p| *p += 0.1);
        net
    }

    #[test]
    fn backward_matches_finite_differences_for_every_parameter() {
        let mut rng = seeded_rng(1);
        for (sizes, activation) in [
            (vec![3, 5, 4, 2], Activation::Tanh),
            (vec![4, 6, 1], Activation::Relu),
            (vec![5, 3], Activation::Tanh),
        ] {
            let net = away_from_its_start(&sizes, activation, &mut rng);
            let batch = 7;
            let x = random_vec(sizes[0] * batch, &mut rng);
            let c = random_vec(sizes.last().unwrap() * batch, &mut rng);
            let mut tape = Tape::default();
            net.forward(&x, batch, &mut tape);
            let mut grad = vec![0.0; net.num_params()];
            net.backward(&mut tape, &c, &mut grad);
            for i in 0..net.num_params() {
                let h = 1e-6;
                let mut plus = net.clone();
                plus.params[i] += h;
                let mut minus = net.clone();
                minus.params[i] -= h;
                let numeric =
                    (loss(&plus, &x, batch, &c) - loss(&minus, &x, batch, &c)) / (2.0 * h);
                let err = relative_error(grad[i], numeric);
                assert!(
                    err < 1e-4 || (grad[i] - numeric).abs() < 1e-9,
                    "{sizes:?} param {i}: {} vs {numeric}",
                    grad[i]
                );
            }
        }
    }

    #[test]
    fn bias_gradients_sum_each_row_in_column_order_past_a_block() {
        // 64 rows fill one register block exactly; 75 take one of each size (64, 8, 2, 1); an
        // output layer's one or two rows, and 3, 100 and 130, leave remainders.
        let mut rng = seeded_rng(6);
        for rows in [1, 2, 3, 64, 75, 100, 130] {
            let columns = 37;
            let matrix: Vec<f32> = (0..rows * columns)
                .map(|_| StandardNormal.sample(&mut rng))
                .collect();
            let mut sum = vec![f32::NAN; rows];
            sum_columns(&matrix, &mut sum);
            for (row, &got) in sum.iter().enumerate() {
                let in_order = (0..columns).fold(0.0f32, |s, c| s + matrix[c * rows + row]);
                assert_eq!(got.to_bits(), in_order.to_bits(), "{rows} rows, row {row}");
            }
        }
    }

    #[test]
    fn jvp_matches_finite_differences_along_a_direction() {
        let mut rng = seeded_rng(2);
        let net = Mlp::<f64>::new(&config(&[3, 8, 8, 2], Activation::Tanh), &mut rng);
        let batch = 5;
        let x = random_vec(3 * batch, &mut rng);
        let v = random_vec(net.num_params(), &mut rng);
        let mut tape = Tape::default();
        net.forward(&x, batch, &mut tape);
        let mut jv = Vec::new();
        net.jvp(&mut tape, &v, &mut jv);
        let h = 1e-6;
        let shifted = |sign: f64| {
            let mut moved = net.clone();
            moved
                .params
                .iter_mut()
                .zip(&v)
                .for_each(|(p, d)| *p += sign * h * d);
            let mut t = Tape::default();
            moved.forward(&x, batch, &mut t);
            t.output().to_vec()
        };
        let (plus, minus) = (shifted(1.0), shifted(-1.0));
        for i in 0..jv.len() {
            let numeric = (plus[i] - minus[i]) / (2.0 * h);
            assert!(
                relative_error(jv[i], numeric) < 1e-4,
                "output {i}: {} vs {numeric}",
                jv[i]
            );
        }
    }

    /// The penalty's value against input gradients taken by finite differences of the
    /// output, and its parameter gradient against finite differences of that value.
    #[test]
    fn input_gradient_penalty_matches_finite_differences() {
        let mut rng = seeded_rng(7);
        for (sizes, activation) in [
            (vec![3, 5, 4, 1], Activation::Tanh),
            (vec![4, 6, 1], Activation::Tanh),
            (vec![4, 6, 1], Activation::Relu),
            (vec![5, 1], Activation::Tanh),
        ] {
            let net = away_from_its_start(&sizes, activation, &mut rng);
            let batch = 6;
            let x = random_vec(sizes[0] * batch, &mut rng);
            let weights: Vec<f64> = (0..batch).map(|b| [0.0, 0.5, 2.0][b % 3]).collect();
            let penalty_of = |net: &Mlp<f64>, grad: Option<&mut [f64]>| {
                let mut tape = Tape::default();
                net.forward(&x, batch, &mut tape);
                net.input_gradient_penalty(&tape, &weights, grad)
            };
            let mut grad = vec![0.0; net.num_params()];
            let penalty = penalty_of(&net, Some(&mut grad));
            let h = 1e-5;
            let numeric_penalty: f64 = (0..batch)
                .map(|b| {
                    let slope = |i: usize| {
                        let moved = |by: f64| {
                            let mut x = x[b * sizes[0]..(b + 1) * sizes[0]].to_vec();
                            x[i] += by;
                            loss(&net, &x, 1, &[1.0])
                        };
                        (moved(h) - moved(-h)) / (2.0 * h)
                    };
                    weights[b] * (0..sizes[0]).map(|i| slope(i).powi(2)).sum::<f64>()
                })
                .sum();
            assert!(
                relative_error(penalty, numeric_penalty) < 1e-6,
                "{sizes:?}: {penalty} vs {numeric_penalty}"
            );
            for (i, &analytic) in grad.iter().enumerate() {
                let shifted = |by: f64| {
                    let mut moved = net.clone();
                    moved.params[i] += by;
                    penalty_of(&moved, None)
                };
                let numeric = (shifted(h) - shifted(-h)) / (2.0 * h);
                assert!(
                    relative_error(analytic, numeric) < 1e-5 || (analytic - numeric).abs() < 1e-8,
                    "{sizes:?} {activation:?} param {i}: {analytic} vs {numeric}"
                );
            }
        }
    }

    #[test]
    fn orthogonal_init_has_orthonormal_rows_or_columns_times_the_gain() {
        let mut rng = seeded_rng(3);
        for (rows, cols) in [(64, 4), (2, 64), (16, 16)] {
            let w = orthogonal(rows, cols, 2.0, &mut rng);
            let gram = if rows >= cols {
                w.transpose() * &w
            } else {
                &w * w.transpose()
            };
            let n = rows.min(cols);
            assert!(
                (gram - DMatrix::identity(n, n) * 4.0).amax() < 1e-10,
                "{rows}x{cols}"
            );
        }
    }

    #[test]
    fn f32_and_f64_networks_agree() {
        let cfg = config(&[4, 64, 64, 2], Activation::Tanh);
        let net64 = Mlp::<f64>::new(&cfg, &mut seeded_rng(4));
        let net32 = Mlp::<f32>::new(&cfg, &mut seeded_rng(4));
        let x64 = random_vec(4 * 3, &mut seeded_rng(5));
        let x32: Vec<f32> = x64.iter().map(|&v| v as f32).collect();
        let (mut t64, mut t32) = (Tape::default(), Tape::default());
        net64.forward(&x64, 3, &mut t64);
        net32.forward(&x32, 3, &mut t32);
        for (a, b) in t64.output().iter().zip(t32.output()) {
            assert!((a - f64::from(*b)).abs() < 1e-5);
        }
    }
}
