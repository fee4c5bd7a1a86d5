//! Tests of the shared layer on the five real models: their tables, the input ramp, the
//! descriptions' date, the icons.

use crate::fmi::model::{inputs, FmuModel, Ramp};
use crate::fmi::table::checks::*;
use crate::fmus::{bogie, carbody, frame, vehicle, wheelset};
use crate::integrator;
use crate::model::DamperLaw;

/// A ramp of one input moves that input alone, by its rate times the interval, and
/// leaves the model's inputs at their end values; all rates zero is the held path.
fn one_input_ramps_alone<M: FmuModel>() {
    let count = inputs::<M>().count();
    for (k, ramped) in inputs::<M>().enumerate() {
        let start = M::generic_point();
        let mut values = start.clone();
        let mut rates = vec![0.0; count];
        rates[k] = 2.0;
        let mut solver = M::solver(1e-8);
        let mut t = 1.0;
        values
            .integrate(&mut solver, &mut t, 1.5, &rates, f64::INFINITY)
            .unwrap();
        assert_eq!(t, 1.5);
        for (j, input) in inputs::<M>().enumerate() {
            let moved = if j == k { 1.0 } else { 0.0 };
            let expected = (input.get)(&start) + moved;
            assert_eq!((input.get)(&values), expected, "ramp of {}", ramped.name);
        }
        assert_ne!(values.state(), start.state(), "the states moved");
    }
}

#[test]
fn the_input_ramp_moves_each_input_alone_in_every_model() {
    one_input_ramps_alone::<wheelset::Values>();
    one_input_ramps_alone::<frame::Values>();
    one_input_ramps_alone::<carbody::Values>();
}

/// The ramp with zero slopes is the system with its inputs held, to the bit.
#[test]
fn a_flat_ramp_is_the_held_system() {
    let values = wheelset::Values::generic_point();
    let zero = [0.0; 7];
    let flat = Ramp {
        start: &values,
        t0: 0.25,
        rates: &zero,
    };
    let run = |system: &dyn Fn(&mut integrator::Dopri5<5>, &mut f64, &mut [f64; 5])| {
        let mut solver = integrator::Dopri5::scaled(1e-8, &crate::model::wheelset::NOMINALS);
        let (mut t, mut x) = (0.25, values.x);
        system(&mut solver, &mut t, &mut x);
        x
    };
    let held = run(&|s, t, x| s.integrate(&values.system(), t, x, 2.0).unwrap());
    let ramped = run(&|s, t, x| s.integrate(&flat, t, x, 2.0).unwrap());
    assert_eq!(held, ramped);
    assert_ne!(held, values.x);
}

#[test]
fn a_value_out_of_range_is_named_with_its_bound_and_a_zero_gets_a_hint() {
    let check = |name: &str, value: f64| {
        crate::fmi::model::by_name::<wheelset::Values>(name)
            .unwrap()
            .check_range(value)
            .unwrap_err()
    };
    assert_eq!(
        check("v", 0.0),
        "v must be >= 1 (got 0): give v a start value (this FMU's is 83.33)"
    );
    assert_eq!(check("v", -10.0), "v must be >= 1 (got -10)");
    // Issue 26: values that passed a bare "> 0" or ">= 0" and gave NaN at once.
    assert_eq!(check("v", 1e-300), "v must be >= 1 (got 1e-300)");
    assert_eq!(check("mu", 1e-320), "mu must be >= 0.01 (got 1e-320)");
    assert_eq!(check("m0", 1e-300), "m0 must be >= 1 (got 1e-300)");
    assert_eq!(check("Q", 1e307), "Q must be <= 10000000 (got 1e307)");
    assert_eq!(check("chi", 1e300), "chi must be <= 10000 (got 1e300)");
    assert_eq!(
        check("damper_y.alpha", 1e300),
        "damper_y.alpha must be <= 4 (got 1e300)"
    );
    assert_eq!(
        check("flange_stiffness", 1e300),
        "flange_stiffness must be <= 1e18 (got 1e300)"
    );
    assert_eq!(check("frame_y", 1e308), "frame_y must be <= 1 (got 1e308)");
    assert_eq!(check("v", f64::NAN), "v must be finite (got NaN)");
    assert_eq!(check("chi", -1.0), "chi must be >= 0 (got -1)");
    assert_eq!(
        check("damper_x.eps", 1.5),
        "damper_x.eps must be <= 1 (got 1.5)"
    );
    assert!(crate::fmi::model::by_name::<wheelset::Values>("frame_y")
        .unwrap()
        .check_range(0.0)
        .is_ok());
}

#[test]
fn every_table_is_consistent() {
    table_is_consistent::<wheelset::Values>();
    table_is_consistent::<frame::Values>();
    table_is_consistent::<bogie::Values>();
    table_is_consistent::<carbody::Values>();
    table_is_consistent::<vehicle::Values>();
}

#[test]
fn initial_dependencies_of_the_carbody_hold_by_perturbation() {
    // Also without gravity and with the springs above the centre of gravity, so that g and
    // the sign of h2 are seen either way.
    let mut other = carbody::Values::generic_point();
    other.params.g = 0.0;
    other.params.h2 = -0.4;
    initial_dependencies_hold(&[carbody::Values::generic_point(), other]);
}

/// The vehicle at its generic point, and with dampers whose nonlinear term enters the
/// linearisation (alpha = 0, beta = 1) at every wheelset, so that `v_crit_linear` sees every
/// damper coefficient it depends on.
#[test]
fn initial_dependencies_of_the_vehicle_hold_by_perturbation() {
    let generic = vehicle::Values::generic_point();
    let linear_limit = DamperLaw {
        c: 300.0,
        a: 2e3,
        alpha: 0.0,
        beta: 1.0,
        eps: 0.3,
    };
    let mut linear_dampers = generic.clone();
    for w in [
        &mut linear_dampers.front_lead,
        &mut linear_dampers.front_trail,
        &mut linear_dampers.rear_lead,
        &mut linear_dampers.rear_trail,
    ] {
        *w = w.with_dampers(linear_limit);
    }
    initial_dependencies_hold(&[generic, linear_dampers]);
}

#[test]
fn initial_dependencies_of_the_bogie_hold_by_perturbation() {
    initial_dependencies_hold(&[bogie::Values::generic_point()]);
}

/// The wheelset at its generic point, and with dampers whose nonlinear term enters the
/// linearisation (alpha = 0, beta = 1), so that the linear critical speed sees every
/// damper coefficient it depends on.
#[test]
fn initial_dependencies_of_the_wheelset_hold_by_perturbation() {
    let generic = wheelset::Values::generic_point();
    let linear_limit = DamperLaw {
        c: 300.0,
        a: 2e3,
        alpha: 0.0,
        beta: 1.0,
        eps: 0.4,
    };
    let mut linear_dampers = generic.clone();
    linear_dampers.params = linear_dampers.params.with_dampers(linear_limit);
    initial_dependencies_hold(&[generic, linear_dampers]);
}

#[test]
fn initial_dependencies_of_the_frame_hold_by_perturbation() {
    initial_dependencies_hold(&[frame::Values::generic_point()]);
}

#[test]
fn every_icon_draws_something_and_leaves_a_transparent_ground() {
    use crate::fmi::icon::{pixels, SIZE};
    for shapes in [
        wheelset::icon::SHAPES,
        frame::icon::SHAPES,
        carbody::icon::SHAPES,
        vehicle::icon::SHAPES,
    ] {
        let image = pixels(shapes);
        let opaque = image.iter().filter(|p| p[3] == 255).count();
        assert!(
            opaque > SIZE * SIZE / 10 && opaque < SIZE * SIZE / 2,
            "{opaque}"
        );
        assert_eq!(image[0], [0, 0, 0, 0]);
    }
}

/// A build's description differs from the committed one by the date alone, and the
/// GUID does not see it.
#[test]
fn the_date_is_one_attribute_and_not_in_the_guid() {
    let plain = crate::fmi2::model_description::model_description::<wheelset::Values>();
    let dated = crate::fmi2::model_description::model_description_dated::<wheelset::Values>(Some(
        "2026-12-16T10:40:00Z",
    ));
    assert_eq!(
        dated.replace(" generationDateAndTime=\"2026-12-16T10:40:00Z\"", ""),
        plain
    );
    let dated3 =
        crate::fmi3::model_description::model_description_dated::<wheelset::Values>(Some("x"));
    assert!(dated3.contains(" generationDateAndTime=\"x\""));
    assert!(dated.contains(wheelset::Values::guid()));
}

/// FMI 3.0 adds the independent variable `time` at a reference of its own, which no
/// variable of a table may take.
#[test]
fn no_table_takes_the_reference_of_time() {
    use crate::fmi::model::by_reference;
    use crate::fmi3::model_description::TIME_REFERENCE;
    assert!(by_reference::<wheelset::Values>(TIME_REFERENCE).is_none());
    assert!(by_reference::<frame::Values>(TIME_REFERENCE).is_none());
    assert!(by_reference::<bogie::Values>(TIME_REFERENCE).is_none());
    assert!(by_reference::<carbody::Values>(TIME_REFERENCE).is_none());
    assert!(by_reference::<vehicle::Values>(TIME_REFERENCE).is_none());
}

/// On an immovable frame, the bogie on a sampled track against the wheelset FMU's own input
/// ramp (another code path of the same physics).
mod bogie_on_a_track {
    use super::*;
    use crate::model::bogie::{immovable_frame, Bogie, BogieOnTrack, Position, SampledTrack};
    use crate::model::wheelset as model_wheelset;
    use crate::model::{InitialState, WheelsetParams};

    const TIGHT: f64 = 1e-10;

    /// On an immovable frame, over a track whose alignment grows linearly from t = 0, the
    /// front wheelset is the single wheelset FMU's values with the input ramp `track_y = s*t`
    /// (the FMU's generic input ramp, another code path), and the rear one the same ramp started
    /// `2a/v` later.
    #[test]
    fn the_rear_wheelset_meets_the_track_two_semi_wheelbases_later() {
        let (slope, v, t_end) = (2e-3, 83.33, 1.0);
        let params = WheelsetParams::default();
        let track = SampledTrack {
            time: vec![0.0, 10.0],
            y: vec![0.0, slope * 10.0],
            yd: vec![slope, slope],
        };
        let on_track = BogieOnTrack {
            bogie: Bogie::new(params, immovable_frame(), v),
            track: &track,
        };
        let x0 = Bogie::initial_state(&InitialState::default(), &InitialState::default());
        let end = on_track
            .simulate(x0, t_end, 0.01, TIGHT, |_, _| {})
            .unwrap();
        let alone = |start: f64| {
            // The wheelset FMU's values, ramped by its generic input ramp.
            use crate::fmi::model::{by_name, input_index};
            use crate::fmus::wheelset::Values;
            let mut values = Values::default();
            values.v = v;
            let mut solver = Values::solver(TIGHT);
            let mut t = 0.0;
            let held = vec![0.0; inputs::<Values>().count()];
            values
                .integrate(&mut solver, &mut t, start, &held, t_end)
                .unwrap();
            let mut rates = held.clone();
            rates[input_index(by_name::<Values>("track_y").unwrap()).unwrap()] = slope;
            values
                .integrate(&mut solver, &mut t, t_end, &rates, t_end)
                .unwrap();
            values.x
        };
        let delay = on_track.delay();
        assert!((delay - 2.0 * 1.25 / v).abs() < 1e-15);
        // The delay matters at the test's tolerance.
        assert!((alone(0.0)[model_wheelset::Y] - alone(delay)[model_wheelset::Y]).abs() > 1e-6);
        for (at, start) in [(Position::Front, 0.0), (Position::Rear, delay)] {
            let expected = alone(start);
            let got = Bogie::wheelset_state(&end, at);
            assert!(expected[model_wheelset::Y].abs() > 1e-4, "{at:?} moved");
            for i in [model_wheelset::Y, model_wheelset::PSI] {
                assert!(
                    (got[i] - expected[i]).abs() < 1e-8,
                    "{at:?} state {i}: {} vs {}",
                    got[i],
                    expected[i]
                );
            }
        }
    }
}
