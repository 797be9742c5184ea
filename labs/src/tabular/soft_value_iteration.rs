//! The two passes of maximum-causal-entropy IRL (Ziebart 2010) on a finite horizon H, with a
//! state-only reward r(s):
//! backward, soft value iteration: Q_{H-1}(s, a) = r(s); Q_t(s, a) = r(s) + gamma sum_s' P(s'|s,a)
//! V_{t+1}(s'); V_t(s) = log sum_a exp Q_t(s, a); pi_t(a|s) = exp(Q_t(s, a) - V_t(s));
//! forward, occupancy: D_0 = mu_0, D_{t+1}(s') = sum_{s,a} D_t(s) pi_t(a|s) P(s'|s, a) for
//! t < H, and the discounted occupancy sum_{t=0}^{H} gamma^t D_t.
//! These are the conventions of the `imitation` library's `mce_partition_fh` and
//! `mce_occupancy_measures`.

use super::mdp::SparseTransitions;
use super::vector_math::{exp_of_nonnegative, ln_of_positive};
use nalgebra::{DMatrix, DVector};
use simdeez::math::SimdMathF64Core;
use simdeez::prelude::*;
use simdeez::simd_runtime_generate;
use std::ops::Range;

/// The dynamics both passes need, for every state at once. Per-action arrays are action-major:
/// entry a * |S| + s belongs to state s and action a, so each pass runs down contiguous columns.
pub trait Dynamics: Send + Sync {
    fn n_states(&self) -> usize;
    fn n_actions(&self) -> usize;
    /// One step of the backward pass: V_t into `value` and pi_t into `policy`.
    fn soft_backup(&self, step: &BackupStep<'_>, value: &mut [f64], policy: &mut [f64]);
    /// One step of the forward pass: `next[s']` += sum_{s, a} d(s) pi(a|s) P(s' | s, a).
    fn advance(&self, d: &[f64], policy: &[f64], next: &mut [f64]);
    /// Marks in `into` every state some action may lead to from a state marked in `from`.
    fn reach(&self, from: &[bool], into: &mut [bool]);
}

/// What one step of the backward pass reads.
pub struct BackupStep<'a> {
    pub reward: &'a [f64],
    pub gamma: f64,
    /// V_{t+1}; None at the last step, where Q = r.
    pub later: Option<&'a [f64]>,
    /// The states whose V_t and pi_t are needed, and those where V_{t+1} was computed (None:
    /// all). The dynamics may compute more.
    pub needed: Option<(&'a StateSet, &'a StateSet)>,
}

/// Some of a model's states, as runs of consecutive states.
#[derive(Debug, Clone, PartialEq)]
pub struct StateSet {
    runs: Vec<Range<usize>>,
}

impl StateSet {
    /// The states marked in `marked`.
    pub fn new(marked: &[bool]) -> Self {
        let mut runs: Vec<Range<usize>> = Vec::new();
        for s in (0..marked.len()).filter(|&s| marked[s]) {
            match runs.last_mut() {
                Some(run) if run.end == s => run.end += 1,
                _ => runs.push(s..s + 1),
            }
        }
        StateSet { runs }
    }

    pub fn contains(&self, s: usize) -> bool {
        let after = self.runs.partition_point(|run| run.end <= s);
        self.runs.get(after).is_some_and(|run| run.start <= s)
    }
}

/// The first state of each vector of `width` states from `states.start` that holds a state
/// of `set` (of every one, without a set), in order, into `firsts`.
fn vectors_holding(
    set: Option<&StateSet>,
    states: Range<usize>,
    width: usize,
    firsts: &mut Vec<usize>,
) {
    firsts.clear();
    let Some(set) = set else {
        firsts.extend(states.step_by(width));
        return;
    };
    let from = set.runs.partition_point(|run| run.end <= states.start);
    let mut next = states.start;
    for run in set.runs[from..]
        .iter()
        .take_while(|run| run.start < states.end)
    {
        // From the vector that holds the run's first state here (unless the run before
        // ended in it) to the one that holds its last.
        let start = states.start + (run.start.max(states.start) - states.start) / width * width;
        let end = run.end.min(states.end);
        firsts.extend((start.max(next)..end).step_by(width));
        next = next.max(end.next_multiple_of(width));
    }
}

impl Dynamics for SparseTransitions {
    fn n_states(&self) -> usize {
        SparseTransitions::n_states(self)
    }

    fn n_actions(&self) -> usize {
        SparseTransitions::n_actions(self)
    }

    fn soft_backup(&self, step: &BackupStep<'_>, value: &mut [f64], policy: &mut [f64]) {
        // E_a(s) = sum_s' P(s'|s, a) V_{t+1}(s').
        let expected: Vec<f64> = match step.later {
            Some(v) => self
                .action_major()
                .iter()
                .map(|successors| successors.iter().map(|&(s2, p)| p * v[s2]).sum())
                .collect(),
            None => vec![0.0; self.action_major().len()],
        };
        let backup = SoftBackup {
            reward: step.reward,
            gamma: step.gamma,
            expected: &expected,
        };
        backup.write(value, policy);
    }

    fn reach(&self, from: &[bool], into: &mut [bool]) {
        // The successor lists are action-major: entry a * |S| + s is state s's.
        let marked = from.iter().cycle();
        for (_, successors) in marked.zip(self.action_major()).filter(|(m, _)| **m) {
            for &(s2, _) in successors {
                into[s2] = true;
            }
        }
    }

    fn advance(&self, d: &[f64], policy: &[f64], next: &mut [f64]) {
        let flow = policy
            .chunks_exact(SparseTransitions::n_states(self))
            .flat_map(|pi_a| pi_a.iter().zip(d));
        for ((&p_a, &d_s), successors) in flow.zip(self.action_major()) {
            for &(s2, p) in successors {
                next[s2] += d_s * p_a * p;
            }
        }
    }
}

/// Slipping dynamics, as a gridworld's: with probability `slip` the chosen action is replaced
/// by one drawn uniformly from all of them, and an executed action leads to one state. So
/// P(taken | a) = slip / |A| + (1 - slip) [taken = a]: a part every action shares and a part
/// of its own, which lets the backup take one exponential a state instead of one an action.
#[derive(Debug, Clone, PartialEq)]
pub struct SlipDynamics {
    n_states: usize,
    n_actions: usize,
    /// At taken * n_states + s: the state the executed action leads to.
    next: Vec<usize>,
    /// At taken * (chunks of CHUNK states) + chunk: where that chunk's states lead, as runs.
    runs: Vec<Vec<Run>>,
    slip: f64,
}

/// States `first..first + len` that one executed action leads to `to..to + len`, in order. On
/// a gridworld a move shifts most of a row by the same offset, so a chunk of states leads to a
/// few runs, and both passes copy or add whole slices instead of an entry at a time.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Run {
    first: usize,
    to: usize,
    len: usize,
}

impl Run {
    fn states(&self) -> std::ops::Range<usize> {
        self.first..self.first + self.len
    }

    fn successors(&self) -> std::ops::Range<usize> {
        self.to..self.to + self.len
    }
}

impl SlipDynamics {
    /// `next[s * |A| + taken]` is the state that executing `taken` in s leads to.
    pub fn new(next: Vec<usize>, n_actions: usize, slip: f64) -> Self {
        let n_states = next.len() / n_actions;
        let next: Vec<usize> = (0..next.len())
            .map(|i| next[(i % n_states) * n_actions + i / n_states])
            .collect();
        let runs = next
            .chunks_exact(n_states.max(1))
            .flat_map(|reached| {
                (0..n_states)
                    .step_by(CHUNK)
                    .map(|chunk| runs_of(reached, chunk))
            })
            .collect();
        SlipDynamics {
            n_states,
            n_actions,
            next,
            runs,
            slip,
        }
    }

    fn reached_by(&self, taken: usize) -> &[usize] {
        &self.next[taken * self.n_states..(taken + 1) * self.n_states]
    }

    /// The runs executing `taken` makes of the chunk that starts at state `chunk`.
    fn runs_from(&self, taken: usize, chunk: usize) -> &[Run] {
        &self.runs[taken * self.n_states.div_ceil(CHUNK) + chunk / CHUNK]
    }

    /// (slip / |A|, 1 - slip): the probability any action is executed, and what the chosen one
    /// adds to it.
    fn shared_and_own(&self) -> (f64, f64) {
        (self.slip / self.n_actions as f64, 1.0 - self.slip)
    }
}

/// The runs `reached` (one action's successors) makes of the chunk that starts at `chunk`.
fn runs_of(reached: &[usize], chunk: usize) -> Vec<Run> {
    let mut runs: Vec<Run> = Vec::new();
    for (s, &to) in reached.iter().enumerate().skip(chunk).take(CHUNK) {
        match runs.last_mut() {
            Some(run) if run.to + run.len == to => run.len += 1,
            _ => runs.push(Run {
                first: s,
                to,
                len: 1,
            }),
        }
    }
    runs
}

/// The exponent unit of `SlipBackup`'s scaled exponentials: e^L = 2^512, so a scale of 2^-512
/// is exact and nothing in [1, 2^512) overflows when four are added.
const SCALE_EXPONENT: f64 = 512.0 * std::f64::consts::LN_2;

impl Dynamics for SlipDynamics {
    fn n_states(&self) -> usize {
        self.n_states
    }

    fn n_actions(&self) -> usize {
        self.n_actions
    }

    fn soft_backup(&self, step: &BackupStep<'_>, value: &mut [f64], policy: &mut [f64]) {
        let zeros;
        let later = match step.later {
            Some(v) => v,
            None => {
                zeros = vec![0.0; self.n_states];
                &zeros
            }
        };
        // At the last step V_{t+1} is 0 everywhere, computed or not.
        let (now, then) = step.needed.unzip();
        let then = step.later.and(then);
        SlipBackup::new(self, step.gamma, later, then).write(step.reward, value, policy, now);
    }

    fn reach(&self, from: &[bool], into: &mut [bool]) {
        for taken in 0..self.n_actions {
            for (&marked, &s2) in from.iter().zip(self.reached_by(taken)) {
                into[s2] |= marked;
            }
        }
    }

    /// The mass executed as `taken` from s is d(s) (shared + own pi(taken|s)), since the
    /// policy's probabilities add up to 1. Early in an episode most states hold no mass yet:
    /// chunks of states that hold none add nothing and are skipped.
    fn advance(&self, d: &[f64], policy: &[f64], next: &mut [f64]) {
        advance_along_runs(self, d, policy, next);
    }
}

crate::nn::vectorized_fn! {
    /// `SlipDynamics::advance`, compiled for the widest vectors the processor has: a run's
    /// flows are one loop of multiplies and adds, which baseline x86-64 takes two lanes at a
    /// time (the same operations in every form, so the same bits).
    fn advance_along_runs(dynamics: &SlipDynamics, d: &[f64], policy: &[f64], next: &mut [f64]) {
        let (shared, own) = dynamics.shared_and_own();
        let occupied: Vec<usize> = (0..dynamics.n_states)
            .step_by(CHUNK)
            .filter(|&first| {
                let states = first..(first + CHUNK).min(dynamics.n_states);
                d[states].iter().any(|&mass| mass != 0.0)
            })
            .collect();
        for (taken, pi_taken) in policy.chunks_exact(dynamics.n_states).enumerate() {
            for &chunk in &occupied {
                // Runs in order of state: a state two runs lead to gets its parts in that
                // order, as it would one state at a time.
                for run in dynamics.runs_from(taken, chunk) {
                    let flow = d[run.states()].iter().zip(&pi_taken[run.states()]);
                    for (to, (&d_s, &p)) in next[run.successors()].iter_mut().zip(flow) {
                        *to += d_s * (shared + own * p);
                    }
                }
            }
        }
    }
}

/// One backward step under slips. With P(taken | a) = shared + own [taken = a],
/// Q(s, a) = r(s) + gamma shared sum_k V(n_k(s)) + gamma own V(n_a(s)), where n_k(s) is where
/// executing k leads: only the last term depends on a. So pi(a|s) is the softmax of
/// u(n_a(s)) with u = gamma own V, and exp(u) is taken once a state, not once an action.
/// exp(u) would overflow, so each state keeps u = c + K L + f, with c the step's smallest u,
/// K >= 0 an integer and f in [0, L): the exponential e^f and the count K. Among a state's
/// successors the largest K is kept whole, one less is scaled by e^-L = 2^-512, and anything
/// smaller is below 2^-512 of the largest term and counts as 0. The log-sum-exp is then
/// c + K_max L + log(sum of the terms), accurate to a few units in the last place of V.
/// On most steps every u lies within L of the smallest, so every K is 0: then no count is
/// kept, gathered or compared, and each term is its exponential (the bits the counts would
/// give).
struct SlipBackup<'a> {
    dynamics: &'a SlipDynamics,
    gamma_shared: f64,
    /// V_{t+1}, and the K and e^f of every state where it was computed (0 elsewhere).
    later: &'a [f64],
    /// c: the smallest u where V_{t+1} was computed.
    offset: f64,
    /// None when every K is 0.
    count: Option<Vec<f64>>,
    scaled_exp: Vec<f64>,
}

impl<'a> SlipBackup<'a> {
    /// The exponentials of V_{t+1} where it was computed (`computed`; None: everywhere).
    fn new(
        dynamics: &'a SlipDynamics,
        gamma: f64,
        later: &'a [f64],
        computed: Option<&StateSet>,
    ) -> Self {
        let (shared, own) = dynamics.shared_and_own();
        let u_scale = gamma * own;
        // Only where V_{t+1} was computed: the other states hold whatever an earlier pass
        // left, which the offset must not depend on, and no state needed now leads to them.
        let everywhere = 0..later.len();
        let exact = computed.map_or(std::slice::from_ref(&everywhere), |computed| &computed.runs);
        let (lowest, highest) = extremes(later, u_scale, exact);
        let offset = if lowest <= highest { lowest } else { 0.0 };
        let mut count = (highest - offset >= SCALE_EXPONENT).then(|| vec![0.0; later.len()]);
        let mut scaled_exp = vec![0.0; later.len()];
        for states in exact {
            let k = count.as_mut().map(|count| &mut count[states.clone()]);
            let e = &mut scaled_exp[states.clone()];
            split_exponents(&later[states.clone()], u_scale, offset, k, e);
        }
        SlipBackup {
            dynamics,
            gamma_shared: gamma * shared,
            later,
            offset,
            count,
            scaled_exp,
        }
    }

    /// V_t and pi_t, at least where `needed` (None: everywhere).
    fn write(
        &self,
        reward: &[f64],
        value: &mut [f64],
        policy: &mut [f64],
        needed: Option<&StateSet>,
    ) {
        assert!(self.dynamics.n_actions <= MAX_ACTIONS);
        slip_backup(self, reward, value, policy, needed);
    }

    /// Each successor's V, K and e^f for the chunk of states that starts at `chunk`, copied
    /// into contiguous rows so that vectors load whole rows (a vector assembled lane by lane
    /// stalls on its stores); a run of successors is copied as one slice. K only when kept.
    fn gather(&self, chunk: usize, rows: &mut [[[f64; CHUNK]; 3]]) {
        for (taken, [later, count, term]) in rows.iter_mut().enumerate() {
            for run in self.dynamics.runs_from(taken, chunk) {
                copy_run(run, chunk, self.later, later);
                if let Some(counts) = &self.count {
                    copy_run(run, chunk, counts, count);
                }
                copy_run(run, chunk, &self.scaled_exp, term);
            }
        }
    }
}

/// A run's successors' entries of `from` into the row of the chunk that starts at `chunk`.
#[inline(always)]
fn copy_run(run: &Run, chunk: usize, from: &[f64], row: &mut [f64; CHUNK]) {
    let at = run.first - chunk;
    if run.len == 1 {
        // A run of one (a state at an edge, which stays put) is assigned, not copied by a call.
        row[at] = from[run.to];
    } else {
        row[at..at + run.len].copy_from_slice(&from[run.successors()]);
    }
}

simd_runtime_generate!(
    /// The smallest and largest u = scale v in the runs of states `runs`.
    fn extremes(v: &[f64], scale: f64, runs: &[Range<usize>]) -> (f64, f64) {
        let whole = S::Vf64::WIDTH;
        let (mut lowest, mut highest) = (
            S::Vf64::set1(f64::INFINITY),
            S::Vf64::set1(f64::NEG_INFINITY),
        );
        let mut extremes = (f64::INFINITY, f64::NEG_INFINITY);
        for run in runs {
            let vectors_end = run.end - run.len() % whole;
            for first in (run.start..vectors_end).step_by(whole) {
                let u = S::Vf64::set1(scale) * S::Vf64::load_from_slice(&v[first..]);
                (lowest, highest) = (lowest.min(u), highest.max(u));
            }
            for &v_s in &v[vectors_end..run.end] {
                let u = scale * v_s;
                extremes = (extremes.0.min(u), extremes.1.max(u));
            }
        }
        (0..whole).fold(extremes, |(lo, hi), lane| {
            (lo.min(lowest[lane]), hi.max(highest[lane]))
        })
    }
);

simd_runtime_generate!(
    /// K = floor((u - c) / L) (0 when no count is kept) and e^(u - c - K L) for u = scale v.
    fn split_exponents(
        v: &[f64],
        scale: f64,
        offset: f64,
        count: Option<&mut [f64]>,
        scaled_exp: &mut [f64],
    ) {
        let (unit, scale) = (S::Vf64::set1(SCALE_EXPONENT), S::Vf64::set1(scale));
        let (offset, mut count) = (S::Vf64::set1(offset), count);
        for first in (0..v.len()).step_by(S::Vf64::WIDTH) {
            let above = scale * S::Vf64::load_from_slice(&v[first..]) - offset;
            let argument = match count.as_deref_mut() {
                Some(count) => {
                    let k = (above / unit).floor();
                    k.copy_to_slice(&mut count[first..]);
                    above - k * unit
                }
                None => above,
            };
            exp_of_nonnegative::<S>(argument).copy_to_slice(&mut scaled_exp[first..]);
        }
    }
);

simd_runtime_generate!(
    fn slip_backup(
        backup: &SlipBackup<'_>,
        reward: &[f64],
        value: &mut [f64],
        policy: &mut [f64],
        needed: Option<&StateSet>,
    ) {
        // A gridworld's four actions as a constant, so that each state's loops over them
        // unroll, and whether counts are kept, so that without them no lane compares any
        // (the same operations).
        let counted = backup.count.is_some();
        match (backup.dynamics.n_actions, counted) {
            (4, false) => backup_chunks::<S, false>(backup, reward, value, policy, needed, 4),
            (4, true) => backup_chunks::<S, true>(backup, reward, value, policy, needed, 4),
            (n, false) => backup_chunks::<S, false>(backup, reward, value, policy, needed, n),
            (n, true) => backup_chunks::<S, true>(backup, reward, value, policy, needed, n),
        }
    }
);

/// `slip_backup` for `n_actions` actions, with or without counts (`COUNTED`): V_t into
/// `value` and pi_t into `policy`, at least where `needed`.
#[inline(always)]
fn backup_chunks<S: Simd, const COUNTED: bool>(
    backup: &SlipBackup<'_>,
    reward: &[f64],
    value: &mut [f64],
    policy: &mut [f64],
    needed: Option<&StateSet>,
    n_actions: usize,
) {
    let n = backup.dynamics.n_states;
    let (gamma_shared, unit, offset) = (
        S::Vf64::set1(backup.gamma_shared),
        S::Vf64::set1(SCALE_EXPONENT),
        S::Vf64::set1(backup.offset),
    );
    let (one, zero, below) = (
        S::Vf64::set1(1.0),
        S::Vf64::zeroes(),
        S::Vf64::set1(2f64.powi(-512)),
    );
    let mut rows = vec![[[0.0; CHUNK]; 3]; n_actions];
    let mut firsts = Vec::with_capacity(CHUNK);
    for chunk in (0..n).step_by(CHUNK) {
        let end = (chunk + CHUNK).min(n);
        vectors_holding(needed, chunk..end, S::Vf64::WIDTH, &mut firsts);
        if firsts.is_empty() {
            continue;
        }
        backup.gather(chunk, &mut rows);
        // V = (r + gamma shared sum_k V(n_k)) + (c + K_max L + log(sum of the terms)): the
        // first two parts and the sum are kept for the chunk, and the logarithms are taken
        // in a loop of their own, where one vector's long chain of multiplies and adds can
        // overlap the next one's.
        let mut parts = [[0.0; CHUNK]; 3];
        for &first in &firsts {
            let lanes = first - chunk..end - chunk;
            let load = |row: &[f64; CHUNK]| S::Vf64::load_from_slice(&row[lanes.clone()]);
            let mut later_sum = zero;
            for [later, _, _] in &rows[..n_actions] {
                later_sum += load(later);
            }
            let mut top = zero;
            if COUNTED {
                top = S::Vf64::set1(f64::MIN);
                for [_, count, _] in &rows[..n_actions] {
                    top = top.max(load(count));
                }
            }
            let mut terms = [zero; MAX_ACTIONS];
            let mut total = zero;
            for (t, [_, count, term]) in terms[..n_actions].iter_mut().zip(&rows[..n_actions]) {
                *t = load(term);
                if COUNTED {
                    let k = load(count);
                    let one_less = k.cmp_eq(top - one).blendv(zero, below);
                    *t *= k.cmp_eq(top).blendv(one_less, one);
                }
                total += *t;
            }
            // A needed state's sum is at least its largest term, 1 or more. A lane that is
            // not needed may have no successor computed (every term 0): at least 1 keeps it
            // finite, so the forward pass's zero mass there stays 0.
            let total = total.max(one);
            let [known, whole_units, sums] = &mut parts;
            let reward = S::Vf64::load_from_slice(&reward[first..end]);
            (reward + gamma_shared * later_sum).copy_to_slice(&mut known[lanes.clone()]);
            (offset + top * unit).copy_to_slice(&mut whole_units[lanes.clone()]);
            total.copy_to_slice(&mut sums[lanes]);
            let inverse = one / total;
            for (a, &t) in terms[..n_actions].iter().enumerate() {
                (t * inverse).copy_to_slice(&mut policy[a * n + first..a * n + end]);
            }
        }
        let [known, whole_units, sums] = &parts;
        for &first in &firsts {
            let lanes = first - chunk..end - chunk;
            let load = |row: &[f64; CHUNK]| S::Vf64::load_from_slice(&row[lanes.clone()]);
            let log_sum_exp = load(whole_units) + ln_of_positive::<S>(load(sums));
            (load(known) + log_sum_exp).copy_to_slice(&mut value[first..end]);
        }
    }
}

/// States a backup gathers at once: few enough that the rows stay in the first-level cache.
const CHUNK: usize = 64;

#[derive(Debug, Clone, PartialEq)]
pub struct SoftValues {
    /// `values[t][s]` = V_t(s), t in 0..H.
    pub values: Vec<DVector<f64>>,
    /// `policy[t][(s, a)]` = pi_t(a|s), t in 0..H.
    pub policy: Vec<DMatrix<f64>>,
}

/// The states the learner or a demonstration can be in at each step of the horizon: the start
/// distribution's, any given (step, state), and every state the moves lead to from those. The
/// forward pass from the start, and the likelihood of those demonstrations, read the backward
/// pass only there.
#[derive(Debug, Clone, PartialEq)]
pub struct Reachable {
    at: Vec<StateSet>,
}

impl Reachable {
    pub fn new(
        dynamics: &dyn Dynamics,
        start: &DVector<f64>,
        also: impl IntoIterator<Item = (usize, usize)>,
        horizon: usize,
    ) -> Self {
        let mut at = vec![vec![false; dynamics.n_states()]; horizon];
        for (t, s) in also.into_iter().filter(|&(t, _)| t < horizon) {
            at[t][s] = true;
        }
        if let Some(first) = at.first_mut() {
            for (marked, &p) in first.iter_mut().zip(start.iter()) {
                *marked |= p > 0.0;
            }
        }
        for t in 1..horizon {
            let (before, now) = at.split_at_mut(t);
            dynamics.reach(&before[t - 1], &mut now[0]);
        }
        Reachable {
            at: at.iter().map(|marked| StateSet::new(marked)).collect(),
        }
    }

    pub fn at(&self, t: usize) -> &StateSet {
        &self.at[t]
    }
}

/// The backward pass: soft (log-sum-exp) Bellman backups from the horizon down to t = 0.
pub fn soft_value_iteration(
    dynamics: &dyn Dynamics,
    state_reward: &DVector<f64>,
    horizon: usize,
    gamma: f64,
) -> SoftValues {
    let mut soft = SoftValues::zeros(dynamics.n_states(), dynamics.n_actions(), horizon);
    backward(dynamics, state_reward, gamma, None, &mut soft);
    soft
}

/// The backward pass into `soft` (its horizon is its length), where it is read: V_t and pi_t
/// are exact at the states `reachable` at t (None: every state); elsewhere they are finite and
/// mean nothing. A learner iterating on one map writes into the same arrays every time,
/// instead of allocating and zeroing megabytes.
pub fn soft_value_iteration_on(
    dynamics: &dyn Dynamics,
    state_reward: &DVector<f64>,
    gamma: f64,
    reachable: Option<&Reachable>,
    soft: &mut SoftValues,
) {
    backward(dynamics, state_reward, gamma, reachable, soft);
}

impl SoftValues {
    /// H steps of zeros, for a backward pass to write into.
    pub fn zeros(n_states: usize, n_actions: usize, horizon: usize) -> Self {
        // Built one by one rather than cloned, so each is allocated zeroed, not copied.
        SoftValues {
            values: (0..horizon).map(|_| DVector::zeros(n_states)).collect(),
            policy: (0..horizon)
                .map(|_| DMatrix::zeros(n_states, n_actions))
                .collect(),
        }
    }
}

fn backward(
    dynamics: &dyn Dynamics,
    state_reward: &DVector<f64>,
    gamma: f64,
    reachable: Option<&Reachable>,
    soft: &mut SoftValues,
) {
    let SoftValues { values, policy } = soft;
    let horizon = values.len();
    for t in (0..horizon).rev() {
        let (now, later) = values.split_at_mut(t + 1);
        let step = BackupStep {
            reward: state_reward.as_slice(),
            gamma,
            later: later.first().map(|v| v.as_slice()),
            needed: reachable.map(|r| (r.at(t), r.at((t + 1).min(horizon - 1)))),
        };
        dynamics.soft_backup(&step, now[t].as_mut_slice(), policy[t].as_mut_slice());
    }
}

/// One step of the backward pass: Q(s, a) = r(s) + gamma E_a(s), V(s) = log sum_a exp Q(s, a)
/// and pi(a|s) = exp(Q(s, a) - V(s)), a vector of states at a time (the exponentials dominate
/// the pass, and a vector of them costs little more than one).
struct SoftBackup<'a> {
    reward: &'a [f64],
    gamma: f64,
    expected: &'a [f64],
}

/// The most actions a backup holds on the stack (a gridworld has 4).
const MAX_ACTIONS: usize = 8;

impl SoftBackup<'_> {
    fn write(&self, value: &mut [f64], policy: &mut [f64]) {
        assert!(self.expected.len() / self.reward.len() <= MAX_ACTIONS);
        soft_backup(self, value, policy);
    }
}

simd_runtime_generate!(
    fn soft_backup(backup: &SoftBackup<'_>, value: &mut [f64], policy: &mut [f64]) {
        let n = backup.reward.len();
        let n_actions = backup.expected.len() / n;
        let (gamma, one) = (S::Vf64::set1(backup.gamma), S::Vf64::set1(1.0));
        let mut q = [S::Vf64::zeroes(); MAX_ACTIONS];
        for first in (0..n).step_by(S::Vf64::WIDTH) {
            let reward = S::Vf64::load_from_slice(&backup.reward[first..]);
            for (a, q_a) in q[..n_actions].iter_mut().enumerate() {
                let expected = &backup.expected[a * n + first..(a + 1) * n];
                *q_a = reward + gamma * S::Vf64::load_from_slice(expected);
            }
            // Shifted by the largest Q so nothing overflows; pi is each shifted exponential
            // over their sum, which lies in [1, |A|].
            let max = q[1..n_actions].iter().fold(q[0], |m, &x| m.max(x));
            let mut total = S::Vf64::zeroes();
            for q_a in &mut q[..n_actions] {
                *q_a = (*q_a - max).exp_u35();
                total += *q_a;
            }
            (max + total.ln_u35()).copy_to_slice(&mut value[first..]);
            let inverse = one / total;
            for (a, &e) in q[..n_actions].iter().enumerate() {
                (e * inverse).copy_to_slice(&mut policy[a * n + first..(a + 1) * n]);
            }
        }
    }
);

/// The forward pass: the state distribution at each of the H + 1 time steps, and their
/// gamma-discounted sum.
pub fn occupancy(
    dynamics: &dyn Dynamics,
    policy: &[DMatrix<f64>],
    start: &DVector<f64>,
    gamma: f64,
) -> (Vec<DVector<f64>>, DVector<f64>) {
    let n = dynamics.n_states();
    let mut per_step = vec![start.clone()];
    for pi_t in policy {
        let mut next = DVector::zeros(n);
        let current = per_step.last().unwrap().as_slice();
        dynamics.advance(current, pi_t.as_slice(), next.as_mut_slice());
        per_step.push(next);
    }
    let mut discounted = DVector::zeros(start.len());
    let mut weight = 1.0;
    for d in &per_step {
        discounted.axpy(weight, d, 1.0);
        weight *= gamma;
    }
    (per_step, discounted)
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde::Deserialize;

    #[derive(Deserialize)]
    struct Reference {
        cases: Vec<Case>,
    }

    #[derive(Deserialize)]
    struct Case {
        horizon: usize,
        discount: f64,
        transition: Vec<Vec<Vec<f64>>>,
        initial_state_dist: Vec<f64>,
        state_reward: Vec<f64>,
        soft_v: Vec<Vec<f64>>,
        policy: Vec<Vec<Vec<f64>>>,
        state_dist_per_t: Vec<Vec<f64>>,
        occupancy_discounted: Vec<f64>,
    }

    fn assert_close(
        got: impl Iterator<Item = f64>,
        expected: impl Iterator<Item = f64>,
        what: &str,
    ) {
        let mut count = 0;
        for (g, e) in got.zip(expected) {
            assert!((g - e).abs() < 1e-9, "{what}: {g} vs {e}");
            count += 1;
        }
        assert!(count > 0);
    }

    /// A gridworld's slips give the passes of its full model.
    #[test]
    fn slip_dynamics_are_the_models_transitions() {
        use crate::env::gridworld::{GridLayout, GridMap};
        // The second map has more states than a chunk, walls inside it and a chunk boundary
        // in the middle of a row, so runs of successors break at walls, edges and chunks.
        let maps = [
            "slip = 0.3\nS..#\n.#.G\n...X\n",
            "slip = 0.2\nS..........\n.#.#.#.#.#.\n...........\n..##...##..\n....X....G.\n\
             ...........\n...........\n...........\n...........\n",
        ];
        for text in maps {
            let layout = GridLayout::new(GridMap::parse(text).unwrap());
            assert_eq!(layout.n_states() > CHUNK, text.len() > 40);
            let model = layout.model();
            let (sparse, slips) = (model.transition.clone(), layout.slip_dynamics());
            let reward = DVector::from_fn(layout.n_states(), |s, _| (s as f64 * 0.37).sin());
            let (a, b) = (
                soft_value_iteration(&sparse, &reward, 12, 0.95),
                soft_value_iteration(&slips, &reward, 12, 0.95),
            );
            for t in 0..12 {
                assert!((&a.values[t] - &b.values[t]).amax() < 1e-12);
                assert!((&a.policy[t] - &b.policy[t]).amax() < 1e-12);
            }
            let (d_a, _) = occupancy(&sparse, &a.policy, &model.start, 0.95);
            let (d_b, _) = occupancy(&slips, &b.policy, &model.start, 0.95);
            for (x, y) in d_a.iter().zip(&d_b) {
                assert!((x - y).amax() < 1e-12);
            }
            assert!(d_a[12].sum() > 0.99, "the mass stays on the map");
        }
    }

    /// Rewards in the hundreds make e^u overflow many times over, so neighbours' exponentials
    /// are often kept in different units: the scaled exponentials must still give the model's
    /// values to the last few digits, and its policy.
    #[test]
    fn slip_dynamics_keep_their_precision_where_exponentials_overflow() {
        use crate::env::gridworld::{GridLayout, GridMap};
        let layout = GridLayout::new(GridMap::parse("slip = 0.2\nS...\n.#..\n...G\n").unwrap());
        let sparse = layout.model().transition;
        let reward = DVector::from_fn(layout.n_states(), |s, _| 400.0 + 3.0 * (s as f64).sin());
        let (a, b) = (
            soft_value_iteration(&sparse, &reward, 30, 1.0),
            soft_value_iteration(&layout.slip_dynamics(), &reward, 30, 1.0),
        );
        assert!(b.values[0].amin() > 20.0 * SCALE_EXPONENT);
        for t in 0..30 {
            let scale = a.values[t].amax();
            assert!(
                (&a.values[t] - &b.values[t]).amax() < 1e-13 * scale,
                "V[{t}]"
            );
            assert!((&a.policy[t] - &b.policy[t]).amax() < 1e-12, "pi[{t}]");
        }
    }

    /// One backup from values far from 0, level ones (every u within a unit of the smallest,
    /// so no counts are kept) and ones that climb across the map (neighbours' exponentials in
    /// different units), must be the full model's to the last few digits.
    #[test]
    fn a_slip_backup_is_the_models_from_level_values_and_from_climbing_ones() {
        use crate::env::gridworld::{GridLayout, GridMap};
        let layout = GridLayout::new(GridMap::parse("slip = 0.2\nS...\n.#..\n...G\n").unwrap());
        let (sparse, slips, n) = (
            layout.model().transition,
            layout.slip_dynamics(),
            layout.n_states(),
        );
        let (_, own) = slips.shared_and_own();
        let reward: Vec<f64> = (0..n).map(|s| (s as f64 * 0.37).sin()).collect();
        let level: Vec<f64> = (0..n).map(|s| 5000.0 + 30.0 * (s as f64).sin()).collect();
        let climbing: Vec<f64> = (0..n).map(|s| 300.0 * s as f64).collect();
        for (later, units_apart) in [(level, 0.0..1.0), (climbing, 3.0..f64::INFINITY)] {
            let (lowest, highest) = later
                .iter()
                .fold((f64::MAX, f64::MIN), |(l, h), &v| (l.min(v), h.max(v)));
            let spread = own * (highest - lowest) / SCALE_EXPONENT;
            assert!(units_apart.contains(&spread), "{spread} units apart");
            let step = BackupStep {
                reward: &reward,
                gamma: 1.0,
                later: Some(&later),
                needed: None,
            };
            let ((mut v_a, mut pi_a), (mut v_b, mut pi_b)) = (
                (vec![0.0; n], vec![0.0; 4 * n]),
                (vec![0.0; n], vec![0.0; 4 * n]),
            );
            sparse.soft_backup(&step, &mut v_a, &mut pi_a);
            slips.soft_backup(&step, &mut v_b, &mut pi_b);
            for s in 0..n {
                assert!(
                    (v_a[s] - v_b[s]).abs() < 1e-13 * highest,
                    "V[{s}]: {} vs {}",
                    v_a[s],
                    v_b[s]
                );
            }
            for (i, (p, q)) in pi_a.iter().zip(&pi_b).enumerate() {
                assert!((p - q).abs() < 1e-12, "pi at {i}: {p} vs {q}");
            }
        }
    }

    type SlipBackupOn = fn(&SlipBackup<'_>, &[f64], &mut [f64], &mut [f64], Option<&StateSet>);

    /// The slip backup on every instruction set this processor can run it on, the widest last:
    /// vectors of 1, 2, 4 or 8 states.
    fn slip_backups_here() -> Vec<(&'static str, SlipBackupOn)> {
        crate::kernels::simd_engines_here!(SlipBackupOn, slip_backup_scalar, slip_backup_generic)
    }

    /// A backup restricted to the reachable states gives the same bits at every vector width,
    /// so a student's results do not depend on the processor: where the needed states' runs
    /// end inside a vector, and with and without counts.
    #[test]
    fn a_slip_backup_gives_the_same_bits_on_every_instruction_set() {
        use crate::env::gridworld::{GridLayout, GridMap};
        let layout = GridLayout::new(
            GridMap::parse(
                "slip = 0.2\nS..........\n.#.#.#.#.#.\n...........\n..##...##..\n....X....G.\n\
                 ...........\n...........\n...........\n...........\n",
            )
            .unwrap(),
        );
        let (slips, n) = (layout.slip_dynamics(), layout.n_states());
        let reachable = Reachable::new(&slips, &layout.model().start, [], 12);
        let (now, then) = (reachable.at(6), reachable.at(7));
        assert!(now.runs.len() > 3 && (0..n).any(|s| !now.contains(s)));
        let level: Vec<f64> = (0..n).map(|s| 3.0 * (s as f64 * 0.37).sin()).collect();
        let climbing: Vec<f64> = (0..n).map(|s| 90.0 * s as f64).collect();
        let reward: Vec<f64> = (0..n).map(|s| (s as f64 * 0.11).cos()).collect();
        let engines = slip_backups_here();
        for (later, counted) in [(level, false), (climbing, true)] {
            let backup = SlipBackup::new(&slips, 1.0, &later, Some(then));
            assert_eq!(backup.count.is_some(), counted);
            let results: Vec<(&str, Vec<f64>, Vec<f64>)> = engines
                .iter()
                .map(|&(engine, backup_on)| {
                    let (mut value, mut policy) = (vec![0.0; n], vec![0.0; 4 * n]);
                    backup_on(&backup, &reward, &mut value, &mut policy, Some(now));
                    (engine, value, policy)
                })
                .collect();
            let (_, value, policy) = &results[0];
            for (engine, other_value, other_policy) in &results[1..] {
                for s in (0..n).filter(|&s| now.contains(s)) {
                    assert_eq!(
                        value[s].to_bits(),
                        other_value[s].to_bits(),
                        "{engine}: V[{s}]"
                    );
                    for a in 0..4 {
                        let (x, y) = (policy[a * n + s], other_policy[a * n + s]);
                        assert_eq!(x.to_bits(), y.to_bits(), "{engine}: pi[{s}][{a}]");
                    }
                }
            }
        }
    }

    /// The pass restricted to where the learner or a demonstration can be is the whole pass
    /// there: the same values, policy and visits, including a demonstrated state the start
    /// cannot reach yet.
    #[test]
    fn the_pass_on_reachable_states_is_exact_where_it_is_read() {
        use crate::env::gridworld::{GridLayout, GridMap};
        let layout = GridLayout::new(
            GridMap::parse("slip = 0.2\nS.....\n......\n......\n.....G\n").unwrap(),
        );
        let (model, slips) = (layout.model(), layout.slip_dynamics());
        let reward = DVector::from_fn(layout.n_states(), |s, _| (s as f64 * 0.37).sin());
        let far = layout.n_states() - 1;
        let reachable = Reachable::new(&slips, &model.start, [(5, far)], 12);
        let sparse = model.transition.clone();
        assert_eq!(
            reachable,
            Reachable::new(&sparse, &model.start, [(5, far)], 12)
        );
        let at = |t: usize| reachable.at(t).contains(far);
        assert!(at(5) && !at(4) && !at(2));
        let whole = soft_value_iteration(&slips, &reward, 12, 1.0);
        let mut part = SoftValues::zeros(layout.n_states(), 4, 12);
        soft_value_iteration_on(&slips, &reward, 1.0, Some(&reachable), &mut part);
        let mut unread = 0;
        for t in 0..12 {
            for s in 0..layout.n_states() {
                if !reachable.at(t).contains(s) {
                    unread += usize::from(part.values[t][s] == 0.0);
                    continue;
                }
                assert!(
                    (whole.values[t][s] - part.values[t][s]).abs() < 1e-12,
                    "V[{t}][{s}]"
                );
                let row = |soft: &SoftValues| soft.policy[t].row(s).clone_owned();
                assert!((row(&whole) - row(&part)).amax() < 1e-12, "pi[{t}][{s}]");
            }
        }
        assert!(unread > 0, "the restriction left nothing out");
        let (d_whole, _) = occupancy(&slips, &whole.policy, &model.start, 1.0);
        let (d_part, _) = occupancy(&slips, &part.policy, &model.start, 1.0);
        for (x, y) in d_whole.iter().zip(&d_part) {
            assert!((x - y).amax() < 1e-12);
        }
    }

    /// A backup may compute states nobody needs, beside those that are, with none of their
    /// successors computed: their values must still be finite, since the forward pass
    /// multiplies them by a zero mass, and 0 times NaN would spread.
    #[test]
    fn a_backup_leaves_states_nobody_needs_finite() {
        use crate::env::gridworld::{GridLayout, GridMap};
        let layout = GridLayout::new(GridMap::parse("S...\n....\n...G\n").unwrap());
        let (slips, n) = (layout.slip_dynamics(), layout.n_states());
        let (reward, later, none) = (vec![0.5; n], vec![3.0; n], StateSet::new(&vec![false; n]));
        let mut first = vec![false; n];
        first[0] = true;
        let needed = StateSet::new(&first);
        let step = BackupStep {
            reward: &reward,
            gamma: 1.0,
            later: Some(&later),
            needed: Some((&needed, &none)),
        };
        let (mut value, mut policy) = (vec![f64::NAN; n], vec![f64::NAN; 4 * n]);
        slips.soft_backup(&step, &mut value, &mut policy);
        // State 1 shares state 0's vector, so it is computed though nobody needs it.
        let (v, mut pi) = (value[1], (0..4).map(|a| policy[a * n + 1]));
        assert!(v.is_finite() && pi.all(f64::is_finite), "{v}");
    }

    #[test]
    fn reproduces_imitation_mce_passes_to_1e9() {
        let reference: Reference =
            serde_json::from_str(include_str!("../../testdata/mce_soft_value_iteration.json"))
                .unwrap();
        assert!(!reference.cases.is_empty());
        for (i, case) in reference.cases.iter().enumerate() {
            let n = case.state_reward.len();
            let n_actions = case.transition[0].len();
            let transition: Vec<DMatrix<f64>> = (0..n_actions)
                .map(|a| DMatrix::from_fn(n, n, |s, s2| case.transition[s][a][s2]))
                .collect();
            let reward = DVector::from_vec(case.state_reward.clone());
            let transition = SparseTransitions::from_dense(&transition);
            let soft = soft_value_iteration(&transition, &reward, case.horizon, case.discount);
            assert_eq!(soft.values.len(), case.soft_v.len());
            for t in 0..case.horizon {
                assert_close(
                    soft.values[t].iter().copied(),
                    case.soft_v[t].iter().copied(),
                    &format!("case {i} V[{t}]"),
                );
                let expected = (0..n).flat_map(|s| case.policy[t][s].clone());
                let got = (0..n)
                    .flat_map(|s| (0..n_actions).map(move |a| (s, a)))
                    .map(|(s, a)| soft.policy[t][(s, a)]);
                assert_close(got, expected, &format!("case {i} pi[{t}]"));
            }
            let start = DVector::from_vec(case.initial_state_dist.clone());
            let (per_step, discounted) =
                occupancy(&transition, &soft.policy, &start, case.discount);
            assert_eq!(per_step.len(), case.state_dist_per_t.len());
            for (t, (got, expected)) in per_step.iter().zip(&case.state_dist_per_t).enumerate() {
                assert_close(
                    got.iter().copied(),
                    expected.iter().copied(),
                    &format!("case {i} D[{t}]"),
                );
            }
            assert_close(
                discounted.iter().copied(),
                case.occupancy_discounted.iter().copied(),
                &format!("case {i} occupancy"),
            );
        }
    }
}
