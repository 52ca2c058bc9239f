<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="VehicleCRH2CForceIn" instantiationToken="{a4113185-8546-2988-1e81-4abd4074e872}" description="CRH2C car as a 10-DOF half car on one rail, driven by the wheel-rail forces of a track that solves the contact: wheel forces in, wheel motion out" version="0.1.0" generationTool="fmu_build 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="VehicleCRH2CForceIn" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Errors: a call failed; the message names the variable, value and valid range"/>
    <Category name="logStatusWarning" description="Warnings: the call succeeded but something is doubtful"/>
    <Category name="logAll" description="Informational messages: initialization, model size, steps"/>
  </LogCategories>
  <DefaultExperiment startTime="0" stopTime="1" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" description="Simulation time" causality="independent" variability="continuous" unit="s"/>
    <Float64 name="body.z" valueReference="1" description="Car body vertical displacement at its centre (downward positive, from the unloaded vehicle)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="body.a" valueReference="2" description="Car body vertical acceleration at its centre (downward positive)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="body.pitch" valueReference="3" description="Car body pitch angle (positive nose down)" causality="output" variability="continuous" initial="calculated" unit="rad"/>
    <Float64 name="wheel[1].zRail" valueReference="100" description="Rail displacement under wheel 1 (downward positive), read only for the static state before the first step" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="wheel[1].eta" valueReference="101" description="Vertical track irregularity under wheel 1 (downward positive), read only for the static state before the first step" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="wheel[1].x" valueReference="102" description="Position of wheel 1 along the track (wheel 1 leads)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="wheel[1].F" valueReference="103" description="Wheel-rail force of wheel 1 on the rail (downward positive): over a step it follows its input derivative, or else the line through its values at the last two communication points" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="wheel[1].z" valueReference="104" description="Displacement of wheelset 1 (downward positive, from the unloaded vehicle)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="wheel[1].v" valueReference="105" description="Vertical velocity of wheelset 1 (downward positive)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="wheel[1].a" valueReference="106" description="Vertical acceleration of wheelset 1 (downward positive)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="wheel[2].zRail" valueReference="110" description="Rail displacement under wheel 2 (downward positive), read only for the static state before the first step" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="wheel[2].eta" valueReference="111" description="Vertical track irregularity under wheel 2 (downward positive), read only for the static state before the first step" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="wheel[2].x" valueReference="112" description="Position of wheel 2 along the track (wheel 1 leads)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="wheel[2].F" valueReference="113" description="Wheel-rail force of wheel 2 on the rail (downward positive): over a step it follows its input derivative, or else the line through its values at the last two communication points" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="wheel[2].z" valueReference="114" description="Displacement of wheelset 2 (downward positive, from the unloaded vehicle)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="wheel[2].v" valueReference="115" description="Vertical velocity of wheelset 2 (downward positive)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="wheel[2].a" valueReference="116" description="Vertical acceleration of wheelset 2 (downward positive)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="wheel[3].zRail" valueReference="120" description="Rail displacement under wheel 3 (downward positive), read only for the static state before the first step" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="wheel[3].eta" valueReference="121" description="Vertical track irregularity under wheel 3 (downward positive), read only for the static state before the first step" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="wheel[3].x" valueReference="122" description="Position of wheel 3 along the track (wheel 1 leads)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="wheel[3].F" valueReference="123" description="Wheel-rail force of wheel 3 on the rail (downward positive): over a step it follows its input derivative, or else the line through its values at the last two communication points" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="wheel[3].z" valueReference="124" description="Displacement of wheelset 3 (downward positive, from the unloaded vehicle)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="wheel[3].v" valueReference="125" description="Vertical velocity of wheelset 3 (downward positive)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="wheel[3].a" valueReference="126" description="Vertical acceleration of wheelset 3 (downward positive)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="wheel[4].zRail" valueReference="130" description="Rail displacement under wheel 4 (downward positive), read only for the static state before the first step" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="wheel[4].eta" valueReference="131" description="Vertical track irregularity under wheel 4 (downward positive), read only for the static state before the first step" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="wheel[4].x" valueReference="132" description="Position of wheel 4 along the track (wheel 1 leads)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="wheel[4].F" valueReference="133" description="Wheel-rail force of wheel 4 on the rail (downward positive): over a step it follows its input derivative, or else the line through its values at the last two communication points" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="wheel[4].z" valueReference="134" description="Displacement of wheelset 4 (downward positive, from the unloaded vehicle)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="wheel[4].v" valueReference="135" description="Vertical velocity of wheelset 4 (downward positive)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="wheel[4].a" valueReference="136" description="Vertical acceleration of wheelset 4 (downward positive)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="track.time" valueReference="900" description="Time the wheel[i].F inputs hold for: connect the contact track&apos;s track.time. Equal to the step&apos;s start t (a Jacobi master), the forces are extrapolated over the step; equal to its end t + h (a Gauss-Seidel master that steps the track first), they go along the line from the last step&apos;s values to these; at its start value -1, not connected, as at t" causality="input" variability="continuous" unit="s" start="-1"/>
    <Float64 name="vehicle.speed" valueReference="1000" description="Running speed (default 250 km/h)" causality="parameter" variability="fixed" initial="exact" unit="m/s" start="69.44444444444444"/>
    <Float64 name="vehicle.startX" valueReference="1001" description="Position of the car-body centre along the track at t = 0" causality="parameter" variability="fixed" initial="exact" unit="m" start="219.48"/>
    <Float64 name="solver.dt" valueReference="1002" description="Internal time step; a communication step h is done in ceil(h / solver.dt) equal substeps" causality="parameter" variability="fixed" initial="exact" unit="s" start="0.0001"/>
    <Float64 name="vehicle.bodyMass" valueReference="1003" description="Car body mass carried by one rail (half of 41600 kg)" causality="parameter" variability="fixed" initial="exact" unit="kg" start="20800"/>
    <Float64 name="vehicle.bodyPitchInertia" valueReference="1004" description="Car body pitch inertia, one rail (half of 2.08e6 kg m2; assumed, not in the paper)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="1040000"/>
    <Float64 name="vehicle.bogieMass" valueReference="1005" description="Bogie mass, one rail (half of 3200 kg)" causality="parameter" variability="fixed" initial="exact" unit="kg" start="1600"/>
    <Float64 name="vehicle.bogiePitchInertia" valueReference="1006" description="Bogie pitch inertia, one rail (half of 3.93e3 kg m2; assumed, not in the paper)" causality="parameter" variability="fixed" initial="exact" unit="kg.m2" start="1965"/>
    <Float64 name="vehicle.wheelMass" valueReference="1007" description="Wheelset mass, one rail (half of 2000 kg)" causality="parameter" variability="fixed" initial="exact" unit="kg" start="1000"/>
    <Float64 name="vehicle.primary.k" valueReference="1008" description="Primary suspension stiffness per axle box" causality="parameter" variability="fixed" initial="exact" unit="N/m" start="1176000"/>
    <Float64 name="vehicle.primary.c" valueReference="1009" description="Primary suspension damping per axle box" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" start="19600"/>
    <Float64 name="vehicle.secondary.k" valueReference="1010" description="Secondary suspension stiffness per bogie side" causality="parameter" variability="fixed" initial="exact" unit="N/m" start="600000"/>
    <Float64 name="vehicle.secondary.c" valueReference="1011" description="Secondary suspension damping per bogie side" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" start="9800"/>
    <Float64 name="vehicle.halfBogieDistance" valueReference="1012" description="Half distance between the bogie centres (assumed, not in the paper)" causality="parameter" variability="fixed" initial="exact" unit="m" start="8.75"/>
    <Float64 name="vehicle.halfWheelbase" valueReference="1013" description="Half wheelbase of a bogie (assumed, not in the paper)" causality="parameter" variability="fixed" initial="exact" unit="m" start="1.25"/>
    <Float64 name="vehicle.wheelRadius" valueReference="1014" description="Wheel radius, sets the Hertz coefficient G = 4.57e-8 R^-0.149 m/N^(2/3) (assumed, not in the paper)" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.43"/>
    <Int32 name="solver.maxSubsteps" valueReference="2000" description="Largest number of substeps in one communication step; a longer step is refused before it starts" causality="parameter" variability="fixed" initial="exact" start="100000"/>
    <Float64 name="wheels.zRail" valueReference="1000000" description="Rail displacement under wheel i (downward positive), read only for the static state before the first step" causality="input" variability="continuous" unit="m" start="0 0 0 0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="wheels.eta" valueReference="1000001" description="Vertical track irregularity under wheel i (downward positive), read only for the static state before the first step" causality="input" variability="continuous" unit="m" start="0 0 0 0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="wheels.x" valueReference="1000002" description="Position of wheel 1 along the track (wheel 1 leads)" causality="output" variability="continuous" initial="calculated" unit="m">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="wheels.F" valueReference="1000003" description="Wheel-rail force of wheel i on the rail (downward positive): over a step it follows its input derivative, or else the line through its values at the last two communication points" causality="input" variability="continuous" unit="N" start="0 0 0 0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="wheels.z" valueReference="1000004" description="Displacement of wheelset i (downward positive, from the unloaded vehicle)" causality="output" variability="continuous" initial="calculated" unit="m">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="wheels.v" valueReference="1000005" description="Vertical velocity of wheelset i (downward positive)" causality="output" variability="continuous" initial="calculated" unit="m/s">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="wheels.a" valueReference="1000006" description="Vertical acceleration of wheelset i (downward positive)" causality="output" variability="continuous" initial="calculated" unit="m/s2">
      <Dimension start="4"/>
    </Float64>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="1" dependencies=""/>
    <Output valueReference="2" dependencies=""/>
    <Output valueReference="3" dependencies=""/>
    <Output valueReference="102" dependencies=""/>
    <Output valueReference="104" dependencies=""/>
    <Output valueReference="105" dependencies=""/>
    <Output valueReference="106" dependencies=""/>
    <Output valueReference="112" dependencies=""/>
    <Output valueReference="114" dependencies=""/>
    <Output valueReference="115" dependencies=""/>
    <Output valueReference="116" dependencies=""/>
    <Output valueReference="122" dependencies=""/>
    <Output valueReference="124" dependencies=""/>
    <Output valueReference="125" dependencies=""/>
    <Output valueReference="126" dependencies=""/>
    <Output valueReference="132" dependencies=""/>
    <Output valueReference="134" dependencies=""/>
    <Output valueReference="135" dependencies=""/>
    <Output valueReference="136" dependencies=""/>
    <Output valueReference="1000002" dependencies=""/>
    <Output valueReference="1000004" dependencies=""/>
    <Output valueReference="1000005" dependencies=""/>
    <Output valueReference="1000006" dependencies=""/>
    <InitialUnknown valueReference="1"/>
    <InitialUnknown valueReference="2"/>
    <InitialUnknown valueReference="3"/>
    <InitialUnknown valueReference="102"/>
    <InitialUnknown valueReference="104"/>
    <InitialUnknown valueReference="105"/>
    <InitialUnknown valueReference="106"/>
    <InitialUnknown valueReference="112"/>
    <InitialUnknown valueReference="114"/>
    <InitialUnknown valueReference="115"/>
    <InitialUnknown valueReference="116"/>
    <InitialUnknown valueReference="122"/>
    <InitialUnknown valueReference="124"/>
    <InitialUnknown valueReference="125"/>
    <InitialUnknown valueReference="126"/>
    <InitialUnknown valueReference="132"/>
    <InitialUnknown valueReference="134"/>
    <InitialUnknown valueReference="135"/>
    <InitialUnknown valueReference="136"/>
    <InitialUnknown valueReference="1000002"/>
    <InitialUnknown valueReference="1000004"/>
    <InitialUnknown valueReference="1000005"/>
    <InitialUnknown valueReference="1000006"/>
  </ModelStructure>
</fmiModelDescription>
