//! The seeded random driver of the FMI 3.0 functions, beside the FMI 2.0 one of [`super`].
#![allow(dead_code)]

use wheelset_hunting::fmi::base::Kind;
use wheelset_hunting::fmi::model::FmuModel;

use wheelset_hunting::fmi3::api::*;
use wheelset_hunting::fmi3::model_description::TIME_REFERENCE;
use wheelset_hunting::fmi3::types::fmi3Status::*;
use wheelset_hunting::fmi3::types::*;
use wheelset_hunting::fmus::wheelset;

use crate::common::fmi3::*;

/// A seeded random driver of the FMI 3.0 functions, in the way `fuzzing` drives the FMI 2.0
/// ones: random calls with random arguments on instances of both interfaces; nothing may
/// panic (the guard would log "internal error") and a clean run must work afterwards.
pub fn random_fmi3_call_sequences_never_panic() {
    let _alone = super::ALONE
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner());
    type W = wheelset::Values;
    let calls: usize = std::env::var("FUZZ_CALLS")
        .ok()
        .and_then(|n| n.parse().ok())
        .unwrap_or(20_000);
    let mut seed: u64 = 0x9e37_79b9_7f4a_7c15;
    let mut next = move || {
        seed ^= seed >> 12;
        seed ^= seed << 25;
        seed ^= seed >> 27;
        seed.wrapping_mul(0x2545_f491_4f6c_dd1d)
    };
    let numbers = [
        0.0,
        -1.0,
        1e-3,
        0.5,
        83.3,
        f64::NAN,
        f64::INFINITY,
        -1e300,
        5e-324,
    ];
    let vrs: Vec<u32> = W::variables()
        .iter()
        .map(|v| v.vr)
        .chain([TIME_REFERENCE, 12345, u32::MAX])
        .collect();
    let table = table::<W>();
    for round in 0..calls / 200 {
        let kind = if round % 2 == 0 {
            Kind::CoSimulation
        } else {
            Kind::ModelExchange
        };
        let fmu = Fmu::<W>::instantiate(kind);
        let mut t = 0.0;
        for _ in 0..200 {
            let r = next();
            let pick = |k: u64| (r >> (8 * k)) as usize;
            let vr = vrs[pick(1) % vrs.len()];
            let x = numbers[pick(2) % numbers.len()];
            unsafe {
                match r % 8 {
                    0 => {
                        (table[pick(3) % table.len()].3)(&fmu);
                    }
                    1 => {
                        fmi3SetFloat64::<W>(fmu.c, &vr, 1, &x, 1);
                    }
                    2 => {
                        // Issue 26: never a value that is not finite with OK.
                        let (status, value) = fmu.get(vr);
                        assert!(status != fmi3OK || value.is_finite(), "vr {vr}: {value}");
                        let mut derivatives = [0.0; 16];
                        let n = W::nominals().len();
                        if fmi3GetContinuousStateDerivatives::<W>(
                            fmu.c,
                            derivatives.as_mut_ptr(),
                            n,
                        ) == fmi3OK
                        {
                            assert!(derivatives[..n].iter().all(|d| d.is_finite()));
                        }
                    }
                    3 => {
                        let h = [1e-3, 0.1, x][pick(3) % 3];
                        if fmu.step(t, h) == fmi3OK {
                            t += h;
                        }
                    }
                    4 => {
                        fmi3EnterInitializationMode::<W>(fmu.c, pick(3) % 2 == 0, x, 0.0, false, x);
                    }
                    5 => {
                        let n = pick(3) % 4;
                        let values = vec![x; n];
                        fmi3SetContinuousStates::<W>(fmu.c, values.as_ptr(), n);
                    }
                    6 => {
                        // Damaged serialized states.
                        let mut s: fmi3FMUState = std::ptr::null_mut();
                        if fmi3GetFMUState::<W>(fmu.c, &mut s) == fmi3OK {
                            let mut bytes = fmu.serialize(s);
                            let i = pick(3) % bytes.len();
                            bytes[i] ^= 1 << (pick(4) % 8);
                            let mut copy = s;
                            fmi3DeserializeFMUState::<W>(
                                fmu.c,
                                bytes.as_ptr(),
                                bytes.len(),
                                &mut copy,
                            );
                            fmi3SetFMUState::<W>(fmu.c, s);
                            fmi3FreeFMUState::<W>(fmu.c, &mut s);
                        }
                    }
                    _ => {
                        fmi3Reset::<W>(fmu.c);
                        t = 0.0;
                    }
                }
            }
        }
        let log = fmu.log.lock().unwrap();
        assert!(
            log.iter().all(|(_, _, m)| !m.contains("internal error")),
            "a call panicked"
        );
    }
    // A clean run after all that.
    let fmu = instance_in::<W>(Kind::CoSimulation, "S");
    for k in 0..100 {
        assert_eq!(fmu.step(k as f64 * 1e-3, 1e-3), fmi3OK);
    }
}
