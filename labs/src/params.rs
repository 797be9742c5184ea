//! Parameter schemas: each lab's parameters with their type, default, range and one-line
//! meaning. The command line, the web forms and validation all read these, so a name means
//! the same thing everywhere.

use serde::Serialize;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum ParamKind {
    Float,
    Integer,
    /// 0 or 1.
    Flag,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct ParamSpec {
    pub name: &'static str,
    pub kind: ParamKind,
    pub default: f64,
    pub min: f64,
    pub max: f64,
    pub help: &'static str,
    /// Whether the parameter may change while a run is going (taking effect at the next update).
    pub live: bool,
    /// Other names it answers to: Stable-Baselines3's and rl-zoo's, where they differ.
    pub aliases: &'static [&'static str],
}

#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ParamError {
    #[error("unknown parameter '{name}' (known: {known})")]
    Unknown { name: String, known: String },
    #[error("{name} = {value} is out of range: allowed {min} to {max}")]
    OutOfRange {
        name: &'static str,
        value: f64,
        min: f64,
        max: f64,
    },
    #[error("{name} must be a whole number, got {value}")]
    NotInteger { name: &'static str, value: f64 },
    #[error("{name} is a flag: use 0 or 1, got {value}")]
    NotFlag { name: &'static str, value: f64 },
    #[error("{name} = '{text}' is not a number")]
    NotANumber { name: String, text: String },
    #[error("'{0}' is not of the form name=value")]
    Malformed(String),
    #[error("{name} is fixed when a run starts and cannot change during it")]
    NotLive { name: &'static str },
    #[error("{first} and {second} name the same parameter ({name}): give it once")]
    GivenTwice {
        name: &'static str,
        first: String,
        second: String,
    },
}

impl ParamSpec {
    pub const fn float(
        name: &'static str,
        default: f64,
        min: f64,
        max: f64,
        help: &'static str,
    ) -> Self {
        ParamSpec {
            name,
            kind: ParamKind::Float,
            default,
            min,
            max,
            help,
            live: false,
            aliases: &[],
        }
    }

    /// A whole-number parameter: the same fields, with `check` rejecting fractions.
    pub const fn integer(
        name: &'static str,
        default: f64,
        min: f64,
        max: f64,
        help: &'static str,
    ) -> Self {
        ParamSpec {
            kind: ParamKind::Integer,
            ..Self::float(name, default, min, max, help)
        }
    }

    pub const fn flag(name: &'static str, default: bool, help: &'static str) -> Self {
        let default = if default { 1.0 } else { 0.0 };
        ParamSpec {
            name,
            kind: ParamKind::Flag,
            default,
            min: 0.0,
            max: 1.0,
            help,
            live: false,
            aliases: &[],
        }
    }

    /// The same parameter, changeable during a run.
    pub const fn live(self) -> Self {
        ParamSpec { live: true, ..self }
    }

    /// The same parameter, also answering to `aliases`.
    pub const fn also_known_as(self, aliases: &'static [&'static str]) -> Self {
        ParamSpec { aliases, ..self }
    }

    /// Whether `name` is this parameter's name or one of its aliases.
    pub fn answers_to(&self, name: &str) -> bool {
        self.name == name || self.aliases.contains(&name)
    }

    pub const fn with_default(self, default: f64) -> Self {
        ParamSpec { default, ..self }
    }

    pub fn check(&self, value: f64) -> Result<f64, ParamError> {
        let name = self.name;
        match self.kind {
            ParamKind::Flag if value != 0.0 && value != 1.0 => {
                return Err(ParamError::NotFlag { name, value });
            }
            ParamKind::Integer if value.fract() != 0.0 => {
                return Err(ParamError::NotInteger { name, value });
            }
            _ => {}
        }
        if !(self.min..=self.max).contains(&value) {
            return Err(ParamError::OutOfRange {
                name,
                value,
                min: self.min,
                max: self.max,
            });
        }
        Ok(value)
    }
}

/// Values for every parameter of a schema, starting from the defaults.
#[derive(Debug, Clone, PartialEq)]
pub struct ParamValues {
    schema: Vec<ParamSpec>,
    values: Vec<f64>,
}

impl ParamValues {
    pub fn defaults(schema: Vec<ParamSpec>) -> Self {
        let values = schema.iter().map(|spec| spec.default).collect();
        ParamValues { schema, values }
    }

    pub fn schema(&self) -> &[ParamSpec] {
        &self.schema
    }

    fn index(&self, name: &str) -> Result<usize, ParamError> {
        self.schema
            .iter()
            .position(|spec| spec.answers_to(name))
            .ok_or_else(|| ParamError::Unknown {
                name: name.to_string(),
                known: self
                    .schema
                    .iter()
                    .map(|spec| spec.name)
                    .collect::<Vec<_>>()
                    .join(", "),
            })
    }

    pub fn spec(&self, name: &str) -> Result<&ParamSpec, ParamError> {
        Ok(&self.schema[self.index(name)?])
    }

    /// Sets each of `given`, refusing a parameter given twice under two of its names.
    pub fn set_all<'a>(
        &mut self,
        given: impl IntoIterator<Item = (&'a str, f64)>,
    ) -> Result<(), (String, f64, ParamError)> {
        let mut seen: Vec<(&'static str, &'a str)> = Vec::new();
        for (name, value) in given {
            let fail = |e| (name.to_string(), value, e);
            let spec = *self.spec(name).map_err(fail)?;
            if let Some(&(_, first)) = seen.iter().find(|(canonical, _)| *canonical == spec.name) {
                return Err(fail(ParamError::GivenTwice {
                    name: spec.name,
                    first: first.to_string(),
                    second: name.to_string(),
                }));
            }
            seen.push((spec.name, name));
            self.set(name, value).map_err(fail)?;
        }
        Ok(())
    }

    /// The value of a parameter of this schema. Asking for a name outside the schema is a
    /// programming error.
    pub fn get(&self, name: &str) -> f64 {
        self.values[self.index(name).unwrap_or_else(|e| panic!("{e}"))]
    }

    /// The value of a parameter that only some schemas have.
    pub fn find(&self, name: &str) -> Option<f64> {
        self.index(name).ok().map(|i| self.values[i])
    }

    pub fn flag(&self, name: &str) -> bool {
        self.get(name) != 0.0
    }

    pub fn usize(&self, name: &str) -> usize {
        self.get(name) as usize
    }

    pub fn set(&mut self, name: &str, value: f64) -> Result<(), ParamError> {
        let index = self.index(name)?;
        self.values[index] = self.schema[index].check(value)?;
        Ok(())
    }

    /// Sets a parameter during a run: only `live` ones may change.
    pub fn set_live(&mut self, name: &str, value: f64) -> Result<(), ParamError> {
        let spec = self.spec(name)?;
        if !spec.live {
            return Err(ParamError::NotLive { name: spec.name });
        }
        self.set(name, value)
    }

    /// Applies `name=value` (`true`/`false` are accepted for flags).
    pub fn assign(&mut self, assignment: &str) -> Result<(), ParamError> {
        let (name, value) = parse_assignment(assignment)?;
        self.set(name, value)
    }

    pub fn iter(&self) -> impl Iterator<Item = (&'static str, f64)> + '_ {
        self.schema
            .iter()
            .zip(&self.values)
            .map(|(spec, &value)| (spec.name, value))
    }
}

/// `name=value` read as a parameter's name and its value (`true`/`false` are 1 and 0).
pub fn parse_assignment(assignment: &str) -> Result<(&str, f64), ParamError> {
    let (name, text) = assignment
        .split_once('=')
        .ok_or_else(|| ParamError::Malformed(assignment.to_string()))?;
    let (name, text) = (name.trim(), text.trim());
    let value = match text {
        "true" => 1.0,
        "false" => 0.0,
        _ => text
            .parse()
            .ok()
            .filter(|v: &f64| v.is_finite())
            .ok_or_else(|| ParamError::NotANumber {
                name: name.to_string(),
                text: text.to_string(),
            })?,
    };
    Ok((name, value))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn values() -> ParamValues {
        ParamValues::defaults(vec![
            ParamSpec::float("clip_eps", 0.2, 0.0, 1.0, "clip range").live(),
            ParamSpec::integer("epochs", 10.0, 1.0, 100.0, "epochs per update"),
            ParamSpec::flag("norm_adv", true, "normalise advantages"),
        ])
    }

    #[test]
    fn assignments_are_checked_against_the_schema() {
        let mut p = values();
        assert_eq!(p.get("clip_eps"), 0.2);
        p.assign("clip_eps=0.3").unwrap();
        assert_eq!(p.get("clip_eps"), 0.3);
        p.assign("norm_adv=false").unwrap();
        assert!(!p.flag("norm_adv"));
        assert_eq!(
            p.assign("clip_eps=1.5"),
            Err(ParamError::OutOfRange {
                name: "clip_eps",
                value: 1.5,
                min: 0.0,
                max: 1.0
            })
        );
        assert_eq!(
            p.assign("epochs=2.5"),
            Err(ParamError::NotInteger {
                name: "epochs",
                value: 2.5
            })
        );
        assert_eq!(
            p.assign("norm_adv=2"),
            Err(ParamError::NotFlag {
                name: "norm_adv",
                value: 2.0
            })
        );
        assert!(
            p.assign("clip=0.1")
                .unwrap_err()
                .to_string()
                .contains("known: clip_eps, epochs, norm_adv")
        );
        assert!(matches!(p.assign("epochs"), Err(ParamError::Malformed(_))));
        assert!(matches!(
            p.assign("epochs=ten"),
            Err(ParamError::NotANumber { .. })
        ));
        assert!(matches!(
            p.assign("clip_eps=NaN"),
            Err(ParamError::NotANumber { .. })
        ));
        assert_eq!(
            p.get("clip_eps"),
            0.3,
            "a rejected value leaves the old one"
        );
    }

    #[test]
    fn only_live_parameters_change_during_a_run() {
        let mut p = values();
        p.set_live("clip_eps", 0.1).unwrap();
        assert_eq!(
            p.set_live("epochs", 3.0),
            Err(ParamError::NotLive { name: "epochs" })
        );
        assert_eq!(p.get("epochs"), 10.0);
    }
}
