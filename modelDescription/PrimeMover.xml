<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Prime mover (speed source)" guid="{acf0a5d4-b95b-9949-6cfc-86e0147a2cac}" description="Electric motor with a stiff speed control as a speed source; integrates the delivered shaft energy." author="the axial-piston-fmu contributors" version="0.1.0" copyright="Copyright (c) 2026 the axial-piston-fmu contributors" license="MIT OR Apache-2.0" generationTool="axial-piston-fmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="PrimeMover" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000.0"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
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
    <ScalarVariable name="drive.tau" valueReference="0" description="Time constant of the speed following the set speed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.05" min="1e-5" max="100.0"/>
    </ScalarVariable>
    <!-- Index 2 -->
    <ScalarVariable name="drive.speed_start" valueReference="1" description="Speed at the start time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" start="157.07963267948963" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <!-- Index 3 -->
    <ScalarVariable name="speed_set" valueReference="2" description="Set speed" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm" start="157.07963267948966" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <!-- Index 4 -->
    <ScalarVariable name="torque_load" valueReference="3" description="Torque the driven shaft demands (a machine&apos;s shaft_torque: the torque the shaft applies to the machine)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <!-- Index 5 -->
    <ScalarVariable name="speed" valueReference="4" description="Shaft speed (to the machine&apos;s shaft_speed)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- Index 6 -->
    <ScalarVariable name="power.shaft" valueReference="5" description="Mechanical power delivered to the driven shaft, torque_load * w" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <!-- Index 7 -->
    <ScalarVariable name="energy.delivered" valueReference="6" description="Mechanical energy delivered since the start time (integral of power.shaft)" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- Index 8 -->
    <ScalarVariable name="fmu.input_range" valueReference="7" description="What an input set outside its declared min/max does: error (the call fails, fmi2Error) or clamp (the input takes the nearest bound, fmi2Warning, logged once per input until it is back in range); NaN is always an error" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="InputRangePolicy" start="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="5" dependencies=""/>
      <Unknown index="6" dependencies="4"/>
      <Unknown index="7" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="5" dependencies="1 2 8"/>
      <Unknown index="6" dependencies="1 2 4 8"/>
      <Unknown index="7" dependencies="1 2 8"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
