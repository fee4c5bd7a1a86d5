//! The wheelset model of the paper, free of any FMI concern.
//!
//! Equation numbers refer to `hunting-damping-paper.txt` (the shared copy of the paper).

pub mod bogie;
pub mod carbody;
pub mod contact;
pub mod creep;
pub mod damper;
pub mod eigenvalues;
pub mod frame;
pub mod linear;
pub mod params;
pub mod vehicle;
pub mod wheelset;

pub use damper::DamperLaw;
pub use params::{Contact, CreepLaw, FrameMotion, InitialState, TrackInput, WheelsetParams};
pub use wheelset::{Outputs, Wheelset, STATE_LEN};

/// The unit row `e_k` of a Jacobian: the partial derivatives of a state (or input) by itself.
pub fn unit<const N: usize>(k: usize) -> [f64; N] {
    std::array::from_fn(|i| if i == k { 1.0 } else { 0.0 })
}

/// The sign function of the paper: zero at zero (unlike `f64::signum`).
pub fn sgn(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// Peaks of a sampled signal (local maxima of |s|), as (time, value): the envelope that the
/// models' tests hold against the rightmost eigenvalue.
#[cfg(test)]
pub(crate) fn peaks(samples: &[(f64, f64)]) -> Vec<(f64, f64)> {
    samples
        .windows(3)
        .filter(|w| w[1].1.abs() > w[0].1.abs() && w[1].1.abs() >= w[2].1.abs())
        .map(|w| (w[1].0, w[1].1.abs()))
        .collect()
}
