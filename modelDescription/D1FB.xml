<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="D1FB proportional directional valve, E01H spool (C24)" guid="{08e43ee8-58f0-3eec-3006-d12674283037}" description="4/3 proportional directional valve setting the two setting chambers of the C24 (thesis 6.2): command -&gt; spool position with second-order dynamics, metering P-&gt;A, B-&gt;T / P-&gt;B, A-&gt;T through holes in the bushing, nominal flow per metering edge at 5 bar, E01H flow limit as a variable orifice; outputs the four metering areas for the machine&apos;s control_mode = valve. Sized for the C24-195." author="the axial-piston-fmu contributors" version="0.1.0" copyright="Copyright (c) 2026 the axial-piston-fmu contributors" license="MIT OR Apache-2.0" generationTool="axial-piston-fmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="D1FB" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1">
      <BaseUnit/>
      <DisplayUnit name="%" factor="100.0"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="m3/s">
      <BaseUnit m="3" s="-1"/>
      <DisplayUnit name="L/min" factor="60000.0"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="bar" factor="1e-5"/>
      <DisplayUnit name="MPa" factor="1e-6"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000.0"/>
    </Unit>
    <Unit name="m3/(s.Pa)">
      <BaseUnit kg="-1" m="4" s="1"/>
      <DisplayUnit name="(L/min)/bar" factor="6000000000.0"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
      <DisplayUnit name="mm2" factor="1000000.0"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="mm/s" factor="1000.0"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
      <DisplayUnit name="kW" factor="0.001"/>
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
  <DefaultExperiment startTime="0.0" stopTime="0.2" tolerance="1e-6" stepSize="0.0001"/>
  <ModelVariables>
    <!-- Index 1 -->
    <ScalarVariable name="command.type" valueReference="0" description="What the command input is: 1 = command signal to the onboard electronics (spool position loop, linear), 2 = solenoid current (open loop, deadband from the centring-spring preload)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="2" min="1" max="2"/>
    </ScalarVariable>
    <!-- Index 2 -->
    <ScalarVariable name="command.deadband" valueReference="1" description="Deadband of the solenoid-current type, fraction of the nominal command (unused by type 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.05" min="0.0" max="0.5"/>
    </ScalarVariable>
    <!-- Index 3 -->
    <ScalarVariable name="spool.f_n" valueReference="2" description="Natural frequency of the spool&apos;s response to its target position" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="30.0" min="1.0" max="1000.0"/>
    </ScalarVariable>
    <!-- Index 4 -->
    <ScalarVariable name="spool.zeta" valueReference="3" description="Damping ratio of the spool&apos;s response" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.8" min="0.05" max="5.0"/>
    </ScalarVariable>
    <!-- Index 5 -->
    <ScalarVariable name="spool.x_start" valueReference="4" description="Spool position at the start time, fraction of the stroke; outside -1..1: at rest at the target of the start command" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-2.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <!-- Index 6 -->
    <ScalarVariable name="flow.Q_nom" valueReference="5" description="Nominal flow of one fully open metering edge at flow.dp_nom" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/s" displayUnit="L/min" start="0.0003333333333333333" min="1e-6" max="0.1"/>
    </ScalarVariable>
    <!-- Index 7 -->
    <ScalarVariable name="flow.dp_nom" valueReference="6" description="Pressure drop per metering edge at which the nominal flow is rated" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="499999.99999999994" min="10000.0" max="10000000.0"/>
    </ScalarVariable>
    <!-- Index 8 -->
    <ScalarVariable name="metering.hole_shape" valueReference="7" description="Shape of the metering holes in the bushing: 1 = circular, 2 = square" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="1" max="2"/>
    </ScalarVariable>
    <!-- Index 9 -->
    <ScalarVariable name="metering.holes" valueReference="8" description="Number of metering holes per edge" causality="parameter" variability="fixed" initial="exact">
      <Integer start="2" min="1" max="16"/>
    </ScalarVariable>
    <!-- Index 10 -->
    <ScalarVariable name="metering.overlap" valueReference="9" description="Overlap of each metering edge at the centre position (0: zero lap, negative: underlap)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0" min="-0.002" max="0.005"/>
    </ScalarVariable>
    <!-- Index 11 -->
    <ScalarVariable name="flow_limit.dp_1" valueReference="10" description="Pressure drop across a metering edge, breakpoint 1 (increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="999999.9999999999" min="10000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 12 -->
    <ScalarVariable name="flow_limit.Q_1" valueReference="11" description="Largest flow through a metering edge at flow_limit.dp_1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/s" displayUnit="L/min" start="0.0005" min="1e-7" max="1.0"/>
    </ScalarVariable>
    <!-- Index 13 -->
    <ScalarVariable name="flow_limit.dp_2" valueReference="12" description="Pressure drop across a metering edge, breakpoint 2 (increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="2500000.0" min="10000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 14 -->
    <ScalarVariable name="flow_limit.Q_2" valueReference="13" description="Largest flow through a metering edge at flow_limit.dp_2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/s" displayUnit="L/min" start="0.0006666666666666666" min="1e-7" max="1.0"/>
    </ScalarVariable>
    <!-- Index 15 -->
    <ScalarVariable name="flow_limit.dp_3" valueReference="14" description="Pressure drop across a metering edge, breakpoint 3 (increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="5000000.0" min="10000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 16 -->
    <ScalarVariable name="flow_limit.Q_3" valueReference="15" description="Largest flow through a metering edge at flow_limit.dp_3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/s" displayUnit="L/min" start="0.00075" min="1e-7" max="1.0"/>
    </ScalarVariable>
    <!-- Index 17 -->
    <ScalarVariable name="flow_limit.dp_4" valueReference="16" description="Pressure drop across a metering edge, breakpoint 4 (increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="10000000.0" min="10000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 18 -->
    <ScalarVariable name="flow_limit.Q_4" valueReference="17" description="Largest flow through a metering edge at flow_limit.dp_4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/s" displayUnit="L/min" start="0.0007" min="1e-7" max="1.0"/>
    </ScalarVariable>
    <!-- Index 19 -->
    <ScalarVariable name="flow_limit.dp_5" valueReference="18" description="Pressure drop across a metering edge, breakpoint 5 (increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="20000000.0" min="10000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 20 -->
    <ScalarVariable name="flow_limit.Q_5" valueReference="19" description="Largest flow through a metering edge at flow_limit.dp_5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/s" displayUnit="L/min" start="0.0006" min="1e-7" max="1.0"/>
    </ScalarVariable>
    <!-- Index 21 -->
    <ScalarVariable name="flow_limit.dp_6" valueReference="20" description="Pressure drop across a metering edge, breakpoint 6 (increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="35000000.0" min="10000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 22 -->
    <ScalarVariable name="flow_limit.Q_6" valueReference="21" description="Largest flow through a metering edge at flow_limit.dp_6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/s" displayUnit="L/min" start="0.0005" min="1e-7" max="1.0"/>
    </ScalarVariable>
    <!-- Index 23 -->
    <ScalarVariable name="leak.conductance" valueReference="22" description="Laminar leakage conductance over each land" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/(s.Pa)" displayUnit="(L/min)/bar" start="2e-14" min="0.0" max="1e-9"/>
    </ScalarVariable>
    <!-- Index 24 -->
    <ScalarVariable name="fluid.Cd" valueReference="23" description="Discharge coefficient of the metering edges (the machine&apos;s chamber.Cd)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.7" min="0.1" max="1.0"/>
    </ScalarVariable>
    <!-- Index 25 -->
    <ScalarVariable name="fluid.rho" valueReference="24" description="Oil density (the machine&apos;s fluid.rho)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="870.0" min="500.0" max="1500.0"/>
    </ScalarVariable>
    <!-- Index 26 -->
    <ScalarVariable name="fluid.dp_transition" valueReference="25" description="Laminar-turbulent transition of the edges (the machine&apos;s chamber.dp_transition)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="20000.0" min="1.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- Index 27 -->
    <ScalarVariable name="metering.area_full" valueReference="26" description="Area of the holes of one edge, fully open: Q_nom (dp_nom^2 + dp_t^2)^(1/4) / (Cd sqrt(2/rho) dp_nom)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m2" displayUnit="mm2"/>
    </ScalarVariable>
    <!-- Index 28 -->
    <ScalarVariable name="metering.hole_size" valueReference="27" description="Hole diameter (circular) or side (square)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- Index 29 -->
    <ScalarVariable name="spool.stroke" valueReference="28" description="Spool travel at full command: overlap + hole size" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- Index 30 -->
    <ScalarVariable name="command.opening_threshold" valueReference="29" description="Command fraction from which an edge opens (overlap and deadband)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- Index 31 -->
    <ScalarVariable name="command" valueReference="30" description="Command, fraction of the nominal command (command.type 1: signal, 2: solenoid current); +1 opens P-&gt;A and B-&gt;T" causality="input" variability="continuous">
      <Real unit="1" start="0.0" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <!-- Index 32 -->
    <ScalarVariable name="p_P" valueReference="31" description="Supply pressure at port P (absolute)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="2999999.9999999995" min="-100000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 33 -->
    <ScalarVariable name="p_T" valueReference="32" description="Tank pressure at port T (absolute)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="99999.99999999999" min="-100000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 34 -->
    <ScalarVariable name="p_A" valueReference="33" description="Pressure at port A (absolute; the machine&apos;s chamber_A.pressure; below 0 taken as 0)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="99999.99999999999" min="-100000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 35 -->
    <ScalarVariable name="p_B" valueReference="34" description="Pressure at port B (absolute; the machine&apos;s chamber_B.pressure; below 0 taken as 0)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="99999.99999999999" min="-100000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 36 -->
    <ScalarVariable name="valve.area_PA" valueReference="35" description="Open area P-&gt;A (holes and flow limit in series, plus leakage); to the machine&apos;s valve.area_PA" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2" displayUnit="mm2"/>
    </ScalarVariable>
    <!-- Index 37 -->
    <ScalarVariable name="valve.area_AT" valueReference="36" description="Open area A-&gt;T; to the machine&apos;s valve.area_AT" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2" displayUnit="mm2"/>
    </ScalarVariable>
    <!-- Index 38 -->
    <ScalarVariable name="valve.area_PB" valueReference="37" description="Open area P-&gt;B; to the machine&apos;s valve.area_PB" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2" displayUnit="mm2"/>
    </ScalarVariable>
    <!-- Index 39 -->
    <ScalarVariable name="valve.area_BT" valueReference="38" description="Open area B-&gt;T; to the machine&apos;s valve.area_BT" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2" displayUnit="mm2"/>
    </ScalarVariable>
    <!-- Index 40 -->
    <ScalarVariable name="Q_A" valueReference="39" description="Flow out of port A at the input pressures (P-&gt;A minus A-&gt;T); the machine computes the same from the areas" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3/s" displayUnit="L/min"/>
    </ScalarVariable>
    <!-- Index 41 -->
    <ScalarVariable name="Q_B" valueReference="40" description="Flow out of port B at the input pressures (P-&gt;B minus B-&gt;T)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3/s" displayUnit="L/min"/>
    </ScalarVariable>
    <!-- Index 42 -->
    <ScalarVariable name="Q_P" valueReference="41" description="Flow into port P (P-&gt;A plus P-&gt;B)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3/s" displayUnit="L/min"/>
    </ScalarVariable>
    <!-- Index 43 -->
    <ScalarVariable name="Q_T" valueReference="42" description="Flow out of port T (A-&gt;T plus B-&gt;T)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3/s" displayUnit="L/min"/>
    </ScalarVariable>
    <!-- Index 44 -->
    <ScalarVariable name="spool.position" valueReference="43" description="Spool position from centre (positive: P-&gt;A, B-&gt;T open)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- Index 45 -->
    <ScalarVariable name="spool.velocity" valueReference="44" description="Spool velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- Index 46 -->
    <ScalarVariable name="spool.target" valueReference="45" description="Spool target position for the command" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- Index 47 -->
    <ScalarVariable name="power.loss" valueReference="46" description="Power dissipated at the four metering edges, sum of Q dp &gt;= 0 (when a machine owns the chambers it computes the same flows: count the loss once)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <!-- Index 48 -->
    <ScalarVariable name="fmu.input_range" valueReference="47" description="What an input set outside its declared min/max does: error (the call fails, fmi2Error) or clamp (the input takes the nearest bound, fmi2Warning, logged once per input until it is back in range); NaN is always an error" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="InputRangePolicy" start="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="36" dependencies="32 33 34 35"/>
      <Unknown index="37" dependencies="32 33 34 35"/>
      <Unknown index="38" dependencies="32 33 34 35"/>
      <Unknown index="39" dependencies="32 33 34 35"/>
      <Unknown index="40" dependencies="32 33 34 35"/>
      <Unknown index="41" dependencies="32 33 34 35"/>
      <Unknown index="42" dependencies="32 33 34 35"/>
      <Unknown index="43" dependencies="32 33 34 35"/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies=""/>
      <Unknown index="46" dependencies="31"/>
      <Unknown index="47" dependencies="32 33 34 35"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="27" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 48"/>
      <Unknown index="28" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 48"/>
      <Unknown index="29" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 48"/>
      <Unknown index="30" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 48"/>
      <Unknown index="36" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 31 32 33 34 35 48"/>
      <Unknown index="37" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 31 32 33 34 35 48"/>
      <Unknown index="38" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 31 32 33 34 35 48"/>
      <Unknown index="39" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 31 32 33 34 35 48"/>
      <Unknown index="40" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 31 32 33 34 35 48"/>
      <Unknown index="41" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 31 32 33 34 35 48"/>
      <Unknown index="42" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 31 32 33 34 35 48"/>
      <Unknown index="43" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 31 32 33 34 35 48"/>
      <Unknown index="44" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 31 48"/>
      <Unknown index="45" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 31 48"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 31 48"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 31 32 33 34 35 48"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
