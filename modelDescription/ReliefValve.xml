<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Pressure relief valve (direct acting)" guid="{ed7d3639-f3ab-2c93-2746-7a7cfb1f6001}" description="Direct-acting relief valve with poppet dynamics as a first-order lag; protects the PVplus 360 circuit." author="the axial-piston-fmu contributors" version="0.1.0" copyright="Copyright (c) 2026 the axial-piston-fmu contributors" license="MIT OR Apache-2.0" generationTool="axial-piston-fmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="ReliefValve" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="bar" factor="1e-5"/>
      <DisplayUnit name="MPa" factor="1e-6"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
      <DisplayUnit name="mm2" factor="1000000.0"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000.0"/>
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
  <DefaultExperiment startTime="0.0" stopTime="0.1" tolerance="1e-6" stepSize="0.0001"/>
  <ModelVariables>
    <!-- Index 1 -->
    <ScalarVariable name="relief.p_crack" valueReference="0" description="Cracking pressure difference (inlet over outlet)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="35000000.0" min="10000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 2 -->
    <ScalarVariable name="relief.dp_full" valueReference="1" description="Pressure rise above cracking to full opening (pressure override)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="1999999.9999999998" min="1000.0" max="100000000.0"/>
    </ScalarVariable>
    <!-- Index 3 -->
    <ScalarVariable name="relief.area_max" valueReference="2" description="Open area at full opening" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" displayUnit="mm2" start="8e-5" min="1e-9" max="0.1"/>
    </ScalarVariable>
    <!-- Index 4 -->
    <ScalarVariable name="relief.tau" valueReference="3" description="Time constant of the poppet opening" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.002" min="1e-5" max="1.0"/>
    </ScalarVariable>
    <!-- Index 5 -->
    <ScalarVariable name="relief.Cd" valueReference="4" description="Discharge coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.7" min="0.1" max="1.0"/>
    </ScalarVariable>
    <!-- Index 6 -->
    <ScalarVariable name="fluid.rho" valueReference="5" description="Oil density" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="870.0" min="500.0" max="1500.0"/>
    </ScalarVariable>
    <!-- Index 7 -->
    <ScalarVariable name="relief.dp_transition" valueReference="6" description="Laminar-turbulent transition of the orifice law" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="20000.0" min="1.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- Index 8 -->
    <ScalarVariable name="p_1" valueReference="7" description="Inlet pressure (absolute)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="100000.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 9 -->
    <ScalarVariable name="p_2" valueReference="8" description="Outlet (tank) pressure (absolute)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="100000.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 10 -->
    <ScalarVariable name="Q" valueReference="9" description="Flow from the inlet (port 1) to the outlet (port 2)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3/s" displayUnit="L/min"/>
    </ScalarVariable>
    <!-- Index 11 -->
    <ScalarVariable name="opening" valueReference="10" description="Poppet opening, 0 closed .. 1 fully open" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- Index 12 -->
    <ScalarVariable name="power.loss" valueReference="11" description="Power dissipated, Q (p_1 - p_2) &gt;= 0" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <!-- Index 13 -->
    <ScalarVariable name="fmu.input_range" valueReference="12" description="What an input set outside its declared min/max does: error (the call fails, fmi2Error) or clamp (the input takes the nearest bound, fmi2Warning, logged once per input until it is back in range); NaN is always an error" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="InputRangePolicy" start="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="10" dependencies="8 9"/>
      <Unknown index="11" dependencies=""/>
      <Unknown index="12" dependencies="8 9"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="10" dependencies="1 2 3 4 5 6 7 8 9 13"/>
      <Unknown index="11" dependencies="1 2 3 4 5 6 7 8 9 13"/>
      <Unknown index="12" dependencies="1 2 3 4 5 6 7 8 9 13"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
