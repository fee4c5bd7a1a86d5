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
use wheelset_hunting::fmi2::types::fmi2Status;
use wheelset_hunting::fmi3::api::*;
use wheelset_hunting::fmi3::model_description::TIME_REFERENCE;
use wheelset_hunting::fmi3::types::fmi3Status::*;
use wheelset_hunting::fmi3::types::*;
use wheelset_hunting::fmus::{frame, wheelset};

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
    // The frame's token is not the wheelset's.
    assert!(Fmu::<frame::Values>::instantiate_with(
        Kind::CoSimulation,
        <W as wheelset_hunting::fmi::model::FmuModel>::guid(),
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

/// `fmi3GetVariableDependencies` gives the run-time dependencies of `ModelStructure`.
#[test]
fn variable_dependencies_are_those_of_the_model_structure() {
    type W = wheelset::Values;
    let fmu = instance_in::<W>(Kind::CoSimulation, "S");
    let xml = wheelset_hunting::fmi3::model_description::model_description::<W>();
    let fy = by_name::<W>("Fy").unwrap().vr;
    let mut n = 0;
    assert_eq!(
        unsafe { fmi3GetNumberOfVariableDependencies::<W>(fmu.c, fy, &mut n) },
        fmi3OK
    );
    let (mut dependent, mut independents, mut elements, mut kinds) =
        (vec![9; n], vec![0u32; n], vec![9; n], vec![0; n]);
    let status = unsafe {
        fmi3GetVariableDependencies::<W>(
            fmu.c,
            fy,
            dependent.as_mut_ptr(),
            independents.as_mut_ptr(),
            elements.as_mut_ptr(),
            kinds.as_mut_ptr(),
            n,
        )
    };
    assert_eq!(status, fmi3OK);
    let listed = independents
        .iter()
        .map(u32::to_string)
        .collect::<Vec<_>>()
        .join(" ");
    assert!(
        xml.contains(&format!(
            "<Output valueReference=\"{fy}\" dependencies=\"{listed}\""
        )),
        "{listed}"
    );
    assert_eq!(dependent, vec![0; n]);
    assert_eq!(kinds, vec![fmi3Dependent; n]);
    // A parameter has no run-time dependencies to ask for.
    let m0 = by_name::<W>("m0").unwrap().vr;
    assert_eq!(
        unsafe { fmi3GetNumberOfVariableDependencies::<W>(fmu.c, m0, &mut n) },
        fmi3Error
    );
}
