//! The monolithic bogie (`model::bogie`) integrated tightly, as CSV on stdout: the reference
//! of the co-simulation masters.
//!
//! ```text
//! bogie-reference [name=value ...]
//! ```
//! Names: `v` (m/s, 83.33), `t_end` (s, 2), `dt` (output interval, s, 1e-3), `tol` (relative
//! tolerance, 1e-10), `front_y0`, `rear_y0` (m, 0.005 and 0), the rest of the initial state
//! `front_yd0`, `front_psi0`, `front_psid0` (same for `rear_`) and `frame_y0`, `frame_yd0`,
//! `frame_psi0`, `frame_psid0` (all 0; SI units: to continue a run from its last CSV row),
//! any wheelset parameter of the
//! FMU's variable table (`chi`, `damper_y.c`, ...: the same for both wheelsets) and any
//! parameter of the frame FMU's table as `frame.NAME` (`frame.mass`, `frame.a`, `frame.cx2`,
//! ...). With the first argument `critical`, prints the linear
//! critical speeds of the bogie and of the single wheelset instead. `track=FILE` runs the
//! bogie over the alignment of a CSV `time,track_y,track_yd` (`scripts/track_irregularity.py`)
//! under the front wheelset, linearly interpolated; the rear wheelset meets it `2a/v` later.
//!
//! Columns: `time`, then `front.` and `rear.` `y,yd,psi,psid,E_diss,frame_force_y,
//! frame_moment_z`, then `frame.y,frame.yd,frame.psi,frame.psid`.

use wheelset_hunting::fmi::model::Causality;
use wheelset_hunting::fmi::model::FmuModel;
use wheelset_hunting::fmus::{frame, wheelset};
use wheelset_hunting::model::bogie::{self, Bogie, BogieOnTrack, Position, SampledTrack, FRAME};
use wheelset_hunting::model::{linear, InitialState};

fn fail(message: &str) -> ! {
    eprintln!("bogie-reference: {message}");
    std::process::exit(2);
}

/// Reads `time,track_y,track_yd` (one header line).
fn read_track(path: &str) -> SampledTrack {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| fail(&format!("{path}: {e}")));
    let mut track = SampledTrack::default();
    for (number, line) in text.lines().enumerate().skip(1) {
        let fields: Vec<f64> = line
            .split(',')
            .map(|f| f.trim().parse::<f64>())
            .collect::<Result<_, _>>()
            .unwrap_or_else(|_| fail(&format!("{path}:{}: not three numbers", number + 1)));
        if fields.len() != 3 || track.time.last().is_some_and(|&t| fields[0] <= t) {
            fail(&format!(
                "{path}:{}: expected increasing time,y,yd",
                number + 1
            ));
        }
        track.time.push(fields[0]);
        track.y.push(fields[1]);
        track.yd.push(fields[2]);
    }
    track
}

fn main() {
    let mut args: Vec<String> = std::env::args().skip(1).collect();
    let critical = args.first().is_some_and(|a| a == "critical");
    if critical {
        args.remove(0);
    }
    // Both wheelsets take the wheelset FMU's parameters, the frame the frame FMU's: each
    // name is looked up, and each value validated, in that FMU's table.
    let mut values = wheelset::Values::default();
    let mut frame = frame::Values::default();
    let (mut t_end, mut dt, mut tol) = (2.0, 1e-3, 1e-10);
    let (mut front_y0, mut rear_y0) = (0.005, 0.0);
    // yd0, psi0, psid0 of the front and rear wheelsets; y, yd, psi, psid of the frame.
    let (mut front_rest, mut rear_rest, mut frame_x0) = ([0.0; 3], [0.0; 3], [0.0; 4]);
    let mut track = SampledTrack::default();
    for arg in &args {
        let (name, text) = arg
            .split_once('=')
            .unwrap_or_else(|| fail(&format!("expected name=value, got {arg:?}")));
        if name == "track" {
            track = read_track(text);
            continue;
        }
        let value: f64 = text
            .parse()
            .unwrap_or_else(|_| fail(&format!("{name}: not a number: {text:?}")));
        match name {
            "t_end" => t_end = value,
            "dt" => dt = value,
            "tol" => tol = value,
            "front_y0" => front_y0 = value,
            "rear_y0" => rear_y0 = value,
            "front_yd0" => front_rest[0] = value,
            "front_psi0" => front_rest[1] = value,
            "front_psid0" => front_rest[2] = value,
            "rear_yd0" => rear_rest[0] = value,
            "rear_psi0" => rear_rest[1] = value,
            "rear_psid0" => rear_rest[2] = value,
            "frame_y0" => frame_x0[0] = value,
            "frame_yd0" => frame_x0[1] = value,
            "frame_psi0" => frame_x0[2] = value,
            "frame_psid0" => frame_x0[3] = value,
            _ => {
                let setter = match name.strip_prefix("frame.") {
                    Some(name) => frame::by_name(name)
                        .filter(|var| {
                            var.causality == Causality::Parameter && var.start_of.is_none()
                        })
                        .and_then(|var| var.set)
                        .map(|set| set(&mut frame, value)),
                    None => wheelset::by_name(name)
                        .and_then(|var| var.set)
                        .map(|set| set(&mut values, value)),
                };
                if setter.is_none() {
                    fail(&format!("unknown name {name:?}"));
                }
            }
        }
    }
    if let Err(message) = values.validate() {
        fail(&message);
    }
    if let Err(message) = frame.validate() {
        fail(&format!("frame.{message}"));
    }
    let frame = frame.params;
    let model = Bogie::new(values.params, frame, values.v);
    if critical {
        println!("bogie_v_crit_linear,wheelset_v_crit_linear");
        println!(
            "{},{}",
            bogie::critical_speed(&values.params, &frame),
            linear::critical_speed(&values.params)
        );
        return;
    }
    let start = |y0, [yd0, psi0, psid0]: [f64; 3]| InitialState {
        y0,
        yd0,
        psi0,
        psid0,
    };
    let mut x0 = Bogie::initial_state(&start(front_y0, front_rest), &start(rear_y0, rear_rest));
    x0[FRAME..FRAME + 4].copy_from_slice(&frame_x0);
    let mut header = vec!["time".to_string()];
    for body in ["front", "rear"] {
        for column in [
            "y",
            "yd",
            "psi",
            "psid",
            "E_diss",
            "frame_force_y",
            "frame_moment_z",
        ] {
            header.push(format!("{body}.{column}"));
        }
    }
    for column in ["y", "yd", "psi", "psid"] {
        header.push(format!("frame.{column}"));
    }
    println!("{}", header.join(","));
    let on_track = BogieOnTrack {
        bogie: model,
        track: &track,
    };
    let result = on_track.simulate(x0, t_end, dt, tol, |t, x| {
        let mut row = vec![t];
        for at in [Position::Front, Position::Rear] {
            let state = Bogie::wheelset_state(x, at);
            let out = model.wheelset_at(x, at).outputs(&state);
            row.extend_from_slice(&state);
            row.extend([out.frame_force_y, out.frame_moment_z]);
        }
        row.extend_from_slice(&x[FRAME..FRAME + 4]);
        let text: Vec<String> = row.iter().map(|v| format!("{v:.17e}")).collect();
        println!("{}", text.join(","));
    });
    if let Err(e) = result {
        fail(&e.to_string());
    }
}
