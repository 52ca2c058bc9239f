<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="TrackSubgrade" instantiationToken="{cda17fc0-0cc5-016f-a1a2-769afcd815a7}" description="Slab track on a layered subgrade with a mud-pumping defect (2D finite elements, one rail, 4 wheels): wheel forces in, rail displacements out" version="0.1.0" generationTool="fmu_build 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="TrackSubgrade" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="false" providesPerElementDependencies="false" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="0" providesIntermediateUpdate="false" mightReturnEarlyFromDoStep="false" canReturnEarlyAfterIntermediateUpdate="false" hasEventMode="false" providesEvaluateDiscreteStates="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="m4">
      <BaseUnit m="4"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
    </Unit>
    <Unit name="m/N">
      <BaseUnit kg="-1" s="2"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="N/m3">
      <BaseUnit kg="1" m="-2" s="-2"/>
    </Unit>
    <Unit name="N.s/m3">
      <BaseUnit kg="1" m="-2" s="-1"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
    </Unit>
    <Unit name="kg/m">
      <BaseUnit kg="1" m="-1"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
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
    <Float64 name="monitor.rail.z" valueReference="1" description="Rail displacement at the monitoring section (downward positive)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="monitor.slab.z" valueReference="2" description="Slab top displacement at the monitoring section (downward positive)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="monitor.slab.a" valueReference="3" description="Slab top acceleration at the monitoring section (downward positive)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="monitor.base.z" valueReference="4" description="Concrete base top displacement at the monitoring section (downward positive)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="monitor.base.a" valueReference="5" description="Concrete base top acceleration at the monitoring section (downward positive)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="monitor.subgrade.z" valueReference="6" description="Displacement of the top of the upper subgrade bed at the monitoring section (downward positive)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="monitor.subgrade.v" valueReference="7" description="Velocity of the top of the upper subgrade bed at the monitoring section (downward positive)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="monitor.subgrade.a" valueReference="8" description="Acceleration of the top of the upper subgrade bed at the monitoring section (downward positive)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="monitor.contact.p" valueReference="9" description="Base-subgrade contact pressure at the monitoring section (compression positive): the change from the unloaded track with the bilateral contact, the whole pressure with the unilateral one" causality="output" variability="continuous" initial="calculated" unit="Pa"/>
    <Float64 name="contact.liftedLength" valueReference="10" description="Length of base-subgrade interface outside the mud-pumping zone that is out of contact (always 0 with the bilateral contact)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="window.start" valueReference="11" description="Where the moving window starts on the line, window.enabled; 0 for a track computed as a whole. The monitoring outputs read 0 while the window does not hold monitor.x" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="monitor[1].rail.z" valueReference="20" description="Rail displacement at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 1 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="monitor[1].slab.z" valueReference="21" description="Slab top displacement at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 1 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="monitor[1].slab.a" valueReference="22" description="Slab top acceleration at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 1 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="monitor[1].base.z" valueReference="23" description="Concrete base top displacement at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 1 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="monitor[1].base.a" valueReference="24" description="Concrete base top acceleration at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 1 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="monitor[1].subgrade.z" valueReference="25" description="Displacement of the top of the upper subgrade bed at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 1 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="monitor[1].subgrade.v" valueReference="26" description="Velocity of the top of the upper subgrade bed at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 1 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="monitor[1].subgrade.a" valueReference="27" description="Acceleration of the top of the upper subgrade bed at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 1 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="monitor[1].contact.p" valueReference="28" description="Base-subgrade contact pressure at a monitoring section (compression positive): the change from the unloaded track with the bilateral contact, the whole pressure with the unilateral one of the line file: the file&apos;s monitor line 1 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated" unit="Pa"/>
    <Float64 name="monitor[2].rail.z" valueReference="30" description="Rail displacement at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 2 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="monitor[2].slab.z" valueReference="31" description="Slab top displacement at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 2 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="monitor[2].slab.a" valueReference="32" description="Slab top acceleration at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 2 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="monitor[2].base.z" valueReference="33" description="Concrete base top displacement at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 2 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="monitor[2].base.a" valueReference="34" description="Concrete base top acceleration at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 2 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="monitor[2].subgrade.z" valueReference="35" description="Displacement of the top of the upper subgrade bed at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 2 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="monitor[2].subgrade.v" valueReference="36" description="Velocity of the top of the upper subgrade bed at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 2 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="monitor[2].subgrade.a" valueReference="37" description="Acceleration of the top of the upper subgrade bed at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 2 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="monitor[2].contact.p" valueReference="38" description="Base-subgrade contact pressure at a monitoring section (compression positive): the change from the unloaded track with the bilateral contact, the whole pressure with the unilateral one of the line file: the file&apos;s monitor line 2 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated" unit="Pa"/>
    <Float64 name="monitor[3].rail.z" valueReference="40" description="Rail displacement at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 3 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="monitor[3].slab.z" valueReference="41" description="Slab top displacement at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 3 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="monitor[3].slab.a" valueReference="42" description="Slab top acceleration at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 3 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="monitor[3].base.z" valueReference="43" description="Concrete base top displacement at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 3 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="monitor[3].base.a" valueReference="44" description="Concrete base top acceleration at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 3 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="monitor[3].subgrade.z" valueReference="45" description="Displacement of the top of the upper subgrade bed at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 3 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="monitor[3].subgrade.v" valueReference="46" description="Velocity of the top of the upper subgrade bed at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 3 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="monitor[3].subgrade.a" valueReference="47" description="Acceleration of the top of the upper subgrade bed at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 3 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="monitor[3].contact.p" valueReference="48" description="Base-subgrade contact pressure at a monitoring section (compression positive): the change from the unloaded track with the bilateral contact, the whole pressure with the unilateral one of the line file: the file&apos;s monitor line 3 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated" unit="Pa"/>
    <Float64 name="monitor[4].rail.z" valueReference="50" description="Rail displacement at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 4 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="monitor[4].slab.z" valueReference="51" description="Slab top displacement at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 4 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="monitor[4].slab.a" valueReference="52" description="Slab top acceleration at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 4 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="monitor[4].base.z" valueReference="53" description="Concrete base top displacement at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 4 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="monitor[4].base.a" valueReference="54" description="Concrete base top acceleration at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 4 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="monitor[4].subgrade.z" valueReference="55" description="Displacement of the top of the upper subgrade bed at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 4 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="monitor[4].subgrade.v" valueReference="56" description="Velocity of the top of the upper subgrade bed at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 4 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="monitor[4].subgrade.a" valueReference="57" description="Acceleration of the top of the upper subgrade bed at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 4 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated" unit="m/s2"/>
    <Float64 name="monitor[4].contact.p" valueReference="58" description="Base-subgrade contact pressure at a monitoring section (compression positive): the change from the unloaded track with the bilateral contact, the whole pressure with the unilateral one of the line file: the file&apos;s monitor line 4 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated" unit="Pa"/>
    <Float64 name="wheel[1].x" valueReference="100" description="Position of wheel 1 along the track" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="wheel[1].F" valueReference="101" description="Wheel-rail force of wheel 1 on the rail (downward positive)" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="wheel[1].z" valueReference="102" description="Rail displacement under wheel 1 (downward positive)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="wheel[1].v" valueReference="103" description="Rail velocity at the position of wheel 1, taken at fixed x (downward positive; the rate the moving wheel sees adds speed times the rail slope)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="wheel[1].eta" valueReference="104" description="Vertical track irregularity under wheel 1 (downward positive): the random profile when irregularity.enabled, plus the weld dips of line.file; 0 without either" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="wheel[2].x" valueReference="110" description="Position of wheel 2 along the track" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="wheel[2].F" valueReference="111" description="Wheel-rail force of wheel 2 on the rail (downward positive)" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="wheel[2].z" valueReference="112" description="Rail displacement under wheel 2 (downward positive)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="wheel[2].v" valueReference="113" description="Rail velocity at the position of wheel 2, taken at fixed x (downward positive; the rate the moving wheel sees adds speed times the rail slope)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="wheel[2].eta" valueReference="114" description="Vertical track irregularity under wheel 2 (downward positive): the random profile when irregularity.enabled, plus the weld dips of line.file; 0 without either" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="wheel[3].x" valueReference="120" description="Position of wheel 3 along the track" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="wheel[3].F" valueReference="121" description="Wheel-rail force of wheel 3 on the rail (downward positive)" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="wheel[3].z" valueReference="122" description="Rail displacement under wheel 3 (downward positive)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="wheel[3].v" valueReference="123" description="Rail velocity at the position of wheel 3, taken at fixed x (downward positive; the rate the moving wheel sees adds speed times the rail slope)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="wheel[3].eta" valueReference="124" description="Vertical track irregularity under wheel 3 (downward positive): the random profile when irregularity.enabled, plus the weld dips of line.file; 0 without either" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="wheel[4].x" valueReference="130" description="Position of wheel 4 along the track" causality="input" variability="continuous" unit="m" start="0"/>
    <Float64 name="wheel[4].F" valueReference="131" description="Wheel-rail force of wheel 4 on the rail (downward positive)" causality="input" variability="continuous" unit="N" start="0"/>
    <Float64 name="wheel[4].z" valueReference="132" description="Rail displacement under wheel 4 (downward positive)" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="wheel[4].v" valueReference="133" description="Rail velocity at the position of wheel 4, taken at fixed x (downward positive; the rate the moving wheel sees adds speed times the rail slope)" causality="output" variability="continuous" initial="calculated" unit="m/s"/>
    <Float64 name="wheel[4].eta" valueReference="134" description="Vertical track irregularity under wheel 4 (downward positive): the random profile when irregularity.enabled, plus the weld dips of line.file; 0 without either" causality="output" variability="continuous" initial="calculated" unit="m"/>
    <Float64 name="wheel[1].compliance[1]" valueReference="500" description="Change of wheel[1].z at the end of the next step per newton of wheel[1].F held over that step, at the current wheel positions (the next step taken as long as the last one, solver.dt before the first)" causality="output" variability="continuous" initial="calculated" unit="m/N"/>
    <Float64 name="wheel[1].compliance[2]" valueReference="501" description="Change of wheel[1].z at the end of the next step per newton of wheel[2].F held over that step, at the current wheel positions (the next step taken as long as the last one, solver.dt before the first)" causality="output" variability="continuous" initial="calculated" unit="m/N"/>
    <Float64 name="wheel[1].compliance[3]" valueReference="502" description="Change of wheel[1].z at the end of the next step per newton of wheel[3].F held over that step, at the current wheel positions (the next step taken as long as the last one, solver.dt before the first)" causality="output" variability="continuous" initial="calculated" unit="m/N"/>
    <Float64 name="wheel[1].compliance[4]" valueReference="503" description="Change of wheel[1].z at the end of the next step per newton of wheel[4].F held over that step, at the current wheel positions (the next step taken as long as the last one, solver.dt before the first)" causality="output" variability="continuous" initial="calculated" unit="m/N"/>
    <Float64 name="wheel[2].compliance[1]" valueReference="510" description="Change of wheel[2].z at the end of the next step per newton of wheel[1].F held over that step, at the current wheel positions (the next step taken as long as the last one, solver.dt before the first)" causality="output" variability="continuous" initial="calculated" unit="m/N"/>
    <Float64 name="wheel[2].compliance[2]" valueReference="511" description="Change of wheel[2].z at the end of the next step per newton of wheel[2].F held over that step, at the current wheel positions (the next step taken as long as the last one, solver.dt before the first)" causality="output" variability="continuous" initial="calculated" unit="m/N"/>
    <Float64 name="wheel[2].compliance[3]" valueReference="512" description="Change of wheel[2].z at the end of the next step per newton of wheel[3].F held over that step, at the current wheel positions (the next step taken as long as the last one, solver.dt before the first)" causality="output" variability="continuous" initial="calculated" unit="m/N"/>
    <Float64 name="wheel[2].compliance[4]" valueReference="513" description="Change of wheel[2].z at the end of the next step per newton of wheel[4].F held over that step, at the current wheel positions (the next step taken as long as the last one, solver.dt before the first)" causality="output" variability="continuous" initial="calculated" unit="m/N"/>
    <Float64 name="wheel[3].compliance[1]" valueReference="520" description="Change of wheel[3].z at the end of the next step per newton of wheel[1].F held over that step, at the current wheel positions (the next step taken as long as the last one, solver.dt before the first)" causality="output" variability="continuous" initial="calculated" unit="m/N"/>
    <Float64 name="wheel[3].compliance[2]" valueReference="521" description="Change of wheel[3].z at the end of the next step per newton of wheel[2].F held over that step, at the current wheel positions (the next step taken as long as the last one, solver.dt before the first)" causality="output" variability="continuous" initial="calculated" unit="m/N"/>
    <Float64 name="wheel[3].compliance[3]" valueReference="522" description="Change of wheel[3].z at the end of the next step per newton of wheel[3].F held over that step, at the current wheel positions (the next step taken as long as the last one, solver.dt before the first)" causality="output" variability="continuous" initial="calculated" unit="m/N"/>
    <Float64 name="wheel[3].compliance[4]" valueReference="523" description="Change of wheel[3].z at the end of the next step per newton of wheel[4].F held over that step, at the current wheel positions (the next step taken as long as the last one, solver.dt before the first)" causality="output" variability="continuous" initial="calculated" unit="m/N"/>
    <Float64 name="wheel[4].compliance[1]" valueReference="530" description="Change of wheel[4].z at the end of the next step per newton of wheel[1].F held over that step, at the current wheel positions (the next step taken as long as the last one, solver.dt before the first)" causality="output" variability="continuous" initial="calculated" unit="m/N"/>
    <Float64 name="wheel[4].compliance[2]" valueReference="531" description="Change of wheel[4].z at the end of the next step per newton of wheel[2].F held over that step, at the current wheel positions (the next step taken as long as the last one, solver.dt before the first)" causality="output" variability="continuous" initial="calculated" unit="m/N"/>
    <Float64 name="wheel[4].compliance[3]" valueReference="532" description="Change of wheel[4].z at the end of the next step per newton of wheel[3].F held over that step, at the current wheel positions (the next step taken as long as the last one, solver.dt before the first)" causality="output" variability="continuous" initial="calculated" unit="m/N"/>
    <Float64 name="wheel[4].compliance[4]" valueReference="533" description="Change of wheel[4].z at the end of the next step per newton of wheel[4].F held over that step, at the current wheel positions (the next step taken as long as the last one, solver.dt before the first)" causality="output" variability="continuous" initial="calculated" unit="m/N"/>
    <Float64 name="track.length" valueReference="1000" description="Length of the modelled track, at most 5000 m; with window.enabled, of the line, at most 1e6 m" causality="parameter" variability="fixed" initial="exact" unit="m" start="500"/>
    <Float64 name="rail.E" valueReference="1001" description="Young&apos;s modulus of the rail" causality="parameter" variability="fixed" initial="exact" unit="Pa" start="205900000000"/>
    <Float64 name="rail.I" valueReference="1002" description="Second moment of area of the rail" causality="parameter" variability="fixed" initial="exact" unit="m4" start="0.00003217"/>
    <Float64 name="rail.mass" valueReference="1003" description="Mass of the rail per length" causality="parameter" variability="fixed" initial="exact" unit="kg/m" start="60.64"/>
    <Float64 name="fastener.spacing" valueReference="1004" description="Distance between fasteners" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.63"/>
    <Float64 name="fastener.k" valueReference="1005" description="Stiffness of one fastener (one rail)" causality="parameter" variability="fixed" initial="exact" unit="N/m" start="50000000"/>
    <Float64 name="fastener.c" valueReference="1006" description="Damping of one fastener (one rail)" causality="parameter" variability="fixed" initial="exact" unit="N.s/m" start="70000"/>
    <Float64 name="slab.length" valueReference="1007" description="Length of one track slab" causality="parameter" variability="fixed" initial="exact" unit="m" start="4.96"/>
    <Float64 name="slab.gap" valueReference="1008" description="Gap between consecutive slabs" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.08"/>
    <Float64 name="slab.thickness" valueReference="1009" description="Slab thickness" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.19"/>
    <Float64 name="slab.width" valueReference="1010" description="Out-of-plane width of the slab carried by one rail" causality="parameter" variability="fixed" initial="exact" unit="m" start="1"/>
    <Float64 name="slab.E" valueReference="1011" description="Young&apos;s modulus of the slab" causality="parameter" variability="fixed" initial="exact" unit="Pa" start="36000000000"/>
    <Float64 name="slab.nu" valueReference="1012" description="Poisson&apos;s ratio of the slab" causality="parameter" variability="fixed" initial="exact" unit="1" start="0.2"/>
    <Float64 name="slab.density" valueReference="1013" description="Density of the slab" causality="parameter" variability="fixed" initial="exact" unit="kg/m3" start="2500"/>
    <Float64 name="ca.k" valueReference="1014" description="Stiffness per area of the CA mortar" causality="parameter" variability="fixed" initial="exact" unit="N/m3" start="300000000"/>
    <Float64 name="ca.c" valueReference="1015" description="Damping per area of the CA mortar" causality="parameter" variability="fixed" initial="exact" unit="N.s/m3" start="34600"/>
    <Float64 name="ca.tangentialRatio" valueReference="1016" description="Tangential over normal stiffness of the CA mortar" causality="parameter" variability="fixed" initial="exact" unit="1" start="0.01"/>
    <Float64 name="base.thickness" valueReference="1017" description="Concrete base thickness" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.3"/>
    <Float64 name="base.width" valueReference="1018" description="Out-of-plane width of the base carried by one rail" causality="parameter" variability="fixed" initial="exact" unit="m" start="1"/>
    <Float64 name="base.E" valueReference="1019" description="Young&apos;s modulus of the concrete base" causality="parameter" variability="fixed" initial="exact" unit="Pa" start="32500000000"/>
    <Float64 name="base.nu" valueReference="1020" description="Poisson&apos;s ratio of the concrete base" causality="parameter" variability="fixed" initial="exact" unit="1" start="0.2"/>
    <Float64 name="base.density" valueReference="1021" description="Density of the concrete base" causality="parameter" variability="fixed" initial="exact" unit="kg/m3" start="2500"/>
    <Float64 name="contact.k" valueReference="1022" description="Stiffness per area of the base-subgrade contact" causality="parameter" variability="fixed" initial="exact" unit="N/m3" start="20000000000"/>
    <Float64 name="contact.c" valueReference="1023" description="Damping per area of the base-subgrade contact" causality="parameter" variability="fixed" initial="exact" unit="N.s/m3" start="0"/>
    <Float64 name="contact.tangentialRatio" valueReference="1024" description="Tangential over normal stiffness of the base-subgrade contact" causality="parameter" variability="fixed" initial="exact" unit="1" start="0.01"/>
    <Float64 name="mudPumping.start" valueReference="1025" description="Start of the mud-pumping zone along the track" causality="parameter" variability="fixed" initial="exact" unit="m" start="249.48"/>
    <Float64 name="mudPumping.length" valueReference="1026" description="Length of the mud-pumping zone (0 = normal state)" causality="parameter" variability="fixed" initial="exact" unit="m" start="0"/>
    <Float64 name="mudPumping.residual" valueReference="1027" description="Contact support left inside the zone (0 = total loss)" causality="parameter" variability="fixed" initial="exact" unit="1" start="0"/>
    <Float64 name="subgrade.width" valueReference="1028" description="Out-of-plane width of the subgrade (plane strain)" causality="parameter" variability="fixed" initial="exact" unit="m" start="7"/>
    <Float64 name="subgrade.upper.thickness" valueReference="1029" description="Thickness of the upper layer of the subgrade bed" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.4"/>
    <Float64 name="subgrade.upper.E" valueReference="1030" description="Young&apos;s modulus of the upper layer of the subgrade bed" causality="parameter" variability="fixed" initial="exact" unit="Pa" start="200000000"/>
    <Float64 name="subgrade.upper.nu" valueReference="1031" description="Poisson&apos;s ratio of the upper layer of the subgrade bed" causality="parameter" variability="fixed" initial="exact" unit="1" start="0.3"/>
    <Float64 name="subgrade.upper.density" valueReference="1032" description="Density of the upper layer of the subgrade bed" causality="parameter" variability="fixed" initial="exact" unit="kg/m3" start="2140"/>
    <Float64 name="subgrade.bottom.thickness" valueReference="1033" description="Thickness of the bottom layer of the subgrade bed" causality="parameter" variability="fixed" initial="exact" unit="m" start="2.3"/>
    <Float64 name="subgrade.bottom.E" valueReference="1034" description="Young&apos;s modulus of the bottom layer of the subgrade bed" causality="parameter" variability="fixed" initial="exact" unit="Pa" start="150000000"/>
    <Float64 name="subgrade.bottom.nu" valueReference="1035" description="Poisson&apos;s ratio of the bottom layer of the subgrade bed" causality="parameter" variability="fixed" initial="exact" unit="1" start="0.3"/>
    <Float64 name="subgrade.bottom.density" valueReference="1036" description="Density of the bottom layer of the subgrade bed" causality="parameter" variability="fixed" initial="exact" unit="kg/m3" start="1900"/>
    <Float64 name="subgrade.body.thickness" valueReference="1037" description="Thickness of the subgrade body" causality="parameter" variability="fixed" initial="exact" unit="m" start="3"/>
    <Float64 name="subgrade.body.E" valueReference="1038" description="Young&apos;s modulus of the subgrade body" causality="parameter" variability="fixed" initial="exact" unit="Pa" start="100000000"/>
    <Float64 name="subgrade.body.nu" valueReference="1039" description="Poisson&apos;s ratio of the subgrade body" causality="parameter" variability="fixed" initial="exact" unit="1" start="0.35"/>
    <Float64 name="subgrade.body.density" valueReference="1040" description="Density of the subgrade body" causality="parameter" variability="fixed" initial="exact" unit="kg/m3" start="1900"/>
    <Float64 name="monitor.x" valueReference="1041" description="Position of the monitoring section along the track" causality="parameter" variability="fixed" initial="exact" unit="m" start="249.48"/>
    <Float64 name="solver.dt" valueReference="1042" description="Internal time step (upper bound; a communication step is split into equal substeps)" causality="parameter" variability="fixed" initial="exact" unit="s" start="0.0001"/>
    <Float64 name="damping.ratio" valueReference="1043" description="Rayleigh damping ratio of slab, base and subgrade" causality="parameter" variability="fixed" initial="exact" unit="1" start="0.02"/>
    <Float64 name="damping.f1" valueReference="1044" description="Lower frequency at which the Rayleigh damping ratio holds" causality="parameter" variability="fixed" initial="exact" unit="Hz" start="5"/>
    <Float64 name="damping.f2" valueReference="1045" description="Upper frequency at which the Rayleigh damping ratio holds" causality="parameter" variability="fixed" initial="exact" unit="Hz" start="200"/>
    <Float64 name="boundary.virtualDepth" valueReference="1046" description="Virtual depth t of the boundary springs E/t" causality="parameter" variability="fixed" initial="exact" unit="m" start="10"/>
    <Float64 name="mesh.elementLength" valueReference="1047" description="Largest element length of slab, base and subgrade along the track" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.63"/>
    <Float64 name="mesh.soilTopHeight" valueReference="1048" description="Height of the top row of subgrade elements" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.2"/>
    <Float64 name="mesh.soilGrowth" valueReference="1049" description="Growth ratio of the subgrade element heights with depth" causality="parameter" variability="fixed" initial="exact" unit="1" start="1.5"/>
    <Float64 name="solver.displacementLimit" valueReference="1050" description="Largest displacement accepted as a result; beyond it the static solve or the step fails as unphysical" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.1"/>
    <Float64 name="mudPumping.voidDepth" valueReference="1051" description="Depth of the void under the base inside the mud-pumping zone, unloaded; with contact.unilateral the removed support returns where the base sinks this deep" causality="parameter" variability="fixed" initial="exact" unit="m" start="0.01"/>
    <Float64 name="window.length" valueReference="1052" description="Least length of the moving window, rounded down to whole slab periods; the window grows where a mud-pumping zone near the wheels needs more, or to hold a monitoring section they pass with window.sectionMargin either side (with window.enabled)" causality="parameter" variability="fixed" initial="exact" unit="m" start="100.8"/>
    <Float64 name="window.rearMargin" valueReference="1053" description="Track the moving window keeps behind the rearmost loaded wheel (with window.enabled)" causality="parameter" variability="fixed" initial="exact" unit="m" start="30"/>
    <Float64 name="window.frontMargin" valueReference="1054" description="Track the moving window keeps ahead of the foremost loaded wheel; the window moves when a wheel comes closer to its end (with window.enabled)" causality="parameter" variability="fixed" initial="exact" unit="m" start="30"/>
    <Float64 name="mesh.soilMaxHeight" valueReference="1055" description="Largest height of a subgrade element row: rows the growth ratio would make taller are this tall. The default caps none of the default rows, whose intact-track subgrade velocity is 6 % high against a mesh finer everywhere; 0.3 m brings every dynamic peak&apos;s part below 100 Hz within 1.1 % of it, at 2.5 times the cost per step" causality="parameter" variability="fixed" initial="exact" unit="m" start="100"/>
    <Float64 name="window.sectionMargin" valueReference="1056" description="Track the moving window keeps either side of a monitoring section while the wheels pass it: from when the section comes within window.frontMargin of the end of the window the wheels alone would get until that window starts past it, so that no window end, and no transient a move starts there, comes nearer; 0 lets the window&apos;s ends follow the wheels alone (with window.enabled)" causality="parameter" variability="fixed" initial="exact" unit="m" start="60"/>
    <Float64 name="boundary.absorbingLength" valueReference="1057" description="Length of the soil&apos;s absorbing layer at each end of the track (or of the moving window), 0 for none: mass-proportional damping rising as the square of the depth into it to boundary.absorbingDamping at the end, which damps the waves the end boundaries reflect. At most a quarter of track.length (of window.length), and at most window.rearMargin and window.frontMargin with window.enabled, so that no wheel enters it" causality="parameter" variability="fixed" initial="exact" unit="m" start="15"/>
    <Float64 name="boundary.absorbingDamping" valueReference="1058" description="Mass-proportional damping coefficient of the absorbing layer at the track&apos;s very ends (see boundary.absorbingLength)" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="200"/>
    <Int32 name="mesh.railDivisions" valueReference="2000" description="Rail beam elements per continuum element along the track" causality="parameter" variability="fixed" initial="exact" start="2"/>
    <Int32 name="mesh.plateRows" valueReference="2001" description="Element rows through the thickness of the slab and of the base" causality="parameter" variability="fixed" initial="exact" start="1"/>
    <Int32 name="irregularity.seed" valueReference="2002" description="Seed of the random track irregularity" causality="parameter" variability="fixed" initial="exact" start="1"/>
    <Int32 name="irregularity.spectrum" valueReference="2003" description="Spectrum of the random track geometry (with irregularity.enabled): 0 Chinese ballastless track (TB/T 3352-2014), 1 German low interference, 2 German high interference, 3 to 8 US FRA classes 1 to 6" causality="parameter" variability="fixed" initial="exact" start="0"/>
    <Int32 name="irregularity.roughness" valueReference="2004" description="Short-wave rail roughness added to the geometry, wavelengths 0.09 to 2.2 m (with irregularity.enabled): 0 none, 1 the EN ISO 3095:2013 limit, 2 the CNOSSOS-EU average network" causality="parameter" variability="fixed" initial="exact" start="0"/>
    <Int32 name="solver.maxSubsteps" valueReference="2005" description="Largest number of substeps in one communication step; a longer step is refused before it starts" causality="parameter" variability="fixed" initial="exact" start="100000"/>
    <Boolean name="boundary.bottomAbsorbing" valueReference="3000" description="Bottom boundary: false = fixed bedrock, true = spring-dashpot (Lysmer-Kuhlemeyer dashpots, springs E/t)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Boolean name="irregularity.enabled" valueReference="3001" description="Apply the random vertical track irregularity (spectrum irregularity.spectrum, roughness irregularity.roughness)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Boolean name="contact.unilateral" valueReference="3002" description="Base-subgrade contact in compression only, preloaded by the self-weight of rail, slabs and base (false = bilateral, the paper&apos;s model)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Boolean name="window.enabled" valueReference="3003" description="Compute the track as a line on a window that follows the wheels (track.length is then the line&apos;s, up to 1e6 m), instead of as a whole" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Boolean name="solver.explicitSoil" valueReference="3004" description="Integrate the subgrade&apos;s continuum elements explicitly, on a lumped mass, and the rest of the track implicitly: a step then solves only the track above the soil and the soil&apos;s top row. Elements not stable at solver.dt stay implicit; the lumped mass changes the dynamic peaks (docs/model.md)" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <String name="line.file" valueReference="4000" description="Line file with more mud-pumping zones, support changes and lost CA mortar placed along the track (docs/line-file.md); a relative path is looked up in the FMU&apos;s resources, then the working directory; empty for none" causality="parameter" variability="fixed" initial="exact">
      <Start value=""/>
    </String>
    <Float64 name="monitors.rail.z" valueReference="1000000" description="Rail displacement at a monitoring section (downward positive) of the line file: the file&apos;s monitor line i (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated" unit="m">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="monitors.slab.z" valueReference="1000001" description="Slab top displacement at a monitoring section (downward positive) of the line file: the file&apos;s monitor line i (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated" unit="m">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="monitors.slab.a" valueReference="1000002" description="Slab top acceleration at a monitoring section (downward positive) of the line file: the file&apos;s monitor line i (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated" unit="m/s2">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="monitors.base.z" valueReference="1000003" description="Concrete base top displacement at a monitoring section (downward positive) of the line file: the file&apos;s monitor line i (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated" unit="m">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="monitors.base.a" valueReference="1000004" description="Concrete base top acceleration at a monitoring section (downward positive) of the line file: the file&apos;s monitor line i (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated" unit="m/s2">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="monitors.subgrade.z" valueReference="1000005" description="Displacement of the top of the upper subgrade bed at a monitoring section (downward positive) of the line file: the file&apos;s monitor line i (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated" unit="m">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="monitors.subgrade.v" valueReference="1000006" description="Velocity of the top of the upper subgrade bed at a monitoring section (downward positive) of the line file: the file&apos;s monitor line i (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated" unit="m/s">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="monitors.subgrade.a" valueReference="1000007" description="Acceleration of the top of the upper subgrade bed at a monitoring section (downward positive) of the line file: the file&apos;s monitor line i (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated" unit="m/s2">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="monitors.contact.p" valueReference="1000008" description="Base-subgrade contact pressure at a monitoring section (compression positive): the change from the unloaded track with the bilateral contact, the whole pressure with the unilateral one of the line file: the file&apos;s monitor line i (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated" unit="Pa">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="wheels.x" valueReference="1000009" description="Position of wheel i along the track" causality="input" variability="continuous" unit="m" start="0 0 0 0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="wheels.F" valueReference="1000010" description="Wheel-rail force of wheel i on the rail (downward positive)" causality="input" variability="continuous" unit="N" start="0 0 0 0">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="wheels.z" valueReference="1000011" description="Rail displacement under wheel i (downward positive)" causality="output" variability="continuous" initial="calculated" unit="m">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="wheels.v" valueReference="1000012" description="Rail velocity at the position of wheel i, taken at fixed x (downward positive; the rate the moving wheel sees adds speed times the rail slope)" causality="output" variability="continuous" initial="calculated" unit="m/s">
      <Dimension start="4"/>
    </Float64>
    <Float64 name="wheels.eta" valueReference="1000013" description="Vertical track irregularity under wheel i (downward positive): the random profile when irregularity.enabled, plus the weld dips of line.file; 0 without either" causality="output" variability="continuous" initial="calculated" unit="m">
      <Dimension start="4"/>
    </Float64>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="1" dependencies=""/>
    <Output valueReference="2" dependencies=""/>
    <Output valueReference="3" dependencies=""/>
    <Output valueReference="4" dependencies=""/>
    <Output valueReference="5" dependencies=""/>
    <Output valueReference="6" dependencies=""/>
    <Output valueReference="7" dependencies=""/>
    <Output valueReference="8" dependencies=""/>
    <Output valueReference="9" dependencies=""/>
    <Output valueReference="10" dependencies=""/>
    <Output valueReference="11" dependencies=""/>
    <Output valueReference="20" dependencies=""/>
    <Output valueReference="21" dependencies=""/>
    <Output valueReference="22" dependencies=""/>
    <Output valueReference="23" dependencies=""/>
    <Output valueReference="24" dependencies=""/>
    <Output valueReference="25" dependencies=""/>
    <Output valueReference="26" dependencies=""/>
    <Output valueReference="27" dependencies=""/>
    <Output valueReference="28" dependencies=""/>
    <Output valueReference="30" dependencies=""/>
    <Output valueReference="31" dependencies=""/>
    <Output valueReference="32" dependencies=""/>
    <Output valueReference="33" dependencies=""/>
    <Output valueReference="34" dependencies=""/>
    <Output valueReference="35" dependencies=""/>
    <Output valueReference="36" dependencies=""/>
    <Output valueReference="37" dependencies=""/>
    <Output valueReference="38" dependencies=""/>
    <Output valueReference="40" dependencies=""/>
    <Output valueReference="41" dependencies=""/>
    <Output valueReference="42" dependencies=""/>
    <Output valueReference="43" dependencies=""/>
    <Output valueReference="44" dependencies=""/>
    <Output valueReference="45" dependencies=""/>
    <Output valueReference="46" dependencies=""/>
    <Output valueReference="47" dependencies=""/>
    <Output valueReference="48" dependencies=""/>
    <Output valueReference="50" dependencies=""/>
    <Output valueReference="51" dependencies=""/>
    <Output valueReference="52" dependencies=""/>
    <Output valueReference="53" dependencies=""/>
    <Output valueReference="54" dependencies=""/>
    <Output valueReference="55" dependencies=""/>
    <Output valueReference="56" dependencies=""/>
    <Output valueReference="57" dependencies=""/>
    <Output valueReference="58" dependencies=""/>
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
    <Output valueReference="500" dependencies=""/>
    <Output valueReference="501" dependencies=""/>
    <Output valueReference="502" dependencies=""/>
    <Output valueReference="503" dependencies=""/>
    <Output valueReference="510" dependencies=""/>
    <Output valueReference="511" dependencies=""/>
    <Output valueReference="512" dependencies=""/>
    <Output valueReference="513" dependencies=""/>
    <Output valueReference="520" dependencies=""/>
    <Output valueReference="521" dependencies=""/>
    <Output valueReference="522" dependencies=""/>
    <Output valueReference="523" dependencies=""/>
    <Output valueReference="530" dependencies=""/>
    <Output valueReference="531" dependencies=""/>
    <Output valueReference="532" dependencies=""/>
    <Output valueReference="533" dependencies=""/>
    <Output valueReference="1000000" dependencies=""/>
    <Output valueReference="1000001" dependencies=""/>
    <Output valueReference="1000002" dependencies=""/>
    <Output valueReference="1000003" dependencies=""/>
    <Output valueReference="1000004" dependencies=""/>
    <Output valueReference="1000005" dependencies=""/>
    <Output valueReference="1000006" dependencies=""/>
    <Output valueReference="1000007" dependencies=""/>
    <Output valueReference="1000008" dependencies=""/>
    <Output valueReference="1000011" dependencies=""/>
    <Output valueReference="1000012" dependencies=""/>
    <Output valueReference="1000013" dependencies=""/>
    <InitialUnknown valueReference="1"/>
    <InitialUnknown valueReference="2"/>
    <InitialUnknown valueReference="3"/>
    <InitialUnknown valueReference="4"/>
    <InitialUnknown valueReference="5"/>
    <InitialUnknown valueReference="6"/>
    <InitialUnknown valueReference="7"/>
    <InitialUnknown valueReference="8"/>
    <InitialUnknown valueReference="9"/>
    <InitialUnknown valueReference="10"/>
    <InitialUnknown valueReference="11"/>
    <InitialUnknown valueReference="20"/>
    <InitialUnknown valueReference="21"/>
    <InitialUnknown valueReference="22"/>
    <InitialUnknown valueReference="23"/>
    <InitialUnknown valueReference="24"/>
    <InitialUnknown valueReference="25"/>
    <InitialUnknown valueReference="26"/>
    <InitialUnknown valueReference="27"/>
    <InitialUnknown valueReference="28"/>
    <InitialUnknown valueReference="30"/>
    <InitialUnknown valueReference="31"/>
    <InitialUnknown valueReference="32"/>
    <InitialUnknown valueReference="33"/>
    <InitialUnknown valueReference="34"/>
    <InitialUnknown valueReference="35"/>
    <InitialUnknown valueReference="36"/>
    <InitialUnknown valueReference="37"/>
    <InitialUnknown valueReference="38"/>
    <InitialUnknown valueReference="40"/>
    <InitialUnknown valueReference="41"/>
    <InitialUnknown valueReference="42"/>
    <InitialUnknown valueReference="43"/>
    <InitialUnknown valueReference="44"/>
    <InitialUnknown valueReference="45"/>
    <InitialUnknown valueReference="46"/>
    <InitialUnknown valueReference="47"/>
    <InitialUnknown valueReference="48"/>
    <InitialUnknown valueReference="50"/>
    <InitialUnknown valueReference="51"/>
    <InitialUnknown valueReference="52"/>
    <InitialUnknown valueReference="53"/>
    <InitialUnknown valueReference="54"/>
    <InitialUnknown valueReference="55"/>
    <InitialUnknown valueReference="56"/>
    <InitialUnknown valueReference="57"/>
    <InitialUnknown valueReference="58"/>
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
    <InitialUnknown valueReference="500"/>
    <InitialUnknown valueReference="501"/>
    <InitialUnknown valueReference="502"/>
    <InitialUnknown valueReference="503"/>
    <InitialUnknown valueReference="510"/>
    <InitialUnknown valueReference="511"/>
    <InitialUnknown valueReference="512"/>
    <InitialUnknown valueReference="513"/>
    <InitialUnknown valueReference="520"/>
    <InitialUnknown valueReference="521"/>
    <InitialUnknown valueReference="522"/>
    <InitialUnknown valueReference="523"/>
    <InitialUnknown valueReference="530"/>
    <InitialUnknown valueReference="531"/>
    <InitialUnknown valueReference="532"/>
    <InitialUnknown valueReference="533"/>
    <InitialUnknown valueReference="1000000"/>
    <InitialUnknown valueReference="1000001"/>
    <InitialUnknown valueReference="1000002"/>
    <InitialUnknown valueReference="1000003"/>
    <InitialUnknown valueReference="1000004"/>
    <InitialUnknown valueReference="1000005"/>
    <InitialUnknown valueReference="1000006"/>
    <InitialUnknown valueReference="1000007"/>
    <InitialUnknown valueReference="1000008"/>
    <InitialUnknown valueReference="1000011"/>
    <InitialUnknown valueReference="1000012"/>
    <InitialUnknown valueReference="1000013"/>
  </ModelStructure>
</fmiModelDescription>
