//! Global mass, damping and stiffness of the track, M a + C v + K u = f.
//!
//! Contributions: rail beam elements; fasteners (discrete spring-dampers,
//! eq. 5); slab, base and subgrade continua (eq. 8-10) with Rayleigh damping
//! C = alpha M + beta K per continuum; the CA mortar and the base-subgrade
//! contact as distributed spring-dampers (eq. 11-12, with the residual
//! factor); spring-dashpot boundaries (Lysmer-Kuhlemeyer dashpots rho c_p and
//! rho c_s in parallel with springs E/t and G/t over the virtual depth t) at
//! both ends of the base and subgrade, and at the bottom when it is not fixed.
//!
//! With `explicit_soil` the subgrade's continuum elements take a lumped
//! mass and are kept out of the step's effective matrix ([`ImplicitPart`]):
//! the implicit-explicit element partition of Hughes and Liu (J. Appl.
//! Mech. 45, 1978), in which explicit elements see the step's predicted
//! displacements and velocities only.

use crate::elements::interface;
use crate::elements::{beam, quad};
use crate::error::ModelError;
use crate::mesh::Mesh;
use crate::params::TrackParams;
use crate::quad_cache::QuadCache;
use crate::sparse::{Pattern, Values};

/// The assembled system.
#[derive(Debug, Clone)]
pub struct System {
    /// Shared sparsity pattern.
    pub pattern: Pattern,
    /// Mass, kg (or kg m^2 for rotations).
    pub mass: Values,
    /// Damping, N s/m.
    pub damping: Values,
    /// Stiffness, N/m.
    pub stiffness: Values,
    /// With the explicit soil, the implicitly integrated elements alone.
    pub implicit: Option<ImplicitPart>,
}

/// The implicitly integrated elements, for the effective matrix
/// M + gamma dt C_I + beta dt^2 K_I of the implicit-explicit step. M is the
/// whole mass (the explicit elements' lumped), so every dof that only
/// explicit elements join is a diagonal row.
#[derive(Debug, Clone)]
pub struct ImplicitPart {
    /// Pattern of the implicit elements, with every diagonal entry.
    pub pattern: Pattern,
    /// The whole mass on this pattern, kg (or kg m^2).
    pub mass: Values,
    /// Damping of the implicit elements, N s/m.
    pub damping: Values,
    /// Stiffness of the implicit elements, N/m.
    pub stiffness: Values,
    /// The step the explicit elements are shown stable up to, s: the least
    /// over them of 2 (sqrt(1 + xi^2) - xi) / omega, omega the highest
    /// frequency of the element on its lumped mass (which bounds the
    /// mesh's, so the bound is on the safe side) and xi the Rayleigh ratio
    /// there; the bound falls with omega, so the highest mode sets it.
    pub stable_step: f64,
}

/// One element contribution: its dofs and row-major dense matrices.
struct Contribution<'a> {
    dofs: &'a [Option<usize>],
    mass: &'a [f64],
    damping: &'a [f64],
    stiffness: &'a [f64],
    /// Integrated explicitly, with this stable step, s.
    explicit: Option<f64>,
}

fn quad_material(
    layer: &crate::params::Continuum,
    width: f64,
    state: quad::PlaneState,
) -> quad::Material {
    quad::Material {
        youngs_modulus: layer.youngs_modulus,
        poisson: layer.poisson,
        density: layer.density,
        thickness: width,
        state,
    }
}

/// Calls `visit` for every element of the track, the continua's matrices
/// from `cache`.
fn for_each_element(
    mesh: &Mesh,
    p: &TrackParams,
    cache: &mut QuadCache,
    mut visit: impl FnMut(Contribution<'_>),
) -> Result<(), ModelError> {
    // Rail.
    let ei = p.rail_youngs_modulus * p.rail_second_moment;
    for r in 0..mesh.rail_x.len() - 1 {
        let length = mesh.rail_x[r + 1] - mesh.rail_x[r];
        let (a, b) = (mesh.rail_dofs[r], mesh.rail_dofs[r + 1]);
        let dofs = [a[0], a[1], b[0], b[1]];
        let k = beam::stiffness(ei, length);
        let m = beam::mass(p.rail_mass, length);
        visit(Contribution {
            dofs: &dofs,
            mass: m.transpose().as_slice(),
            damping: &[0.0; 16],
            stiffness: k.transpose().as_slice(),
            explicit: None,
        });
    }
    // Fasteners.
    for f in &mesh.fasteners {
        let slab = &mesh.slabs[f.slab];
        let dofs = [
            mesh.rail_dofs[f.rail_node][0],
            slab.node(0, f.column - slab.first_column)[1],
        ];
        let spring = |s: f64| [s, -s, -s, s];
        visit(Contribution {
            dofs: &dofs,
            mass: &[0.0; 4],
            damping: &spring(p.fastener_damping),
            stiffness: &spring(p.fastener_stiffness),
            explicit: None,
        });
    }
    // Continua.
    use quad::PlaneState::{Strain, Stress};
    let slab_material = [quad_material(&p.slab, p.slab_width, Stress)];
    let base_material = [quad_material(&p.base, p.base_width, Stress)];
    let soil_materials = [
        quad_material(&p.upper, p.subgrade_width, Strain),
        quad_material(&p.bottom, p.subgrade_width, Strain),
        quad_material(&p.body, p.subgrade_width, Strain),
    ];
    // The soil's moduli carry the support profile's factor, taken at each
    // element's centre (exact where the factor is constant, and the ramps
    // are linear over many elements).
    let soil = |material: &quad::Material, x: f64| quad::Material {
        youngs_modulus: material.youngs_modulus * p.features.subgrade_factor(x),
        ..*material
    };
    let bodies = mesh
        .slabs
        .iter()
        .map(|s| (s, &slab_material[..], false))
        .chain([
            (&mesh.base, &base_material[..], false),
            (&mesh.soil, &soil_materials[..], true),
        ]);
    let end_x = [mesh.x[0], mesh.x[mesh.x.len() - 1]];
    for (block, materials, is_soil) in bodies {
        for row in 0..block.rows() - 1 {
            let layer = &materials[block.row_material[row]];
            for c in 0..block.columns - 1 {
                let (x0, x1) = (
                    mesh.x[block.first_column + c],
                    mesh.x[block.first_column + c + 1],
                );
                let scaled = is_soil.then(|| soil(layer, 0.5 * (x0 + x1)));
                let material = scaled.as_ref().unwrap_or(layer);
                let (z0, z1) = (block.z[row], block.z[row + 1]);
                let nodes = [
                    block.node(row, c),
                    block.node(row, c + 1),
                    block.node(row + 1, c + 1),
                    block.node(row + 1, c),
                ];
                let mut dofs = [None; 8];
                let mut free = 0u8;
                for (i, node) in nodes.iter().enumerate() {
                    for (j, dof) in node.iter().enumerate() {
                        dofs[2 * i + j] = *dof;
                        if dof.is_some() {
                            free |= 1 << (2 * i + j);
                        }
                    }
                }
                let lumped = is_soil && p.explicit_soil;
                let layer_alpha = if is_soil {
                    absorbing_alpha(p, end_x, 0.5 * (x0 + x1))
                } else {
                    0.0
                };
                let e = cache
                    .get(x1 - x0, z1 - z0, material, lumped, free, layer_alpha)
                    .ok_or_else(|| {
                        ModelError::Solver(format!("degenerate element at x = {x0} m, z = {z0} m"))
                    })?;
                visit(Contribution {
                    dofs: &dofs,
                    mass: e.mass.transpose().as_slice(),
                    damping: e.damping.transpose().as_slice(),
                    stiffness: e.stiffness.transpose().as_slice(),
                    explicit: e.explicit,
                });
            }
        }
    }
    // CA mortar under each slab, with its lost stretches.
    let ca_zones = p.features.ca_zones();
    let ca_width = p.slab_width.min(p.base_width);
    for slab in &mesh.slabs {
        let bottom = slab.rows() - 1;
        for c in 0..slab.columns - 1 {
            let g = slab.first_column + c;
            let top = [slab.node(bottom, c), slab.node(bottom, c + 1)];
            let below = [mesh.base.node(0, g), mesh.base.node(0, g + 1)];
            let block = interface::support_block(mesh.x[g], mesh.x[g + 1], ca_width, &ca_zones);
            let tangential = interface::support_block(mesh.x[g], mesh.x[g + 1], ca_width, &[]);
            interface_pair(&mut visit, top, below, [&block, &tangential], &p.ca);
        }
    }
    // Base-subgrade contact with the mud-pumping zones.
    let zones = p.support_zones();
    let contact_width = p.base_width.min(p.subgrade_width);
    let base_bottom = mesh.base.rows() - 1;
    for g in 0..mesh.x.len() - 1 {
        let top = [
            mesh.base.node(base_bottom, g),
            mesh.base.node(base_bottom, g + 1),
        ];
        let below = [mesh.soil.node(0, g), mesh.soil.node(0, g + 1)];
        let block = interface::support_block(mesh.x[g], mesh.x[g + 1], contact_width, &zones);
        // A contact that can open must open node by node: its springs
        // are lumped on the nodes, each node one spring that switches.
        let block = if p.contact_unilateral {
            interface::lumped(&block)
        } else {
            block
        };
        interface_pair(&mut visit, top, below, [&block, &block], &p.contact);
    }
    // Spring-dashpot boundaries.
    let t = p.boundary_depth;
    for (block, materials, is_soil) in [
        (&mesh.base, &base_material[..], false),
        (&mesh.soil, &soil_materials[..], true),
    ] {
        let last = block.columns - 1;
        for row in 0..block.rows() - 1 {
            let layer = &materials[block.row_material[row]];
            let area = (block.z[row + 1] - block.z[row]) * layer.thickness;
            for column in [0, last] {
                let scaled = is_soil.then(|| soil(layer, mesh.x[block.first_column + column]));
                let material = scaled.as_ref().unwrap_or(layer);
                for node in [block.node(row, column), block.node(row + 1, column)] {
                    // Normal to the end face is x, tangential is z.
                    boundary_node(&mut visit, node, material, 0.5 * area, t, [0, 1]);
                }
            }
        }
    }
    if p.bottom_absorbing {
        let bottom = mesh.soil.rows() - 1;
        for c in 0..mesh.soil.columns - 1 {
            let material = &soil(&soil_materials[2], 0.5 * (mesh.x[c] + mesh.x[c + 1]));
            let area = (mesh.x[c + 1] - mesh.x[c]) * material.thickness;
            for node in [mesh.soil.node(bottom, c), mesh.soil.node(bottom, c + 1)] {
                // Normal to the bottom face is z, tangential is x.
                boundary_node(&mut visit, node, material, 0.5 * area, t, [1, 0]);
            }
        }
    }
    Ok(())
}

/// Normal (z) and tangential (x) springs of an interface segment joining
/// nodes `top` to nodes `below`, on the support blocks `blocks` =
/// [normal, tangential].
fn interface_pair(
    visit: &mut impl FnMut(Contribution<'_>),
    top: [[Option<usize>; 2]; 2],
    below: [[Option<usize>; 2]; 2],
    blocks: [&nalgebra::Matrix2<f64>; 2],
    layer: &crate::params::Interface,
) {
    for (component, block, stiffness, damping) in [
        (1, blocks[0], layer.stiffness, layer.damping),
        (0, blocks[1], layer.stiffness * layer.tangential_ratio, 0.0),
    ] {
        let coupled = interface::couple(block);
        let dofs = [
            top[0][component],
            top[1][component],
            below[0][component],
            below[1][component],
        ];
        let k = coupled * stiffness;
        let c = coupled * damping;
        visit(Contribution {
            dofs: &dofs,
            mass: &[0.0; 16],
            damping: c.transpose().as_slice(),
            stiffness: k.transpose().as_slice(),
            explicit: None,
        });
    }
}

/// The absorbing layer's mass-proportional damping, 1/s, at `x` m on a
/// mesh whose ends are at `end_x` m: `p.absorbing_damping` times the
/// square of the depth into the layer over its length, 0 beyond it. A
/// quadratic rise reflects less at the layer's start than a step would,
/// and the end's dashpots take what the layer leaves.
fn absorbing_alpha(p: &TrackParams, end_x: [f64; 2], x: f64) -> f64 {
    let length = p.absorbing_length;
    let depth = length - (x - end_x[0]).min(end_x[1] - x);
    if length <= 0.0 || depth <= 0.0 {
        return 0.0;
    }
    let share = depth / length;
    p.absorbing_damping * share * share
}

/// Dashpots rho c and springs E/t (normal) and G/t (tangential) of a
/// boundary node with tributary area `area` m^2. `axes` = [normal, tangential]
/// dof component.
fn boundary_node(
    visit: &mut impl FnMut(Contribution<'_>),
    node: [Option<usize>; 2],
    material: &quad::Material,
    area: f64,
    depth: f64,
    axes: [usize; 2],
) {
    let d = material.elasticity();
    let (constrained, shear) = (d[(0, 0)], d[(2, 2)]);
    let rho = material.density;
    let normal = (
        area * (rho * constrained).sqrt(),
        area * material.youngs_modulus / depth,
    );
    let tangential = (area * (rho * shear).sqrt(), area * shear / depth);
    for (axis, (c, k)) in axes.into_iter().zip([normal, tangential]) {
        visit(Contribution {
            dofs: &[node[axis]],
            mass: &[0.0],
            damping: &[c],
            stiffness: &[k],
            explicit: None,
        });
    }
}

/// Assembles the system of `mesh` with parameters `p`.
pub fn assemble(mesh: &Mesh, p: &TrackParams) -> Result<System, ModelError> {
    let n = mesh.dof_count;
    let mut element_dofs: Vec<Vec<Option<usize>>> = Vec::new();
    // With the explicit soil, the implicit elements' dofs and every
    // diagonal, for the effective matrix's own pattern.
    let mut implicit_dofs: Vec<Vec<Option<usize>>> = if p.explicit_soil {
        (0..n).map(|i| vec![Some(i)]).collect()
    } else {
        Vec::new()
    };
    // The margin admits the substeps a master's time grid makes a few ulp
    // longer than `solver.dt`.
    let least_stable = p.dt * (1.0 + crate::newmark::SAME_STEP);
    let mut cache = QuadCache::new(p.rayleigh(), least_stable);
    for_each_element(mesh, p, &mut cache, |e| {
        element_dofs.push(e.dofs.to_vec());
        if p.explicit_soil && e.explicit.is_none() {
            implicit_dofs.push(e.dofs.to_vec());
        }
    })?;
    let pattern = Pattern::from_elements(n, element_dofs.iter().map(|d| d.as_slice()));
    drop(element_dofs);
    let implicit_pattern = p
        .explicit_soil
        .then(|| Pattern::from_elements(n, implicit_dofs.iter().map(|d| d.as_slice())));
    drop(implicit_dofs);
    let mut whole = Matrices::zeros(&pattern);
    let mut implicit = implicit_pattern.as_ref().map(Matrices::zeros);
    let mut stable_step = f64::INFINITY;
    let mut defect = None;
    for_each_element(mesh, p, &mut cache, |e| {
        let mut added = whole.add(&pattern, &e, false);
        if let (Some(part), Some(part_pattern)) = (&mut implicit, &implicit_pattern) {
            added = added.and_then(|()| part.add(part_pattern, &e, e.explicit.is_some()));
            stable_step = e.explicit.map_or(stable_step, |s| stable_step.min(s));
        }
        if let Err(detail) = added {
            defect.get_or_insert(detail);
        }
    })?;
    if let Some(detail) = defect {
        return Err(ModelError::Solver(format!("assembly: {detail}")));
    }
    let implicit = implicit
        .zip(implicit_pattern)
        .map(|(part, pattern)| ImplicitPart {
            pattern,
            mass: part.mass,
            damping: part.damping,
            stiffness: part.stiffness,
            stable_step,
        });
    Ok(System {
        pattern,
        mass: whole.mass,
        damping: whole.damping,
        stiffness: whole.stiffness,
        implicit,
    })
}

/// Mass, damping and stiffness on one pattern, being assembled.
struct Matrices {
    mass: Values,
    damping: Values,
    stiffness: Values,
}

impl Matrices {
    fn zeros(pattern: &Pattern) -> Matrices {
        Matrices {
            mass: Values::zeros(pattern),
            damping: Values::zeros(pattern),
            stiffness: Values::zeros(pattern),
        }
    }

    /// Adds the element's mass, damping and stiffness, or, if
    /// `mass_only`, its (lumped) mass's diagonal.
    fn add(
        &mut self,
        pattern: &Pattern,
        e: &Contribution<'_>,
        mass_only: bool,
    ) -> Result<(), String> {
        let n = e.dofs.len();
        if mass_only {
            for (i, dof) in e.dofs.iter().enumerate() {
                self.mass.add(pattern, &[*dof], |_, _| e.mass[i * n + i])?;
            }
            return Ok(());
        }
        // One search of the pattern per entry, for the three matrices
        // (row-major element matrices: entry (i, j) at i n + j).
        pattern.for_each_position(e.dofs, |i, j, pos| {
            let at = i * n + j;
            self.mass.0[pos] += e.mass[at];
            self.damping.0[pos] += e.damping[at];
            self.stiffness.0[pos] += e.stiffness[at];
        })
    }
}
