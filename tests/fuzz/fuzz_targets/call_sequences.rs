//! Target (b): an interpreter of call sequences over the whole C API of the three FMUs in
//! one process, in both standards (an instance made by the FMI 3.0 functions gets FMI 2.0 calls
//! too, which must refuse it, and the other way round). Each byte group is one call: which function, on which of up to four instances
//! (of either model, either interface, or one already freed), with which model's function
//! (a wheelset call on a frame instance is a foreign pointer), and arguments that cross
//! between instances and models: FMU-state handles, serialized bytes (possibly damaged),
//! null and misaligned pointers, wrong lengths, special reals.
//!
//! Checked on every call: no fmi2Fatal or fmi2Pending, no value that is not finite returned
//! with OK, every log message formatted by "%s" and none reporting a panic; AddressSanitizer and LeakSanitizer check every access and that
//! nothing outlives the instances freed at the end.
#![no_main]

use std::ffi::c_char;

use libfuzzer_sys::fuzz_target;
use wheelset_hunting::fmi2::types::fmi2Status::*;
use wheelset_hunting::fmi2::types::*;
use wheelset_hunting::fmi3::types::fmi3Status;
use wheelset_hunting_fuzz::{
    check, deserialize_into, dispatch, dispatch3, instantiate, instantiate3, Bytes, CALL_BACK_INTO,
    MODELS,
};

struct Session {
    /// (model, component, live, made by the FMI 3.0 functions).
    instances: Vec<(u8, fmi2Component, bool, bool)>,
    /// Handles as the FMUs gave them, never removed (freed ones stay as stale handles).
    states: Vec<fmi2FMUstate>,
    blobs: Vec<Vec<u8>>,
    time: f64,
}

impl Session {
    fn instance(&self, input: &mut Bytes) -> Option<(u8, fmi2Component)> {
        if self.instances.is_empty() {
            return None;
        }
        let (model, c, _, _) = self.instances[input.below(self.instances.len())];
        // Mostly the instance's own model; sometimes another one's function.
        let model = if input.below(8) == 0 {
            (model + 1 + input.below(MODELS as usize - 1) as u8) % MODELS
        } else {
            model
        };
        Some((model, c))
    }

    fn handle(&self, input: &mut Bytes) -> fmi2FMUstate {
        match input.below(8) {
            0 => std::ptr::null_mut(),
            // Not a handle at all: an address into the blob list, misaligned or not.
            1 => (self.blobs.as_ptr() as usize + input.below(3)) as fmi2FMUstate,
            _ if self.states.is_empty() => std::ptr::null_mut(),
            _ => self.states[input.below(self.states.len())],
        }
    }

    fn blob(&self, input: &mut Bytes) -> Vec<u8> {
        let mut bytes = if self.blobs.is_empty() {
            vec![]
        } else {
            self.blobs[input.below(self.blobs.len())].clone()
        };
        match input.below(4) {
            0 if !bytes.is_empty() => {
                let k = input.below(bytes.len());
                bytes[k] ^= 1 << input.below(8);
            }
            1 => bytes.truncate(input.below(bytes.len() + 1)),
            2 => bytes.extend_from_slice(input.take(8)),
            _ => {}
        }
        bytes
    }

    unsafe fn call(&mut self, input: &mut Bytes) {
        let op = input.byte();
        if op.is_multiple_of(32) || self.instances.is_empty() {
            if self.instances.len() < 4 {
                let model = input.byte() % MODELS;
                let kind = if input.byte() & 1 == 0 {
                    fmi2CoSimulation
                } else {
                    fmi2ModelExchange
                };
                let logging = input.below(4) == 0;
                let fmi3 = input.below(3) == 0;
                let c = if fmi3 {
                    instantiate3(model, kind, logging)
                } else {
                    instantiate(model, kind, logging)
                };
                self.instances.push((model, c, true, fmi3));
            }
            return;
        }
        let Some((model, c)) = self.instance(input) else {
            return;
        };
        let n = input.below(6);
        // Every value reference of both tables, and some beyond them.
        let refs: Vec<u32> = (0..6).map(|_| input.below(100) as u32).collect();
        let reals: Vec<f64> = (0..6).map(|_| input.real()).collect();
        let mut out = [0.0f64; 6];
        let null = input.below(10) == 0;
        let refs_ptr = if null {
            std::ptr::null()
        } else {
            refs.as_ptr()
        };
        let out_ptr = if input.below(10) == 0 {
            std::ptr::null_mut()
        } else {
            out.as_mut_ptr()
        };
        let status = match op % 32 {
            1 => {
                let k = self.instances.iter().position(|i| i.1 == c).unwrap();
                // Mostly its own standard's function, which frees it; the other standard's
                // must leave it live.
                let own = self.instances[k].3;
                let with_fmi3 = if input.below(8) == 0 { !own } else { own };
                if with_fmi3 == own && self.instances[k].0 == model {
                    self.instances[k].2 = false;
                }
                if with_fmi3 {
                    dispatch3!(model, fmi3FreeInstance(c));
                } else {
                    dispatch!(model, fmi2FreeInstance(c));
                }
                if !self.instances[k].2 && input.below(2) == 0 {
                    // Forget it, so that new instances can come; otherwise keep it as a
                    // dangling component for later calls.
                    self.instances.swap_remove(k);
                }
                fmi2OK
            }
            2 => {
                let tolerance = input.real();
                let stop = input.real();
                dispatch!(
                    model,
                    fmi2SetupExperiment(c, input.byte() as i32 & 1, tolerance, 0.0, 1, stop)
                )
            }
            3 => dispatch!(model, fmi2EnterInitializationMode(c)),
            4 => dispatch!(model, fmi2ExitInitializationMode(c)),
            5 => dispatch!(model, fmi2Terminate(c)),
            6 => {
                self.time = 0.0;
                dispatch!(model, fmi2Reset(c))
            }
            7..=10 => {
                const STEPS: [f64; 8] = [1e-3, 1e-2, 1e-3, 0.1, 0.0, -1e-3, f64::NAN, 1e-310];
                let h = STEPS[input.below(STEPS.len())];
                let t = if input.below(8) == 0 {
                    input.real()
                } else {
                    self.time
                };
                let status = dispatch!(model, fmi2DoStep(c, t, h, 1));
                if status == fmi2OK {
                    self.time = t + h;
                }
                status
            }
            11 | 12 => dispatch!(model, fmi2GetReal(c, refs_ptr, n, out_ptr)),
            13 => dispatch!(model, fmi2SetReal(c, refs_ptr, n, reals.as_ptr())),
            14 => {
                // Whole numbers in and around creep_law's range.
                let integers: Vec<i32> = (0..6).map(|_| input.below(4) as i32 - 1).collect();
                let mut got = [0i32; 6];
                if input.below(2) == 0 {
                    dispatch!(model, fmi2SetInteger(c, refs_ptr, n, integers.as_ptr()))
                } else {
                    dispatch!(model, fmi2GetInteger(c, refs_ptr, n, got.as_mut_ptr()))
                }
            }
            15 => {
                let orders: Vec<i32> = (0..6).map(|_| input.below(4) as i32 - 1).collect();
                dispatch!(
                    model,
                    fmi2SetRealInputDerivatives(c, refs_ptr, n, orders.as_ptr(), reals.as_ptr())
                )
            }
            16 => {
                let orders: Vec<i32> = (0..6).map(|_| input.below(3) as i32).collect();
                dispatch!(
                    model,
                    fmi2GetRealOutputDerivatives(c, refs_ptr, n, orders.as_ptr(), out_ptr)
                )
            }
            17 => {
                let mut slot = self.handle(input);
                let status = dispatch!(model, fmi2GetFMUstate(c, &mut slot));
                if status == fmi2OK {
                    self.states.push(slot);
                }
                status
            }
            18 => dispatch!(model, fmi2SetFMUstate(c, self.handle(input))),
            19 => {
                let mut slot = self.handle(input);
                dispatch!(model, fmi2FreeFMUstate(c, &mut slot))
            }
            20 => {
                let state = self.handle(input);
                let mut size = 0usize;
                let status = dispatch!(model, fmi2SerializedFMUstateSize(c, state, &mut size));
                if status == fmi2OK {
                    let mut buffer = vec![0 as c_char; size];
                    let offer = if input.below(8) == 0 { size / 2 } else { size };
                    let status = dispatch!(
                        model,
                        fmi2SerializeFMUstate(c, state, buffer.as_mut_ptr(), offer)
                    );
                    if status == fmi2OK {
                        self.blobs.push(buffer.iter().map(|&b| b as u8).collect());
                    }
                }
                status
            }
            21 => {
                let bytes = self.blob(input);
                let mut slot = self.handle(input);
                let status = deserialize_into(model, c, &bytes, &mut slot);
                if status == fmi2OK {
                    self.states.push(slot);
                }
                status
            }
            22 => dispatch!(
                model,
                fmi2GetDirectionalDerivative(
                    c,
                    refs_ptr,
                    n,
                    refs.as_ptr(),
                    n,
                    reals.as_ptr(),
                    out_ptr
                )
            ),
            23 => match input.below(3) {
                0 => dispatch!(model, fmi2EnterEventMode(c)),
                1 => {
                    let mut info = fmi2EventInfo::default();
                    dispatch!(model, fmi2NewDiscreteStates(c, &mut info))
                }
                _ => dispatch!(model, fmi2EnterContinuousTimeMode(c)),
            },
            24 => dispatch!(model, fmi2SetTime(c, reals[0])),
            25 => dispatch!(model, fmi2SetContinuousStates(c, reals.as_ptr(), n)),
            26 => match input.below(3) {
                0 => dispatch!(model, fmi2GetDerivatives(c, out_ptr, n)),
                1 => dispatch!(model, fmi2GetEventIndicators(c, out_ptr, n)),
                _ => dispatch!(model, fmi2GetContinuousStates(c, out_ptr, n)),
            },
            27 => {
                let (mut a, mut b) = (0, 0);
                dispatch!(model, fmi2CompletedIntegratorStep(c, 1, &mut a, &mut b))
            }
            28 => {
                let kind = input.below(5) as u32;
                let (mut s, mut r, mut b) = (fmi2OK, 0.0, 0);
                match input.below(3) {
                    0 => dispatch!(model, fmi2GetStatus(c, kind, &mut s)),
                    1 => dispatch!(model, fmi2GetRealStatus(c, kind, &mut r)),
                    _ => dispatch!(model, fmi2GetBooleanStatus(c, kind, &mut b)),
                }
            }
            29 => {
                let names = [
                    c"logCalls".as_ptr(),
                    c"logIntegrator".as_ptr(),
                    c"%s%n".as_ptr(),
                ];
                let k = input.below(4);
                dispatch!(
                    model,
                    fmi2SetDebugLogging(c, input.byte() as i32 & 1, k, names.as_ptr())
                )
            }
            30 => self.call3(model, c, input, &refs, &reals),
            _ => {
                // The next message of any instance calls back into this one.
                CALL_BACK_INTO.store(c, std::sync::atomic::Ordering::SeqCst);
                fmi2OK
            }
        };
        check(status);
        // Issue 26: a getter or derivative never returns a value that is not finite with OK.
        let fills_out = matches!(op % 32, 11 | 12 | 16 | 22 | 26);
        if status == fmi2OK && fills_out && !out_ptr.is_null() {
            assert!(out[..n].iter().all(|x| x.is_finite()), "{:?}", &out[..n]);
        }
    }

    /// One FMI 3.0 call on `c`, with the same kinds of arguments.
    unsafe fn call3(
        &mut self,
        model: u8,
        c: fmi2Component,
        input: &mut Bytes,
        refs: &[u32],
        reals: &[f64],
    ) -> fmi2Status {
        let n = input.below(6);
        let mut out = [0.0f64; 6];
        let status = match input.below(10) {
            0 => {
                let tolerance = input.real();
                dispatch3!(
                    model,
                    fmi3EnterInitializationMode(
                        c,
                        input.byte() & 1 == 0,
                        tolerance,
                        0.0,
                        true,
                        reals[0]
                    )
                )
            }
            1 => dispatch3!(model, fmi3ExitInitializationMode(c)),
            2 => {
                // A finite step over 1 s would spend the step budget of one call (1e6
                // steps, tests/hardening.rs) for minutes under AddressSanitizer: the fuzzer's
                // slowest units (513 s) were such steps. The refusals are all kept.
                let h = match [1e-3, 0.1, reals[1]][input.below(3)] {
                    h if h.is_finite() && h > 1.0 => 1.0,
                    h => h,
                };
                let (mut a, mut b, mut e, mut last) = (false, false, false, 0.0);
                let status = dispatch3!(
                    model,
                    fmi3DoStep(c, self.time, h, true, &mut a, &mut b, &mut e, &mut last)
                );
                if status == fmi3Status::fmi3OK {
                    self.time += h;
                }
                status
            }
            3 => dispatch3!(
                model,
                fmi3GetFloat64(c, refs.as_ptr(), n, out.as_mut_ptr(), input.below(6))
            ),
            4 if input.below(4) == 0 => {
                let integers: Vec<i32> = (0..6).map(|_| input.below(4) as i32 - 1).collect();
                let mut got = [0i32; 6];
                if input.below(2) == 0 {
                    dispatch3!(
                        model,
                        fmi3SetInt32(c, refs.as_ptr(), n, integers.as_ptr(), n)
                    )
                } else {
                    dispatch3!(
                        model,
                        fmi3GetInt32(c, refs.as_ptr(), n, got.as_mut_ptr(), input.below(6))
                    )
                }
            }
            4 => dispatch3!(
                model,
                fmi3SetFloat64(c, refs.as_ptr(), n, reals.as_ptr(), n)
            ),
            5 => {
                let mut slot = std::ptr::null_mut();
                let status = dispatch3!(model, fmi3GetFMUState(c, &mut slot));
                if status == fmi3Status::fmi3OK {
                    self.states.push(slot);
                }
                status
            }
            6 => dispatch3!(model, fmi3SetFMUState(c, self.handle(input))),
            7 => dispatch3!(
                model,
                fmi3GetAdjointDerivative(
                    c,
                    refs.as_ptr(),
                    n,
                    refs.as_ptr(),
                    n,
                    reals.as_ptr(),
                    n,
                    out.as_mut_ptr(),
                    input.below(6)
                )
            ),
            8 => {
                let mut flags = [false; 5];
                let mut next = 0.0;
                let [a, b, d, e, f] = &mut flags;
                dispatch3!(model, fmi3UpdateDiscreteStates(c, a, b, d, e, f, &mut next))
            }
            _ => match input.below(3) {
                0 => dispatch3!(model, fmi3Terminate(c)),
                1 => dispatch3!(model, fmi3EnterContinuousTimeMode(c)),
                _ => dispatch3!(
                    model,
                    fmi3GetContinuousStateDerivatives(c, out.as_mut_ptr(), n)
                ),
            },
        };
        assert_ne!(status, fmi3Status::fmi3Fatal);
        fmi2OK
    }
}

fuzz_target!(|data: &[u8]| {
    let mut input = Bytes(data);
    let mut session = Session {
        instances: vec![],
        states: vec![],
        blobs: vec![],
        time: 0.0,
    };
    let mut calls = 0;
    while !input.is_empty() && calls < 200 {
        unsafe { session.call(&mut input) };
        calls += 1;
    }
    CALL_BACK_INTO.store(std::ptr::null_mut(), std::sync::atomic::Ordering::SeqCst);
    // Free everything still live; the states the session never freed go with them.
    for (model, c, live, fmi3) in session.instances {
        if live && fmi3 {
            unsafe { dispatch3!(model, fmi3FreeInstance(c)) };
        } else if live {
            unsafe { dispatch!(model, fmi2FreeInstance(c)) };
        }
    }
});
