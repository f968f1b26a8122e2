//! The bookkeeping of the open boundaries (issue #6): after each step the inflow buffer
//! spawns its due layers and the outflow plane deletes what crossed it, and the water squeezed
//! out of a closing gap (isph::contact::SQUEEZE_GAP) is deleted too; the counters and the
//! distance the buffer travelled since its last layer are part of the state (and of the
//! checkpoint), so a resumed run makes the same particles with the same ids.
//!
//! Volumes: a particle carries the water volume m/ρ₀ = d₀^D, its mass (`Params::mass`, the
//! mass every SPH sum uses) over the water's density; the volume in, out and stored are the
//! particle counts times that volume.

use crate::isph::{Params, State};
use crate::particles::{retain, WATER};

#[derive(Debug, Clone, Default, PartialEq)]
pub struct Flow {
    /// Distance the inflow buffer moved since its last layer [m], in [0, d₀).
    pub travelled: f64,
    /// Particles the buffer made and the outflow deleted since t = 0.
    pub created: u64,
    pub deleted: u64,
    /// Water particles deleted from gaps too narrow for them since t = 0.
    pub squeezed: u64,
    /// The id of the next particle made: one past the largest id of the run.
    pub next_id: u32,
}

impl Flow {
    /// A run's counters at its start, new ids after the largest of `ids`.
    pub fn start(ids: &[u32]) -> Self {
        Flow {
            next_id: ids.iter().max().map_or(0, |m| m + 1),
            ..Flow::default()
        }
    }
}

/// The water volume one particle carries, m/ρ₀ (= d₀^D).
pub fn particle_volume<const D: usize>(par: &Params<D>) -> f64 {
    par.mass / par.rho0
}

/// Spawn the layers due after a step of `dt`, delete what crossed the outflow plane and the
/// water the step squeezed (`State::squeezed`). Costs nothing for a case without inflow,
/// outflow and closing gaps.
pub fn exchange<const D: usize>(par: &Params<D>, st: &mut State<D>, dt: f64) {
    if let Some(buffer) = &par.inflow {
        let step = buffer.velocity[0] * dt;
        for x in buffer.due_layers(&mut st.flow.travelled, step, par.d0) {
            let p = buffer.hydrostatic(&x);
            st.fluid
                .spawn(st.flow.next_id, x, buffer.velocity, p, par.rho_ref);
            st.nu_t.push(0.0);
            st.flow.next_id += 1;
            st.flow.created += 1;
        }
    }
    let squeezed = std::mem::take(&mut st.squeezed);
    if par.outflow.is_none() && squeezed.is_empty() {
        return;
    }
    let mut keep = match par.outflow {
        Some(plane) => super::outflow::keep(&st.fluid.pos, &st.fluid.body, plane),
        None => vec![true; st.fluid.len()],
    };
    let all = st.fluid.len();
    let past_outflow = keep.iter().filter(|&&k| !k).count();
    for &i in &squeezed {
        keep[i as usize] = false;
    }
    st.fluid.retain(&keep);
    retain(&mut st.nu_t, &keep);
    st.flow.deleted += past_outflow as u64;
    st.flow.squeezed += (all - past_outflow - st.fluid.len()) as u64;
}

/// The row of flow.csv at the state's time (water only, not PMS bodies): t, fluid, created,
/// deleted, squeezed, volume_in, volume_out, volume_squeezed, stored_volume.
pub fn row<const D: usize>(par: &Params<D>, st: &State<D>) -> Vec<f64> {
    let v = particle_volume(par);
    let f = &st.flow;
    let n = st.fluid.body.iter().filter(|&&b| b == WATER).count() as f64;
    vec![
        st.time,
        n,
        f.created as f64,
        f.deleted as f64,
        f.squeezed as f64,
        f.created as f64 * v,
        f.deleted as f64 * v,
        f.squeezed as f64 * v,
        n * v,
    ]
}

/// flow.csv's columns (see [`row`]).
pub const COLUMNS: [&str; 9] = [
    "t",
    "fluid",
    "created",
    "deleted",
    "squeezed",
    "volume_in",
    "volume_out",
    "volume_squeezed",
    "stored_volume",
];
