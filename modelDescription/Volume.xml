<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Hydraulic volume (pressure node)" guid="{8a4607be-c4ec-63c6-6dbf-212571e1a1f0}" description="A line, hose or cavity as a pressure node of oil with free air (pressure-dependent effective bulk modulus) and a void below the release pressure; four flow ports. Sized as the outlet line of a PVplus 360." author="the axial-piston-fmu contributors" version="0.1.0" copyright="Copyright (c) 2026 the axial-piston-fmu contributors" license="MIT OR Apache-2.0" generationTool="axial-piston-fmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Volume" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="m3">
      <BaseUnit m="3"/>
      <DisplayUnit name="cm3" factor="1000000.0"/>
      <DisplayUnit name="L" factor="1000.0"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="bar" factor="1e-5"/>
      <DisplayUnit name="MPa" factor="1e-6"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
      <DisplayUnit name="%" factor="100.0"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="m3/s">
      <BaseUnit m="3" s="-1"/>
      <DisplayUnit name="L/min" factor="60000.0"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="kJ" factor="0.001"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
      <DisplayUnit name="kW" factor="0.001"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
      <DisplayUnit name="g" factor="1000.0"/>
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
    <ScalarVariable name="volume.V" valueReference="0" description="Volume of the node (line, hose, cavity)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" displayUnit="cm3" start="0.01" min="1e-9" max="10.0"/>
    </ScalarVariable>
    <!-- Index 2 -->
    <ScalarVariable name="fluid.K_oil" valueReference="1" description="Bulk modulus of the oil without air (with the wall compliance folded in)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="1400000000.0" min="10000000.0" max="10000000000.0"/>
    </ScalarVariable>
    <!-- Index 3 -->
    <ScalarVariable name="fluid.air_ratio" valueReference="2" description="Volume of free (entrained) air per volume of oil at the reference pressure fluid.p_air_ref" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.001" min="0.0" max="0.2"/>
    </ScalarVariable>
    <!-- Index 4 -->
    <ScalarVariable name="fluid.p_air_ref" valueReference="3" description="Reference pressure of the free-air ratio (absolute)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="100000.0" min="10000.0" max="10000000.0"/>
    </ScalarVariable>
    <!-- Index 5 -->
    <ScalarVariable name="fluid.n_air" valueReference="4" description="Polytropic index of the free air (1 isothermal, 1.4 adiabatic)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.0" min="1.0" max="1.4"/>
    </ScalarVariable>
    <!-- Index 6 -->
    <ScalarVariable name="fluid.p_release" valueReference="5" description="Release (cavitation) pressure: below it the chamber holds a void at this pressure (absolute)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="10000.0" min="1.0" max="90000.0"/>
    </ScalarVariable>
    <!-- Index 7 -->
    <ScalarVariable name="fluid.rho" valueReference="6" description="Density of the oil (without air) at the reference pressure fluid.p_air_ref" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="870.0" min="500.0" max="1500.0"/>
    </ScalarVariable>
    <!-- Index 8 -->
    <ScalarVariable name="volume.p_start" valueReference="7" description="Pressure at the start time (absolute; a value below fluid.p_release starts filled at it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="99999.99999999999" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 9 -->
    <ScalarVariable name="Q_in_1" valueReference="8" description="Flow into the volume at port 1 (0 if unused)" causality="input" variability="continuous">
      <Real unit="m3/s" displayUnit="L/min" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <!-- Index 10 -->
    <ScalarVariable name="Q_in_2" valueReference="9" description="Flow into the volume at port 2 (0 if unused)" causality="input" variability="continuous">
      <Real unit="m3/s" displayUnit="L/min" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <!-- Index 11 -->
    <ScalarVariable name="Q_in_3" valueReference="10" description="Flow into the volume at port 3 (0 if unused)" causality="input" variability="continuous">
      <Real unit="m3/s" displayUnit="L/min" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <!-- Index 12 -->
    <ScalarVariable name="Q_in_4" valueReference="11" description="Flow into the volume at port 4 (0 if unused)" causality="input" variability="continuous">
      <Real unit="m3/s" displayUnit="L/min" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <!-- Index 13 -->
    <ScalarVariable name="Q_out_1" valueReference="12" description="Flow out of the volume at outlet 1 (0 if unused)" causality="input" variability="continuous">
      <Real unit="m3/s" displayUnit="L/min" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <!-- Index 14 -->
    <ScalarVariable name="Q_out_2" valueReference="13" description="Flow out of the volume at outlet 2 (0 if unused)" causality="input" variability="continuous">
      <Real unit="m3/s" displayUnit="L/min" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <!-- Index 15 -->
    <ScalarVariable name="Q_out_3" valueReference="14" description="Flow out of the volume at outlet 3 (0 if unused)" causality="input" variability="continuous">
      <Real unit="m3/s" displayUnit="L/min" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <!-- Index 16 -->
    <ScalarVariable name="Q_out_4" valueReference="15" description="Flow out of the volume at outlet 4 (0 if unused)" causality="input" variability="continuous">
      <Real unit="m3/s" displayUnit="L/min" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <!-- Index 17 -->
    <ScalarVariable name="pressure" valueReference="16" description="Pressure of the node (absolute)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <!-- Index 18 -->
    <ScalarVariable name="energy.stored" valueReference="17" description="Compression energy stored in the oil and its free air (0 at fluid.p_release without a void)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- Index 19 -->
    <ScalarVariable name="bulk_modulus_effective" valueReference="18" description="Effective bulk modulus at the current pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <!-- Index 20 -->
    <ScalarVariable name="Q_net" valueReference="19" description="Net flow into the volume: sum of Q_in_k minus sum of Q_out_k" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3/s" displayUnit="L/min"/>
    </ScalarVariable>
    <!-- Index 21 -->
    <ScalarVariable name="power.in" valueReference="20" description="Hydraulic power into the volume, p * Q_net (= d energy.stored / dt)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <!-- Index 22 -->
    <ScalarVariable name="oil_mass" valueReference="21" description="Oil mass in the node, rho(p) (V - void_volume): changes only by the flows" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- Index 23 -->
    <ScalarVariable name="void_volume" valueReference="22" description="Volume of the void below fluid.p_release (0 while filled)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3" displayUnit="cm3"/>
    </ScalarVariable>
    <!-- Index 24 -->
    <ScalarVariable name="fmu.input_range" valueReference="23" description="What an input set outside its declared min/max does: error (the call fails, fmi2Error) or clamp (the input takes the nearest bound, fmi2Warning, logged once per input until it is back in range); NaN is always an error" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="InputRangePolicy" start="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="17" dependencies=""/>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies="9 10 11 12 13 14 15 16"/>
      <Unknown index="21" dependencies="9 10 11 12 13 14 15 16"/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="17" dependencies="1 2 3 4 5 6 7 8 24"/>
      <Unknown index="18" dependencies="1 2 3 4 5 6 7 8 24"/>
      <Unknown index="19" dependencies="1 2 3 4 5 6 7 8 24"/>
      <Unknown index="20" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 24"/>
      <Unknown index="21" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 24"/>
      <Unknown index="22" dependencies="1 2 3 4 5 6 7 8 24"/>
      <Unknown index="23" dependencies="1 2 3 4 5 6 7 8 24"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
