//! The variables of an FMU: one `static` table per model ([`FmuModel::variables`]), declared
//! with [`table!`], from which `modelDescription.xml`, the value-reference lookup, the start
//! values, the ranges that `validate` checks, the order of the inputs and the access rules of
//! `fmi2SetReal` all come. This module holds what the tables of both models share.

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

/// The FMI type of a variable. The model reads and writes every value as an `f64`; the FMI
/// layer passes an Integer's whole numbers through it exactly (|n| < 2^53).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ValueType {
    Real,
    Integer,
}

impl ValueType {
    /// The element and the function names of `version`: `Real`/`Integer` in FMI 2.0,
    /// `Float64`/`Int32` in FMI 3.0.
    pub fn name(self, version: super::instance::Version) -> &'static str {
        use super::instance::Version::*;
        match (self, version) {
            (ValueType::Real, Fmi2) => "Real",
            (ValueType::Integer, Fmi2) => "Integer",
            (ValueType::Real, Fmi3) => "Float64",
            (ValueType::Integer, Fmi3) => "Int32",
        }
    }
}

pub type Getter<M> = fn(&M) -> f64;
/// The row of the model's Jacobian that belongs to an output or a state derivative.
pub type JacobianRow<M> = fn(&<M as FmuModel>::Jacobian) -> <M as FmuModel>::Gradient;
pub type Setter<M> = fn(&mut M, f64);
/// `(unit, display unit)`, both as declared in `UnitDefinitions`; `None`: dimensionless.
pub type Unit = Option<(&'static str, &'static str)>;

/// One variable: one row of a [`table!`].
pub struct Variable<M: FmuModel> {
    /// Derived from the row's position in its section of the table.
    pub vr: u32,
    pub name: &'static str,
    pub value_type: ValueType,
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
    /// For a start-value parameter (`y0`, ...): the position of its state.
    pub start_of: Option<usize>,
    /// For an event indicator (Model Exchange): its position among the indicators. FMI 3.0
    /// names each indicator's variable in `ModelStructure/EventIndicator`.
    pub event_indicator: Option<usize>,
    /// Outputs and state derivatives: their partial derivatives, from which their run-time
    /// dependencies (`ModelStructure/Outputs` and `/Derivatives`) are derived.
    pub jacobian: Option<JacobianRow<M>>,
    /// Outputs, state derivatives and calculated parameters: the parameters their value is a
    /// function of, space-separated; `name.*` stands for every variable under `name.`.
    /// With the Jacobian's states (through their start values) and inputs, they make the
    /// `InitialUnknowns` dependencies; the tests check them by perturbation.
    pub uses: &'static str,
}

impl<M: FmuModel> Variable<M> {
    const fn new(
        name: &'static str,
        causality: Causality,
        variability: Variability,
        description: &'static str,
    ) -> Variable<M> {
        Variable {
            vr: 0,
            name,
            value_type: ValueType::Real,
            causality,
            variability,
            unit: None,
            display_unit: None,
            description,
            min: None,
            max: None,
            min_exclusive: false,
            get: |_| f64::NAN,
            set: None,
            state: None,
            derivative_of: None,
            start_of: None,
            event_indicator: None,
            jacobian: None,
            uses: "",
        }
    }

    /// A fixed parameter (`.tunable()` makes it tunable).
    pub const fn parameter(name: &'static str, description: &'static str) -> Variable<M> {
        Variable::new(name, Causality::Parameter, Variability::Fixed, description)
    }

    pub const fn input(name: &'static str, description: &'static str) -> Variable<M> {
        Variable::new(name, Causality::Input, Variability::Continuous, description)
    }

    pub const fn output(name: &'static str, description: &'static str) -> Variable<M> {
        Variable::new(
            name,
            Causality::Output,
            Variability::Continuous,
            description,
        )
    }

    /// A fixed calculated parameter (`.tunable()` makes it tunable).
    pub const fn calculated(name: &'static str, description: &'static str) -> Variable<M> {
        Variable::new(
            name,
            Causality::CalculatedParameter,
            Variability::Fixed,
            description,
        )
    }

    /// A calculated variable that is neither an output nor a derivative; `.indicator(k)`
    /// makes it event indicator `k`.
    pub const fn local(name: &'static str, description: &'static str) -> Variable<M> {
        Variable::new(name, Causality::Local, Variability::Continuous, description)
    }

    /// Event indicator `index` of [`FmuModel::event_indicators`].
    pub const fn indicator(mut self, index: usize) -> Variable<M> {
        self.event_indicator = Some(index);
        self
    }

    /// A state derivative `der(...)`; `.of(k)` names its state.
    pub const fn derivative(name: &'static str, description: &'static str) -> Variable<M> {
        Variable::new(name, Causality::Local, Variability::Continuous, description)
    }

    /// Reads and writes one field of the values (a row's `[field.path]`).
    pub const fn access(mut self, get: Getter<M>, set: Setter<M>) -> Variable<M> {
        self.get = get;
        self.set = Some(set);
        self
    }

    /// Read-only: outputs, derivatives and calculated parameters.
    pub const fn get(mut self, get: Getter<M>) -> Variable<M> {
        self.get = get;
        self
    }

    /// An Integer (FMI 3.0: Int32) rather than a Real: a choice among numbered options.
    pub const fn integer(mut self) -> Variable<M> {
        self.value_type = ValueType::Integer;
        self
    }

    pub const fn unit(mut self, unit: Unit) -> Variable<M> {
        if let Some((u, d)) = unit {
            self.unit = Some(u);
            self.display_unit = if d.is_empty() { None } else { Some(d) };
        }
        self
    }

    pub const fn tunable(mut self) -> Variable<M> {
        self.variability = Variability::Tunable;
        self
    }

    /// Marks an output as continuous state `index`.
    pub const fn state(mut self, index: usize) -> Variable<M> {
        self.state = Some(index);
        self
    }

    /// A derivative of continuous state `index`.
    pub const fn of(mut self, index: usize) -> Variable<M> {
        self.derivative_of = Some(index);
        self
    }

    /// A start-value parameter of continuous state `index`.
    pub const fn start_of(mut self, index: usize) -> Variable<M> {
        self.start_of = Some(index);
        self
    }

    pub const fn jacobian(mut self, row: JacobianRow<M>) -> Variable<M> {
        self.jacobian = Some(row);
        self
    }

    pub const fn uses(mut self, parameters: &'static str) -> Variable<M> {
        self.uses = parameters;
        self
    }

    pub const fn range(mut self, min: f64, max: f64) -> Variable<M> {
        self.min = Some(min);
        self.max = Some(max);
        self
    }

    pub const fn min(mut self, min: f64) -> Variable<M> {
        self.min = Some(min);
        self
    }

    /// Must be > 0: a mass, a length the equations divide by, the speed.
    pub const fn positive(mut self) -> Variable<M> {
        self.min = Some(0.0);
        self.min_exclusive = true;
        self
    }

    /// Column of this variable in a row of the Jacobian ([`FmuModel::Gradient`]): states
    /// first, then inputs.
    pub fn jacobian_column(&self) -> Option<usize> {
        self.state
            .or_else(|| input_index(self).map(|i| M::nominals().len() + i))
    }

    /// Whether it is an `InitialUnknown`: outputs and state derivatives (all
    /// initial="calculated") and calculated parameters.
    pub fn is_initial_unknown(&self) -> bool {
        matches!(
            self.causality,
            Causality::Output | Causality::CalculatedParameter
        ) || self.derivative_of.is_some()
    }

    /// Parameters and inputs have a start value: their default.
    pub fn start(&self) -> Option<f64> {
        self.set.map(|_| (self.get)(&M::default()))
    }

    /// `value` as the description writes it: a Real in full precision, an Integer as a whole
    /// number.
    pub fn format(&self, value: f64) -> String {
        match self.value_type {
            ValueType::Real => format!("{value:?}"),
            ValueType::Integer => format!("{}", value as i64),
        }
    }

    /// Whether `value` lies in the declared range. A zero where the start value is not zero
    /// is what a master sends that ignores start values: the message says what to do.
    pub fn check_range(&self, value: f64) -> Result<(), String> {
        let below = |min: f64| value < min || (self.min_exclusive && value <= min);
        let bound = if !value.is_finite() {
            "finite".to_string()
        } else if let Some(min) = self.min.filter(|&min| below(min)) {
            format!("{} {min}", if self.min_exclusive { ">" } else { ">=" })
        } else if let Some(max) = self.max.filter(|&max| value > max) {
            format!("<= {max}")
        } else {
            return Ok(());
        };
        let hint = match self.start() {
            Some(start) if value == 0.0 && start != 0.0 => {
                format!(": give {} a start value (this FMU's is {start})", self.name)
            }
            _ => String::new(),
        };
        Err(format!("{} must be {bound} (got {value}){hint}", self.name))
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

/// Units of the tables; every one is declared in `UnitDefinitions`.
pub mod units {
    use super::Unit;
    pub const KG: Unit = Some(("kg", ""));
    pub const KG_M2: Unit = Some(("kg.m2", ""));
    pub const M: Unit = Some(("m", "mm"));
    pub const FORCE: Unit = Some(("N", "kN"));
    pub const FORCE_RATE: Unit = Some(("N/s", "kN/s"));
    pub const STIFFNESS: Unit = Some(("N/m", "kN/mm"));
    pub const DAMPING: Unit = Some(("N.s/m", ""));
    pub const DIMENSIONLESS: Unit = None;
    pub const M_S: Unit = Some(("m/s", "mm/s"));
    pub const SPEED: Unit = Some(("m/s", "km/h"));
    pub const RAD: Unit = Some(("rad", "mrad"));
    pub const RAD_S: Unit = Some(("rad/s", "mrad/s"));
    pub const NM: Unit = Some(("N.m", "kN.m"));
    pub const J: Unit = Some(("J", ""));
    pub const ACCELERATION: Unit = Some(("m/s2", ""));
    pub const ANGULAR_ACCELERATION: Unit = Some(("rad/s2", ""));
    pub const POWER: Unit = Some(("W", ""));
    pub const PULSATION: Unit = Some(("rad/s", ""));
    pub const FREQUENCY: Unit = Some(("Hz", ""));
}

/// Declares a model's variable table: one row per variable, in sections that each start at a
/// value reference; within a section the references count up by one. A row is
/// `kind "name" [field.path] key(args)..., "description";` where `kind` is a constructor of
/// [`Variable`] (`parameter`, `input`, `output`, `derivative`, `calculated`), the optional
/// `[field.path]` of the values gives the getter and the setter, and each `key(args)` is a
/// builder method (`unit(M)`, `positive()`, `get(|v| ...)`, `jacobian(|j| ...)`, ...).
/// A section may instead be written by a macro, `{ start_values!("" init 0) }`: rows that
/// several tables share, with a prefix of their names (`"front."`) and their field.
///
/// A `macro_rules!` table rather than a derive: a derive would need a proc-macro crate, and
/// outputs, whose getters are expressions, do not map onto struct fields.
macro_rules! table {
    ($(#[$doc:meta])* static $table:ident: [$model:ty];
     $(from $base:literal { $($body:tt)* })*) => {
        $(#[$doc])*
        static $table: [$crate::fmi2::variables::Variable<$model>;
            0 $(+ <[$crate::fmi2::variables::Variable<$model>]>::len(
                &$crate::fmi2::variables::table!(@rows $model; $($body)*)))*] =
            $crate::fmi2::variables::numbered(&[$(
                ($base, &$crate::fmi2::variables::table!(@rows $model; $($body)*))
            ),*]);
    };
    // A section of rows that a macro writes (`wheelset_parameters!("front." front)`): the
    // rows that several tables share, under a prefix of their names and their field.
    (@rows $model:ty; $rows:ident ! ($($args:tt)*)) => {
        $rows!($model; $($args)*)
    };
    (@rows $model:ty; $($kind:ident $name:tt $([$($path:tt)+])? $($key:ident($($arg:tt)*))*,
                        $desc:expr;)*) => {
        [$(
            $crate::fmi2::variables::Variable::<$model>::$kind($name, $desc)
                $(.access(|v| v.$($path)+, |v, x| v.$($path)+ = x))?
                $(.$key($($arg)*))*
        ),*]
    };
}
pub(crate) use table;

/// The four start values `y0 .. psid0` of a wheelset whose [`crate::model::InitialState`] is
/// the field `$field` of the values and whose states start at `$first`, named `$prefix` +
/// name: `from 20 { start_values!("" init 0) }`.
macro_rules! start_values {
    ($model:ty; $prefix:literal $field:ident $first:expr) => {{
        use $crate::fmi2::variables::units::{M, M_S, RAD, RAD_S};
        $crate::fmi2::variables::table!(@rows $model;
            parameter (concat!($prefix, "y0")) [$field.y0] unit(M) start_of($first),
                "Start value of the lateral displacement y";
            parameter (concat!($prefix, "yd0")) [$field.yd0] unit(M_S) start_of($first + 1),
                "Start value of the lateral velocity yd";
            parameter (concat!($prefix, "psi0")) [$field.psi0] unit(RAD) start_of($first + 2),
                "Start value of the yaw angle psi";
            parameter (concat!($prefix, "psid0")) [$field.psid0] unit(RAD_S)
                start_of($first + 3), "Start value of the yaw rate psid";
        )
    }};
}
pub(crate) use start_values;

/// The table from its sections `(first value reference, rows)`: each row gets its value
/// reference from its place. Sections must not overlap.
pub const fn numbered<M: FmuModel, const N: usize>(
    sections: &[(u32, &[Variable<M>])],
) -> [Variable<M>; N] {
    let mut table = [Variable::new("", Causality::Local, Variability::Fixed, ""); N];
    let (mut s, mut k, mut next) = (0, 0, 0);
    while s < sections.len() {
        let (base, rows) = sections[s];
        assert!(base >= next, "sections of value references overlap");
        let mut i = 0;
        while i < rows.len() {
            table[k] = rows[i];
            table[k].vr = base + i as u32;
            k += 1;
            i += 1;
        }
        next = base + rows.len() as u32;
        s += 1;
    }
    assert!(k == N, "the table's length is the number of its rows");
    table
}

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
/// `fmi2SetRealInputDerivatives`, of the input ramp and of the input columns of the Jacobian.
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

/// Table positions of the states and inputs `var` depends on at run time
/// (`ModelStructure/Outputs` and `/Derivatives`): the non-zero entries of its Jacobian row at
/// [`FmuModel::generic_point`], where every term of the equations acts.
pub fn run_time_dependencies<M: FmuModel>(var: &Variable<M>) -> Vec<usize> {
    let Some(row) = var.jacobian else {
        return Vec::new();
    };
    let gradient = row(&M::generic_point().jacobian());
    M::variables()
        .iter()
        .enumerate()
        .filter(|(_, known)| {
            known
                .jacobian_column()
                .is_some_and(|c| gradient.as_ref()[c] != 0.0)
        })
        .map(|(i, _)| i)
        .collect()
}

/// Table positions of the parameters named in `var.uses`; `None` for a name that is not in
/// the table.
pub fn parameters_used<M: FmuModel>(var: &Variable<M>) -> Result<Vec<usize>, String> {
    let vars = M::variables();
    let mut used = Vec::new();
    for word in var.uses.split_whitespace() {
        let before = used.len();
        used.extend(vars.iter().enumerate().filter_map(|(i, v)| {
            let hit = match word.strip_suffix('*') {
                Some(prefix) => v.name.starts_with(prefix),
                None => v.name == word,
            };
            hit.then_some(i)
        }));
        if used.len() == before {
            return Err(format!(
                "{}: uses {word}, which is not in the table",
                var.name
            ));
        }
    }
    Ok(used)
}

/// Table positions of what `var` depends on in initialization mode
/// (`ModelStructure/InitialUnknowns`): its run-time inputs, the start values of its run-time
/// states, and the parameters it uses.
pub fn initial_dependencies<M: FmuModel>(var: &Variable<M>) -> Vec<usize> {
    let vars = M::variables();
    let mut deps: Vec<usize> = run_time_dependencies(var)
        .into_iter()
        .filter_map(|i| match vars[i].state {
            // A state without a start value (the dissipated energy) starts at zero.
            Some(k) => vars.iter().position(|v| v.start_of == Some(k)),
            None => Some(i),
        })
        .collect();
    deps.extend(parameters_used(var).unwrap_or_default());
    deps.sort_unstable();
    deps.dedup();
    deps
}

/// Checks of a variable table that hold for every model; each model's tests call them.
#[cfg(test)]
pub(crate) mod checks {
    use super::*;

    /// Unique references and names; setters that write what the getters read and nothing
    /// else; names in `uses` that exist; one variable per state and per derivative.
    pub fn table_is_consistent<M: FmuModel>() {
        let vars = M::variables();
        for (i, a) in vars.iter().enumerate() {
            for b in &vars[i + 1..] {
                assert_ne!(a.vr, b.vr, "{} and {}", a.name, b.name);
                assert_ne!(a.name, b.name);
            }
            assert_eq!(by_reference::<M>(a.vr).map(|v| v.name), Some(a.name));
            parameters_used(a).unwrap();
        }
        assert!(by_reference::<M>(9999).is_none());
        assert!(by_reference::<M>(crate::fmi3::model_description::TIME_REFERENCE).is_none());

        let same = |a: f64, b: f64| a == b || (a.is_nan() && b.is_nan());
        for var in vars.iter().filter(|v| v.set.is_some()) {
            let default = M::default();
            let start = (var.get)(&default);
            // A value no default has; for an Integer, another whole number in its range.
            let probe = match var.value_type {
                ValueType::Real => 0.123_456,
                ValueType::Integer => {
                    assert!(
                        var.min.is_some() && var.max.is_some(),
                        "{} has a range",
                        var.name
                    );
                    assert!(var.unit.is_none(), "{}: an Integer has no unit", var.name);
                    assert_eq!(start.fract(), 0.0, "{}", var.name);
                    if Some(start) == var.max {
                        start - 1.0
                    } else {
                        start + 1.0
                    }
                }
            };
            let mut values = default.clone();
            (var.set.unwrap())(&mut values, probe);
            assert_eq!((var.get)(&values), probe, "{}", var.name);
            var.check_range(probe).unwrap();
            for other in vars.iter().filter(|o| o.set.is_some() && o.vr != var.vr) {
                assert!(
                    same((other.get)(&values), (other.get)(&default)),
                    "{} writes {}",
                    var.name,
                    other.name
                );
            }
        }

        let knowns = vars.iter().filter(|v| v.jacobian_column().is_some());
        assert_eq!(
            knowns.count(),
            M::nominals().len() + inputs::<M>().count(),
            "every state and every input is a known"
        );
        let every_output_has_a_row = vars
            .iter()
            .filter(|v| v.causality == Causality::Output || v.derivative_of.is_some())
            .all(|v| v.jacobian.is_some());
        assert!(every_output_has_a_row);
        let count = |f: fn(&Variable<M>) -> Option<usize>| vars.iter().filter_map(f).count();
        assert_eq!(count(|v| v.state), M::nominals().len(), "one per state");
        assert_eq!(
            count(|v| v.derivative_of),
            M::nominals().len(),
            "one der(...)"
        );
        assert_eq!(
            count(|v| v.event_indicator),
            M::EVENT_INDICATORS,
            "one variable per event indicator"
        );
        let point = M::generic_point();
        let mut indicators = vec![0.0; M::EVENT_INDICATORS];
        point.event_indicators(&mut indicators);
        for var in vars.iter().filter(|v| v.event_indicator.is_some()) {
            let k = var.event_indicator.unwrap();
            assert_eq!((var.get)(&point), indicators[k], "{}", var.name);
            assert!(
                indicators[k] != 1.0,
                "{} acts at the generic point",
                var.name
            );
        }
    }

    /// The values in initialization mode: states at their start values.
    fn at_start<M: FmuModel>(mut values: M) -> M {
        values.parameters_changed();
        values.restart_state();
        values
    }

    /// The `InitialUnknowns` dependencies, checked by perturbation: at each of `points`, every
    /// parameter, start value and input is moved by a small step, and the initial unknowns
    /// whose value changes must be exactly those that declare a dependency on it (at one
    /// point at least: some dependencies act only for some parameters).
    pub fn initial_dependencies_hold<M: FmuModel>(points: &[M]) {
        let vars = M::variables();
        let same = |a: f64, b: f64| a == b || (a.is_nan() && b.is_nan());
        for (u, unknown) in vars
            .iter()
            .enumerate()
            .filter(|(_, v)| v.is_initial_unknown())
        {
            let mut sensitive = vec![false; vars.len()];
            for point in points {
                // No point depends on a known the generic point does not show.
                if let Some(row) = unknown.jacobian {
                    let gradient = row(&at_start(point.clone()).jacobian());
                    let derived = run_time_dependencies(unknown);
                    for (k, known) in vars.iter().enumerate() {
                        let column = known.jacobian_column();
                        if column.is_some_and(|c| gradient.as_ref()[c] != 0.0) {
                            assert!(derived.contains(&k), "{} on {}", unknown.name, known.name);
                        }
                    }
                }
                let base = (unknown.get)(&at_start(point.clone()));
                for (k, known) in vars.iter().enumerate() {
                    let Some(set) = known.set else { continue };
                    let mut moved = point.clone();
                    let x = (known.get)(&moved);
                    let step = match known.value_type {
                        ValueType::Real => 1e-6 * (x.abs() + 1e-3),
                        ValueType::Integer => 1.0,
                    };
                    let up = known.max.is_none_or(|max| x + step <= max);
                    set(&mut moved, if up { x + step } else { x - step });
                    if !same((unknown.get)(&at_start(moved)), base) {
                        sensitive[k] = true;
                    }
                }
            }
            let found: Vec<usize> = (0..vars.len()).filter(|&k| sensitive[k]).collect();
            let name = |list: &[usize]| list.iter().map(|&k| vars[k].name).collect::<Vec<_>>();
            assert_eq!(
                name(&found),
                name(&initial_dependencies(unknown)),
                "initial dependencies of {} (index {u})",
                unknown.name
            );
        }
    }
}

#[cfg(test)]
mod tests {
    use super::checks::*;
    use crate::fmi2::model::FmuModel;
    use crate::fmi2::{frame, wheelset};
    use crate::model::DamperLaw;

    #[test]
    fn a_value_out_of_range_is_named_with_its_bound_and_a_zero_gets_a_hint() {
        let check = |name: &str, value: f64| {
            crate::fmi2::variables::by_name::<wheelset::Values>(name)
                .unwrap()
                .check_range(value)
                .unwrap_err()
        };
        assert_eq!(
            check("v", 0.0),
            "v must be > 0 (got 0): give v a start value (this FMU's is 83.33)"
        );
        assert_eq!(check("v", -10.0), "v must be > 0 (got -10)");
        assert_eq!(check("v", f64::NAN), "v must be finite (got NaN)");
        assert_eq!(check("chi", -1.0), "chi must be >= 0 (got -1)");
        assert_eq!(
            check("damper_x.eps", 1.5),
            "damper_x.eps must be <= 1 (got 1.5)"
        );
        assert!(
            crate::fmi2::variables::by_name::<wheelset::Values>("frame_y")
                .unwrap()
                .check_range(0.0)
                .is_ok()
        );
    }

    #[test]
    fn every_table_is_consistent() {
        table_is_consistent::<wheelset::Values>();
        table_is_consistent::<frame::Values>();
        table_is_consistent::<crate::fmi2::bogie::Values>();
    }

    #[test]
    fn initial_dependencies_of_the_bogie_hold_by_perturbation() {
        initial_dependencies_hold(&[crate::fmi2::bogie::Values::generic_point()]);
    }

    /// The wheelset at its generic point, and with dampers whose nonlinear term enters the
    /// linearisation (alpha = 0, beta = 1), so that the linear critical speed sees every
    /// damper coefficient it depends on.
    #[test]
    fn initial_dependencies_of_the_wheelset_hold_by_perturbation() {
        let generic = wheelset::Values::generic_point();
        let linear_limit = DamperLaw {
            c: 300.0,
            a: 2e3,
            alpha: 0.0,
            beta: 1.0,
            eps: 0.4,
        };
        let mut linear_dampers = generic.clone();
        linear_dampers.params = linear_dampers.params.with_dampers(linear_limit);
        initial_dependencies_hold(&[generic, linear_dampers]);
    }

    #[test]
    fn initial_dependencies_of_the_frame_hold_by_perturbation() {
        initial_dependencies_hold(&[frame::Values::generic_point()]);
    }
}
