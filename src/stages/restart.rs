//! Checkpoints of the simulate stage: what goes in (state, tables, counters), when a resumed
//! run may use one, and the roll-back of outputs written after it.

use super::outputs::{frame_index, Outputs};
use crate::config::model::Case;
use crate::io::binary::{Reader, Writer};
use crate::io::checkpoint::{self, CheckpointError, Header, Problem};
use crate::io::state_codec::{decode_state, encode_state};
use crate::io::IoError;
use crate::isph::State;
use std::path::{Path, PathBuf};

/// Flush the outputs, then write a checkpoint of `state` and `out` (previous one kept).
pub fn save<const D: usize>(
    dir: &Path,
    header: &Header,
    state: &State<D>,
    out: &Outputs,
) -> Result<(), IoError> {
    out.flush(dir)?;
    let mut w = Writer::default();
    encode_state(&mut w, state);
    out.encode(&mut w);
    checkpoint::save(dir, header, &w.bytes)
}

/// A checkpoint read back, and what was skipped to find it.
pub struct Restored<const D: usize> {
    pub state: State<D>,
    pub outputs: Outputs,
    pub path: PathBuf,
    /// Newer checkpoints that could not be used, with why.
    pub skipped: Vec<CheckpointError>,
}

/// The state and outputs of a checkpoint payload.
pub(crate) fn decode<const D: usize>(
    payload: &[u8],
    case: &Case,
) -> Result<(State<D>, Outputs), String> {
    let mut r = Reader::new(payload);
    let state = decode_state::<D>(&mut r)?;
    let outputs = Outputs::decode(&mut r, case)?;
    r.finish("driver counters")?;
    let finite = |x: &crate::Vector<D>| x.iter().all(|c| c.is_finite());
    if !(state.dt > 0.0 && state.dt.is_finite() && state.time.is_finite()) {
        return Err(format!(
            "time {} and time step {} are not a running simulation's",
            state.time, state.dt
        ));
    }
    if let Some(i) = state.fluid.pos.iter().position(|x| !finite(x)) {
        return Err(format!("fluid particle {i} has a non-finite position"));
    }
    Ok((state, outputs))
}

/// The newest usable checkpoint of `dir` for the run `header`; `walls` is the number of wall
/// particles the case builds (a checkpoint with another count belongs to another geometry).
/// `Ok(None)` when there is no checkpoint at all; the error of the newest one when none is usable.
pub fn load<const D: usize>(
    dir: &Path,
    header: &Header,
    case: &Case,
    walls: usize,
) -> Result<Option<Restored<D>>, CheckpointError> {
    let mut skipped = Vec::new();
    for path in checkpoint::present(dir) {
        let got = checkpoint::load(&path, header).and_then(|payload| {
            let malformed = |m| CheckpointError {
                path: path.clone(),
                problem: Problem::Payload(m),
            };
            let (state, outputs) = decode::<D>(&payload, case).map_err(malformed)?;
            if state.walls.len() != walls {
                return Err(malformed(format!(
                    "{} wall particles, the case builds {walls}",
                    state.walls.len()
                )));
            }
            Ok((state, outputs))
        });
        match got {
            Ok((state, outputs)) => {
                return Ok(Some(Restored {
                    state,
                    outputs,
                    path,
                    skipped,
                }))
            }
            Err(e) => skipped.push(e),
        }
    }
    match skipped.into_iter().next() {
        Some(newest) => Err(newest),
        None => Ok(None),
    }
}

/// A temporary file of an atomic write that a killed run left behind (`io::atomic::temp_path`).
pub fn is_temporary(name: &str) -> bool {
    name.contains(".tmp-")
}

/// Remove the frames a run wrote after its checkpoint (`used`) and rewrite the tables and the
/// frame list as they were then. Fails if a frame the checkpoint lists is missing.
pub fn roll_back(dir: &Path, used: &Path, out: &Outputs) -> anyhow::Result<()> {
    for (_, name) in &out.pvd.entries {
        if !dir.join(name).is_file() {
            return Err(CheckpointError {
                path: used.to_path_buf(),
                problem: Problem::MissingFrame(dir.join(name).display().to_string()),
            }
            .into());
        }
    }
    let next = out.counters.frame;
    super::prepare(dir, |name| {
        frame_index(name).is_some_and(|k| k >= next) || is_temporary(name)
    })?;
    out.flush(dir)?;
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn case() -> Case {
        let text = include_str!("../../cases/hydrostatic_2d.yaml");
        crate::config::load_case_text(text, Path::new("hydrostatic_2d.yaml"), &[]).unwrap()
    }

    fn encode(state: &State<2>, out: &Outputs) -> Vec<u8> {
        let mut w = Writer::default();
        encode_state(&mut w, state);
        out.encode(&mut w);
        w.bytes
    }

    #[test]
    fn a_payload_that_is_no_running_simulation_is_refused() {
        let payload = include_bytes!(
            "../../tests/fuzz/corpus/checkpoint_payload/hydrostatic_2d_d0.2.payload"
        );
        let case = case();
        let (state, out) = decode::<2>(payload, &case).unwrap();
        assert!(!state.fluid.is_empty() && state.step > 0);
        assert_eq!(encode(&state, &out), payload);
        let mut bad = state.clone();
        bad.dt = f64::NAN;
        let err = decode::<2>(&encode(&bad, &out), &case).err().unwrap();
        assert!(err.contains("time step NaN"), "{err}");
        let mut bad = state.clone();
        bad.fluid.pos[3][1] = f64::INFINITY;
        let err = decode::<2>(&encode(&bad, &out), &case).err().unwrap();
        assert_eq!(err, "fluid particle 3 has a non-finite position");
        let mut more = encode(&state, &out);
        more.push(0);
        let err = decode::<2>(&more, &case).err().unwrap();
        assert!(err.contains("1 unexpected bytes"), "{err}");
    }
}
