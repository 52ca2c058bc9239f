//! Verification rungs 4 and 5: a constant force moving along the rail.
//!
//! Rung 4: rail on dense fasteners over nearly rigid layers, undamped, with a
//! heavy rail so that the critical speed v_cr = (4 k EI / m^2)^(1/4) is
//! 87 m/s; the speed is raised smoothly, and the deflection around the load
//! after 20 m at constant speed is compared
//! with the closed-form steady state of the Winkler beam.
//!
//! Rung 5: the rail alone (fasteners of negligible stiffness) is a simply
//! supported beam; its mid-span deflection is compared with Fryba's series.

use std::f64::consts::PI;
use track_subgrade::params::MudPumping;
use track_subgrade::{TrackModel, TrackParams, WheelLoad};

const FORCE: f64 = 68.7e3;

fn winkler_track(mass_scale: f64) -> TrackParams {
    let spacing = 0.1575;
    let mut p = TrackParams {
        track_length: 40.32,
        // A short track: no absorbing layer at its ends.
        absorbing_length: 0.0,
        monitor_x: 20.16 + 2.52,
        mud_pumping: MudPumping {
            start: 20.16,
            ..TrackParams::default().mud_pumping
        },
        fastener_spacing: spacing,
        fastener_stiffness: 5.0e7 * spacing / 0.63,
        fastener_damping: 0.0,
        element_length: spacing,
        rail_mass: 60.64 * mass_scale,
        dt: 2.5e-4,
        ..TrackParams::default()
    };
    for layer in [
        &mut p.slab,
        &mut p.base,
        &mut p.upper,
        &mut p.bottom,
        &mut p.body,
    ] {
        layer.youngs_modulus *= 1.0e4;
    }
    p.ca.stiffness *= 1.0e4;
    p.contact.stiffness *= 1.0e4;
    p
}

fn winkler_steady_state(p: &TrackParams, speed: f64, xi: f64) -> f64 {
    let ei = p.rail_youngs_modulus * p.rail_second_moment;
    let k = p.fastener_stiffness / p.fastener_spacing;
    let beta = (k / (4.0 * ei)).powf(0.25);
    let v_cr = (4.0 * k * ei / p.rail_mass.powi(2)).powf(0.25);
    let alpha = speed / v_cr;
    let a = (1.0 - alpha * alpha).sqrt();
    let b = (1.0 + alpha * alpha).sqrt();
    let r = beta * xi.abs();
    FORCE * beta / (2.0 * k * a) * (-a * r).exp() * ((b * r).cos() + (a / b) * (b * r).sin())
}

#[test]
fn moving_load_reaches_the_winkler_steady_state() {
    let p = winkler_track(100.0);
    let ei = p.rail_youngs_modulus * p.rail_second_moment;
    let k = p.fastener_stiffness / p.fastener_spacing;
    let v_cr = (4.0 * k * ei / p.rail_mass.powi(2)).powf(0.25);
    for ratio in [0.3, 0.6] {
        let speed = ratio * v_cr;
        let mut model = TrackModel::new(p.clone()).unwrap();
        // The speed rises smoothly from 0 over `ramp` s, so that the
        // undamped start-up transient stays small, then is held for 20 m.
        let (x0, ramp) = (4.0, 0.3);
        let position = |t: f64| {
            if t < ramp {
                x0 + speed * (0.5 * t - ramp / (2.0 * PI) * (PI * t / ramp).sin())
            } else {
                x0 + speed * (t - 0.5 * ramp)
            }
        };
        model
            .equilibrate(&[WheelLoad {
                x: x0,
                force: FORCE,
            }])
            .unwrap();
        let steps = ((ramp + 20.0 / speed) / p.dt).round() as usize;
        for n in 1..=steps {
            let x = position(p.dt * n as f64);
            model.step(p.dt, &[WheelLoad { x, force: FORCE }]).unwrap();
        }
        let x_load = position(p.dt * steps as f64);
        let peak = winkler_steady_state(&p, speed, 0.0);
        let mut worst: f64 = 0.0;
        for i in -30..=30 {
            let xi = 0.1 * i as f64;
            let fem = model.rail_displacement(x_load + xi);
            worst = worst.max((fem - winkler_steady_state(&p, speed, xi)).abs() / peak);
        }
        let fem_peak = model.rail_displacement(x_load);
        println!(
            "v/v_cr = {ratio}: FEM {fem_peak:e} m, steady state {peak:e} m, worst shape error {:.2} % of peak",
            100.0 * worst
        );
        // 1.5 % (the issue asks 3 %; 0.6 % is reached at 0.6 v_cr): the
        // residue of the undamped start-up transient and the discrete
        // supports (beta a = 0.21).
        assert!((fem_peak - peak).abs() < 0.015 * peak);
        assert!(worst < 0.015);
    }
}

#[test]
fn simply_supported_rail_matches_frybas_series() {
    let mut p = TrackParams {
        track_length: 10.08,
        // A short track: no absorbing layer at its ends.
        absorbing_length: 0.0,
        monitor_x: 2.52,
        mud_pumping: MudPumping {
            start: 0.0,
            ..TrackParams::default().mud_pumping
        },
        fastener_stiffness: 1.0e-6,
        fastener_damping: 0.0,
        // The free rail span deflects by about 0.1 m under the test force:
        // far beyond a real track, and exactly what this case checks.
        displacement_limit: 10.0,
        ..TrackParams::default()
    };
    p.dt = 5e-5;
    let (ei, m, l) = (
        p.rail_youngs_modulus * p.rail_second_moment,
        p.rail_mass,
        p.track_length,
    );
    let omega_1 = (PI / l).powi(2) * (ei / m).sqrt();
    let alpha = 0.5;
    let speed = alpha * omega_1 * l / PI;
    let omega = PI * speed / l;
    let w0 = 2.0 * FORCE * l.powi(3) / (PI.powi(4) * ei);
    let series = |x: f64, t: f64| -> f64 {
        (1..=60)
            .map(|j| {
                let j = j as f64;
                let omega_j = j * j * omega_1;
                (j * PI * x / l).sin() / (j * j * (j * j - alpha * alpha))
                    * ((j * omega * t).sin() - alpha / j * (omega_j * t).sin())
            })
            .sum::<f64>()
            * w0
    };
    let mut model = TrackModel::new(p.clone()).unwrap();
    model
        .equilibrate(&[WheelLoad {
            x: 0.0,
            force: FORCE,
        }])
        .unwrap();
    let steps = (l / speed / p.dt).floor() as usize;
    let mut peak: f64 = 0.0;
    let mut worst: f64 = 0.0;
    for n in 1..=steps {
        let t = p.dt * n as f64;
        model
            .step(
                p.dt,
                &[WheelLoad {
                    x: speed * t,
                    force: FORCE,
                }],
            )
            .unwrap();
        let reference = series(0.5 * l, t);
        peak = peak.max(reference.abs());
        worst = worst.max((model.rail_displacement(0.5 * l) - reference).abs());
    }
    println!(
        "Fryba: peak {peak:e} m, worst error {:.3} % of peak",
        100.0 * worst / peak
    );
    // 0.05 % (the issue asks 2 %; 0.001 % is reached): rail elements of
    // 0.315 m and the step resolve the first modes that carry the response.
    assert!(worst < 0.0005 * peak);
}
