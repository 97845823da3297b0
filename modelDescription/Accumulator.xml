<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Gas accumulator (polytropic)" guid="{4bf9fa03-c412-0479-7be7-8e85b87d72d0}" description="Bladder accumulator with a polytropic gas as a pressure node; two flow ports." author="the axial-piston-fmu contributors" version="0.1.0" copyright="Copyright (c) 2026 the axial-piston-fmu contributors" license="MIT OR Apache-2.0" generationTool="axial-piston-fmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="Accumulator" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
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
    <ScalarVariable name="accumulator.V0" valueReference="0" description="Gas volume at the precharge (nominal size)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" displayUnit="cm3" start="0.01" min="1e-7" max="1.0"/>
    </ScalarVariable>
    <!-- Index 2 -->
    <ScalarVariable name="accumulator.p0" valueReference="1" description="Gas precharge pressure (absolute)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="12999999.999999998" min="100000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 3 -->
    <ScalarVariable name="accumulator.n" valueReference="2" description="Polytropic exponent (1 isothermal, 1.4 adiabatic nitrogen)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.4" min="1.0" max="1.67"/>
    </ScalarVariable>
    <!-- Index 4 -->
    <ScalarVariable name="accumulator.V_port" valueReference="3" description="Oil volume of the port and connection" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" displayUnit="cm3" start="0.0002" min="1e-9" max="1.0"/>
    </ScalarVariable>
    <!-- Index 5 -->
    <ScalarVariable name="fluid.K_oil" valueReference="4" description="Bulk modulus of the oil without air (with the wall compliance folded in)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="1400000000.0" min="10000000.0" max="10000000000.0"/>
    </ScalarVariable>
    <!-- Index 6 -->
    <ScalarVariable name="fluid.air_ratio" valueReference="5" description="Volume of free (entrained) air per volume of oil at the reference pressure fluid.p_air_ref" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.001" min="0.0" max="0.2"/>
    </ScalarVariable>
    <!-- Index 7 -->
    <ScalarVariable name="fluid.p_air_ref" valueReference="6" description="Reference pressure of the free-air ratio (absolute)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="100000.0" min="10000.0" max="10000000.0"/>
    </ScalarVariable>
    <!-- Index 8 -->
    <ScalarVariable name="fluid.n_air" valueReference="7" description="Polytropic index of the free air (1 isothermal, 1.4 adiabatic)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.0" min="1.0" max="1.4"/>
    </ScalarVariable>
    <!-- Index 9 -->
    <ScalarVariable name="fluid.p_release" valueReference="8" description="Release (cavitation) pressure: below it the chamber holds a void at this pressure (absolute)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="10000.0" min="1.0" max="90000.0"/>
    </ScalarVariable>
    <!-- Index 10 -->
    <ScalarVariable name="fluid.rho" valueReference="9" description="Density of the oil (without air) at the reference pressure fluid.p_air_ref" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="870.0" min="500.0" max="1500.0"/>
    </ScalarVariable>
    <!-- Index 11 -->
    <ScalarVariable name="volume.p_start" valueReference="10" description="Oil pressure at the start time (absolute; below fluid.p_release starts filled at it)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="99999.99999999999" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 12 -->
    <ScalarVariable name="Q_in_1" valueReference="11" description="Flow into the accumulator at port 1 (0 if unused)" causality="input" variability="continuous">
      <Real unit="m3/s" displayUnit="L/min" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <!-- Index 13 -->
    <ScalarVariable name="Q_in_2" valueReference="12" description="Flow into the accumulator at port 2 (0 if unused)" causality="input" variability="continuous">
      <Real unit="m3/s" displayUnit="L/min" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <!-- Index 14 -->
    <ScalarVariable name="Q_out_1" valueReference="13" description="Flow out of the accumulator at outlet 1 (a neighbour&apos;s flow named positive into itself; 0 if unused)" causality="input" variability="continuous">
      <Real unit="m3/s" displayUnit="L/min" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <!-- Index 15 -->
    <ScalarVariable name="Q_out_2" valueReference="14" description="Flow out of the accumulator at outlet 2 (a neighbour&apos;s flow named positive into itself; 0 if unused)" causality="input" variability="continuous">
      <Real unit="m3/s" displayUnit="L/min" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <!-- Index 16 -->
    <ScalarVariable name="Q_out_3" valueReference="15" description="Flow out of the accumulator at outlet 3 (a neighbour&apos;s flow named positive into itself; 0 if unused)" causality="input" variability="continuous">
      <Real unit="m3/s" displayUnit="L/min" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <!-- Index 17 -->
    <ScalarVariable name="Q_out_4" valueReference="16" description="Flow out of the accumulator at outlet 4 (a neighbour&apos;s flow named positive into itself; 0 if unused)" causality="input" variability="continuous">
      <Real unit="m3/s" displayUnit="L/min" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <!-- Index 18 -->
    <ScalarVariable name="pressure" valueReference="17" description="Oil pressure (absolute)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <!-- Index 19 -->
    <ScalarVariable name="V_oil" valueReference="18" description="Oil volume in the accumulator" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3" displayUnit="cm3"/>
    </ScalarVariable>
    <!-- Index 20 -->
    <ScalarVariable name="energy.stored" valueReference="19" description="Energy in the gas (0 at the precharge) plus the compression energy of the oil and its air (0 at fluid.p_release)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- Index 21 -->
    <ScalarVariable name="power.in" valueReference="20" description="Hydraulic power into the accumulator, p (Q_in_1 + Q_in_2 - sum of Q_out_k)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <!-- Index 22 -->
    <ScalarVariable name="oil_mass" valueReference="21" description="Oil mass in the accumulator and its port, rho(p) (V_oil + V_port - void_volume): changes only by the flows" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- Index 23 -->
    <ScalarVariable name="void_volume" valueReference="22" description="Volume of the void in the port below fluid.p_release (0 while filled)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3" displayUnit="cm3"/>
    </ScalarVariable>
    <!-- Index 24 -->
    <ScalarVariable name="fmu.input_range" valueReference="23" description="What an input set outside its declared min/max does: error (the call fails, fmi2Error) or clamp (the input takes the nearest bound, fmi2Warning, logged once per input until it is back in range); NaN is always an error" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="InputRangePolicy" start="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="18" dependencies=""/>
      <Unknown index="19" dependencies=""/>
      <Unknown index="20" dependencies=""/>
      <Unknown index="21" dependencies="12 13 14 15 16 17"/>
      <Unknown index="22" dependencies=""/>
      <Unknown index="23" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="18" dependencies="1 2 3 4 5 6 7 8 9 10 11 24"/>
      <Unknown index="19" dependencies="1 2 3 4 5 6 7 8 9 10 11 24"/>
      <Unknown index="20" dependencies="1 2 3 4 5 6 7 8 9 10 11 24"/>
      <Unknown index="21" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 24"/>
      <Unknown index="22" dependencies="1 2 3 4 5 6 7 8 9 10 11 24"/>
      <Unknown index="23" dependencies="1 2 3 4 5 6 7 8 9 10 11 24"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
