//! Parameters of the wheelset model, with the paper's values (section 3) as defaults.

use serde::{Deserialize, Serialize};

use super::DamperLaw;

/// Physical parameters of the wheelset, its elastic joints and its dampers.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct WheelsetParams {
    /// Wheelset mass `m0` [kg].
    pub m0: f64,
    /// Central yaw moment of inertia `I0z` [kg m^2]. The paper prints "874 Nm^2"; the unit is
    /// kg m^2, and its remark `I0z = m0*e^2` (843.75 kg m^2) is only approximate.
    pub i0z: f64,
    /// Half the lateral distance between the longitudinal springs and dampers `b` [m].
    pub b: f64,
    /// Half the distance between the wheel-rail contact points `e` [m].
    pub e: f64,
    /// Nominal rolling radius `r` [m].
    pub r: f64,
    /// Equivalent conicity `lambda` [-].
    pub lambda: f64,
    /// Axle load `Q` [N]. The paper prints "75,000 kN": it is 75 kN.
    pub q: f64,
    /// Creep (pseudo-sliding) coefficient `chi`, equal lateral and longitudinal [-].
    pub chi: f64,
    /// Longitudinal joint stiffness `kx` [N/m], one per side.
    pub kx: f64,
    /// Lateral joint stiffness `ky` [N/m], one per side.
    pub ky: f64,
    /// Longitudinal dampers (stroke `b*(psi - frame_psi)`), one per side.
    pub damper_x: DamperLaw,
    /// Lateral dampers (stroke `y - frame_y`), one per side.
    pub damper_y: DamperLaw,
    /// Beyond the paper: saturated creep and the flange (issue 12); the default is the
    /// paper's model.
    pub contact: Contact,
}

/// The creep law of eq. (1): linear (the paper), or saturated at the friction limit.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub enum CreepLaw {
    #[default]
    Linear = 0,
    /// Johnson-Vermeulen on each wheel (`super::contact::saturated_creep`).
    Saturated = 1,
}

impl CreepLaw {
    /// The law numbered `n` (0 linear, 1 saturated), as a parameter selects it.
    pub fn from_number(n: i32) -> Option<CreepLaw> {
        match n {
            0 => Some(CreepLaw::Linear),
            1 => Some(CreepLaw::Saturated),
            _ => None,
        }
    }
}

/// The wheel-rail contact beyond the paper's small motions.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Contact {
    pub creep_law: CreepLaw,
    /// Friction coefficient `mu` of the saturated law [-].
    pub mu: f64,
    /// Lateral stiffness `k0` of the flange contact [N/m]; 0: no flange.
    pub flange_stiffness: f64,
    /// Lateral clearance `delta` before the flange touches [m].
    pub flange_clearance: f64,
}

impl Default for Contact {
    fn default() -> Self {
        Contact {
            creep_law: CreepLaw::Linear,
            mu: 0.3,
            flange_stiffness: 0.0,
            flange_clearance: 9.1e-3,
        }
    }
}

impl Default for WheelsetParams {
    fn default() -> Self {
        WheelsetParams {
            m0: 1500.0,
            i0z: 874.0,
            b: 1.0,
            e: 0.75,
            r: 0.46,
            lambda: 0.13,
            q: 75e3,
            chi: 100.0,
            kx: 9e5,
            ky: 5.43e5,
            damper_x: DamperLaw::PAPER_DISPLACEMENT_DEPENDENT,
            damper_y: DamperLaw::PAPER_DISPLACEMENT_DEPENDENT,
            contact: Contact::default(),
        }
    }
}

impl WheelsetParams {
    /// Both dampers set to the same law (the paper always uses equal x and y dampers).
    pub fn with_dampers(mut self, law: DamperLaw) -> Self {
        self.damper_x = law;
        self.damper_y = law;
        self
    }
}

/// Start values of the wheelset states (section 3: y = 5 mm, all else zero).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct InitialState {
    pub y0: f64,
    pub yd0: f64,
    pub psi0: f64,
    pub psid0: f64,
}

impl Default for InitialState {
    fn default() -> Self {
        InitialState {
            y0: 0.005,
            yd0: 0.0,
            psi0: 0.0,
            psid0: 0.0,
        }
    }
}

/// Motion of the bogie frame at the wheelset: lateral displacement and yaw, with rates.
/// All zero means the frame is fixed, as in the paper.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct FrameMotion {
    pub y: f64,
    pub yd: f64,
    pub psi: f64,
    pub psid: f64,
}

/// Lateral alignment of the track under the wheelset: the rail centreline's lateral
/// displacement `y` from the ideal straight line and its time rate `yd` (= `v` times the
/// rail's yaw angle). All zero is the paper's perfect track.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct TrackInput {
    pub y: f64,
    pub yd: f64,
}
