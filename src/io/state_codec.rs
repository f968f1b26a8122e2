//! Bit-exact encoding of the simulation state, CSV tables and `.pvd` entries for checkpoints.
//! Every struct is taken apart by an exhaustive pattern (no `..`), so a field added to
//! `State`, `FluidSet` or `WallSet` is a compile error here until it is saved and restored.

use super::binary::{Reader, Writer};
use super::{CsvTable, PvdCollection};
use crate::isph::State;
use crate::particles::{FluidSet, WallSet};
use crate::rigid::{decode_rigid, encode_rigid};
use crate::scenario::flow::Flow;
use crate::Vector;

type Read<T> = Result<T, String>;

/// One vector, component by component (also used by `rigid::codec`).
pub(crate) fn vector<const D: usize>(w: &mut Writer, x: &Vector<D>) {
    x.iter().for_each(|c| w.f64(*c));
}

pub(crate) fn read_vector<const D: usize>(r: &mut Reader, what: &str) -> Read<Vector<D>> {
    let mut x = Vector::<D>::zeros();
    for c in x.iter_mut() {
        *c = r.f64(what)?;
    }
    Ok(x)
}

fn vectors<const D: usize>(w: &mut Writer, v: &[Vector<D>]) {
    w.seq(v, vector);
}

fn read_vectors<const D: usize>(r: &mut Reader, what: &str) -> Read<Vec<Vector<D>>> {
    r.seq(8 * D, what, |r| read_vector(r, what))
}

fn reals(w: &mut Writer, v: &[f64]) {
    w.seq(v, |w, x| w.f64(*x));
}

fn read_reals(r: &mut Reader, what: &str) -> Read<Vec<f64>> {
    r.seq(8, what, |r| r.f64(what))
}

fn flags(w: &mut Writer, v: &[bool]) {
    w.seq(v, |w, x| w.bool(*x));
}

fn read_flags(r: &mut Reader, what: &str) -> Read<Vec<bool>> {
    r.seq(1, what, |r| r.bool(what))
}

fn encode_fluid<const D: usize>(w: &mut Writer, f: &FluidSet<D>) {
    let FluidSet {
        id,
        pos,
        vel,
        p,
        rho,
        free_surface,
        body,
    } = f;
    w.seq(id, |w, x| w.u32(*x));
    vectors(w, pos);
    vectors(w, vel);
    reals(w, p);
    reals(w, rho);
    flags(w, free_surface);
    w.seq(body, |w, x| w.u32(*x as u32));
}

fn decode_fluid<const D: usize>(r: &mut Reader) -> Read<FluidSet<D>> {
    let f = FluidSet {
        id: r.seq(4, "fluid ids", |r| r.u32("fluid id"))?,
        pos: read_vectors(r, "fluid positions")?,
        vel: read_vectors(r, "fluid velocities")?,
        p: read_reals(r, "fluid pressures")?,
        rho: read_reals(r, "fluid densities")?,
        free_surface: read_flags(r, "free-surface flags")?,
        body: r.seq(4, "fluid body tags", |r| {
            let b = r.u32("fluid body tag")?;
            u16::try_from(b).map_err(|_| format!("fluid body tag {b} exceeds {}", u16::MAX))
        })?,
    };
    let n = f.id.len();
    let lens = [
        f.pos.len(),
        f.vel.len(),
        f.p.len(),
        f.rho.len(),
        f.free_surface.len(),
        f.body.len(),
    ];
    same_length("fluid", n, &lens)?;
    Ok(f)
}

fn encode_walls<const D: usize>(w: &mut Writer, s: &WallSet<D>) {
    let WallSet {
        pos,
        normal,
        dist,
        marker,
        wall_vel,
        wall_acc,
        vel_visc,
        vel_div,
        p,
        dry,
        solid,
        side,
        ghost,
        tangent,
        reach,
        far,
        f_marker,
    } = s;
    vectors(w, pos);
    vectors(w, normal);
    reals(w, dist);
    vectors(w, marker);
    vectors(w, wall_vel);
    vectors(w, wall_acc);
    vectors(w, vel_visc);
    vectors(w, vel_div);
    reals(w, p);
    flags(w, dry);
    w.seq(solid, |w, x| w.u32(*x as u32));
    w.seq(side, |w, x| w.u32(*x));
    flags(w, ghost);
    vectors(w, tangent);
    w.seq(reach, |w, e| e.iter().for_each(|x| w.f64(*x)));
    reals(w, far);
    vectors(w, f_marker);
}

fn decode_walls<const D: usize>(r: &mut Reader) -> Read<WallSet<D>> {
    let s = WallSet {
        pos: read_vectors(r, "wall positions")?,
        normal: read_vectors(r, "wall normals")?,
        dist: read_reals(r, "wall distances")?,
        marker: read_vectors(r, "markers")?,
        wall_vel: read_vectors(r, "wall velocities")?,
        wall_acc: read_vectors(r, "wall accelerations")?,
        vel_visc: read_vectors(r, "wall viscous velocities")?,
        vel_div: read_vectors(r, "wall divergence velocities")?,
        p: read_reals(r, "wall pressures")?,
        dry: read_flags(r, "dry flags")?,
        solid: r.seq(4, "solid indices", |r| {
            let k = r.u32("solid index")?;
            u16::try_from(k).map_err(|_| format!("solid index {k} exceeds {}", u16::MAX))
        })?,
        side: r.seq(4, "side tags", |r| r.u32("side tag"))?,
        ghost: read_flags(r, "ghost flags")?,
        tangent: read_vectors(r, "ghost tangents")?,
        reach: r.seq(32, "ghost extents", |r| {
            let mut e = [0.0; 4];
            for x in e.iter_mut() {
                *x = r.f64("ghost extent")?;
            }
            Ok(e)
        })?,
        far: read_reals(r, "ghost far faces")?,
        f_marker: read_vectors(r, "marker forces")?,
    };
    let lens = [
        s.normal.len(),
        s.dist.len(),
        s.marker.len(),
        s.wall_vel.len(),
        s.wall_acc.len(),
        s.vel_visc.len(),
        s.vel_div.len(),
        s.p.len(),
        s.dry.len(),
        s.solid.len(),
        s.side.len(),
        s.ghost.len(),
        s.tangent.len(),
        s.reach.len(),
        s.far.len(),
        s.f_marker.len(),
    ];
    same_length("wall", s.pos.len(), &lens)?;
    Ok(s)
}

fn same_length(set: &str, n: usize, lens: &[usize]) -> Read<()> {
    match lens.iter().find(|&&l| l != n) {
        Some(l) => Err(format!(
            "{set} fields of different lengths ({n} and {l} particles)"
        )),
        None => Ok(()),
    }
}

pub fn encode_state<const D: usize>(w: &mut Writer, s: &State<D>) {
    let State {
        fluid,
        walls,
        time,
        step,
        dt,
        f_max,
        nu_t,
        bodies,
        flow,
        pressure_accel: _,
        squeezed: _,
    } = s;
    encode_fluid(w, fluid);
    encode_walls(w, walls);
    w.f64(*time);
    w.u64(*step);
    w.f64(*dt);
    w.f64(*f_max);
    reals(w, nu_t);
    w.seq(bodies, encode_rigid);
    encode_flow(w, flow);
}

fn encode_flow(w: &mut Writer, f: &Flow) {
    let Flow {
        travelled,
        created,
        deleted,
        squeezed,
        next_id,
    } = f;
    w.f64(*travelled);
    w.u64(*created);
    w.u64(*deleted);
    w.u64(*squeezed);
    w.u32(*next_id);
}

fn decode_flow(r: &mut Reader) -> Read<Flow> {
    Ok(Flow {
        travelled: r.f64("inflow travelled distance")?,
        created: r.u64("created particle count")?,
        deleted: r.u64("deleted particle count")?,
        squeezed: r.u64("squeezed particle count")?,
        next_id: r.u32("next particle id")?,
    })
}

pub fn decode_state<const D: usize>(r: &mut Reader) -> Read<State<D>> {
    let s = State {
        fluid: decode_fluid(r)?,
        walls: decode_walls(r)?,
        time: r.f64("time")?,
        step: r.u64("step")?,
        dt: r.f64("time step")?,
        f_max: r.f64("force bound")?,
        nu_t: read_reals(r, "eddy viscosities")?,
        // A body takes at least its mass, inertia, pose, momenta and solver settings.
        bodies: r.seq(8 * 20, "rigid bodies", decode_rigid)?,
        flow: decode_flow(r)?,
        pressure_accel: Vec::new(),
        squeezed: Vec::new(),
    };
    same_length("fluid", s.fluid.len(), &[s.nu_t.len()])?;
    if let Some(&top) = s.fluid.id.iter().max() {
        if top >= s.flow.next_id {
            return Err(format!(
                "next particle id {} is not above the largest id {top}",
                s.flow.next_id
            ));
        }
    }
    Ok(s)
}

pub fn encode_table(w: &mut Writer, t: &CsvTable) {
    w.seq(t.header(), |w, h| w.str(h));
    w.seq(t.rows(), |w, row| reals(w, row));
}

/// A table whose header must be `expect` (the columns this run writes).
pub fn decode_table(r: &mut Reader, expect: &[String], what: &str) -> Read<CsvTable> {
    let header = r.seq(8, what, |r| r.str(what))?;
    if header != expect {
        return Err(format!(
            "{what} has columns {header:?}, this case writes {expect:?}"
        ));
    }
    let mut t = CsvTable::new(&header);
    for row in r.seq(8, what, |r| read_reals(r, what))? {
        if row.len() != header.len() {
            return Err(format!(
                "{what}: a row of {} values for {} columns",
                row.len(),
                header.len()
            ));
        }
        t.push_row(&row);
    }
    Ok(t)
}

pub fn encode_pvd(w: &mut Writer, p: &PvdCollection) {
    w.seq(&p.entries, |w, (t, f)| {
        w.f64(*t);
        w.str(f);
    });
}

pub fn decode_pvd(r: &mut Reader) -> Read<PvdCollection> {
    let entries = r.seq(16, "frame list", |r| {
        Ok((r.f64("frame time")?, r.str("frame file")?))
    })?;
    Ok(PvdCollection { entries })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::binary::testing::{every_truncation_fails, round_trip};

    /// A 2D body on a bearing, stepped once under a push so that its state is not a default.
    fn body() -> crate::rigid::RigidSystem<2> {
        use crate::rigid::{Inertia, RigidBody, RigidSystem, Support, Wrench};
        let b = RigidBody::new(3.0, Inertia::planar(0.5), Vector::<2>::new(0.2, 0.7));
        let bearing = Support::bearing("left", Vector::<2>::new(-0.1, -0.05), 0.65, 0.6);
        let mut s = RigidSystem::new(b, vec![bearing]);
        let push = Wrench::at(&Vector::<2>::new(0.0, 0.1), Vector::<2>::new(30.0, 5.0));
        s.step(&push, &Vector::<2>::new(0.0, -9.81), 1e-3);
        s
    }

    fn sample() -> State<2> {
        let mut fluid = FluidSet::<2>::default();
        let mut walls = WallSet::<2>::default();
        for i in 0..5 {
            let x = Vector::<2>::new(0.1 * i as f64, 1.0 / (i as f64 + 3.0));
            fluid.push(x, x * 2.0, 1000.0 + i as f64);
            walls.push(-x, Vector::<2>::new(0.0, 1.0), 0.01 * i as f64, i as u16);
            fluid.p[i] = (i as f64).sqrt();
            fluid.free_surface[i] = i % 2 == 0;
            fluid.body[i] = if i == 4 { 0 } else { crate::particles::WATER };
            walls.p[i] = -(i as f64) / 7.0;
            walls.dry[i] = i == 3;
            walls.f_marker[i] = x * 9.81;
            walls.vel_div[i] = x * 0.5;
            walls.vel_visc[i] = x * 0.25;
            walls.wall_vel[i] = x * 0.125;
            walls.wall_acc[i] = x * -0.0625;
            walls.side[i] = 3 * i as u32 + 1;
        }
        fluid.permute(&[4, 2, 0, 1, 3]);
        State {
            fluid,
            walls,
            time: 0.1 + 0.2,
            step: 77,
            dt: 1.0e-3 / 3.0,
            f_max: 9.81,
            nu_t: vec![1e-300, 0.0, -0.0, 2.0, 3.0],
            bodies: vec![body()],
            flow: Flow {
                travelled: 0.1 / 3.0,
                created: 12,
                deleted: 7,
                squeezed: 3,
                next_id: 5,
            },
            pressure_accel: Vec::new(),
            squeezed: Vec::new(),
        }
    }

    #[test]
    fn state_round_trip_is_bitwise() {
        round_trip(&sample(), encode_state, decode_state::<2>);
    }

    /// The layout is pinned to the format version: a change of the encoding (a field added to a
    /// set, say) fails here until `checkpoint::FORMAT_VERSION` is bumped and the pin updated, so
    /// that older checkpoints are refused by version instead of misread.
    #[test]
    fn layout_is_pinned_to_the_format_version() {
        let mut w = Writer::default();
        encode_state(&mut w, &sample());
        let pin = (
            crate::io::checkpoint::FORMAT_VERSION,
            w.bytes.len(),
            crate::io::binary::fnv1a(&w.bytes),
        );
        assert_eq!(
            pin,
            (8, 1958, 0x9755_8e25_aa28_ca52),
            "layout changed: bump FORMAT_VERSION and update this pin"
        );
    }

    #[test]
    fn every_truncation_is_an_error() {
        let mut w = Writer::default();
        encode_state(&mut w, &sample());
        every_truncation_fails(&w.bytes, decode_state::<2>);
    }

    #[test]
    fn tables_and_frames_round_trip() {
        let mut t = CsvTable::new(&["t", "fx"]);
        t.push_row(&[0.5, f64::NAN]);
        let mut p = PvdCollection::new();
        p.push(0.25, "fluid_000000.vtu");
        let mut w = Writer::default();
        encode_table(&mut w, &t);
        encode_pvd(&mut w, &p);
        let mut r = Reader::new(&w.bytes);
        let cols = ["t".to_string(), "fx".to_string()];
        let back = decode_table(&mut r, &cols, "forces").unwrap();
        assert_eq!(back.to_csv(), t.to_csv());
        assert_eq!(decode_pvd(&mut r).unwrap(), p);
        let mut r = Reader::new(&w.bytes);
        let err = decode_table(&mut r, &cols[..1], "forces").unwrap_err();
        assert!(err.contains("this case writes"), "{err}");
    }
}
