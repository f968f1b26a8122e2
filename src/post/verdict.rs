//! The wash-out verdict from a girder's force history (issue #7): a safety factor
//! resistance / action for each way the girder can leave its bearings, as a time series, its
//! minimum over time and the first time it drops below 1.
//!
//! Conventions (the simulate stage's, `forces.csv`): F_x horizontal with the flow along +x, so
//! the leeward edge is the girder's downstream (+x) edge; F_z vertical, positive up (lift,
//! buoyancy included, the girder's weight not); M_y about the body centre, positive when it
//! turns +z towards +x (the top downstream). Units: N and N·m, or per metre of span in 2D.
//!
//! - sliding: μ max(W − F_z, 0) + anchor capacity against |F_x|;
//! - uplift: W against F_z;
//! - overturning about the leeward edge: W a_W against M_y + h F_x + a F_z, where the body
//!   centre is a upstream of and h above the edge, and the weight acts a_W upstream of it.
//!
//! A factor is +∞ while its action is ≤ 0. The first time below 1 is the first zero of the
//! margin resistance − action, interpolated linearly between samples, so it is exact for a
//! force that is linear in time between samples.

use super::resample::check_series;
use super::{Peak, PostError};

/// The girder's supports and weight.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Supports {
    /// Bearing friction coefficient μ.
    pub friction: f64,
    /// Horizontal capacity of anchors and stoppers [N or N/m].
    pub anchor_capacity: f64,
    /// Dead load W [N or N/m].
    pub weight: f64,
    /// a_W: horizontal distance from the leeward edge to the weight's line of action [m].
    pub weight_arm: f64,
    /// a: horizontal distance from the leeward edge to the body centre (upstream) [m].
    pub centre_arm: f64,
    /// h: height of the body centre above the leeward edge [m].
    pub centre_height: f64,
}

/// The force history the verdict is taken on (e.g. the filtered one).
#[derive(Debug, Clone, Copy)]
pub struct Loads<'a> {
    pub t: &'a [f64],
    pub fx: &'a [f64],
    pub fz: &'a [f64],
    /// M_y about the body centre, if the force table has it (else taken as 0).
    pub my: Option<&'a [f64]>,
}

/// The ways a girder leaves its bearings.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    Sliding,
    Uplift,
    Overturning,
}

impl Mode {
    pub const ALL: [Mode; 3] = [Mode::Sliding, Mode::Uplift, Mode::Overturning];

    pub fn name(self) -> &'static str {
        match self {
            Mode::Sliding => "sliding",
            Mode::Uplift => "uplift",
            Mode::Overturning => "overturning",
        }
    }
}

/// One mode's verdict.
#[derive(Debug, Clone, PartialEq)]
pub struct ModeVerdict {
    pub mode: Mode,
    /// Resistance / action at each sample (+∞ where the action is ≤ 0).
    pub safety: Vec<f64>,
    /// The smallest factor and its time (the earliest on ties).
    pub min: Peak,
    /// The first time the factor drops below 1, if it does.
    pub first_below_one: Option<f64>,
}

impl ModeVerdict {
    pub fn fails(&self) -> bool {
        self.first_below_one.is_some()
    }
}

/// Resistance and action of `mode` at sample k.
fn resistance_action(s: &Supports, l: &Loads, mode: Mode, k: usize) -> (f64, f64) {
    let (fx, fz) = (l.fx[k], l.fz[k]);
    match mode {
        Mode::Sliding => (
            s.friction * (s.weight - fz).max(0.0) + s.anchor_capacity,
            fx.abs(),
        ),
        Mode::Uplift => (s.weight, fz),
        Mode::Overturning => {
            let my = l.my.map_or(0.0, |m| m[k]);
            (
                s.weight * s.weight_arm,
                my + s.centre_height * fx + s.centre_arm * fz,
            )
        }
    }
}

/// The first zero of a margin going from ≥ 0 to < 0, linearly interpolated.
fn first_negative(t: &[f64], margin: &[f64]) -> Option<f64> {
    if margin[0] < 0.0 {
        return Some(t[0]);
    }
    (1..t.len()).find(|&i| margin[i] < 0.0).map(|i| {
        let (a, b) = (margin[i - 1], margin[i]);
        t[i - 1] + a / (a - b) * (t[i] - t[i - 1])
    })
}

fn mode_verdict(s: &Supports, l: &Loads, mode: Mode) -> ModeVerdict {
    let (safety, margin): (Vec<f64>, Vec<f64>) = (0..l.t.len())
        .map(|k| {
            let (r, a) = resistance_action(s, l, mode, k);
            (if a > 0.0 { r / a } else { f64::INFINITY }, r - a)
        })
        .unzip();
    let mut min = Peak {
        value: safety[0],
        time: l.t[0],
    };
    for (&value, &time) in safety.iter().zip(l.t) {
        if value < min.value {
            min = Peak { value, time };
        }
    }
    ModeVerdict {
        mode,
        safety,
        min,
        first_below_one: first_negative(l.t, &margin),
    }
}

/// The verdict of every mode, in the order of [`Mode::ALL`].
pub fn verdict(supports: &Supports, loads: &Loads) -> Result<Vec<ModeVerdict>, PostError> {
    check_series(loads.t, loads.fx)?;
    check_series(loads.t, loads.fz)?;
    if let Some(my) = loads.my {
        check_series(loads.t, my)?;
    }
    Ok(Mode::ALL
        .iter()
        .map(|&m| mode_verdict(supports, loads, m))
        .collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    const SUPPORTS: Supports = Supports {
        friction: 0.6,
        anchor_capacity: 150.0,
        weight: 1000.0,
        weight_arm: 0.1,
        centre_arm: 0.1,
        centre_height: 0.02,
    };

    /// A grid of 0.01 s steps over [0, 2] s (crossings fall between samples).
    fn grid() -> Vec<f64> {
        (0..=200).map(|k| k as f64 * 0.01).collect()
    }

    fn loads<'a>(t: &'a [f64], fx: &'a [f64], fz: &'a [f64], my: Option<&'a [f64]>) -> Loads<'a> {
        Loads { t, fx, fz, my }
    }

    fn get(v: &[ModeVerdict], mode: Mode) -> &ModeVerdict {
        v.iter().find(|m| m.mode == mode).unwrap()
    }

    #[test]
    fn sliding_flips_where_a_ramp_crosses_the_resistance() {
        // F_x = 517 t, no lift: resistance μW + anchor = 750 N, crossed at 750/517 = 1.4507 s.
        let t = grid();
        let fx: Vec<f64> = t.iter().map(|&s| 517.0 * s).collect();
        let fz = vec![0.0; t.len()];
        let l = loads(&t, &fx, &fz, None);
        let v = verdict(&SUPPORTS, &l).unwrap();
        let s = get(&v, Mode::Sliding);
        let exact = 750.0 / 517.0;
        let got = s.first_below_one.unwrap();
        eprintln!("verdict: sliding ramp crosses at {got:.15} s, exact {exact:.15} s");
        assert!((got - exact).abs() < 1e-12, "{got} vs {exact}");
        assert!(s.safety[0].is_infinite());
        // Just before the crossing sample the factor is ≥ 1, just after < 1.
        let k = (exact / 0.01) as usize;
        assert!(s.safety[k] >= 1.0 && s.safety[k + 1] < 1.0);
        assert_eq!(s.min.time, 2.0);
        assert!((s.min.value - 750.0 / 1034.0).abs() < 1e-12);
        // No lift: uplift never fails; overturning 100 N·m against 0.02 F_x ≤ 20.7 N·m.
        assert!(!get(&v, Mode::Uplift).fails());
        assert!(!get(&v, Mode::Overturning).fails());
        // A resistance the ramp never reaches: no flip.
        let strong = Supports {
            anchor_capacity: 1e4,
            ..SUPPORTS
        };
        assert!(!get(&verdict(&strong, &l).unwrap(), Mode::Sliding).fails());
    }

    #[test]
    fn lift_reduces_the_sliding_resistance_and_lifts_off() {
        // F_x = 400 N steady, F_z = 300 t: sliding resistance 0.6 (1000 − 300 t) + 150 reaches
        // 400 at t = (750 − 400)/(0.6 · 300) = 1.9444 s; uplift W = F_z at t = 3.333 s, beyond
        // the record; with F_z = 700 t it is at 1.42857 s.
        let t = grid();
        let fx = vec![400.0; t.len()];
        let fz: Vec<f64> = t.iter().map(|&s| 300.0 * s).collect();
        let l = loads(&t, &fx, &fz, None);
        let v = verdict(&SUPPORTS, &l).unwrap();
        let got = get(&v, Mode::Sliding).first_below_one.unwrap();
        assert!((got - 350.0 / 180.0).abs() < 1e-12, "{got}");
        assert!(!get(&v, Mode::Uplift).fails());
        let fz: Vec<f64> = t.iter().map(|&s| 700.0 * s).collect();
        let v = verdict(&SUPPORTS, &Loads { fz: &fz, ..l }).unwrap();
        let up = get(&v, Mode::Uplift);
        assert!((up.first_below_one.unwrap() - 1000.0 / 700.0).abs() < 1e-12);
        assert!((up.min.value - 1000.0 / 1400.0).abs() < 1e-12);
    }

    #[test]
    fn overturning_counts_the_moment_and_both_arms() {
        // Restoring W a_W = 100 N·m; action M_y + 0.02 F_x + 0.1 F_z with M_y = 40 t,
        // F_x = 1000 t, F_z = 100 t: 40 t + 20 t + 10 t = 70 t, crossing at 100/70 s.
        let t = grid();
        let ramp = |k: f64| t.iter().map(|&s| k * s).collect::<Vec<f64>>();
        let (fx, fz, my) = (ramp(1000.0), ramp(100.0), ramp(40.0));
        let l = loads(&t, &fx, &fz, Some(&my));
        let v = verdict(&SUPPORTS, &l).unwrap();
        let got = get(&v, Mode::Overturning).first_below_one.unwrap();
        assert!((got - 100.0 / 70.0).abs() < 1e-12, "{got}");
        // Starting below 1: the first sample's time.
        let fz = vec![2000.0; t.len()];
        let v = verdict(&SUPPORTS, &Loads { fz: &fz, ..l }).unwrap();
        assert_eq!(get(&v, Mode::Uplift).first_below_one, Some(0.0));
        // Inconsistent lengths are an error.
        assert!(verdict(&SUPPORTS, &Loads { fz: &fz[1..], ..l }).is_err());
    }
}
