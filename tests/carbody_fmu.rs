//! The CarBody FMU through its exported C functions (the same source as its shared library):
//! its modes against the closed forms of a rigid body on springs, its energy balance, its
//! directional derivatives against central differences, its secondary forces against the
//! BogieFrame's, and the refusals and state tables every FMU of this workspace owes a master.

/// The model under test (see `common`).
type Model = wheelset_hunting::fmus::carbody::Values;
mod common;
mod state_tables;

use std::ffi::c_char;

use common::fmi2::*;
use common::{vr, Fmu};
use nalgebra::DMatrix;
use wheelset_hunting::fmi::model::FmuModel;
use wheelset_hunting::fmi2::types::fmi2Status::*;
use wheelset_hunting::fmi2::types::*;
use wheelset_hunting::fmus::frame;
use wheelset_hunting::model::FrameMotion;

// The defaults of the carbody (its doc comments), restated: the closed forms use these.
const MASS: f64 = 32_000.0;
const ROLL_INERTIA: f64 = 56_800.0;
const YAW_INERTIA: f64 = 1.97e6;
const L: f64 = 9.5;
const H2: f64 = 1.0;
const KY2: f64 = 1.5e5;
const KX2: f64 = 1.5e5;
const KZ2: f64 = 4.3e5;
const B2: f64 = 1.0;

const MECHANICAL: [&str; 6] = ["y", "yd", "psi", "psid", "phi", "phid"];
const DERIVATIVES: [&str; 6] = [
    "der(y)",
    "der(yd)",
    "der(psi)",
    "der(psid)",
    "der(phi)",
    "der(phid)",
];

/// Undamped pulsations [rad/s] of a rigid body of mass `m`, roll inertia `I_x` and yaw inertia
/// `I_z` on two suspensions at +/-L, each of two lateral springs ky2 at the height h2 below the
/// centre of gravity, two longitudinal ones kx2 and two vertical ones kz2 at +/-b2, with the
/// gravity stiffness -m*g*h2 in roll: `[lower sway, upper sway, yaw]`. Sway and roll from
/// det(K - w^2*M) = 0, the quadratic `m*I_x*w^4 - (K_yy*I_x + K_rr*m)*w^2 + det K = 0`.
fn closed_form(g: f64) -> [f64; 3] {
    let k_yy = 2.0 * 2.0 * KY2;
    let k_yr = k_yy * H2;
    let k_rr = k_yy * H2 * H2 + 2.0 * 2.0 * B2 * B2 * KZ2 - MASS * g * H2;
    let (a, b, c) = (
        MASS * ROLL_INERTIA,
        k_yy * ROLL_INERTIA + k_rr * MASS,
        k_yy * k_rr - k_yr * k_yr,
    );
    let root = (b * b - 4.0 * a * c).sqrt();
    let lower = (b - root) / (2.0 * a);
    let upper = (b + root) / (2.0 * a);
    let yaw = (2.0 * 2.0 * KY2 * L * L + 2.0 * 2.0 * B2 * B2 * KX2) / YAW_INERTIA;
    [lower.sqrt(), upper.sqrt(), yaw.sqrt()]
}

/// The 6x6 state matrix of the mechanical states, column by column from the FMU's
/// directional derivatives.
fn state_matrix(fmu: &Fmu) -> DMatrix<f64> {
    let rows: Vec<u32> = DERIVATIVES.iter().map(|n| vr(n)).collect();
    let mut a = DMatrix::zeros(6, 6);
    for (k, known) in MECHANICAL.iter().enumerate() {
        for (i, value) in fmu.directional(&rows, vr(known)).into_iter().enumerate() {
            a[(i, k)] = value;
        }
    }
    a
}

/// With the frames held (inputs 0) and no damping, the eigenvalues of the FMU's Jacobian are
/// +/-i*w of the three modes of the rigid body on its springs: the lower and the upper sway
/// (the roll-sway pair) and yaw, to 1e-6; with and without gravity. The calculated parameters
/// give the same frequencies.
#[test]
fn the_modes_on_the_secondary_suspension_are_those_of_a_rigid_body_on_springs() {
    for g in [9.81, 0.0] {
        let fmu = Fmu::continuous_time(&[("cy2", 0.0), ("cx2", 0.0), ("cz2", 0.0), ("g", g)]);
        fmu.set_states(&[0.003, -0.01, 0.0005, 0.002, -0.001, 0.004, 0.0]);
        let eigenvalues = state_matrix(&fmu)
            .schur()
            .complex_eigenvalues()
            .iter()
            .copied()
            .collect::<Vec<_>>();
        let mut pulsations: Vec<f64> = eigenvalues
            .iter()
            .filter(|l| l.im > 0.0)
            .map(|l| {
                assert!(l.re.abs() <= 1e-9 * l.im, "undamped: {l}");
                l.im
            })
            .collect();
        pulsations.sort_by(f64::total_cmp);
        let mut expected = closed_form(g).to_vec();
        expected.sort_by(f64::total_cmp);
        assert_eq!(pulsations.len(), 3, "{eigenvalues:?}");
        for (got, want) in pulsations.iter().zip(&expected) {
            println!(
                "g = {g}: {:.9} Hz from the Jacobian, {:.9} Hz closed form, relative {:.1e}",
                got / (2.0 * std::f64::consts::PI),
                want / (2.0 * std::f64::consts::PI),
                (got - want).abs() / want
            );
            assert!((got - want).abs() <= 1e-6 * want, "{got} vs {want}");
        }
        let hz = closed_form(g).map(|w| w / (2.0 * std::f64::consts::PI));
        for (name, want) in [
            "lower_sway_frequency",
            "upper_sway_frequency",
            "yaw_frequency",
        ]
        .iter()
        .zip(hz)
        {
            let got = fmu.get(name);
            assert!(
                (got - want).abs() <= 1e-12 * want,
                "{name}: {got} vs {want}"
            );
        }
    }
}

/// The lower sway mode rolls the body about a centre below it, the upper one about a centre
/// above it (the classic roll-sway pair): the eigenvectors' `y/phi` is the height of the roll
/// centre above the centre of gravity, negative for the lower mode, positive for the upper.
#[test]
fn the_lower_sway_mode_rolls_about_a_centre_below_the_body_the_upper_one_above() {
    let fmu = Fmu::continuous_time(&[("cy2", 0.0), ("cz2", 0.0)]);
    let a = state_matrix(&fmu);
    // The accelerations by the displacements, -M^-1 K over [y, psi, phi].
    let stiffness = DMatrix::from_fn(3, 3, |i, k| a[(2 * i + 1, 2 * k)]);
    for (w, below) in closed_form(9.81)[..2].iter().zip([true, false]) {
        let svd = (&stiffness + DMatrix::identity(3, 3) * (w * w)).svd(true, true);
        let v_t = svd.v_t.unwrap();
        let k = (0..3)
            .min_by(|&i, &j| svd.singular_values[i].total_cmp(&svd.singular_values[j]))
            .unwrap();
        assert!(
            svd.singular_values[k] < 1e-9 * svd.singular_values.max(),
            "a mode"
        );
        let mode = v_t.row(k);
        // Lateral motion at height z above the centre of gravity: y - z*phi; zero at the roll
        // centre, z = y/phi.
        let centre = mode[0] / mode[2];
        assert!(mode[1].abs() < 1e-9 * mode[0].abs(), "no yaw in sway");
        assert_eq!(centre < 0.0, below, "roll centre {centre} m above the CG");
        println!("roll centre of the mode at {w:.4} rad/s: {centre:.4} m above the CG");
    }
}

/// Both frames translating at the same constant velocity v, held at different yaw angles: the
/// power they deliver is `v` times the total lateral secondary force, whose time integral is
/// the carbody's momentum, so kinetic plus potential energy plus what the dampers dissipated
/// grows by `v*m*(yd - yd0)` exactly; with v = 0 it is conserved.
#[test]
fn the_work_of_the_frames_is_stored_or_dissipated() {
    for v in [0.0, 0.05] {
        let fmu = Fmu::started(
            1e-11,
            100.0,
            &[
                ("cx2", 3e4),
                ("y0", 0.01),
                ("psid0", 0.002),
                ("phi0", 0.003),
                ("front_frame_yd", v),
                ("rear_frame_yd", v),
                ("front_frame_psi", 5e-4),
                ("rear_frame_psi", -3e-4),
            ],
        );
        let energy = |f: &Fmu| {
            let [y, psi, phi, yd, psid, phid] =
                f.get_many(&["y", "psi", "phi", "yd", "psid", "phid"])[..]
            else {
                unreachable!()
            };
            let mut e = 0.5 * MASS * yd * yd
                + 0.5 * YAW_INERTIA * psid * psid
                + 0.5 * ROLL_INERTIA * phid * phid
                + 2.0 * 2.0 * 0.5 * KZ2 * (B2 * phi).powi(2)
                - 0.5 * MASS * 9.81 * H2 * phi * phi;
            for (side, sign) in [("front", 1.0), ("rear", -1.0)] {
                let frame_y = f.get(&format!("{side}_frame_y"));
                let frame_psi = f.get(&format!("{side}_frame_psi"));
                // The pivot, restated from the geometry: y + x*psi + h2*phi.
                let stroke = frame_y - (y + sign * L * psi + H2 * phi);
                e += 2.0 * 0.5 * KY2 * stroke * stroke
                    + 2.0 * 0.5 * KX2 * (B2 * (frame_psi - psi)).powi(2);
            }
            e
        };
        let (e0, yd0) = (energy(&fmu), fmu.get("yd"));
        let h = 1e-3;
        for i in 0..3000 {
            let refs = [vr("front_frame_y"), vr("rear_frame_y")];
            let status = unsafe {
                fmi2SetRealInputDerivatives(
                    fmu.c,
                    refs.as_ptr(),
                    2,
                    [1, 1].as_ptr(),
                    [v, v].as_ptr(),
                )
            };
            assert_eq!(status, fmi2OK);
            assert_eq!(fmu.step(i as f64 * h, h), fmi2OK);
        }
        assert!((fmu.get("front_frame_y") - v * 3.0).abs() < 1e-12);
        let work = v * MASS * (fmu.get("yd") - yd0);
        let (stored, dissipated) = (energy(&fmu) - e0, fmu.get("E_diss"));
        println!("v = {v}: work {work:.6e} J, stored {stored:.6e} J, dissipated {dissipated:.6e} J of {e0:.6e} J");
        assert!(dissipated > 0.5 * e0, "the dampers did work");
        assert!(
            (work - stored - dissipated).abs() < 1e-8 * e0,
            "{work} vs {}",
            stored + dissipated
        );
    }
}

/// Every directional derivative, by every state and input, against central differences, at
/// a point where every term acts (both frames moving, yaw dampers on, rolling).
#[test]
fn directional_derivatives_match_central_differences() {
    let fmu = Fmu::continuous_time(&[("cx2", 2e4)]);
    fmu.set_states(&[0.003, -0.02, 0.0005, 0.003, -0.001, 0.01, 2.0]);
    for (name, value) in [
        ("front_frame_y", 0.001),
        ("front_frame_yd", 0.02),
        ("front_frame_psi", -0.0004),
        ("front_frame_psid", 0.006),
        ("rear_frame_y", -0.002),
        ("rear_frame_yd", 0.01),
        ("rear_frame_psi", 0.0007),
        ("rear_frame_psid", -0.004),
    ] {
        assert_eq!(fmu.set(name, value), fmi2OK);
    }
    common::directional_derivatives_match_central_differences(&fmu, 1e-6);
}

/// The secondary suspension computed twice, once by each side of the connection from the same
/// two motions: the carbody's force and moment on a frame are minus what that BogieFrame
/// (with the same secondary parameters) computes on the carbody from the carbody's pivot
/// outputs.
#[test]
fn each_frame_and_the_carbody_compute_the_same_secondary_suspension() {
    let secondary = [
        ("cy2", 3e4),
        ("cx2", 1e4),
        ("ky2", 2e5),
        ("kx2", 1.2e5),
        ("b2", 1.1),
    ];
    let fmu = Fmu::continuous_time(&secondary);
    fmu.set_states(&[0.003, -0.02, 0.0005, 0.003, -0.001, 0.01, 0.0]);
    for (side, motion) in [
        ("front", [0.001, 0.02, -0.0004, 0.006]),
        ("rear", [-0.002, 0.01, 0.0007, -0.004]),
    ] {
        let names = ["y", "yd", "psi", "psid"].map(|q| format!("{side}_frame_{q}"));
        for (name, value) in names.iter().zip(motion) {
            assert_eq!(fmu.set(name, value), fmi2OK);
        }
        let pivot = fmu.get_many(
            &["y", "yd", "psi", "psid"]
                .map(|q| format!("{side}_pivot_{q}"))
                .iter()
                .map(String::as_str)
                .collect::<Vec<_>>(),
        );
        let mut frame = frame::Values::default();
        for (name, value) in secondary {
            (frame::by_name(name).unwrap().set.unwrap())(&mut frame, value);
        }
        frame.x = [motion[0], motion[1], motion[2], motion[3], 0.0];
        frame.carbody = FrameMotion {
            y: pivot[0],
            yd: pivot[1],
            psi: pivot[2],
            psid: pivot[3],
        };
        let on_carbody = |name: &str| (frame::by_name(name).unwrap().get)(&frame);
        for (mine, theirs) in [
            ("frame_force_y", "carbody_force_y"),
            ("frame_moment_z", "carbody_moment_z"),
        ] {
            let (a, b) = (fmu.get(&format!("{side}_{mine}")), on_carbody(theirs));
            assert!(b.abs() > 1.0, "{theirs} acts");
            assert!((a + b).abs() <= 1e-12 * b.abs(), "{side}: {a} vs -{b}");
        }
    }
}

#[test]
fn bad_values_are_refused_with_a_message_and_leave_the_instance_usable() {
    let f = Fmu::instantiate_as(fmi2CoSimulation, false);
    for (name, value, expected) in [
        ("mass", 0.0, "mass must be >= 1"),
        ("h2", 11.0, "h2 must be <= 10"),
        ("g", -1.0, "g must be >= 0"),
        ("kz2", f64::NAN, "must be finite"),
        ("front_frame_y", f64::INFINITY, "must be finite"),
        (
            "front_pivot_y",
            1.0,
            "front_pivot_y is an output and cannot be set",
        ),
        ("yaw_frequency", 1.0, "cannot be set"),
    ] {
        assert_eq!(f.set(name, value), fmi2Error, "{name}");
        assert!(
            f.last_message().contains(expected),
            "{name}: {}",
            f.last_message()
        );
    }
    assert_eq!(f.setup(1e-8, 1.0), fmi2OK);
    unsafe {
        assert_eq!(fmi2EnterInitializationMode(f.c), fmi2OK);
        assert_eq!(fmi2ExitInitializationMode(f.c), fmi2OK);
    }
    assert_eq!(f.get("mass"), MASS);
    assert_eq!(f.step(0.0, 1e-3), fmi2OK);
    // The frame's GUID is not the carbody's.
    let log: Box<common::Log> = Box::new(std::sync::Mutex::new(Vec::new()));
    let callbacks = common::recording_callbacks(&log);
    let wrong = <frame::Values as FmuModel>::guid();
    let c = common::instantiate_c(c"x", fmi2CoSimulation, wrong, &callbacks, false);
    assert!(c.is_null());
}

/// A state taken during a run and restored, in place and from bytes in another instance,
/// repeats the run bit for bit.
#[test]
fn fmu_states_repeat_the_run() {
    let f = Fmu::started(
        1e-9,
        10.0,
        &[("y0", 0.01), ("phi0", 0.002), ("rear_frame_y", 0.003)],
    );
    let h = 1e-3;
    f.run(h, 300, |_, _| {});
    let state = f.get_state();
    let bytes = f.serialize(state);
    let run = |f: &Fmu| -> Vec<f64> {
        (300..600)
            .map(|i| {
                assert_eq!(f.step(i as f64 * h, h), fmi2OK);
                f.get("phi")
            })
            .collect()
    };
    let first = run(&f);
    assert!(
        first.iter().any(|phi| (phi - first[0]).abs() > 1e-5),
        "it rolls"
    );
    unsafe { assert_eq!(fmi2SetFMUstate(f.c, state), fmi2OK) };
    assert_eq!(run(&f), first, "restored in place");
    let other = Fmu::instantiate_as(fmi2CoSimulation, false);
    let mut restored: fmi2FMUstate = std::ptr::null_mut();
    unsafe {
        let status = fmi2DeSerializeFMUstate(
            other.c,
            bytes.as_ptr() as *const c_char,
            bytes.len(),
            &mut restored,
        );
        assert_eq!(status, fmi2OK);
        assert_eq!(fmi2SetFMUstate(other.c, restored), fmi2OK);
    }
    assert_eq!(
        run(&other),
        first,
        "restored from bytes in another instance"
    );
}

#[test]
fn every_function_in_every_state_returns_what_the_standard_demands() {
    state_tables::every_function_in_every_state_returns_what_the_standard_demands();
}

/// The whole coupling: a CarBody and two BogieFrames (no wheelsets: each frame hangs on its
/// secondary suspension alone), co-simulated by a Jacobi master with the inputs held over each
/// step, each unit sending only its motion, against the exact solution of the joined linear
/// system, `exp(A t) x0`. The system is assembled here from the energies of the secondary
/// springs and dampers (stiffness and damping matrices as Hessians), not from either model's
/// code: a wrong sign or a force counted twice or not at all would not converge. The error
/// of the co-simulation shrinks in proportion to the step (a first-order master).
#[test]
fn carbody_and_two_frames_cosimulated_converge_to_the_joined_system() {
    use wheelset_hunting::fmi::model::{by_name, inputs};
    use wheelset_hunting::fmus::{carbody, frame as frame_fmu};
    use wheelset_hunting::model::frame::FrameParams;

    let fp = FrameParams {
        cx2: 1e4,
        ..FrameParams::default()
    };
    let (m_f, i_f) = (fp.mass, fp.yaw_inertia);
    let (cy2, cx2, cz2) = (fp.cy2, fp.cx2, 2.0e4);
    // Coordinates [y_f1, psi_f1, y_f2, psi_f2, y_c, psi_c, phi_c]. Secondary j: lateral stroke
    // r_j = y_fj - (y_c + s_j*L*psi_c + h2*phi_c), yaw stroke t_j = psi_fj - psi_c; vertical
    // strokes +/-b2*phi_c. V = sum(ky2*r^2 + kx2*b2^2*t^2) + 2*kz2*b2^2*phi^2 - m*g*h2*phi^2/2,
    // and the dissipation function alike with the dampers.
    let n = 7;
    let mut k = DMatrix::<f64>::zeros(n, n);
    let mut c = DMatrix::<f64>::zeros(n, n);
    let mut add = |g: &[f64], stiffness: f64, damping: f64| {
        for i in 0..n {
            for j in 0..n {
                k[(i, j)] += 2.0 * stiffness * g[i] * g[j];
                c[(i, j)] += 2.0 * damping * g[i] * g[j];
            }
        }
    };
    for (j, s) in [(0, 1.0), (2, -1.0)] {
        let mut lateral = [0.0; 7];
        lateral[j] = 1.0;
        lateral[4] = -1.0;
        lateral[5] = -s * L;
        lateral[6] = -H2;
        add(&lateral, KY2, cy2);
        let mut yaw = [0.0; 7];
        yaw[j + 1] = B2;
        yaw[5] = -B2;
        add(&yaw, KX2, cx2);
        let mut vertical = [0.0; 7];
        vertical[6] = B2;
        add(&vertical, KZ2, cz2);
    }
    k[(6, 6)] -= MASS * 9.81 * H2;
    let masses = [m_f, i_f, m_f, i_f, MASS, YAW_INERTIA, ROLL_INERTIA];
    let mut a = DMatrix::<f64>::zeros(2 * n, 2 * n);
    for i in 0..n {
        a[(i, n + i)] = 1.0;
        for j in 0..n {
            a[(n + i, j)] = -k[(i, j)] / masses[i];
            a[(n + i, n + j)] = -c[(i, j)] / masses[i];
        }
    }
    let q0 = [0.004, 0.002, -0.003, -0.001, 0.01, 0.0005, 0.003];
    let x0 = nalgebra::DVector::from_fn(2 * n, |i, _| if i < n { q0[i] } else { 0.0 });
    let t_end = 2.0;
    let exact = (&a * t_end).exp() * &x0;

    let cosimulate = |h: f64| {
        let mut body = carbody::Values::default();
        for (name, x) in [
            ("y0", q0[4]),
            ("psi0", q0[5]),
            ("phi0", q0[6]),
            ("cx2", cx2),
        ] {
            (by_name::<carbody::Values>(name).unwrap().set.unwrap())(&mut body, x);
        }
        body.restart_state();
        let mut frames = [q0[0..2].to_vec(), q0[2..4].to_vec()].map(|q| {
            let mut f = frame_fmu::Values {
                params: fp,
                ..Default::default()
            };
            f.init.y0 = q[0];
            f.init.psi0 = q[1];
            f.restart_state();
            f
        });
        let mut body_solver = carbody::Values::solver(1e-10);
        let mut frame_solvers = [
            frame_fmu::Values::solver(1e-10),
            frame_fmu::Values::solver(1e-10),
        ];
        let held_body = vec![0.0; inputs::<carbody::Values>().count()];
        let held_frame = vec![0.0; inputs::<frame_fmu::Values>().count()];
        let steps = (t_end / h).round() as usize;
        let get_body =
            |b: &carbody::Values, name: &str| (by_name::<carbody::Values>(name).unwrap().get)(b);
        let get_frame = |f: &frame_fmu::Values, name: &str| {
            (by_name::<frame_fmu::Values>(name).unwrap().get)(f)
        };
        for step in 0..steps {
            let (t0, t1) = (step as f64 * h, (step + 1) as f64 * h);
            // Jacobi: every unit reads the others' outputs at t0, then all step.
            let motions: Vec<[f64; 4]> = frames
                .iter()
                .map(|f| ["y", "yd", "psi", "psid"].map(|q| get_frame(f, q)))
                .collect();
            for (side, frame) in ["front", "rear"].iter().zip(frames.iter_mut()) {
                for q in ["y", "yd", "psi", "psid"] {
                    let pivot = get_body(&body, &format!("{side}_pivot_{q}"));
                    (by_name::<frame_fmu::Values>(&format!("carbody_{q}"))
                        .unwrap()
                        .set
                        .unwrap())(frame, pivot);
                }
            }
            for (side, motion) in ["front", "rear"].iter().zip(&motions) {
                for (q, x) in ["y", "yd", "psi", "psid"].iter().zip(motion) {
                    (by_name::<carbody::Values>(&format!("{side}_frame_{q}"))
                        .unwrap()
                        .set
                        .unwrap())(&mut body, *x);
                }
            }
            let mut t = t0;
            body.integrate(&mut body_solver, &mut t, t1, &held_body, t1)
                .unwrap();
            for (frame, solver) in frames.iter_mut().zip(&mut frame_solvers) {
                let mut t = t0;
                frame
                    .integrate(solver, &mut t, t1, &held_frame, t1)
                    .unwrap();
            }
        }
        let coordinates = [
            get_frame(&frames[0], "y"),
            get_frame(&frames[0], "psi"),
            get_frame(&frames[1], "y"),
            get_frame(&frames[1], "psi"),
            get_body(&body, "y"),
            get_body(&body, "psi"),
            get_body(&body, "phi"),
        ];
        // The largest error, relative to each coordinate's start amplitude.
        coordinates
            .iter()
            .enumerate()
            .map(|(i, x)| (x - exact[i]).abs() / q0[i].abs())
            .fold(0.0, f64::max)
    };
    let (coarse, fine) = (cosimulate(2e-3), cosimulate(1e-3));
    println!("largest relative error at t = 2 s: {coarse:.3e} (h = 2 ms), {fine:.3e} (h = 1 ms)");
    assert!(fine < 2e-2, "{fine}");
    let order = (coarse / fine).log2();
    assert!((0.8..1.25).contains(&order), "order {order}");
}
