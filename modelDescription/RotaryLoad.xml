<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="Flywheel load" guid="{b96c1044-e201-7873-9ed4-694f93d993b5}" description="Flywheel on a shaft with bearing friction and an external load torque (thesis appendix A: a pump-motor regenerating energy with a flywheel)." author="the axial-piston-fmu contributors" version="0.1.0" copyright="Copyright (c) 2026 the axial-piston-fmu contributors" license="MIT OR Apache-2.0" generationTool="axial-piston-fmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="RotaryLoad" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="kJ" factor="0.001"/>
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
    <ScalarVariable name="load.J" valueReference="0" description="Moment of inertia of the flywheel and shaft" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="5.0" min="1e-6" max="100000.0"/>
    </ScalarVariable>
    <!-- Index 2 -->
    <ScalarVariable name="load.friction_viscous" valueReference="1" description="Viscous friction coefficient of the bearings" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="0.05" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <!-- Index 3 -->
    <ScalarVariable name="load.friction_coulomb" valueReference="2" description="Coulomb friction torque of the bearings" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="2.0" min="0.0" max="100000.0"/>
    </ScalarVariable>
    <!-- Index 4 -->
    <ScalarVariable name="load.speed_smoothing" valueReference="3" description="Speed over which the Coulomb friction fades in around standstill" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" start="1.0" min="0.0001" max="100.0"/>
    </ScalarVariable>
    <!-- Index 5 -->
    <ScalarVariable name="load.speed_start" valueReference="4" description="Speed at the start time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" start="0.0" min="-10000.0" max="10000.0"/>
    </ScalarVariable>
    <!-- Index 6 -->
    <ScalarVariable name="torque_drive" valueReference="5" description="Torque applied to the flywheel by the driving shaft, positive in the direction of positive speed (the negated shaft_torque of a machine)" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <!-- Index 7 -->
    <ScalarVariable name="torque_load" valueReference="6" description="External load torque on the flywheel, positive opposing positive speed" causality="input" variability="continuous">
      <Real unit="N.m" start="0.0" min="-10000000.0" max="10000000.0"/>
    </ScalarVariable>
    <!-- Index 8 -->
    <ScalarVariable name="speed" valueReference="7" description="Shaft speed" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="rpm"/>
    </ScalarVariable>
    <!-- Index 9 -->
    <ScalarVariable name="energy.stored" valueReference="8" description="Kinetic energy J w^2 / 2" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- Index 10 -->
    <ScalarVariable name="power.loss" valueReference="9" description="Power dissipated by the bearing friction (&gt;= 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <!-- Index 11 -->
    <ScalarVariable name="power.in" valueReference="10" description="Power delivered by the driving shaft, torque_drive * w" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <!-- Index 12 -->
    <ScalarVariable name="power.load" valueReference="11" description="Power taken by the external load, torque_load * w" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <!-- Index 13 -->
    <ScalarVariable name="fmu.input_range" valueReference="12" description="What an input set outside its declared min/max does: error (the call fails, fmi2Error) or clamp (the input takes the nearest bound, fmi2Warning, logged once per input until it is back in range); NaN is always an error" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="InputRangePolicy" start="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="8" dependencies=""/>
      <Unknown index="9" dependencies=""/>
      <Unknown index="10" dependencies=""/>
      <Unknown index="11" dependencies="6"/>
      <Unknown index="12" dependencies="7"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="8" dependencies="1 2 3 4 5 13"/>
      <Unknown index="9" dependencies="1 2 3 4 5 13"/>
      <Unknown index="10" dependencies="1 2 3 4 5 13"/>
      <Unknown index="11" dependencies="1 2 3 4 5 6 13"/>
      <Unknown index="12" dependencies="1 2 3 4 5 7 13"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
