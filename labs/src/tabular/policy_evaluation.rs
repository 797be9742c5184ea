//! Exact policy evaluation by one linear solve: V^pi = (I - gamma P_pi)^{-1} r_pi (the Bellman
//! expectation equation), then Q^pi, A^pi = Q^pi - V^pi, and the normalised discounted state
//! visitation d^pi(s) = (1 - gamma) sum_t gamma^t P(s_t = s).

use super::banded_solve::{BandMatrix, solve_diagonally_dominant};
use super::mdp::{PolicyTransition, TabularMdp};
use nalgebra::{DMatrix, DVector};

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SolveError {
    #[error("gamma must be in [0, 1], got {0}")]
    Gamma(f64),
    #[error(
        "the Bellman system is singular: with gamma = 1 some state never reaches a terminal state under this policy"
    )]
    Singular,
    #[error("the policy has {got_rows}x{got_cols} entries, but the MDP needs {rows}x{cols}")]
    PolicyShape {
        rows: usize,
        cols: usize,
        got_rows: usize,
        got_cols: usize,
    },
    #[error("the policy's row for state {state} sums to {sum}, not 1")]
    PolicyRow { state: usize, sum: f64 },
}

pub fn check_gamma(gamma: f64) -> Result<(), SolveError> {
    if (0.0..=1.0).contains(&gamma) {
        Ok(())
    } else {
        Err(SolveError::Gamma(gamma))
    }
}

fn check_policy(mdp: &TabularMdp, policy: &DMatrix<f64>) -> Result<(), SolveError> {
    let (rows, cols) = (mdp.n_states(), mdp.n_actions());
    if policy.shape() != (rows, cols) {
        return Err(SolveError::PolicyShape {
            rows,
            cols,
            got_rows: policy.nrows(),
            got_cols: policy.ncols(),
        });
    }
    for (state, row) in policy.row_iter().enumerate() {
        let sum = row.sum();
        if (sum - 1.0).abs() > 1e-9 || row.iter().any(|&p| p.is_nan() || p < 0.0) {
            return Err(SolveError::PolicyRow { state, sum });
        }
    }
    Ok(())
}

/// Solves (I - gamma M) x = b, for M = P_pi or its transpose (`transposed`), kept as its band.
fn solve_discounted(
    transition: &PolicyTransition,
    transposed: bool,
    b: &DVector<f64>,
    gamma: f64,
) -> Result<DVector<f64>, SolveError> {
    if gamma == 1.0 && !transition.every_state_can_end() {
        return Err(SolveError::Singular);
    }
    let n = b.len();
    let off_identity = transition.entries().map(|(s, s2, p)| {
        let (i, j) = if transposed { (s2, s) } else { (s, s2) };
        (i, j, p * -gamma)
    });
    let identity = (0..n).map(|i| (i, i, 1.0));
    let entries: Vec<(usize, usize, f64)> = off_identity.chain(identity).collect();
    Ok(solve_diagonally_dominant(
        BandMatrix::from_entries(n, &entries),
        b,
    ))
}

/// V^pi, the solution of V = r_pi + gamma P_pi V.
pub fn evaluate(
    mdp: &TabularMdp,
    policy: &DMatrix<f64>,
    gamma: f64,
) -> Result<DVector<f64>, SolveError> {
    check_gamma(gamma)?;
    check_policy(mdp, policy)?;
    solve_discounted(
        &mdp.policy_transition(policy),
        false,
        &mdp.policy_reward(policy),
        gamma,
    )
}

pub fn q_values(
    mdp: &TabularMdp,
    policy: &DMatrix<f64>,
    gamma: f64,
) -> Result<DMatrix<f64>, SolveError> {
    Ok(mdp.q_from_values(&evaluate(mdp, policy, gamma)?, gamma))
}

/// A^pi(s, a) = Q^pi(s, a) - V^pi(s); zero in expectation under pi in every state.
pub fn advantages(
    mdp: &TabularMdp,
    policy: &DMatrix<f64>,
    gamma: f64,
) -> Result<DMatrix<f64>, SolveError> {
    Ok(advantages_from_values(
        mdp,
        &evaluate(mdp, policy, gamma)?,
        gamma,
    ))
}

/// A^pi from V^pi already solved for.
pub fn advantages_from_values(mdp: &TabularMdp, values: &DVector<f64>, gamma: f64) -> DMatrix<f64> {
    let mut q = mdp.q_from_values(values, gamma);
    for (s, mut row) in q.row_iter_mut().enumerate() {
        row.add_scalar_mut(-values[s]);
    }
    q
}

/// Expected discounted visits sum_t gamma^t P(s_t = s) from the start distribution: solves
/// d^T = mu_0^T + gamma d^T P_pi. Terminal rows of P_pi are zero, so a terminal state is
/// counted once on arrival and never left.
pub fn discounted_visits(
    mdp: &TabularMdp,
    policy: &DMatrix<f64>,
    gamma: f64,
) -> Result<DVector<f64>, SolveError> {
    check_gamma(gamma)?;
    check_policy(mdp, policy)?;
    solve_discounted(&mdp.policy_transition(policy), true, &mdp.start, gamma)
}

/// d^pi, the discounted visits normalised to a distribution (their sum is 1 / (1 - gamma) for
/// episodes that never end).
pub fn discounted_visitation(
    mdp: &TabularMdp,
    policy: &DMatrix<f64>,
    gamma: f64,
) -> Result<DVector<f64>, SolveError> {
    let visits = discounted_visits(mdp, policy, gamma)?;
    let total = visits.sum();
    Ok(visits / total)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::env::Env;
    use crate::env::gridworld::{Features, GridMap, Gridworld};
    use crate::seeded_rng;
    use rand::Rng as _;

    fn sample_action(policy: &DMatrix<f64>, s: usize, rng: &mut crate::Rng) -> usize {
        let u: f64 = rng.random();
        let mut cumulative = 0.0;
        for a in 0..policy.ncols() {
            cumulative += policy[(s, a)];
            if u < cumulative {
                return a;
            }
        }
        policy.ncols() - 1
    }

    #[test]
    fn exact_value_matches_the_mean_of_sampled_returns() {
        let map = GridMap::parse("slip = 0.2\ntime_limit = 100000\nS...\n.#.X\n...G").unwrap();
        let mut env = Gridworld::new(map, Features::OneHot);
        let mdp = env.layout().model();
        let gamma = 0.9;
        let policy = DMatrix::from_fn(mdp.n_states(), 4, |s, a| [0.1, 0.4, 0.3, 0.2][(a + s) % 4]);
        let values = evaluate(&mdp, &policy, gamma).unwrap();
        let mut rng = seeded_rng(3);
        let episodes = 20_000;
        let returns: Vec<f64> = (0..episodes)
            .map(|_| {
                env.reset(&mut rng);
                let (mut ret, mut discount) = (0.0, 1.0);
                loop {
                    let a = sample_action(&policy, env.state(), &mut rng);
                    let outcome = env.step(a, &mut rng).unwrap();
                    ret += discount * outcome.reward;
                    discount *= gamma;
                    if outcome.terminated || discount < 1e-12 {
                        return ret;
                    }
                }
            })
            .collect();
        let mean = returns.iter().sum::<f64>() / episodes as f64;
        let var = returns.iter().map(|r| (r - mean).powi(2)).sum::<f64>() / (episodes - 1) as f64;
        let exact = mdp.start.dot(&values);
        let bound = 4.0 * (var / episodes as f64).sqrt();
        assert!(
            (mean - exact).abs() < bound,
            "sampled {mean} vs exact {exact} (bound {bound})"
        );
        assert!(
            exact.abs() > 0.01,
            "the test needs a value that is not trivially zero"
        );
    }

    #[test]
    fn advantages_average_to_zero_under_the_policy() {
        let map = GridMap::parse("slip = 0.1\nS..\n.X.\n..G").unwrap();
        let mdp = Gridworld::new(map, Features::OneHot).layout().model();
        let policy = DMatrix::from_fn(mdp.n_states(), 4, |s, a| if a == s % 4 { 0.7 } else { 0.1 });
        let adv = advantages(&mdp, &policy, 0.95).unwrap();
        for s in 0..mdp.n_states() {
            let mean: f64 = (0..4).map(|a| policy[(s, a)] * adv[(s, a)]).sum();
            assert!(mean.abs() < 1e-12);
        }
        assert!(adv.iter().any(|v| v.abs() > 1e-3));
    }

    #[test]
    fn visitation_is_a_distribution_that_matches_sampled_discounted_visits() {
        let map = GridMap::parse("S..\n...\n..G").unwrap();
        let mut env = Gridworld::new(map, Features::OneHot);
        let mdp = env.layout().model();
        let gamma = 0.8;
        let policy = mdp.uniform_policy();
        let d = discounted_visitation(&mdp, &policy, gamma).unwrap();
        assert!((d.sum() - 1.0).abs() < 1e-12 && d.iter().all(|&p| p >= 0.0));
        let mut rng = seeded_rng(5);
        let mut visits = vec![0.0; mdp.n_states()];
        for _ in 0..20_000 {
            env.reset(&mut rng);
            let mut discount = 1.0;
            loop {
                visits[env.state()] += discount;
                if env.layout().is_terminal(env.state()) || discount < 1e-9 {
                    break;
                }
                env.step(sample_action(&policy, env.state(), &mut rng), &mut rng)
                    .unwrap();
                discount *= gamma;
            }
        }
        let total: f64 = visits.iter().sum();
        for s in 0..mdp.n_states() {
            assert!((visits[s] / total - d[s]).abs() < 0.01, "state {s}");
        }
    }

    #[test]
    fn undiscounted_values_and_visits_solve_their_bellman_equations() {
        // gamma = 1 on a slippery map with walls and a pit: V = r_pi + P_pi V and
        // d = mu_0 + P_pi^T d, solved in the band like the discounted systems.
        let map = GridMap::parse("slip = 0.3\nS..#..\n.#..X#\n...#.G\n#.....").unwrap();
        let mdp = Gridworld::new(map, Features::OneHot).layout().model();
        let policy = DMatrix::from_fn(mdp.n_states(), 4, |s, a| [0.1, 0.4, 0.3, 0.2][(a + s) % 4]);
        let transition = mdp.policy_transition(&policy);
        let values = evaluate(&mdp, &policy, 1.0).unwrap();
        let mut backed_up = mdp.policy_reward(&policy);
        for (s, s2, p) in transition.entries() {
            backed_up[s] += p * values[s2];
        }
        assert!((&backed_up - &values).amax() < 1e-9, "{values}");
        let visits = discounted_visits(&mdp, &policy, 1.0).unwrap();
        let arrived = transition.advance(&visits) + &mdp.start;
        assert!((&arrived - &visits).amax() < 1e-9, "{visits}");
        assert!(
            visits.sum() > 10.0,
            "an episode lasts more than 10 steps here"
        );
    }

    #[test]
    fn bad_inputs_are_named() {
        let mdp = Gridworld::new(GridMap::parse("S.G").unwrap(), Features::OneHot)
            .layout()
            .model();
        let policy = mdp.uniform_policy();
        assert_eq!(evaluate(&mdp, &policy, 1.5), Err(SolveError::Gamma(1.5)));
        let bad = DMatrix::from_element(3, 4, 0.5);
        assert!(matches!(
            evaluate(&mdp, &bad, 0.9),
            Err(SolveError::PolicyRow { state: 0, .. })
        ));
        let mut stuck = DMatrix::zeros(3, 4);
        stuck.column_mut(3).fill(1.0);
        assert_eq!(evaluate(&mdp, &stuck, 1.0), Err(SolveError::Singular));
        assert!(evaluate(&mdp, &stuck, 0.99).is_ok());
    }
}
