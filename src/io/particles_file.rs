//! The particle file the voxelize stage writes (`particles.bin`), versioned binary,
//! little-endian:
//!
//! | bytes | content |
//! |---|---|
//! | 8 | magic `WSHPART\0` |
//! | 4 | format version (u32, [`VERSION`]) |
//! | 4 | dimension D (u32) |
//! | 8 + 8 | fluid count nf, wall count nw (u64) |
//! | nf·D·8 ×2, nf·8 | fluid positions, velocities, densities (f64) |
//! | nw·D·8 ×2, nw·8 | wall positions, unit normals into the fluid, distances (f64) |
//! | nw·2, nw·4, nw | wall solid index (u16), side tag (u32), ghost flag (u8, 0 or 1) |
//! | ng·D·8, ng·5·8 | each ghost's face tangent, extent and far face (f64; voxelize::ghost), ng ghosts |
//! | 8 | FNV-1a 64 checksum of everything before it |
//!
//! Markers are not stored: x_v = x_w + 2 d n̂ is recomputed from the stored fields.

use super::atomic::{write_atomic, IoError};
use crate::particles::{FluidSet, WallSet};
use crate::stages::fnv1a;
use crate::Vector;
use std::path::Path;

pub const MAGIC: &[u8; 8] = b"WSHPART\0";
/// 2: the ghost flags (voxelize::ghost).
pub const VERSION: u32 = 2;

fn put_vectors<const D: usize>(out: &mut Vec<u8>, v: &[Vector<D>]) {
    for x in v {
        for c in x.iter() {
            out.extend_from_slice(&c.to_le_bytes());
        }
    }
}

fn put_scalars(out: &mut Vec<u8>, v: &[f64]) {
    v.iter()
        .for_each(|x| out.extend_from_slice(&x.to_le_bytes()));
}

/// The file's bytes.
pub fn encode<const D: usize>(fluid: &FluidSet<D>, walls: &WallSet<D>) -> Vec<u8> {
    let mut out = Vec::new();
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&VERSION.to_le_bytes());
    out.extend_from_slice(&(D as u32).to_le_bytes());
    out.extend_from_slice(&(fluid.len() as u64).to_le_bytes());
    out.extend_from_slice(&(walls.len() as u64).to_le_bytes());
    put_vectors(&mut out, &fluid.pos);
    put_vectors(&mut out, &fluid.vel);
    put_scalars(&mut out, &fluid.rho);
    put_vectors(&mut out, &walls.pos);
    put_vectors(&mut out, &walls.normal);
    put_scalars(&mut out, &walls.dist);
    walls
        .solid
        .iter()
        .for_each(|s| out.extend_from_slice(&s.to_le_bytes()));
    walls
        .side
        .iter()
        .for_each(|s| out.extend_from_slice(&s.to_le_bytes()));
    out.extend(walls.ghost.iter().map(|&g| u8::from(g)));
    let ghosts: Vec<usize> = (0..walls.len()).filter(|&w| walls.ghost[w]).collect();
    let tangents: Vec<Vector<D>> = ghosts.iter().map(|&w| walls.tangent[w]).collect();
    put_vectors(&mut out, &tangents);
    let reach: Vec<f64> = ghosts
        .iter()
        .flat_map(|&w| walls.reach[w].into_iter().chain([walls.far[w]]))
        .collect();
    put_scalars(&mut out, &reach);
    let sum = fnv1a(&out);
    out.extend_from_slice(&sum.to_le_bytes());
    out
}

pub fn write<const D: usize>(
    path: &Path,
    fluid: &FluidSet<D>,
    walls: &WallSet<D>,
) -> Result<(), IoError> {
    write_atomic(path, &encode(fluid, walls))
}

/// A cursor over the bytes that reports a short file instead of panicking.
struct Reader<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl Reader<'_> {
    fn take(&mut self, n: usize) -> Result<&[u8], String> {
        let end = self
            .at
            .checked_add(n)
            .filter(|&e| e <= self.bytes.len())
            .ok_or_else(|| {
                format!(
                    "truncated: needs more than {} bytes, has {}",
                    self.at,
                    self.bytes.len()
                )
            })?;
        let s = &self.bytes[self.at..end];
        self.at = end;
        Ok(s)
    }
    fn u32(&mut self) -> Result<u32, String> {
        Ok(u32::from_le_bytes(
            self.take(4)?.try_into().expect("4 bytes"),
        ))
    }
    fn u64(&mut self) -> Result<u64, String> {
        Ok(u64::from_le_bytes(
            self.take(8)?.try_into().expect("8 bytes"),
        ))
    }
    fn f64s(&mut self, n: usize) -> Result<Vec<f64>, String> {
        let b = self.take(n.checked_mul(8).ok_or("count overflows")?)?;
        Ok(b.chunks_exact(8)
            .map(|c| f64::from_le_bytes(c.try_into().expect("8 bytes")))
            .collect())
    }
    fn vectors<const D: usize>(&mut self, n: usize) -> Result<Vec<Vector<D>>, String> {
        let v = self.f64s(n.checked_mul(D).ok_or("count overflows")?)?;
        Ok(v.chunks_exact(D)
            .map(Vector::<D>::from_column_slice)
            .collect())
    }
}

/// Reads a particle file written by [`write`] for dimension D.
pub fn read<const D: usize>(path: &Path) -> Result<(FluidSet<D>, WallSet<D>), IoError> {
    let bytes = std::fs::read(path).map_err(|e| IoError::Parse {
        path: path.to_path_buf(),
        message: format!("cannot read: {e}"),
    })?;
    decode(&bytes).map_err(|message| IoError::Parse {
        path: path.to_path_buf(),
        message,
    })
}

pub fn decode<const D: usize>(bytes: &[u8]) -> Result<(FluidSet<D>, WallSet<D>), String> {
    if bytes.len() < 40 || &bytes[..8] != MAGIC {
        return Err("not a washout particle file (magic WSHPART missing)".into());
    }
    let (body, tail) = bytes.split_at(bytes.len() - 8);
    let stored = u64::from_le_bytes(tail.try_into().expect("8 bytes"));
    if fnv1a(body) != stored {
        return Err("checksum mismatch: the file is corrupt; run the voxelize stage again".into());
    }
    let mut r = Reader { bytes: body, at: 8 };
    let version = r.u32()?;
    if version != VERSION {
        return Err(format!(
            "format version {version}, this program reads version {VERSION}"
        ));
    }
    let dim = r.u32()?;
    if dim as usize != D {
        return Err(format!("a {dim}D particle file, expected {D}D"));
    }
    let nf = usize::try_from(r.u64()?).map_err(|_| "fluid count too large")?;
    let nw = usize::try_from(r.u64()?).map_err(|_| "wall count too large")?;
    let mut fluid = FluidSet::<D>::default();
    let (pos, vel, rho) = (r.vectors::<D>(nf)?, r.vectors::<D>(nf)?, r.f64s(nf)?);
    for i in 0..nf {
        fluid.push(pos[i], vel[i], rho[i]);
    }
    let (pos, normal, dist) = (r.vectors::<D>(nw)?, r.vectors::<D>(nw)?, r.f64s(nw)?);
    let solid: Vec<u16> = r
        .take(nw * 2)?
        .chunks_exact(2)
        .map(|c| u16::from_le_bytes([c[0], c[1]]))
        .collect();
    let side: Vec<u32> = r
        .take(nw.checked_mul(4).ok_or("count overflows")?)?
        .chunks_exact(4)
        .map(|c| u32::from_le_bytes(c.try_into().expect("4 bytes")))
        .collect();
    let ghost = r.take(nw)?.to_vec();
    if let Some(w) = ghost.iter().position(|&g| g > 1) {
        return Err(format!(
            "wall particle {w}: ghost flag {}, expected 0 or 1",
            ghost[w]
        ));
    }
    let ng = ghost.iter().filter(|&&g| g == 1).count();
    let tangents = r.vectors::<D>(ng)?;
    let reach = r.f64s(ng.checked_mul(5).ok_or("count overflows")?)?;
    let mut walls = WallSet::<D>::default();
    let mut g = 0;
    for w in 0..nw {
        walls.push_with_side(pos[w], normal[w], dist[w], solid[w], side[w]);
        if ghost[w] == 1 {
            let e = [0, 1, 2, 3].map(|k| reach[5 * g + k]);
            walls.set_ghost(w, tangents[g], e, reach[5 * g + 4]);
            g += 1;
        }
    }
    if r.at != body.len() {
        return Err(format!("{} bytes after the data", body.len() - r.at));
    }
    Ok((fluid, walls))
}
