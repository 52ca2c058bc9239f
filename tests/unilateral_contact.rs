//! The unilateral base-subgrade contact (`contact.unilateral`): its
//! bilateral limit and a car's dynamic passage over a void. The static
//! deflection and lifted length are checked against an independent
//! solution in `void_oracle.rs`.

use track_subgrade::passage::centred_case;
use track_subgrade::passage::static_wheels;
use track_subgrade::vehicle::VehicleParams;
use track_subgrade::{TrackModel, TrackParams, TrackState, WheelLoad};

const MONITOR: f64 = 52.92;

/// The 100.8 m track with its section at [`MONITOR`] and `void` m of mud
/// pumping centred there.
fn track(void: f64, unilateral: bool) -> TrackParams {
    TrackParams {
        contact_unilateral: unilateral,
        ..centred_case(100.8, void)
    }
}

/// On intact track the self-weight keeps the contact closed under a
/// static car (away from the track's ends), so the unilateral model must
/// give the bilateral answers. It differs only by its lumped springs:
/// tolerance 0.5 %, the lumping error (h / L)^2 / 12 of a spring layer for
/// elements of h = 0.63 m under a load spread over the rail's bending
/// length, L of about 3 m.
#[test]
fn a_contact_that_stays_closed_gives_the_bilateral_answers() {
    let car = VehicleParams::default();
    // The first wheel stands at the section.
    let wheels = static_wheels(&car, MONITOR - car.wheel_offsets()[0]);
    let mut answers = Vec::new();
    for unilateral in [false, true] {
        let mut model = TrackModel::new(track(0.0, unilateral)).expect("model");
        if unilateral {
            println!(
                "self-weight pressure at the section: {:.2} kPa",
                1e-3 * model.contact_pressure(MONITOR)
            );
        }
        model.equilibrate(&wheels).expect("static solve");
        let s = model.section();
        answers.push([s.rail_z, s.slab_z, s.base_z]);
        assert_eq!(s.lifted_length, 0.0, "unilateral {unilateral}");
    }
    // What the bilateral contact pulls beside 6.3 m of mud pumping with
    // the car's first bogie centred on it, for the docs.
    let offsets = car.wheel_offsets();
    let bogie = MONITOR - 0.5 * (offsets[0] + offsets[1]);
    let mut void = TrackModel::new(track(6.3, false)).expect("model");
    void.equilibrate(&static_wheels(&car, bogie))
        .expect("static solve");
    let least = (0..=1008)
        .map(|i| void.contact_pressure(0.1 * i as f64))
        .fold(f64::INFINITY, f64::min);
    println!(
        "bilateral, 6.3 m, a bogie centred: least contact pressure {:.1} kPa",
        1e-3 * least
    );
    for (name, (b, u)) in ["rail", "slab", "base"]
        .iter()
        .zip(answers[0].iter().zip(&answers[1]))
    {
        let error = (u - b).abs() / b.abs();
        println!(
            "{name}: bilateral {b:e} m, unilateral {u:e} m ({:.4} %)",
            100.0 * error
        );
        assert!(error < 0.005, "{name}");
    }
}

/// What a car's passage over the 6.3 m void shows.
struct Passage {
    /// Rail, slab and base displacement peaks at the section, m.
    peaks: [f64; 3],
    /// The largest lifted length, m, and that of the track at rest before
    /// the car comes.
    lifted: f64,
    at_rest: f64,
    /// The largest energy imbalance, J (see [`energy`]), and the largest
    /// energy, J.
    imbalance: f64,
    energy: f64,
}

/// The track's mechanical energy from the self-weight equilibrium, J:
/// kinetic, strain of the matrices, and what the open and closed contact
/// springs change in it.
fn energy(m: &TrackModel) -> f64 {
    let s = m.state();
    let sys = m.system();
    0.5 * sys.mass.form(&sys.pattern, &s.velocity, &s.velocity)
        + 0.5
            * sys
                .stiffness
                .form(&sys.pattern, &s.displacement, &s.displacement)
        + m.contact_potential_excess()
}

/// The damping's dissipation over the step from `before` to `after`, J:
/// (u' - u)^T C (v + v') / 2.
fn dissipation(m: &TrackModel, before: &TrackState, after: &TrackState) -> f64 {
    let du: Vec<f64> = after
        .displacement
        .iter()
        .zip(&before.displacement)
        .map(|(a, b)| a - b)
        .collect();
    let v_mean: Vec<f64> = after
        .velocity
        .iter()
        .zip(&before.velocity)
        .map(|(a, b)| 0.5 * (a + b))
        .collect();
    let sys = m.system();
    sys.damping.form(&sys.pattern, &du, &v_mean)
}

/// A car's wheel loads passing the 6.3 m void at `speed` km/h with step
/// `dt` s, from the static state 20 m before the section over 40 m. The
/// energy balance sums the loads' work by the trapezoidal rule, (f + f')
/// / 2 . (u' - u), each f . u read as the rail displacement under the
/// wheels.
fn passage(speed: f64, dt: f64) -> Passage {
    let p = TrackParams {
        dt,
        ..track(6.3, true)
    };
    let mut model = TrackModel::new(p).expect("model");
    let at_rest = model.section().lifted_length;
    let car = VehicleParams::default();
    let start = MONITOR - 20.0;
    let v = speed / 3.6;
    model
        .equilibrate(&static_wheels(&car, start))
        .expect("static start");
    let steps = (40.0 / v / dt).round() as usize;
    let mut peaks = [0.0f64; 3];
    let mut lifted = 0.0f64;
    let (mut work, mut dissipated, mut imbalance) = (0.0, 0.0, 0.0f64);
    let start_energy = energy(&model);
    let mut largest = start_energy;
    let loaded = |m: &TrackModel, wheels: &[WheelLoad]| -> f64 {
        wheels
            .iter()
            .map(|w| w.force * m.rail_displacement(w.x))
            .sum()
    };
    for k in 1..=steps {
        let old = static_wheels(&car, start + v * (k - 1) as f64 * dt);
        let wheels = static_wheels(&car, start + v * k as f64 * dt);
        let before = model.state();
        let (old_before, new_before) = (loaded(&model, &old), loaded(&model, &wheels));
        model
            .step(dt, &wheels)
            .unwrap_or_else(|e| panic!("step {k} at {speed} km/h: {e}"));
        let (old_after, new_after) = (loaded(&model, &old), loaded(&model, &wheels));
        work += 0.5 * (old_after - old_before + new_after - new_before);
        dissipated += dissipation(&model, &before, &model.state());
        let e = energy(&model);
        largest = largest.max(e);
        imbalance = imbalance.max((e - start_energy - (work - dissipated)).abs());
        let s = model.section();
        for (peak, value) in peaks.iter_mut().zip([s.rail_z, s.slab_z, s.base_z]) {
            *peak = peak.max(value);
        }
        lifted = lifted.max(s.lifted_length);
    }
    Passage {
        peaks,
        lifted,
        at_rest,
        imbalance,
        energy: largest,
    }
}

/// A car passing the void at 250 and 350 km/h: every step settles its
/// contact (a step that does not is an error), the base lifts beside the
/// void by more than a metre beyond what its self-weight over the void
/// lifts before the car comes, the displacement peaks converge in the
/// time step, and so does the energy balance. Tolerance 2 % on the peaks
/// between dt = 1e-4 s and 5e-5 s: the scheme's period error (omega dt)^2
/// / 12 is under 0.1 % for the track's modes below 100 Hz, and a spring
/// opens or closes up to one step late, while the load moves 10 mm,
/// against lifted stretches of metres. The energy imbalance comes from
/// springs that switch inside a step (see the dropped load below): it must
/// be smaller at 5e-5 s than at 1e-4 s.
#[test]
fn a_car_passing_a_void_lifts_the_base_beside_it_and_converges_in_time() {
    for speed in [250.0, 350.0] {
        let coarse = passage(speed, 1e-4);
        let fine = passage(speed, 5e-5);
        println!(
            "{speed} km/h: lifted {:.3} m (at rest {:.3} m)",
            coarse.lifted, coarse.at_rest
        );
        assert!(
            coarse.lifted > coarse.at_rest + 1.0,
            "{speed} km/h: lifted {} m",
            coarse.lifted
        );
        for (name, (c, f)) in ["rail", "slab", "base"]
            .iter()
            .zip(coarse.peaks.iter().zip(&fine.peaks))
        {
            let error = (c - f).abs() / f.abs();
            println!(
                "  {name}: {:.4} mm at 1e-4 s, {:.4} mm at 5e-5 s ({:.3} %)",
                1e3 * c,
                1e3 * f,
                100.0 * error
            );
            assert!(error < 0.02, "{speed} km/h, {name}");
        }
        println!(
            "  energy imbalance {:.3e} J at 1e-4 s, {:.3e} J at 5e-5 s, of an energy up to {:.1} J",
            coarse.imbalance, fine.imbalance, coarse.energy
        );
        assert!(fine.imbalance < coarse.imbalance, "{speed} km/h");
    }
}

/// Largest energy imbalance, J, and the work of the load, J, of a wheel
/// load dropped at rest onto the rail over the void and held for 0.2 s,
/// with every damper off but the end dashpots: the track's energy
/// (kinetic, strain of the matrices, and what the open and closed contact
/// springs change in it) against the work of the load less what the
/// dashpots take, all summed by the trapezoidal rule from the public
/// matrices and state.
fn energy_imbalance(unilateral: bool, dt: f64) -> (f64, f64) {
    let p = TrackParams {
        dt,
        damping_ratio: 0.0,
        fastener_damping: 0.0,
        ca: track_subgrade::params::Interface {
            damping: 0.0,
            ..TrackParams::default().ca
        },
        ..track(6.3, unilateral)
    };
    let mut model = TrackModel::new(p).expect("model");
    let load = [WheelLoad {
        x: MONITOR,
        force: 68.67e3,
    }];
    let (mut work, mut dissipated) = (0.0, 0.0);
    let start = energy(&model);
    let mut largest = 0.0f64;
    for k in 0..(0.2 / dt).round() as usize {
        let before = model.state();
        let rail_before = model.rail_displacement(MONITOR);
        model.step(dt, &load).expect("step");
        let after = model.state();
        // The state at rest is in equilibrium with no load.
        let force_before = if k == 0 { 0.0 } else { load[0].force };
        let mean_force = 0.5 * (force_before + load[0].force);
        work += mean_force * (model.rail_displacement(MONITOR) - rail_before);
        dissipated += dissipation(&model, &before, &after);
        largest = largest.max((energy(&model) - start - (work - dissipated)).abs());
    }
    (largest, work)
}

/// The energy balance of a load dropped over the void.
///
/// Bilateral: the average acceleration scheme keeps it exactly for a linear
/// system, so to round-off: 1e-9 of the work.
///
/// Unilateral: a spring that opens or closes inside a step breaks it by
/// the energy of the spring's overshoot within the step, which vanishes
/// with the step. Asserted: the imbalance falls at each halving of the
/// step from 1e-4 s to 2.5e-5 s (the dropped load makes the base bounce
/// and lift over up to 16 m). The test prints it: 2.3e-1, 1.1e-1 and
/// 3.7e-2 J against a work of about 118 J. That is 2.0e-3 of the work at
/// 1e-4 s, above the 1e-3 that gap rates of 1 mm/s would give: the
/// bouncing base opens its gap faster.
#[test]
fn the_energy_balances_while_the_base_lifts_and_lands() {
    let (bilateral, work) = energy_imbalance(false, 1e-4);
    println!("bilateral: imbalance {bilateral:.3e} J of a work of {work:.3} J");
    assert!(bilateral < 1e-9 * work);
    let mut last = f64::INFINITY;
    for dt in [1e-4, 5e-5, 2.5e-5] {
        let (imbalance, work) = energy_imbalance(true, dt);
        println!("unilateral, dt = {dt:e} s: imbalance {imbalance:.3e} J of a work of {work:.3} J");
        assert!(imbalance < last, "dt = {dt:e} s");
        last = imbalance;
    }
}
