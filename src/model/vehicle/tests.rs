//! The vehicle against references it does not share code paths with at the couplings: each
//! bogie alone below a fixed carbody, each wheelset alone on a fixed frame, the energy of the
//! whole, its mirror image, central differences, and the growth of a simulated motion.

use super::*;
use crate::integrator::Dopri5;
use crate::model::wheelset::NOMINALS;
use crate::model::{CreepLaw, DamperLaw, Wheelset, WheelsetParams};

const TIGHT: f64 = 1e-10;

/// A carbody that does not move: masses of 1e16 (the ranges allow 1e18) and no gravity in
/// roll (with it, m_c*g*h2 of such a body would topple it on its vertical springs).
fn immovable_carbody() -> CarBodyParams {
    CarBodyParams {
        mass: 1e16,
        roll_inertia: 1e16,
        yaw_inertia: 1e16,
        g: 0.0,
        ..CarBodyParams::default()
    }
}

fn default_vehicle(wheelset: WheelsetParams, carbody: CarBodyParams, v: f64) -> Vehicle {
    let bogie = Bogie::new(wheelset, FrameParams::default(), v);
    Vehicle::new(bogie, bogie, carbody, v)
}

/// The front bogie's leading wheelset at `front` (y0), the rear bogie's trailing one at
/// `rear`, everything else centred and at rest.
fn start(front: f64, rear: f64) -> [f64; VEHICLE_LEN] {
    let mut x = [0.0; VEHICLE_LEN];
    x[FRONT_LEAD] = front;
    x[REAR_TRAIL] = rear;
    x[REAR_TRAIL + wheelset::PSI] = 1e-4;
    x
}

/// Each bogie of the vehicle below an immovable carbody against the bogie model run alone
/// (below its fixed carbody, the BogieHunting FMU's model), from the same start: the
/// paper's displacement-dependent dampers, 5 s at 40 m/s, above the bogie's critical speed.
#[test]
fn an_immovable_carbody_leaves_two_bogies_alone() {
    let v = 40.0;
    let vehicle = default_vehicle(WheelsetParams::default(), immovable_carbody(), v);
    let x0 = start(0.005, -0.003);
    let mut got = vec![];
    vehicle
        .simulate(x0, 5.0, 0.01, TIGHT, |_, x| got.push(*x))
        .unwrap();
    let mut worst_all: f64 = 0.0;
    for at in [Position::Front, Position::Rear] {
        let bogie = Bogie::new(WheelsetParams::default(), FrameParams::default(), v);
        let mut alone = vec![];
        bogie
            .simulate(Vehicle::bogie_state(&x0, at), 5.0, 0.01, TIGHT, |_, x| {
                alone.push(*x)
            })
            .unwrap();
        let o = Vehicle::offset(at);
        let mut worst: f64 = 0.0;
        let mut moved: f64 = 0.0;
        for (a, b) in got.iter().zip(&alone) {
            for body in [FRONT, REAR, FRAME] {
                worst = worst.max((a[o + body] - b[body]).abs());
                moved = moved.max(b[body].abs());
            }
        }
        println!("{at:?} bogie: {worst:.3e} m from the bogie alone (moved {moved:.3e} m)");
        assert!(moved > 1e-3, "the bogie moves");
        assert!(worst < 1e-8, "{at:?}: {worst} m");
        worst_all = worst_all.max(worst);
    }
    let carbody = got
        .iter()
        .map(|x| x[CARBODY].abs().max(x[CARBODY + carbody::PHI].abs()))
        .fold(0.0, f64::max);
    println!("worst {worst_all:.3e} m; the carbody moved {carbody:.3e}");
}

/// Frames and carbody immovable (frames of 1e14 kg, secondary springs and dampers of 1e14,
/// the carbody of 1e16): each of the four wheelsets follows the paper's wheelset on a fixed
/// frame, integrated alone, to 1e-8 m over 5 s at 83.33 m/s.
#[test]
fn immovable_frames_and_carbody_leave_four_wheelsets_alone() {
    let v = 83.33;
    let params = WheelsetParams::default();
    let frame = FrameParams {
        mass: 1e14,
        yaw_inertia: 1e14,
        ..FrameParams::default()
    };
    let carbody = CarBodyParams {
        ky2: 1e14,
        kx2: 1e14,
        cy2: 1e14,
        cx2: 1e14,
        ..immovable_carbody()
    };
    let bogie = Bogie::new(params, frame, v);
    let vehicle = Vehicle::new(bogie, bogie, carbody, v);
    let mut x0 = start(0.005, -0.003);
    x0[FRONT_TRAIL] = 0.002;
    x0[REAR_LEAD + wheelset::YD] = -0.02;
    let mut got = vec![];
    vehicle
        .simulate(x0, 5.0, 0.01, TIGHT, |_, x| got.push(*x))
        .unwrap();
    for (name, o) in [
        ("front lead", FRONT_LEAD),
        ("front trail", FRONT_TRAIL),
        ("rear lead", REAR_LEAD),
        ("rear trail", REAR_TRAIL),
    ] {
        let alone = Wheelset::new(params, FrameMotion::default(), v);
        let mut solver = Dopri5::scaled(TIGHT, &NOMINALS);
        let mut x: [f64; wheelset::STATE_LEN] = std::array::from_fn(|i| x0[o + i]);
        let mut t = 0.0;
        let mut worst: f64 = 0.0;
        for (k, y) in got.iter().enumerate().skip(1) {
            solver
                .integrate(&alone, &mut t, &mut x, k as f64 * 0.01)
                .unwrap();
            worst = worst.max((y[o] - x[wheelset::Y]).abs());
        }
        println!("{name}: {worst:.3e} m from the wheelset alone");
        assert!(worst < 1e-8, "{name}: {worst} m");
    }
}

/// Without creep nothing feeds energy in: the kinetic and potential energy of the seven
/// bodies plus what every damper dissipated stays constant, from a start where every body
/// moves (the carbody rolling, yaw dampers in the secondary suspension).
#[test]
fn energy_is_conserved_without_creep() {
    let params = WheelsetParams {
        chi: 0.0,
        ..WheelsetParams::default()
    };
    let carbody = CarBodyParams {
        cx2: 5e3,
        ..CarBodyParams::default()
    };
    let vehicle = default_vehicle(params, carbody, 83.33);
    let mut x0 = start(0.005, -0.002);
    x0[FRONT_FRAME + YDF] = 0.05;
    x0[REAR_FRAME + PSIF] = 0.002;
    x0[CARBODY + carbody::YD] = 0.03;
    x0[CARBODY + carbody::PSI] = 0.0005;
    x0[CARBODY + carbody::PHI] = 0.004;
    let energy_in = vehicle.mechanical_energy(&x0);
    let mut worst: f64 = 0.0;
    let mut dissipated = 0.0;
    vehicle
        .simulate(x0, 2.0, 0.01, TIGHT, |_, x| {
            dissipated = Vehicle::dissipated(x);
            worst = worst.max((vehicle.mechanical_energy(x) + dissipated - energy_in).abs());
        })
        .unwrap();
    println!(
        "energy {energy_in:.6e} J, dissipated {dissipated:.6e} J, worst residual {worst:.3e} J \
         ({:.3e} relative)",
        worst / energy_in
    );
    assert!(dissipated > 0.1 * energy_in, "the dampers did work");
    assert!(worst < 1e-7 * energy_in, "{worst} J of {energy_in} J");
}

/// A state where every damper strokes away from its centre and every body moves.
fn generic_state() -> [f64; VEHICLE_LEN] {
    let bogie = [
        0.003, 0.04, 0.001, 0.03, 1.0, -0.002, -0.03, -0.0015, -0.02, 2.0, 0.0005, 0.01, -0.0002,
        0.004, 0.5,
    ];
    let mut x = [0.0; VEHICLE_LEN];
    x[..BOGIE_LEN].copy_from_slice(&bogie);
    for i in 0..BOGIE_LEN {
        x[REAR_BOGIE + i] = -0.7 * bogie[i];
    }
    for (w, e) in [REAR_LEAD, REAR_TRAIL, REAR_FRAME]
        .iter()
        .zip([1.5, 0.2, 0.3])
    {
        x[w + wheelset::E_DISS] = e;
    }
    x[CARBODY..].copy_from_slice(&[0.001, 0.02, -0.0003, 0.004, 0.0012, -0.015, 3.0]);
    x
}

fn generic_tracks() -> Tracks {
    [
        TrackInput { y: 4e-4, yd: -0.02 },
        TrackInput { y: -3e-4, yd: 0.01 },
        TrackInput { y: 2e-4, yd: 0.005 },
        TrackInput {
            y: -1e-4,
            yd: -0.03,
        },
    ]
}

/// Mixed wheelsets (saturated creep, flange contact, another creep coefficient) and yaw
/// dampers, so that every term acts.
fn mixed_vehicle(v: f64) -> Vehicle {
    let mut saturated = WheelsetParams::default();
    saturated.contact.creep_law = CreepLaw::Saturated;
    saturated.contact.flange_stiffness = 1.823e7;
    saturated.contact.flange_clearance = 1e-3;
    let other = WheelsetParams {
        chi: 250.0,
        ..WheelsetParams::default()
    };
    let front = Bogie::with_wheelsets(saturated, other, FrameParams::default(), v);
    let rear = Bogie::with_wheelsets(
        other,
        WheelsetParams::default(),
        FrameParams {
            mass: 3000.0,
            semi_wheelbase: 1.4,
            ..FrameParams::default()
        },
        v,
    );
    let carbody = CarBodyParams {
        cx2: 3e4,
        ..CarBodyParams::default()
    };
    Vehicle::new(front, rear, carbody, v)
}

fn is_energy(i: usize) -> bool {
    BOGIE_BODIES.iter().any(|&o| i == o + wheelset::E_DISS) || i == CARBODY + carbody::E_DISS
}

/// y -> -y, psi -> -psi, phi -> -phi of every body (and of the track) gives the mirrored
/// derivatives: the rates of the motion change sign, the dissipated powers do not.
#[test]
fn the_mirrored_state_gives_the_mirrored_derivatives() {
    let vehicle = mixed_vehicle(70.0);
    let x = generic_state();
    let mirrored: [f64; VEHICLE_LEN] =
        std::array::from_fn(|i| if is_energy(i) { x[i] } else { -x[i] });
    let tracks = generic_tracks();
    let mirrored_tracks = tracks.map(|t| TrackInput { y: -t.y, yd: -t.yd });
    let d = vehicle.derivatives_on_track(&x, &tracks);
    let m = vehicle.derivatives_on_track(&mirrored, &mirrored_tracks);
    let mut worst: f64 = 0.0;
    for i in 0..VEHICLE_LEN {
        let expected = if is_energy(i) { d[i] } else { -d[i] };
        assert!(d[i] != 0.0, "state {i} moves");
        let error = (m[i] - expected).abs() / d[i].abs();
        worst = worst.max(error);
        assert!(error <= 1e-12, "state {i}: {} vs {expected}", m[i]);
    }
    println!("mirror: worst relative difference {worst:.1e}");
}

/// Every row of the analytical Jacobian (the 37 derivatives and the wheelsets' outputs) by
/// every known (states, the four tracks, v) against central differences.
#[test]
fn the_jacobian_matches_central_differences() {
    let vehicle = mixed_vehicle(70.0);
    let x = generic_state();
    let tracks = generic_tracks();
    let values = |vh: &Vehicle, x: &[f64; VEHICLE_LEN], t: &Tracks| {
        let mut out = vh.derivatives_on_track(x, t).to_vec();
        for at in [Position::Front, Position::Rear] {
            let b = vh.bogie(at);
            let xb = Vehicle::bogie_state(x, at);
            for ws in [Position::Front, Position::Rear] {
                let mut w = b.wheelset_at(&xb, ws);
                w.track = t[Vehicle::axle(at, ws)];
                let o = w.outputs(&Bogie::wheelset_state(&xb, ws));
                out.extend([o.lateral_force, o.flange_force]);
            }
        }
        out
    };
    let jac = vehicle.jacobian_on_track(&x, &tracks);
    let rows: Vec<&VehicleGradient> = jac
        .derivatives
        .iter()
        .chain([&jac.front, &jac.rear].into_iter().flat_map(|b| {
            [
                &b.lead.lateral_force,
                &b.lead.flange_force,
                &b.trail.lateral_force,
                &b.trail.flange_force,
            ]
        }))
        .collect();
    let mut worst: f64 = 0.0;
    for k in 0..VEHICLE_KNOWNS {
        let moved = |delta: f64| {
            let (mut x, mut t, mut v) = (x, tracks, 70.0);
            if k < VEHICLE_LEN {
                x[k] += delta * VEHICLE_NOMINALS[k];
            } else if k < SPEED {
                let track = &mut t[(k - TRACK) / 2];
                if (k - TRACK).is_multiple_of(2) {
                    track.y += delta * 1e-2;
                } else {
                    track.yd += delta * 1e-2;
                }
            } else {
                v += delta * 10.0;
            }
            values(&vehicle.at_speed(v), &x, &t)
        };
        let h = 1e-6;
        let scale_of_known = if k < VEHICLE_LEN {
            VEHICLE_NOMINALS[k]
        } else if k < SPEED {
            1e-2
        } else {
            10.0
        };
        let (up, down) = (moved(h), moved(-h));
        for (i, row) in rows.iter().enumerate() {
            let fd = (up[i] - down[i]) / (2.0 * h * scale_of_known);
            let scale = fd.abs().max(row[k].abs()).max(1e-6);
            let error = (row[k] - fd).abs() / scale;
            worst = worst.max(if scale > 1e-6 { error } else { 0.0 });
            assert!(
                (row[k] - fd).abs() <= 1e-5 * scale,
                "row {i}, known {k}: {} vs {fd}",
                row[k]
            );
        }
    }
    println!("Jacobian: worst relative difference from central differences {worst:.2e}");
}

/// With linear dampers the vehicle is a linear ODE: the envelope of a small motion grows or
/// decays at the rate of the rightmost eigenvalue of the state matrix. The rate measured on
/// the peaks of the front leading wheelset's displacement matches it at 0.9 and 1.1 times the
/// linear critical speed.
#[test]
fn the_growth_of_a_small_motion_is_the_rightmost_eigenvalue() {
    let params = WheelsetParams::default().with_dampers(DamperLaw::linear(1e4));
    let vehicle = default_vehicle(params, CarBodyParams::default(), 50.0);
    let v_crit = vehicle.critical_speed();
    println!("linear law (c = 1e4): v_crit_linear = {v_crit:.6} m/s");
    assert!(v_crit.is_finite() && v_crit > 10.0, "{v_crit}");
    for factor in [0.9, 1.1] {
        let at = vehicle.at_speed(factor * v_crit);
        let sigma = at.spectral_abscissa();
        assert_eq!(sigma > 0.0, factor > 1.0);
        let mut samples = vec![];
        at.simulate(start(1e-4, 0.0), 16.0, 2e-4, TIGHT, |t, x| {
            samples.push((t, x[FRONT_LEAD]))
        })
        .unwrap();
        // The last eight seconds: the faster modes have died out by then.
        let late: Vec<_> = samples.into_iter().filter(|(t, _)| *t > 8.0).collect();
        let p = crate::model::peaks(&late);
        let (first, last) = (p[1], p[p.len() - 2]);
        let measured = (last.1 / first.1).ln() / (last.0 - first.0);
        println!(
            "v = {:.4} m/s: envelope {measured:.5} 1/s, eigenvalue {sigma:.5} 1/s",
            factor * v_crit
        );
        assert!(
            (measured - sigma).abs() < 0.03 * sigma.abs() + 2e-3,
            "v = {}: simulated growth {measured} 1/s, eigenvalue {sigma} 1/s",
            factor * v_crit
        );
    }
}

/// The linear critical speeds of the default vehicle at chi = 100 (the default) for the
/// paper's displacement-dependent law (its slope at rest, c) and the linear law of the
/// studies (c = 1e4), beside the bogie's alone below its fixed carbody.
#[test]
fn critical_speeds_of_the_default_vehicle() {
    let displacement = WheelsetParams::default();
    let linear = displacement.with_dampers(DamperLaw::linear(1e4));
    for (name, params) in [("displacement", displacement), ("linear", linear)] {
        let vehicle = default_vehicle(params, CarBodyParams::default(), 50.0);
        let v = vehicle.critical_speed();
        let bogie = bogie::critical_speed(&params, &FrameParams::default());
        println!("{name}: vehicle {v:.4} m/s, the bogie alone {bogie:.4} m/s");
        assert!(v.is_finite() && v > 1.0, "{v}");
    }
}

/// With yaw dampers (cx2 = 2e5 N s/m) at chi = 75 and 100 nalgebra's Schur iteration stalls
/// on the state matrix at some speeds of the scan (10.8 to 12.5 m/s at chi = 100); the
/// Francis iteration with exceptional shifts converges there. The critical speed is then
/// finite and the abscissa changes sign across it; at the stalled speeds every eigenvalue
/// found makes A - lambda I singular (its smallest singular value under 1e-9 of the largest)
/// and the eigenvalues sum to the trace.
#[test]
fn the_critical_speed_with_yaw_dampers_is_found_where_the_schur_iteration_stalls() {
    let carbody = CarBodyParams {
        cx2: 2e5,
        ..CarBodyParams::default()
    };
    for chi in [75.0, 100.0] {
        let params = WheelsetParams {
            chi,
            ..WheelsetParams::default()
        };
        let vehicle = default_vehicle(params, carbody, 50.0);
        let v = vehicle.critical_speed();
        println!("chi = {chi}, yaw dampers: v_crit_linear = {v:.6} m/s");
        assert!(v.is_finite() && v > 10.0, "{v}");
        assert!(vehicle.at_speed(v * (1.0 - 1e-9)).spectral_abscissa() <= 0.0);
        assert!(vehicle.at_speed(v * (1.0 + 1e-9)).spectral_abscissa() > 0.0);
    }
    let params = WheelsetParams::default();
    let vehicle = default_vehicle(params, carbody, 50.0);
    for speed in [10.8117, 11.3523, 11.92, 12.5159] {
        let a = vehicle.at_speed(speed).state_matrix();
        assert!(nalgebra::Schur::try_new(a.clone(), f64::EPSILON, 10_000).is_none());
        let values = crate::model::eigenvalues::eigenvalues(a.clone()).unwrap();
        assert_eq!(values.len(), a.nrows());
        let complex = a.map(|x| nalgebra::Complex::new(x, 0.0));
        let largest = complex.singular_values()[0];
        for lambda in &values {
            let shifted =
                &complex - nalgebra::DMatrix::from_diagonal_element(a.nrows(), a.nrows(), *lambda);
            let smallest = shifted.singular_values().min();
            assert!(smallest < 1e-9 * largest, "{speed}: {lambda}: {smallest:e}");
        }
        let sum: f64 = values.iter().map(|l| l.re).sum();
        assert!(
            (sum - a.trace()).abs() < 1e-9 * largest,
            "{sum} against {}",
            a.trace()
        );
    }
}
