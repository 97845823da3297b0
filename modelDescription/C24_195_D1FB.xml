<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="C24-195 with its D1FB valve and swivel-angle controller (one FMU)" guid="{e229f875-bb6e-d532-026f-4c52be84837a}" description="The C24-195 and its displacement control integrated in one solver: the D1FB proportional valve meters both setting chambers from the servo supply, and a PID swivel-angle controller drives the valve&apos;s command from the angle set point. Set the swivel-angle set point, the shaft speed, the port, case and servo-supply pressures. Both controllers are sized (tuned) for the C24-195 (their description files). The pulsation is &apos;mean&apos; (the over-centre swing in valve mode with the table is the open part of the setting-circuit issue); module.pulsation is a parameter." author="the axial-piston-fmu contributors" version="0.1.0" copyright="Copyright (c) 2026 the axial-piston-fmu contributors" license="MIT OR Apache-2.0" generationTool="axial-piston-fmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="C24_195_D1FB" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="bar" factor="1e-5"/>
      <DisplayUnit name="MPa" factor="1e-6"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="rpm" factor="9.549296585513721"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="N.m.s/rad">
      <BaseUnit kg="1" m="2" s="-1" rad="-1"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000.0"/>
    </Unit>
    <Unit name="kg">
      <BaseUnit kg="1"/>
      <DisplayUnit name="g" factor="1000.0"/>
    </Unit>
    <Unit name="m3">
      <BaseUnit m="3"/>
      <DisplayUnit name="cm3" factor="1000000.0"/>
      <DisplayUnit name="L" factor="1000.0"/>
    </Unit>
    <Unit name="m3/(s.Pa)">
      <BaseUnit kg="-1" m="4" s="1"/>
      <DisplayUnit name="(L/min)/bar" factor="6000000000.0"/>
    </Unit>
    <Unit name="1">
      <BaseUnit/>
      <DisplayUnit name="%" factor="100.0"/>
    </Unit>
    <Unit name="kg/m3">
      <BaseUnit kg="1" m="-3"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
      <DisplayUnit name="N.s/mm" factor="0.001"/>
    </Unit>
    <Unit name="m3/s">
      <BaseUnit m="3" s="-1"/>
      <DisplayUnit name="L/min" factor="60000.0"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="mm/s" factor="1000.0"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
      <DisplayUnit name="kW" factor="0.001"/>
    </Unit>
    <Unit name="1/rad">
      <BaseUnit rad="-1"/>
      <DisplayUnit name="1/deg" factor="0.017453292519943295"/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
      <DisplayUnit name="ms" factor="1000.0"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
    <Unit name="m2">
      <BaseUnit m="2"/>
      <DisplayUnit name="mm2" factor="1000000.0"/>
    </Unit>
  </UnitDefinitions>
  <TypeDefinitions>
    <SimpleType name="setting_piston_A_choice" description="Connection mechanism of setting piston A (fed by setting chamber A)">
      <Enumeration>
        <Item name="chain_link" value="1" description="chain link to a setting piston on a straight, possibly inclined axis (PVplus)"/>
        <Item name="p2_chain" value="2" description="chain link to an inclined setting piston with its end stop, exact geometry (P2)"/>
        <Item name="direct_piston" value="3" description="setting piston pushing directly on a face of the swash plate (VP1 upper)"/>
        <Item name="ball_joint" value="4" description="setting piston on ball joints in 3D, head tilting in a yoke bore (C24 piston A)"/>
        <Item name="pin_slider" value="5" description="setting piston on a straight axis driving the yoke through a pin (V14; V12 with thetas)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="setting_piston_B_choice" description="Connection mechanism of setting piston B">
      <Enumeration>
        <Item name="none" value="1" description="no second setting piston"/>
        <Item name="chain_link" value="2" description="chain link to a setting piston on a straight, possibly inclined axis"/>
        <Item name="p2_chain" value="3" description="chain link to an inclined setting piston with its end stop, exact geometry"/>
        <Item name="direct_piston" value="4" description="setting piston pushing directly on a face of the swash plate from below (VP1 lower)"/>
        <Item name="ball_joint" value="5" description="setting piston on ball joints in 3D on the other side of the yoke (C24 piston B)"/>
        <Item name="pin_slider" value="6" description="setting piston on a straight axis driving the yoke through a pin"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="setting_piston_B_pressure_choice" description="What pressurises setting piston B">
      <Enumeration>
        <Item name="chamber_B" value="1" description="setting piston B has its own setting chamber B (controller edges P-&gt;B, B-&gt;T)"/>
        <Item name="port_B" value="2" description="setting piston B is under system pressure (port B)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="servo_spring_choice" description="Connection mechanism of the servo spring">
      <Enumeration>
        <Item name="spring_pin" value="1" description="servo spring on a pin (PVplus)"/>
        <Item name="none" value="2" description="no servo spring (motors)"/>
        <Item name="inclined_spring" value="3" description="servo spring on an inclined axis, ball on a plate face (P2)"/>
        <Item name="double_spring" value="4" description="two parallel servo springs on a pin, k = k1 + k2 (VP1)"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="pumping_group_choice" description="Pumping group kinematics">
      <Enumeration>
        <Item name="inline" value="1" description="inline swash-plate pumping group, harmonic kinematics"/>
        <Item name="bent_axis" value="2" description="bent-axis pumping group: piston heads on elliptical paths, exact rigid-piston kinematics"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="control_mode_choice" description="How the setting chambers are driven">
      <Enumeration>
        <Item name="measured_pressure" value="1" description="setting chamber pressures are inputs (validation against rig data)"/>
        <Item name="valve" value="2" description="metering-edge areas are inputs; the machine owns the chamber pressures"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="pulsation_choice" description="Pressure-pulsation torque">
      <Enumeration>
        <Item name="off" value="1" description="no pressure-pulsation torque"/>
        <Item name="mean" value="2" description="period mean of the pulsation table only (long duty cycles)"/>
        <Item name="table" value="3" description="full pulsation table at the current shaft angle"/>
        <Item name="pistons" value="4" description="every displacement chamber resolved (one pressure state per piston, valve-plate openings): port flow, shaft torque and swivel moment with their ripple"/>
      </Enumeration>
    </SimpleType>
    <SimpleType name="bias_pressure_choice" description="What pressurises the bias faces of the setting pistons">
      <Enumeration>
        <Item name="port_B" value="1" description="the bias faces (and a setting piston under system pressure) take port B&apos;s pressure"/>
        <Item name="higher_port" value="2" description="a shuttle valve gives the bias faces the higher of the two port pressures, smoothly selected (motors fed at either port keep their stroke-back force)"/>
      </Enumeration>
    </SimpleType>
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
  <DefaultExperiment startTime="0.0" stopTime="1.0" tolerance="1e-6" stepSize="0.001"/>
  <ModelVariables>
    <!-- Index 1 -->
    <ScalarVariable name="angle_set" valueReference="0" description="Swivel-angle set point (the displacement command; negative: over centre)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="deg" start="0.6981317007977318" min="-1.6" max="1.6"/>
    </ScalarVariable>
    <!-- Index 2 -->
    <ScalarVariable name="p_A" valueReference="1" description="Pressure at port A (absolute)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="20000000.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 3 -->
    <ScalarVariable name="p_B" valueReference="2" description="Pressure at port B (absolute)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="500000.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 4 -->
    <ScalarVariable name="p_case" valueReference="3" description="Case drain pressure (absolute): also the valve&apos;s tank port T" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="100000.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 5 -->
    <ScalarVariable name="p_servo" valueReference="4" description="Servo supply pressure at the valve&apos;s port P (absolute)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="20000000.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 6 -->
    <ScalarVariable name="shaft_speed" valueReference="5" description="Shaft speed" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm" start="157.07963267948966" min="-2000.0" max="2000.0"/>
    </ScalarVariable>
    <!-- Index 7 -->
    <ScalarVariable name="c24.module.setting_piston_A" valueReference="6" description="Connection mechanism of setting piston A (fed by setting chamber A) (module choice)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="setting_piston_A_choice" start="4"/>
    </ScalarVariable>
    <!-- Index 8 -->
    <ScalarVariable name="c24.module.setting_piston_B" valueReference="7" description="Connection mechanism of setting piston B (module choice)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="setting_piston_B_choice" start="5"/>
    </ScalarVariable>
    <!-- Index 9 -->
    <ScalarVariable name="c24.module.setting_piston_B_pressure" valueReference="8" description="What pressurises setting piston B (module choice)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="setting_piston_B_pressure_choice" start="1"/>
    </ScalarVariable>
    <!-- Index 10 -->
    <ScalarVariable name="c24.module.servo_spring" valueReference="9" description="Connection mechanism of the servo spring (module choice)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="servo_spring_choice" start="2"/>
    </ScalarVariable>
    <!-- Index 11 -->
    <ScalarVariable name="c24.module.pumping_group" valueReference="10" description="Pumping group kinematics (module choice)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="pumping_group_choice" start="2"/>
    </ScalarVariable>
    <!-- Index 12 -->
    <ScalarVariable name="c24.module.pulsation" valueReference="11" description="Pressure-pulsation torque (module choice)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="pulsation_choice" start="2"/>
    </ScalarVariable>
    <!-- Index 13 -->
    <ScalarVariable name="c24.module.bias_pressure" valueReference="12" description="What pressurises the bias faces of the setting pistons (module choice)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="bias_pressure_choice" start="1"/>
    </ScalarVariable>
    <!-- Index 14 -->
    <ScalarVariable name="c24.swivel.beta_max" valueReference="13" description="Maximum swivel angle (end stop)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.6981317007977318" min="-0.7853981633974483" max="0.7853981633974483"/>
    </ScalarVariable>
    <!-- Index 15 -->
    <ScalarVariable name="c24.swivel.beta_min" valueReference="14" description="Minimum swivel angle (end stop)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="-0.6981317007977318" min="-0.7853981633974483" max="0.7853981633974483"/>
    </ScalarVariable>
    <!-- Index 16 -->
    <ScalarVariable name="c24.swivel.beta_start" valueReference="15" description="Swivel angle at the start time; must lie between swivel.beta_min and swivel.beta_max (the end stops)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.6981317007977318" min="-0.7853981633974483" max="0.7853981633974483"/>
    </ScalarVariable>
    <!-- Index 17 -->
    <ScalarVariable name="c24.swivel.velocity_start" valueReference="16" description="Swivel velocity at the start time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <!-- Index 18 -->
    <ScalarVariable name="c24.swivel.J" valueReference="17" description="Inertia of the swash plate (or yoke) about the swivel axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.06" min="1e-7" max="10.0"/>
    </ScalarVariable>
    <!-- Index 19 -->
    <ScalarVariable name="c24.friction.viscous" valueReference="18" description="Viscous friction coefficient of the swivel bearing" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m.s/rad" start="1.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <!-- Index 20 -->
    <ScalarVariable name="c24.friction.coulomb" valueReference="19" description="Coulomb friction torque of the swivel bearing" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m" start="4.0" min="0.0" max="100000.0"/>
    </ScalarVariable>
    <!-- Index 21 -->
    <ScalarVariable name="c24.friction.stiction" valueReference="20" description="Stiction (breakaway) torque of the swivel bearing" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m" start="6.0" min="0.0" max="100000.0"/>
    </ScalarVariable>
    <!-- Index 22 -->
    <ScalarVariable name="c24.friction.stick_band" valueReference="21" description="Karnopp stick band: below this speed a decelerating swivel sticks" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.008726646259971648" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- Index 23 -->
    <ScalarVariable name="c24.setting_piston_A.l1" valueReference="22" description="Rod length from the housing ball joint centre to the piston head centre" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.09" min="0.001" max="1.0"/>
    </ScalarVariable>
    <!-- Index 24 -->
    <ScalarVariable name="c24.setting_piston_A.l3" valueReference="23" description="Horizontal distance from the swivel axis to the chamber axis at the ball height, at zero angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.06" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <!-- Index 25 -->
    <ScalarVariable name="c24.setting_piston_A.l4" valueReference="24" description="Horizontal (shaft-axis) distance from the swivel axis to the housing ball joint" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.07" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <!-- Index 26 -->
    <ScalarVariable name="c24.setting_piston_A.l5" valueReference="25" description="Vertical distance from the swivel axis to the housing ball joint" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <!-- Index 27 -->
    <ScalarVariable name="c24.setting_piston_A.l6" valueReference="26" description="Lateral distance from the swivel axis to the housing ball joint" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.08" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <!-- Index 28 -->
    <ScalarVariable name="c24.setting_piston_A.l6c" valueReference="27" description="Lateral distance from the swivel axis to the chamber axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.08" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <!-- Index 29 -->
    <ScalarVariable name="c24.setting_piston_A.a" valueReference="28" description="Vertical distance from the swivel axis to the closed end of the chamber at zero angle (yoke)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.15" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <!-- Index 30 -->
    <ScalarVariable name="c24.setting_piston_A.b" valueReference="29" description="Horizontal distance from the swivel axis to the closed end of the chamber at zero angle (yoke)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.06" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <!-- Index 31 -->
    <ScalarVariable name="c24.setting_piston_A.xmin" valueReference="30" description="Setting piston travel at its reference angle (most retracted)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <!-- Index 32 -->
    <ScalarVariable name="c24.setting_piston_A.mass" valueReference="31" description="Mass of the setting piston and its link (lumped on the piston)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0.45" min="0.0" max="100.0"/>
    </ScalarVariable>
    <!-- Index 33 -->
    <ScalarVariable name="c24.setting_piston_A.d_control" valueReference="32" description="Diameter of the piston face under its pressure (setting chamber or system pressure)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.032" min="0.001" max="0.5"/>
    </ScalarVariable>
    <!-- Index 34 -->
    <ScalarVariable name="c24.setting_piston_A.d_bias" valueReference="33" description="Diameter of an opposing face under system pressure (port B); 0: none" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0" min="0.0" max="0.5"/>
    </ScalarVariable>
    <!-- Index 35 -->
    <ScalarVariable name="c24.setting_piston_B.l1" valueReference="34" description="Rod length from the housing ball joint centre to the piston head centre" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.09" min="0.001" max="1.0"/>
    </ScalarVariable>
    <!-- Index 36 -->
    <ScalarVariable name="c24.setting_piston_B.l3" valueReference="35" description="Horizontal distance from the swivel axis to the chamber axis at the ball height, at zero angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.06" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <!-- Index 37 -->
    <ScalarVariable name="c24.setting_piston_B.l4" valueReference="36" description="Horizontal (shaft-axis) distance from the swivel axis to the housing ball joint" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.07" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <!-- Index 38 -->
    <ScalarVariable name="c24.setting_piston_B.l5" valueReference="37" description="Vertical distance from the swivel axis to the housing ball joint" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <!-- Index 39 -->
    <ScalarVariable name="c24.setting_piston_B.l6" valueReference="38" description="Lateral distance from the swivel axis to the housing ball joint" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.08" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <!-- Index 40 -->
    <ScalarVariable name="c24.setting_piston_B.l6c" valueReference="39" description="Lateral distance from the swivel axis to the chamber axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.08" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <!-- Index 41 -->
    <ScalarVariable name="c24.setting_piston_B.a" valueReference="40" description="Vertical distance from the swivel axis to the closed end of the chamber at zero angle (yoke)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.15" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <!-- Index 42 -->
    <ScalarVariable name="c24.setting_piston_B.b" valueReference="41" description="Horizontal distance from the swivel axis to the closed end of the chamber at zero angle (yoke)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.06" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <!-- Index 43 -->
    <ScalarVariable name="c24.setting_piston_B.xmin" valueReference="42" description="Setting piston travel at its reference angle (most retracted)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <!-- Index 44 -->
    <ScalarVariable name="c24.setting_piston_B.mass" valueReference="43" description="Mass of the setting piston and its link (lumped on the piston)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0.45" min="0.0" max="100.0"/>
    </ScalarVariable>
    <!-- Index 45 -->
    <ScalarVariable name="c24.setting_piston_B.d_control" valueReference="44" description="Diameter of the piston face under its pressure (setting chamber or system pressure)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.032" min="0.001" max="0.5"/>
    </ScalarVariable>
    <!-- Index 46 -->
    <ScalarVariable name="c24.chamber_A.dead_volume" valueReference="45" description="Setting chamber volume at zero piston travel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" displayUnit="cm3" start="3e-5" min="1e-8" max="0.01"/>
    </ScalarVariable>
    <!-- Index 47 -->
    <ScalarVariable name="c24.chamber_A.leak_conductance" valueReference="46" description="Laminar clearance leakage from the chamber to the case" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/(s.Pa)" displayUnit="(L/min)/bar" start="8.152e-14" min="0.0" max="1e-8"/>
    </ScalarVariable>
    <!-- Index 48 -->
    <ScalarVariable name="c24.chamber_A.lubrication_d" valueReference="47" description="Diameter of a lubrication orifice from the chamber to the case (sharp-edged, the metering edges&apos; Cd; 0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0" min="0.0" max="0.005"/>
    </ScalarVariable>
    <!-- Index 49 -->
    <ScalarVariable name="c24.chamber_A.p_start" valueReference="48" description="Chamber pressure at the start time (valve mode)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="99999.99999999999" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <!-- Index 50 -->
    <ScalarVariable name="c24.chamber_B.dead_volume" valueReference="49" description="Setting chamber volume at zero piston travel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" displayUnit="cm3" start="3e-5" min="1e-8" max="0.01"/>
    </ScalarVariable>
    <!-- Index 51 -->
    <ScalarVariable name="c24.chamber_B.leak_conductance" valueReference="50" description="Laminar clearance leakage from the chamber to the case" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/(s.Pa)" displayUnit="(L/min)/bar" start="5e-14" min="0.0" max="1e-8"/>
    </ScalarVariable>
    <!-- Index 52 -->
    <ScalarVariable name="c24.chamber_B.lubrication_d" valueReference="51" description="Diameter of a lubrication orifice from the chamber to the case (sharp-edged, the metering edges&apos; Cd; 0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0" min="0.0" max="0.005"/>
    </ScalarVariable>
    <!-- Index 53 -->
    <ScalarVariable name="c24.chamber_B.p_start" valueReference="52" description="Chamber pressure at the start time (valve mode)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="99999.99999999999" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <!-- Index 54 -->
    <ScalarVariable name="c24.fluid.K_oil" valueReference="53" description="Bulk modulus of the oil without air (with the wall compliance folded in)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="1599999999.9999998" min="10000000.0" max="10000000000.0"/>
    </ScalarVariable>
    <!-- Index 55 -->
    <ScalarVariable name="c24.fluid.air_ratio" valueReference="54" description="Volume of free (entrained) air per volume of oil at the reference pressure fluid.p_air_ref" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.001" min="0.0" max="0.2"/>
    </ScalarVariable>
    <!-- Index 56 -->
    <ScalarVariable name="c24.fluid.p_air_ref" valueReference="55" description="Reference pressure of the free-air ratio (absolute)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="100000.0" min="10000.0" max="10000000.0"/>
    </ScalarVariable>
    <!-- Index 57 -->
    <ScalarVariable name="c24.fluid.n_air" valueReference="56" description="Polytropic index of the free air (1 isothermal, 1.4 adiabatic)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.0" min="1.0" max="1.4"/>
    </ScalarVariable>
    <!-- Index 58 -->
    <ScalarVariable name="c24.fluid.p_release" valueReference="57" description="Release (cavitation) pressure: below it the chamber holds a void at this pressure (absolute)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="10000.0" min="1.0" max="90000.0"/>
    </ScalarVariable>
    <!-- Index 59 -->
    <ScalarVariable name="c24.fluid.rho" valueReference="58" description="Density of the oil (without air) at the reference pressure fluid.p_air_ref" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="870.0" min="500.0" max="1500.0"/>
    </ScalarVariable>
    <!-- Index 60 -->
    <ScalarVariable name="c24.chamber.Cd" valueReference="59" description="Discharge coefficient of the metering edges" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.7" min="0.1" max="1.0"/>
    </ScalarVariable>
    <!-- Index 61 -->
    <ScalarVariable name="c24.chamber.dp_transition" valueReference="60" description="Pressure drop of the laminar-turbulent transition of the metering edges" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="20000.0" min="1.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- Index 62 -->
    <ScalarVariable name="c24.pumping_group.z" valueReference="61" description="Number of pistons" causality="parameter" variability="fixed" initial="exact">
      <Integer start="9" min="1" max="15"/>
    </ScalarVariable>
    <!-- Index 63 -->
    <ScalarVariable name="c24.pumping_group.Rf" valueReference="62" description="Pitch radius of the piston ball joints in the drive flange" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.044336" min="0.001" max="0.5"/>
    </ScalarVariable>
    <!-- Index 64 -->
    <ScalarVariable name="c24.pumping_group.Rb" valueReference="63" description="Pitch radius of the piston bores in the cylinder barrel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.03915" min="0.001" max="0.5"/>
    </ScalarVariable>
    <!-- Index 65 -->
    <ScalarVariable name="c24.pumping_group.d_piston" valueReference="64" description="Piston diameter" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.022" min="0.001" max="0.2"/>
    </ScalarVariable>
    <!-- Index 66 -->
    <ScalarVariable name="c24.pumping_group.mp" valueReference="65" description="Mass of one piston" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0.14" min="0.0" max="10.0"/>
    </ScalarVariable>
    <!-- Index 67 -->
    <ScalarVariable name="c24.pumping_group.lp" valueReference="66" description="Piston length, ball centre to head centre" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.055" min="0.001" max="1.0"/>
    </ScalarVariable>
    <!-- Index 68 -->
    <ScalarVariable name="c24.pumping_group.cgheight" valueReference="67" description="Centre of gravity from the ball centre along the piston axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.03" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- Index 69 -->
    <ScalarVariable name="c24.machine.displacement_catalogue" valueReference="68" description="Catalogue maximum displacement per revolution" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" displayUnit="cm3" start="0.000195" min="1e-7" max="0.01"/>
    </ScalarVariable>
    <!-- Index 70 -->
    <ScalarVariable name="c24.machine.pressure_rated" valueReference="69" description="Rated (continuous) pressure; above it a warning is logged" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="35000000.0" min="100000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 71 -->
    <ScalarVariable name="c24.machine.speed_rated" valueReference="70" description="Rated maximum shaft speed; above it a warning is logged" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" start="261.79938779914943" min="1.0" max="2000.0"/>
    </ScalarVariable>
    <!-- Index 72 -->
    <ScalarVariable name="c24.machine.speed_min" valueReference="71" description="Rated minimum shaft speed (negative: reverse rotation is rated); below it a warning is logged" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" start="-261.79938779914943" min="-2000.0" max="2000.0"/>
    </ScalarVariable>
    <!-- Index 73 -->
    <ScalarVariable name="c24.losses.leak_internal" valueReference="72" description="Cross-port laminar leakage coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/(s.Pa)" displayUnit="(L/min)/bar" start="3.587e-12" min="0.0" max="1e-9"/>
    </ScalarVariable>
    <!-- Index 74 -->
    <ScalarVariable name="c24.losses.leak_external" valueReference="73" description="Leakage coefficient of each port to the case drain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/(s.Pa)" displayUnit="(L/min)/bar" start="1.793e-12" min="0.0" max="1e-9"/>
    </ScalarVariable>
    <!-- Index 75 -->
    <ScalarVariable name="c24.losses.compression_volume" valueReference="74" description="Dead volume compressed per revolution (compressibility flow loss)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" displayUnit="cm3" start="5.4170000000000005e-5" min="0.0" max="0.01"/>
    </ScalarVariable>
    <!-- Index 76 -->
    <ScalarVariable name="c24.losses.friction_viscous" valueReference="75" description="Viscous shaft friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="0.02708" min="0.0" max="100.0"/>
    </ScalarVariable>
    <!-- Index 77 -->
    <ScalarVariable name="c24.losses.friction_coulomb" valueReference="76" description="Constant Coulomb shaft friction torque" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="2.708" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <!-- Index 78 -->
    <ScalarVariable name="c24.losses.friction_pressure" valueReference="77" description="Pressure-dependent shaft friction: torque = value * Vmax * |pB - pA| / (2 pi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.01" min="0.0" max="0.5"/>
    </ScalarVariable>
    <!-- Index 79 -->
    <ScalarVariable name="c24.losses.speed_smoothing" valueReference="78" description="Speed scale of the shaft&apos;s standstill region: the dry friction fades in over it and its Stribeck rise towards the breakaway torque decays with it" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" start="1.0" min="0.001" max="100.0"/>
    </ScalarVariable>
    <!-- Index 80 -->
    <ScalarVariable name="c24.scale.setting_piston" valueReference="79" description="Scaling factor of the setting piston forces (tuning; the thesis allows +/-3 %)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="1.0" min="0.5" max="1.5"/>
    </ScalarVariable>
    <!-- Index 81 -->
    <ScalarVariable name="c24.scale.servo_spring" valueReference="80" description="Scaling factor of the servo spring force (tuning; the thesis allows +/-3 %)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="1.0" min="0.5" max="1.5"/>
    </ScalarVariable>
    <!-- Index 82 -->
    <ScalarVariable name="c24.scale.pumping_group" valueReference="81" description="Scaling factor of the pumping-group inertial torque (tuning; the thesis allows +/-3 %)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="1.0" min="0.5" max="1.5"/>
    </ScalarVariable>
    <!-- Index 83 -->
    <ScalarVariable name="c24.scale.pulsation" valueReference="82" description="Scaling factor of the pressure-pulsation torque (tuning; the thesis allows +/-3 %)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="1.0" min="0.5" max="1.5"/>
    </ScalarVariable>
    <!-- Index 84 -->
    <ScalarVariable name="c24.valve_plate.port_width" valueReference="83" description="Angular width of the cylinder port on the valve-plate face" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.4188790204786391" min="0.017453292519943295" max="1.0471975511965976"/>
    </ScalarVariable>
    <!-- Index 85 -->
    <ScalarVariable name="c24.valve_plate.land" valueReference="84" description="Angular width of the land between the kidneys at each dead centre (wider than the port: positive overlap)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.4886921905584123" min="0.017453292519943295" max="1.5707963267948966"/>
    </ScalarVariable>
    <!-- Index 86 -->
    <ScalarVariable name="c24.valve_plate.index" valueReference="85" description="Rotation of both kidneys in the direction of rotation (positive: pre-compression of a pump at positive speed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-0.3490658503988659" max="0.3490658503988659"/>
    </ScalarVariable>
    <!-- Index 87 -->
    <ScalarVariable name="c24.valve_plate.groove_length" valueReference="86" description="Angular length of the V relief groove ahead of each kidney&apos;s leading edge" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.13962634015954636" min="0.0" max="0.5235987755982988"/>
    </ScalarVariable>
    <!-- Index 88 -->
    <ScalarVariable name="c24.valve_plate.groove_area_ratio" valueReference="87" description="Flow area of a relief groove at the kidney edge over the piston area" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.005" min="0.0" max="0.5"/>
    </ScalarVariable>
    <!-- Index 89 -->
    <ScalarVariable name="c24.valve_plate.port_area_ratio" valueReference="88" description="Flow area of a fully open cylinder port over the piston area" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.4" min="0.01" max="2.0"/>
    </ScalarVariable>
    <!-- Index 90 -->
    <ScalarVariable name="c24.friction.stribeck_speed" valueReference="89" description="Stribeck speed: moving, the dry friction falls from stiction to Coulomb as exp(-(v/v_s)^2); 0: no Stribeck curve" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <!-- Index 91 -->
    <ScalarVariable name="c24.friction.bearing_radius" valueReference="90" description="Friction radius of the swivel bearing (the load-dependent friction torque is mu * radius * load)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.05" min="0.001" max="1.0"/>
    </ScalarVariable>
    <!-- Index 92 -->
    <ScalarVariable name="c24.friction.mu_coulomb" valueReference="91" description="Coulomb friction coefficient of the swivel bearing under its load (added to friction.coulomb)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="0.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- Index 93 -->
    <ScalarVariable name="c24.friction.mu_stiction" valueReference="92" description="Static friction coefficient of the swivel bearing under its load (added to friction.stiction)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="0.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- Index 94 -->
    <ScalarVariable name="c24.friction.bearing_span" valueReference="93" description="Distance between the two swivel bearings: the setting forces&apos; side moment Mx loads each with |Mx| / span" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.1" min="0.001" max="2.0"/>
    </ScalarVariable>
    <!-- Index 95 -->
    <ScalarVariable name="c24.setting_piston_A.seal_coulomb" valueReference="94" description="Coulomb force of the setting piston&apos;s seal and guide" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0.0" min="0.0" max="100000.0"/>
    </ScalarVariable>
    <!-- Index 96 -->
    <ScalarVariable name="c24.setting_piston_A.seal_stiction" valueReference="95" description="Stiction (breakaway) force of the setting piston&apos;s seal and guide" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0.0" min="0.0" max="100000.0"/>
    </ScalarVariable>
    <!-- Index 97 -->
    <ScalarVariable name="c24.setting_piston_A.seal_viscous" valueReference="96" description="Viscous friction coefficient of the setting piston&apos;s seal and guide" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="2200.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- Index 98 -->
    <ScalarVariable name="c24.setting_piston_A.seal_pressure" valueReference="97" description="Growth of the seal&apos;s Coulomb and stiction force per pascal it holds (piston pressure minus case)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0" min="0.0" max="0.001"/>
    </ScalarVariable>
    <!-- Index 99 -->
    <ScalarVariable name="c24.setting_piston_B.seal_coulomb" valueReference="98" description="Coulomb force of the setting piston&apos;s seal and guide" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0.0" min="0.0" max="100000.0"/>
    </ScalarVariable>
    <!-- Index 100 -->
    <ScalarVariable name="c24.setting_piston_B.seal_stiction" valueReference="99" description="Stiction (breakaway) force of the setting piston&apos;s seal and guide" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0.0" min="0.0" max="100000.0"/>
    </ScalarVariable>
    <!-- Index 101 -->
    <ScalarVariable name="c24.setting_piston_B.seal_viscous" valueReference="100" description="Viscous friction coefficient of the setting piston&apos;s seal and guide" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="2200.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- Index 102 -->
    <ScalarVariable name="c24.setting_piston_B.seal_pressure" valueReference="101" description="Growth of the seal&apos;s Coulomb and stiction force per pascal it holds (piston pressure minus case)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0" min="0.0" max="0.001"/>
    </ScalarVariable>
    <!-- Index 103 -->
    <ScalarVariable name="c24.losses.friction_breakaway" valueReference="102" description="Constant part of the shaft&apos;s breakaway (starting) friction torque T_b0; the breakaway torque is never below the Coulomb torque" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <!-- Index 104 -->
    <ScalarVariable name="c24.losses.friction_breakaway_pressure" valueReference="103" description="Pressure-dependent breakaway friction: T_b = max(T_c, friction_breakaway + value * Vmax * |pB - pA| / (2 pi))" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0" min="0.0" max="0.5"/>
    </ScalarVariable>
    <!-- Index 105 -->
    <ScalarVariable name="c24.pulsation.table" valueReference="104" description="Pulsation table file (pump operation) in the FMU&apos;s resources folder" causality="parameter" variability="fixed" initial="exact">
      <String start="c24_195_pulsation.csv"/>
    </ScalarVariable>
    <!-- Index 106 -->
    <ScalarVariable name="c24.pulsation.table_motor" valueReference="105" description="Pulsation table file (motor operation) in the FMU&apos;s resources folder" causality="parameter" variability="fixed" initial="exact">
      <String start="c24_195_pulsation_motor.csv"/>
    </ScalarVariable>
    <!-- Index 107 -->
    <ScalarVariable name="c24.machine.displacement_max" valueReference="106" description="Geometric displacement at the max swivel angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m3" displayUnit="cm3"/>
    </ScalarVariable>
    <!-- Index 108 -->
    <ScalarVariable name="c24.setting_piston_A.stroke" valueReference="107" description="Setting piston A travel between the max and min swivel angles" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- Index 109 -->
    <ScalarVariable name="c24.swivel_angle" valueReference="108" description="Swivel angle (swash plate or yoke)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 110 -->
    <ScalarVariable name="c24.swivel_velocity" valueReference="109" description="Swivel angular velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- Index 111 -->
    <ScalarVariable name="c24.displacement_fraction" valueReference="110" description="Displacement over maximum displacement (negative over centre)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- Index 112 -->
    <ScalarVariable name="c24.displacement" valueReference="111" description="Geometric displacement per revolution at the current swivel angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3" displayUnit="cm3"/>
    </ScalarVariable>
    <!-- Index 113 -->
    <ScalarVariable name="c24.Q_A" valueReference="112" description="Flow into the machine at port A" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3/s" displayUnit="L/min"/>
    </ScalarVariable>
    <!-- Index 114 -->
    <ScalarVariable name="c24.Q_B" valueReference="113" description="Flow into the machine at port B" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3/s" displayUnit="L/min"/>
    </ScalarVariable>
    <!-- Index 115 -->
    <ScalarVariable name="c24.Q_case" valueReference="114" description="Flow into the machine at the case drain (negative: leakage out, setting-chamber leakage included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3/s" displayUnit="L/min"/>
    </ScalarVariable>
    <!-- Index 116 -->
    <ScalarVariable name="c24.shaft_torque" valueReference="115" description="Torque applied by the shaft to the machine (positive: pump input)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 117 -->
    <ScalarVariable name="c24.setting_piston_A.position" valueReference="116" description="Setting piston travel from its position at the max swivel angle (LVDT signal)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- Index 118 -->
    <ScalarVariable name="c24.setting_piston_A.velocity" valueReference="117" description="Setting piston velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- Index 119 -->
    <ScalarVariable name="c24.setting_piston_A.force" valueReference="118" description="Net pressure force on the setting piston (scaled)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 120 -->
    <ScalarVariable name="c24.setting_piston_A.torque" valueReference="119" description="Torque of the setting piston on the swivel" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 121 -->
    <ScalarVariable name="c24.setting_piston_B.position" valueReference="120" description="Setting piston travel from its position at the max swivel angle (LVDT signal)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- Index 122 -->
    <ScalarVariable name="c24.setting_piston_B.velocity" valueReference="121" description="Setting piston velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- Index 123 -->
    <ScalarVariable name="c24.setting_piston_B.force" valueReference="122" description="Net pressure force on the setting piston (scaled)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 124 -->
    <ScalarVariable name="c24.setting_piston_B.torque" valueReference="123" description="Torque of the setting piston on the swivel" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 125 -->
    <ScalarVariable name="c24.chamber_A.pressure" valueReference="124" description="Setting chamber pressure (absolute)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <!-- Index 126 -->
    <ScalarVariable name="c24.chamber_A.Q_leak" valueReference="125" description="Leakage from the setting chamber to the case (clearance leakage plus the lubrication orifice)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3/s" displayUnit="L/min"/>
    </ScalarVariable>
    <!-- Index 127 -->
    <ScalarVariable name="c24.chamber_A.volume" valueReference="126" description="Setting chamber volume (dead volume plus the piston&apos;s swept volume)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3" displayUnit="cm3"/>
    </ScalarVariable>
    <!-- Index 128 -->
    <ScalarVariable name="c24.chamber_A.void_volume" valueReference="127" description="Volume of the void (released air and vapour) in the chamber below fluid.p_release (valve mode; 0 while filled)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3" displayUnit="cm3"/>
    </ScalarVariable>
    <!-- Index 129 -->
    <ScalarVariable name="c24.chamber_A.oil_mass" valueReference="128" description="Oil mass in the setting chamber: rho(p) (volume - void_volume) (conserved but for the flows in and out)" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- Index 130 -->
    <ScalarVariable name="c24.chamber_B.pressure" valueReference="129" description="Setting chamber pressure (absolute)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <!-- Index 131 -->
    <ScalarVariable name="c24.chamber_B.Q_leak" valueReference="130" description="Leakage from the setting chamber to the case (clearance leakage plus the lubrication orifice)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3/s" displayUnit="L/min"/>
    </ScalarVariable>
    <!-- Index 132 -->
    <ScalarVariable name="c24.chamber_B.volume" valueReference="131" description="Setting chamber volume (dead volume plus the piston&apos;s swept volume)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3" displayUnit="cm3"/>
    </ScalarVariable>
    <!-- Index 133 -->
    <ScalarVariable name="c24.chamber_B.void_volume" valueReference="132" description="Volume of the void (released air and vapour) in the chamber below fluid.p_release (valve mode; 0 while filled)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3" displayUnit="cm3"/>
    </ScalarVariable>
    <!-- Index 134 -->
    <ScalarVariable name="c24.chamber_B.oil_mass" valueReference="133" description="Oil mass in the setting chamber: rho(p) (volume - void_volume) (conserved but for the flows in and out)" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- Index 135 -->
    <ScalarVariable name="c24.valve.Q_supply" valueReference="134" description="Flow drawn from the control supply through the P edges (valve mode)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3/s" displayUnit="L/min"/>
    </ScalarVariable>
    <!-- Index 136 -->
    <ScalarVariable name="c24.valve.Q_tank" valueReference="135" description="Flow returned to tank through the T edges (valve mode)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3/s" displayUnit="L/min"/>
    </ScalarVariable>
    <!-- Index 137 -->
    <ScalarVariable name="c24.torque.setting_piston" valueReference="136" description="Torque of the setting pistons on the swivel" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 138 -->
    <ScalarVariable name="c24.torque.servo_spring" valueReference="137" description="Torque of the servo spring on the swivel" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 139 -->
    <ScalarVariable name="c24.torque.pumping_group" valueReference="138" description="Inertial torque of the pumping pistons on the swivel" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 140 -->
    <ScalarVariable name="c24.torque.pulsation" valueReference="139" description="Pressure-pulsation torque of the pumping pistons on the swivel (the table read at the speed; in pistons mode the chamber pressures against the case)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 141 -->
    <ScalarVariable name="c24.torque.active" valueReference="140" description="Sum of the active torques (setting pistons, spring, pumping group, pulsation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 142 -->
    <ScalarVariable name="c24.torque.friction" valueReference="141" description="Friction torque of the swivel bearing (stick reaction while stuck)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 143 -->
    <ScalarVariable name="c24.torque.stop_reaction" valueReference="142" description="Reaction torque of the end stops" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 144 -->
    <ScalarVariable name="c24.torque.resultant" valueReference="143" description="Resultant torque on the swivel (active + friction + stop)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 145 -->
    <ScalarVariable name="c24.torque.Mx" valueReference="144" description="Moment of the setting piston forces about the x axis (loads the swivel bearing; information)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 146 -->
    <ScalarVariable name="c24.torque.Mz" valueReference="145" description="Moment of the setting piston forces about the z axis (information)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 147 -->
    <ScalarVariable name="c24.swivel_inertia_effective" valueReference="146" description="Swivel inertia with the reflected piston masses" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <!-- Index 148 -->
    <ScalarVariable name="c24.shaft_angle" valueReference="147" description="Shaft angle of piston 1 from its bottom dead centre, in [0, 2 pi)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 149 -->
    <ScalarVariable name="c24.piston.pressure" valueReference="148" description="Pressure in the displacement chamber of piston 1 (at shaft_angle; absolute; pulsation = pistons, else 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <!-- Index 150 -->
    <ScalarVariable name="c24.Q_A_step" valueReference="149" description="Volume delivered into the machine at port A over the last communication step divided by the step (pulsation = pistons; in the other modes Q_A at the end of the last step; at the start the instantaneous Q_A); it does not follow inputs set between steps: connect this one, not Q_A, to a volume for exact volume accounting" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3/s" displayUnit="L/min"/>
    </ScalarVariable>
    <!-- Index 151 -->
    <ScalarVariable name="c24.Q_B_step" valueReference="150" description="Volume delivered into the machine at port B over the last communication step divided by the step (as Q_A_step)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3/s" displayUnit="L/min"/>
    </ScalarVariable>
    <!-- Index 152 -->
    <ScalarVariable name="c24.power.loss" valueReference="151" description="Power lost in the machine: friction and leakage (&gt;= 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <!-- Index 153 -->
    <ScalarVariable name="c24.power.loss_friction" valueReference="152" description="Shaft friction loss" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <!-- Index 154 -->
    <ScalarVariable name="c24.power.loss_leakage" valueReference="153" description="Internal and external leakage loss" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <!-- Index 155 -->
    <ScalarVariable name="c24.power.shaft" valueReference="154" description="Mechanical power into the machine at the shaft" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <!-- Index 156 -->
    <ScalarVariable name="c24.power.swivel" valueReference="155" description="Power the swivel side takes from the shaft and the ports beyond power.loss (shaft + port power - power.loss): the pulsation torque&apos;s work through the swivel flow, the setting pistons&apos; swept volumes, the pumping pistons&apos; inertia, less the setting-chamber leakage leaving at case pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <!-- Index 157 -->
    <ScalarVariable name="c24.swivel.bearing_load" valueReference="156" description="Load on the swivel bearing: the pumping pistons&apos; axial force, the setting pistons&apos; and servo spring&apos;s forces and the side moment over friction.bearing_span, magnitudes added" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 158 -->
    <ScalarVariable name="c24.torque.friction_limit" valueReference="157" description="Largest friction torque the swivel can hold at rest at this operating point (bearing stiction under its load plus the seals&apos; through their levers)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 159 -->
    <ScalarVariable name="c24.power.swivel_friction" valueReference="158" description="Power dissipated by the swivel bearing and the setting pistons&apos; seals (&gt;= 0; part of power.swivel)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <!-- Index 160 -->
    <ScalarVariable name="c24.swivel_state" valueReference="159" description="Swivel mode: 0 moving, 1 stuck (stiction), 2 at min stop, 3 at max stop" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- Index 161 -->
    <ScalarVariable name="c24.operating_mode" valueReference="160" description="1: pump (delivers into the higher-pressure port), -1: motor, 0: no flow" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- Index 162 -->
    <ScalarVariable name="ctl.control.kp" valueReference="161" description="Proportional gain: command (fraction of nominal) per rad of swivel-angle error" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1/rad" start="8.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <!-- Index 163 -->
    <ScalarVariable name="ctl.control.ti" valueReference="162" description="Integral time (large: no integral action)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0.1" min="0.0001" max="1000000.0"/>
    </ScalarVariable>
    <!-- Index 164 -->
    <ScalarVariable name="ctl.control.td" valueReference="163" description="Derivative time (on the measured angle; 0: none)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="s" start="0.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <!-- Index 165 -->
    <ScalarVariable name="ctl.control.tf" valueReference="164" description="Time constant of the derivative&apos;s first-order filter" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.002" min="1e-5" max="1.0"/>
    </ScalarVariable>
    <!-- Index 166 -->
    <ScalarVariable name="ctl.command.max" valueReference="165" description="Largest command magnitude (fraction of nominal)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- Index 167 -->
    <ScalarVariable name="ctl.control.direction" valueReference="166" description="+1: a positive command increases the swivel angle; -1: it decreases it (valve and piston plumbing)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="-1" min="-1" max="1"/>
    </ScalarVariable>
    <!-- Index 168 -->
    <ScalarVariable name="ctl.control.integral_start" valueReference="167" description="Integral part of the command at the start time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <!-- Index 169 -->
    <ScalarVariable name="ctl.command" valueReference="168" description="Command to the valve (the D1FB&apos;s command), clamped to +-command.max" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- Index 170 -->
    <ScalarVariable name="ctl.error" valueReference="169" description="Swivel-angle error, angle_set - angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 171 -->
    <ScalarVariable name="ctl.command.unsaturated" valueReference="170" description="Command before the clamp (in the sense &apos;increase the angle&apos;)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- Index 172 -->
    <ScalarVariable name="ctl.command.integral" valueReference="171" description="Integral part of the command" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- Index 173 -->
    <ScalarVariable name="valve.command.type" valueReference="172" description="What the command input is: 1 = command signal to the onboard electronics (spool position loop, linear), 2 = solenoid current (open loop, deadband from the centring-spring preload)" causality="parameter" variability="fixed" initial="exact">
      <Integer start="2" min="1" max="2"/>
    </ScalarVariable>
    <!-- Index 174 -->
    <ScalarVariable name="valve.command.deadband" valueReference="173" description="Deadband of the solenoid-current type, fraction of the nominal command (unused by type 1)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.05" min="0.0" max="0.5"/>
    </ScalarVariable>
    <!-- Index 175 -->
    <ScalarVariable name="valve.spool.f_n" valueReference="174" description="Natural frequency of the spool&apos;s response to its target position" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Hz" start="30.0" min="1.0" max="1000.0"/>
    </ScalarVariable>
    <!-- Index 176 -->
    <ScalarVariable name="valve.spool.zeta" valueReference="175" description="Damping ratio of the spool&apos;s response" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.8" min="0.05" max="5.0"/>
    </ScalarVariable>
    <!-- Index 177 -->
    <ScalarVariable name="valve.spool.x_start" valueReference="176" description="Spool position at the start time, fraction of the stroke; outside -1..1: at rest at the target of the start command" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="-2.0" min="-2.0" max="2.0"/>
    </ScalarVariable>
    <!-- Index 178 -->
    <ScalarVariable name="valve.flow.Q_nom" valueReference="177" description="Nominal flow of one fully open metering edge at flow.dp_nom" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/s" displayUnit="L/min" start="0.0003333333333333333" min="1e-6" max="0.1"/>
    </ScalarVariable>
    <!-- Index 179 -->
    <ScalarVariable name="valve.flow.dp_nom" valueReference="178" description="Pressure drop per metering edge at which the nominal flow is rated" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="499999.99999999994" min="10000.0" max="10000000.0"/>
    </ScalarVariable>
    <!-- Index 180 -->
    <ScalarVariable name="valve.metering.hole_shape" valueReference="179" description="Shape of the metering holes in the bushing: 1 = circular, 2 = square" causality="parameter" variability="fixed" initial="exact">
      <Integer start="1" min="1" max="2"/>
    </ScalarVariable>
    <!-- Index 181 -->
    <ScalarVariable name="valve.metering.holes" valueReference="180" description="Number of metering holes per edge" causality="parameter" variability="fixed" initial="exact">
      <Integer start="2" min="1" max="16"/>
    </ScalarVariable>
    <!-- Index 182 -->
    <ScalarVariable name="valve.metering.overlap" valueReference="181" description="Overlap of each metering edge at the centre position (0: zero lap, negative: underlap)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0" min="-0.002" max="0.005"/>
    </ScalarVariable>
    <!-- Index 183 -->
    <ScalarVariable name="valve.flow_limit.dp_1" valueReference="182" description="Pressure drop across a metering edge, breakpoint 1 (increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="999999.9999999999" min="10000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 184 -->
    <ScalarVariable name="valve.flow_limit.Q_1" valueReference="183" description="Largest flow through a metering edge at flow_limit.dp_1" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/s" displayUnit="L/min" start="0.0005" min="1e-7" max="1.0"/>
    </ScalarVariable>
    <!-- Index 185 -->
    <ScalarVariable name="valve.flow_limit.dp_2" valueReference="184" description="Pressure drop across a metering edge, breakpoint 2 (increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="2500000.0" min="10000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 186 -->
    <ScalarVariable name="valve.flow_limit.Q_2" valueReference="185" description="Largest flow through a metering edge at flow_limit.dp_2" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/s" displayUnit="L/min" start="0.0006666666666666666" min="1e-7" max="1.0"/>
    </ScalarVariable>
    <!-- Index 187 -->
    <ScalarVariable name="valve.flow_limit.dp_3" valueReference="186" description="Pressure drop across a metering edge, breakpoint 3 (increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="5000000.0" min="10000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 188 -->
    <ScalarVariable name="valve.flow_limit.Q_3" valueReference="187" description="Largest flow through a metering edge at flow_limit.dp_3" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/s" displayUnit="L/min" start="0.00075" min="1e-7" max="1.0"/>
    </ScalarVariable>
    <!-- Index 189 -->
    <ScalarVariable name="valve.flow_limit.dp_4" valueReference="188" description="Pressure drop across a metering edge, breakpoint 4 (increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="10000000.0" min="10000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 190 -->
    <ScalarVariable name="valve.flow_limit.Q_4" valueReference="189" description="Largest flow through a metering edge at flow_limit.dp_4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/s" displayUnit="L/min" start="0.0007" min="1e-7" max="1.0"/>
    </ScalarVariable>
    <!-- Index 191 -->
    <ScalarVariable name="valve.flow_limit.dp_5" valueReference="190" description="Pressure drop across a metering edge, breakpoint 5 (increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="20000000.0" min="10000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 192 -->
    <ScalarVariable name="valve.flow_limit.Q_5" valueReference="191" description="Largest flow through a metering edge at flow_limit.dp_5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/s" displayUnit="L/min" start="0.0006" min="1e-7" max="1.0"/>
    </ScalarVariable>
    <!-- Index 193 -->
    <ScalarVariable name="valve.flow_limit.dp_6" valueReference="192" description="Pressure drop across a metering edge, breakpoint 6 (increasing)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="35000000.0" min="10000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 194 -->
    <ScalarVariable name="valve.flow_limit.Q_6" valueReference="193" description="Largest flow through a metering edge at flow_limit.dp_6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/s" displayUnit="L/min" start="0.0005" min="1e-7" max="1.0"/>
    </ScalarVariable>
    <!-- Index 195 -->
    <ScalarVariable name="valve.leak.conductance" valueReference="194" description="Laminar leakage conductance over each land" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/(s.Pa)" displayUnit="(L/min)/bar" start="2e-14" min="0.0" max="1e-9"/>
    </ScalarVariable>
    <!-- Index 196 -->
    <ScalarVariable name="valve.fluid.Cd" valueReference="195" description="Discharge coefficient of the metering edges (the machine&apos;s chamber.Cd)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.7" min="0.1" max="1.0"/>
    </ScalarVariable>
    <!-- Index 197 -->
    <ScalarVariable name="valve.fluid.rho" valueReference="196" description="Oil density (the machine&apos;s fluid.rho)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="870.0" min="500.0" max="1500.0"/>
    </ScalarVariable>
    <!-- Index 198 -->
    <ScalarVariable name="valve.fluid.dp_transition" valueReference="197" description="Laminar-turbulent transition of the edges (the machine&apos;s chamber.dp_transition)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="20000.0" min="1.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- Index 199 -->
    <ScalarVariable name="valve.metering.area_full" valueReference="198" description="Area of the holes of one edge, fully open: Q_nom (dp_nom^2 + dp_t^2)^(1/4) / (Cd sqrt(2/rho) dp_nom)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m2" displayUnit="mm2"/>
    </ScalarVariable>
    <!-- Index 200 -->
    <ScalarVariable name="valve.metering.hole_size" valueReference="199" description="Hole diameter (circular) or side (square)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- Index 201 -->
    <ScalarVariable name="valve.spool.stroke" valueReference="200" description="Spool travel at full command: overlap + hole size" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- Index 202 -->
    <ScalarVariable name="valve.command.opening_threshold" valueReference="201" description="Command fraction from which an edge opens (overlap and deadband)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- Index 203 -->
    <ScalarVariable name="valve.valve.area_PA" valueReference="202" description="Open area P-&gt;A (holes and flow limit in series, plus leakage); to the machine&apos;s valve.area_PA" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2" displayUnit="mm2"/>
    </ScalarVariable>
    <!-- Index 204 -->
    <ScalarVariable name="valve.valve.area_AT" valueReference="203" description="Open area A-&gt;T; to the machine&apos;s valve.area_AT" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2" displayUnit="mm2"/>
    </ScalarVariable>
    <!-- Index 205 -->
    <ScalarVariable name="valve.valve.area_PB" valueReference="204" description="Open area P-&gt;B; to the machine&apos;s valve.area_PB" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2" displayUnit="mm2"/>
    </ScalarVariable>
    <!-- Index 206 -->
    <ScalarVariable name="valve.valve.area_BT" valueReference="205" description="Open area B-&gt;T; to the machine&apos;s valve.area_BT" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2" displayUnit="mm2"/>
    </ScalarVariable>
    <!-- Index 207 -->
    <ScalarVariable name="valve.Q_A" valueReference="206" description="Flow out of port A at the input pressures (P-&gt;A minus A-&gt;T); the machine computes the same from the areas" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3/s" displayUnit="L/min"/>
    </ScalarVariable>
    <!-- Index 208 -->
    <ScalarVariable name="valve.Q_B" valueReference="207" description="Flow out of port B at the input pressures (P-&gt;B minus B-&gt;T)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3/s" displayUnit="L/min"/>
    </ScalarVariable>
    <!-- Index 209 -->
    <ScalarVariable name="valve.Q_P" valueReference="208" description="Flow into port P (P-&gt;A plus P-&gt;B)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3/s" displayUnit="L/min"/>
    </ScalarVariable>
    <!-- Index 210 -->
    <ScalarVariable name="valve.Q_T" valueReference="209" description="Flow out of port T (A-&gt;T plus B-&gt;T)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3/s" displayUnit="L/min"/>
    </ScalarVariable>
    <!-- Index 211 -->
    <ScalarVariable name="valve.spool.position" valueReference="210" description="Spool position from centre (positive: P-&gt;A, B-&gt;T open)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- Index 212 -->
    <ScalarVariable name="valve.spool.velocity" valueReference="211" description="Spool velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- Index 213 -->
    <ScalarVariable name="valve.spool.target" valueReference="212" description="Spool target position for the command" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- Index 214 -->
    <ScalarVariable name="valve.power.loss" valueReference="213" description="Power dissipated at the four metering edges, sum of Q dp &gt;= 0 (when a machine owns the chambers it computes the same flows: count the loss once)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <!-- Index 215 -->
    <ScalarVariable name="fmu.input_range" valueReference="214" description="What an input set outside its declared min/max does: error (the call fails, fmi2Error) or clamp (the input takes the nearest bound, fmi2Warning, logged once per input until it is back in range); NaN is always an error" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="InputRangePolicy" start="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="109" dependencies=""/>
      <Unknown index="110" dependencies=""/>
      <Unknown index="111" dependencies=""/>
      <Unknown index="112" dependencies=""/>
      <Unknown index="113" dependencies="2 3 4 6"/>
      <Unknown index="114" dependencies="2 3 4 6"/>
      <Unknown index="115" dependencies="2 3 4"/>
      <Unknown index="116" dependencies="2 3 4 6"/>
      <Unknown index="117" dependencies=""/>
      <Unknown index="118" dependencies=""/>
      <Unknown index="119" dependencies="2 3 4"/>
      <Unknown index="120" dependencies="2 3 4"/>
      <Unknown index="121" dependencies=""/>
      <Unknown index="122" dependencies=""/>
      <Unknown index="123" dependencies="2 3 4"/>
      <Unknown index="124" dependencies="2 3 4"/>
      <Unknown index="125" dependencies=""/>
      <Unknown index="126" dependencies="4"/>
      <Unknown index="127" dependencies=""/>
      <Unknown index="128" dependencies=""/>
      <Unknown index="129" dependencies=""/>
      <Unknown index="130" dependencies=""/>
      <Unknown index="131" dependencies="4"/>
      <Unknown index="132" dependencies=""/>
      <Unknown index="133" dependencies=""/>
      <Unknown index="134" dependencies=""/>
      <Unknown index="135" dependencies="4 5"/>
      <Unknown index="136" dependencies="4 5"/>
      <Unknown index="137" dependencies="2 3 4 6"/>
      <Unknown index="138" dependencies=""/>
      <Unknown index="139" dependencies="6"/>
      <Unknown index="140" dependencies="2 3 4 6"/>
      <Unknown index="141" dependencies="2 3 4 6"/>
      <Unknown index="142" dependencies="2 3 4 6"/>
      <Unknown index="143" dependencies="2 3 4 6"/>
      <Unknown index="144" dependencies="2 3 4 6"/>
      <Unknown index="145" dependencies="2 3 4 6"/>
      <Unknown index="146" dependencies="2 3 4 6"/>
      <Unknown index="147" dependencies=""/>
      <Unknown index="148" dependencies=""/>
      <Unknown index="149" dependencies=""/>
      <Unknown index="150" dependencies=""/>
      <Unknown index="151" dependencies=""/>
      <Unknown index="152" dependencies="2 3 4 6"/>
      <Unknown index="153" dependencies="2 3 6"/>
      <Unknown index="154" dependencies="2 3 4 6"/>
      <Unknown index="155" dependencies="2 3 4 6"/>
      <Unknown index="156" dependencies="2 3 4 6"/>
      <Unknown index="157" dependencies="2 3 4 6"/>
      <Unknown index="158" dependencies="2 3 4 6"/>
      <Unknown index="159" dependencies="2 3 4 6"/>
      <Unknown index="160" dependencies=""/>
      <Unknown index="161" dependencies="2 3 6"/>
      <Unknown index="169" dependencies="1"/>
      <Unknown index="170" dependencies="1"/>
      <Unknown index="171" dependencies="1"/>
      <Unknown index="172" dependencies=""/>
      <Unknown index="203" dependencies="4 5"/>
      <Unknown index="204" dependencies="4 5"/>
      <Unknown index="205" dependencies="4 5"/>
      <Unknown index="206" dependencies="4 5"/>
      <Unknown index="207" dependencies="4 5"/>
      <Unknown index="208" dependencies="4 5"/>
      <Unknown index="209" dependencies="4 5"/>
      <Unknown index="210" dependencies="4 5"/>
      <Unknown index="211" dependencies=""/>
      <Unknown index="212" dependencies=""/>
      <Unknown index="213" dependencies="1"/>
      <Unknown index="214" dependencies="4 5"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="107" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="108" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="109" dependencies="2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="110" dependencies="2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="111" dependencies="2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="112" dependencies="2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="113" dependencies="2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="114" dependencies="2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="115" dependencies="2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="116" dependencies="2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="117" dependencies="2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="118" dependencies="2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="119" dependencies="2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="120" dependencies="2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="121" dependencies="2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="122" dependencies="2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="123" dependencies="2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="124" dependencies="2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="125" dependencies="2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="126" dependencies="2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="127" dependencies="2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="128" dependencies="2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="129" dependencies="2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="130" dependencies="2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="131" dependencies="2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="132" dependencies="2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="133" dependencies="2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="134" dependencies="2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="135" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="136" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="137" dependencies="2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="138" dependencies="2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="139" dependencies="2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="140" dependencies="2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="141" dependencies="2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="142" dependencies="2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="143" dependencies="2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="144" dependencies="2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="145" dependencies="2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="146" dependencies="2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="147" dependencies="2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="148" dependencies="2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="149" dependencies="2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="150" dependencies="2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="151" dependencies="2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="152" dependencies="2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="153" dependencies="2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="154" dependencies="2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="155" dependencies="2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="156" dependencies="2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="157" dependencies="2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="158" dependencies="2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="159" dependencies="2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="160" dependencies="2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="161" dependencies="2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="169" dependencies="1 2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="170" dependencies="1 2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="171" dependencies="1 2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="172" dependencies="2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="199" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="200" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="201" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="202" dependencies="7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="203" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="204" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="205" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="206" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="207" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="208" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="209" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="210" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="211" dependencies="1 2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="212" dependencies="1 2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="213" dependencies="1 2 3 4 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
      <Unknown index="214" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 91 92 93 94 95 96 97 98 99 100 101 102 103 104 105 106 162 163 164 165 166 167 168 173 174 175 176 177 178 179 180 181 182 183 184 185 186 187 188 189 190 191 192 193 194 195 196 197 198 215"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
