//! The fixed-step master: every component steps from t to t + h, then
//! every connection carries its output into its input (a Jacobi exchange,
//! as libcosim's fixed-step algorithm does), on the calling thread.

use std::collections::HashMap;

use fmu_runner::model_description::{ScalarVariable, SignalType};
use fmu_runner::{FmuInstance, FmuLibrary};

use crate::system::{boolean, Bound, System};

/// Exchanges of the initialization. The contact pair's largest wheel load
/// is 0.28 % off its static value after four passes and 0.008 % after six
/// (docs/coupling.md, "Starting a run"): each pass cuts the error about 6
/// times, so ten more leave about 1e-12. A fixed count, since the vehicle's
/// residual accelerations, about 1e-14 m/s2, move at round-off in every
/// pass and no pass leaves every value unchanged.
const INITIALIZATION_PASSES: usize = 16;

/// A value given for a variable before the initialization.
#[derive(Debug, Clone, PartialEq)]
pub enum Start {
    /// As the system file binds it.
    Bound(Bound),
    /// As text from the command line, read by the variable's own type.
    Text(String),
}

type Instance<'a> = FmuInstance<&'a FmuLibrary>;

/// A variable of a component: the component's index in the system, and
/// the variable.
type Port<'a> = (usize, &'a ScalarVariable);

fn variable<'a>(
    system: &System,
    libs: &'a [FmuLibrary],
    component: &str,
    name: &str,
) -> Result<Port<'a>, String> {
    let index = system
        .components
        .iter()
        .position(|c| c.name == component)
        .ok_or_else(|| format!("{component}.{name}: no component {component} in the system"))?;
    let v = libs[index]
        .variables()
        .get(name)
        .ok_or_else(|| format!("{component}.{name}: the FMU has no variable {name}"))?;
    Ok((index, v))
}

fn real<'a>(
    system: &System,
    libs: &'a [FmuLibrary],
    component: &str,
    name: &str,
) -> Result<Port<'a>, String> {
    let (index, v) = variable(system, libs, component, name)?;
    match v.signal_type {
        SignalType::Real(_) => Ok((index, v)),
        _ => Err(format!(
            "{component}.{name}: not a Real variable, which is all this master exchanges or records"
        )),
    }
}

/// `start` as a value of `v`'s own type.
fn typed(full_name: &str, v: &ScalarVariable, start: &Start) -> Result<Bound, String> {
    let text = match start {
        Start::Bound(b) => return Ok(b.clone()),
        Start::Text(t) => t,
    };
    match v.signal_type {
        SignalType::Real(_) => text
            .parse()
            .map(Bound::Real)
            .map_err(|_| format!("{full_name} = {text}: not a number (a Real variable)")),
        SignalType::Integer(_) => text.parse().map(Bound::Integer).map_err(|_| {
            format!("{full_name} = {text}: not a whole number from -2^31 to 2^31 - 1 (an Integer variable)")
        }),
        SignalType::Boolean(_) => boolean(text).map(Bound::Boolean).ok_or_else(|| {
            format!("{full_name} = {text}: not true, false, 1 or 0 (a Boolean variable)")
        }),
        _ => Err(format!(
            "{full_name}: neither Real, Integer nor Boolean, the types this master sets"
        )),
    }
}

fn set_start(
    instance: &Instance,
    full_name: &str,
    v: &ScalarVariable,
    start: &Start,
) -> Result<(), String> {
    let value = typed(full_name, v, start)?;
    let status = match (&v.signal_type, &value) {
        (SignalType::Real(_), Bound::Real(x)) => instance.set_reals(&HashMap::from([(v, *x)])),
        (SignalType::Integer(_), Bound::Integer(n)) => {
            instance.set_integers(&HashMap::from([(v, *n)]))
        }
        (SignalType::Boolean(_), Bound::Boolean(b)) => {
            instance.set_booleans(&HashMap::from([(v, i32::from(*b))]))
        }
        _ => {
            return Err(format!(
                "{full_name} = {value:?}: not of the variable's type"
            ))
        }
    };
    status.map_err(|e| format!("{full_name} = {value:?}: the FMU refused it ({e:?})"))
}

/// What each component is read for and what each connection carries.
struct Plan<'a> {
    system: &'a System,
    /// Per component, the variables read after each step.
    reads: Vec<Vec<&'a ScalarVariable>>,
    /// Per connection: (from component, variable), (to component, variable).
    carries: Vec<(Port<'a>, Port<'a>)>,
    /// Per recorded signal: its component and variable.
    records: Vec<Port<'a>>,
}

impl<'a> Plan<'a> {
    fn new(
        system: &'a System,
        libs: &'a [FmuLibrary],
        recorded: &[(String, String)],
    ) -> Result<Self, String> {
        let mut reads: Vec<Vec<&ScalarVariable>> = vec![Vec::new(); libs.len()];
        let mut read = |(i, v): Port<'a>| {
            if !reads[i].contains(&v) {
                reads[i].push(v);
            }
            (i, v)
        };
        let mut carries = Vec::new();
        for c in &system.connections {
            let from = read(real(system, libs, &c.from.0, &c.from.1)?);
            carries.push((from, real(system, libs, &c.to.0, &c.to.1)?));
        }
        let records = recorded
            .iter()
            .map(|(c, n)| real(system, libs, c, n).map(&mut read))
            .collect::<Result<_, _>>()?;
        Ok(Plan {
            system,
            reads,
            carries,
            records,
        })
    }

    /// Reads every component's outputs, then sets every connected input;
    /// returns the values read.
    fn exchange<'p>(
        &self,
        instances: &'p [Instance<'a>],
        inputs: &mut [HashMap<&'a ScalarVariable, f64>],
    ) -> Result<Vec<HashMap<&'p ScalarVariable, f64>>, String>
    where
        'a: 'p,
    {
        let values = instances
            .iter()
            .zip(&self.reads)
            .zip(&self.system.components)
            .map(|((instance, reads), c)| {
                instance
                    .get_reals(reads)
                    .map_err(|e| format!("{}: fmi2GetReal failed ({e:?})", c.name))
            })
            .collect::<Result<Vec<_>, _>>()?;
        for &((i, out), (j, into)) in &self.carries {
            inputs[j].insert(into, values[i][out]);
        }
        for ((instance, inputs), c) in instances
            .iter()
            .zip(inputs.iter())
            .zip(&self.system.components)
        {
            if !inputs.is_empty() {
                instance.set_reals(inputs).map_err(|e| {
                    format!(
                        "{}: fmi2SetReal of the connected inputs failed ({e:?})",
                        c.name
                    )
                })?;
            }
        }
        Ok(values)
    }
}

/// Runs `steps` steps of `h` s of `system`, whose components' libraries
/// are `libs` in the system's order, with `starts` ((component, variable),
/// value) given after the system's own bindings, recording `recorded`
/// (component, variable) after every step: per step, its end time, s,
/// then the recorded signals in order.
pub fn run(
    system: &System,
    libs: &[FmuLibrary],
    starts: &[((String, String), Start)],
    recorded: &[(String, String)],
    h: f64,
    steps: usize,
) -> Result<Vec<f64>, String> {
    let plan = Plan::new(system, libs, recorded)?;
    let instances = system
        .components
        .iter()
        .zip(libs)
        .map(|(c, lib)| {
            FmuInstance::instantiate(lib, false)
                .map_err(|e| format!("{}: fmi2Instantiate failed ({e:?})", c.name))
        })
        .collect::<Result<Vec<_>, _>>()?;
    let bindings = system.components.iter().flat_map(|c| {
        c.bindings
            .iter()
            .map(|(n, b)| ((c.name.clone(), n.clone()), Start::Bound(b.clone())))
    });
    for ((component, name), start) in bindings.chain(starts.iter().cloned()) {
        let (i, v) = variable(system, libs, &component, &name)?;
        set_start(&instances[i], &format!("{component}.{name}"), v, &start)?;
    }
    for (c, instance) in system.components.iter().zip(&instances) {
        instance
            .setup_experiment(system.start_time, None, None)
            .map_err(|e| format!("{}: fmi2SetupExperiment failed ({e:?})", c.name))?;
        instance
            .enter_initialization_mode()
            .map_err(|e| format!("{}: fmi2EnterInitializationMode failed ({e:?})", c.name))?;
    }
    let mut inputs = vec![HashMap::new(); libs.len()];
    for _ in 0..INITIALIZATION_PASSES {
        plan.exchange(&instances, &mut inputs)?;
    }
    for (c, instance) in system.components.iter().zip(&instances) {
        instance
            .exit_initialization_mode()
            .map_err(|e| format!("{}: fmi2ExitInitializationMode failed ({e:?})", c.name))?;
    }
    // Leaving initialization mode may move the outputs (the track solves
    // its static state once more): the first step starts from them.
    plan.exchange(&instances, &mut inputs)?;
    let mut rows = Vec::with_capacity(steps * (1 + plan.records.len()));
    for k in 0..steps {
        let t = system.start_time + k as f64 * h;
        for (c, instance) in system.components.iter().zip(&instances) {
            instance
                .do_step(t, h, true)
                .map_err(|e| format!("{}: fmi2DoStep at t = {t} s failed ({e:?})", c.name))?;
        }
        let values = plan.exchange(&instances, &mut inputs)?;
        rows.push(system.start_time + (k + 1) as f64 * h);
        rows.extend(plan.records.iter().map(|&(i, v)| values[i][v]));
    }
    Ok(rows)
}
