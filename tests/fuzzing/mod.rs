//! A seeded random driver of the C ABI: random call sequences with random arguments (null
//! pointers, wrong lengths, NaN, infinities, huge and subnormal values, unknown value
//! references, damaged serialized states) on Co-Simulation and Model Exchange instances.
//! It checks that nothing panics (a panic would be caught and logged by the guard), that
//! no allocation outlives the instances and states, and that a clean run still works after.
//!
//! Generic over the test crate's `Model`: `tests/fuzz.rs` runs it on the wheelset,
//! `tests/frame_fuzz.rs` on the bogie frame.
//!
//! `FUZZ_CALLS` sets the number of calls (default 20,000; the benchmark runs 1,000,000),
//! `FUZZ_SEED` the seed.

pub mod fmi3;

use std::alloc::{GlobalAlloc, Layout, System};
use std::ffi::c_char;
use std::sync::atomic::{AtomicIsize, Ordering};

use wheelset_hunting::fmi::guard;
use wheelset_hunting::fmi::model::Causality;
use wheelset_hunting::fmi::model::FmuModel;
use wheelset_hunting::fmi2::types::fmi2Status::*;
use wheelset_hunting::fmi2::types::*;

use crate::common::fmi2::*;
use crate::common::Fmu;
use crate::Model;

/// Counts the bytes allocated and not yet freed by the driver's thread, to find leaks. The
/// FMU starts no thread, so that is all it allocates; the test harness's own thread is left
/// out: it books the running test (a few hundred bytes, kept until the test ends) at a moment
/// of its own, which on a loaded machine fell inside the measured run now and then.
struct Counting;
static LIVE: AtomicIsize = AtomicIsize::new(0);

thread_local! {
    /// Whether this thread's allocations are counted (the driver's, while it runs).
    static COUNTED: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

fn count(bytes: isize) {
    // `try_with`: an allocation while the thread's locals are torn down is not counted.
    if COUNTED.try_with(|c| c.get()).unwrap_or(false) {
        LIVE.fetch_add(bytes, Ordering::Relaxed);
    }
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count(layout.size() as isize);
        System.alloc(layout)
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        count(-(layout.size() as isize));
        System.dealloc(ptr, layout)
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count(new_size as isize - layout.size() as isize);
        System.realloc(ptr, layout, new_size)
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

/// xorshift64*: small, seedable, good enough to pick calls.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
    fn chance(&mut self, percent: u64) -> bool {
        self.next() % 100 < percent
    }
    fn real(&mut self) -> f64 {
        const SPECIAL: [f64; 10] = [
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            0.0,
            -0.0,
            -1.0,
            1e300,
            -1e300,
            1e-310,
            f64::MAX,
        ];
        if self.chance(30) {
            SPECIAL[self.below(SPECIAL.len())]
        } else {
            let mantissa = (self.next() >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0;
            mantissa * 10f64.powi(self.below(12) as i32 - 6)
        }
    }
    fn reference(&mut self) -> u32 {
        let vars = Model::variables();
        if self.chance(85) {
            vars[self.below(vars.len())].vr
        } else {
            self.next() as u32
        }
    }
}

const MAX_N: usize = 8;

/// The state of one fuzzing session: an instance, states taken from it, and a clock.
struct Session {
    fmu: Fmu,
    states: Vec<fmi2FMUstate>,
    time: f64,
    bytes: Vec<u8>,
}

impl Session {
    fn new(rng: &mut Rng) -> Session {
        let kind = if rng.chance(50) {
            fmi2CoSimulation
        } else {
            fmi2ModelExchange
        };
        Session {
            fmu: Fmu::instantiate_as(kind, rng.chance(20)),
            states: vec![],
            time: 0.0,
            bytes: vec![],
        }
    }

    fn state(&mut self, rng: &mut Rng) -> fmi2FMUstate {
        if self.states.is_empty() || rng.chance(10) {
            std::ptr::null_mut()
        } else {
            self.states[rng.below(self.states.len())]
        }
    }

    /// Serialized bytes to feed back: the last good ones, damaged at random.
    fn damaged_bytes(&self, rng: &mut Rng) -> Vec<u8> {
        let mut bytes = self.bytes.clone();
        match rng.below(5) {
            0 if !bytes.is_empty() => {
                let k = rng.below(bytes.len());
                bytes[k] ^= 1 << rng.below(8);
            }
            1 => bytes.truncate(rng.below(bytes.len() + 1)),
            2 => bytes.extend((0..rng.below(16)).map(|_| rng.next() as u8)),
            3 => bytes = (0..rng.below(200)).map(|_| rng.next() as u8).collect(),
            _ => {}
        }
        bytes
    }

    /// One random call; returns its status.
    fn call(&mut self, rng: &mut Rng) -> fmi2Status {
        let c = self.fmu.c;
        let n = rng.below(MAX_N + 1);
        let refs: Vec<u32> = (0..MAX_N).map(|_| rng.reference()).collect();
        let reals: Vec<f64> = (0..MAX_N).map(|_| rng.real()).collect();
        let orders: Vec<i32> = (0..MAX_N).map(|_| rng.below(4) as i32 - 1).collect();
        let mut out = [0.0f64; MAX_N];
        let null = rng.chance(8);
        let refs_ptr = if null {
            std::ptr::null()
        } else {
            refs.as_ptr()
        };
        let out_ptr = if rng.chance(8) {
            std::ptr::null_mut()
        } else {
            out.as_mut_ptr()
        };
        // Step sizes: ordinary ones, and the invalid ones (a huge valid step would only make
        // the run long: the integrator bounds its work per call, it does not hang).
        const BAD_STEPS: [f64; 6] = [
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            0.0,
            -0.01,
            1e-310,
        ];
        let h = if rng.chance(80) {
            10f64.powi(-(rng.below(4) as i32) - 2)
        } else {
            BAD_STEPS[rng.below(BAD_STEPS.len())]
        };
        let op = rng.below(30);
        let status = unsafe {
            match op {
                0 => fmi2SetupExperiment(
                    c,
                    rng.below(2) as i32,
                    rng.real(),
                    0.0,
                    rng.below(2) as i32,
                    rng.real(),
                ),
                1 => fmi2EnterInitializationMode(c),
                2 => fmi2ExitInitializationMode(c),
                3..=5 => {
                    let t = if rng.chance(85) {
                        self.time
                    } else {
                        rng.real()
                    };
                    let status = fmi2DoStep(c, t, h, 1);
                    if status == fmi2OK {
                        self.time = t + h;
                    }
                    status
                }
                6 | 7 => fmi2GetReal(c, refs_ptr, n, out_ptr),
                8 if rng.chance(25) => {
                    // The Integer functions: creep_law and every other reference, with
                    // whole numbers in and around its range.
                    let integers: Vec<i32> = (0..MAX_N).map(|_| rng.below(4) as i32 - 1).collect();
                    let mut got = [0; MAX_N];
                    if rng.chance(50) {
                        fmi2SetInteger(c, refs_ptr, n, integers.as_ptr())
                    } else {
                        fmi2GetInteger(c, refs_ptr, n, got.as_mut_ptr())
                    }
                }
                8 | 9 => fmi2SetReal(
                    c,
                    refs_ptr,
                    n,
                    if null {
                        std::ptr::null()
                    } else {
                        reals.as_ptr()
                    },
                ),
                10 => fmi2Terminate(c),
                11 => {
                    if rng.chance(30) {
                        self.time = 0.0;
                        fmi2Reset(c)
                    } else {
                        fmi2OK
                    }
                }
                12 => {
                    let mut state: fmi2FMUstate = std::ptr::null_mut();
                    let status = fmi2GetFMUstate(c, &mut state);
                    if !state.is_null() {
                        self.states.push(state);
                    }
                    status
                }
                13 => fmi2SetFMUstate(c, self.state(rng)),
                14 => {
                    if self.states.is_empty() {
                        return fmi2OK;
                    }
                    let k = rng.below(self.states.len());
                    let mut state = self.states.swap_remove(k);
                    fmi2FreeFMUstate(c, &mut state)
                }
                15 => {
                    let state = self.state(rng);
                    let mut size = 0usize;
                    let status = fmi2SerializedFMUstateSize(c, state, &mut size);
                    if status == fmi2OK && size < 4096 {
                        let mut buffer = vec![0 as c_char; size + rng.below(3)];
                        let offer = if rng.chance(80) {
                            buffer.len()
                        } else {
                            rng.below(size + 1)
                        };
                        if fmi2SerializeFMUstate(c, state, buffer.as_mut_ptr(), offer) == fmi2OK {
                            self.bytes = buffer[..size].iter().map(|&b| b as u8).collect();
                        }
                    }
                    status
                }
                16 => {
                    let bytes = self.damaged_bytes(rng);
                    let mut state: fmi2FMUstate = std::ptr::null_mut();
                    let status = fmi2DeSerializeFMUstate(
                        c,
                        bytes.as_ptr() as *const c_char,
                        bytes.len(),
                        &mut state,
                    );
                    if !state.is_null() {
                        self.states.push(state);
                    }
                    status
                }
                17 => fmi2GetDirectionalDerivative(
                    c,
                    refs_ptr,
                    n,
                    refs.as_ptr(),
                    n,
                    reals.as_ptr(),
                    out_ptr,
                ),
                18 => fmi2SetRealInputDerivatives(c, refs_ptr, n, orders.as_ptr(), reals.as_ptr()),
                19 => fmi2GetRealOutputDerivatives(c, refs_ptr, n, orders.as_ptr(), out_ptr),
                20 => {
                    let mut info = fmi2EventInfo::default();
                    match rng.below(3) {
                        0 => fmi2EnterEventMode(c),
                        1 => fmi2NewDiscreteStates(
                            c,
                            if null {
                                std::ptr::null_mut()
                            } else {
                                &mut info
                            },
                        ),
                        _ => fmi2EnterContinuousTimeMode(c),
                    }
                }
                21 => fmi2SetTime(c, rng.real()),
                22 => fmi2SetContinuousStates(
                    c,
                    if null {
                        std::ptr::null()
                    } else {
                        reals.as_ptr()
                    },
                    n,
                ),
                23 => fmi2GetDerivatives(c, out_ptr, n),
                24 => fmi2GetEventIndicators(c, out_ptr, n),
                25 => fmi2GetContinuousStates(c, out_ptr, n),
                26 => fmi2GetNominalsOfContinuousStates(c, out_ptr, n),
                27 => {
                    let (mut a, mut b) = (0, 0);
                    fmi2CompletedIntegratorStep(c, 1, &mut a, &mut b)
                }
                28 => {
                    let mut status = fmi2OK;
                    let mut real = 0.0;
                    let mut boolean = 0;
                    match rng.below(4) {
                        0 => fmi2GetStatus(c, rng.below(5) as u32, &mut status),
                        1 => fmi2GetRealStatus(c, rng.below(5) as u32, &mut real),
                        2 => fmi2GetBooleanStatus(c, rng.below(5) as u32, &mut boolean),
                        _ => fmi2CancelStep(c),
                    }
                }
                _ => {
                    let names = [
                        c"logCalls".as_ptr(),
                        c"logIntegrator".as_ptr(),
                        c"bogus%s".as_ptr(),
                    ];
                    let k = rng.below(names.len() + 1);
                    fmi2SetDebugLogging(c, rng.below(2) as i32, k.min(names.len()), names.as_ptr())
                }
            }
        };
        // Issue 26: a getter or derivative never returns a value that is not finite with OK.
        let fills_out = matches!(op, 6 | 7 | 17 | 19 | 23..=25);
        if status == fmi2OK && fills_out && !out_ptr.is_null() {
            assert!(
                out[..n].iter().all(|x| x.is_finite()),
                "call {op} returned OK with {:?}",
                &out[..n]
            );
        }
        status
    }

    /// Steps the integrator of this instance took so far.
    fn integrator_steps(&self) -> u64 {
        guard::inspect::<Model, _>(self.fmu.c, |instance| {
            let stats = instance.sim.solver.0.stats();
            stats.accepted + stats.rejected
        })
        .expect("a live instance")
    }

    fn close(self) {
        for mut state in self.states {
            unsafe { assert_eq!(fmi2FreeFMUstate(self.fmu.c, &mut state), fmi2OK) };
        }
    }
}

fn fuzz(seed: u64, calls: usize) -> [usize; 6] {
    let mut rng = Rng(seed | 1);
    let mut counts = [0usize; 6];
    let mut session = Session::new(&mut rng);
    for i in 0..calls {
        // A new instance every 200 calls, and once an instance has taken 50,000 integrator
        // steps: random parameters can make the model stiff, and every further step of such
        // an instance would be as slow (a count, not a clock, keeps the run reproducible).
        if i % 200 == 199 || session.integrator_steps() > 50_000 {
            // A new instance now and then: free the old one with whatever it holds.
            let panics = session
                .fmu
                .messages()
                .iter()
                .filter(|m| m.2.contains("panic"))
                .count();
            assert_eq!(
                panics, 0,
                "a panic reached the guard (seed {seed}, call {i})"
            );
            session.close();
            session = Session::new(&mut rng);
        }
        counts[session.call(&mut rng) as usize] += 1;
    }
    session.close();
    counts
}

/// Held by each driver while it runs: the allocation count is global to the test binary,
/// so no other test of it may allocate meanwhile (tests/fuzz.rs runs both drivers).
pub static ALONE: std::sync::Mutex<()> = std::sync::Mutex::new(());

/// The check. It must run alone in its test binary ([`ALONE`]): the allocation count is
/// global.
pub fn random_call_sequences_never_crash_panic_or_leak() {
    let _alone = ALONE
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner());
    let calls: usize = std::env::var("FUZZ_CALLS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(20_000);
    let seed: u64 = std::env::var("FUZZ_SEED")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(20261213);
    COUNTED.with(|c| c.set(true));
    // Warm up once-only caches (GUID, calculated parameters), then measure.
    fuzz(seed ^ 0xabcdef, 2_000);
    let live_before = LIVE.load(Ordering::Relaxed);
    let start = std::time::Instant::now();
    let counts = fuzz(seed, calls);
    let elapsed = start.elapsed().as_secs_f64();
    let leaked = LIVE.load(Ordering::Relaxed) - live_before;
    eprintln!(
        "{calls} calls (seed {seed}) in {elapsed:.2} s: OK {}, Warning {}, Discard {}, Error {}, Fatal {}, Pending {}; {leaked} bytes left allocated",
        counts[0], counts[1], counts[2], counts[3], counts[4], counts[5]
    );
    assert_eq!(leaked, 0, "allocations outlived their instances");
    assert_eq!(counts[4] + counts[5], 0, "no fmi2Fatal or fmi2Pending");
    assert!(
        counts[0] > calls / 10 && counts[3] > calls / 10,
        "both paths exercised: {counts:?}"
    );
    // And a clean run still works.
    let fmu = Fmu::started(1e-8, 1.0, &[]);
    fmu.run(1e-2, 100, |_, _| {});
    for output in Model::variables()
        .iter()
        .filter(|v| v.causality == Causality::Output)
    {
        assert!(fmu.get(output.name).is_finite(), "{}", output.name);
    }
}
