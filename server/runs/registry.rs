//! Every lab, declared once, in the lecture's order. The router, the home page and the
//! navigation, the catalogue of runs, the budgets, the export, the command line and the tests
//! read these declarations and keep no list of labs of their own: a new lab is its engine
//! files, one entry here, one page module and a sheet.

use crate::error::{FieldError, Refused};
use labs::env::cartpole::CartPole;
use labs::env::gridworld::{Features, GridLayout, GridMap, Gridworld};
use labs::imitation::job::{BcJob, DaggerJob};
use labs::imitation::lab::{ImitationLab, Setting};
use labs::imitation::trajectory::Trajectory;
use labs::irl::gail;
use labs::irl::job::{ApprenticeshipJob, IrlJob, gail_on_cartpole, gail_on_gridworld};
use labs::irl::lab as irl;
use labs::irl::lab::FeatureSet;
use labs::job::Job;
use labs::params::{ParamSpec, ParamValues};
use labs::pg::job::PolicyGradientJob;
use labs::pg::schema::Algorithm;
use labs::tabular::value_iteration::{self, ValueIterationJob};
use labs::theory::TheoryLab;
use serde_json::{Value, json};

/// The environments a run can use.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Environment {
    CartPole,
    Gridworld,
}

impl Environment {
    pub const ALL: [Environment; 2] = [Environment::CartPole, Environment::Gridworld];

    pub fn name(self) -> &'static str {
        match self {
            Environment::CartPole => "cartpole",
            Environment::Gridworld => "gridworld",
        }
    }

    pub fn names() -> String {
        Self::ALL.map(Self::name).join(", ")
    }

    pub fn parse(name: &str) -> Result<Environment, FieldError> {
        Self::ALL
            .into_iter()
            .find(|e| e.name() == name)
            .ok_or_else(|| {
                let error = format!("unknown environment '{name}' ({})", Self::names());
                FieldError::new("env", json!(name), Self::names(), error)
            })
    }
}

/// The parts of the lecture, in its order; the home page and the navigation group by them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Group {
    TrustRegions,
    Gae,
    Imitation,
    InverseRl,
    Tools,
}

impl Group {
    pub const ALL: [Group; 5] = [
        Group::TrustRegions,
        Group::Gae,
        Group::Imitation,
        Group::InverseRl,
        Group::Tools,
    ];

    pub fn title(self) -> &'static str {
        match self {
            Group::TrustRegions => "Trust regions and PPO",
            Group::Gae => "Generalized advantage estimation",
            Group::Imitation => "Imitation learning",
            Group::InverseRl => "Inverse RL",
            Group::Tools => "Tools",
        }
    }
}

/// What a lab's page is made of, which decides its template and what it is given.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Page {
    /// The policy-gradient lab: every algorithm on CartPole or a map.
    PolicyGradient,
    /// The GAE calculator, with GAE's bias and variance as an exact section.
    Gae(ExactLab),
    /// An exact computation on a map, recomputed on every change.
    Exact(ExactLab),
    /// A run of the lab's own kind, learning from demonstrations; with `student_expert`, also
    /// DAgger labelled by the student.
    Run {
        student_expert: bool,
    },
    Demonstrate,
    Compare,
    Editor,
    Recordings,
}

/// A computation answered in one request, on its own endpoint.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ExactLab {
    Theory(TheoryLab),
    Compounding,
    Apprenticeship,
}

impl ExactLab {
    /// The exact lab of a page by its name (is, surrogate, clip, gae-bias, compounding,
    /// apprenticeship).
    pub fn named(name: &str) -> Option<ExactLab> {
        LABS.iter()
            .filter_map(|lab| match lab.page {
                Page::Exact(exact) | Page::Gae(exact) => Some(exact),
                _ => None,
            })
            .find(|exact| exact.name() == name)
    }

    pub fn name(self) -> &'static str {
        match self {
            ExactLab::Theory(lab) => lab.name(),
            ExactLab::Compounding => ImitationLab::Compounding.name(),
            ExactLab::Apprenticeship => "apprenticeship",
        }
    }

    /// Where a page asks for it.
    pub fn endpoint(self) -> String {
        match self {
            ExactLab::Theory(lab) => format!("/api/theory/{}", lab.name()),
            ExactLab::Compounding => format!("/api/imitation/{}", self.name()),
            ExactLab::Apprenticeship => "/api/irl/apprenticeship".to_string(),
        }
    }

    pub fn schema(self) -> Vec<ParamSpec> {
        match self {
            ExactLab::Theory(lab) => lab.schema(),
            ExactLab::Compounding => ImitationLab::Compounding.schema(true),
            ExactLab::Apprenticeship => irl::apprenticeship_schema(),
        }
    }

    pub fn needs_map(self) -> bool {
        match self {
            ExactLab::Theory(lab) => lab.needs_map(),
            ExactLab::Compounding | ExactLab::Apprenticeship => true,
        }
    }

    /// The map its page and command open on: the one that shows its point.
    pub fn default_map(self) -> &'static str {
        match self {
            ExactLab::Theory(_) => "small",
            ExactLab::Compounding => ImitationLab::Compounding.default_map(),
            ExactLab::Apprenticeship => irl::APPRENTICESHIP_OPENING.map,
        }
    }

    /// Whether it takes reward features (onehot, coords, celltype).
    pub fn takes_features(self) -> bool {
        self == ExactLab::Apprenticeship
    }

    /// Its figures, the same JSON on the page and on the command line.
    pub fn compute(
        self,
        layout: Option<&GridLayout>,
        features: FeatureSet,
        params: &ParamValues,
        seed: u64,
    ) -> Result<Value, Refused> {
        let map = || layout.ok_or_else(|| format!("the {} lab needs a map", self.name()));
        Ok(match self {
            ExactLab::Theory(lab) => lab.compute(layout, params, seed)?,
            ExactLab::Compounding => {
                let setting = Setting::Gridworld {
                    layout: map()?,
                    demonstrations: None,
                };
                ImitationLab::Compounding.run(setting, params, seed)?
            }
            ExactLab::Apprenticeship => irl::apprenticeship(map()?, features, None, params, seed)?,
        })
    }
}

/// A kind of run (`algo` in a run request): its parameters on each environment, what it
/// learns from, its budget and the job it builds.
#[derive(Debug)]
pub struct RunKind {
    pub name: &'static str,
    /// The policy-gradient algorithm it trains, for the runs that are one.
    pub algorithm: Option<Algorithm>,
    /// Whether it runs on CartPole as well as on a gridworld's exact model.
    pub on_cartpole: bool,
    schema: fn(Environment) -> Vec<ParamSpec>,
    pub default_map: &'static str,
    /// The reward features it learns with when none are asked for, for those that take them.
    pub default_features: Option<&'static str>,
    pub learns_from_demonstrations: bool,
    /// Whether a network's work (samples x width x depth) is bounded by the budget.
    pub trains_a_network: bool,
    job: fn(&JobInputs) -> Result<Box<dyn Job>, Refused>,
}

/// What a job is built from: the engine's part of a validated run configuration.
pub struct JobInputs<'a> {
    pub kind: &'static RunKind,
    pub params: &'a ParamValues,
    pub seed: u64,
    /// The gridworld; None on CartPole.
    pub grid: Option<&'a GridMap>,
    /// The demonstrations to learn from; None: the scripted expert's.
    pub demonstrations: Option<&'a [Trajectory]>,
    pub features: &'a FeatureSet,
    /// irl: the changed map the recovered reward is taken to.
    pub transfer: Option<&'a GridMap>,
}

impl PartialEq for RunKind {
    fn eq(&self, other: &Self) -> bool {
        self.name == other.name
    }
}

impl RunKind {
    /// The parameters with their defaults on `env`.
    pub fn schema(&self, env: Environment) -> Vec<ParamSpec> {
        (self.schema)(env)
    }

    pub fn default_params(&self, env: Environment) -> ParamValues {
        ParamValues::defaults(self.schema(env))
    }

    pub fn runs_on(&self, env: Environment) -> bool {
        self.on_cartpole || env == Environment::Gridworld
    }

    pub fn takes_features(&self) -> bool {
        self.default_features.is_some()
    }

    /// The job a validated configuration of this kind runs.
    pub fn job(&self, inputs: &JobInputs) -> Result<Box<dyn Job>, Refused> {
        (self.job)(inputs)
    }
}

/// A preset that ships with a lab: one click sets up an experiment of its sheet.
#[derive(Debug)]
pub struct ShippedPreset {
    pub name: &'static str,
    /// The page's address query it sets.
    pub query: &'static str,
}

/// The command that runs a lab headless, and which of the command line's runners it takes:
/// `policylab NAME`, or `policylab theory LAB` for the theory labs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct LabCommand {
    pub about: &'static str,
    pub runner: Runner,
}

/// The command line's ways of running a lab, each reading the lab's schema for its options.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Runner {
    /// `policylab theory NAME`, an exact theory lab by its name.
    Theory(TheoryLab),
    Imitation(ImitationLab),
    Gail,
    Irl,
    Apprenticeship,
}

/// One lab: its page, its place in the lecture, what it computes, its presets and command.
#[derive(Debug)]
pub struct LabSpec {
    /// Its name in addresses, presets and commands.
    pub name: &'static str,
    /// Its name in the navigation.
    pub short: &'static str,
    pub title: &'static str,
    /// The idea it shows, in a line, for the home page.
    pub idea: &'static str,
    pub group: Group,
    pub path: &'static str,
    /// Its page's ES module under `static/js/`.
    pub script: &'static str,
    /// Its sheet under `labs/sheets/`, without `.md`.
    pub sheet: Option<&'static str>,
    pub page: Page,
    /// The kinds of run its page starts.
    pub runs: &'static [RunKind],
    /// Its preset bar, with the presets that ship with it; None: the page has no presets.
    pub presets: Option<&'static [ShippedPreset]>,
    /// Its own subcommand, `policylab NAME`.
    pub command: Option<LabCommand>,
}

impl LabSpec {
    /// The lab's one run kind, for the pages that start a single kind.
    pub fn run_kind(&self) -> Option<&'static RunKind> {
        match self.runs {
            [kind] => Some(kind),
            _ => None,
        }
    }

    /// The map its page opens on.
    pub fn default_map(&self) -> &'static str {
        match self.page {
            Page::Exact(lab) | Page::Gae(lab) => lab.default_map(),
            _ => self.run_kind().map_or("small", |kind| kind.default_map),
        }
    }
}

/// Every lab in the lecture's order.
pub static LABS: [LabSpec; 15] = [
    LabSpec {
        name: "ppo",
        short: "PPO lab",
        title: "Trust regions: VPG, PPO and TRPO",
        idea: "Train CartPole or a gridworld and move epsilon, beta and lambda while it learns: the clip and the KL keep each new policy near the old one.",
        group: Group::TrustRegions,
        path: "/lab/ppo",
        script: "ppo_lab.js",
        sheet: Some("ppo"),
        page: Page::PolicyGradient,
        runs: &POLICY_GRADIENT_RUNS,
        presets: Some(&[
            ShippedPreset {
                name: "PPO-Clip, rl-zoo defaults",
                query: "env=cartpole&algo=ppo-clip&anneal_clip=1",
            },
            ShippedPreset {
                name: "clip range too wide",
                query: "env=cartpole&algo=ppo-clip&clip_eps=1&anneal_lr=0",
            },
            ShippedPreset {
                name: "clip range too narrow",
                query: "env=cartpole&algo=ppo-clip&clip_eps=0.002",
            },
            ShippedPreset {
                name: "VPG reusing its batch",
                query: "env=cartpole&algo=vpg&policy_epochs=20&anneal_lr=0&seed=2",
            },
            ShippedPreset {
                name: "adaptive KL penalty",
                query: "env=cartpole&algo=ppo-kl&adaptive_beta=1",
            },
            ShippedPreset {
                name: "TRPO on the cliff, tabular",
                query: "env=gridworld&map=cliff&algo=trpo&hidden_layers=0&learning_rate=0.05&gamma=0.99",
            },
        ]),
        command: None,
    },
    LabSpec {
        name: "is",
        short: "importance sampling",
        title: "Importance sampling over long horizons",
        idea: "Reuse samples of one policy to judge another, and watch the weight's variance explode with the horizon while its mean stays 1.",
        group: Group::TrustRegions,
        path: "/lab/theory/is",
        script: "theory_is.js",
        sheet: Some("importance_sampling"),
        page: Page::Exact(ExactLab::Theory(TheoryLab::ImportanceSampling)),
        runs: &[],
        presets: None,
        command: Some(LabCommand {
            about: "Importance sampling over horizons on a map: the weight's variance, exact and sampled, as JSON",
            runner: Runner::Theory(TheoryLab::ImportanceSampling),
        }),
    },
    LabSpec {
        name: "surrogate",
        short: "surrogate and bound",
        title: "The surrogate objective and the improvement bound",
        idea: "Exactly on a map: the surrogate predicts the improvement only near the old policy, and L - C sqrt(KL) guarantees it.",
        group: Group::TrustRegions,
        path: "/lab/theory/surrogate",
        script: "theory_surrogate.js",
        sheet: Some("surrogate"),
        page: Page::Exact(ExactLab::Theory(TheoryLab::Surrogate)),
        runs: &[],
        presets: None,
        command: Some(LabCommand {
            about: "The surrogate objective, the true improvement and the bound L - C sqrt(KL) on a map, as JSON",
            runner: Runner::Theory(TheoryLab::Surrogate),
        }),
    },
    LabSpec {
        name: "clip",
        short: "clipped objective",
        title: "The clipped objective",
        idea: "Where the clip makes the gradient vanish, and how far real PPO updates move the probability ratios.",
        group: Group::TrustRegions,
        path: "/lab/theory/clip",
        script: "theory_clip.js",
        sheet: Some("clip"),
        page: Page::Exact(ExactLab::Theory(TheoryLab::Clip)),
        runs: &[],
        presets: None,
        command: Some(LabCommand {
            about: "The clipped objective, and the ratios of real PPO-Clip updates on CartPole, as JSON",
            runner: Runner::Theory(TheoryLab::Clip),
        }),
    },
    LabSpec {
        name: "gae",
        short: "GAE",
        title: "Generalized advantage estimation",
        idea: "Edit rewards and values and watch lambda slide the advantage from the one-step TD residual to the Monte Carlo return.",
        group: Group::Gae,
        path: "/lab/gae",
        script: "gae_lab.js",
        sheet: Some("gae"),
        page: Page::Gae(ExactLab::Theory(TheoryLab::GaeBias)),
        runs: &[],
        presets: Some(&[]),
        command: Some(LabCommand {
            about: "GAE's bias and variance against the exact advantages on a map (gae-bias), as JSON",
            runner: Runner::Theory(TheoryLab::GaeBias),
        }),
    },
    LabSpec {
        name: "demonstrate",
        short: "demonstrate",
        title: "Record demonstrations",
        idea: "Be the expert: play the gridworld or balance CartPole with the keyboard, and keep the episodes a clone will learn from.",
        group: Group::Imitation,
        path: "/lab/demonstrate",
        script: "demonstrate_lab.js",
        sheet: Some("demonstrate"),
        page: Page::Demonstrate,
        runs: &[],
        presets: None,
        command: Some(LabCommand {
            about: "The scripted expert's demonstrations, as a file that --demos and the lab import",
            runner: Runner::Imitation(ImitationLab::Demonstrate),
        }),
    },
    LabSpec {
        name: "bc",
        short: "BC",
        title: "Behavioral cloning",
        idea: "Train a clone on your own demonstrations or the expert's, and see where it goes that nobody showed it the way.",
        group: Group::Imitation,
        path: "/lab/bc",
        script: "bc_lab.js",
        sheet: Some("bc"),
        page: Page::Run {
            student_expert: false,
        },
        runs: &[RunKind {
            name: "bc",
            algorithm: None,
            on_cartpole: true,
            schema: |env| ImitationLab::Bc.schema(env == Environment::Gridworld),
            default_map: ImitationLab::Bc.default_map(),
            default_features: None,
            learns_from_demonstrations: true,
            trains_a_network: false,
            job: |inputs| imitation_job(ImitationLab::Bc, inputs),
        }],
        presets: None,
        command: Some(LabCommand {
            about: "Behavioral cloning from the scripted expert or from demonstrations, as JSON",
            runner: Runner::Imitation(ImitationLab::Bc),
        }),
    },
    LabSpec {
        name: "compounding",
        short: "compounding",
        title: "Compounding errors: behavioral cloning against DAgger",
        idea: "Exactly on a map: a clone that errs rarely on the expert's states drifts where no demonstration went, and DAgger, labelling the clone's own states, does not.",
        group: Group::Imitation,
        path: "/lab/compounding",
        script: "compounding_lab.js",
        sheet: Some("compounding"),
        page: Page::Exact(ExactLab::Compounding),
        runs: &[],
        presets: None,
        command: Some(LabCommand {
            about: "The compounding-error experiment on a gridworld: BC and DAgger against T, as JSON",
            runner: Runner::Imitation(ImitationLab::Compounding),
        }),
    },
    LabSpec {
        name: "dagger",
        short: "DAgger",
        title: "DAgger: labelling the learner's own states",
        idea: "Let the learner drive, ask the expert what it should have done, and retrain: round by round beside cloning on as many labels.",
        group: Group::Imitation,
        path: "/lab/dagger",
        script: "dagger_lab.js",
        sheet: Some("dagger"),
        page: Page::Run {
            student_expert: true,
        },
        runs: &[RunKind {
            name: "dagger",
            algorithm: None,
            on_cartpole: true,
            schema: |env| ImitationLab::Dagger.schema(env == Environment::Gridworld),
            default_map: ImitationLab::Dagger.default_map(),
            default_features: None,
            learns_from_demonstrations: false,
            trains_a_network: false,
            job: |inputs| imitation_job(ImitationLab::Dagger, inputs),
        }],
        presets: None,
        command: Some(LabCommand {
            about: "DAgger with the scripted expert, round by round, beside BC on as many labels, as JSON",
            runner: Runner::Imitation(ImitationLab::Dagger),
        }),
    },
    LabSpec {
        name: "irl",
        short: "MaxEnt IRL",
        title: "MaxEnt inverse RL: the reward behind the demonstrations",
        idea: "Recover the reward behind demonstrations, yours included: the reward map, the visits it explains, and a policy that follows it where the map changed.",
        group: Group::InverseRl,
        path: "/lab/irl",
        script: "irl_lab.js",
        sheet: Some("irl"),
        page: Page::Run {
            student_expert: false,
        },
        runs: &[RunKind {
            name: "irl",
            algorithm: None,
            on_cartpole: false,
            schema: |_| irl::schema(),
            default_map: irl::IRL_OPENING.map,
            default_features: Some(irl::IRL_OPENING.features),
            learns_from_demonstrations: true,
            trains_a_network: false,
            job: irl_job,
        }],
        presets: None,
        command: Some(LabCommand {
            about: "MaxEnt IRL on a gridworld: the recovered reward, the visits, and its transfer, as JSON",
            runner: Runner::Irl,
        }),
    },
    LabSpec {
        name: "apprenticeship",
        short: "apprenticeship",
        title: "Feature matching and apprenticeship learning",
        idea: "Match the expert's feature expectations with a mixture of policies, and see why that bounds the return gap under every small reward.",
        group: Group::InverseRl,
        path: "/lab/apprenticeship",
        script: "apprenticeship_lab.js",
        sheet: Some("apprenticeship"),
        page: Page::Exact(ExactLab::Apprenticeship),
        runs: &[RunKind {
            name: "apprenticeship",
            algorithm: None,
            on_cartpole: false,
            // The page recomputes on every change; a run takes its parameters once.
            schema: |_| {
                irl::apprenticeship_schema()
                    .into_iter()
                    .map(|spec| ParamSpec {
                        live: false,
                        ..spec
                    })
                    .collect()
            },
            default_map: irl::APPRENTICESHIP_OPENING.map,
            default_features: Some(irl::APPRENTICESHIP_OPENING.features),
            learns_from_demonstrations: true,
            trains_a_network: false,
            job: apprenticeship_job,
        }],
        presets: None,
        command: Some(LabCommand {
            about: "Apprenticeship learning by projection (Abbeel and Ng): the mixture matching the demonstrations' features, as JSON",
            runner: Runner::Apprenticeship,
        }),
    },
    LabSpec {
        name: "gail",
        short: "GAIL",
        title: "GAIL: imitation through a learned reward",
        idea: "Imitate without a reward: PPO learns from a discriminator that tells your pairs from the expert's, and the sign of its reward decides whether ending an episode pays.",
        group: Group::InverseRl,
        path: "/lab/gail",
        script: "gail_lab.js",
        sheet: Some("gail"),
        page: Page::Run {
            student_expert: false,
        },
        runs: &[RunKind {
            name: "gail",
            algorithm: None,
            on_cartpole: true,
            schema: |env| gail::schema(env == Environment::Gridworld),
            default_map: "small",
            default_features: None,
            learns_from_demonstrations: true,
            trains_a_network: true,
            job: gail_job,
        }],
        // GAIL paid log D, never positive: the episode's end is the best it can hope for, and
        // the policy jumps off the cliff instead of imitating the walk along it.
        presets: Some(&[ShippedPreset {
            name: "a reward that only punishes: ending pays",
            query: "env=gridworld&map=cliff&reward_form=1",
        }]),
        command: Some(LabCommand {
            about: "GAIL (Ho and Ermon): PPO on a discriminator's reward, imitating the scripted expert or demonstrations, as JSON",
            runner: Runner::Gail,
        }),
    },
    LabSpec {
        name: "compare",
        short: "compare",
        title: "Compare configurations over seeds",
        idea: "Race two to four settings, each on several seeds, and see whether the difference survives the noise.",
        group: Group::Tools,
        path: "/lab/compare",
        script: "compare.js",
        sheet: Some("compare"),
        page: Page::Compare,
        runs: &[],
        presets: Some(&[
            ShippedPreset {
                name: "lambda 0 vs 0.95 vs 1",
                query: "env=cartpole&algo=ppo-clip&seeds=3&configs=gae_lambda%3D0|gae_lambda%3D0.95|gae_lambda%3D1",
            },
            ShippedPreset {
                name: "epsilon 0.1 vs 0.3",
                query: "env=cartpole&algo=ppo-clip&seeds=3&configs=clip_eps%3D0.1|clip_eps%3D0.3",
            },
            ShippedPreset {
                name: "VPG: one step vs twenty",
                query: "env=cartpole&algo=vpg&seeds=3&configs=policy_epochs%3D1|policy_epochs%3D20",
            },
        ]),
        command: None,
    },
    LabSpec {
        name: "editor",
        short: "editor",
        title: "Gridworld editor",
        idea: "Paint walls, goals, pits and starts, set the slip, save the map and train on it.",
        group: Group::Tools,
        path: "/lab/editor",
        script: "editor.js",
        sheet: Some("editor"),
        page: Page::Editor,
        runs: &[],
        presets: None,
        command: None,
    },
    LabSpec {
        name: "recordings",
        short: "recordings",
        title: "Recordings",
        idea: "Every run's Rerun recording, to open in the hosted viewer, download or delete.",
        group: Group::Tools,
        path: "/recordings",
        script: "recordings.js",
        sheet: None,
        page: Page::Recordings,
        runs: &[],
        presets: None,
        command: None,
    },
];

/// Exact value iteration on a gridworld's model, one sweep per step: the optimum a
/// policy-gradient run on a map is measured against.
const VALUE_ITERATION: RunKind = RunKind {
    name: "value-iteration",
    algorithm: None,
    on_cartpole: false,
    schema: |_| value_iteration::schema(),
    default_map: "small",
    default_features: None,
    learns_from_demonstrations: false,
    trains_a_network: false,
    job: value_iteration_job,
};

const fn policy_gradient(algorithm: Algorithm) -> RunKind {
    RunKind {
        name: algorithm.name(),
        algorithm: Some(algorithm),
        on_cartpole: true,
        schema: match algorithm {
            Algorithm::Vpg => |env| pg_schema(Algorithm::Vpg, env),
            Algorithm::PpoClip => |env| pg_schema(Algorithm::PpoClip, env),
            Algorithm::PpoKl => |env| pg_schema(Algorithm::PpoKl, env),
            Algorithm::Trpo => |env| pg_schema(Algorithm::Trpo, env),
        },
        default_map: "small",
        default_features: None,
        learns_from_demonstrations: false,
        trains_a_network: true,
        job: policy_gradient_job,
    }
}

static POLICY_GRADIENT_RUNS: [RunKind; 5] = [
    policy_gradient(Algorithm::Vpg),
    policy_gradient(Algorithm::PpoClip),
    policy_gradient(Algorithm::PpoKl),
    policy_gradient(Algorithm::Trpo),
    VALUE_ITERATION,
];

fn pg_schema(algorithm: Algorithm, env: Environment) -> Vec<ParamSpec> {
    match env {
        Environment::CartPole => algorithm.schema(),
        Environment::Gridworld => algorithm.gridworld_schema(),
    }
}

/// Every kind of run, in the order of the labs that start them.
pub fn run_kinds() -> impl Iterator<Item = &'static RunKind> {
    LABS.iter().flat_map(|lab| lab.runs.iter())
}

/// The kind of run of this name (`algo` in a request).
pub fn run_kind(name: &str) -> Result<&'static RunKind, FieldError> {
    run_kinds().find(|kind| kind.name == name).ok_or_else(|| {
        let error = format!("unknown algorithm '{name}' ({})", run_kind_names());
        FieldError::new("algo", json!(name), run_kind_names(), error)
    })
}

pub fn run_kind_names() -> String {
    run_kinds()
        .map(|kind| kind.name)
        .collect::<Vec<_>>()
        .join(", ")
}

/// The kinds of run that learn from saved demonstrations, named for an error message.
pub fn learning_from_demonstrations() -> String {
    let names: Vec<&str> = run_kinds()
        .filter(|kind| kind.learns_from_demonstrations)
        .map(|kind| kind.name)
        .collect();
    names.join(", ")
}

/// The lab of this name.
pub fn lab(name: &str) -> Option<&'static LabSpec> {
    LABS.iter().find(|lab| lab.name == name)
}

fn demonstrations_of(inputs: &JobInputs) -> Option<Vec<Trajectory>> {
    inputs.demonstrations.map(<[Trajectory]>::to_vec)
}

fn layout_of(inputs: &JobInputs) -> Result<GridLayout, Refused> {
    let map = inputs
        .grid
        .ok_or_else(|| format!("{} needs a gridworld", inputs.kind.name))?;
    Ok(GridLayout::new(map.clone()))
}

fn value_iteration_job(inputs: &JobInputs) -> Result<Box<dyn Job>, Refused> {
    Ok(Box::new(ValueIterationJob::new(
        layout_of(inputs)?,
        inputs.params.clone(),
    )))
}

fn policy_gradient_job(inputs: &JobInputs) -> Result<Box<dyn Job>, Refused> {
    let algorithm = inputs.kind.algorithm.ok_or("not a policy-gradient run")?;
    let (params, seed) = (inputs.params.clone(), inputs.seed);
    Ok(match inputs.grid {
        None => Box::new(PolicyGradientJob::new(
            algorithm,
            params,
            CartPole::default(),
            seed,
        )),
        Some(map) => Box::new(PolicyGradientJob::new(
            algorithm,
            params,
            Gridworld::new(map.clone(), Features::OneHot),
            seed,
        )),
    })
}

fn imitation_job(lab: ImitationLab, inputs: &JobInputs) -> Result<Box<dyn Job>, Refused> {
    let layout = inputs.grid.cloned().map(GridLayout::new);
    let demonstrations = demonstrations_of(inputs);
    let setting = match &layout {
        Some(layout) => Setting::Gridworld {
            layout,
            demonstrations,
        },
        None => Setting::CartPole { demonstrations },
    };
    let (params, seed) = (inputs.params.clone(), inputs.seed);
    Ok(match lab {
        ImitationLab::Bc => Box::new(BcJob::new(setting, params, seed)?),
        _ => Box::new(DaggerJob::new(setting, params, seed)?),
    })
}

fn irl_job(inputs: &JobInputs) -> Result<Box<dyn Job>, Refused> {
    let changed = inputs.transfer.cloned().map(GridLayout::new);
    let job = IrlJob::new(
        &layout_of(inputs)?,
        inputs.features.clone(),
        demonstrations_of(inputs),
        inputs.params.clone(),
        inputs.seed,
    )?;
    Ok(Box::new(job.transferred_to(changed)))
}

fn apprenticeship_job(inputs: &JobInputs) -> Result<Box<dyn Job>, Refused> {
    Ok(Box::new(ApprenticeshipJob::new(
        &layout_of(inputs)?,
        inputs.features.clone(),
        demonstrations_of(inputs),
        inputs.params.clone(),
        inputs.seed,
    )?))
}

fn gail_job(inputs: &JobInputs) -> Result<Box<dyn Job>, Refused> {
    let (params, seed) = (inputs.params.clone(), inputs.seed);
    let demonstrations = demonstrations_of(inputs);
    Ok(match inputs.grid {
        Some(_) => Box::new(gail_on_gridworld(
            &layout_of(inputs)?,
            demonstrations,
            params,
            seed,
        )?),
        None => Box::new(gail_on_cartpole(demonstrations, params, seed)?),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashSet;

    #[test]
    fn every_lab_and_every_run_kind_has_its_own_name_and_page() {
        let names: HashSet<_> = LABS.iter().map(|lab| lab.name).collect();
        let paths: HashSet<_> = LABS.iter().map(|lab| lab.path).collect();
        let kinds: HashSet<_> = run_kinds().map(|kind| kind.name).collect();
        assert_eq!(names.len(), LABS.len());
        assert_eq!(paths.len(), LABS.len());
        assert_eq!(kinds.len(), run_kinds().count());
    }

    /// Every schema a request or a command line is checked against.
    fn every_schema() -> Vec<(String, Vec<ParamSpec>)> {
        let runs = run_kinds().flat_map(|kind| {
            Environment::ALL
                .into_iter()
                .filter(move |&env| kind.runs_on(env))
                .map(move |env| (format!("{} on {}", kind.name, env.name()), kind.schema(env)))
        });
        let exact = LABS.iter().filter_map(|lab| match lab.page {
            Page::Exact(exact) | Page::Gae(exact) => Some((lab.name.to_string(), exact.schema())),
            _ => None,
        });
        runs.chain(exact).collect()
    }

    #[test]
    fn every_name_and_alias_in_a_schema_means_one_parameter() {
        for (lab, schema) in every_schema() {
            let mut names = HashSet::new();
            for spec in &schema {
                for name in std::iter::once(spec.name).chain(spec.aliases.iter().copied()) {
                    assert!(names.insert(name), "{lab}: '{name}' names two parameters");
                }
            }
        }
    }

    #[test]
    fn the_labs_follow_the_lecture_group_by_group() {
        let groups: Vec<Group> = LABS.iter().map(|lab| lab.group).collect();
        let mut in_order = groups.clone();
        in_order.sort_by_key(|g| Group::ALL.iter().position(|x| x == g));
        assert_eq!(
            groups, in_order,
            "a group's labs are together, in the lecture's order"
        );
        for group in Group::ALL {
            assert!(groups.contains(&group), "{group:?} has no lab");
        }
    }

    #[test]
    fn every_run_kind_opens_on_a_shipped_map_with_valid_defaults() {
        for kind in run_kinds() {
            assert!(
                labs::env::maps::named(kind.default_map).is_some(),
                "{}: {}",
                kind.name,
                kind.default_map
            );
            for env in Environment::ALL
                .into_iter()
                .filter(|&env| kind.runs_on(env))
            {
                let params = kind.default_params(env);
                for spec in params.schema() {
                    assert!(
                        (spec.min..=spec.max).contains(&spec.default),
                        "{} on {}: {} = {} outside {}..{}",
                        kind.name,
                        env.name(),
                        spec.name,
                        spec.default,
                        spec.min,
                        spec.max
                    );
                }
            }
        }
    }
}
