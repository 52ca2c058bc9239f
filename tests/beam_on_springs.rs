//! Verification rung 3: the rail over nearly rigid layers is a beam on
//! discrete springs. The reference is an independent exact solution of an
//! Euler-Bernoulli beam on discrete springs (flexibility method with the
//! free-beam Green's function |x - s|^3 / (12 EI)), and, where the supports
//! are dense enough for it (beta a < pi/4), the continuous Winkler formula
//! w(x) = F beta / (2 k) e^(-beta|x|) (cos beta x + sin beta |x|).

use nalgebra::{DMatrix, DVector};
use track_subgrade::params::MudPumping;
use track_subgrade::{TrackModel, TrackParams, WheelLoad};

/// The layers below the fasteners made this much stiffer than the defaults.
const RIGID: f64 = 1.0e4;

fn rigid_track(spacing: f64, fastener_k: f64) -> TrackParams {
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
        fastener_stiffness: fastener_k,
        element_length: spacing,
        ..TrackParams::default()
    };
    for layer in [
        &mut p.slab,
        &mut p.base,
        &mut p.upper,
        &mut p.bottom,
        &mut p.body,
    ] {
        layer.youngs_modulus *= RIGID;
    }
    p.ca.stiffness *= RIGID;
    p.contact.stiffness *= RIGID;
    p
}

/// Deflection of a free beam on springs `k` at `supports` under `force` at
/// `x_load`, evaluated at `points`.
fn discrete_solution(
    ei: f64,
    k: f64,
    supports: &[f64],
    x_load: f64,
    force: f64,
    points: &[f64],
) -> Vec<f64> {
    let n = supports.len();
    let green = |x: f64, s: f64| (x - s).abs().powi(3) / (12.0 * ei);
    // Unknowns: reactions R_1..R_n, rigid motion a + b x.
    let mut a = DMatrix::zeros(n + 2, n + 2);
    let mut rhs = DVector::zeros(n + 2);
    for i in 0..n {
        // R_i / k = w(x_i) = F G(x_i, x_F) - sum_j R_j G(x_i, x_j) + a + b x_i
        for j in 0..n {
            a[(i, j)] = green(supports[i], supports[j]);
        }
        a[(i, i)] += 1.0 / k;
        a[(i, n)] = -1.0;
        a[(i, n + 1)] = -supports[i];
        rhs[i] = force * green(supports[i], x_load);
    }
    for j in 0..n {
        a[(n, j)] = 1.0;
        a[(n + 1, j)] = supports[j];
    }
    rhs[n] = force;
    rhs[n + 1] = force * x_load;
    let sol = a.lu().solve(&rhs).unwrap();
    points
        .iter()
        .map(|&x| {
            force * green(x, x_load) - (0..n).map(|j| sol[j] * green(x, supports[j])).sum::<f64>()
                + sol[n]
                + sol[n + 1] * x
        })
        .collect()
}

fn model_deflection(p: TrackParams, x_load: f64, points: &[f64]) -> (Vec<f64>, Vec<f64>) {
    let mut model = TrackModel::new(p).unwrap();
    model
        .equilibrate(&[WheelLoad {
            x: x_load,
            force: 68.7e3,
        }])
        .unwrap();
    let mesh = model.mesh();
    let supports: Vec<f64> = mesh.fasteners.iter().map(|f| mesh.x[f.column]).collect();
    (
        points.iter().map(|&x| model.rail_displacement(x)).collect(),
        supports,
    )
}

#[test]
fn rail_on_stiff_layers_matches_discrete_spring_beam() {
    let p = rigid_track(0.63, 5.0e7);
    let ei = p.rail_youngs_modulus * p.rail_second_moment;
    let k = p.fastener_stiffness;
    // Over a fastener and mid-way between two.
    for x_load in [20.16 + 2.52 - 0.315, 20.16 + 2.52] {
        let points: Vec<f64> = (-40..=40).map(|i| x_load + 0.1 * i as f64).collect();
        let (fem, supports) = model_deflection(p.clone(), x_load, &points);
        let reference = discrete_solution(ei, k, &supports, x_load, 68.7e3, &points);
        let peak = reference.iter().cloned().fold(0.0, f64::max);
        let worst = fem
            .iter()
            .zip(&reference)
            .map(|(a, b)| (a - b).abs() / peak)
            .fold(0.0, f64::max);
        let peak_fem = fem[40];
        println!("load at {x_load}: FEM peak {peak_fem:e}, discrete {:e}, worst shape error {:.3} % of peak", reference[40], 100.0 * worst);
        // 0.1 % (the issue asks 2 %; 0.01 % is reached): the layers below
        // move by about 1e-4 of the rail (RIGID), the rest is the FE rail.
        assert!(((peak_fem - reference[40]) / reference[40]).abs() < 0.001);
        assert!(worst < 0.001);
    }
}

#[test]
fn rail_on_dense_fasteners_matches_winkler() {
    // A quarter of the spacing with the same stiffness per length: beta a = 0.21.
    let p = rigid_track(0.1575, 5.0e7 / 4.0);
    let ei = p.rail_youngs_modulus * p.rail_second_moment;
    let k = p.fastener_stiffness / p.fastener_spacing;
    let beta = (k / (4.0 * ei)).powf(0.25);
    assert!(beta * p.fastener_spacing < std::f64::consts::FRAC_PI_4);
    let x_load = 20.16 + 2.52 - 0.5 * p.fastener_spacing;
    let points: Vec<f64> = (-30..=30).map(|i| x_load + 0.1 * i as f64).collect();
    let (fem, _) = model_deflection(p, x_load, &points);
    let w0 = 68.7e3 * beta / (2.0 * k);
    for (x, w) in points.iter().zip(&fem) {
        let r = (x - x_load).abs();
        let theory = w0 * (-beta * r).exp() * ((beta * r).cos() + (beta * r).sin());
        // 0.1 % (the issue asks 2 %): discrete supports at beta a = 0.21.
        assert!((w - theory).abs() < 0.001 * w0, "x = {x}: {w} vs {theory}");
    }
    println!("Winkler: FEM {:e} m, theory {w0:e} m", fem[30]);
    assert!((fem[30] - w0).abs() < 0.001 * w0);
}
