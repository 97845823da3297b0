<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Signal source (time table)" guid="{15b0d869-b457-7066-e5fe-cdf75db38b88}" description="A stimulus with no inputs: its output y follows a table of up to 16 (time, value) points, interpolated linearly, with a step where two points share a time. The system studies ship their set-point and load steps in it, so an SSP master reproduces a study from the .ssp alone." author="the axial-piston-fmu contributors" version="0.1.0" copyright="Copyright (c) 2026 the axial-piston-fmu contributors" license="MIT OR Apache-2.0" generationTool="axial-piston-fmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="SignalSource" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000.0"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
      <DisplayUnit name="%" factor="100.0"/>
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
  <DefaultExperiment startTime="0.0" stopTime="1.0" tolerance="1e-6" stepSize="0.0001"/>
  <ModelVariables>
    <!-- Index 1 -->
    <ScalarVariable name="signal.n_points" valueReference="0" description="Number of table points in use (points beyond it are ignored)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="1" max="16"/>
    </ScalarVariable>
    <!-- Index 2 -->
    <ScalarVariable name="signal.t_1" valueReference="1" description="Time of table point 1 (not before the point before it; two points at one time are a step)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0" min="-1000000000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 3 -->
    <ScalarVariable name="signal.y_1" valueReference="2" description="Value of table point 1, in the unit of the input the output feeds (SI)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0" min="-1000000000000000.0" max="1000000000000000.0"/>
    </ScalarVariable>
    <!-- Index 4 -->
    <ScalarVariable name="signal.t_2" valueReference="3" description="Time of table point 2 (not before the point before it; two points at one time are a step)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0" min="-1000000000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 5 -->
    <ScalarVariable name="signal.y_2" valueReference="4" description="Value of table point 2, in the unit of the input the output feeds (SI)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0" min="-1000000000000000.0" max="1000000000000000.0"/>
    </ScalarVariable>
    <!-- Index 6 -->
    <ScalarVariable name="signal.t_3" valueReference="5" description="Time of table point 3 (not before the point before it; two points at one time are a step)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0" min="-1000000000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 7 -->
    <ScalarVariable name="signal.y_3" valueReference="6" description="Value of table point 3, in the unit of the input the output feeds (SI)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0" min="-1000000000000000.0" max="1000000000000000.0"/>
    </ScalarVariable>
    <!-- Index 8 -->
    <ScalarVariable name="signal.t_4" valueReference="7" description="Time of table point 4 (not before the point before it; two points at one time are a step)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0" min="-1000000000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 9 -->
    <ScalarVariable name="signal.y_4" valueReference="8" description="Value of table point 4, in the unit of the input the output feeds (SI)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0" min="-1000000000000000.0" max="1000000000000000.0"/>
    </ScalarVariable>
    <!-- Index 10 -->
    <ScalarVariable name="signal.t_5" valueReference="9" description="Time of table point 5 (not before the point before it; two points at one time are a step)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0" min="-1000000000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 11 -->
    <ScalarVariable name="signal.y_5" valueReference="10" description="Value of table point 5, in the unit of the input the output feeds (SI)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0" min="-1000000000000000.0" max="1000000000000000.0"/>
    </ScalarVariable>
    <!-- Index 12 -->
    <ScalarVariable name="signal.t_6" valueReference="11" description="Time of table point 6 (not before the point before it; two points at one time are a step)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0" min="-1000000000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 13 -->
    <ScalarVariable name="signal.y_6" valueReference="12" description="Value of table point 6, in the unit of the input the output feeds (SI)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0" min="-1000000000000000.0" max="1000000000000000.0"/>
    </ScalarVariable>
    <!-- Index 14 -->
    <ScalarVariable name="signal.t_7" valueReference="13" description="Time of table point 7 (not before the point before it; two points at one time are a step)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0" min="-1000000000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 15 -->
    <ScalarVariable name="signal.y_7" valueReference="14" description="Value of table point 7, in the unit of the input the output feeds (SI)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0" min="-1000000000000000.0" max="1000000000000000.0"/>
    </ScalarVariable>
    <!-- Index 16 -->
    <ScalarVariable name="signal.t_8" valueReference="15" description="Time of table point 8 (not before the point before it; two points at one time are a step)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0" min="-1000000000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 17 -->
    <ScalarVariable name="signal.y_8" valueReference="16" description="Value of table point 8, in the unit of the input the output feeds (SI)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0" min="-1000000000000000.0" max="1000000000000000.0"/>
    </ScalarVariable>
    <!-- Index 18 -->
    <ScalarVariable name="signal.t_9" valueReference="17" description="Time of table point 9 (not before the point before it; two points at one time are a step)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0" min="-1000000000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 19 -->
    <ScalarVariable name="signal.y_9" valueReference="18" description="Value of table point 9, in the unit of the input the output feeds (SI)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0" min="-1000000000000000.0" max="1000000000000000.0"/>
    </ScalarVariable>
    <!-- Index 20 -->
    <ScalarVariable name="signal.t_10" valueReference="19" description="Time of table point 10 (not before the point before it; two points at one time are a step)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0" min="-1000000000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 21 -->
    <ScalarVariable name="signal.y_10" valueReference="20" description="Value of table point 10, in the unit of the input the output feeds (SI)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0" min="-1000000000000000.0" max="1000000000000000.0"/>
    </ScalarVariable>
    <!-- Index 22 -->
    <ScalarVariable name="signal.t_11" valueReference="21" description="Time of table point 11 (not before the point before it; two points at one time are a step)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0" min="-1000000000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 23 -->
    <ScalarVariable name="signal.y_11" valueReference="22" description="Value of table point 11, in the unit of the input the output feeds (SI)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0" min="-1000000000000000.0" max="1000000000000000.0"/>
    </ScalarVariable>
    <!-- Index 24 -->
    <ScalarVariable name="signal.t_12" valueReference="23" description="Time of table point 12 (not before the point before it; two points at one time are a step)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0" min="-1000000000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 25 -->
    <ScalarVariable name="signal.y_12" valueReference="24" description="Value of table point 12, in the unit of the input the output feeds (SI)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0" min="-1000000000000000.0" max="1000000000000000.0"/>
    </ScalarVariable>
    <!-- Index 26 -->
    <ScalarVariable name="signal.t_13" valueReference="25" description="Time of table point 13 (not before the point before it; two points at one time are a step)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0" min="-1000000000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 27 -->
    <ScalarVariable name="signal.y_13" valueReference="26" description="Value of table point 13, in the unit of the input the output feeds (SI)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0" min="-1000000000000000.0" max="1000000000000000.0"/>
    </ScalarVariable>
    <!-- Index 28 -->
    <ScalarVariable name="signal.t_14" valueReference="27" description="Time of table point 14 (not before the point before it; two points at one time are a step)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0" min="-1000000000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 29 -->
    <ScalarVariable name="signal.y_14" valueReference="28" description="Value of table point 14, in the unit of the input the output feeds (SI)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0" min="-1000000000000000.0" max="1000000000000000.0"/>
    </ScalarVariable>
    <!-- Index 30 -->
    <ScalarVariable name="signal.t_15" valueReference="29" description="Time of table point 15 (not before the point before it; two points at one time are a step)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0" min="-1000000000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 31 -->
    <ScalarVariable name="signal.y_15" valueReference="30" description="Value of table point 15, in the unit of the input the output feeds (SI)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0" min="-1000000000000000.0" max="1000000000000000.0"/>
    </ScalarVariable>
    <!-- Index 32 -->
    <ScalarVariable name="signal.t_16" valueReference="31" description="Time of table point 16 (not before the point before it; two points at one time are a step)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0" min="-1000000000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 33 -->
    <ScalarVariable name="signal.y_16" valueReference="32" description="Value of table point 16, in the unit of the input the output feeds (SI)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0" min="-1000000000000000.0" max="1000000000000000.0"/>
    </ScalarVariable>
    <!-- Index 34 -->
    <ScalarVariable name="y" valueReference="33" description="Signal value at the communication point: the table interpolated linearly in time, held outside it; at a step (two points at one time t_s) the second value for t &gt;= t_s" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- Index 35 -->
    <ScalarVariable name="fmu.input_range" valueReference="34" description="What an input set outside its declared min/max does: error (the call fails, fmi2Error) or clamp (the input takes the nearest bound, fmi2Warning, logged once per input until it is back in range); NaN is always an error" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="InputRangePolicy" start="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="34" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="34" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 35"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
