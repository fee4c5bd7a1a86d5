//! The model and the FMU against independent references: hand-computed forces, the exact
//! solution of the linear cases (matrix exponential), the Routh-Hurwitz stability boundary,
//! the convergence of the limit cycle in the tolerance, and the energy balance.

/// The model under test (see `common`).
type Model = wheelset_hunting::fmus::wheelset::Values;
mod common;

use common::Fmu;
use nalgebra::{Matrix4, Vector4};
use wheelset_hunting::model::creep::creep_forces;
use wheelset_hunting::model::linear::{critical_speed, state_matrix};
use wheelset_hunting::model::{sgn, DamperLaw, WheelsetParams};

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs().max(1e-300)
}

#[test]
fn damper_law_matches_hand_computed_values() {
    let paper = DamperLaw::PAPER_DISPLACEMENT_DEPENDENT;
    // 500*0.05 + 6e8 * 0.002^1.1 * (1 + 1) * 0.05^2, worked out with a calculator.
    assert!(close(paper.force(0.002, 0.05), 3247.955060582125, 1e-12));
    // Moving towards the centre (x*xd < 0) with eps = 1: only the viscous part, 500*0.05.
    assert!(close(paper.force(-0.002, 0.05), 25.0, 1e-12));
    // The law is odd: F(-x, -xd) = -F(x, xd).
    assert!(close(paper.force(-0.002, -0.05), -3247.955060582125, 1e-12));
    assert_eq!(paper.force(0.004, 0.0), 0.0);
    assert_eq!(DamperLaw::linear(1e4).force(0.3, 0.2), 2000.0);
    // Power law of eq. (6), alpha = 0: a*|xd|^2*sgn(xd) = -1e5 * 0.01 at any stroke.
    let power = DamperLaw {
        c: 0.0,
        a: 1e5,
        alpha: 0.0,
        beta: 2.0,
        eps: 0.0,
    };
    assert!(close(power.force(0.3, -0.1), -1000.0, 1e-12));
    assert!(close(power.force(0.0, -0.1), -1000.0, 1e-12));
    // beta < 1 and eps = 0.5 towards the centre: 2e4 * (1 - 0.5) * 0.04^0.5 * (-1).
    let soft = DamperLaw {
        c: 0.0,
        a: 2e4,
        alpha: 0.0,
        beta: 0.5,
        eps: 0.5,
    };
    assert!(close(soft.force(0.01, -0.04), -2000.0, 1e-12));
    assert_eq!(DamperLaw::NONE.force(0.01, 1.0), 0.0);
    assert_eq!((sgn(0.0), sgn(-3.0), sgn(2.0)), (0.0, -1.0, 1.0));
    // Dissipative for every sign combination while |eps| <= 1.
    for (x, xd) in [(0.01, 0.1), (-0.01, 0.1), (0.01, -0.1), (-0.01, -0.1)] {
        assert!(paper.power(x, xd) >= 0.0 && soft.power(x, xd) >= 0.0);
    }
}

#[test]
fn creep_forces_match_hand_computed_values() {
    // chi*Q = 7.5e6 N; Ty = 7.5e6*(0.02/50 - 0.001); Tx = 7.5e6*((0.13/0.46)*0.003 + (0.75/50)*0.04).
    let f = creep_forces(
        100.0, 75e3, 0.13, 0.46, 0.75, 50.0, 0.003, 0.02, 0.001, 0.04,
    );
    assert!(close(f.ty, -4500.0, 1e-12), "{}", f.ty);
    assert!(close(f.tx, 10858.695652173912, 1e-12), "{}", f.tx);
}

fn linear_case(law: DamperLaw) -> WheelsetParams {
    WheelsetParams::default().with_dampers(law)
}

fn law_values(law: DamperLaw) -> Vec<(&'static str, f64)> {
    let mut values = vec![];
    for side in ["damper_x", "damper_y"] {
        for (field, value) in [
            ("c", law.c),
            ("a", law.a),
            ("alpha", law.alpha),
            ("beta", law.beta),
            ("eps", law.eps),
        ] {
            let name: &'static str = Box::leak(format!("{side}.{field}").into_boxed_str());
            values.push((name, value));
        }
    }
    values
}

/// The FMU against `exp(A t) x0` for the linear laws, over 5 s, at tolerance 1e-10.
#[test]
fn linear_cases_match_the_exact_solution() {
    for (law, v) in [
        (DamperLaw::NONE, 50.0),
        (DamperLaw::NONE, 70.0),
        (DamperLaw::linear(1e4), 60.0),
        (DamperLaw::linear(1e4), 83.33),
    ] {
        let params = linear_case(law);
        let a: Matrix4<f64> = state_matrix(&params, v);
        let x0 = Vector4::new(0.005, 0.0, 0.0, 0.0);
        let mut start = law_values(law);
        start.push(("v", v));
        let fmu = Fmu::started(1e-10, 5.0, &start);
        let h = 0.01;
        let mut worst: f64 = 0.0;
        let mut scale: f64 = 0.0;
        fmu.run(h, 500, |t, fmu| {
            let exact = (a * t).exp() * x0;
            let got = fmu.get_many(&["y", "yd", "psi", "psid"]);
            scale = scale.max(exact[0].abs());
            worst = worst.max((got[0] - exact[0]).abs() / scale);
            // The yaw too, relative to its own running scale of magnitude.
            assert!(
                (got[2] - exact[2]).abs() <= 1e-6 * exact[2].abs().max(1e-3 * scale),
                "psi at t = {t}: {} vs {}",
                got[2],
                exact[2]
            );
        });
        eprintln!("{law:?} v = {v}: max relative error of y {worst:e}");
        assert!(
            worst < 1e-6,
            "{law:?} at v = {v}: relative error of y {worst:e}"
        );
    }
}

/// Hurwitz determinant of the quartic characteristic polynomial of the linearised eq. (3):
/// `(m0 s^2 + d1 s + k1)(I0z s^2 + d2 s + k2) + (2 chi Q)^2 e lambda / r`. Positive iff
/// stable (with all coefficients positive). Written from the equations, not from the code.
fn hurwitz(p: &WheelsetParams, v: f64) -> f64 {
    let two_chi_q = 2.0 * p.chi * p.q;
    let d1 = two_chi_q / v + 2.0 * p.damper_y.c;
    let k1 = 2.0 * p.ky;
    let d2 = two_chi_q * p.e * p.e / v + 2.0 * p.b * p.b * p.damper_x.c;
    let k2 = 2.0 * p.b * p.b * p.kx;
    let a0 = p.m0 * p.i0z;
    let a1 = p.m0 * d2 + p.i0z * d1;
    let a2 = p.m0 * k2 + d1 * d2 + p.i0z * k1;
    let a3 = d1 * k2 + d2 * k1;
    let a4 = k1 * k2 + two_chi_q * two_chi_q * p.e * p.lambda / p.r;
    assert!([a0, a1, a2, a3, a4].iter().all(|&c| c > 0.0));
    a1 * a2 * a3 - a0 * a3 * a3 - a1 * a1 * a4
}

#[test]
fn linear_critical_speed_agrees_with_routh_hurwitz_bisection() {
    for law in [
        DamperLaw::NONE,
        DamperLaw::linear(1e4),
        DamperLaw::PAPER_DISPLACEMENT_DEPENDENT,
    ] {
        for chi in [50.0, 100.0, 200.0, 400.0] {
            let p = WheelsetParams {
                chi,
                ..WheelsetParams::default()
            }
            .with_dampers(law);
            let (mut lo, mut hi) = (1.0, 1000.0);
            assert!(hurwitz(&p, lo) > 0.0 && hurwitz(&p, hi) < 0.0);
            for _ in 0..200 {
                let mid = 0.5 * (lo + hi);
                if hurwitz(&p, mid) > 0.0 {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            let v = critical_speed(&p);
            eprintln!("chi = {chi} {law:?}: eigenvalues {v:.9} m/s, Hurwitz {lo:.9} m/s");
            assert!(close(v, lo, 1e-9), "{law:?} chi = {chi}: {v} vs {lo}");
            // And the FMU reports it.
            let mut start = law_values(law);
            start.push(("chi", chi));
            let fmu = Fmu::started(1e-8, 1.0, &start);
            assert_eq!(fmu.get("v_crit_linear"), v);
        }
    }
}

/// Steady amplitude (mean of the parabola-fitted maxima of y) and period (mean spacing of the
/// upward zero crossings) over [20 s, 30 s], sampled every 0.1 ms.
fn limit_cycle(tolerance: f64) -> (f64, f64) {
    let fmu = Fmu::started(tolerance, 30.0, &[]);
    let mut t_samples = vec![];
    let mut y = vec![];
    fmu.run(1e-4, 300_000, |t, fmu| {
        if t >= 20.0 {
            t_samples.push(t);
            y.push(fmu.get("y"));
        }
    });
    let mut peaks = vec![];
    let mut crossings = vec![];
    for k in 1..y.len() - 1 {
        if y[k] > y[k - 1] && y[k] >= y[k + 1] {
            // Vertex of the parabola through the three samples.
            let (a, b, c) = (y[k - 1], y[k], y[k + 1]);
            peaks.push(b + 0.125 * (a - c).powi(2) / (2.0 * b - a - c));
        }
        if y[k] < 0.0 && y[k + 1] >= 0.0 {
            let dt = t_samples[k + 1] - t_samples[k];
            crossings.push(t_samples[k] - y[k] * dt / (y[k + 1] - y[k]));
        }
    }
    let amplitude = peaks.iter().sum::<f64>() / peaks.len() as f64;
    let period = (crossings.last().unwrap() - crossings[0]) / (crossings.len() - 1) as f64;
    // A limit cycle, not a transient: the maxima agree among themselves.
    let spread = peaks
        .iter()
        .fold(0.0_f64, |m, p| m.max((p - amplitude).abs()));
    assert!(spread < 1e-6 * amplitude, "not steady: spread {spread:e}");
    (amplitude, period)
}

#[test]
fn limit_cycle_converges_in_the_tolerance() {
    let (a8, p8) = limit_cycle(1e-8);
    let (a11, p11) = limit_cycle(1e-11);
    eprintln!(
        "amplitude {a8:.12} / {a11:.12} m (rel {:.1e}), period {p8:.12} / {p11:.12} s (rel {:.1e})",
        (a8 - a11).abs() / a11,
        (p8 - p11).abs() / p11
    );
    assert!(a8 > 1e-3 && a8 < 5e-3, "amplitude {a8}");
    assert!(close(a8, a11, 1e-6), "amplitude {a8} vs {a11}");
    assert!(close(p8, p11, 1e-6), "period {p8} vs {p11}");
}

#[test]
fn dissipated_energy_equals_the_integral_of_damper_power() {
    let b = WheelsetParams::default().b;
    // A moving frame too, so that the strokes are relative.
    let fmu = Fmu::started(1e-10, 5.0, &[("frame_yd", 0.0)]);
    let h = 1e-4;
    let mut power = vec![];
    fmu.run(h, 50_000, |_, fmu| {
        let s = fmu.get_many(&["Fx", "Fy", "yd", "psid", "frame_yd", "frame_psid"]);
        power.push(2.0 * (s[1] * (s[2] - s[4]) + s[0] * b * (s[3] - s[5])));
    });
    let trapezoid: f64 = power.windows(2).map(|w| 0.5 * h * (w[0] + w[1])).sum();
    let e_diss = fmu.get("E_diss");
    eprintln!(
        "E_diss {e_diss} J, trapezoid {trapezoid} J, rel {:.1e}",
        (e_diss - trapezoid).abs() / trapezoid
    );
    assert!(e_diss > 100.0, "{e_diss}");
    assert!(close(e_diss, trapezoid, 1e-4), "{e_diss} vs {trapezoid}");
}

/// Exponents below one make the damper law's slope infinite at zero stroke or rate: the
/// integrator must still converge, by stopping at the switching points. (Such a damper acts
/// like a linear one of order alpha + beta = 1: strong enough, it stops the hunting.)
#[test]
fn non_smooth_damper_law_converges_in_the_tolerance() {
    let law = DamperLaw {
        c: 0.0,
        a: 1e6,
        alpha: 0.5,
        beta: 0.5,
        eps: 0.5,
    };
    let run = |tolerance| {
        let fmu = Fmu::started(tolerance, 2.0, &law_values(law));
        let mut early = vec![];
        fmu.run(1e-3, 2000, |t, fmu| {
            if (t - 0.1).abs() < 1e-9 {
                early = fmu.get_many(&["y", "psi"]);
            }
        });
        (early, fmu.get("E_diss"))
    };
    let (coarse, e_coarse) = run(1e-8);
    let (fine, e_fine) = run(1e-11);
    eprintln!(
        "alpha = beta = 0.5: y(0.1) {} / {}, E_diss(2) {e_coarse} / {e_fine}",
        coarse[0], fine[0]
    );
    assert!(fine[0].abs() > 1e-5, "still moving at t = 0.1 s: {fine:?}");
    assert!(
        (coarse[0] - fine[0]).abs() < 1e-6 * 5e-3,
        "{coarse:?} vs {fine:?}"
    );
    assert!(
        (coarse[1] - fine[1]).abs() < 1e-6 * 5e-3,
        "{coarse:?} vs {fine:?}"
    );
    assert!(close(e_coarse, e_fine, 1e-6), "{e_coarse} vs {e_fine}");
}

/// Absurd but accepted parameters (the fuzzer found one that made nalgebra's unbounded
/// Schur iteration loop forever): the critical speed comes back, finite, infinite or NaN.
#[test]
fn critical_speed_returns_for_extreme_parameters() {
    let extremes = [1e-300, 1e-30, 1e30, 1e300, f64::MAX];
    let base = WheelsetParams::default();
    for value in extremes {
        let variants = [
            WheelsetParams { m0: value, ..base },
            WheelsetParams { i0z: value, ..base },
            WheelsetParams { chi: value, ..base },
            WheelsetParams { q: value, ..base },
            WheelsetParams { kx: value, ..base },
            WheelsetParams { ky: value, ..base },
            WheelsetParams { r: value, ..base },
            WheelsetParams {
                lambda: value,
                ..base
            },
            WheelsetParams {
                chi: value,
                m0: 1.0 / value,
                ..base
            },
        ];
        for p in variants {
            let v = critical_speed(&p);
            assert!(v.is_nan() || v >= 0.0, "{v}");
        }
    }
}

/// The track input through the C API: moving the track and the frame sideways by `d` (and
/// the start position with them) is a rigid translation, so `y - d`, `psi` and every force
/// follow the run on the centred track exactly; and `track_yd` alone changes nothing (it
/// cancels in the lateral creepage, see `Wheelset::creep`).
#[test]
fn a_shifted_track_translates_the_motion() {
    let d = 0.003;
    let centred = Fmu::started(1e-10, 1.0, &[]);
    let shifted = Fmu::started(
        1e-10,
        1.0,
        &[("track_y", d), ("frame_y", d), ("y0", 0.005 + d)],
    );
    let rate_only = Fmu::started(1e-10, 1.0, &[("track_yd", 0.05)]);
    let names = ["y", "psi", "Tx", "Ty", "frame_force_y", "E_diss"];
    let mut runs = (vec![], vec![]);
    let mut t = 0.0;
    for _ in 0..200 {
        for fmu in [&centred, &shifted, &rate_only] {
            assert_eq!(
                fmu.step(t, 5e-3),
                wheelset_hunting::fmi2::types::fmi2Status::fmi2OK
            );
        }
        t += 5e-3;
        let a = centred.get_many(&names);
        let mut b = shifted.get_many(&names);
        b[0] -= d;
        let c = rate_only.get_many(&names);
        for i in 0..names.len() {
            assert_eq!(a[i], c[i], "{} with track_yd", names[i]);
        }
        runs.0.push(a);
        runs.1.push(b);
    }
    // The shifted state changes the error control's scale: equal to the integration error
    // (tolerance 1e-10), relative to each signal's largest value, not to the last bit.
    for i in 0..names.len() {
        let peak = runs.0.iter().map(|a| a[i].abs()).fold(0.0, f64::max);
        let worst = (runs.0.iter().zip(&runs.1))
            .map(|(a, b)| (a[i] - b[i]).abs())
            .fold(0.0, f64::max);
        assert!(
            worst < 1e-8 * peak,
            "{}: shifted run off by {:.2e} of its peak",
            names[i],
            worst / peak
        );
    }
    assert!(centred.get("E_diss") > 1.0);
}
