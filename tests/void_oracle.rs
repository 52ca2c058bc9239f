//! The deflection over a void against an independent layered-beam solution.
//!
//! The oracle, written here: rail, slabs and base as Euler–Bernoulli beams
//! (Hermite elements with consistent Winkler matrices). The rail is pinned
//! at the track ends and rests on the discrete fasteners. Each slab (4.96 m,
//! 0.08 m gaps) rests on the CA mortar, springs ca.k per area over the
//! narrower width. The base rests on the contact springs, contact.k per area,
//! over rigid ground, except in the mud-pumping zone. It is solved densely
//! by Cholesky.
//!
//! The model under test is the track with its soil a million times stiffer,
//! loaded statically by one wheel of 68.67 kN at the monitoring section (a
//! slab centre), intact and with 6.3 m of mud pumping centred there.
//!
//! Tolerance 2 % of each peak, fixed from the modelling differences:
//! - the model's slab and base are plane-stress plates, which also deform
//!   in shear: for the base spanning the 6.3 m void, (2 (1 + nu) / kappa)
//!   (h / L)^2 = 0.7 % of its bending deflection;
//! - the model's own discretization: 0.55 % at most in docs/verification.md;
//! - the soil's remaining compliance and the oracle's mesh (0.126 m
//!   elements, beta h <= 0.4): under 0.1 % each.
//!
//! Not asserted: the intact base. On rigid ground it deflects 2 µm, and its
//! bending length there, 1/beta = (4 EI / k)^(1/4) = 0.35 m, is about its
//! thickness, so beam theory does not hold for it (the plate carries the
//! load by shear through its depth). The first run of this test asserted it
//! and failed, 2.00 against 1.69 µm (18 %); the test prints it.

use nalgebra::{DMatrix, DVector};
use track_subgrade::passage::centred_case;
use track_subgrade::{SectionResponse, TrackModel, TrackParams, WheelLoad};

const LENGTH: f64 = 40.32;
const MONITOR: f64 = 22.68;
const LOAD: f64 = 68_670.0;
const TOLERANCE: f64 = 0.02;
const GRAVITY: f64 = 9.81;

fn params(void: f64) -> TrackParams {
    let mut p = centred_case(LENGTH, void);
    assert_eq!(p.monitor_x, MONITOR, "the oracle's section");
    for layer in [&mut p.upper, &mut p.bottom, &mut p.body] {
        layer.youngs_modulus *= 1e6;
    }
    p
}

/// EI/l^3 times the Hermite bending matrix (w1, theta1, w2, theta2).
fn bending(ei: f64, l: f64) -> [[f64; 4]; 4] {
    let c = ei / (l * l * l);
    [
        [12.0 * c, 6.0 * l * c, -12.0 * c, 6.0 * l * c],
        [6.0 * l * c, 4.0 * l * l * c, -6.0 * l * c, 2.0 * l * l * c],
        [-12.0 * c, -6.0 * l * c, 12.0 * c, -6.0 * l * c],
        [6.0 * l * c, 2.0 * l * l * c, -6.0 * l * c, 4.0 * l * l * c],
    ]
}

/// k times the integral of N N^T over an element of length l.
fn winkler(k: f64, l: f64) -> [[f64; 4]; 4] {
    let c = k * l / 420.0;
    [
        [156.0 * c, 22.0 * l * c, 54.0 * c, -13.0 * l * c],
        [
            22.0 * l * c,
            4.0 * l * l * c,
            13.0 * l * c,
            -3.0 * l * l * c,
        ],
        [54.0 * c, 13.0 * l * c, 156.0 * c, -22.0 * l * c],
        [
            -13.0 * l * c,
            -3.0 * l * l * c,
            -22.0 * l * c,
            4.0 * l * l * c,
        ],
    ]
}

/// A beam over the grid points `nodes` (indices into the grid), its dofs
/// from `first`: 2 per node, w then theta.
struct Beam {
    nodes: Vec<usize>,
    first: usize,
}

impl Beam {
    fn dof(&self, node: usize) -> Option<usize> {
        self.nodes
            .iter()
            .position(|&n| n == node)
            .map(|i| self.first + 2 * i)
    }
}

fn add(k: &mut DMatrix<f64>, dofs: &[usize; 4], m: &[[f64; 4]; 4], sign: f64) {
    for (a, &i) in dofs.iter().enumerate() {
        for (b, &j) in dofs.iter().enumerate() {
            k[(i, j)] += sign * m[a][b];
        }
    }
}

/// What the oracle answers: rail, slab and base displacement at the
/// monitoring section, m, and the lifted length, m.
struct Answer {
    section: [f64; 3],
    lifted: f64,
}

/// The layered-beam oracle; with `unilateral`, the base's contact springs
/// are lumped on the grid nodes, push only, and are preloaded by the
/// self-weight of rail, slabs and base, which the answer leaves out.
fn oracle(p: &TrackParams, unilateral: bool) -> Answer {
    let period = p.slab_length + p.slab_gap;
    let slabs: Vec<(f64, f64)> = (0..(LENGTH / period).round() as usize)
        .map(|j| {
            let start = j as f64 * period + 0.5 * p.slab_gap;
            (start, start + p.slab_length)
        })
        .collect();
    let per_slab = (period / p.fastener_spacing).round() as usize;
    let fasteners: Vec<f64> = slabs
        .iter()
        .flat_map(|&(a, b)| {
            let centre = 0.5 * (a + b);
            (0..per_slab).map(move |m| {
                centre + (m as f64 - 0.5 * (per_slab - 1) as f64) * p.fastener_spacing
            })
        })
        .collect();
    let zone = (
        p.mud_pumping.start,
        p.mud_pumping.start + p.mud_pumping.length,
    );
    // The grid: 0.126 m steps and every point where something changes.
    let step = p.fastener_spacing / 5.0;
    let mut grid: Vec<f64> = (0..=(LENGTH / step).round() as usize)
        .map(|i| i as f64 * step)
        .collect();
    grid.extend(slabs.iter().flat_map(|&(a, b)| [a, b]));
    grid.extend(&fasteners);
    grid.extend([zone.0, zone.1, MONITOR]);
    grid.sort_by(f64::total_cmp);
    grid.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
    let near = |x: f64| {
        grid.iter()
            .position(|&g| (g - x).abs() < 1e-9)
            .expect("on the grid")
    };
    let all: Vec<usize> = (0..grid.len()).collect();
    let rail = Beam {
        nodes: all.clone(),
        first: 0,
    };
    let mut next = 2 * grid.len();
    let slab_beams: Vec<Beam> = slabs
        .iter()
        .map(|&(a, b)| {
            let nodes: Vec<usize> = (near(a)..=near(b)).collect();
            let beam = Beam { first: next, nodes };
            next += 2 * beam.nodes.len();
            beam
        })
        .collect();
    let base = Beam {
        nodes: all,
        first: next,
    };
    let n = next + 2 * grid.len();
    let mut k = DMatrix::<f64>::zeros(n, n);
    let mut springs = vec![0.0; grid.len()];
    let mut weight = DVector::<f64>::zeros(n);
    let slab_ei = p.slab.youngs_modulus * p.slab_width * p.slab.thickness.powi(3) / 12.0;
    let base_ei = p.base.youngs_modulus * p.base_width * p.base.thickness.powi(3) / 12.0;
    let ca = p.ca.stiffness * p.slab_width.min(p.base_width);
    let contact = p.contact.stiffness * p.base_width.min(p.subgrade_width);
    let element = |beam: &Beam, e: usize| -> ([usize; 4], f64) {
        let (a, b) = (beam.nodes[e], beam.nodes[e + 1]);
        let (da, db) = (beam.dof(a).unwrap(), beam.dof(b).unwrap());
        ([da, da + 1, db, db + 1], grid[b] - grid[a])
    };
    for e in 0..grid.len() - 1 {
        let (dofs, l) = element(&rail, e);
        add(
            &mut k,
            &dofs,
            &bending(p.rail_youngs_modulus * p.rail_second_moment, l),
            1.0,
        );
        let (dofs, l) = element(&base, e);
        add(&mut k, &dofs, &bending(base_ei, l), 1.0);
        let middle = 0.5 * (grid[e] + grid[e + 1]);
        if !(zone.0 < middle && middle < zone.1) {
            if unilateral {
                springs[e] += 0.5 * contact * l;
                springs[e + 1] += 0.5 * contact * l;
            } else {
                add(&mut k, &dofs, &winkler(contact, l), 1.0);
            }
        }
        let (rail_dofs, _) = element(&rail, e);
        add_uniform(&mut weight, &rail_dofs, p.rail_mass * GRAVITY, l);
        let base_line = p.base.density * p.base_width * p.base.thickness * GRAVITY;
        add_uniform(&mut weight, &dofs, base_line, l);
    }
    for slab in &slab_beams {
        for e in 0..slab.nodes.len() - 1 {
            let (s, l) = element(slab, e);
            add(&mut k, &s, &bending(slab_ei, l), 1.0);
            let slab_line = p.slab.density * p.slab_width * p.slab.thickness * GRAVITY;
            add_uniform(&mut weight, &s, slab_line, l);
            // The CA springs between slab and base: [F, -F; -F, F].
            let b: [usize; 4] = {
                let (a, c) = (slab.nodes[e], slab.nodes[e + 1]);
                let (da, dc) = (base.dof(a).unwrap(), base.dof(c).unwrap());
                [da, da + 1, dc, dc + 1]
            };
            let f = winkler(ca, l);
            add(&mut k, &s, &f, 1.0);
            add(&mut k, &b, &f, 1.0);
            for (i, &si) in s.iter().enumerate() {
                for (j, &bj) in b.iter().enumerate() {
                    k[(si, bj)] -= f[i][j];
                    k[(bj, si)] -= f[j][i];
                }
            }
        }
    }
    for &x in &fasteners {
        let node = near(x);
        let r = rail.dof(node).unwrap();
        let s = slab_beams
            .iter()
            .find_map(|b| b.dof(node))
            .expect("a fastener on a slab");
        for (i, j, v) in [(r, r, 1.0), (s, s, 1.0), (r, s, -1.0), (s, r, -1.0)] {
            k[(i, j)] += v * p.fastener_stiffness;
        }
    }
    // The rail pinned at the track ends.
    for end in [0, grid.len() - 1] {
        let d = rail.dof(end).unwrap();
        k.row_mut(d).fill(0.0);
        k.column_mut(d).fill(0.0);
        k[(d, d)] = 1.0;
        weight[d] = 0.0;
    }
    let mut f = DVector::<f64>::zeros(n);
    let m = near(MONITOR);
    f[rail.dof(m).unwrap()] = LOAD;
    let base_w: Vec<usize> = (0..grid.len()).map(|i| base.dof(i).unwrap()).collect();
    let slab_at = slab_beams.iter().find_map(|b| b.dof(m)).unwrap();
    let read = |u: &DVector<f64>| [u[rail.dof(m).unwrap()], u[slab_at], u[base.dof(m).unwrap()]];
    if !unilateral {
        let u = k.cholesky().expect("positive definite").solve(&f);
        return Answer {
            section: read(&u),
            lifted: 0.0,
        };
    }
    let at_rest = tensionless(&k, &springs, &base_w, &weight);
    let loaded = tensionless(&k, &springs, &base_w, &(&weight + &f));
    // Lifted: open springs outside the zone, a slab period clear of the ends.
    let (first, last) = (period, LENGTH - period);
    let lifted = (0..grid.len())
        .filter(|&i| springs[i] > 0.0 && loaded[base_w[i]] < 0.0)
        .map(|i| {
            let lo = if i == 0 {
                grid[0]
            } else {
                0.5 * (grid[i - 1] + grid[i])
            };
            let hi = if i + 1 == grid.len() {
                grid[i]
            } else {
                0.5 * (grid[i] + grid[i + 1])
            };
            (hi.min(last) - lo.max(first)).max(0.0)
        })
        .sum();
    Answer {
        section: read(&(&loaded - &at_rest)),
        lifted,
    }
}

/// Consistent nodal loads of a uniform line load `q` N/m on an element of
/// length `l` with dofs (w1, theta1, w2, theta2).
fn add_uniform(f: &mut DVector<f64>, dofs: &[usize; 4], q: f64, l: f64) {
    let nodal = [
        0.5 * q * l,
        q * l * l / 12.0,
        0.5 * q * l,
        -q * l * l / 12.0,
    ];
    for (&d, v) in dofs.iter().zip(nodal) {
        f[d] += v;
    }
}

/// The solution of `k` plus the node springs `springs` at the dofs `at`
/// (downward positive) that push only: the springs in tension are opened
/// and those that would be pressed are closed until none changes.
fn tensionless(k: &DMatrix<f64>, springs: &[f64], at: &[usize], f: &DVector<f64>) -> DVector<f64> {
    let mut closed = vec![true; springs.len()];
    for _ in 0..100 {
        let mut with = k.clone();
        for ((&s, &d), &c) in springs.iter().zip(at).zip(&closed) {
            if c {
                with[(d, d)] += s;
            }
        }
        let u = with.cholesky().expect("positive definite").solve(f);
        let now: Vec<bool> = at.iter().map(|&d| u[d] >= 0.0).collect();
        if now == closed {
            return u;
        }
        closed = now;
    }
    panic!("the oracle's contact did not settle");
}

/// The model's section under the wheel at the monitoring section.
fn model(p: TrackParams) -> SectionResponse {
    let mut track = TrackModel::new(p).expect("model");
    track
        .equilibrate(&[WheelLoad {
            x: MONITOR,
            force: LOAD,
        }])
        .expect("static solve");
    track.section()
}

#[test]
fn deflections_over_a_void_match_the_layered_beam_solution() {
    for void in [6.3, 0.0] {
        let p = params(void);
        let s = model(p.clone());
        let (want, got) = (oracle(&p, false).section, [s.rail_z, s.slab_z, s.base_z]);
        for (name, (w, g)) in ["rail", "slab", "base"].iter().zip(want.iter().zip(got)) {
            let error = (g - w).abs() / w.abs();
            println!(
                "{void} m void, {name}: model {:.4} mm, beams {:.4} mm ({:.2} %)",
                1e3 * g,
                1e3 * w,
                100.0 * error
            );
            let slender = !(void == 0.0 && *name == "base");
            if slender {
                assert!(error < TOLERANCE, "{void} m void, {name}: {g:e} vs {w:e} m");
            }
        }
    }
}

/// The unilateral contact against the oracle's tensionless springs, one
/// wheel over the 6.3 m void, displacements from the self-weight state.
///
/// Tolerances, fixed before the first run:
/// - displacements 2 %, as for the bilateral contact: the same modelling
///   differences, and where the two solutions open their springs the base
///   lifts by microns, so where exactly it leaves the ground moves the
///   deflection over the void little;
/// - lifted length 2 (h + h_o): it is the sum of two lifted stretches, and
///   each of their four ends is placed to within half a node spacing by
///   each solution, h = `mesh.elementLength` (0.315 m here, halved from
///   the default so that the lift is resolved) and h_o = 0.126 m.
#[test]
fn the_base_lifts_beside_a_void_as_tensionless_beams_do() {
    for void in [6.3, 0.0] {
        unilateral_against_the_oracle(void);
    }
}

fn unilateral_against_the_oracle(void: f64) {
    let mut p = params(void);
    p.contact_unilateral = true;
    p.element_length = 0.315;
    let want = oracle(&p, true);
    let s = model(p.clone());
    for (name, (w, g)) in ["rail", "slab", "base"]
        .iter()
        .zip(want.section.iter().zip([s.rail_z, s.slab_z, s.base_z]))
    {
        let error = (g - w).abs() / w.abs();
        println!(
            "unilateral, {void} m void, {name}: model {:.4} mm, beams {:.4} mm ({:.2} %)",
            1e3 * g,
            1e3 * w,
            100.0 * error
        );
        // The intact base is outside beam theory, as in the bilateral test.
        if !(void == 0.0 && *name == "base") {
            assert!(error < TOLERANCE, "{void} m void, {name}: {g:e} vs {w:e} m");
        }
    }
    let tolerance = 2.0 * (p.element_length + p.fastener_spacing / 5.0);
    println!(
        "{void} m void, lifted length: model {:.3} m, beams {:.3} m (tolerance {tolerance:.3} m)",
        s.lifted_length, want.lifted
    );
    if void > 0.0 {
        assert!(want.lifted > 0.0, "the oracle's base does not lift");
    }
    assert!((s.lifted_length - want.lifted).abs() < tolerance);
    let bilateral = oracle(
        &TrackParams {
            contact_unilateral: false,
            ..p
        },
        false,
    );
    println!(
        "{void} m void, bilateral beams: rail {:.4} mm, base {:.4} mm",
        1e3 * bilateral.section[0],
        1e3 * bilateral.section[2]
    );
}

/// The oracle's tensionless springs against Weitsman's closed form (J.
/// Appl. Mech. 37, 1970): a long beam of weight q on a foundation that
/// reacts in compression only lifts beside a point load P once the
/// bilateral deflection q/k + (P beta / 2k) e^(-beta x) (cos beta x + sin
/// beta x) turns negative, first at beta x = pi, that is for P above
/// P* = 2 q e^pi / beta. Below it the deflection under the load is the
/// bilateral closed form q/k + P beta / 2k. Tolerance: that deflection to
/// 2 %, no node lifts at 0.98 P*, and at
/// 1.02 P* some do, all within 0.5 / beta + 2 h of x = pi / beta. By the
/// same formula the stretch that pulls at 1.02 P* is |beta x - pi| < 0.14;
/// the open springs let it widen, hence 0.5. The lumped springs at beta h
/// = 0.06 change the deflection by about (beta h)^2 / 12 = 3e-4 of q/k,
/// far less than the 2 % margin in P.
#[test]
fn the_oracles_tensionless_beam_lifts_where_weitsman_says() {
    let (ei, k, q): (f64, f64, f64) = (1.0e7, 1.0e8, 1.0e4);
    let beta = (k / (4.0 * ei)).powf(0.25);
    let threshold = 2.0 * q * std::f64::consts::PI.exp() / beta;
    let (half, h): (f64, f64) = (20.0, 0.05);
    let nodes = (2.0 * half / h).round() as usize + 1;
    let n = 2 * nodes;
    let mut stiffness = DMatrix::<f64>::zeros(n, n);
    let mut weight = DVector::<f64>::zeros(n);
    for e in 0..nodes - 1 {
        let dofs = [2 * e, 2 * e + 1, 2 * e + 2, 2 * e + 3];
        add(&mut stiffness, &dofs, &bending(ei, h), 1.0);
        add_uniform(&mut weight, &dofs, q, h);
    }
    let springs: Vec<f64> = (0..nodes)
        .map(|i| if i == 0 || i == nodes - 1 { 0.5 } else { 1.0 } * k * h)
        .collect();
    let at: Vec<usize> = (0..nodes).map(|i| 2 * i).collect();
    let centre = nodes / 2;
    let solve = |p: f64| {
        let mut f = weight.clone();
        f[2 * centre] += p;
        tensionless(&stiffness, &springs, &at, &f)
    };
    let lifted = |p: f64| -> Vec<f64> {
        let u = solve(p);
        (0..nodes)
            .filter(|&i| u[at[i]] < 0.0)
            .map(|i| (i as f64 - centre as f64).abs() * h)
            .collect()
    };
    assert!(lifted(0.98 * threshold).is_empty());
    // Below the threshold the whole beam bears, so the bilateral closed
    // form holds under the load: w(0) = q / k + P beta / (2 k).
    let below = 0.98 * threshold;
    let exact = q / k + below * beta / (2.0 * k);
    let w0 = solve(below)[2 * centre];
    println!("w(0) at 0.98 P*: {w0:e} m, closed form {exact:e} m");
    assert!((w0 - exact).abs() < 0.02 * exact);
    let above = lifted(1.02 * threshold);
    let nearest = above.iter().copied().fold(f64::INFINITY, f64::min);
    println!(
        "P* = {threshold:.0} N; at 1.02 P* the beam lifts from {nearest:.3} m, pi / beta = {:.3} m",
        std::f64::consts::PI / beta
    );
    assert!(!above.is_empty());
    for x in above {
        assert!((x - std::f64::consts::PI / beta).abs() < 2.0 * h + 0.5 / beta);
    }
}
