//! Target (a): the bytes given to `fmi2DeSerializeFMUstate`, for the five models and both
//! interfaces. Input: model (bit 4: the vehicle, whatever bits 0 and 3 say; else bit 0 alone:
//! the frame; bit 3 alone: the monolithic bogie; both: the carbody; neither: the wheelset),
//! interface (bit 1) and sealing (bit 2) in the first byte,
//! then the bytes. Sealed bytes get a correct header and checksum around them, so that the fuzzer
//! reaches the decoder and the consistency checks behind the checksum.
//!
//! Bytes that are accepted must give a state that is whole: it can be set, serialized again
//! to bytes that are accepted again and serialize the same, and the instance can still be
//! reset. Bytes that are refused must leave no state behind.
#![no_main]

use libfuzzer_sys::fuzz_target;
use wheelset_hunting::fmi::fmu_state::seal;
use wheelset_hunting::fmi2::types::fmi2Status::*;
use wheelset_hunting::fmi2::types::*;
use wheelset_hunting_fuzz::{
    check, deserialize_into, dispatch, instantiate, Bogie, Bytes, Carbody, Frame, Vehicle, Wheelset,
};

unsafe fn deserialize(model: u8, c: fmi2Component, bytes: &[u8]) -> (fmi2Status, fmi2FMUstate) {
    let mut state: fmi2FMUstate = std::ptr::null_mut();
    let status = deserialize_into(model, c, bytes, &mut state);
    (status, state)
}

unsafe fn serialize(model: u8, c: fmi2Component, state: fmi2FMUstate) -> Vec<u8> {
    let mut size = 0;
    assert_eq!(
        dispatch!(model, fmi2SerializedFMUstateSize(c, state, &mut size)),
        fmi2OK
    );
    let mut bytes = vec![0u8; size];
    let status = dispatch!(
        model,
        fmi2SerializeFMUstate(c, state, bytes.as_mut_ptr() as *mut fmi2Byte, size)
    );
    assert_eq!(status, fmi2OK);
    bytes
}

fuzz_target!(|data: &[u8]| {
    let mut input = Bytes(data);
    let flags = input.byte();
    let model = if flags & 16 != 0 {
        4
    } else {
        (flags & 1) | (((flags >> 3) & 1) << 1)
    };
    let kind = if flags & 2 == 0 {
        fmi2CoSimulation
    } else {
        fmi2ModelExchange
    };
    let bytes = match (flags & 4 != 0, model) {
        (false, _) => input.0.to_vec(),
        (true, 0) => seal::<Wheelset>(input.0),
        (true, 1) => seal::<Frame>(input.0),
        (true, 2) => seal::<Bogie>(input.0),
        (true, 3) => seal::<Carbody>(input.0),
        (true, _) => seal::<Vehicle>(input.0),
    };
    let c = instantiate(model, kind, false);
    unsafe {
        let (status, mut state) = deserialize(model, c, &bytes);
        if status == fmi2OK {
            assert!(!state.is_null());
            assert_eq!(dispatch!(model, fmi2SetFMUstate(c, state)), fmi2OK);
            let again = serialize(model, c, state);
            let (status, mut copy) = deserialize(model, c, &again);
            assert_eq!(status, fmi2OK, "a state's own bytes are refused");
            assert_eq!(serialize(model, c, copy), again);
            // The restored instance answers whatever it is asked, within the standard. (No
            // step: a state may hold parameters that make the model stiff, and the
            // integrator's work is call_sequences' business.)
            let mut values = [0.0; 8];
            let refs: Vec<u32> = (0..8).collect();
            check(dispatch!(
                model,
                fmi2GetReal(c, refs.as_ptr(), 8, values.as_mut_ptr())
            ));
            assert_eq!(dispatch!(model, fmi2FreeFMUstate(c, &mut copy)), fmi2OK);
            assert_eq!(dispatch!(model, fmi2FreeFMUstate(c, &mut state)), fmi2OK);
        } else {
            assert!(state.is_null(), "a refused state was stored");
        }
        // Never locked: reset works in every state the instance can be in.
        assert_eq!(dispatch!(model, fmi2Reset(c)), fmi2OK);
        dispatch!(model, fmi2FreeInstance(c));
    }
});
