//! documentation/index.html of the FMU: what the model is, every variable
//! with its unit and meaning, sign conventions, coupling advice, limits and
//! how to cite the source paper. Generated from the variable table like the
//! modelDescription, so the two list the same variables.

use track_subgrade::fmi2::variables::{Causality, Start, VariableTable};

/// Escapes text for HTML.
pub(crate) fn escape(text: &str) -> String {
    text.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// An HTML table of the variables of `causality`.
pub(crate) fn table_of<B>(table: &VariableTable<B>, causality: Causality) -> String {
    let mut rows = String::new();
    for v in table.variables.iter().filter(|v| v.causality == causality) {
        let start = match v.start {
            Some(Start::Real(x)) => format!("{x}"),
            Some(Start::Integer(i)) => i.to_string(),
            Some(Start::Boolean(b)) => b.to_string(),
            None => String::new(),
        };
        rows.push_str(&format!(
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            escape(&v.name),
            v.vr,
            escape(if v.unit.is_empty() { "-" } else { v.unit }),
            escape(&start),
            escape(&v.description)
        ));
    }
    format!(
        "<table>\n<tr><th>name</th><th>value reference</th><th>unit</th><th>start</th><th>meaning</th></tr>\n{rows}</table>\n"
    )
}

/// A whole HTML page titled `title` around `body`, in the style both FMUs'
/// documentation shares.
pub fn page(title: &str, body: &str) -> String {
    format!(
        r#"<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<title>{title}</title>
<style>
body {{ font-family: sans-serif; max-width: 60em; margin: 2em auto; line-height: 1.4; }}
table {{ border-collapse: collapse; }}
td, th {{ border: 1px solid #bbb; padding: 0.2em 0.5em; text-align: left; vertical-align: top; }}
</style>
</head>
<body>
{body}</body>
</html>
"#
    )
}

/// The HTML documentation of an FMU with `wheels` wheels.
pub fn generate(wheels: usize) -> String {
    let t = VariableTable::new(wheels);
    page(
        "TrackSubgrade FMU",
        &format!(
            r#"<h1>TrackSubgrade: slab track on a layered subgrade with mud pumping</h1>
<p>FMI 2.0 Co-Simulation FMU (GUID <code>{guid}</code>, {wheels} wheels). A 2D
finite-element model of one rail of a CRTS I slab track: Euler-Bernoulli rail
on discrete fasteners, finite slabs with gaps, CA mortar, concrete base,
base-subgrade contact with a mud-pumping zone in which the contact carries
nothing (or a residual fraction), and three elastic subgrade layers. Time
integration by the Newmark average-acceleration scheme with a constant,
once-factorized effective matrix. Before the first step the static equilibrium
under the initial wheel forces is solved, so a run starts without a drop
transient.</p>

<h2>Sign conventions and units</h2>
<p>SI units throughout. <b>z is positive downward</b>: displacements,
velocities, accelerations and wheel-rail forces on the rail. Displacements are
measured from the unloaded equilibrium; track self-weight is not applied.
Contact pressure is positive in compression. x runs along the track from 0 to
<code>track.length</code>.</p>

<h2>Inputs</h2>
{inputs}
<h2>Outputs</h2>
{outputs}
<h2>Parameters</h2>
<p>All parameters are fixed: set them before
<code>fmi2ExitInitializationMode</code>, where they are checked; an invalid
value fails initialization with a message naming the parameter, the value and
the valid range.</p>
{parameters}

<h2>Stepping</h2>
<p><code>fmi2DoStep(t, h)</code> advances in n = ceil(h / solver.dt) equal
substeps of h / n; variable communication steps are allowed (a new substep size
refactorizes the effective matrix once). Inputs are held over a step unless
first input derivatives were set with
<code>fmi2SetRealInputDerivatives</code>; then they vary linearly over the
step. After a step the inputs hold their end values and the derivatives are
cleared. The wheel loads of a substep are those at its end.</p>

<h2>Coupling with a vehicle</h2>
<ul>
<li>The FMU is <b>force in, displacement out</b>: feed the wheel-rail forces
and positions, read <code>wheel[i].z</code> (and <code>wheel[i].v</code>,
<code>wheel[i].eta</code>) to compute the contact deflection of the vehicle's
Hertz springs.</li>
<li>Explicit exchange at h = solver.dt with a plain fixed-step master runs
stably for the default track.</li>
<li>For accuracy use the iterative scheme: <code>fmi2GetFMUstate</code>, step,
read the rail displacement, update the Hertz forces,
<code>fmi2SetFMUstate</code>, repeat the step until the forces converge.
Setting a state with unchanged parameters does not refactorize.</li>
<li>States serialize to self-contained, versioned, checksummed bytes
(<code>fmi2SerializeFMUstate</code>); damaged or foreign bytes are rejected
with an error.</li>
</ul>

<h2>Limits</h2>
<ul>
<li>2D, one rail, linear: no lateral dynamics, no plasticity, no unilateral
contact of the wheel (the vehicle model must let the Hertz force drop to
zero).</li>
<li>A wheel outside [0, track.length] must carry zero force; otherwise the
step fails with fmi2Error, the outputs keep their last good values and
<code>fmi2GetRealStatus(fmi2LastSuccessfulTime)</code> tells where. Recover
with <code>fmi2SetFMUstate</code> or <code>fmi2Reset</code>.</li>
<li>Non-finite inputs are rejected by <code>fmi2SetReal</code>.</li>
<li>No directional derivatives, no output derivatives, Co-Simulation
only.</li>
</ul>

<h2>How to cite</h2>
<p>The model follows "Numerical Analysis of Vibration Responses in High-Speed
Railways considering Mud Pumping Defect", <i>Shock and Vibration</i>, 2019.
Please cite that paper for the model and this FMU for the implementation.</p>
"#,
            guid = t.guid(),
            inputs = table_of(&t, Causality::Input),
            outputs = table_of(&t, Causality::Output),
            parameters = table_of(&t, Causality::Parameter),
        ),
    )
}
