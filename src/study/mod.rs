//! `washout study`: a case over a ladder of particle spacings, or over the values of one
//! parameter (a sweep; issue #8). The arithmetic lives here — the ladder, the sweep's values,
//! grid convergence (gci), power-law fits (power_law) and the recommendation — with the study's
//! points (plan) and the command that runs them (run); the files it writes are `stages::study`.

pub mod gci;
pub mod ladder;
pub mod plan;
pub mod power_law;
pub mod recommend;
pub mod run;
pub mod sweep;
