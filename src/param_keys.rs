//! The keys that name a parameter without its public name: the physics
//! reports errors by key, and each FMU maps its keys to the names a user
//! knows.

/// A parameter of one of the models.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Param {
    /// A parameter of the track.
    Track(TrackParam),
    /// A parameter of the vehicle run.
    Vehicle(VehicleParam),
}

/// A track parameter, named by its role in the model.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TrackParam {
    /// `TrackParams::track_length`, m.
    TrackLength,
    /// `TrackParams::rail_youngs_modulus`, Pa.
    RailE,
    /// `TrackParams::rail_second_moment`, m4.
    RailI,
    /// `TrackParams::rail_mass`, kg/m.
    RailMass,
    /// `TrackParams::fastener_spacing`, m.
    FastenerSpacing,
    /// `TrackParams::fastener_stiffness`, N/m.
    FastenerK,
    /// `TrackParams::fastener_damping`, N.s/m.
    FastenerC,
    /// `TrackParams::slab_length`, m.
    SlabLength,
    /// `TrackParams::slab_gap`, m.
    SlabGap,
    /// `TrackParams::slab.thickness`, m.
    SlabThickness,
    /// `TrackParams::slab_width`, m.
    SlabWidth,
    /// `TrackParams::slab.youngs_modulus`, Pa.
    SlabE,
    /// `TrackParams::slab.poisson`, 1.
    SlabNu,
    /// `TrackParams::slab.density`, kg/m3.
    SlabDensity,
    /// `TrackParams::ca.stiffness`, N/m3.
    CaK,
    /// `TrackParams::ca.damping`, N.s/m3.
    CaC,
    /// `TrackParams::ca.tangential_ratio`, 1.
    CaTangentialRatio,
    /// `TrackParams::base.thickness`, m.
    BaseThickness,
    /// `TrackParams::base_width`, m.
    BaseWidth,
    /// `TrackParams::base.youngs_modulus`, Pa.
    BaseE,
    /// `TrackParams::base.poisson`, 1.
    BaseNu,
    /// `TrackParams::base.density`, kg/m3.
    BaseDensity,
    /// `TrackParams::contact.stiffness`, N/m3.
    ContactK,
    /// `TrackParams::contact.damping`, N.s/m3.
    ContactC,
    /// `TrackParams::contact.tangential_ratio`, 1.
    ContactTangentialRatio,
    /// `TrackParams::mud_pumping.start`, m.
    MudPumpingStart,
    /// `TrackParams::mud_pumping.length`, m.
    MudPumpingLength,
    /// `TrackParams::mud_pumping.residual`, 1.
    MudPumpingResidual,
    /// `TrackParams::subgrade_width`, m.
    SubgradeWidth,
    /// `TrackParams::upper.thickness`, m.
    UpperThickness,
    /// `TrackParams::upper.youngs_modulus`, Pa.
    UpperE,
    /// `TrackParams::upper.poisson`, 1.
    UpperNu,
    /// `TrackParams::upper.density`, kg/m3.
    UpperDensity,
    /// `TrackParams::bottom.thickness`, m.
    BottomThickness,
    /// `TrackParams::bottom.youngs_modulus`, Pa.
    BottomE,
    /// `TrackParams::bottom.poisson`, 1.
    BottomNu,
    /// `TrackParams::bottom.density`, kg/m3.
    BottomDensity,
    /// `TrackParams::body.thickness`, m.
    BodyThickness,
    /// `TrackParams::body.youngs_modulus`, Pa.
    BodyE,
    /// `TrackParams::body.poisson`, 1.
    BodyNu,
    /// `TrackParams::body.density`, kg/m3.
    BodyDensity,
    /// `TrackParams::monitor_x`, m.
    MonitorX,
    /// `TrackParams::dt`, s.
    Dt,
    /// `TrackParams::damping_ratio`, 1.
    DampingRatio,
    /// `TrackParams::damping_f1`, Hz.
    DampingF1,
    /// `TrackParams::damping_f2`, Hz.
    DampingF2,
    /// `TrackParams::boundary_depth`, m.
    BoundaryVirtualDepth,
    /// `TrackParams::element_length`, m.
    ElementLength,
    /// `TrackParams::soil_top_height`, m.
    SoilTopHeight,
    /// `TrackParams::soil_growth`, 1.
    SoilGrowth,
    /// `TrackParams::displacement_limit`, m.
    DisplacementLimit,
    /// `TrackParams::soil_max_height`, m.
    SoilMaxHeight,
    /// `TrackParams::rail_divisions`.
    RailDivisions,
    /// `TrackParams::plate_rows`.
    PlateRows,
    /// `TrackParams::irregularity_seed`.
    IrregularitySeed,
    /// `TrackParams::irregularity_spectrum`.
    IrregularitySpectrum,
    /// `TrackParams::irregularity_roughness`.
    IrregularityRoughness,
    /// `TrackParams::bottom_absorbing`.
    BottomAbsorbing,
    /// `TrackParams::irregularity_enabled`.
    IrregularityEnabled,
    /// `TrackParams::mud_pumping.void_depth`, m.
    MudPumpingVoidDepth,
    /// `TrackParams::contact_unilateral`.
    ContactUnilateral,
    /// `TrackParams::window_enabled`.
    WindowEnabled,
    /// `TrackParams::window.length`, m.
    WindowLength,
    /// `TrackParams::window.rear_margin`, m.
    WindowRearMargin,
    /// `TrackParams::window.front_margin`, m.
    WindowFrontMargin,
    /// `TrackParams::window.section_margin`, m.
    WindowSectionMargin,
    /// `TrackParams::absorbing_length`, m.
    BoundaryAbsorbingLength,
    /// `TrackParams::absorbing_damping`, 1/s.
    BoundaryAbsorbingDamping,
    /// `TrackParams::explicit_soil`.
    ExplicitSoil,
}

impl From<TrackParam> for Param {
    fn from(p: TrackParam) -> Self {
        Param::Track(p)
    }
}

/// A vehicle parameter, named by its role in the model.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VehicleParam {
    /// Running speed, m/s.
    Speed,
    /// Car-body centre position at t = 0, m.
    StartX,
    /// Internal step, s.
    Dt,
    /// Car body mass, kg.
    BodyMass,
    /// Car body pitch inertia, kg m^2.
    BodyPitchInertia,
    /// Bogie mass, kg.
    BogieMass,
    /// Bogie pitch inertia, kg m^2.
    BogiePitchInertia,
    /// Wheelset mass, kg.
    WheelMass,
    /// Primary stiffness, N/m.
    PrimaryK,
    /// Primary damping, N s/m.
    PrimaryC,
    /// Secondary stiffness, N/m.
    SecondaryK,
    /// Secondary damping, N s/m.
    SecondaryC,
    /// Half distance between bogie centres, m.
    HalfBogieDistance,
    /// Half wheelbase, m.
    HalfWheelbase,
    /// Wheel radius, m.
    WheelRadius,
}

impl From<VehicleParam> for Param {
    fn from(p: VehicleParam) -> Param {
        Param::Vehicle(p)
    }
}
