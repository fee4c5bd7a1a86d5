//! Native speed of the model, without any Python: the default case (20 s, 1 ms communication
//! steps, tolerance 1e-8) through the exported C functions, repeated; prints medians.
//! Run with `cargo bench --bench native`.

use std::time::Instant;

use wheelset_hunting::fmi2::types::*;
use wheelset_hunting::fmus::wheelset::Values;
use wheelset_hunting::integrator::{Dop853, Dopri5, Integrator};
use wheelset_hunting::model::wheelset::NOMINALS;
use wheelset_hunting::model::{FrameMotion, InitialState, Wheelset, WheelsetParams};

// The wheelset FMU's exported functions, compiled into the benchmark.
wheelset_hunting::export_fmi2!(wheelset_hunting::fmus::wheelset::Values);
use fmi2::*;

fn guid() -> &'static str {
    <Values as wheelset_hunting::fmi::model::FmuModel>::guid()
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// One default-case run through the C API; returns (seconds, communication steps).
fn run_fmu(step: f64, stop: f64) -> (f64, usize) {
    let name = c"bench";
    let guid = std::ffi::CString::new(guid()).unwrap();
    let callbacks = fmi2CallbackFunctions::SILENT;
    let n = (stop / step).round() as usize;
    let start = Instant::now();
    unsafe {
        let c = fmi2Instantiate(
            name.as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            &callbacks,
            0,
            0,
        );
        fmi2SetupExperiment(c, 1, 1e-8, 0.0, 1, stop);
        fmi2EnterInitializationMode(c);
        fmi2ExitInitializationMode(c);
        let mut y = 0.0;
        for i in 0..n {
            assert_eq!(fmi2DoStep(c, i as f64 * step, step, 1), fmi2Status::fmi2OK);
            fmi2GetReal(c, &40, 1, &mut y);
        }
        std::hint::black_box(y);
        fmi2Terminate(c);
        fmi2FreeInstance(c);
    }
    (start.elapsed().as_secs_f64(), n)
}

fn main() {
    // Right-hand side evaluations per second.
    let ws = Wheelset::new(WheelsetParams::default(), FrameMotion::default(), 83.33);
    let mut x = Wheelset::initial_state(&InitialState::default());
    let evaluations = 2_000_000;
    let mut rhs_times = vec![];
    for _ in 0..5 {
        let start = Instant::now();
        for i in 0..evaluations {
            let d = ws.derivatives(&x);
            x[0] = 0.005 * (i as f64 * 1e-3).sin() + 1e-12 * d[1];
        }
        rhs_times.push(start.elapsed().as_secs_f64());
    }
    std::hint::black_box(x);
    let rhs = median(rhs_times);
    println!(
        "native right-hand side: {:.1} ns per evaluation ({:.1} M evaluations/s), median of 5",
        rhs / evaluations as f64 * 1e9,
        evaluations as f64 / rhs / 1e6
    );
    // Each pair on the model alone (no FMI layer), 20 s stepped across 1 ms communication
    // points: the evaluations, the largest error of y over those points against DOP853 at
    // 1e-13, and the time (median of 3), by tolerance. Where DOP853 reaches an error with
    // fewer evaluations and less time is where `Integrator::DOP853_BELOW` puts the switch.
    let run = |rel_tol: f64, eighth: bool| {
        let mut solver = if eighth {
            Integrator::Dop853(Dop853::scaled(rel_tol, &NOMINALS))
        } else {
            Integrator::Dopri5(Dopri5::scaled(rel_tol, &NOMINALS))
        };
        let (mut t, mut x) = (0.0, Wheelset::initial_state(&InitialState::default()));
        let mut y = Vec::with_capacity(20_000);
        let start = Instant::now();
        for k in 1..=20_000 {
            solver
                .advance(&ws, &mut t, &mut x, k as f64 * 1e-3, 20.0)
                .unwrap();
            y.push(x[0]);
        }
        (start.elapsed().as_secs_f64(), solver.stats(), y)
    };
    let exact = run(1e-13, true).2;
    println!(
        "pair on the default case, 20 s at 1 ms communication points stepped across: \
         evaluations, max |y - y_exact| over the points (DOP853 at 1e-13), time (median of 3):"
    );
    for rel_tol in [1e-4, 1e-6, 1e-8, 1e-9, 1e-10, 1e-11, 1e-12] {
        let line: Vec<String> = [false, true]
            .iter()
            .map(|&eighth| {
                let runs: Vec<_> = (0..3).map(|_| run(rel_tol, eighth)).collect();
                let (_, stats, y) = &runs[0];
                let error = y
                    .iter()
                    .zip(&exact)
                    .map(|(a, b)| (a - b).abs())
                    .fold(0.0, f64::max);
                format!(
                    "{}: {:6} evaluations ({} steps, {} rejected, {} switching points), \
                     error {:.1e} m, {:.1} ms",
                    if eighth { "DOP853" } else { "Dopri5" },
                    stats.evaluations,
                    stats.accepted,
                    stats.rejected,
                    stats.switching_points,
                    error,
                    median(runs.iter().map(|r| r.0).collect()) * 1e3
                )
            })
            .collect();
        println!("  tolerance {rel_tol:.0e}: {}", line.join("; "));
    }
    for step in [1e-3, 1e-2] {
        let runs: Vec<(f64, usize)> = (0..7).map(|_| run_fmu(step, 20.0)).collect();
        let n = runs[0].1;
        let t = median(runs.into_iter().map(|r| r.0).collect());
        println!(
            "native 20 s default case, {step} s communication steps: {:.2} ms median of 7 \
             ({:.0} fmi2DoStep calls/s, {:.0}x faster than real time)",
            t * 1e3,
            n as f64 / t,
            20.0 / t
        );
    }
}
