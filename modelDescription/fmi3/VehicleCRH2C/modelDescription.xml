<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="VehicleCRH2C" instantiationToken="{54352e99-960e-4d02-47a3-875bcd6fb494}" description="CRH2C car as a 10-DOF half car on one rail with Hertzian wheel-rail contact: rail displacement and irregularity in, wheel-rail forces out" version="0.1.0" generationTool="fmu_build 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="VehicleCRH2C" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="false" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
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
    <Float64 name="wheel[1].zRail" valueReference="100" description="Rail displacement under wheel 1 (downward positive)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="wheel[1].eta" valueReference="101" description="Vertical track irregularity under wheel 1 (downward positive); the rail top is zRail + eta" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="wheel[1].x" valueReference="102" description="Position of wheel 1 along the track (wheel 1 leads)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="wheel[1].F" valueReference="103" description="Wheel-rail force of wheel 1 on the rail (downward positive), Hertzian" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="wheel[1].z" valueReference="104" description="Displacement of wheelset 1 (downward positive, from the unloaded vehicle)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="wheel[2].zRail" valueReference="110" description="Rail displacement under wheel 2 (downward positive)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="wheel[2].eta" valueReference="111" description="Vertical track irregularity under wheel 2 (downward positive); the rail top is zRail + eta" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="wheel[2].x" valueReference="112" description="Position of wheel 2 along the track (wheel 1 leads)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="wheel[2].F" valueReference="113" description="Wheel-rail force of wheel 2 on the rail (downward positive), Hertzian" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="wheel[2].z" valueReference="114" description="Displacement of wheelset 2 (downward positive, from the unloaded vehicle)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="wheel[3].zRail" valueReference="120" description="Rail displacement under wheel 3 (downward positive)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="wheel[3].eta" valueReference="121" description="Vertical track irregularity under wheel 3 (downward positive); the rail top is zRail + eta" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="wheel[3].x" valueReference="122" description="Position of wheel 3 along the track (wheel 1 leads)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="wheel[3].F" valueReference="123" description="Wheel-rail force of wheel 3 on the rail (downward positive), Hertzian" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="wheel[3].z" valueReference="124" description="Displacement of wheelset 3 (downward positive, from the unloaded vehicle)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="wheel[4].zRail" valueReference="130" description="Rail displacement under wheel 4 (downward positive)" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="wheel[4].eta" valueReference="131" description="Vertical track irregularity under wheel 4 (downward positive); the rail top is zRail + eta" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="wheel[4].x" valueReference="132" description="Position of wheel 4 along the track (wheel 1 leads)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="wheel[4].F" valueReference="133" description="Wheel-rail force of wheel 4 on the rail (downward positive), Hertzian" causality="output" variability="continuous" initial="calculated" unit="N"/>
    <Float64 name="wheel[4].z" valueReference="134" description="Displacement of wheelset 4 (downward positive, from the unloaded vehicle)" causality="output" variability="continuous" initial="calculated" unit="m"/>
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
    <Float64 name="wheel.flat.length" valueReference="1901" description="Length along the tread of every wheel flat, (0, 0.5] m: a rounded flat lowers the wheel&apos;s contact point by 0.5 depth (1 - cos(2 pi s / length)) at s m past its leading edge" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.05"/>
    <Float64 name="wheel.flat.x" valueReference="1902" description="Position of a wheel with a flat when the flat&apos;s centre is on the rail; it is there again every wheel circumference (2 pi times the wheel radius) before and after" causality="parameter" variability="fixed" initial="exact" unit="m" start="0"/>
    <Float64 name="wheel[1].flat.depth" valueReference="1910" description="Depth of the flat on wheel 1, [0, 0.005] m (0: no flat)" causality="parameter" variability="fixed" initial="exact" unit="m" start="0"/>
    <Float64 name="wheel[2].flat.depth" valueReference="1911" description="Depth of the flat on wheel 2, [0, 0.005] m (0: no flat)" causality="parameter" variability="fixed" initial="exact" unit="m" start="0"/>
    <Float64 name="wheel[3].flat.depth" valueReference="1912" description="Depth of the flat on wheel 3, [0, 0.005] m (0: no flat)" causality="parameter" variability="fixed" initial="exact" unit="m" start="0"/>
    <Float64 name="wheel[4].flat.depth" valueReference="1913" description="Depth of the flat on wheel 4, [0, 0.005] m (0: no flat)" causality="parameter" variability="fixed" initial="exact" unit="m" start="0"/>
    <Int32 name="solver.maxSubsteps" valueReference="2000" description="Largest number of substeps in one communication step; a longer step is refused before it starts" causality="parameter" variability="fixed" initial="exact" start="100000"/>
    <Float64 name="wheels.zRail" valueReference="1000000" description="Rail displacement under wheel i (downward positive)" causality="input" variability="continuous" unit="m" start="0 0 0 0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="wheels.eta" valueReference="1000001" description="Vertical track irregularity under wheel i (downward positive); the rail top is zRail + eta" causality="input" variability="continuous" unit="m" start="0 0 0 0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="wheels.x" valueReference="1000002" description="Position of wheel 1 along the track (wheel 1 leads)" causality="output" variability="continuous" initial="calculated" unit="m">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="wheels.F" valueReference="1000003" description="Wheel-rail force of wheel i on the rail (downward positive), Hertzian" causality="output" variability="continuous" initial="calculated" unit="N">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="wheels.z" valueReference="1000004" description="Displacement of wheelset i (downward positive, from the unloaded vehicle)" causality="output" variability="continuous" initial="calculated" unit="m">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="wheels.flat.depth" valueReference="1000005" description="Depth of the flat on wheel i, [0, 0.005] m (0: no flat)" causality="parameter" variability="fixed" initial="exact" unit="m" start="0 0 0 0">
      <Dimension start="4"/>
    </Float64>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="1" dependencies=""/>
    <Output valueReference="2" dependencies=""/>
    <Output valueReference="3" dependencies=""/>
    <Output valueReference="102" dependencies=""/>
    <Output valueReference="103" dependencies=""/>
    <Output valueReference="104" dependencies=""/>
    <Output valueReference="112" dependencies=""/>
    <Output valueReference="113" dependencies=""/>
    <Output valueReference="114" dependencies=""/>
    <Output valueReference="122" dependencies=""/>
    <Output valueReference="123" dependencies=""/>
    <Output valueReference="124" dependencies=""/>
    <Output valueReference="132" dependencies=""/>
    <Output valueReference="133" dependencies=""/>
    <Output valueReference="134" dependencies=""/>
    <Output valueReference="1000002" dependencies=""/>
    <Output valueReference="1000003" dependencies=""/>
    <Output valueReference="1000004" dependencies=""/>
    <InitialUnknown valueReference="1"/>
    <InitialUnknown valueReference="2"/>
    <InitialUnknown valueReference="3"/>
    <InitialUnknown valueReference="102"/>
    <InitialUnknown valueReference="103"/>
    <InitialUnknown valueReference="104"/>
    <InitialUnknown valueReference="112"/>
    <InitialUnknown valueReference="113"/>
    <InitialUnknown valueReference="114"/>
    <InitialUnknown valueReference="122"/>
    <InitialUnknown valueReference="123"/>
    <InitialUnknown valueReference="124"/>
    <InitialUnknown valueReference="132"/>
    <InitialUnknown valueReference="133"/>
    <InitialUnknown valueReference="134"/>
    <InitialUnknown valueReference="1000002"/>
    <InitialUnknown valueReference="1000003"/>
    <InitialUnknown valueReference="1000004"/>
  </ModelStructure>
</fmiModelDescription>
