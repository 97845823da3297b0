<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="HP hydraulic proportional displacement control (V14)" guid="{190ac8e6-5781-2911-8684-8a0944e7009e}" description="Hydraulic proportional control of the V12/V14 motors (thesis 6.3): pilot pressure at X5 on a servo spool against a feedback spring moved by the setting piston; full displacement up to the threshold pilot pressure, then displacement falling proportionally over the modulating range. Outputs the P-&gt;A and A-&gt;T metering areas for the machine&apos;s control_mode = valve. Sized for the V14-110." author="the axial-piston-fmu contributors" version="0.1.0" copyright="Copyright (c) 2026 the axial-piston-fmu contributors" license="MIT OR Apache-2.0" generationTool="axial-piston-fmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="HP" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="bar" factor="1e-5"/>
      <DisplayUnit name="MPa" factor="1e-6"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000.0"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
      <DisplayUnit name="%" factor="100.0"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
      <DisplayUnit name="g" factor="1000.0"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
      <DisplayUnit name="N.s/mm" factor="0.001"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
      <DisplayUnit name="mm2" factor="1000000.0"/>
    </Unit>
    <Unit name="m3/(s.Pa)">
      <BaseUnit kg="-1" m="4" s="1"/>
      <DisplayUnit name="(L/min)/bar" factor="6000000000.0"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
      <DisplayUnit name="N/mm" factor="0.001"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="mm/s" factor="1000.0"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
      <DisplayUnit name="kW" factor="0.001"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="kJ" factor="0.001"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="InputRangePolicy" description="What an input set outside its declared min/max does">
      <Enumeration>
        <Item name="error" value="1" description="the set call fails with fmi2Error (the master&apos;s co-simulation stops)"/>
        <Item name="clamp" value="2" description="the input takes the nearest bound, with fmi2Warning and one log line per input until it is back in range"/>
      </Enumeration>
    </SimpleType>
  </TypeDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Physical events: end-stop contact and release, stick and slip, pump/motor mode changes, a chamber&apos;s void opening and closing"/>
    <Category name="logStatusWarning" description="Values outside the rated range that are simulated anyway"/>
    <Category name="logStatusError" description="Errors: illegal call sequence, bad arguments, failed steps"/>
    <Category name="logCalls" description="Every FMI function call (verbose)"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="0.5" tolerance="1e-6" stepSize="0.0001"/>
  <ModelVariables>
    <!-- Index 1 -->
    <ScalarVariable name="control.p_threshold" valueReference="0" description="Threshold pilot pressure (over case): below it the motor stays at maximum displacement" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="1499999.9999999998" min="100000.0" max="100000000.0"/>
    </ScalarVariable>
    <!-- Index 2 -->
    <ScalarVariable name="control.p_range" valueReference="1" description="Modulating pressure range: the pilot pressure rise over which the displacement falls from maximum to minimum" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="2500000.0" min="100000.0" max="100000000.0"/>
    </ScalarVariable>
    <!-- Index 3 -->
    <ScalarVariable name="pilot.d" valueReference="2" description="Diameter of the pilot piston under the X5 pressure" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.008" min="0.001" max="0.05"/>
    </ScalarVariable>
    <!-- Index 4 -->
    <ScalarVariable name="feedback.ratio" valueReference="3" description="Feedback lever ratio: spring travel per setting piston travel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.2" min="0.001" max="10.0"/>
    </ScalarVariable>
    <!-- Index 5 -->
    <ScalarVariable name="feedback.piston_stroke" valueReference="4" description="Setting piston travel from maximum to minimum displacement (the machine&apos;s setting_piston_A.stroke)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.053902" min="0.001" max="0.5"/>
    </ScalarVariable>
    <!-- Index 6 -->
    <ScalarVariable name="spool.mass" valueReference="5" description="Moving mass: spool, pilot piston and a third of the spring" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0.02" min="0.0001" max="10.0"/>
    </ScalarVariable>
    <!-- Index 7 -->
    <ScalarVariable name="spool.damping" valueReference="6" description="Viscous damping of the spool" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="30.0" min="0.0" max="100000.0"/>
    </ScalarVariable>
    <!-- Index 8 -->
    <ScalarVariable name="spool.stroke" valueReference="7" description="Spool travel from the metering null to either stop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.001" min="1e-5" max="0.02"/>
    </ScalarVariable>
    <!-- Index 9 -->
    <ScalarVariable name="spool.x_start" valueReference="8" description="Spool travel at the start time, must lie between -spool.stroke and spool.stroke; below -1 m: at rest in equilibrium with the start inputs" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="-2.0" min="-2.0" max="0.02"/>
    </ScalarVariable>
    <!-- Index 10 -->
    <ScalarVariable name="metering.w_PA" valueReference="9" description="Area gradient of the P-&gt;A edge" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.005" min="1e-5" max="1.0"/>
    </ScalarVariable>
    <!-- Index 11 -->
    <ScalarVariable name="metering.w_AT" valueReference="10" description="Area gradient of the A-&gt;T edge" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.005" min="1e-5" max="1.0"/>
    </ScalarVariable>
    <!-- Index 12 -->
    <ScalarVariable name="metering.overlap" valueReference="11" description="Overlap of each edge at the null (0: zero lap, negative: underlap)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="2e-5" min="-0.001" max="0.001"/>
    </ScalarVariable>
    <!-- Index 13 -->
    <ScalarVariable name="metering.area_max" valueReference="12" description="Largest open area of an edge" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" displayUnit="mm2" start="2e-6" min="1e-9" max="0.01"/>
    </ScalarVariable>
    <!-- Index 14 -->
    <ScalarVariable name="leak.conductance" valueReference="13" description="Laminar leakage conductance over each land" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/(s.Pa)" displayUnit="(L/min)/bar" start="1e-14" min="0.0" max="1e-9"/>
    </ScalarVariable>
    <!-- Index 15 -->
    <ScalarVariable name="fluid.Cd" valueReference="14" description="Discharge coefficient of the metering edges (the machine&apos;s chamber.Cd)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.7" min="0.1" max="1.0"/>
    </ScalarVariable>
    <!-- Index 16 -->
    <ScalarVariable name="fluid.rho" valueReference="15" description="Oil density (the machine&apos;s fluid.rho)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="870.0" min="500.0" max="1500.0"/>
    </ScalarVariable>
    <!-- Index 17 -->
    <ScalarVariable name="fluid.dp_transition" valueReference="16" description="Laminar-turbulent transition of the edges (the machine&apos;s chamber.dp_transition)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="20000.0" min="1.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- Index 18 -->
    <ScalarVariable name="stop.stiffness" valueReference="17" description="Contact stiffness of the spool end stops" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" displayUnit="N/mm" start="100000000.0" min="10000.0" max="10000000000.0"/>
    </ScalarVariable>
    <!-- Index 19 -->
    <ScalarVariable name="stop.damping" valueReference="18" description="Contact damping of the spool end stops" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="1000.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- Index 20 -->
    <ScalarVariable name="pilot.area" valueReference="19" description="Pilot piston area A_x = pi d^2 / 4" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m2" displayUnit="mm2"/>
    </ScalarVariable>
    <!-- Index 21 -->
    <ScalarVariable name="feedback.preload" valueReference="20" description="Feedback spring preload at null and max displacement, F_pre = p_th A_x" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 22 -->
    <ScalarVariable name="feedback.k" valueReference="21" description="Feedback spring rate, k_fb = dp_mod A_x / (r s_p)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N/m" displayUnit="N/mm"/>
    </ScalarVariable>
    <!-- Index 23 -->
    <ScalarVariable name="control.p_end" valueReference="22" description="Pilot pressure (over case) at which minimum displacement is reached, p_th + dp_mod" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <!-- Index 24 -->
    <ScalarVariable name="p_pilot" valueReference="23" description="Pilot pressure at port X5 (absolute)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="99999.99999999999" min="-100000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 25 -->
    <ScalarVariable name="p_supply" valueReference="24" description="Servo supply pressure at P (absolute; the motor&apos;s high pressure)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="20000000.0" min="-100000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 26 -->
    <ScalarVariable name="p_tank" valueReference="25" description="Case (tank) pressure at T, also behind the pilot piston (absolute)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="99999.99999999999" min="-100000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 27 -->
    <ScalarVariable name="p_A" valueReference="26" description="Setting chamber pressure (the machine&apos;s chamber_A.pressure), for the leakage; below 0 taken as 0" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="99999.99999999999" min="-100000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 28 -->
    <ScalarVariable name="x_piston" valueReference="27" description="Setting piston travel from its max-displacement position (the machine&apos;s setting_piston_A.position)" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" start="0.0" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <!-- Index 29 -->
    <ScalarVariable name="valve.area_PA" valueReference="28" description="Open area P-&gt;A into the destroking setting chamber (metering plus leakage equivalent); to the machine&apos;s valve.area_PA" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2" displayUnit="mm2"/>
    </ScalarVariable>
    <!-- Index 30 -->
    <ScalarVariable name="valve.area_AT" valueReference="29" description="Open area A-&gt;T from the setting chamber; to the machine&apos;s valve.area_AT" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2" displayUnit="mm2"/>
    </ScalarVariable>
    <!-- Index 31 -->
    <ScalarVariable name="spool.position" valueReference="30" description="Spool travel from the metering null (positive: P-&gt;A open)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- Index 32 -->
    <ScalarVariable name="spool.velocity" valueReference="31" description="Spool velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- Index 33 -->
    <ScalarVariable name="force.pilot" valueReference="32" description="Pilot force (p_pilot - p_tank) A_x" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 34 -->
    <ScalarVariable name="force.feedback" valueReference="33" description="Feedback spring force max(0, F_pre + k_fb (y + r x_piston))" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 35 -->
    <ScalarVariable name="control.piston_target" valueReference="34" description="Setting piston travel of the static characteristic at the pilot pressure, clamp((p_pilot - p_tank - p_th)/dp_mod, 0, 1) s_p" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- Index 36 -->
    <ScalarVariable name="power.loss" valueReference="35" description="Power dissipated by the spool damping and the stop contact" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <!-- Index 37 -->
    <ScalarVariable name="energy.stored" valueReference="36" description="Kinetic energy of the spool plus the energy of the feedback spring and the stop contact" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- Index 38 -->
    <ScalarVariable name="fmu.input_range" valueReference="37" description="What an input set outside its declared min/max does: error (the call fails, fmi2Error) or clamp (the input takes the nearest bound, fmi2Warning, logged once per input until it is back in range); NaN is always an error" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="InputRangePolicy" start="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="29" dependencies="25 26 27"/>
      <Unknown index="30" dependencies="25 26 27"/>
      <Unknown index="31" dependencies=""/>
      <Unknown index="32" dependencies=""/>
      <Unknown index="33" dependencies="24 26"/>
      <Unknown index="34" dependencies="28"/>
      <Unknown index="35" dependencies="24 26"/>
      <Unknown index="36" dependencies=""/>
      <Unknown index="37" dependencies="28"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="20" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 38"/>
      <Unknown index="21" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 38"/>
      <Unknown index="22" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 38"/>
      <Unknown index="23" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 38"/>
      <Unknown index="29" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 24 25 26 27 28 38"/>
      <Unknown index="30" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 24 25 26 27 28 38"/>
      <Unknown index="31" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 24 26 28 38"/>
      <Unknown index="32" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 24 26 28 38"/>
      <Unknown index="33" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 24 26 28 38"/>
      <Unknown index="34" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 24 26 28 38"/>
      <Unknown index="35" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 24 26 28 38"/>
      <Unknown index="36" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 24 26 28 38"/>
      <Unknown index="37" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 24 26 28 38"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
