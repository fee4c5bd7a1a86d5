//! Writes the seed corpus of the coverage-guided fuzzers (tests/fuzz): genuine serialized
//! states of the five models in several states, for `deserialize_state`, and a few call
//! sequences that reach deep into a run, for `call_sequences`.
//!
//! usage: fuzz-seeds DIR   (writes DIR/deserialize_state/* and DIR/call_sequences/*)

use std::ffi::CString;
use std::path::Path;

use wheelset_hunting::fmi::fmu_state::{payload, serialize};
use wheelset_hunting::fmi::guard;
use wheelset_hunting::fmi::model::FmuModel;
use wheelset_hunting::fmi2::api;

use wheelset_hunting::fmi2::types::*;
use wheelset_hunting::fmus::{bogie, carbody, frame, vehicle, wheelset};

/// Serialized states of model `M` after `steps` steps (none: before initialization; Model
/// Exchange: initialized, no steps).
fn states<M: FmuModel>(kind: fmi2Type, steps: Option<usize>) -> Vec<u8> {
    let guid = CString::new(<M as wheelset_hunting::fmi::model::FmuModel>::guid()).unwrap();
    let callbacks = fmi2CallbackFunctions::SILENT;
    unsafe {
        let c = api::fmi2Instantiate::<M>(
            c"seed".as_ptr(),
            kind,
            guid.as_ptr(),
            std::ptr::null(),
            &callbacks,
            0,
            0,
        );
        assert!(!c.is_null());
        if let Some(steps) = steps {
            assert_eq!(api::fmi2EnterInitializationMode::<M>(c), fmi2Status::fmi2OK);
            assert_eq!(api::fmi2ExitInitializationMode::<M>(c), fmi2Status::fmi2OK);
            for i in (0..steps).filter(|_| kind == fmi2CoSimulation) {
                let status = api::fmi2DoStep::<M>(c, i as f64 * 1e-3, 1e-3, 1);
                assert_eq!(status, fmi2Status::fmi2OK);
            }
        }
        let bytes = guard::inspect::<M, _>(c, |i| serialize(&i.sim)).unwrap();
        api::fmi2FreeInstance::<M>(c);
        bytes
    }
}

fn write(dir: &Path, name: &str, bytes: &[u8]) {
    std::fs::write(dir.join(name), bytes).expect("write a seed");
}

fn main() {
    let dir = std::env::args().nth(1).expect("usage: fuzz-seeds DIR");
    let dir = Path::new(&dir);
    let states_dir = dir.join("deserialize_state");
    let calls_dir = dir.join("call_sequences");
    std::fs::create_dir_all(&states_dir).unwrap();
    std::fs::create_dir_all(&calls_dir).unwrap();
    // deserialize_state: flags byte (model bits 0, 3 and 4, interface, sealed) + bytes.
    for (kind_bit, kind) in [(0u8, fmi2CoSimulation), (2, fmi2ModelExchange)] {
        for (tag, steps) in [("new", None), ("run", Some(3))] {
            for (model, bytes) in [
                (0u8, states::<wheelset::Values>(kind, steps)),
                (1, states::<frame::Values>(kind, steps)),
                (8, states::<bogie::Values>(kind, steps)),
                (9, states::<carbody::Values>(kind, steps)),
                (16, states::<vehicle::Values>(kind, steps)),
            ] {
                let sealed = [&[model | kind_bit | 4][..], payload(&bytes).unwrap()].concat();
                let whole = [&[model | kind_bit][..], &bytes[..]].concat();
                let name = format!("m{model}_k{kind_bit}_{tag}");
                write(&states_dir, &format!("{name}_sealed"), &sealed);
                write(&states_dir, &format!("{name}_whole"), &whole);
            }
        }
    }
    // call_sequences: instantiate (op 0: model, kind, logging), set up (2), initialize (3, 4),
    // steps (7), get/serialize/deserialize/set/free states (17, 20, 21, 18, 19), reads (11).
    let run: &[u8] = &[
        0, 0, 0, 1, // a wheelset CS instance
        3, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, //
        4, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, //
        7, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, //
        17, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 2, //
        20, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 2, 0, 1, //
        21, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 3, 0, //
        18, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 2, //
        11, 0, 0, 3, 1, 2, 3, 40, 41, 42, 0, 0, 0, 0, 0, 0, 1, 1, //
        19, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 2, //
    ];
    write(&calls_dir, "wheelset_run_and_states", run);
    let mut two = run.to_vec();
    two.extend_from_slice(&[0, 1, 0, 0, 32, 1, 1, 0]); // a frame instance beside it
    two.extend_from_slice(&run[4..]);
    write(&calls_dir, "wheelset_and_frame", &two);
    let mut bogie = run.to_vec();
    bogie[1] = 2; // the same calls on a monolithic bogie instance
    write(&calls_dir, "bogie_run_and_states", &bogie);
    let mut carbody = run.to_vec();
    carbody[1] = 3; // and on a carbody instance
    write(&calls_dir, "carbody_run_and_states", &carbody);
    let mut vehicle = run.to_vec();
    vehicle[1] = 4; // and on a vehicle instance
    write(&calls_dir, "vehicle_run_and_states", &vehicle);
    let me: &[u8] = &[
        0, 0, 1, 0, 3, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 4, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0,
        0, 0, 0, 0, 23, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 2, 25, 0, 0, 5, 0, 0, 0, 0,
        0, 0, 4, 5, 2, 2, 2, 0, 0, 0, 26, 0, 0, 5, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 0,
    ];
    write(&calls_dir, "model_exchange", me);
    println!("seeds written to {}", dir.display());
}
