//! The public (FMI) name and meaning of every track parameter: the only
//! place where a [`TrackParam`] meets its name.

use track_subgrade::params::TrackParam;

/// Public name and description of `key`.
pub fn public(key: TrackParam) -> (&'static str, &'static str) {
    use TrackParam::*;
    match key {
        TrackLength => ("track.length", "Length of the modelled track, at most 5000 m; with window.enabled, of the line, at most 1e6 m"),
        RailE => ("rail.E", "Young's modulus of the rail"),
        RailI => ("rail.I", "Second moment of area of the rail"),
        RailMass => ("rail.mass", "Mass of the rail per length"),
        FastenerSpacing => ("fastener.spacing", "Distance between fasteners"),
        FastenerK => ("fastener.k", "Stiffness of one fastener (one rail)"),
        FastenerC => ("fastener.c", "Damping of one fastener (one rail)"),
        SlabLength => ("slab.length", "Length of one track slab"),
        SlabGap => ("slab.gap", "Gap between consecutive slabs"),
        SlabThickness => ("slab.thickness", "Slab thickness"),
        SlabWidth => ("slab.width", "Out-of-plane width of the slab carried by one rail"),
        SlabE => ("slab.E", "Young's modulus of the slab"),
        SlabNu => ("slab.nu", "Poisson's ratio of the slab"),
        SlabDensity => ("slab.density", "Density of the slab"),
        CaK => ("ca.k", "Stiffness per area of the CA mortar"),
        CaC => ("ca.c", "Damping per area of the CA mortar"),
        CaTangentialRatio => ("ca.tangentialRatio", "Tangential over normal stiffness of the CA mortar"),
        BaseThickness => ("base.thickness", "Concrete base thickness"),
        BaseWidth => ("base.width", "Out-of-plane width of the base carried by one rail"),
        BaseE => ("base.E", "Young's modulus of the concrete base"),
        BaseNu => ("base.nu", "Poisson's ratio of the concrete base"),
        BaseDensity => ("base.density", "Density of the concrete base"),
        ContactK => ("contact.k", "Stiffness per area of the base-subgrade contact"),
        ContactC => ("contact.c", "Damping per area of the base-subgrade contact"),
        ContactTangentialRatio => ("contact.tangentialRatio", "Tangential over normal stiffness of the base-subgrade contact"),
        MudPumpingStart => ("mudPumping.start", "Start of the mud-pumping zone along the track"),
        MudPumpingLength => ("mudPumping.length", "Length of the mud-pumping zone (0 = normal state)"),
        MudPumpingResidual => ("mudPumping.residual", "Contact support left inside the zone (0 = total loss)"),
        SubgradeWidth => ("subgrade.width", "Out-of-plane width of the subgrade (plane strain)"),
        UpperThickness => ("subgrade.upper.thickness", "Thickness of the upper layer of the subgrade bed"),
        UpperE => ("subgrade.upper.E", "Young's modulus of the upper layer of the subgrade bed"),
        UpperNu => ("subgrade.upper.nu", "Poisson's ratio of the upper layer of the subgrade bed"),
        UpperDensity => ("subgrade.upper.density", "Density of the upper layer of the subgrade bed"),
        BottomThickness => ("subgrade.bottom.thickness", "Thickness of the bottom layer of the subgrade bed"),
        BottomE => ("subgrade.bottom.E", "Young's modulus of the bottom layer of the subgrade bed"),
        BottomNu => ("subgrade.bottom.nu", "Poisson's ratio of the bottom layer of the subgrade bed"),
        BottomDensity => ("subgrade.bottom.density", "Density of the bottom layer of the subgrade bed"),
        BodyThickness => ("subgrade.body.thickness", "Thickness of the subgrade body"),
        BodyE => ("subgrade.body.E", "Young's modulus of the subgrade body"),
        BodyNu => ("subgrade.body.nu", "Poisson's ratio of the subgrade body"),
        BodyDensity => ("subgrade.body.density", "Density of the subgrade body"),
        MonitorX => ("monitor.x", "Position of the monitoring section along the track"),
        Dt => ("solver.dt", "Internal time step (upper bound; a communication step is split into equal substeps)"),
        DampingRatio => ("damping.ratio", "Rayleigh damping ratio of slab, base and subgrade"),
        DampingF1 => ("damping.f1", "Lower frequency at which the Rayleigh damping ratio holds"),
        DampingF2 => ("damping.f2", "Upper frequency at which the Rayleigh damping ratio holds"),
        BoundaryVirtualDepth => ("boundary.virtualDepth", "Virtual depth t of the boundary springs E/t"),
        ElementLength => ("mesh.elementLength", "Largest element length of slab, base and subgrade along the track"),
        SoilTopHeight => ("mesh.soilTopHeight", "Height of the top row of subgrade elements"),
        SoilGrowth => ("mesh.soilGrowth", "Growth ratio of the subgrade element heights with depth"),
        SoilMaxHeight => ("mesh.soilMaxHeight", "Largest height of a subgrade element row: rows the growth ratio would make taller are this tall. The default caps none of the default rows, whose intact-track subgrade velocity is 6 % high against a mesh finer everywhere; 0.3 m brings every dynamic peak's part below 100 Hz within 1.1 % of it, at 2.5 times the cost per step"),
        DisplacementLimit => ("solver.displacementLimit", "Largest displacement accepted as a result; beyond it the static solve or the step fails as unphysical"),
        RailDivisions => ("mesh.railDivisions", "Rail beam elements per continuum element along the track"),
        PlateRows => ("mesh.plateRows", "Element rows through the thickness of the slab and of the base"),
        IrregularitySeed => ("irregularity.seed", "Seed of the random track irregularity"),
        IrregularitySpectrum => ("irregularity.spectrum", "Spectrum of the random track geometry (with irregularity.enabled): 0 Chinese ballastless track (TB/T 3352-2014), 1 German low interference, 2 German high interference, 3 to 8 US FRA classes 1 to 6"),
        IrregularityRoughness => ("irregularity.roughness", "Short-wave rail roughness added to the geometry, wavelengths 0.09 to 2.2 m (with irregularity.enabled): 0 none, 1 the EN ISO 3095:2013 limit, 2 the CNOSSOS-EU average network"),
        BottomAbsorbing => ("boundary.bottomAbsorbing", "Bottom boundary: false = fixed bedrock, true = spring-dashpot (Lysmer-Kuhlemeyer dashpots, springs E/t)"),
        IrregularityEnabled => ("irregularity.enabled", "Apply the random vertical track irregularity (spectrum irregularity.spectrum, roughness irregularity.roughness)"),
        MudPumpingVoidDepth => ("mudPumping.voidDepth", "Depth of the void under the base inside the mud-pumping zone, unloaded; with contact.unilateral the removed support returns where the base sinks this deep"),
        ContactUnilateral => ("contact.unilateral", "Base-subgrade contact in compression only, preloaded by the self-weight of rail, slabs and base (false = bilateral, the paper's model)"),
        WindowEnabled => ("window.enabled", "Compute the track as a line on a window that follows the wheels (track.length is then the line's, up to 1e6 m), instead of as a whole"),
        WindowLength => ("window.length", "Least length of the moving window, rounded down to whole slab periods; the window grows where a mud-pumping zone near the wheels needs more, or to hold a monitoring section they pass with window.sectionMargin either side (with window.enabled)"),
        WindowRearMargin => ("window.rearMargin", "Track the moving window keeps behind the rearmost loaded wheel (with window.enabled)"),
        WindowFrontMargin => ("window.frontMargin", "Track the moving window keeps ahead of the foremost loaded wheel; the window moves when a wheel comes closer to its end (with window.enabled)"),
        WindowSectionMargin => ("window.sectionMargin", "Track the moving window keeps either side of a monitoring section while the wheels pass it: from when the section comes within window.frontMargin of the end of the window the wheels alone would get until that window starts past it, so that no window end, and no transient a move starts there, comes nearer; 0 lets the window's ends follow the wheels alone (with window.enabled)"),
        BoundaryAbsorbingLength => ("boundary.absorbingLength", "Length of the soil's absorbing layer at each end of the track (or of the moving window), 0 for none: mass-proportional damping rising as the square of the depth into it to boundary.absorbingDamping at the end, which damps the waves the end boundaries reflect. At most a quarter of track.length (of window.length), and at most window.rearMargin and window.frontMargin with window.enabled, so that no wheel enters it"),
        BoundaryAbsorbingDamping => ("boundary.absorbingDamping", "Mass-proportional damping coefficient of the absorbing layer at the track's very ends (see boundary.absorbingLength)"),
        ExplicitSoil => ("solver.explicitSoil", "Integrate the subgrade's continuum elements explicitly, on a lumped mass, and the rest of the track implicitly: a step then solves only the track above the soil and the soil's top row. Elements not stable at solver.dt stay implicit; the lumped mass changes the dynamic peaks (docs/model.md)"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::names::{message, TrackNames};
    use fmi2::policy::StepPolicy;
    use track_subgrade::error::Names;
    use track_subgrade::params::{
        MudPumping, TrackParams, BOOLEAN_PARAMETERS, INTEGER_PARAMETERS, REAL_PARAMETERS,
    };
    use track_subgrade::ModelError;

    #[test]
    fn defaults_are_valid() {
        TrackParams::default().validate().unwrap();
    }

    #[test]
    fn names_are_unique() {
        let mut names: Vec<&str> = REAL_PARAMETERS.iter().map(|p| public(p.key).0).collect();
        names.extend(INTEGER_PARAMETERS.iter().map(|p| public(p.key).0));
        names.extend(BOOLEAN_PARAMETERS.iter().map(|p| public(p.key).0));
        names.push(fmi2::policy::MAX_SUBSTEPS_NAME);
        let count = names.len();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), count);
    }

    fn rejects(edit: impl Fn(&mut TrackParams), name: &str) {
        let mut p = TrackParams::default();
        edit(&mut p);
        match p.validate() {
            Err(ModelError::InvalidParameter { param, .. }) => {
                let n = TrackNames.parameter(param);
                assert_eq!(n, name)
            }
            other => panic!("expected {name} to be rejected, got {other:?}"),
        }
    }

    #[test]
    fn invalid_values_are_named() {
        rejects(|p| p.fastener_stiffness = 0.0, "fastener.k");
        rejects(|p| p.slab.thickness = -0.1, "slab.thickness");
        rejects(|p| p.base.density = 0.0, "base.density");
        rejects(|p| p.dt = 0.0, "solver.dt");
        rejects(|p| p.upper.poisson = 0.5, "subgrade.upper.nu");
        rejects(|p| p.slab.poisson = -0.1, "slab.nu");
        rejects(|p| p.rail_mass = f64::NAN, "rail.mass");
        rejects(|p| p.slab_gap = 5.0, "slab.gap");
        let zone = |start, length| MudPumping {
            start,
            length,
            residual: 0.0,
            void_depth: 0.01,
        };
        rejects(|p| p.mud_pumping.void_depth = -1e-3, "mudPumping.voidDepth");
        rejects(|p| p.mud_pumping.start = 600.0, "mudPumping.start");
        rejects(|p| p.mud_pumping.length = 300.0, "mudPumping.length");
        rejects(|p| p.mud_pumping = zone(2.0, 6.3), "mudPumping.start");
        rejects(|p| p.mud_pumping = zone(496.0, 1.0), "mudPumping.start");
        rejects(|p| p.mud_pumping = zone(480.0, 16.0), "mudPumping.length");
        let policy = StepPolicy { max_substeps: 0 }.validate().unwrap_err();
        assert!(policy.contains("solver.maxSubsteps"), "{policy}");
        rejects(|p| p.displacement_limit = 0.0, "solver.displacementLimit");
        rejects(|p| p.monitor_x = 700.0, "monitor.x");
        rejects(|p| p.monitor_x = 5.04, "monitor.x");
        rejects(|p| p.element_length = 0.7, "mesh.elementLength");
        rejects(|p| p.plate_rows = 0, "mesh.plateRows");
        rejects(|p| p.element_length = 0.01, "mesh.elementLength");
        rejects(|p| p.soil_top_height = 0.001, "mesh.soilTopHeight");
        rejects(
            |p| {
                p.track_length = 5000.0;
                p.element_length = 0.05;
            },
            "mesh.elementLength",
        );
        rejects(|p| p.track_length = 5040.0, "track.length");
        rejects(|p| p.window.length = 0.0, "window.length");
        rejects(|p| p.window.rear_margin = -1.0, "window.rearMargin");
        rejects(|p| p.window.front_margin = f64::NAN, "window.frontMargin");
        rejects(|p| p.window.section_margin = -1.0, "window.sectionMargin");
    }

    #[test]
    fn a_line_names_what_it_refuses() {
        let line_refuses = |edit: &dyn Fn(&mut TrackParams), name: &str, words: &str| {
            let mut p = TrackParams {
                window_enabled: true,
                track_length: 10_080.0,
                ..TrackParams::default()
            };
            edit(&mut p);
            let text = message(&p.validate_as_line().unwrap_err());
            assert!(text.contains(name) && text.contains(words), "{text}");
        };
        line_refuses(
            &|p| p.window.length = 5.0,
            "window.length",
            "[2 slab periods = 10.08",
        );
        line_refuses(&|p| p.track_length = 2.0e6, "track.length", "1000000");
        let whole = message(
            &TrackParams {
                track_length: 10_080.0,
                ..TrackParams::default()
            }
            .validate()
            .unwrap_err(),
        );
        assert!(whole.contains("window.enabled = true"), "{whole}");
    }

    #[test]
    fn message_names_value_and_range() {
        let p = TrackParams {
            fastener_stiffness: -1.0,
            ..TrackParams::default()
        };
        let text = message(&p.validate().unwrap_err());
        assert!(text.contains("fastener.k"), "{text}");
        assert!(text.contains("-1e0"), "{text}");
        assert!(text.contains("(0, inf) N/m"), "{text}");
    }
}
