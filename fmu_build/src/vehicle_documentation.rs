//! documentation/index.html of the vehicle FMU: the model, every variable,
//! the assumed data and how to couple it with the track FMU.

use crate::documentation::{page, table_of};
use track_subgrade::fmi2::variables::Causality;
use track_subgrade::fmi2::vehicle::variables::table;

/// The HTML documentation of VehicleCRH2C.fmu.
pub fn generate() -> String {
    let t = table();
    page(
        "VehicleCRH2C FMU",
        &format!(
            r#"<h1>VehicleCRH2C: the CRH2C car as a 10-DOF half car</h1>
<p>FMI 2.0 Co-Simulation FMU (GUID <code>{guid}</code>). One rail side of
the CRH2C car of "Numerical Analysis of Vibration Responses in High-Speed
Railways considering Mud Pumping Defect" (Shock and Vibration, 2019): car
body bounce and pitch, two bogies' bounce and pitch, four wheelsets' bounce,
on primary and secondary spring-dampers, with Hertzian wheel-rail contact
F = (dz / G)^1.5 for a compression dz = z_wheel - (zRail + eta) &gt;= 0, else 0,
G = 4.57e-8 R^-0.149 m/N^(2/3). Masses, inertias and suspensions are those
of one rail side: half of the full car's.</p>

<h2>Sign conventions and units</h2>
<p>SI units. <b>z is positive downward</b> (displacements, accelerations,
the wheel-rail force on the rail); pitch is positive nose down.
Displacements are measured from the unloaded vehicle on an undeformed rail;
gravity acts on every mass, so the static wheel load is about 68.67 kN.
Wheel 1 leads: wheel x = vehicle.startX + vehicle.speed t + offset, with
offsets +(lc + lt), +(lc - lt), -(lc - lt), -(lc + lt).</p>

<h2>Inputs</h2>
{inputs}
<h2>Outputs</h2>
{outputs}
<h2>Parameters</h2>
<p>All fixed: set them before <code>fmi2ExitInitializationMode</code>, where
they are checked; an invalid value fails initialization with a message naming
the parameter, the value and the valid range.</p>
{parameters}

<h2>Assumed data</h2>
<p>Not given in the paper and assumed from comparable cars: car body pitch
inertia 2.08e6 kg m2 (full car), bogie pitch inertia 3.93e3 kg m2, half
bogie distance 8.75 m, half wheelbase 1.25 m, wheel radius 0.43 m (through
the Hertz coefficient). Their descriptions above say "assumed".</p>

<h2>Initialization and stepping</h2>
<p>At <code>fmi2ExitInitializationMode</code> the static equilibrium is
solved on the current rail inputs (rail top = zRail + eta), so a run starts
without a drop transient. <code>fmi2DoStep(t, h)</code> advances in
n = ceil(h / solver.dt) equal substeps; inputs are held over a step unless
first input derivatives are set, then they vary linearly. Each substep is a
Newmark average-acceleration step (beta 1/4, gamma 1/2) in which the
end-of-substep Hertz forces are solved implicitly (Newton, tolerance 1e-11
of the static wheel load) against the end-of-substep rail top. Outputs are
those at the end of the step.</p>

<h2>Coupling with TrackSubgrade.fmu</h2>
<ul>
<li>Connect vehicle <code>wheel[i].x</code> and <code>wheel[i].F</code> to
the track's inputs of the same names, and the track's
<code>wheel[i].z</code> and <code>wheel[i].eta</code> to the vehicle's
<code>wheel[i].zRail</code> and <code>wheel[i].eta</code>.</li>
<li>Use the same <code>solver.dt</code> in both and a communication step
h = solver.dt. An explicit exchange (each FMU sees the other's values of the
previous step) is stable for the default data; for accuracy iterate each
step: save both states (<code>fmi2GetFMUstate</code>), step both, exchange,
restore and repeat until the forces agree. With h = solver.dt the converged
iteration reproduces the project's monolithic reference.</li>
<li>The contact is stiff (about 1.2e9 N/m at the static load): keep h at the
solver step when coupling.</li>
</ul>

<h2>Limits</h2>
<ul>
<li>Vertical dynamics of one rail side only; constant speed; the wheel may
lose contact (force 0) but the rail is not pulled up.</li>
<li>Non-finite inputs are rejected by <code>fmi2SetReal</code>; a step whose
contact forces do not converge fails with fmi2Error and rolls back.</li>
</ul>
"#,
            guid = t.guid(),
            inputs = table_of(&t, Causality::Input),
            outputs = table_of(&t, Causality::Output),
            parameters = table_of(&t, Causality::Parameter),
        ),
    )
}
