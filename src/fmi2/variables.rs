//! The variables of an FMU: one `static` table per model ([`FmuModel::variables`]), from which
//! `modelDescription.xml`, the value-reference lookup, the start values and the access rules
//! of `fmi2SetReal` all come. This module holds what the tables of both models share.

use super::model::FmuModel;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Causality {
    Parameter,
    CalculatedParameter,
    Input,
    Output,
    Local,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variability {
    Fixed,
    Tunable,
    Continuous,
}

impl Causality {
    pub fn as_str(self) -> &'static str {
        match self {
            Causality::Parameter => "parameter",
            Causality::CalculatedParameter => "calculatedParameter",
            Causality::Input => "input",
            Causality::Output => "output",
            Causality::Local => "local",
        }
    }
}

impl Variability {
    pub fn as_str(self) -> &'static str {
        match self {
            Variability::Fixed => "fixed",
            Variability::Tunable => "tunable",
            Variability::Continuous => "continuous",
        }
    }
}

pub type Getter<M> = fn(&M) -> f64;
/// The row of the model's Jacobian that belongs to an output or a state derivative.
pub type JacobianRow<M> = fn(&<M as FmuModel>::Jacobian) -> <M as FmuModel>::Gradient;
pub type Setter<M> = fn(&mut M, f64);

/// One `fmi2Real` variable.
pub struct Variable<M: FmuModel> {
    pub vr: u32,
    pub name: &'static str,
    pub causality: Causality,
    pub variability: Variability,
    pub unit: Option<&'static str>,
    pub display_unit: Option<&'static str>,
    pub description: &'static str,
    pub min: Option<f64>,
    pub max: Option<f64>,
    /// The value must exceed `min` (declared as `min`, which FMI makes inclusive).
    pub min_exclusive: bool,
    pub get: Getter<M>,
    /// `None` for outputs and calculated parameters.
    pub set: Option<Setter<M>>,
    /// For a continuous state (Model Exchange): its position in the state vector.
    pub state: Option<usize>,
    /// For a state derivative: the position of its state in the state vector.
    pub derivative_of: Option<usize>,
    /// Outputs and state derivatives: their partial derivatives.
    pub jacobian: Option<JacobianRow<M>>,
    /// Outputs and state derivatives: the inputs and states they depend on at run time
    /// (`ModelStructure/Outputs` and `/Derivatives`); checked against the Jacobian.
    pub output_dependencies: &'static [&'static str],
    /// Outputs and calculated parameters: the parameters and inputs that determine the value
    /// in initialization mode (`ModelStructure/InitialUnknowns`).
    pub initial_dependencies: &'static [&'static str],
}

impl<M: FmuModel> Variable<M> {
    pub const fn new(
        vr: u32,
        name: &'static str,
        causality: Causality,
        variability: Variability,
        unit: Option<(&'static str, &'static str)>,
        description: &'static str,
        get: Getter<M>,
    ) -> Variable<M> {
        let (unit, display_unit) = match unit {
            Some((u, d)) => (Some(u), if d.is_empty() { None } else { Some(d) }),
            None => (None, None),
        };
        Variable {
            vr,
            name,
            causality,
            variability,
            unit,
            display_unit,
            description,
            min: None,
            max: None,
            min_exclusive: false,
            get,
            set: None,
            state: None,
            derivative_of: None,
            jacobian: None,
            output_dependencies: &[],
            initial_dependencies: &[],
        }
    }

    pub const fn parameter(
        vr: u32,
        name: &'static str,
        variability: Variability,
        unit: Option<(&'static str, &'static str)>,
        description: &'static str,
        get: Getter<M>,
        set: Setter<M>,
    ) -> Variable<M> {
        let mut v = Variable::new(
            vr,
            name,
            Causality::Parameter,
            variability,
            unit,
            description,
            get,
        );
        v.set = Some(set);
        v
    }

    pub const fn input(
        vr: u32,
        name: &'static str,
        unit: (&'static str, &'static str),
        description: &'static str,
        get: Getter<M>,
        set: Setter<M>,
    ) -> Variable<M> {
        let mut v = Variable::new(
            vr,
            name,
            Causality::Input,
            Variability::Continuous,
            Some(unit),
            description,
            get,
        );
        v.set = Some(set);
        v
    }

    pub const fn output(
        vr: u32,
        name: &'static str,
        unit: (&'static str, &'static str),
        description: &'static str,
        get: Getter<M>,
        feedthrough: &'static [&'static str],
        initial: &'static [&'static str],
    ) -> Variable<M> {
        let mut v = Variable::new(
            vr,
            name,
            Causality::Output,
            Variability::Continuous,
            Some(unit),
            description,
            get,
        );
        v.output_dependencies = feedthrough;
        v.initial_dependencies = initial;
        v
    }

    pub const fn calculated(
        vr: u32,
        name: &'static str,
        variability: Variability,
        unit: (&'static str, &'static str),
        description: &'static str,
        get: Getter<M>,
        initial: &'static [&'static str],
    ) -> Variable<M> {
        let mut v = Variable::new(
            vr,
            name,
            Causality::CalculatedParameter,
            variability,
            Some(unit),
            description,
            get,
        );
        v.initial_dependencies = initial;
        v
    }

    /// A state derivative `der(...)` of state `index`.
    #[allow(clippy::too_many_arguments)]
    pub const fn derivative(
        vr: u32,
        name: &'static str,
        index: usize,
        unit: (&'static str, &'static str),
        description: &'static str,
        get: Getter<M>,
        dependencies: &'static [&'static str],
        initial: &'static [&'static str],
    ) -> Variable<M> {
        let mut v = Variable::new(
            vr,
            name,
            Causality::Local,
            Variability::Continuous,
            Some(unit),
            description,
            get,
        );
        v.derivative_of = Some(index);
        v.output_dependencies = dependencies;
        v.initial_dependencies = initial;
        v
    }

    /// Marks an output as continuous state `index`.
    pub const fn state(mut self, index: usize) -> Variable<M> {
        self.state = Some(index);
        self
    }

    pub const fn jacobian(mut self, row: JacobianRow<M>) -> Variable<M> {
        self.jacobian = Some(row);
        self
    }

    /// Column of this variable in a row of the Jacobian ([`FmuModel::Gradient`]): states
    /// first, then inputs.
    pub fn jacobian_column(&self) -> Option<usize> {
        self.state
            .or_else(|| input_index(self).map(|i| M::nominals().len() + i))
    }

    pub const fn range(mut self, min: Option<f64>, max: Option<f64>) -> Variable<M> {
        self.min = min;
        self.max = max;
        self
    }

    pub const fn min(self, min: f64) -> Variable<M> {
        self.range(Some(min), None)
    }

    /// Must be > 0: a mass, a length the equations divide by, the speed.
    pub const fn positive(mut self) -> Variable<M> {
        self.min = Some(0.0);
        self.min_exclusive = true;
        self
    }

    /// Parameters and inputs have a start value: their default.
    pub fn start(&self) -> Option<f64> {
        self.set.map(|_| (self.get)(&M::default()))
    }

    /// Whether `value` lies in the declared range.
    pub fn check_range(&self, value: f64) -> Result<(), String> {
        if !value.is_finite() {
            return Err(format!("{} must be finite, got {value}", self.name));
        }
        if let Some(min) = self.min {
            if self.min_exclusive && value <= min {
                return Err(format!("{} must be > {min}, got {value}", self.name));
            }
            if value < min {
                return Err(format!("{} must be >= {min}, got {value}", self.name));
            }
        }
        if let Some(max) = self.max {
            if value > max {
                return Err(format!("{} must be <= {max}, got {value}", self.name));
            }
        }
        Ok(())
    }
}

// Clone and Copy by hand: a derive would demand them of the model type, which a table of
// function pointers does not need.
impl<M: FmuModel> Clone for Variable<M> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<M: FmuModel> Copy for Variable<M> {}

/// Units `(unit, display unit)` of the tables; every one is declared in `UnitDefinitions`.
pub mod units {
    pub const KG: Option<(&str, &str)> = Some(("kg", ""));
    pub const KG_M2: Option<(&str, &str)> = Some(("kg.m2", ""));
    pub const LENGTH: Option<(&str, &str)> = Some(("m", "mm"));
    pub const FORCE: Option<(&str, &str)> = Some(("N", "kN"));
    pub const STIFFNESS: Option<(&str, &str)> = Some(("N/m", "kN/mm"));
    pub const DAMPING: Option<(&str, &str)> = Some(("N.s/m", ""));
    pub const DIMENSIONLESS: Option<(&str, &str)> = None;
    pub const M: (&str, &str) = ("m", "mm");
    pub const M_S: (&str, &str) = ("m/s", "mm/s");
    pub const SPEED: (&str, &str) = ("m/s", "km/h");
    pub const RAD: (&str, &str) = ("rad", "mrad");
    pub const RAD_S: (&str, &str) = ("rad/s", "mrad/s");
    pub const N: (&str, &str) = ("N", "kN");
    pub const NM: (&str, &str) = ("N.m", "kN.m");
    pub const J: (&str, &str) = ("J", "");
    pub const ACCELERATION: (&str, &str) = ("m/s2", "");
    pub const ANGULAR_ACCELERATION: (&str, &str) = ("rad/s2", "");
    pub const POWER: (&str, &str) = ("W", "");
    pub const PULSATION: (&str, &str) = ("rad/s", "");
    pub const FREQUENCY: (&str, &str) = ("Hz", "");
}

/// The four start values `y0`, `yd0`, `psi0`, `psid0` of a model whose values keep them in a
/// field `init: InitialState`, at value references `$first_vr` to `$first_vr + 3`: a table
/// type `$var` (`Variable<Values>`) and the reference of the first.
macro_rules! start_values {
    ($var:ty, $first_vr:expr) => {
        [
            <$var>::parameter(
                $first_vr,
                "y0",
                $crate::fmi2::variables::Variability::Fixed,
                Some($crate::fmi2::variables::units::M),
                "Start value of the lateral displacement y",
                |v| v.init.y0,
                |v, x| v.init.y0 = x,
            ),
            <$var>::parameter(
                $first_vr + 1,
                "yd0",
                $crate::fmi2::variables::Variability::Fixed,
                Some($crate::fmi2::variables::units::M_S),
                "Start value of the lateral velocity yd",
                |v| v.init.yd0,
                |v, x| v.init.yd0 = x,
            ),
            <$var>::parameter(
                $first_vr + 2,
                "psi0",
                $crate::fmi2::variables::Variability::Fixed,
                Some($crate::fmi2::variables::units::RAD),
                "Start value of the yaw angle psi",
                |v| v.init.psi0,
                |v, x| v.init.psi0 = x,
            ),
            <$var>::parameter(
                $first_vr + 3,
                "psid0",
                $crate::fmi2::variables::Variability::Fixed,
                Some($crate::fmi2::variables::units::RAD_S),
                "Start value of the yaw rate psid",
                |v| v.init.psid0,
                |v, x| v.init.psid0 = x,
            ),
        ]
    };
}
pub(crate) use start_values;

/// The variable with value reference `vr`.
pub fn by_reference<M: FmuModel>(vr: u32) -> Option<&'static Variable<M>> {
    // Some fifty entries: a scan is as fast as an index, and needs no allocation that would
    // outlive an unloaded library.
    M::variables().iter().find(|v| v.vr == vr)
}

/// The variable called `name`.
pub fn by_name<M: FmuModel>(name: &str) -> Option<&'static Variable<M>> {
    M::variables().iter().find(|v| v.name == name)
}

/// The inputs, in the order of the table: the order of the input rates of
/// `fmi2SetRealInputDerivatives` and of the input columns of the Jacobian.
pub fn inputs<M: FmuModel>() -> impl Iterator<Item = &'static Variable<M>> {
    M::variables()
        .iter()
        .filter(|v| v.causality == Causality::Input)
}

/// Position of an input among the inputs.
pub fn input_index<M: FmuModel>(var: &Variable<M>) -> Option<usize> {
    if var.causality != Causality::Input {
        return None;
    }
    inputs::<M>().position(|v| v.vr == var.vr)
}

/// Checks of a variable table that hold for every model; each model's tests call them.
#[cfg(test)]
pub(crate) mod checks {
    use super::*;

    /// Unique references and names; dependencies that name knowns; setters that write what
    /// the getters read and nothing else; and declared dependencies (`ModelStructure/Outputs`
    /// and `/Derivatives`) that are exactly the non-zero pattern of the analytical Jacobian
    /// at `generic_point`, a point where every term acts (the Jacobian itself is checked
    /// against finite differences in `tests/derivatives.rs`).
    pub fn table_is_consistent<M: FmuModel>(generic_point: &M) {
        let vars = M::variables();
        for (i, a) in vars.iter().enumerate() {
            for b in &vars[i + 1..] {
                assert_ne!(a.vr, b.vr, "{} and {}", a.name, b.name);
                assert_ne!(a.name, b.name);
            }
            assert_eq!(by_reference::<M>(a.vr).map(|v| v.name), Some(a.name));
        }
        assert!(by_reference::<M>(9999).is_none());

        for v in vars {
            for d in v.output_dependencies {
                let known = by_name::<M>(d).unwrap_or_else(|| panic!("{}: no {d}", v.name));
                assert!(
                    known.causality == Causality::Input || known.state.is_some(),
                    "{}: {d} is neither an input nor a state",
                    v.name
                );
            }
            for d in v.initial_dependencies {
                let known = by_name::<M>(d).unwrap_or_else(|| panic!("{}: no {d}", v.name));
                assert!(known.set.is_some(), "{}: {d} is not a known", v.name);
            }
        }

        for var in vars.iter().filter(|v| v.set.is_some()) {
            let mut values = M::default();
            let probe = 0.123_456;
            (var.set.unwrap())(&mut values, probe);
            assert_eq!((var.get)(&values), probe, "{}", var.name);
            let changed = vars
                .iter()
                .filter(|o| o.set.is_some() && (o.get)(&values) == probe)
                .count();
            assert_eq!(changed, 1, "{} writes more than itself", var.name);
        }

        let jacobian = generic_point.jacobian();
        let knowns: Vec<&Variable<M>> = vars
            .iter()
            .filter(|v| v.jacobian_column().is_some())
            .collect();
        assert_eq!(
            knowns.len(),
            M::nominals().len() + inputs::<M>().count(),
            "every state and every input is a known"
        );
        let every_output_has_a_row = vars
            .iter()
            .filter(|v| v.causality == Causality::Output || v.derivative_of.is_some())
            .all(|v| v.jacobian.is_some());
        assert!(every_output_has_a_row);
        for unknown in vars.iter().filter(|v| v.jacobian.is_some()) {
            let row = (unknown.jacobian.unwrap())(&jacobian);
            assert_eq!(row.as_ref().len(), knowns.len(), "{}", unknown.name);
            for known in &knowns {
                let nonzero = row.as_ref()[known.jacobian_column().unwrap()] != 0.0;
                let declared = unknown.output_dependencies.contains(&known.name);
                assert_eq!(nonzero, declared, "{} on {}", unknown.name, known.name);
            }
        }
        let states = vars.iter().filter(|v| v.state.is_some()).count();
        let derivatives = vars.iter().filter(|v| v.derivative_of.is_some()).count();
        assert_eq!(states, M::nominals().len(), "one variable per state");
        assert_eq!(derivatives, M::nominals().len(), "one der(...) per state");
    }
}
