<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="TrackSubgrade" guid="{cda17fc0-0cc5-016f-a1a2-769afcd815a7}" description="Slab track on a layered subgrade with a mud-pumping defect (2D finite elements, one rail, 4 wheels): wheel forces in, rail displacements out" version="0.1.0" generationTool="fmu_build 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="TrackSubgrade" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="0" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true" canNotUseMemoryManagementFunctions="true"/>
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
    <ScalarVariable name="monitor.rail.z" valueReference="1" description="Rail displacement at the monitoring section (downward positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="monitor.slab.z" valueReference="2" description="Slab top displacement at the monitoring section (downward positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="monitor.slab.a" valueReference="3" description="Slab top acceleration at the monitoring section (downward positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="monitor.base.z" valueReference="4" description="Concrete base top displacement at the monitoring section (downward positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="monitor.base.a" valueReference="5" description="Concrete base top acceleration at the monitoring section (downward positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="monitor.subgrade.z" valueReference="6" description="Displacement of the top of the upper subgrade bed at the monitoring section (downward positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="monitor.subgrade.v" valueReference="7" description="Velocity of the top of the upper subgrade bed at the monitoring section (downward positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="monitor.subgrade.a" valueReference="8" description="Acceleration of the top of the upper subgrade bed at the monitoring section (downward positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="monitor.contact.p" valueReference="9" description="Base-subgrade contact pressure at the monitoring section (compression positive): the change from the unloaded track with the bilateral contact, the whole pressure with the unilateral one" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="contact.liftedLength" valueReference="10" description="Length of base-subgrade interface outside the mud-pumping zone that is out of contact (always 0 with the bilateral contact)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="window.start" valueReference="11" description="Where the moving window starts on the line, window.enabled; 0 for a track computed as a whole. The monitoring outputs read 0 while the window does not hold monitor.x" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="monitor[1].rail.z" valueReference="20" description="Rail displacement at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 1 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="monitor[1].slab.z" valueReference="21" description="Slab top displacement at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 1 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="monitor[1].slab.a" valueReference="22" description="Slab top acceleration at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 1 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="monitor[1].base.z" valueReference="23" description="Concrete base top displacement at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 1 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="monitor[1].base.a" valueReference="24" description="Concrete base top acceleration at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 1 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="monitor[1].subgrade.z" valueReference="25" description="Displacement of the top of the upper subgrade bed at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 1 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="monitor[1].subgrade.v" valueReference="26" description="Velocity of the top of the upper subgrade bed at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 1 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="monitor[1].subgrade.a" valueReference="27" description="Acceleration of the top of the upper subgrade bed at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 1 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="monitor[1].contact.p" valueReference="28" description="Base-subgrade contact pressure at a monitoring section (compression positive): the change from the unloaded track with the bilateral contact, the whole pressure with the unilateral one of the line file: the file&apos;s monitor line 1 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="monitor[2].rail.z" valueReference="30" description="Rail displacement at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 2 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="monitor[2].slab.z" valueReference="31" description="Slab top displacement at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 2 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="monitor[2].slab.a" valueReference="32" description="Slab top acceleration at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 2 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="monitor[2].base.z" valueReference="33" description="Concrete base top displacement at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 2 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="monitor[2].base.a" valueReference="34" description="Concrete base top acceleration at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 2 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="monitor[2].subgrade.z" valueReference="35" description="Displacement of the top of the upper subgrade bed at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 2 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="monitor[2].subgrade.v" valueReference="36" description="Velocity of the top of the upper subgrade bed at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 2 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="monitor[2].subgrade.a" valueReference="37" description="Acceleration of the top of the upper subgrade bed at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 2 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="monitor[2].contact.p" valueReference="38" description="Base-subgrade contact pressure at a monitoring section (compression positive): the change from the unloaded track with the bilateral contact, the whole pressure with the unilateral one of the line file: the file&apos;s monitor line 2 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="monitor[3].rail.z" valueReference="40" description="Rail displacement at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 3 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="monitor[3].slab.z" valueReference="41" description="Slab top displacement at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 3 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="monitor[3].slab.a" valueReference="42" description="Slab top acceleration at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 3 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="monitor[3].base.z" valueReference="43" description="Concrete base top displacement at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 3 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="monitor[3].base.a" valueReference="44" description="Concrete base top acceleration at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 3 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="monitor[3].subgrade.z" valueReference="45" description="Displacement of the top of the upper subgrade bed at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 3 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="monitor[3].subgrade.v" valueReference="46" description="Velocity of the top of the upper subgrade bed at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 3 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="monitor[3].subgrade.a" valueReference="47" description="Acceleration of the top of the upper subgrade bed at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 3 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="monitor[3].contact.p" valueReference="48" description="Base-subgrade contact pressure at a monitoring section (compression positive): the change from the unloaded track with the bilateral contact, the whole pressure with the unilateral one of the line file: the file&apos;s monitor line 3 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="monitor[4].rail.z" valueReference="50" description="Rail displacement at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 4 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="monitor[4].slab.z" valueReference="51" description="Slab top displacement at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 4 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="monitor[4].slab.a" valueReference="52" description="Slab top acceleration at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 4 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="monitor[4].base.z" valueReference="53" description="Concrete base top displacement at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 4 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="monitor[4].base.a" valueReference="54" description="Concrete base top acceleration at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 4 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="monitor[4].subgrade.z" valueReference="55" description="Displacement of the top of the upper subgrade bed at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 4 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="monitor[4].subgrade.v" valueReference="56" description="Velocity of the top of the upper subgrade bed at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 4 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="monitor[4].subgrade.a" valueReference="57" description="Acceleration of the top of the upper subgrade bed at a monitoring section (downward positive) of the line file: the file&apos;s monitor line 4 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s2"/>
    </ScalarVariable>
    <ScalarVariable name="monitor[4].contact.p" valueReference="58" description="Base-subgrade contact pressure at a monitoring section (compression positive): the change from the unloaded track with the bilateral contact, the whole pressure with the unilateral one of the line file: the file&apos;s monitor line 4 (0 without it, or while the window does not hold it)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="wheel[1].x" valueReference="100" description="Position of wheel 1 along the track" causality="input" variability="continuous">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel[1].F" valueReference="101" description="Wheel-rail force of wheel 1 on the rail (downward positive)" causality="input" variability="continuous">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel[1].z" valueReference="102" description="Rail displacement under wheel 1 (downward positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel[1].v" valueReference="103" description="Rail velocity at the position of wheel 1, taken at fixed x (downward positive; the rate the moving wheel sees adds speed times the rail slope)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheel[1].eta" valueReference="104" description="Vertical track irregularity under wheel 1 (downward positive): the random profile when irregularity.enabled, plus the weld dips of line.file; 0 without either" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel[2].x" valueReference="110" description="Position of wheel 2 along the track" causality="input" variability="continuous">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel[2].F" valueReference="111" description="Wheel-rail force of wheel 2 on the rail (downward positive)" causality="input" variability="continuous">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel[2].z" valueReference="112" description="Rail displacement under wheel 2 (downward positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel[2].v" valueReference="113" description="Rail velocity at the position of wheel 2, taken at fixed x (downward positive; the rate the moving wheel sees adds speed times the rail slope)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheel[2].eta" valueReference="114" description="Vertical track irregularity under wheel 2 (downward positive): the random profile when irregularity.enabled, plus the weld dips of line.file; 0 without either" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel[3].x" valueReference="120" description="Position of wheel 3 along the track" causality="input" variability="continuous">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel[3].F" valueReference="121" description="Wheel-rail force of wheel 3 on the rail (downward positive)" causality="input" variability="continuous">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel[3].z" valueReference="122" description="Rail displacement under wheel 3 (downward positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel[3].v" valueReference="123" description="Rail velocity at the position of wheel 3, taken at fixed x (downward positive; the rate the moving wheel sees adds speed times the rail slope)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheel[3].eta" valueReference="124" description="Vertical track irregularity under wheel 3 (downward positive): the random profile when irregularity.enabled, plus the weld dips of line.file; 0 without either" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel[4].x" valueReference="130" description="Position of wheel 4 along the track" causality="input" variability="continuous">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel[4].F" valueReference="131" description="Wheel-rail force of wheel 4 on the rail (downward positive)" causality="input" variability="continuous">
      <Real start="0" unit="N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel[4].z" valueReference="132" description="Rail displacement under wheel 4 (downward positive)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel[4].v" valueReference="133" description="Rail velocity at the position of wheel 4, taken at fixed x (downward positive; the rate the moving wheel sees adds speed times the rail slope)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s"/>
    </ScalarVariable>
    <ScalarVariable name="wheel[4].eta" valueReference="134" description="Vertical track irregularity under wheel 4 (downward positive): the random profile when irregularity.enabled, plus the weld dips of line.file; 0 without either" causality="output" variability="continuous" initial="calculated">
      <Real unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="wheel[1].compliance[1]" valueReference="500" description="Change of wheel[1].z at the end of the next step per newton of wheel[1].F held over that step, at the current wheel positions (the next step taken as long as the last one, solver.dt before the first)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel[1].compliance[2]" valueReference="501" description="Change of wheel[1].z at the end of the next step per newton of wheel[2].F held over that step, at the current wheel positions (the next step taken as long as the last one, solver.dt before the first)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel[1].compliance[3]" valueReference="502" description="Change of wheel[1].z at the end of the next step per newton of wheel[3].F held over that step, at the current wheel positions (the next step taken as long as the last one, solver.dt before the first)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel[1].compliance[4]" valueReference="503" description="Change of wheel[1].z at the end of the next step per newton of wheel[4].F held over that step, at the current wheel positions (the next step taken as long as the last one, solver.dt before the first)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel[2].compliance[1]" valueReference="510" description="Change of wheel[2].z at the end of the next step per newton of wheel[1].F held over that step, at the current wheel positions (the next step taken as long as the last one, solver.dt before the first)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel[2].compliance[2]" valueReference="511" description="Change of wheel[2].z at the end of the next step per newton of wheel[2].F held over that step, at the current wheel positions (the next step taken as long as the last one, solver.dt before the first)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel[2].compliance[3]" valueReference="512" description="Change of wheel[2].z at the end of the next step per newton of wheel[3].F held over that step, at the current wheel positions (the next step taken as long as the last one, solver.dt before the first)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel[2].compliance[4]" valueReference="513" description="Change of wheel[2].z at the end of the next step per newton of wheel[4].F held over that step, at the current wheel positions (the next step taken as long as the last one, solver.dt before the first)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel[3].compliance[1]" valueReference="520" description="Change of wheel[3].z at the end of the next step per newton of wheel[1].F held over that step, at the current wheel positions (the next step taken as long as the last one, solver.dt before the first)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel[3].compliance[2]" valueReference="521" description="Change of wheel[3].z at the end of the next step per newton of wheel[2].F held over that step, at the current wheel positions (the next step taken as long as the last one, solver.dt before the first)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel[3].compliance[3]" valueReference="522" description="Change of wheel[3].z at the end of the next step per newton of wheel[3].F held over that step, at the current wheel positions (the next step taken as long as the last one, solver.dt before the first)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel[3].compliance[4]" valueReference="523" description="Change of wheel[3].z at the end of the next step per newton of wheel[4].F held over that step, at the current wheel positions (the next step taken as long as the last one, solver.dt before the first)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel[4].compliance[1]" valueReference="530" description="Change of wheel[4].z at the end of the next step per newton of wheel[1].F held over that step, at the current wheel positions (the next step taken as long as the last one, solver.dt before the first)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel[4].compliance[2]" valueReference="531" description="Change of wheel[4].z at the end of the next step per newton of wheel[2].F held over that step, at the current wheel positions (the next step taken as long as the last one, solver.dt before the first)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel[4].compliance[3]" valueReference="532" description="Change of wheel[4].z at the end of the next step per newton of wheel[3].F held over that step, at the current wheel positions (the next step taken as long as the last one, solver.dt before the first)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="wheel[4].compliance[4]" valueReference="533" description="Change of wheel[4].z at the end of the next step per newton of wheel[4].F held over that step, at the current wheel positions (the next step taken as long as the last one, solver.dt before the first)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/N"/>
    </ScalarVariable>
    <ScalarVariable name="track.length" valueReference="1000" description="Length of the modelled track, at most 5000 m; with window.enabled, of the line, at most 1e6 m" causality="parameter" variability="fixed" initial="exact">
      <Real start="500" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="rail.E" valueReference="1001" description="Young&apos;s modulus of the rail" causality="parameter" variability="fixed" initial="exact">
      <Real start="205900000000" unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="rail.I" valueReference="1002" description="Second moment of area of the rail" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.00003217" unit="m4"/>
    </ScalarVariable>
    <ScalarVariable name="rail.mass" valueReference="1003" description="Mass of the rail per length" causality="parameter" variability="fixed" initial="exact">
      <Real start="60.64" unit="kg/m"/>
    </ScalarVariable>
    <ScalarVariable name="fastener.spacing" valueReference="1004" description="Distance between fasteners" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.63" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="fastener.k" valueReference="1005" description="Stiffness of one fastener (one rail)" causality="parameter" variability="fixed" initial="exact">
      <Real start="50000000" unit="N/m"/>
    </ScalarVariable>
    <ScalarVariable name="fastener.c" valueReference="1006" description="Damping of one fastener (one rail)" causality="parameter" variability="fixed" initial="exact">
      <Real start="70000" unit="N.s/m"/>
    </ScalarVariable>
    <ScalarVariable name="slab.length" valueReference="1007" description="Length of one track slab" causality="parameter" variability="fixed" initial="exact">
      <Real start="4.96" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="slab.gap" valueReference="1008" description="Gap between consecutive slabs" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.08" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="slab.thickness" valueReference="1009" description="Slab thickness" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.19" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="slab.width" valueReference="1010" description="Out-of-plane width of the slab carried by one rail" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="slab.E" valueReference="1011" description="Young&apos;s modulus of the slab" causality="parameter" variability="fixed" initial="exact">
      <Real start="36000000000" unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="slab.nu" valueReference="1012" description="Poisson&apos;s ratio of the slab" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.2" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="slab.density" valueReference="1013" description="Density of the slab" causality="parameter" variability="fixed" initial="exact">
      <Real start="2500" unit="kg/m3"/>
    </ScalarVariable>
    <ScalarVariable name="ca.k" valueReference="1014" description="Stiffness per area of the CA mortar" causality="parameter" variability="fixed" initial="exact">
      <Real start="300000000" unit="N/m3"/>
    </ScalarVariable>
    <ScalarVariable name="ca.c" valueReference="1015" description="Damping per area of the CA mortar" causality="parameter" variability="fixed" initial="exact">
      <Real start="34600" unit="N.s/m3"/>
    </ScalarVariable>
    <ScalarVariable name="ca.tangentialRatio" valueReference="1016" description="Tangential over normal stiffness of the CA mortar" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.01" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="base.thickness" valueReference="1017" description="Concrete base thickness" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.3" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base.width" valueReference="1018" description="Out-of-plane width of the base carried by one rail" causality="parameter" variability="fixed" initial="exact">
      <Real start="1" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="base.E" valueReference="1019" description="Young&apos;s modulus of the concrete base" causality="parameter" variability="fixed" initial="exact">
      <Real start="32500000000" unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="base.nu" valueReference="1020" description="Poisson&apos;s ratio of the concrete base" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.2" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="base.density" valueReference="1021" description="Density of the concrete base" causality="parameter" variability="fixed" initial="exact">
      <Real start="2500" unit="kg/m3"/>
    </ScalarVariable>
    <ScalarVariable name="contact.k" valueReference="1022" description="Stiffness per area of the base-subgrade contact" causality="parameter" variability="fixed" initial="exact">
      <Real start="20000000000" unit="N/m3"/>
    </ScalarVariable>
    <ScalarVariable name="contact.c" valueReference="1023" description="Damping per area of the base-subgrade contact" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="N.s/m3"/>
    </ScalarVariable>
    <ScalarVariable name="contact.tangentialRatio" valueReference="1024" description="Tangential over normal stiffness of the base-subgrade contact" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.01" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="mudPumping.start" valueReference="1025" description="Start of the mud-pumping zone along the track" causality="parameter" variability="fixed" initial="exact">
      <Real start="249.48" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="mudPumping.length" valueReference="1026" description="Length of the mud-pumping zone (0 = normal state)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="mudPumping.residual" valueReference="1027" description="Contact support left inside the zone (0 = total loss)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="subgrade.width" valueReference="1028" description="Out-of-plane width of the subgrade (plane strain)" causality="parameter" variability="fixed" initial="exact">
      <Real start="7" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="subgrade.upper.thickness" valueReference="1029" description="Thickness of the upper layer of the subgrade bed" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.4" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="subgrade.upper.E" valueReference="1030" description="Young&apos;s modulus of the upper layer of the subgrade bed" causality="parameter" variability="fixed" initial="exact">
      <Real start="200000000" unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="subgrade.upper.nu" valueReference="1031" description="Poisson&apos;s ratio of the upper layer of the subgrade bed" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.3" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="subgrade.upper.density" valueReference="1032" description="Density of the upper layer of the subgrade bed" causality="parameter" variability="fixed" initial="exact">
      <Real start="2140" unit="kg/m3"/>
    </ScalarVariable>
    <ScalarVariable name="subgrade.bottom.thickness" valueReference="1033" description="Thickness of the bottom layer of the subgrade bed" causality="parameter" variability="fixed" initial="exact">
      <Real start="2.3" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="subgrade.bottom.E" valueReference="1034" description="Young&apos;s modulus of the bottom layer of the subgrade bed" causality="parameter" variability="fixed" initial="exact">
      <Real start="150000000" unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="subgrade.bottom.nu" valueReference="1035" description="Poisson&apos;s ratio of the bottom layer of the subgrade bed" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.3" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="subgrade.bottom.density" valueReference="1036" description="Density of the bottom layer of the subgrade bed" causality="parameter" variability="fixed" initial="exact">
      <Real start="1900" unit="kg/m3"/>
    </ScalarVariable>
    <ScalarVariable name="subgrade.body.thickness" valueReference="1037" description="Thickness of the subgrade body" causality="parameter" variability="fixed" initial="exact">
      <Real start="3" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="subgrade.body.E" valueReference="1038" description="Young&apos;s modulus of the subgrade body" causality="parameter" variability="fixed" initial="exact">
      <Real start="100000000" unit="Pa"/>
    </ScalarVariable>
    <ScalarVariable name="subgrade.body.nu" valueReference="1039" description="Poisson&apos;s ratio of the subgrade body" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.35" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="subgrade.body.density" valueReference="1040" description="Density of the subgrade body" causality="parameter" variability="fixed" initial="exact">
      <Real start="1900" unit="kg/m3"/>
    </ScalarVariable>
    <ScalarVariable name="monitor.x" valueReference="1041" description="Position of the monitoring section along the track" causality="parameter" variability="fixed" initial="exact">
      <Real start="249.48" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="solver.dt" valueReference="1042" description="Internal time step (upper bound; a communication step is split into equal substeps)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0001" unit="s"/>
    </ScalarVariable>
    <ScalarVariable name="damping.ratio" valueReference="1043" description="Rayleigh damping ratio of slab, base and subgrade" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.02" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="damping.f1" valueReference="1044" description="Lower frequency at which the Rayleigh damping ratio holds" causality="parameter" variability="fixed" initial="exact">
      <Real start="5" unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="damping.f2" valueReference="1045" description="Upper frequency at which the Rayleigh damping ratio holds" causality="parameter" variability="fixed" initial="exact">
      <Real start="200" unit="Hz"/>
    </ScalarVariable>
    <ScalarVariable name="boundary.virtualDepth" valueReference="1046" description="Virtual depth t of the boundary springs E/t" causality="parameter" variability="fixed" initial="exact">
      <Real start="10" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="mesh.elementLength" valueReference="1047" description="Largest element length of slab, base and subgrade along the track" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.63" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="mesh.soilTopHeight" valueReference="1048" description="Height of the top row of subgrade elements" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.2" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="mesh.soilGrowth" valueReference="1049" description="Growth ratio of the subgrade element heights with depth" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.5" unit="1"/>
    </ScalarVariable>
    <ScalarVariable name="solver.displacementLimit" valueReference="1050" description="Largest displacement accepted as a result; beyond it the static solve or the step fails as unphysical" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.1" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="mudPumping.voidDepth" valueReference="1051" description="Depth of the void under the base inside the mud-pumping zone, unloaded; with contact.unilateral the removed support returns where the base sinks this deep" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.01" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="window.length" valueReference="1052" description="Least length of the moving window, rounded down to whole slab periods; the window grows where a mud-pumping zone near the wheels needs more, or to hold a monitoring section they pass with window.sectionMargin either side (with window.enabled)" causality="parameter" variability="fixed" initial="exact">
      <Real start="100.8" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="window.rearMargin" valueReference="1053" description="Track the moving window keeps behind the rearmost loaded wheel (with window.enabled)" causality="parameter" variability="fixed" initial="exact">
      <Real start="30" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="window.frontMargin" valueReference="1054" description="Track the moving window keeps ahead of the foremost loaded wheel; the window moves when a wheel comes closer to its end (with window.enabled)" causality="parameter" variability="fixed" initial="exact">
      <Real start="30" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="mesh.soilMaxHeight" valueReference="1055" description="Largest height of a subgrade element row: rows the growth ratio would make taller are this tall. The default caps none of the default rows, whose intact-track subgrade velocity is 6 % high against a mesh finer everywhere; 0.3 m brings every dynamic peak&apos;s part below 100 Hz within 1.1 % of it, at 2.5 times the cost per step" causality="parameter" variability="fixed" initial="exact">
      <Real start="100" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="window.sectionMargin" valueReference="1056" description="Track the moving window keeps either side of a monitoring section while the wheels pass it: from when the section comes within window.frontMargin of the end of the window the wheels alone would get until that window starts past it, so that no window end, and no transient a move starts there, comes nearer; 0 lets the window&apos;s ends follow the wheels alone (with window.enabled)" causality="parameter" variability="fixed" initial="exact">
      <Real start="60" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="boundary.absorbingLength" valueReference="1057" description="Length of the soil&apos;s absorbing layer at each end of the track (or of the moving window), 0 for none: mass-proportional damping rising as the square of the depth into it to boundary.absorbingDamping at the end, which damps the waves the end boundaries reflect. At most a quarter of track.length (of window.length), and at most window.rearMargin and window.frontMargin with window.enabled, so that no wheel enters it" causality="parameter" variability="fixed" initial="exact">
      <Real start="15" unit="m"/>
    </ScalarVariable>
    <ScalarVariable name="boundary.absorbingDamping" valueReference="1058" description="Mass-proportional damping coefficient of the absorbing layer at the track&apos;s very ends (see boundary.absorbingLength)" causality="parameter" variability="fixed" initial="exact">
      <Real start="200" unit="1/s"/>
    </ScalarVariable>
    <ScalarVariable name="mesh.railDivisions" valueReference="2000" description="Rail beam elements per continuum element along the track" causality="parameter" variability="fixed" initial="exact">
      <Integer start="2"/>
    </ScalarVariable>
    <ScalarVariable name="mesh.plateRows" valueReference="2001" description="Element rows through the thickness of the slab and of the base" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="irregularity.seed" valueReference="2002" description="Seed of the random track irregularity" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="irregularity.spectrum" valueReference="2003" description="Spectrum of the random track geometry (with irregularity.enabled): 0 Chinese ballastless track (TB/T 3352-2014), 1 German low interference, 2 German high interference, 3 to 8 US FRA classes 1 to 6" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="irregularity.roughness" valueReference="2004" description="Short-wave rail roughness added to the geometry, wavelengths 0.09 to 2.2 m (with irregularity.enabled): 0 none, 1 the EN ISO 3095:2013 limit, 2 the CNOSSOS-EU average network" causality="parameter" variability="fixed" initial="exact">
      <Integer start="0"/>
    </ScalarVariable>
    <ScalarVariable name="solver.maxSubsteps" valueReference="2005" description="Largest number of substeps in one communication step; a longer step is refused before it starts" causality="parameter" variability="fixed" initial="exact">
      <Integer start="100000"/>
    </ScalarVariable>
    <ScalarVariable name="boundary.bottomAbsorbing" valueReference="3000" description="Bottom boundary: false = fixed bedrock, true = spring-dashpot (Lysmer-Kuhlemeyer dashpots, springs E/t)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="irregularity.enabled" valueReference="3001" description="Apply the random vertical track irregularity (spectrum irregularity.spectrum, roughness irregularity.roughness)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="contact.unilateral" valueReference="3002" description="Base-subgrade contact in compression only, preloaded by the self-weight of rail, slabs and base (false = bilateral, the paper&apos;s model)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="window.enabled" valueReference="3003" description="Compute the track as a line on a window that follows the wheels (track.length is then the line&apos;s, up to 1e6 m), instead of as a whole" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="solver.explicitSoil" valueReference="3004" description="Integrate the subgrade&apos;s continuum elements explicitly, on a lumped mass, and the rest of the track implicitly: a step then solves only the track above the soil and the soil&apos;s top row. Elements not stable at solver.dt stay implicit; the lumped mass changes the dynamic peaks (docs/model.md)" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="line.file" valueReference="4000" description="Line file with more mud-pumping zones, support changes and lost CA mortar placed along the track (docs/line-file.md); a relative path is looked up in the FMU&apos;s resources, then the working directory; empty for none" causality="parameter" variability="fixed" initial="exact">
      <String start=""/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="1" dependencies=""/>
      <Unknown index="2" dependencies=""/>
      <Unknown index="3" dependencies=""/>
      <Unknown index="4" dependencies=""/>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies=""/>
      <Unknown index="7" dependencies=""/>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies=""/>
      <Unknown index="13" dependencies=""/>
      <Unknown index="14" dependencies=""/>
      <Unknown index="15" dependencies=""/>
      <Unknown index="16" dependencies=""/>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies=""/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
      <Unknown index="24" dependencies=""/>
      <Unknown index="25" dependencies=""/>
      <Unknown index="26" dependencies=""/>
      <Unknown index="27" dependencies=""/>
      <Unknown index="28" dependencies=""/>
      <Unknown index="29" dependencies=""/>
      <Unknown index="30" dependencies=""/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies=""/>
      <Unknown index="34" dependencies=""/>
      <Unknown index="35" dependencies=""/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies=""/>
      <Unknown index="38" dependencies=""/>
      <Unknown index="39" dependencies=""/>
      <Unknown index="40" dependencies=""/>
      <Unknown index="41" dependencies=""/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies=""/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies=""/>
      <Unknown index="52" dependencies=""/>
      <Unknown index="55" dependencies=""/>
      <Unknown index="56" dependencies=""/>
      <Unknown index="57" dependencies=""/>
      <Unknown index="60" dependencies=""/>
      <Unknown index="61" dependencies=""/>
      <Unknown index="62" dependencies=""/>
      <Unknown index="65" dependencies=""/>
      <Unknown index="66" dependencies=""/>
      <Unknown index="67" dependencies=""/>
      <Unknown index="68" dependencies=""/>
      <Unknown index="69" dependencies=""/>
      <Unknown index="70" dependencies=""/>
      <Unknown index="71" dependencies=""/>
      <Unknown index="72" dependencies=""/>
      <Unknown index="73" dependencies=""/>
      <Unknown index="74" dependencies=""/>
      <Unknown index="75" dependencies=""/>
      <Unknown index="76" dependencies=""/>
      <Unknown index="77" dependencies=""/>
      <Unknown index="78" dependencies=""/>
      <Unknown index="79" dependencies=""/>
      <Unknown index="80" dependencies=""/>
      <Unknown index="81" dependencies=""/>
      <Unknown index="82" dependencies=""/>
      <Unknown index="83" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="1"/>
      <Unknown index="2"/>
      <Unknown index="3"/>
      <Unknown index="4"/>
      <Unknown index="5"/>
      <Unknown index="6"/>
      <Unknown index="7"/>
      <Unknown index="8"/>
      <Unknown index="9"/>
      <Unknown index="10"/>
      <Unknown index="11"/>
      <Unknown index="12"/>
      <Unknown index="13"/>
      <Unknown index="14"/>
      <Unknown index="15"/>
      <Unknown index="16"/>
      <Unknown index="17"/>
      <Unknown index="18"/>
      <Unknown index="19"/>
      <Unknown index="20"/>
      <Unknown index="21"/>
      <Unknown index="22"/>
      <Unknown index="23"/>
      <Unknown index="24"/>
      <Unknown index="25"/>
      <Unknown index="26"/>
      <Unknown index="27"/>
      <Unknown index="28"/>
      <Unknown index="29"/>
      <Unknown index="30"/>
      <Unknown index="31"/>
      <Unknown index="32"/>
      <Unknown index="33"/>
      <Unknown index="34"/>
      <Unknown index="35"/>
      <Unknown index="36"/>
      <Unknown index="37"/>
      <Unknown index="38"/>
      <Unknown index="39"/>
      <Unknown index="40"/>
      <Unknown index="41"/>
      <Unknown index="42"/>
      <Unknown index="43"/>
      <Unknown index="44"/>
      <Unknown index="45"/>
      <Unknown index="46"/>
      <Unknown index="47"/>
      <Unknown index="50"/>
      <Unknown index="51"/>
      <Unknown index="52"/>
      <Unknown index="55"/>
      <Unknown index="56"/>
      <Unknown index="57"/>
      <Unknown index="60"/>
      <Unknown index="61"/>
      <Unknown index="62"/>
      <Unknown index="65"/>
      <Unknown index="66"/>
      <Unknown index="67"/>
      <Unknown index="68"/>
      <Unknown index="69"/>
      <Unknown index="70"/>
      <Unknown index="71"/>
      <Unknown index="72"/>
      <Unknown index="73"/>
      <Unknown index="74"/>
      <Unknown index="75"/>
      <Unknown index="76"/>
      <Unknown index="77"/>
      <Unknown index="78"/>
      <Unknown index="79"/>
      <Unknown index="80"/>
      <Unknown index="81"/>
      <Unknown index="82"/>
      <Unknown index="83"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
