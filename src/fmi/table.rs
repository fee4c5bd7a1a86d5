//! The variable tables: one `static` table per model ([`FmuModel::variables`]), declared
//! with [`table!`], from which `modelDescription.xml`, the value-reference lookup, the start
//! values, the ranges that `validate` checks, the order of the inputs and the access rules of
//! the setters all come; and the dependencies both descriptions derive from a table. The
//! rows themselves ([`Variable`]) are in [`super::model`].

use super::model::{Causality, FmuModel, Variability, Variable};

/// Units of the tables; every one is declared in `UnitDefinitions`.
pub mod units {
    use crate::fmi::model::Unit;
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

/// The physical ranges of the settable variables, `(min, max)` in SI units, each row's
/// `within(...)`: the description's `min` and `max` say them, and every setter, the
/// initialization and a restored FMU state refuse a value outside. Wide enough for every
/// railway vehicle, for the "immovable body" of the tests (1e14 kg, N/m, N.s/m) and for the
/// study's harmonic-stroke rig (a 1.5e12 kg wheelset on 1e15 N/m springs); narrow enough that
/// no product in the equations overflows or underflows to a NaN (a speed of 1e-300 m/s, a
/// friction coefficient of 1e-320 did).
pub mod ranges {
    pub type Range = (f64, f64);
    pub const MASS: Range = (1.0, 1e18);
    pub const INERTIA: Range = (1.0, 1e18);
    /// Semi-spacings, rolling radius, semi-wheelbase.
    pub const LENGTH: Range = (0.01, 100.0);
    /// Equivalent conicity: real treads are 0.02 to 0.5.
    pub const CONICITY: Range = (0.0, 1.0);
    /// Axle load: 75 kN in the paper, about 350 kN on heavy-haul lines.
    pub const AXLE_LOAD: Range = (1e3, 1e7);
    /// Creep coefficient: the paper covers 50 to 400; 0 switches creep off.
    pub const CREEP: Range = (0.0, 1e4);
    pub const STIFFNESS: Range = (0.0, 1e18);
    pub const DAMPING: Range = (0.0, 1e18);
    /// The coefficient `a` of eq. (4), whose unit follows alpha and beta.
    pub const DAMPER_COEFFICIENT: Range = (0.0, 1e18);
    /// The exponents of eq. (4): the paper's laws use 0 to 1.
    pub const EXPONENT: Range = (0.0, 4.0);
    /// Wet rail with leaves to sanded dry rail is 0.02 to 0.6.
    pub const FRICTION: Range = (0.01, 2.0);
    pub const CLEARANCE: Range = (0.0, 0.1);
    /// Forward speed: below 1 m/s linear creep theory does not hold (the creepages divide
    /// by v), and 300 m/s is twice the rail speed record.
    pub const SPEED: Range = (1.0, 300.0);
    /// Lateral displacements: far beyond any flange clearance.
    pub const LATERAL: Range = (-1.0, 1.0);
    pub const LATERAL_RATE: Range = (-50.0, 50.0);
    pub const ANGLE: Range = (-1.0, 1.0);
    pub const ANGULAR_RATE: Range = (-50.0, 50.0);
    /// Suspension forces and moments between bodies.
    pub const FORCE: Range = (-1e12, 1e12);
    /// Signed heights between levels of a body (the carbody's centre of gravity above its
    /// secondary springs): a coach's are within a few metres either way.
    pub const HEIGHT: Range = (-10.0, 10.0);
    /// Gravitational acceleration: 0 (the term left out) to well beyond the Earth's 9.81.
    pub const GRAVITY: Range = (0.0, 100.0);
}

/// Declares a model's variable table: one row per variable, in sections that each start at a
/// value reference; within a section the references count up by one. A row is
/// `kind "name" [field.path] key(args)..., "description";` where `kind` is a constructor of
/// [`Variable`] (`parameter`, `input`, `output`, `derivative`, `calculated`), the optional
/// `[field.path]` of the values gives the getter and the setter, and each `key(args)` is a
/// builder method (`unit(M)`, `within(ranges::MASS)`, `get(|v| ...)`, `jacobian(|j| ...)`, ...).
/// A section may instead be written by a macro, `{ start_values!("" init 0) }`: rows that
/// several tables share, with a prefix of their names (`"front."`) and their field.
///
/// A `macro_rules!` table rather than a derive: a derive would need a proc-macro crate, and
/// outputs, whose getters are expressions, do not map onto struct fields.
macro_rules! table {
    ($(#[$doc:meta])* static $table:ident: [$model:ty];
     $(from $base:literal { $($body:tt)* })*) => {
        $(#[$doc])*
        static $table: [$crate::fmi::model::Variable<$model>;
            0 $(+ <[$crate::fmi::model::Variable<$model>]>::len(
                &$crate::fmi::table::table!(@rows $model; $($body)*)))*] =
            $crate::fmi::table::numbered(&[$(
                ($base, &$crate::fmi::table::table!(@rows $model; $($body)*))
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
            $crate::fmi::model::Variable::<$model>::$kind($name, $desc)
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
        use $crate::fmi::table::ranges;
        use $crate::fmi::table::units::{M, M_S, RAD, RAD_S};
        $crate::fmi::table::table!(@rows $model;
            parameter (concat!($prefix, "y0")) [$field.y0] unit(M) within(ranges::LATERAL) start_of($first),
                "Start value of the lateral displacement y";
            parameter (concat!($prefix, "yd0")) [$field.yd0] unit(M_S) within(ranges::LATERAL_RATE)
                start_of($first + 1),
                "Start value of the lateral velocity yd";
            parameter (concat!($prefix, "psi0")) [$field.psi0] unit(RAD) within(ranges::ANGLE)
                start_of($first + 2),
                "Start value of the yaw angle psi";
            parameter (concat!($prefix, "psid0")) [$field.psid0] unit(RAD_S)
                within(ranges::ANGULAR_RATE) start_of($first + 3), "Start value of the yaw rate psid";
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

/// Table positions of the states and inputs `var` depends on at run time
/// (`ModelStructure/Outputs`, `/Derivatives` and FMI 3.0's `/EventIndicator`): the non-zero
/// entries of its Jacobian row at [`FmuModel::generic_point`], where every term of the
/// equations acts; for an event indicator, which has no Jacobian row, the knowns whose
/// change moves it there.
pub fn run_time_dependencies<M: FmuModel>(var: &Variable<M>) -> Vec<usize> {
    let Some(row) = var.jacobian else {
        return var
            .event_indicator
            .map(indicator_dependencies::<M>)
            .unwrap_or_default();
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

/// The states and inputs that move event indicator `k` at the generic point. A known that
/// does not enter the switching function cannot change it at all, so any change, however
/// small, is a dependency; the step is large enough that none that enters is lost.
fn indicator_dependencies<M: FmuModel>(k: usize) -> Vec<usize> {
    let indicator = |point: &M| {
        let mut out = vec![0.0; M::EVENT_INDICATORS];
        point.event_indicators(&mut out);
        out[k]
    };
    let generic = M::generic_point();
    let at_generic = indicator(&generic);
    let moved = |known: &Variable<M>| {
        let mut point = generic.clone();
        match (known.state, known.set) {
            (Some(s), _) => {
                let x = &mut point.state_mut()[s];
                *x += 1e-3 * x.abs().max(M::nominals()[s]);
            }
            (None, Some(set)) => {
                let x = (known.get)(&point);
                set(&mut point, x + 1e-3 * x.abs().max(1.0));
                point.parameters_changed();
            }
            (None, None) => return false,
        }
        indicator(&point) != at_generic
    };
    M::variables()
        .iter()
        .enumerate()
        .filter(|(_, known)| known.jacobian_column().is_some() && moved(known))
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
    use crate::fmi::model::{by_reference, inputs, ValueType};

    /// Unique references and names; units and display units that `UnitDefinitions`
    /// declares; setters that write what the getters read and nothing else; names in `uses`
    /// that exist; one variable per state and per derivative.
    pub fn table_is_consistent<M: FmuModel>() {
        let vars = M::variables();
        for (i, a) in vars.iter().enumerate() {
            if let Some(unit) = a.unit {
                assert!(
                    crate::fmi::description::unit_is_declared(unit, a.display_unit),
                    "{}: unit {unit} / display unit {:?} is not in UnitDefinitions",
                    a.name,
                    a.display_unit
                );
            }
            for b in &vars[i + 1..] {
                assert_ne!(a.vr, b.vr, "{} and {}", a.name, b.name);
                assert_ne!(a.name, b.name);
            }
            assert_eq!(by_reference::<M>(a.vr).map(|v| v.name), Some(a.name));
            parameters_used(a).unwrap();
        }
        assert!(by_reference::<M>(9999).is_none());

        let same = |a: f64, b: f64| a == b || (a.is_nan() && b.is_nan());
        for var in vars.iter().filter(|v| v.set.is_some()) {
            let default = M::default();
            let start = (var.get)(&default);
            // Every settable variable has a physical range (`ranges`).
            let (Some(min), Some(max)) = (var.min, var.max) else {
                panic!("{} has no range", var.name)
            };
            // A value no default has; for an Integer, another whole number in its range.
            let probe = match var.value_type {
                ValueType::Real => min + 0.123_456 * (max - min),
                ValueType::Integer => {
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
