//! Physics tests of the rigid bodies and supports, without fluid. Each states why its
//! tolerance is what it is.

mod anchor;
mod drop;
mod dynamics;
mod friction;
mod girder;
mod overturning;
