<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="MMC constant-pressure compensator (PVplus)" guid="{8a98123f-0442-32b1-6e5e-a5e67993a403}" description="Remote pressure compensator of the PVplus pumps (thesis 6.1): spool against a small spring, a second larger spring from the control position, differential pressure 15 bar; outputs the P-&gt;A and A-&gt;T metering areas for the machine&apos;s control_mode = valve. Sized for the PVplus 360." author="the axial-piston-fmu contributors" version="0.1.0" copyright="Copyright (c) 2026 the axial-piston-fmu contributors" license="MIT OR Apache-2.0" generationTool="axial-piston-fmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="MMC" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000.0"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
      <DisplayUnit name="g" factor="1000.0"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
      <DisplayUnit name="N.s/mm" factor="0.001"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
      <DisplayUnit name="N/mm" factor="0.001"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="bar" factor="1e-5"/>
      <DisplayUnit name="MPa" factor="1e-6"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
      <DisplayUnit name="mm2" factor="1000000.0"/>
    </Unit>
    <Unit name="m3/(s.Pa)">
      <BaseUnit kg="-1" m="4" s="1"/>
      <DisplayUnit name="(L/min)/bar" factor="6000000000.0"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
      <DisplayUnit name="%" factor="100.0"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="Pa.s">
      <BaseUnit kg="1" m="-1" s="-1"/>
      <DisplayUnit name="mPa.s" factor="1000.0"/>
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
  <DefaultExperiment startTime="0.0" stopTime="0.1" tolerance="1e-6" stepSize="0.0001"/>
  <ModelVariables>
    <!-- Index 1 -->
    <ScalarVariable name="spool.d" valueReference="0" description="Spool diameter (measuring face under system pressure)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.01" min="0.001" max="0.1"/>
    </ScalarVariable>
    <!-- Index 2 -->
    <ScalarVariable name="spool.mass" valueReference="1" description="Moving mass: spool plus a third of the spring masses" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0.025" min="0.0001" max="10.0"/>
    </ScalarVariable>
    <!-- Index 3 -->
    <ScalarVariable name="spool.damping" valueReference="2" description="Viscous damping of the spool beyond the shear in its clearance (spool.damping_shear) and its damping orifice (spool.damping_orifice)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="0.0" min="0.0" max="100000.0"/>
    </ScalarVariable>
    <!-- Index 4 -->
    <ScalarVariable name="spool.stroke" valueReference="3" description="Spool travel from the neutral stop to the far stop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0045" min="0.0001" max="0.05"/>
    </ScalarVariable>
    <!-- Index 5 -->
    <ScalarVariable name="spool.x_start" valueReference="4" description="Spool position at the start time, at most spool.stroke; negative: at rest in equilibrium with the start inputs" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.001" min="-0.001" max="0.05"/>
    </ScalarVariable>
    <!-- Index 6 -->
    <ScalarVariable name="spring1.k" valueReference="5" description="Rate of the small spring (acts over the whole travel)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" displayUnit="N/mm" start="30000.0" min="1.0" max="100000000.0"/>
    </ScalarVariable>
    <!-- Index 7 -->
    <ScalarVariable name="spring1.preload" valueReference="6" description="Force of the small spring at the neutral stop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="40.0" min="0.0" max="100000.0"/>
    </ScalarVariable>
    <!-- Index 8 -->
    <ScalarVariable name="spring2.k" valueReference="7" description="Rate of the larger spring, reached at the control position" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" displayUnit="N/mm" start="150000.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 9 -->
    <ScalarVariable name="control.dp" valueReference="8" description="Differential pressure across the spool at the control position (sets the control position)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="1499999.9999999998" min="100000.0" max="10000000.0"/>
    </ScalarVariable>
    <!-- Index 10 -->
    <ScalarVariable name="metering.w_PA" valueReference="9" description="Area gradient of the P-&gt;A edge (open area per spool travel)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.02" min="1e-5" max="1.0"/>
    </ScalarVariable>
    <!-- Index 11 -->
    <ScalarVariable name="metering.w_AT" valueReference="10" description="Area gradient of the A-&gt;T edge" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.02" min="1e-5" max="1.0"/>
    </ScalarVariable>
    <!-- Index 12 -->
    <ScalarVariable name="metering.overlap" valueReference="11" description="Overlap of each edge at the control position (negative: underlap, 0: zero lap)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="2e-5" min="-0.001" max="0.001"/>
    </ScalarVariable>
    <!-- Index 13 -->
    <ScalarVariable name="metering.area_max" valueReference="12" description="Largest open area of an edge (port bore)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" displayUnit="mm2" start="4e-5" min="1e-8" max="0.01"/>
    </ScalarVariable>
    <!-- Index 14 -->
    <ScalarVariable name="leak.conductance" valueReference="13" description="Laminar leakage conductance over each land (P-&gt;A and A-&gt;T), pi d c^3 / (12 mu L)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/(s.Pa)" displayUnit="(L/min)/bar" start="3.35e-14" min="0.0" max="1e-9"/>
    </ScalarVariable>
    <!-- Index 15 -->
    <ScalarVariable name="flow_force.jet_angle" valueReference="14" description="Jet angle of the steady flow force at the metering edges" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="1.2042771838760873" min="0.0" max="1.5707963267948966"/>
    </ScalarVariable>
    <!-- Index 16 -->
    <ScalarVariable name="flow_force.scale" valueReference="15" description="Scaling factor of the steady flow forces (0: off)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="1.0" min="0.0" max="3.0"/>
    </ScalarVariable>
    <!-- Index 17 -->
    <ScalarVariable name="fluid.Cd" valueReference="16" description="Discharge coefficient of the metering edges (the machine&apos;s chamber.Cd)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.7" min="0.1" max="1.0"/>
    </ScalarVariable>
    <!-- Index 18 -->
    <ScalarVariable name="fluid.rho" valueReference="17" description="Oil density (the machine&apos;s fluid.rho)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="870.0" min="500.0" max="1500.0"/>
    </ScalarVariable>
    <!-- Index 19 -->
    <ScalarVariable name="fluid.dp_transition" valueReference="18" description="Laminar-turbulent transition of the edges (the machine&apos;s chamber.dp_transition)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="20000.0" min="1.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- Index 20 -->
    <ScalarVariable name="stop.stiffness" valueReference="19" description="Contact stiffness of the spool end stops" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" displayUnit="N/mm" start="100000000.0" min="10000.0" max="10000000000.0"/>
    </ScalarVariable>
    <!-- Index 21 -->
    <ScalarVariable name="stop.damping" valueReference="20" description="Contact damping of the spool end stops" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="3000.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- Index 22 -->
    <ScalarVariable name="spool.land_length" valueReference="21" description="Length of the spool lands sliding in the bore (the length of the sheared clearance)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.024" min="0.0" max="0.5"/>
    </ScalarVariable>
    <!-- Index 23 -->
    <ScalarVariable name="damping_orifice.d" valueReference="22" description="Diameter of the damping bore through which the spring chamber exchanges the oil the spool displaces with the pilot line (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0012" min="0.0" max="0.005"/>
    </ScalarVariable>
    <!-- Index 24 -->
    <ScalarVariable name="damping_orifice.length" valueReference="23" description="Length of the damping bore (laminar: Hagen-Poiseuille)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.005" min="0.0001" max="0.05"/>
    </ScalarVariable>
    <!-- Index 25 -->
    <ScalarVariable name="spool.clearance" valueReference="24" description="Radial clearance between the lands and the bore" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="8e-6" min="1e-7" max="0.001"/>
    </ScalarVariable>
    <!-- Index 26 -->
    <ScalarVariable name="flow_force.damping_length_PA" valueReference="25" description="Damping length of the transient flow force of the P-&gt;A edge: the axial length of the oil column in the spool annulus between the edge and the port it flows to; negative where the oil enters the annulus through the edge (the force then feeds the spool motion), positive where it flows towards the edge (it damps); 0: off" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.008" min="-0.1" max="0.1"/>
    </ScalarVariable>
    <!-- Index 27 -->
    <ScalarVariable name="flow_force.damping_length_AT" valueReference="26" description="Damping length of the transient flow force of the A-&gt;T edge (as flow_force.damping_length_PA; the oil leaving the annulus through the edge: positive, it damps)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.003" min="-0.1" max="0.1"/>
    </ScalarVariable>
    <!-- Index 28 -->
    <ScalarVariable name="fluid.mu" valueReference="27" description="Dynamic viscosity of the oil in the spool clearance" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" start="0.04" min="0.0001" max="10.0"/>
    </ScalarVariable>
    <!-- Index 29 -->
    <ScalarVariable name="spool.area" valueReference="28" description="Measuring area A_s = pi d^2 / 4" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m2" displayUnit="mm2"/>
    </ScalarVariable>
    <!-- Index 30 -->
    <ScalarVariable name="spool.x_control" valueReference="29" description="Control position: travel to the second spring, x_c = (dp A_s - F1) / k1" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- Index 31 -->
    <ScalarVariable name="control.regulation_offset" valueReference="30" description="Static offset of the regulated pressure above p_ref at the opening point of P-&gt;A, (k1 + k2) u / A_s" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <!-- Index 32 -->
    <ScalarVariable name="control.p_band" valueReference="31" description="Pressure rise from the opening point of P-&gt;A to full spool travel, (k1 + k2)(stroke - x_c - u) / A_s" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <!-- Index 33 -->
    <ScalarVariable name="spool.damping_shear" valueReference="32" description="Viscous damping of the shear in the spool clearance, mu pi d L / h (fluid.mu, spool.d, spool.land_length, spool.clearance)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <!-- Index 34 -->
    <ScalarVariable name="spool.damping_orifice" valueReference="33" description="Viscous damping of the spring chamber&apos;s damping bore: the spool displaces A_s v through it, laminar, so A_s^2 128 mu l / (pi d^4) (damping_orifice.d, .length, fluid.mu)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <!-- Index 35 -->
    <ScalarVariable name="spool.damping_total" valueReference="34" description="Viscous damping of the spool: spool.damping_shear + spool.damping_orifice + spool.damping" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <!-- Index 36 -->
    <ScalarVariable name="p_sys" valueReference="35" description="System pressure at the pump outlet (absolute), on the measuring face and at port P" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="100000.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 37 -->
    <ScalarVariable name="p_ref" valueReference="36" description="Pressure setting (absolute): the system pressure at which the spool reaches the control position" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="20000000.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 38 -->
    <ScalarVariable name="p_tank" valueReference="37" description="Tank pressure at port T (absolute)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="100000.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 39 -->
    <ScalarVariable name="p_A" valueReference="38" description="Setting chamber pressure at port A (the machine&apos;s chamber_A.pressure), for the flow forces and the leakage; values below 0 (a machine&apos;s emptied chamber can report a few Pa below zero) are taken as 0" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="100000.0" min="-100000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 40 -->
    <ScalarVariable name="valve.area_PA" valueReference="39" description="Open area P-&gt;A into the setting chamber (metering plus leakage equivalent); to the machine&apos;s valve.area_PA" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2" displayUnit="mm2"/>
    </ScalarVariable>
    <!-- Index 41 -->
    <ScalarVariable name="valve.area_AT" valueReference="40" description="Open area A-&gt;T from the setting chamber (metering plus leakage equivalent); to the machine&apos;s valve.area_AT" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2" displayUnit="mm2"/>
    </ScalarVariable>
    <!-- Index 42 -->
    <ScalarVariable name="spool.position" valueReference="41" description="Spool travel from the neutral stop" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- Index 43 -->
    <ScalarVariable name="spool.velocity" valueReference="42" description="Spool velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- Index 44 -->
    <ScalarVariable name="spool.opening_PA" valueReference="43" description="Opening of the P-&gt;A edge (negative: A-&gt;T side, overlap subtracted)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- Index 45 -->
    <ScalarVariable name="p_spring" valueReference="44" description="Spring-chamber pressure, min(p_sys, max(p_ref - dp, p_tank))" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <!-- Index 46 -->
    <ScalarVariable name="force.hydraulic" valueReference="45" description="Pressure force on the spool, (p_sys - p_spring) A_s" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 47 -->
    <ScalarVariable name="force.spring" valueReference="46" description="Force of the two springs (negative: towards neutral)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 48 -->
    <ScalarVariable name="force.flow" valueReference="47" description="Steady flow force of the metering edges" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 49 -->
    <ScalarVariable name="power.loss" valueReference="48" description="Power dissipated by the spool damping and the stop contact" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <!-- Index 50 -->
    <ScalarVariable name="energy.stored" valueReference="49" description="Kinetic energy of the spool plus the energy of the springs and the stop contact" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- Index 51 -->
    <ScalarVariable name="power.hydraulic" valueReference="50" description="Power of the pressure and flow forces on the spool, (force.hydraulic + force.flow) v" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <!-- Index 52 -->
    <ScalarVariable name="force.flow_transient" valueReference="51" description="Transient flow force of the metering edges (part of force.flow), -rho L_d dQ/dt at the spool velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 53 -->
    <ScalarVariable name="fmu.input_range" valueReference="52" description="What an input set outside its declared min/max does: error (the call fails, fmi2Error) or clamp (the input takes the nearest bound, fmi2Warning, logged once per input until it is back in range); NaN is always an error" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="InputRangePolicy" start="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="40" dependencies="36 38 39"/>
      <Unknown index="41" dependencies="36 38 39"/>
      <Unknown index="42" dependencies=""/>
      <Unknown index="43" dependencies=""/>
      <Unknown index="44" dependencies=""/>
      <Unknown index="45" dependencies="36 37 38"/>
      <Unknown index="46" dependencies="36 37 38"/>
      <Unknown index="47" dependencies=""/>
      <Unknown index="48" dependencies="36 38 39"/>
      <Unknown index="49" dependencies=""/>
      <Unknown index="50" dependencies=""/>
      <Unknown index="51" dependencies="36 37 38 39"/>
      <Unknown index="52" dependencies="36 38 39"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="29" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 53"/>
      <Unknown index="30" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 53"/>
      <Unknown index="31" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 53"/>
      <Unknown index="32" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 53"/>
      <Unknown index="33" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 53"/>
      <Unknown index="34" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 53"/>
      <Unknown index="35" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 53"/>
      <Unknown index="40" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 36 37 38 39 53"/>
      <Unknown index="41" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 36 37 38 39 53"/>
      <Unknown index="42" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 36 37 38 39 53"/>
      <Unknown index="43" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 36 37 38 39 53"/>
      <Unknown index="44" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 36 37 38 39 53"/>
      <Unknown index="45" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 36 37 38 39 53"/>
      <Unknown index="46" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 36 37 38 39 53"/>
      <Unknown index="47" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 36 37 38 39 53"/>
      <Unknown index="48" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 36 37 38 39 53"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 36 37 38 39 53"/>
      <Unknown index="50" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 36 37 38 39 53"/>
      <Unknown index="51" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 36 37 38 39 53"/>
      <Unknown index="52" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 36 37 38 39 53"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
