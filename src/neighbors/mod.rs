//! Fixed-radius neighbour search with optional periodic axes.
//!
//! [`build`] bins the sources in a uniform grid of cells no smaller than the radius
//! ([`CellGrid`]) and, in parallel over queries, tests only the sources in the 3^D cells
//! around each query. The result is a CSR [`NeighborList`] with each row sorted, so it is
//! identical for any thread count. [`brute_force`] is the all-pairs reference.
//!
//! Complexity: building the grid costs O(M + C) for M sources and C cells when the cells fit
//! a dense array (C ≤ 8M + 1024), O(M log M) otherwise; a query costs O(3^D·ρ·h^D) distance
//! tests at number density ρ and cell side h ≈ radius, plus O(k log k) to sort its k
//! neighbours (and O(3^D log C) bisection in the sparse case). For uniformly filled domains a
//! full build is therefore linear in N + M; the brute force is O(N·M).

mod brute;
mod grid;
mod list;
mod periodic;

pub use brute::brute_force;
pub use grid::{cell_order, CellGrid};
pub use list::{build, build_with_grid, NeighborList};
pub use periodic::Periodicity;

#[cfg(test)]
mod tests;
