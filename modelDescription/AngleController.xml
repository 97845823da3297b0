<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Swivel-angle controller (C24 + D1FB)" guid="{464fdf06-2718-bb97-22c4-493a98728f52}" description="PID swivel-angle controller with a clamped command and anti-windup, for a machine whose displacement valve takes a command (C24 + D1FB: the current alone only sets the rate of change of the angle). Tuned for the C24-195 with the D1FB." author="the axial-piston-fmu contributors" version="0.1.0" copyright="Copyright (c) 2026 the axial-piston-fmu contributors" license="MIT OR Apache-2.0" generationTool="axial-piston-fmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="AngleController" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="1/rad">
      <BaseUnit rad="-1"/>
      <DisplayUnit name="1/deg" factor="0.017453292519943295"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000.0"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
      <DisplayUnit name="%" factor="100.0"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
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
    <ScalarVariable name="control.kp" valueReference="0" description="Proportional gain: command (fraction of nominal) per rad of swivel-angle error" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/rad" start="8.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <!-- Index 2 -->
    <ScalarVariable name="control.ti" valueReference="1" description="Integral time (large: no integral action)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0.1" min="0.0001" max="1000000.0"/>
    </ScalarVariable>
    <!-- Index 3 -->
    <ScalarVariable name="control.td" valueReference="2" description="Derivative time (on the measured angle; 0: none)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <!-- Index 4 -->
    <ScalarVariable name="control.tf" valueReference="3" description="Time constant of the derivative&apos;s first-order filter" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.002" min="1e-5" max="1.0"/>
    </ScalarVariable>
    <!-- Index 5 -->
    <ScalarVariable name="command.max" valueReference="4" description="Largest command magnitude (fraction of nominal)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- Index 6 -->
    <ScalarVariable name="control.direction" valueReference="5" description="+1: a positive command increases the swivel angle; -1: it decreases it (valve and piston plumbing)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="-1" min="-1" max="1"/>
    </ScalarVariable>
    <!-- Index 7 -->
    <ScalarVariable name="control.integral_start" valueReference="6" description="Integral part of the command at the start time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <!-- Index 8 -->
    <ScalarVariable name="angle_set" valueReference="7" description="Swivel-angle set point" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.6981317007977318" min="-1.6" max="1.6"/>
    </ScalarVariable>
    <!-- Index 9 -->
    <ScalarVariable name="angle" valueReference="8" description="Measured swivel angle (the machine&apos;s swivel_angle)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.6981317007977318" min="-1.6" max="1.6"/>
    </ScalarVariable>
    <!-- Index 10 -->
    <ScalarVariable name="command" valueReference="9" description="Command to the valve (the D1FB&apos;s command), clamped to +-command.max" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- Index 11 -->
    <ScalarVariable name="error" valueReference="10" description="Swivel-angle error, angle_set - angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 12 -->
    <ScalarVariable name="command.unsaturated" valueReference="11" description="Command before the clamp (in the sense &apos;increase the angle&apos;)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- Index 13 -->
    <ScalarVariable name="command.integral" valueReference="12" description="Integral part of the command" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- Index 14 -->
    <ScalarVariable name="fmu.input_range" valueReference="13" description="What an input set outside its declared min/max does: error (the call fails, fmi2Error) or clamp (the input takes the nearest bound, fmi2Warning, logged once per input until it is back in range); NaN is always an error" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="InputRangePolicy" start="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="10" dependencies="8 9"/>
      <Unknown index="11" dependencies="8 9"/>
      <Unknown index="12" dependencies="8 9"/>
      <Unknown index="13" dependencies=""/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="10" dependencies="1 2 3 4 5 6 7 8 9 14"/>
      <Unknown index="11" dependencies="1 2 3 4 5 6 7 8 9 14"/>
      <Unknown index="12" dependencies="1 2 3 4 5 6 7 8 9 14"/>
      <Unknown index="13" dependencies="1 2 3 4 5 6 7 9 14"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
