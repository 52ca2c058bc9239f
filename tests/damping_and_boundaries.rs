//! The damping and the absorbing boundary against theory that owes
//! nothing to the code under test.
//!
//! 1. Free decay of the soil layer's first vertical mode. A homogeneous
//!    layer on the fixed bottom, pressed uniformly along the whole track
//!    and released, rings in its quarter-wave modes. The first one's modal
//!    coordinate (the displacement at the track's centre, weighted by
//!    sin(pi h / 2H) over the height h above the bottom, which the higher
//!    modes are orthogonal to) decays at the ratio Rayleigh damping gives
//!    at its frequency: xi = alpha / (2 omega) + beta omega / 2, with alpha
//!    and beta written out here from `damping.ratio` at `damping.f1` and
//!    `damping.f2`: at the defaults, and with the mode's frequency as the
//!    lower and as the upper of the two frequencies, where the ratio is
//!    `damping.ratio` itself (from the mass term, then from the stiffness
//!    term).
//!    Tolerance 3 % of xi, fixed before the run: the average-acceleration
//!    scheme adds no damping; what is not Rayleigh damping (the rail's
//!    mass, the stiffness of fasteners, mortar and contact, all without
//!    damping here) holds under 0.2 % of the mode's energy; the peaks are
//!    interpolated to 1e-5; the rest is the modal coordinate's leak of
//!    higher modes through the structure on top.
//! 2. A pulse sent down the layer to the spring-dashpot bottom. A plane P
//!    wave meeting a boundary of traction -(k u + c v) per area, with
//!    c = rho c_p (Lysmer and Kuhlemeyer) and k = E / t (t the virtual
//!    depth), is reflected by R(omega) = -k / (k + 2 i omega rho c_p). The
//!    reflected energy is the incident velocity spectrum weighted by
//!    |R|^2, here by a discrete Fourier transform of the downgoing pulse
//!    recorded at mid-depth; the reflected energy is the recorded
//!    upgoing pulse's. Both are the plane wave's: the motion averaged
//!    along x over two slab periods. Tolerance 10 % of the ratio, fixed
//!    before the run: the mesh resolves the pulse's 150 Hz content with
//!    19 rows per wavelength (phase error near 0.5 %), but each window
//!    holds a little of the other pulse's tail. A fixed bottom must
//!    reflect everything: 2 %. (At one node column instead of the
//!    average the fixed bottom gives 1.0217, outside the 2 %: the
//!    measurement was changed to the average after that failure.)

use track_subgrade::params::Continuum;
use track_subgrade::{TrackModel, TrackParams, WheelLoad};

/// Homogeneous soil of Young's modulus `e` Pa, 5.7 m deep (the default
/// layers, one material), in uniform element rows of `row` m.
fn homogeneous(e: f64, row: f64, depth: f64) -> TrackParams {
    let soil = |thickness| Continuum {
        thickness,
        youngs_modulus: e,
        poisson: 0.35,
        density: 1900.0,
    };
    let d = TrackParams::default();
    TrackParams {
        upper: soil(d.upper.thickness),
        bottom: soil(d.bottom.thickness),
        body: soil(depth - d.upper.thickness - d.bottom.thickness),
        soil_top_height: row,
        soil_growth: 1.0,
        ..d
    }
}

/// The P-wave speed of the soil of `p` in plane strain, m/s.
fn p_wave_speed(p: &TrackParams) -> f64 {
    let (e, nu, rho) = (p.body.youngs_modulus, p.body.poisson, p.body.density);
    (e * (1.0 - nu) / ((1.0 + nu) * (1.0 - 2.0 * nu)) / rho).sqrt()
}

/// A load of `force` N on the rail at every fastener.
fn at_every_fastener(model: &TrackModel, force: f64) -> Vec<WheelLoad> {
    let mesh = model.mesh();
    mesh.fasteners
        .iter()
        .map(|f| WheelLoad {
            x: mesh.rail_x[f.rail_node],
            force,
        })
        .collect()
}

/// The soil's vertical dofs in the node column at `x` m, with each
/// node's depth below the soil's top, m (the fixed bottom node has none).
fn soil_column(model: &TrackModel, x: f64) -> Vec<(usize, f64)> {
    let mesh = model.mesh();
    let g = mesh
        .x
        .iter()
        .position(|&c| (c - x).abs() < 1e-9)
        .expect("a node column at the section");
    let soil = &mesh.soil;
    let top = soil.z[0];
    (0..soil.rows())
        .filter_map(|r| soil.node(r, g - soil.first_column)[1].map(|d| (d, soil.z[r] - top)))
        .collect()
}

/// A local maximum of `samples` at index `i`, refined by the parabola
/// through it and its neighbours: (index, value).
fn refined_peak(samples: &[f64], i: usize) -> (f64, f64) {
    let (a, b, c) = (samples[i - 1], samples[i], samples[i + 1]);
    let shift = 0.5 * (a - c) / (a - 2.0 * b + c);
    (i as f64 + shift, b - 0.25 * (a - c) * shift)
}

/// The measured damping ratio and undamped frequency (rad/s) of the first
/// mode, and the Rayleigh ratio at that frequency.
fn free_decay(damping_f1: f64, damping_f2: f64) -> (f64, f64, f64) {
    let depth = 5.7;
    let p = TrackParams {
        track_length: 403.2,
        monitor_x: 201.6 + 2.52,
        mud_pumping: track_subgrade::params::MudPumping {
            start: 201.6,
            ..TrackParams::default().mud_pumping
        },
        fastener_damping: 0.0,
        ca: track_subgrade::params::Interface {
            damping: 0.0,
            ..TrackParams::default().ca
        },
        damping_f1,
        damping_f2,
        ..homogeneous(1.0e8, 0.4, depth)
    };
    let c_p = p_wave_speed(&p);
    let mut model = TrackModel::new(p.clone()).unwrap();
    let loads = at_every_fastener(&model, 10e3);
    model.equilibrate(&loads).unwrap();
    let released: Vec<_> = loads
        .iter()
        .map(|w| WheelLoad { force: 0.0, ..*w })
        .collect();
    let column = soil_column(&model, p.monitor_x);
    // Trapezoid weights of the nodes over the height, with the mode shape.
    let weights: Vec<f64> = column
        .iter()
        .enumerate()
        .map(|(k, &(_, z))| {
            let below = column.get(k + 1).map_or(depth, |n| n.1) - z;
            let above = if k == 0 { 0.0 } else { z - column[k - 1].1 };
            0.5 * (above + below) * (std::f64::consts::PI * (depth - z) / (2.0 * depth)).sin()
        })
        .collect();
    let modal = |m: &TrackModel| {
        let u = m.state().displacement;
        column
            .iter()
            .zip(&weights)
            .map(|(&(d, _), w)| w * u[d])
            .sum::<f64>()
    };
    // Until what the ends send reaches the centre, 200 m away.
    let duration = 0.8 * 200.0 / c_p;
    let steps = (duration / p.dt) as usize;
    let mut q = vec![modal(&model)];
    for _ in 0..steps {
        model.step(p.dt, &released).unwrap();
        q.push(modal(&model));
    }
    // One peak per cycle: the largest sample between two upward zero
    // crossings (the structure on top adds ripples of its own modes, which
    // would make local maxima of their own).
    let crossings: Vec<usize> = (1..q.len())
        .filter(|&i| q[i - 1] < 0.0 && q[i] >= 0.0)
        .collect();
    let peaks: Vec<(f64, f64)> = crossings
        .windows(2)
        .map(|w| {
            let i = (w[0]..w[1]).max_by(|&a, &b| q[a].total_cmp(&q[b])).unwrap();
            refined_peak(&q, i)
        })
        .collect();
    assert!(peaks.len() >= 6, "{} peaks", peaks.len());
    // Least squares of ln(peak) on time.
    let points: Vec<(f64, f64)> = peaks.iter().map(|&(i, v)| (i * p.dt, v.ln())).collect();
    let n = points.len() as f64;
    let (mt, ml) = (
        points.iter().map(|p| p.0).sum::<f64>() / n,
        points.iter().map(|p| p.1).sum::<f64>() / n,
    );
    let slope = points.iter().map(|p| (p.0 - mt) * (p.1 - ml)).sum::<f64>()
        / points.iter().map(|p| (p.0 - mt).powi(2)).sum::<f64>();
    // The period from the first and last upward zero crossings,
    // interpolated between samples.
    let crossing = |i: usize| (i - 1) as f64 + q[i - 1] / (q[i - 1] - q[i]);
    let (first, last) = (crossings[0], *crossings.last().unwrap());
    let period = (crossing(last) - crossing(first)) * p.dt / (crossings.len() - 1) as f64;
    let omega_d = 2.0 * std::f64::consts::PI / period;
    let s = -slope / omega_d;
    let xi = s / (1.0 + s * s).sqrt();
    let omega = omega_d / (1.0 - xi * xi).sqrt();
    let (w1, w2) = (
        2.0 * std::f64::consts::PI * p.damping_f1,
        2.0 * std::f64::consts::PI * p.damping_f2,
    );
    let alpha = 2.0 * p.damping_ratio * w1 * w2 / (w1 + w2);
    let beta = 2.0 * p.damping_ratio / (w1 + w2);
    (xi, omega, alpha / (2.0 * omega) + beta * omega / 2.0)
}

#[test]
fn a_layer_mode_decays_at_the_rayleigh_ratio_at_both_frequencies() {
    // At the defaults (2 % at 5 and 200 Hz); then with the mode's own
    // frequency as the lower and as the upper of the two, where the ratio
    // is 2 % by construction, from the mass term in the first and from
    // the stiffness term in the second.
    let defaults = free_decay(5.0, 200.0);
    let f = defaults.1 / (2.0 * std::f64::consts::PI);
    for (f1, f2) in [(5.0, 200.0), (f, 200.0), (1.0, f)] {
        let (xi, omega, rayleigh) = if f1 == 5.0 {
            defaults
        } else {
            free_decay(f1, f2)
        };
        let error = xi / rayleigh - 1.0;
        println!(
            "2 % at {f1:.2} and {f2:.2} Hz: first mode {:.2} Hz decays at {xi:.5}, Rayleigh {rayleigh:.5} ({:+.2} %)",
            omega / (2.0 * std::f64::consts::PI),
            100.0 * error
        );
        assert!(error.abs() < 0.03, "{f1}, {f2} Hz: {xi} vs {rayleigh}");
    }
}

/// Incident and reflected energy (integrals of v^2, m^2/s) of a pulse at
/// mid-depth of a 15.7 m homogeneous layer over the bottom of `p`, the
/// incident velocity samples and the P-wave speed, m/s. The velocity is
/// split into its downgoing and upgoing waves, v -/+ c du/dz over 2 (z and
/// u downward), so that a tail of the pulse still going down does not
/// count as reflected. Both are averaged along x over two slab periods
/// (trapezoids over the node columns): the slabs and fasteners load the
/// soil top unevenly along x, and the uneven part travels obliquely, where
/// v^2 at one column is not the energy flux; the average over whole
/// periods is the plane wave alone, the wave the theory is about.
fn pulse(bottom_absorbing: bool, virtual_depth: f64) -> (f64, f64, Vec<f64>, f64) {
    let depth = 15.7;
    let p = TrackParams {
        track_length: 100.8,
        monitor_x: 52.92,
        mud_pumping: track_subgrade::params::MudPumping {
            start: 52.92,
            ..TrackParams::default().mud_pumping
        },
        damping_ratio: 0.0,
        bottom_absorbing,
        boundary_depth: virtual_depth,
        ..homogeneous(1.0e8, 0.1, depth)
    };
    let c_p = p_wave_speed(&p);
    let mut model = TrackModel::new(p.clone()).unwrap();
    // Two slab periods, from the end of a slab to the end of the slab
    // after next, about the centre.
    let mesh = model.mesh();
    let ends: Vec<f64> = mesh
        .slabs
        .iter()
        .map(|s| mesh.x[s.first_column + s.columns - 1])
        .collect();
    let j = ends
        .iter()
        .position(|&e| e >= p.monitor_x)
        .expect("a slab end past the centre");
    let (from, to) = (ends[j - 1], ends[j + 1]);
    let xs: Vec<f64> = mesh
        .x
        .iter()
        .copied()
        .filter(|&x| x >= from && x <= to)
        .collect();
    // Per column: its trapezoid weight in the average, and the vertical dofs
    // and depths of the two nodes about mid-depth.
    let columns: Vec<(f64, usize, usize, f64)> = xs
        .iter()
        .enumerate()
        .map(|(i, &x)| {
            let left = if i == 0 { 0.0 } else { x - xs[i - 1] };
            let right = xs.get(i + 1).map_or(0.0, |r| r - x);
            let column = soil_column(&model, x);
            let k = column
                .iter()
                .position(|n| n.1 >= 0.5 * depth)
                .expect("a node below mid-depth");
            let ((upper, z0), (lower, z1)) = (column[k - 1], column[k]);
            (0.5 * (left + right) / (to - from), upper, lower, z1 - z0)
        })
        .collect();
    let width = 0.004;
    let mut loads = at_every_fastener(&model, 0.0);
    let transit = depth / c_p;
    // What goes down past mid-depth before 2.5 transits is the pulse (the
    // echo of its reflection from the top comes down after); what comes
    // up before 3.5 transits is its reflection from the bottom, one
    // transit (mid-depth to bottom and back) later.
    let (incident_end, reflected_end) = (2.5 * transit, 3.5 * transit);
    let steps = (reflected_end / p.dt) as usize;
    let (mut incident, mut reflected, mut samples) = (0.0, 0.0, Vec::new());
    for step in 1..=steps {
        let t = step as f64 * p.dt;
        let force = if t < width {
            10e3 * (std::f64::consts::PI * t / width).sin()
        } else {
            0.0
        };
        loads.iter_mut().for_each(|w| w.force = force);
        model.step(p.dt, &loads).unwrap();
        let state = model.state();
        let (mut v, mut strain) = (0.0, 0.0);
        for &(weight, upper, lower, dz) in &columns {
            v += weight * 0.5 * (state.velocity[upper] + state.velocity[lower]);
            strain += weight * (state.displacement[lower] - state.displacement[upper]) / dz;
        }
        let (down, up) = (0.5 * (v - c_p * strain), 0.5 * (v + c_p * strain));
        if t < incident_end {
            incident += down * down * p.dt;
            samples.push(down);
        }
        reflected += up * up * p.dt;
    }
    (incident, reflected, samples, c_p)
}

/// The energy ratio |R|^2 of the Kelvin-Voigt bottom for the incident
/// velocity `samples` (at step `dt` s), from their discrete spectrum.
fn predicted_ratio(samples: &[f64], dt: f64, p: &TrackParams, virtual_depth: f64, c_p: f64) -> f64 {
    let n = 4 * samples.len();
    let rho_c = p.body.density * c_p;
    let k = p.body.youngs_modulus / virtual_depth;
    let (mut weighted, mut total) = (0.0, 0.0);
    for bin in 1..n / 2 {
        let omega = 2.0 * std::f64::consts::PI * bin as f64 / (n as f64 * dt);
        let (mut re, mut im) = (0.0, 0.0);
        for (j, v) in samples.iter().enumerate() {
            let phase = 2.0 * std::f64::consts::PI * (bin * j) as f64 / n as f64;
            re += v * phase.cos();
            im -= v * phase.sin();
        }
        let power = re * re + im * im;
        let r2 = k * k / (k * k + (2.0 * omega * rho_c).powi(2));
        weighted += r2 * power;
        total += power;
    }
    weighted / total
}

#[test]
fn a_fixed_bottom_reflects_the_whole_pulse() {
    let (incident, reflected, _, _) = pulse(false, 10.0);
    let ratio = reflected / incident;
    println!(
        "fixed bottom: reflected {ratio:.4} of the incident energy (the measurement's own error)"
    );
    assert!((ratio - 1.0).abs() < 0.02, "fixed bottom: {ratio}");
}

/// The spring-dashpot bottom at virtual depth `t` m reflects the energy
/// Lysmer-Kuhlemeyer theory gives.
fn meets_the_spring_dashpot_bottom(t: f64) {
    let p = homogeneous(1.0e8, 0.1, 15.7);
    let (incident, reflected, samples, c_p) = pulse(true, t);
    let ratio = reflected / incident;
    let theory = predicted_ratio(&samples, p.dt, &p, t, c_p);
    println!(
        "virtual depth {t} m: reflected {ratio:.4} of the incident energy, theory {theory:.4} ({:+.1} %)",
        100.0 * (ratio / theory - 1.0)
    );
    assert!(
        (ratio / theory - 1.0).abs() < 0.10,
        "t = {t}: {ratio} vs {theory}"
    );
}

// One test per bottom, so that the test threads share the three pulses.
#[test]
fn a_pulse_meets_a_stiff_spring_dashpot_bottom_as_lysmer_kuhlemeyer_theory_says() {
    meets_the_spring_dashpot_bottom(0.5);
}

#[test]
fn a_pulse_meets_a_soft_spring_dashpot_bottom_as_lysmer_kuhlemeyer_theory_says() {
    meets_the_spring_dashpot_bottom(2.0);
}
