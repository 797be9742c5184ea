//! Demonstrations in the `imitation` library's npz layout, the one `imitation.data.serialize.load`
//! (imitation 1.0) reads: one array per field over all trajectories end to end, `obs` with one
//! more row per trajectory than `acts` (the state the last action led to), `acts`, `rews`,
//! `infos` (an info dict per action), `terminal` (one flag per trajectory) and `indices`, where
//! `acts`, `rews` and `infos` split into trajectories (the running total of their lengths, the
//! last one left out, as `np.split` takes it).
//!
//! Observations follow the environment's Gymnasium space: a gridworld's is its state's index (a
//! `Discrete` space: int64, one number per row), CartPole's its four state components (a `Box`:
//! float32 rows).

use crate::runs::registry::Environment;
use labs::imitation::trajectory::Trajectory;
use npyz::{DType, NpyFile, TypeChar, WriterBuilder};
use std::io::{Cursor, Read, Write};

/// What is wrong with an npz file: the array at fault (or the archive) and why.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{array}: {reason}")]
pub struct NpzError {
    pub array: String,
    pub reason: String,
}

fn fault(array: &str, reason: impl std::fmt::Display) -> NpzError {
    NpzError {
        array: array.to_string(),
        reason: reason.to_string(),
    }
}

/// The observations of the environment the demonstrations come from, as its space stores them.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Observations {
    /// A gridworld's state index, one integer per observation.
    StateIndex,
    /// CartPole's four float32 state components.
    Components(usize),
}

impl Observations {
    /// How the demonstrations of `env` record an observation.
    pub fn of(env: Environment) -> Self {
        match env {
            Environment::Gridworld => Observations::StateIndex,
            Environment::CartPole => Observations::Components(4),
        }
    }
}

/// The npz file of `trajectories`.
pub fn write(trajectories: &[Trajectory], observations: Observations) -> Result<Vec<u8>, NpzError> {
    let obs = trajectories.iter().flat_map(|t| &t.obs);
    let mut arrays = vec![
        match observations {
            Observations::StateIndex => (
                "obs",
                npy(&[obs.clone().count() as u64], obs.map(|o| o[0] as i64))?,
            ),
            Observations::Components(size) => (
                "obs",
                npy(
                    &[obs.clone().count() as u64, size as u64],
                    obs.flatten().copied(),
                )?,
            ),
        },
        (
            "acts",
            npy(
                &[steps(trajectories)],
                trajectories
                    .iter()
                    .flat_map(|t| t.acts.iter().map(|&a| a as i64)),
            )?,
        ),
        (
            "rews",
            npy(
                &[steps(trajectories)],
                trajectories.iter().flat_map(|t| t.rews.iter().copied()),
            )?,
        ),
        ("infos", empty_info_dicts(steps(trajectories) as usize)?),
        (
            "terminal",
            npy(
                &[trajectories.len() as u64],
                trajectories.iter().map(|t| t.terminal),
            )?,
        ),
    ];
    let ends = trajectories.iter().scan(0_i64, |total, t| {
        *total += t.len() as i64;
        Some(*total)
    });
    let split_points: Vec<i64> = ends.take(trajectories.len().saturating_sub(1)).collect();
    arrays.push(("indices", npy(&[split_points.len() as u64], split_points)?));
    archive(arrays)
}

fn steps(trajectories: &[Trajectory]) -> u64 {
    trajectories.iter().map(|t| t.len() as u64).sum()
}

/// One array as an .npy file, in the dtype numpy gives its Rust element type.
fn npy<T: npyz::AutoSerialize>(
    shape: &[u64],
    values: impl IntoIterator<Item = T>,
) -> Result<Vec<u8>, NpzError> {
    let mut bytes = Vec::new();
    let written = (|| {
        let mut writer = npyz::WriteOptions::new()
            .default_dtype()
            .shape(shape)
            .writer(&mut bytes)
            .begin_nd()?;
        writer.extend(values)?;
        writer.finish()
    })();
    written.map_err(|e| fault("npy", e))?;
    Ok(bytes)
}

/// `np.full(n, {})`'s counterpart with a dict of its own per action: an object array, which an
/// .npy file stores as a pickle. npyz writes the header of an object array but not the pickle,
/// so the few opcodes of an ndarray of empty dicts are written here (protocol 3; numpy's
/// `_reconstruct` under the module name that numpy 1 and 2 both load).
fn empty_info_dicts(n: usize) -> Result<Vec<u8>, NpzError> {
    let mut bytes = Vec::new();
    npyz::WriteOptions::new_header_only()
        .dtype(DType::Plain("|O".parse().expect("a valid type string")))
        .shape(&[n as u64])
        .writer(&mut bytes)
        .write_header_only()
        .map_err(|e| fault("infos", e))?;
    let count = u32::try_from(n).map_err(|_| fault("infos", "too many actions"))?;
    bytes.extend_from_slice(b"\x80\x03cnumpy.core.multiarray\n_reconstruct\ncnumpy\nndarray\nK\x00\x85C\x01b\x87R(K\x01J");
    bytes.extend_from_slice(&count.to_le_bytes());
    bytes.extend_from_slice(b"\x85cnumpy\ndtype\nX\x02\x00\x00\x00O8\x89\x88\x87R(K\x03X\x01\x00\x00\x00|NNNJ\xff\xff\xff\xffJ\xff\xff\xff\xffK?tb\x89]");
    if n > 0 {
        bytes.push(b'(');
        bytes.extend(std::iter::repeat_n(b'}', n));
        bytes.push(b'e');
    }
    bytes.extend_from_slice(b"tb.");
    Ok(bytes)
}

/// The arrays as an npz: a zip of `NAME.npy` files, deflated as `np.savez_compressed` does.
fn archive(arrays: Vec<(&str, Vec<u8>)>) -> Result<Vec<u8>, NpzError> {
    let mut zip = zip::ZipWriter::new(Cursor::new(Vec::new()));
    let options = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated);
    for (name, bytes) in arrays {
        zip.start_file(format!("{name}.npy"), options)
            .map_err(|e| fault(name, e))?;
        zip.write_all(&bytes).map_err(|e| fault(name, e))?;
    }
    let cursor = zip.finish().map_err(|e| fault("npz", e))?;
    Ok(cursor.into_inner())
}

/// The trajectories of an npz in the layout above, with observations as `observations` needs
/// them. `infos` is not read (policylab keeps none); `rews` must be there.
pub fn read(bytes: &[u8], observations: Observations) -> Result<Vec<Trajectory>, NpzError> {
    let mut zip = zip::ZipArchive::new(Cursor::new(bytes))
        .map_err(|e| fault("npz", format!("not an npz (a zip of .npy files): {e}")))?;
    let mut array = |name: &str| -> Result<(Vec<u64>, Vec<f64>), NpzError> {
        let mut file = zip.by_name(&format!("{name}.npy")).map_err(|_| {
            fault(
                name,
                "missing: an imitation npz has obs, acts, rews, infos, terminal and indices",
            )
        })?;
        let mut content = Vec::new();
        file.read_to_end(&mut content).map_err(|e| fault(name, e))?;
        numbers(name, &content)
    };
    let (obs_shape, obs) = array("obs")?;
    let (acts_shape, acts) = array("acts")?;
    let (rews_shape, rews) = array("rews")?;
    let (_, terminal) = array("terminal")?;
    let (_, indices) = array("indices")?;
    let size = match observations {
        Observations::StateIndex => 1,
        Observations::Components(size) => size,
    };
    let row_size: u64 = obs_shape.iter().skip(1).product();
    if obs_shape.is_empty() || row_size != size as u64 {
        return Err(fault(
            "obs",
            format!("shape {obs_shape:?}: expected {size} number(s) per observation"),
        ));
    }
    if acts_shape.len() != 1 || rews_shape != acts_shape {
        return Err(fault(
            "rews",
            format!(
                "shape {rews_shape:?} beside acts {acts_shape:?}: expected one reward per action"
            ),
        ));
    }
    let lengths = lengths(&indices, acts.len(), terminal.len())?;
    if obs.len() / size != acts.len() + terminal.len() {
        return Err(fault(
            "obs",
            format!(
                "{} rows for {} actions in {} trajectories: expected one more row per trajectory than actions",
                obs.len() / size,
                acts.len(),
                terminal.len()
            ),
        ));
    }
    let mut trajectories = Vec::with_capacity(lengths.len());
    let (mut step, mut row) = (0, 0);
    for (length, &ends_terminal) in lengths.into_iter().zip(&terminal) {
        let rows = (row..row + length + 1)
            .map(|r| {
                obs[r * size..(r + 1) * size]
                    .iter()
                    .map(|&v| v as f32)
                    .collect()
            })
            .collect();
        let acts = acts[step..step + length]
            .iter()
            .map(|&a| action(a))
            .collect::<Result<_, _>>()?;
        trajectories.push(Trajectory {
            obs: rows,
            acts,
            rews: rews[step..step + length].to_vec(),
            terminal: ends_terminal != 0.0,
        });
        step += length;
        row += length + 1;
    }
    Ok(trajectories)
}

/// The lengths of the trajectories `indices` splits `steps` actions into: `trajectories - 1`
/// split points (as imitation writes them), or `trajectories` running totals ending at `steps`.
fn lengths(indices: &[f64], steps: usize, trajectories: usize) -> Result<Vec<usize>, NpzError> {
    let mut ends: Vec<usize> = indices.iter().map(|&i| i as usize).collect();
    if ends.len() + 1 == trajectories {
        ends.push(steps);
    }
    if ends.len() != trajectories
        || ends.last() != Some(&steps)
        || ends.windows(2).any(|w| w[0] >= w[1])
        || ends.first() == Some(&0)
    {
        return Err(fault(
            "indices",
            format!(
                "{indices:?} does not split {steps} actions into {trajectories} trajectories (one per terminal flag) of at least one action each"
            ),
        ));
    }
    Ok(ends
        .iter()
        .scan(0, |start, &end| {
            let length = end - *start;
            *start = end;
            Some(length)
        })
        .collect())
}

fn action(value: f64) -> Result<usize, NpzError> {
    if value < 0.0 || value.fract() != 0.0 {
        return Err(fault(
            "acts",
            format!("{value} is not an action (a whole number from 0)"),
        ));
    }
    Ok(value as usize)
}

/// The shape and the values of a numeric .npy file, whatever its numeric type.
fn numbers(name: &str, content: &[u8]) -> Result<(Vec<u64>, Vec<f64>), NpzError> {
    let npy = NpyFile::new(content).map_err(|e| fault(name, e))?;
    let shape = npy.shape().to_vec();
    let DType::Plain(type_str) = npy.dtype() else {
        return Err(fault(
            name,
            format!("dtype {} is not a number", npy.dtype().descr()),
        ));
    };
    let failed = |e: std::io::Error| fault(name, e);
    let values: Vec<f64> = match (type_str.type_char(), type_str.size_field()) {
        (TypeChar::Float, 4) => npy
            .into_vec::<f32>()
            .map_err(failed)?
            .into_iter()
            .map(f64::from)
            .collect(),
        (TypeChar::Float, 8) => npy.into_vec::<f64>().map_err(failed)?,
        (TypeChar::Int, 1) => npy
            .into_vec::<i8>()
            .map_err(failed)?
            .into_iter()
            .map(f64::from)
            .collect(),
        (TypeChar::Int, 2) => npy
            .into_vec::<i16>()
            .map_err(failed)?
            .into_iter()
            .map(f64::from)
            .collect(),
        (TypeChar::Int, 4) => npy
            .into_vec::<i32>()
            .map_err(failed)?
            .into_iter()
            .map(f64::from)
            .collect(),
        (TypeChar::Int, 8) => npy
            .into_vec::<i64>()
            .map_err(failed)?
            .into_iter()
            .map(|v| v as f64)
            .collect(),
        (TypeChar::Uint, 1) => npy
            .into_vec::<u8>()
            .map_err(failed)?
            .into_iter()
            .map(f64::from)
            .collect(),
        (TypeChar::Uint, 2) => npy
            .into_vec::<u16>()
            .map_err(failed)?
            .into_iter()
            .map(f64::from)
            .collect(),
        (TypeChar::Uint, 4) => npy
            .into_vec::<u32>()
            .map_err(failed)?
            .into_iter()
            .map(f64::from)
            .collect(),
        (TypeChar::Uint, 8) => npy
            .into_vec::<u64>()
            .map_err(failed)?
            .into_iter()
            .map(|v| v as f64)
            .collect(),
        (TypeChar::Bool, 1) => npy
            .into_vec::<bool>()
            .map_err(failed)?
            .into_iter()
            .map(|b| f64::from(u8::from(b)))
            .collect(),
        _ => {
            return Err(fault(
                name,
                format!("dtype {type_str} is not a number policylab reads"),
            ));
        }
    };
    Ok((shape, values))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn gridworld_trajectories() -> Vec<Trajectory> {
        vec![
            Trajectory {
                obs: vec![vec![0.0], vec![1.0], vec![2.0]],
                acts: vec![1, 1],
                rews: vec![0.0, 1.0],
                terminal: true,
            },
            Trajectory {
                obs: vec![vec![3.0], vec![3.0]],
                acts: vec![0],
                rews: vec![-0.5],
                terminal: false,
            },
        ]
    }

    #[test]
    fn what_is_written_reads_back_the_same_on_either_observation_kind() {
        let grid = gridworld_trajectories();
        let bytes = write(&grid, Observations::StateIndex).unwrap();
        assert_eq!(read(&bytes, Observations::StateIndex).unwrap(), grid);
        let cartpole = vec![Trajectory {
            obs: vec![vec![0.01, -0.2, 0.03, 0.4], vec![0.02, 0.1, 0.02, -0.1]],
            acts: vec![1],
            rews: vec![1.0],
            terminal: false,
        }];
        let bytes = write(&cartpole, Observations::Components(4)).unwrap();
        assert_eq!(read(&bytes, Observations::Components(4)).unwrap(), cartpole);
        // A gridworld's file is not a CartPole one.
        let wrong = read(
            &write(&grid, Observations::StateIndex).unwrap(),
            Observations::Components(4),
        );
        assert_eq!(wrong.unwrap_err().array, "obs");
    }

    /// An npz of the given arrays, each (name, shape, values) as int64.
    fn npz_of(arrays: &[(&str, &[u64], &[i64])]) -> Vec<u8> {
        archive(
            arrays
                .iter()
                .map(|(name, shape, values)| (*name, npy(shape, values.iter().copied()).unwrap()))
                .collect(),
        )
        .unwrap()
    }

    #[test]
    fn a_file_that_does_not_fit_the_layout_is_refused_naming_the_array() {
        let obs: &[i64] = &[0, 1, 2, 3, 3];
        let good = [
            ("obs", &[5_u64][..], obs),
            ("acts", &[3][..], &[1, 1, 0][..]),
            ("rews", &[3][..], &[0, 1, 0][..]),
            ("terminal", &[2][..], &[1, 0][..]),
            ("indices", &[1][..], &[2][..]),
        ];
        assert_eq!(
            read(&npz_of(&good), Observations::StateIndex)
                .unwrap()
                .len(),
            2
        );
        let refused = |arrays: &[(&str, &[u64], &[i64])]| {
            read(&npz_of(arrays), Observations::StateIndex)
                .unwrap_err()
                .array
        };
        assert_eq!(refused(&good[..2]), "rews");
        let mut split_wrong = good;
        split_wrong[4] = ("indices", &[1][..], &[3][..]);
        assert_eq!(refused(&split_wrong), "indices");
        let mut negative = good;
        negative[1] = ("acts", &[3][..], &[1, -1, 0][..]);
        assert_eq!(refused(&negative), "acts");
        let mut short = good;
        short[0] = ("obs", &[4][..], &[0, 1, 2, 3][..]);
        assert_eq!(refused(&short), "obs");
        assert_eq!(
            read(b"{\"trajectories\": []}", Observations::StateIndex)
                .unwrap_err()
                .array,
            "npz"
        );
    }
}
