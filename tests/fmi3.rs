//! What only the FMI 3.0 functions do: the editions refuse each other's instances, the
//! instantiation token, the independent variable `time`, `creep_law` as an Int32, the adjoint
//! and directional derivatives against each other, the variable dependencies. Their state
//! table is `state_tables::fmi3` (run by tests/state_machine.rs) and their random driver
//! `fuzzing::fmi3` (tests/fuzz.rs), beside the FMI 2.0 twins.
//!
//! The generic implementations of `wheelset_hunting::fmi3::api` are called directly: the
//! exported functions only forward to them (their C signatures are checked against the
//! standard's header by tests/python/test_fmi3.py), and so every model fits in one test.

/// The model of `common`'s FMI 2.0 helpers (unused here but for their FMI 3.0 twin).
type Model = wheelset_hunting::fmus::wheelset::Values;
mod common;

use wheelset_hunting::fmi::base::Kind;

use wheelset_hunting::fmi::model::by_name;
use wheelset_hunting::fmi::model::FmuModel;
use wheelset_hunting::fmi2::types::fmi2Status;
use wheelset_hunting::fmi3::api::*;
use wheelset_hunting::fmi3::model_description::TIME_REFERENCE;
use wheelset_hunting::fmi3::types::fmi3Status::*;
use wheelset_hunting::fmi3::types::*;
use wheelset_hunting::fmus::{bogie, carbody, frame, vehicle, wheelset};

use common::fmi3::*;

#[test]
fn instances_of_one_standard_refuse_the_other_standards_functions() {
    use wheelset_hunting::fmi2::api as fmi2;
    let fmu = instance_in::<wheelset::Values>(Kind::CoSimulation, "S");
    // The FMI 2.0 functions see a live component of another standard: refused and logged.
    let status = unsafe { fmi2::fmi2Terminate::<wheelset::Values>(fmu.c) };
    assert_eq!(status, fmi2Status::fmi2Error);
    assert!(
        fmu.last_message().contains("Fmi3"),
        "{}",
        fmu.last_message()
    );
    // fmi2FreeInstance ignores it: it is still live for the FMI 3.0 functions.
    unsafe { fmi2::fmi2FreeInstance::<wheelset::Values>(fmu.c) };
    assert_eq!(fmu.step(0.0, 1e-3), fmi3OK);
}

#[test]
fn instantiation_checks_its_token_and_refuses_event_mode() {
    type W = wheelset::Values;
    let message = Fmu::<W>::instantiate_with(Kind::CoSimulation, "{not-ours}", false)
        .err()
        .expect("refused");
    assert!(
        message.contains("instantiationToken {not-ours} does not match"),
        "{message}"
    );
    let message = Fmu::<W>::instantiate_with(
        Kind::CoSimulation,
        <W as wheelset_hunting::fmi::model::FmuModel>::guid(),
        true,
    )
    .err()
    .expect("refused");
    assert!(message.contains("hasEventMode"), "{message}");
    // The frame's token is not the wheelset's, nor the carbody's the frame's.
    assert!(Fmu::<frame::Values>::instantiate_with(
        Kind::CoSimulation,
        <W as wheelset_hunting::fmi::model::FmuModel>::guid(),
        false
    )
    .is_err());
    assert!(Fmu::<carbody::Values>::instantiate_with(
        Kind::CoSimulation,
        <frame::Values as wheelset_hunting::fmi::model::FmuModel>::guid(),
        false
    )
    .is_err());
    assert!(Fmu::<vehicle::Values>::instantiate_with(
        Kind::CoSimulation,
        <bogie::Values as wheelset_hunting::fmi::model::FmuModel>::guid(),
        false
    )
    .is_err());
}

#[test]
fn time_is_the_independent_variable() {
    type W = wheelset::Values;
    let fmu = instance_in::<W>(Kind::CoSimulation, "S");
    assert_eq!(fmu.get(TIME_REFERENCE), (fmi3OK, 0.0));
    assert_eq!(fmu.step(0.0, 0.25), fmi3OK);
    assert_eq!(fmu.get(TIME_REFERENCE), (fmi3OK, 0.25));
    let status = unsafe { fmi3SetFloat64::<W>(fmu.c, &TIME_REFERENCE, 1, &1.0, 1) };
    assert_eq!(status, fmi3Error);
    assert!(fmu.last_message().contains("independent"));
    // Values and references must have the same length: all variables are scalars.
    let vr = [by_name::<W>("y").unwrap().vr; 2];
    let mut out = [0.0; 3];
    let status = unsafe { fmi3GetFloat64::<W>(fmu.c, vr.as_ptr(), 2, out.as_mut_ptr(), 3) };
    assert_eq!(status, fmi3Error);
    assert!(
        fmu.last_message().contains("nValues = 3"),
        "{}",
        fmu.last_message()
    );
}

/// `creep_law` is an Int32 in FMI 3.0: fmi3Get/SetInt32 reach it, the Float64 functions
/// refuse it, and the Int32 functions refuse the Float64 variables.
#[test]
fn creep_law_is_an_int32() {
    type W = wheelset::Values;
    let fmu = instance_in::<W>(Kind::CoSimulation, "Init");
    let law = by_name::<W>("creep_law").unwrap().vr;
    let mut n = -1;
    unsafe {
        assert_eq!(fmi3GetInt32::<W>(fmu.c, &law, 1, &mut n, 1), fmi3OK);
        assert_eq!(n, 0);
        assert_eq!(fmi3SetInt32::<W>(fmu.c, &law, 1, &1, 1), fmi3OK);
        assert_eq!(fmi3GetInt32::<W>(fmu.c, &law, 1, &mut n, 1), fmi3OK);
        assert_eq!(n, 1);
        assert_eq!(fmi3SetInt32::<W>(fmu.c, &law, 1, &5, 1), fmi3Error);
        assert_eq!(fmi3SetInt32::<W>(fmu.c, &law, 1, &0, 2), fmi3Error);
        assert!(fmu.last_message().contains("nValues = 2"));
        assert_eq!(fmu.get(law).0, fmi3Error);
        assert!(
            fmu.last_message()
                .contains("creep_law is an Int32 variable, not Float64"),
            "{}",
            fmu.last_message()
        );
        let y = by_name::<W>("y").unwrap().vr;
        assert_eq!(fmi3GetInt32::<W>(fmu.c, &y, 1, &mut n, 1), fmi3Error);
        assert!(fmu
            .last_message()
            .contains("y is a Float64 variable, not Int32"));
        assert_eq!(
            fmi3GetInt32::<W>(fmu.c, &TIME_REFERENCE, 1, &mut n, 1),
            fmi3Error
        );
    }
}

/// The adjoint derivatives are the transposed directional ones, and both are the Jacobian
/// of the model, checked by finite differences of the outputs in the inputs.
#[test]
fn adjoint_derivatives_are_the_transposed_directional_ones() {
    type W = wheelset::Values;
    let fmu = instance_in::<W>(Kind::CoSimulation, "S");
    let inputs: Vec<u32> = ["frame_y", "frame_yd", "frame_psi", "frame_psid", "track_y"]
        .iter()
        .map(|n| by_name::<W>(n).unwrap().vr)
        .collect();
    let knowns: Vec<u32> = ["y", "yd", "psi", "psid"]
        .iter()
        .map(|n| by_name::<W>(n).unwrap().vr)
        .chain(inputs.iter().copied())
        .collect();
    let unknowns: Vec<u32> = [
        "Fy",
        "Fx",
        "frame_force_y",
        "frame_moment_z",
        "der(yd)",
        "der(psid)",
    ]
    .iter()
    .map(|n| by_name::<W>(n).unwrap().vr)
    .collect();
    // Away from the centre, where eq. (4) is smooth.
    for (name, value) in [("frame_y", 1e-3), ("frame_psi", -2e-4), ("frame_yd", 0.01)] {
        let vr = by_name::<W>(name).unwrap().vr;
        assert_eq!(
            unsafe { fmi3SetFloat64::<W>(fmu.c, &vr, 1, &value, 1) },
            fmi3OK
        );
    }
    let (nu, nk) = (unknowns.len(), knowns.len());
    // `product` with the unit seed `i` of `n` values, into `m` values.
    let unit_product = |product: JacobianProduct, n: usize, i: usize, m: usize| -> Vec<f64> {
        let mut seed = vec![0.0; n];
        seed[i] = 1.0;
        let mut out = vec![0.0; m];
        let status = fmu.jacobian_product(product, &unknowns, &knowns, &seed, &mut out);
        assert_eq!(status, fmi3OK);
        out
    };
    let mut by_columns = vec![vec![0.0; nk]; nu];
    for k in 0..nk {
        let column = unit_product(fmi3GetDirectionalDerivative::<W>, nk, k, nu);
        for (row, value) in by_columns.iter_mut().zip(column) {
            row[k] = value;
        }
    }
    for (u, row_of_j) in by_columns.iter().enumerate() {
        let row = unit_product(fmi3GetAdjointDerivative::<W>, nu, u, nk);
        assert_eq!(&row, row_of_j, "row {u}");
    }
    // Mismatched lengths are refused: the adjoint seed has one value per unknown.
    let (seed, mut out) = (vec![0.0; nk], vec![0.0; nk]);
    let status = fmu.jacobian_product(
        fmi3GetAdjointDerivative::<W>,
        &unknowns,
        &knowns,
        &seed,
        &mut out,
    );
    assert_eq!(status, fmi3Error);
    // Against central differences in the inputs (outputs depend on them directly).
    let read = |fmu: &Fmu<W>| -> Vec<f64> { unknowns.iter().map(|&vr| fmu.get(vr).1).collect() };
    for (k, &vr) in knowns.iter().enumerate().skip(4) {
        let x = fmu.get(vr).1;
        let h = 1e-7;
        let set = |value: f64| unsafe { fmi3SetFloat64::<W>(fmu.c, &vr, 1, &value, 1) };
        assert_eq!(set(x + h), fmi3OK);
        let up = read(&fmu);
        assert_eq!(set(x - h), fmi3OK);
        let down = read(&fmu);
        assert_eq!(set(x), fmi3OK);
        for u in 0..nu {
            let fd = (up[u] - down[u]) / (2.0 * h);
            let exact = by_columns[u][k];
            assert!(
                // The truncation error of the differences, where eq. (4) curves.
                (fd - exact).abs() <= 1e-4 * exact.abs().max(1.0),
                "d unknown {u} / d known {k}: {fd} by differences, {exact} analytical"
            );
        }
    }
}

/// The entries of `ModelStructure` in an FMI 3.0 description: (element, value reference,
/// the value references of its `dependencies`), read from the XML text.
fn model_structure(xml: &str) -> Vec<(String, u32, Vec<u32>)> {
    let structure = &xml[xml.find("<ModelStructure>").unwrap()..];
    structure
        .split('<')
        .filter_map(|element| {
            let name = element.split_whitespace().next()?;
            let vr = common::xml_attribute(element, "valueReference")?
                .parse()
                .ok()?;
            let deps = common::xml_attribute(element, "dependencies")
                .unwrap_or_else(|| panic!("{name} {vr} declares no dependencies"));
            let deps = deps
                .split_whitespace()
                .map(|d| d.parse().unwrap())
                .collect();
            Some((name.to_string(), vr, deps))
        })
        .collect()
}

/// What fmi3GetNumberOfVariableDependencies and fmi3GetVariableDependencies give for `vr`:
/// the independents, or the status of a refusal.
fn dependencies_of<M: FmuModel>(fmu: &Fmu<M>, vr: u32) -> Result<Vec<u32>, fmi3Status> {
    let mut n = usize::MAX;
    let status = unsafe { fmi3GetNumberOfVariableDependencies::<M>(fmu.c, vr, &mut n) };
    if status != fmi3OK {
        return Err(status);
    }
    let (mut dependent, mut independents, mut elements, mut kinds) =
        (vec![9; n], vec![u32::MAX; n], vec![9; n], vec![0; n]);
    let status = unsafe {
        fmi3GetVariableDependencies::<M>(
            fmu.c,
            vr,
            dependent.as_mut_ptr(),
            independents.as_mut_ptr(),
            elements.as_mut_ptr(),
            kinds.as_mut_ptr(),
            n,
        )
    };
    assert_eq!(status, fmi3OK, "vr {vr}: {}", fmu.last_message());
    // Scalars: element index 0, the whole variable; and no structure is claimed.
    assert_eq!((dependent, elements), (vec![0; n], vec![0; n]));
    assert_eq!(kinds, vec![fmi3Dependent; n]);
    Ok(independents)
}

/// The standard's section on `fmi3GetVariableDependencies`: before
/// `fmi3ExitInitializationMode` the initial dependencies (`InitialUnknown`), after it the
/// run-time ones (`Output`, `ContinuousStateDerivative`, `EventIndicator`). Every entry of
/// each model's generated description, in both phases and both interface types.
fn dependencies_follow_the_model_structure<M: FmuModel>() {
    let xml = wheelset_hunting::fmi3::model_description::model_description::<M>();
    let entries = model_structure(&xml);
    let indicators = entries.iter().filter(|e| e.0 == "EventIndicator").count();
    assert_eq!(indicators, M::EVENT_INDICATORS);
    let initial = |e: &(String, u32, Vec<u32>)| e.0 == "InitialUnknown";
    for (kind, codes) in [
        (Kind::CoSimulation, ["I", "Init", "S", "T"]),
        (Kind::ModelExchange, ["I", "Init", "Cont", "T"]),
    ] {
        for code in codes {
            let fmu = instance_in::<M>(kind, code);
            let phase_initial = matches!(code, "I" | "Init");
            for entry in entries.iter().filter(|e| initial(e) == phase_initial) {
                assert_eq!(
                    dependencies_of(&fmu, entry.1).as_ref(),
                    Ok(&entry.2),
                    "{kind:?} {code}: {} {}",
                    entry.0,
                    entry.1
                );
            }
            // A variable with no entry of this phase is refused, with the reason.
            let listed = |vr: u32| {
                entries
                    .iter()
                    .any(|e| e.1 == vr && initial(e) == phase_initial)
            };
            for var in M::variables().iter().filter(|v| !listed(v.vr)) {
                assert_eq!(
                    dependencies_of(&fmu, var.vr),
                    Err(fmi3Error),
                    "{}",
                    var.name
                );
                assert!(
                    fmu.last_message().contains(var.name),
                    "{}",
                    fmu.last_message()
                );
            }
        }
    }
}

#[test]
fn variable_dependencies_are_those_of_the_model_structure() {
    dependencies_follow_the_model_structure::<wheelset::Values>();
    dependencies_follow_the_model_structure::<frame::Values>();
    dependencies_follow_the_model_structure::<bogie::Values>();
    dependencies_follow_the_model_structure::<carbody::Values>();
    dependencies_follow_the_model_structure::<vehicle::Values>();
}

/// The event indicators' dependencies, derived by perturbation, against their definitions:
/// the lateral dampers' stroke is y - frame_y, the flange's |y - track_y| - clearance.
#[test]
fn event_indicators_depend_on_what_their_switching_functions_read() {
    type W = wheelset::Values;
    let fmu = instance_in::<W>(Kind::ModelExchange, "Cont");
    let vr = |name| by_name::<W>(name).unwrap().vr;
    let sorted = |mut v: Vec<u32>| {
        v.sort_unstable();
        v
    };
    assert_eq!(
        dependencies_of(&fmu, vr("switching.damper_y_stroke")),
        Ok(sorted(vec![vr("y"), vr("frame_y")]))
    );
    assert_eq!(
        dependencies_of(&fmu, vr("switching.flange")),
        Ok(sorted(vec![vr("y"), vr("track_y")]))
    );
}

/// As in FMI 2.0: at 1e15 s a double resolves 0.125 s, and a step of 1 ms is refused with
/// that reason instead of returning OK without moving the time.
#[test]
fn a_step_below_the_resolution_of_the_time_is_refused() {
    type W = wheelset::Values;
    let fmu = Fmu::<W>::instantiate(Kind::CoSimulation);
    unsafe {
        assert_eq!(
            fmi3EnterInitializationMode::<W>(fmu.c, true, 1e-8, 1e15, false, 0.0),
            fmi3OK
        );
        assert_eq!(fmi3ExitInitializationMode::<W>(fmu.c), fmi3OK);
    }
    let y = by_name::<W>("y").unwrap().vr;
    let before = fmu.get(y);
    assert_eq!(fmu.step(1e15, 1e-3), fmi3Error);
    assert!(
        fmu.last_message().contains("resolves only"),
        "{}",
        fmu.last_message()
    );
    assert_eq!(fmu.get(TIME_REFERENCE), (fmi3OK, 1e15));
    assert_eq!(fmu.get(y), before);
}

/// The serialized state of an FMI 2.0 instance with an input derivative set
/// (`fmi2SetRealInputDerivatives(v, 1, 1000)`) was accepted by an FMI 3.0 instance of the
/// same library, whose steps then ramped `v` with no function to stop it. Such a state is
/// refused with the reason; the same state without the derivative is accepted.
#[test]
fn an_fmi3_instance_refuses_a_state_with_fmi2_input_derivatives() {
    use wheelset_hunting::fmi2::api as two;
    use wheelset_hunting::fmi2::types::*;
    type W = wheelset::Values;
    let v = by_name::<W>("v").unwrap().vr;
    let serialized = |rate: f64| -> Vec<u8> {
        let guid = <W as wheelset_hunting::fmi::model::FmuModel>::guid();
        let callbacks = fmi2CallbackFunctions::SILENT;
        unsafe {
            let c = common::instantiate_c(c"fmi2", fmi2CoSimulation, guid, &callbacks, false);
            assert!(!c.is_null());
            assert_eq!(two::fmi2EnterInitializationMode::<W>(c), fmi2Status::fmi2OK);
            assert_eq!(two::fmi2ExitInitializationMode::<W>(c), fmi2Status::fmi2OK);
            let status = two::fmi2SetRealInputDerivatives::<W>(c, &v, 1, &1, &rate);
            assert_eq!(status, fmi2Status::fmi2OK);
            let mut state = std::ptr::null_mut();
            assert_eq!(two::fmi2GetFMUstate::<W>(c, &mut state), fmi2Status::fmi2OK);
            let mut size = 0;
            let status = two::fmi2SerializedFMUstateSize::<W>(c, state, &mut size);
            assert_eq!(status, fmi2Status::fmi2OK);
            let mut bytes = vec![0u8; size];
            let status = two::fmi2SerializeFMUstate::<W>(c, state, bytes.as_mut_ptr().cast(), size);
            assert_eq!(status, fmi2Status::fmi2OK);
            two::fmi2FreeInstance::<W>(c);
            bytes
        }
    };
    let fmu = Fmu::<W>::instantiate(Kind::CoSimulation);
    let deserialize = |bytes: &[u8]| unsafe {
        let mut state = std::ptr::null_mut();
        fmi3DeserializeFMUState::<W>(fmu.c, bytes.as_ptr(), bytes.len(), &mut state)
    };
    assert_eq!(deserialize(&serialized(1000.0)), fmi3Error);
    assert!(
        fmu.last_message().contains("input derivatives"),
        "{}",
        fmu.last_message()
    );
    assert_eq!(deserialize(&serialized(0.0)), fmi3OK);
}

/// The accessors of the types the models have no variables of check `nValues` against the
/// references as the Float64 and Int32 ones do: no references but three values was OK.
#[test]
fn accessors_of_absent_types_check_the_number_of_values() {
    type W = wheelset::Values;
    let fmu = Fmu::<W>::instantiate(Kind::CoSimulation);
    let mut values = [0i64; 3];
    let refs: [u32; 0] = [];
    let status =
        unsafe { fmi3GetInt64::<W>(fmu.c, refs.as_ptr(), 0, values.as_mut_ptr(), values.len()) };
    assert_eq!(status, fmi3Error);
    assert!(
        fmu.last_message().contains("nValues = 3"),
        "{}",
        fmu.last_message()
    );
    let mut sizes = [0usize; 3];
    let mut binaries = [std::ptr::null(); 3];
    let status = unsafe {
        fmi3GetBinary::<W>(
            fmu.c,
            refs.as_ptr(),
            0,
            sizes.as_mut_ptr(),
            binaries.as_mut_ptr(),
            3,
        )
    };
    assert_eq!(status, fmi3Error);
    // Matching lengths with no references are still a call that does nothing.
    let status = unsafe { fmi3GetInt64::<W>(fmu.c, refs.as_ptr(), 0, values.as_mut_ptr(), 0) };
    assert_eq!(status, fmi3OK);
}

/// An FMI 3.0 refusal names the states as FMI 3.0 does; it said "not allowed in state
/// InitializationMode (allowed in: StepComplete)", FMI 2.0's names.
#[test]
fn fmi3_refusals_name_the_fmi3_modes() {
    type W = wheelset::Values;
    let fmu = Fmu::<W>::instantiate(Kind::CoSimulation);
    assert_eq!(fmu.init(), fmi3OK);
    assert_eq!(fmu.step(0.0, 1e-3), fmi3Error);
    let message = fmu.last_message();
    assert!(
        message.contains("not allowed in state Initialization Mode (allowed in: Step Mode)"),
        "{message}"
    );
}
