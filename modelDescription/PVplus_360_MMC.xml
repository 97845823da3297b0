<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="PVplus 360 with its MMC pressure compensator (one FMU)" guid="{e72be57d-ebda-d310-4542-f25b7583432f}" description="The pump and its MMC constant-pressure compensator integrated in one solver: set the pressure setting (a difference above the case drain), the shaft speed and the port and case pressures; the compensator meters the setting chamber and the pump strokes to hold the outlet pressure at the setting. The pulsation is &apos;mean&apos;; module.pulsation is a parameter (&apos;table&apos;, the full ripple, settles at 100 to 300 bar with the setting circuit&apos;s physical damping: seal friction, spool clearance shear, damping bore, transient flow forces)." author="the axial-piston-fmu contributors" version="0.1.0" copyright="Copyright (c) 2026 the axial-piston-fmu contributors" license="MIT OR Apache-2.0" generationTool="axial-piston-fmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="PVplus_360_MMC" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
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
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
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
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
      <DisplayUnit name="N/mm" factor="0.001"/>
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
    <Unit name="m2">
      <BaseUnit m="2"/>
      <DisplayUnit name="mm2" factor="1000000.0"/>
    </Unit>
    <Unit name="Pa.s">
      <BaseUnit kg="1" m="-1" s="-1"/>
      <DisplayUnit name="mPa.s" factor="1000.0"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="kJ" factor="0.001"/>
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
  <DefaultExperiment startTime="0.0" stopTime="0.5" tolerance="1e-6" stepSize="0.001"/>
  <ModelVariables>
    <!-- Index 1 -->
    <ScalarVariable name="p_A" valueReference="0" description="Pressure at the inlet port A (absolute)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="100000.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 2 -->
    <ScalarVariable name="p_B" valueReference="1" description="Pressure at the outlet port B (absolute): also the compensator&apos;s system and supply pressure" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="20000000.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 3 -->
    <ScalarVariable name="p_case" valueReference="2" description="Case drain pressure (absolute): also the compensator&apos;s tank and spring-chamber drain" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="100000.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 4 -->
    <ScalarVariable name="pressure_setting" valueReference="3" description="Pressure setting of the compensator: the outlet pressure above the case drain at which the spool reaches its control position (mmc.p_ref = p_case + pressure_setting)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="19900000.0" min="0.0" max="40000000.0"/>
    </ScalarVariable>
    <!-- Index 5 -->
    <ScalarVariable name="shaft_speed" valueReference="4" description="Shaft speed" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm" start="157.07963267948966" min="-2000.0" max="2000.0"/>
    </ScalarVariable>
    <!-- Index 6 -->
    <ScalarVariable name="pump.module.setting_piston_A" valueReference="5" description="Connection mechanism of setting piston A (fed by setting chamber A) (module choice)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="setting_piston_A_choice" start="1"/>
    </ScalarVariable>
    <!-- Index 7 -->
    <ScalarVariable name="pump.module.setting_piston_B" valueReference="6" description="Connection mechanism of setting piston B (module choice)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="setting_piston_B_choice" start="1"/>
    </ScalarVariable>
    <!-- Index 8 -->
    <ScalarVariable name="pump.module.setting_piston_B_pressure" valueReference="7" description="What pressurises setting piston B (module choice)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="setting_piston_B_pressure_choice" start="1"/>
    </ScalarVariable>
    <!-- Index 9 -->
    <ScalarVariable name="pump.module.servo_spring" valueReference="8" description="Connection mechanism of the servo spring (module choice)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="servo_spring_choice" start="1"/>
    </ScalarVariable>
    <!-- Index 10 -->
    <ScalarVariable name="pump.module.pumping_group" valueReference="9" description="Pumping group kinematics (module choice)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="pumping_group_choice" start="1"/>
    </ScalarVariable>
    <!-- Index 11 -->
    <ScalarVariable name="pump.module.pulsation" valueReference="10" description="Pressure-pulsation torque (module choice)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="pulsation_choice" start="2"/>
    </ScalarVariable>
    <!-- Index 12 -->
    <ScalarVariable name="pump.module.bias_pressure" valueReference="11" description="What pressurises the bias faces of the setting pistons (module choice)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="bias_pressure_choice" start="1"/>
    </ScalarVariable>
    <!-- Index 13 -->
    <ScalarVariable name="pump.swivel.beta_max" valueReference="12" description="Maximum swivel angle (end stop)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.3490658503988659" min="-0.7853981633974483" max="0.7853981633974483"/>
    </ScalarVariable>
    <!-- Index 14 -->
    <ScalarVariable name="pump.swivel.beta_min" valueReference="13" description="Minimum swivel angle (end stop)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-0.7853981633974483" max="0.7853981633974483"/>
    </ScalarVariable>
    <!-- Index 15 -->
    <ScalarVariable name="pump.swivel.beta_start" valueReference="14" description="Swivel angle at the start time; must lie between swivel.beta_min and swivel.beta_max (the end stops)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.3490658503988659" min="-0.7853981633974483" max="0.7853981633974483"/>
    </ScalarVariable>
    <!-- Index 16 -->
    <ScalarVariable name="pump.swivel.velocity_start" valueReference="15" description="Swivel velocity at the start time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <!-- Index 17 -->
    <ScalarVariable name="pump.swivel.J" valueReference="16" description="Inertia of the swash plate (or yoke) about the swivel axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.03" min="1e-7" max="10.0"/>
    </ScalarVariable>
    <!-- Index 18 -->
    <ScalarVariable name="pump.friction.viscous" valueReference="17" description="Viscous friction coefficient of the swivel bearing" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m.s/rad" start="2.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <!-- Index 19 -->
    <ScalarVariable name="pump.friction.coulomb" valueReference="18" description="Coulomb friction torque of the swivel bearing" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m" start="15.0" min="0.0" max="100000.0"/>
    </ScalarVariable>
    <!-- Index 20 -->
    <ScalarVariable name="pump.friction.stiction" valueReference="19" description="Stiction (breakaway) torque of the swivel bearing" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m" start="25.0" min="0.0" max="100000.0"/>
    </ScalarVariable>
    <!-- Index 21 -->
    <ScalarVariable name="pump.friction.stick_band" valueReference="20" description="Karnopp stick band: below this speed a decelerating swivel sticks" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.008726646259971648" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- Index 22 -->
    <ScalarVariable name="pump.setting_piston_A.Rswash" valueReference="21" description="Radius of the swash plate&apos;s circular cradle face about the swivel axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.11" min="0.001" max="1.0"/>
    </ScalarVariable>
    <!-- Index 23 -->
    <ScalarVariable name="pump.setting_piston_A.dess" valueReference="22" description="Horizontal distance from the cradle face end point to the chain attachment point" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.08" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <!-- Index 24 -->
    <ScalarVariable name="pump.setting_piston_A.dl2s" valueReference="23" description="Height of the chain attachment point above the swivel axis at zero swivel angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.12" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <!-- Index 25 -->
    <ScalarVariable name="pump.setting_piston_A.Lact" valueReference="24" description="Height of the setting piston axis above the swivel axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.135" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <!-- Index 26 -->
    <ScalarVariable name="pump.setting_piston_A.lchain" valueReference="25" description="Length of the chain link between its pins" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.06" min="0.001" max="1.0"/>
    </ScalarVariable>
    <!-- Index 27 -->
    <ScalarVariable name="pump.setting_piston_A.alpha" valueReference="26" description="Inclination of the setting piston axis to the shaft axis (0: horizontal)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-1.0471975511965976" max="1.0471975511965976"/>
    </ScalarVariable>
    <!-- Index 28 -->
    <ScalarVariable name="pump.setting_piston_A.mass" valueReference="27" description="Mass of the setting piston and its link (lumped on the piston)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="1.2" min="0.0" max="100.0"/>
    </ScalarVariable>
    <!-- Index 29 -->
    <ScalarVariable name="pump.setting_piston_A.d_control" valueReference="28" description="Diameter of the piston face under its pressure (setting chamber or system pressure)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.04" min="0.001" max="0.5"/>
    </ScalarVariable>
    <!-- Index 30 -->
    <ScalarVariable name="pump.setting_piston_A.d_bias" valueReference="29" description="Diameter of an opposing face under system pressure (port B); 0: none" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.022" min="0.0" max="0.5"/>
    </ScalarVariable>
    <!-- Index 31 -->
    <ScalarVariable name="pump.chamber_A.dead_volume" valueReference="30" description="Setting chamber volume at zero piston travel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" displayUnit="cm3" start="5e-5" min="1e-8" max="0.01"/>
    </ScalarVariable>
    <!-- Index 32 -->
    <ScalarVariable name="pump.chamber_A.leak_conductance" valueReference="31" description="Laminar clearance leakage from the chamber to the case" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/(s.Pa)" displayUnit="(L/min)/bar" start="1e-13" min="0.0" max="1e-8"/>
    </ScalarVariable>
    <!-- Index 33 -->
    <ScalarVariable name="pump.chamber_A.lubrication_d" valueReference="32" description="Diameter of a lubrication orifice from the chamber to the case (sharp-edged, the metering edges&apos; Cd; 0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0" min="0.0" max="0.005"/>
    </ScalarVariable>
    <!-- Index 34 -->
    <ScalarVariable name="pump.chamber_A.p_start" valueReference="33" description="Chamber pressure at the start time (valve mode)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="99999.99999999999" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <!-- Index 35 -->
    <ScalarVariable name="pump.fluid.K_oil" valueReference="34" description="Bulk modulus of the oil without air (with the wall compliance folded in)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="1599999999.9999998" min="10000000.0" max="10000000000.0"/>
    </ScalarVariable>
    <!-- Index 36 -->
    <ScalarVariable name="pump.fluid.air_ratio" valueReference="35" description="Volume of free (entrained) air per volume of oil at the reference pressure fluid.p_air_ref" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.001" min="0.0" max="0.2"/>
    </ScalarVariable>
    <!-- Index 37 -->
    <ScalarVariable name="pump.fluid.p_air_ref" valueReference="36" description="Reference pressure of the free-air ratio (absolute)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="100000.0" min="10000.0" max="10000000.0"/>
    </ScalarVariable>
    <!-- Index 38 -->
    <ScalarVariable name="pump.fluid.n_air" valueReference="37" description="Polytropic index of the free air (1 isothermal, 1.4 adiabatic)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.0" min="1.0" max="1.4"/>
    </ScalarVariable>
    <!-- Index 39 -->
    <ScalarVariable name="pump.fluid.p_release" valueReference="38" description="Release (cavitation) pressure: below it the chamber holds a void at this pressure (absolute)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="10000.0" min="1.0" max="90000.0"/>
    </ScalarVariable>
    <!-- Index 40 -->
    <ScalarVariable name="pump.fluid.rho" valueReference="39" description="Density of the oil (without air) at the reference pressure fluid.p_air_ref" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="870.0" min="500.0" max="1500.0"/>
    </ScalarVariable>
    <!-- Index 41 -->
    <ScalarVariable name="pump.chamber.Cd" valueReference="40" description="Discharge coefficient of the metering edges" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.7" min="0.1" max="1.0"/>
    </ScalarVariable>
    <!-- Index 42 -->
    <ScalarVariable name="pump.chamber.dp_transition" valueReference="41" description="Pressure drop of the laminar-turbulent transition of the metering edges" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="20000.0" min="1.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- Index 43 -->
    <ScalarVariable name="pump.servo_spring.k" valueReference="42" description="Spring constant" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" displayUnit="N/mm" start="60000.0" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <!-- Index 44 -->
    <ScalarVariable name="pump.servo_spring.d1" valueReference="43" description="Radius of the swash plate (circular edge) for the spring pin" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.11" min="0.001" max="1.0"/>
    </ScalarVariable>
    <!-- Index 45 -->
    <ScalarVariable name="pump.servo_spring.d3" valueReference="44" description="Horizontal distance from the swash plate circular edge to the pin attachment point" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.085" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <!-- Index 46 -->
    <ScalarVariable name="pump.servo_spring.dsspring" valueReference="45" description="Depth of the pin attachment point below the swivel axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.1" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <!-- Index 47 -->
    <ScalarVariable name="pump.servo_spring.lpinspring" valueReference="46" description="Pin length" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.05" min="0.001" max="1.0"/>
    </ScalarVariable>
    <!-- Index 48 -->
    <ScalarVariable name="pump.servo_spring.x0primespring" valueReference="47" description="Horizontal distance from the swivel axis to the spring seat at zero swivel angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.024" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <!-- Index 49 -->
    <ScalarVariable name="pump.servo_spring.x0prime" valueReference="48" description="Spring length at zero swivel angle" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.08" min="0.001" max="1.0"/>
    </ScalarVariable>
    <!-- Index 50 -->
    <ScalarVariable name="pump.servo_spring.x0uncompressed" valueReference="49" description="Free (uncompressed) spring length" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.14" min="0.001" max="1.0"/>
    </ScalarVariable>
    <!-- Index 51 -->
    <ScalarVariable name="pump.pumping_group.z" valueReference="50" description="Number of pistons" causality="parameter" variability="fixed" initial="exact">
      <Integer start="9" min="1" max="15"/>
    </ScalarVariable>
    <!-- Index 52 -->
    <ScalarVariable name="pump.pumping_group.Rb" valueReference="51" description="Pitch radius of the piston bores (barrel radius)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.07" min="0.001" max="0.5"/>
    </ScalarVariable>
    <!-- Index 53 -->
    <ScalarVariable name="pump.pumping_group.d_piston" valueReference="52" description="Piston diameter" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.031615" min="0.001" max="0.2"/>
    </ScalarVariable>
    <!-- Index 54 -->
    <ScalarVariable name="pump.pumping_group.mp" valueReference="53" description="Mass of one piston with its slipper" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0.25" min="0.0" max="10.0"/>
    </ScalarVariable>
    <!-- Index 55 -->
    <ScalarVariable name="pump.pumping_group.offset_axial" valueReference="54" description="Swivel axis distance from the slipper plane along the shaft (0: ideal)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0" min="-0.2" max="0.2"/>
    </ScalarVariable>
    <!-- Index 56 -->
    <ScalarVariable name="pump.pumping_group.offset_radial" valueReference="55" description="Swivel axis distance from the shaft axis (0: ideal)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0" min="-0.2" max="0.2"/>
    </ScalarVariable>
    <!-- Index 57 -->
    <ScalarVariable name="pump.machine.displacement_catalogue" valueReference="56" description="Catalogue maximum displacement per revolution" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" displayUnit="cm3" start="0.00036" min="1e-7" max="0.01"/>
    </ScalarVariable>
    <!-- Index 58 -->
    <ScalarVariable name="pump.machine.pressure_rated" valueReference="57" description="Rated (continuous) pressure; above it a warning is logged" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="35000000.0" min="100000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 59 -->
    <ScalarVariable name="pump.machine.speed_rated" valueReference="58" description="Rated maximum shaft speed; above it a warning is logged" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" start="188.49555921538757" min="1.0" max="2000.0"/>
    </ScalarVariable>
    <!-- Index 60 -->
    <ScalarVariable name="pump.machine.speed_min" valueReference="59" description="Rated minimum shaft speed (negative: reverse rotation is rated); below it a warning is logged" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" start="0.0" min="-2000.0" max="2000.0"/>
    </ScalarVariable>
    <!-- Index 61 -->
    <ScalarVariable name="pump.losses.leak_internal" valueReference="60" description="Cross-port laminar leakage coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/(s.Pa)" displayUnit="(L/min)/bar" start="4.4e-12" min="0.0" max="1e-9"/>
    </ScalarVariable>
    <!-- Index 62 -->
    <ScalarVariable name="pump.losses.leak_external" valueReference="61" description="Leakage coefficient of each port to the case drain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/(s.Pa)" displayUnit="(L/min)/bar" start="2.2e-12" min="0.0" max="1e-9"/>
    </ScalarVariable>
    <!-- Index 63 -->
    <ScalarVariable name="pump.losses.compression_volume" valueReference="62" description="Dead volume compressed per revolution (compressibility flow loss)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" displayUnit="cm3" start="0.0001" min="0.0" max="0.01"/>
    </ScalarVariable>
    <!-- Index 64 -->
    <ScalarVariable name="pump.losses.friction_viscous" valueReference="63" description="Viscous shaft friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="0.05" min="0.0" max="100.0"/>
    </ScalarVariable>
    <!-- Index 65 -->
    <ScalarVariable name="pump.losses.friction_coulomb" valueReference="64" description="Constant Coulomb shaft friction torque" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="5.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <!-- Index 66 -->
    <ScalarVariable name="pump.losses.friction_pressure" valueReference="65" description="Pressure-dependent shaft friction: torque = value * Vmax * |pB - pA| / (2 pi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.01" min="0.0" max="0.5"/>
    </ScalarVariable>
    <!-- Index 67 -->
    <ScalarVariable name="pump.losses.speed_smoothing" valueReference="66" description="Speed scale of the shaft&apos;s standstill region: the dry friction fades in over it and its Stribeck rise towards the breakaway torque decays with it" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" start="1.0" min="0.001" max="100.0"/>
    </ScalarVariable>
    <!-- Index 68 -->
    <ScalarVariable name="pump.scale.setting_piston" valueReference="67" description="Scaling factor of the setting piston forces (tuning; the thesis allows +/-3 %)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="1.0" min="0.5" max="1.5"/>
    </ScalarVariable>
    <!-- Index 69 -->
    <ScalarVariable name="pump.scale.servo_spring" valueReference="68" description="Scaling factor of the servo spring force (tuning; the thesis allows +/-3 %)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="1.0" min="0.5" max="1.5"/>
    </ScalarVariable>
    <!-- Index 70 -->
    <ScalarVariable name="pump.scale.pumping_group" valueReference="69" description="Scaling factor of the pumping-group inertial torque (tuning; the thesis allows +/-3 %)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="1.0" min="0.5" max="1.5"/>
    </ScalarVariable>
    <!-- Index 71 -->
    <ScalarVariable name="pump.scale.pulsation" valueReference="70" description="Scaling factor of the pressure-pulsation torque (tuning; the thesis allows +/-3 %)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="1.0" min="0.5" max="1.5"/>
    </ScalarVariable>
    <!-- Index 72 -->
    <ScalarVariable name="pump.valve_plate.port_width" valueReference="71" description="Angular width of the cylinder port on the valve-plate face" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.4188790204786391" min="0.017453292519943295" max="1.0471975511965976"/>
    </ScalarVariable>
    <!-- Index 73 -->
    <ScalarVariable name="pump.valve_plate.land" valueReference="72" description="Angular width of the land between the kidneys at each dead centre (wider than the port: positive overlap)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.4886921905584123" min="0.017453292519943295" max="1.5707963267948966"/>
    </ScalarVariable>
    <!-- Index 74 -->
    <ScalarVariable name="pump.valve_plate.index" valueReference="73" description="Rotation of both kidneys in the direction of rotation (positive: pre-compression of a pump at positive speed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.03490658503988659" min="-0.3490658503988659" max="0.3490658503988659"/>
    </ScalarVariable>
    <!-- Index 75 -->
    <ScalarVariable name="pump.valve_plate.groove_length" valueReference="74" description="Angular length of the V relief groove ahead of each kidney&apos;s leading edge" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.13962634015954636" min="0.0" max="0.5235987755982988"/>
    </ScalarVariable>
    <!-- Index 76 -->
    <ScalarVariable name="pump.valve_plate.groove_area_ratio" valueReference="75" description="Flow area of a relief groove at the kidney edge over the piston area" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.005" min="0.0" max="0.5"/>
    </ScalarVariable>
    <!-- Index 77 -->
    <ScalarVariable name="pump.valve_plate.port_area_ratio" valueReference="76" description="Flow area of a fully open cylinder port over the piston area" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.4" min="0.01" max="2.0"/>
    </ScalarVariable>
    <!-- Index 78 -->
    <ScalarVariable name="pump.friction.stribeck_speed" valueReference="77" description="Stribeck speed: moving, the dry friction falls from stiction to Coulomb as exp(-(v/v_s)^2); 0: no Stribeck curve" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <!-- Index 79 -->
    <ScalarVariable name="pump.friction.bearing_radius" valueReference="78" description="Friction radius of the swivel bearing (the load-dependent friction torque is mu * radius * load)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.05" min="0.001" max="1.0"/>
    </ScalarVariable>
    <!-- Index 80 -->
    <ScalarVariable name="pump.friction.mu_coulomb" valueReference="79" description="Coulomb friction coefficient of the swivel bearing under its load (added to friction.coulomb)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="0.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- Index 81 -->
    <ScalarVariable name="pump.friction.mu_stiction" valueReference="80" description="Static friction coefficient of the swivel bearing under its load (added to friction.stiction)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="0.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- Index 82 -->
    <ScalarVariable name="pump.friction.bearing_span" valueReference="81" description="Distance between the two swivel bearings: the setting forces&apos; side moment Mx loads each with |Mx| / span" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.1" min="0.001" max="2.0"/>
    </ScalarVariable>
    <!-- Index 83 -->
    <ScalarVariable name="pump.setting_piston_A.seal_coulomb" valueReference="82" description="Coulomb force of the setting piston&apos;s seal and guide" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0.0" min="0.0" max="100000.0"/>
    </ScalarVariable>
    <!-- Index 84 -->
    <ScalarVariable name="pump.setting_piston_A.seal_stiction" valueReference="83" description="Stiction (breakaway) force of the setting piston&apos;s seal and guide" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0.0" min="0.0" max="100000.0"/>
    </ScalarVariable>
    <!-- Index 85 -->
    <ScalarVariable name="pump.setting_piston_A.seal_viscous" valueReference="84" description="Viscous friction coefficient of the setting piston&apos;s seal and guide" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="2000.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- Index 86 -->
    <ScalarVariable name="pump.setting_piston_A.seal_pressure" valueReference="85" description="Growth of the seal&apos;s Coulomb and stiction force per pascal it holds (piston pressure minus case)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0" min="0.0" max="0.001"/>
    </ScalarVariable>
    <!-- Index 87 -->
    <ScalarVariable name="pump.losses.friction_breakaway" valueReference="86" description="Constant part of the shaft&apos;s breakaway (starting) friction torque T_b0; the breakaway torque is never below the Coulomb torque" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <!-- Index 88 -->
    <ScalarVariable name="pump.losses.friction_breakaway_pressure" valueReference="87" description="Pressure-dependent breakaway friction: T_b = max(T_c, friction_breakaway + value * Vmax * |pB - pA| / (2 pi))" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0" min="0.0" max="0.5"/>
    </ScalarVariable>
    <!-- Index 89 -->
    <ScalarVariable name="pump.pulsation.table" valueReference="88" description="Pulsation table file (pump operation) in the FMU&apos;s resources folder" causality="parameter" variability="fixed" initial="exact">
      <String start="pvplus_360_pulsation.csv"/>
    </ScalarVariable>
    <!-- Index 90 -->
    <ScalarVariable name="pump.pulsation.table_motor" valueReference="89" description="Pulsation table file (motor operation) in the FMU&apos;s resources folder" causality="parameter" variability="fixed" initial="exact">
      <String start="pvplus_360_pulsation.csv"/>
    </ScalarVariable>
    <!-- Index 91 -->
    <ScalarVariable name="pump.machine.displacement_max" valueReference="90" description="Geometric displacement at the max swivel angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m3" displayUnit="cm3"/>
    </ScalarVariable>
    <!-- Index 92 -->
    <ScalarVariable name="pump.setting_piston_A.stroke" valueReference="91" description="Setting piston A travel between the max and min swivel angles" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- Index 93 -->
    <ScalarVariable name="pump.swivel_angle" valueReference="92" description="Swivel angle (swash plate or yoke)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 94 -->
    <ScalarVariable name="pump.swivel_velocity" valueReference="93" description="Swivel angular velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- Index 95 -->
    <ScalarVariable name="pump.displacement_fraction" valueReference="94" description="Displacement over maximum displacement (negative over centre)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- Index 96 -->
    <ScalarVariable name="pump.displacement" valueReference="95" description="Geometric displacement per revolution at the current swivel angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3" displayUnit="cm3"/>
    </ScalarVariable>
    <!-- Index 97 -->
    <ScalarVariable name="pump.Q_A" valueReference="96" description="Flow into the machine at port A" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3/s" displayUnit="L/min"/>
    </ScalarVariable>
    <!-- Index 98 -->
    <ScalarVariable name="pump.Q_B" valueReference="97" description="Flow into the machine at port B" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3/s" displayUnit="L/min"/>
    </ScalarVariable>
    <!-- Index 99 -->
    <ScalarVariable name="pump.Q_case" valueReference="98" description="Flow into the machine at the case drain (negative: leakage out, setting-chamber leakage included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3/s" displayUnit="L/min"/>
    </ScalarVariable>
    <!-- Index 100 -->
    <ScalarVariable name="pump.shaft_torque" valueReference="99" description="Torque applied by the shaft to the machine (positive: pump input)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 101 -->
    <ScalarVariable name="pump.setting_piston_A.position" valueReference="100" description="Setting piston travel from its position at the max swivel angle (LVDT signal)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- Index 102 -->
    <ScalarVariable name="pump.setting_piston_A.velocity" valueReference="101" description="Setting piston velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- Index 103 -->
    <ScalarVariable name="pump.setting_piston_A.force" valueReference="102" description="Net pressure force on the setting piston (scaled)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 104 -->
    <ScalarVariable name="pump.setting_piston_A.torque" valueReference="103" description="Torque of the setting piston on the swivel" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 105 -->
    <ScalarVariable name="pump.chamber_A.pressure" valueReference="104" description="Setting chamber pressure (absolute)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <!-- Index 106 -->
    <ScalarVariable name="pump.chamber_A.Q_leak" valueReference="105" description="Leakage from the setting chamber to the case (clearance leakage plus the lubrication orifice)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3/s" displayUnit="L/min"/>
    </ScalarVariable>
    <!-- Index 107 -->
    <ScalarVariable name="pump.chamber_A.volume" valueReference="106" description="Setting chamber volume (dead volume plus the piston&apos;s swept volume)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3" displayUnit="cm3"/>
    </ScalarVariable>
    <!-- Index 108 -->
    <ScalarVariable name="pump.chamber_A.void_volume" valueReference="107" description="Volume of the void (released air and vapour) in the chamber below fluid.p_release (valve mode; 0 while filled)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3" displayUnit="cm3"/>
    </ScalarVariable>
    <!-- Index 109 -->
    <ScalarVariable name="pump.chamber_A.oil_mass" valueReference="108" description="Oil mass in the setting chamber: rho(p) (volume - void_volume) (conserved but for the flows in and out)" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- Index 110 -->
    <ScalarVariable name="pump.valve.Q_supply" valueReference="109" description="Flow drawn from the control supply through the P edges (valve mode)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3/s" displayUnit="L/min"/>
    </ScalarVariable>
    <!-- Index 111 -->
    <ScalarVariable name="pump.valve.Q_tank" valueReference="110" description="Flow returned to tank through the T edges (valve mode)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3/s" displayUnit="L/min"/>
    </ScalarVariable>
    <!-- Index 112 -->
    <ScalarVariable name="pump.torque.setting_piston" valueReference="111" description="Torque of the setting pistons on the swivel" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 113 -->
    <ScalarVariable name="pump.torque.servo_spring" valueReference="112" description="Torque of the servo spring on the swivel" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 114 -->
    <ScalarVariable name="pump.torque.pumping_group" valueReference="113" description="Inertial torque of the pumping pistons on the swivel" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 115 -->
    <ScalarVariable name="pump.torque.pulsation" valueReference="114" description="Pressure-pulsation torque of the pumping pistons on the swivel (the table read at the speed; in pistons mode the chamber pressures against the case)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 116 -->
    <ScalarVariable name="pump.torque.active" valueReference="115" description="Sum of the active torques (setting pistons, spring, pumping group, pulsation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 117 -->
    <ScalarVariable name="pump.torque.friction" valueReference="116" description="Friction torque of the swivel bearing (stick reaction while stuck)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 118 -->
    <ScalarVariable name="pump.torque.stop_reaction" valueReference="117" description="Reaction torque of the end stops" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 119 -->
    <ScalarVariable name="pump.torque.resultant" valueReference="118" description="Resultant torque on the swivel (active + friction + stop)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 120 -->
    <ScalarVariable name="pump.torque.Mx" valueReference="119" description="Moment of the setting piston forces about the x axis (loads the swivel bearing; information)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 121 -->
    <ScalarVariable name="pump.torque.Mz" valueReference="120" description="Moment of the setting piston forces about the z axis (information)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 122 -->
    <ScalarVariable name="pump.swivel_inertia_effective" valueReference="121" description="Swivel inertia with the reflected piston masses" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <!-- Index 123 -->
    <ScalarVariable name="pump.shaft_angle" valueReference="122" description="Shaft angle of piston 1 from its bottom dead centre, in [0, 2 pi)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 124 -->
    <ScalarVariable name="pump.piston.pressure" valueReference="123" description="Pressure in the displacement chamber of piston 1 (at shaft_angle; absolute; pulsation = pistons, else 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <!-- Index 125 -->
    <ScalarVariable name="pump.Q_A_step" valueReference="124" description="Volume delivered into the machine at port A over the last communication step divided by the step (pulsation = pistons; in the other modes Q_A at the end of the last step; at the start the instantaneous Q_A); it does not follow inputs set between steps: connect this one, not Q_A, to a volume for exact volume accounting" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3/s" displayUnit="L/min"/>
    </ScalarVariable>
    <!-- Index 126 -->
    <ScalarVariable name="pump.Q_B_step" valueReference="125" description="Volume delivered into the machine at port B over the last communication step divided by the step (as Q_A_step)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3/s" displayUnit="L/min"/>
    </ScalarVariable>
    <!-- Index 127 -->
    <ScalarVariable name="pump.power.loss" valueReference="126" description="Power lost in the machine: friction and leakage (&gt;= 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <!-- Index 128 -->
    <ScalarVariable name="pump.power.loss_friction" valueReference="127" description="Shaft friction loss" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <!-- Index 129 -->
    <ScalarVariable name="pump.power.loss_leakage" valueReference="128" description="Internal and external leakage loss" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <!-- Index 130 -->
    <ScalarVariable name="pump.power.shaft" valueReference="129" description="Mechanical power into the machine at the shaft" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <!-- Index 131 -->
    <ScalarVariable name="pump.power.swivel" valueReference="130" description="Power the swivel side takes from the shaft and the ports beyond power.loss (shaft + port power - power.loss): the pulsation torque&apos;s work through the swivel flow, the setting pistons&apos; swept volumes, the pumping pistons&apos; inertia, less the setting-chamber leakage leaving at case pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <!-- Index 132 -->
    <ScalarVariable name="pump.swivel.bearing_load" valueReference="131" description="Load on the swivel bearing: the pumping pistons&apos; axial force, the setting pistons&apos; and servo spring&apos;s forces and the side moment over friction.bearing_span, magnitudes added" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 133 -->
    <ScalarVariable name="pump.torque.friction_limit" valueReference="132" description="Largest friction torque the swivel can hold at rest at this operating point (bearing stiction under its load plus the seals&apos; through their levers)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 134 -->
    <ScalarVariable name="pump.power.swivel_friction" valueReference="133" description="Power dissipated by the swivel bearing and the setting pistons&apos; seals (&gt;= 0; part of power.swivel)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <!-- Index 135 -->
    <ScalarVariable name="pump.swivel_state" valueReference="134" description="Swivel mode: 0 moving, 1 stuck (stiction), 2 at min stop, 3 at max stop" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- Index 136 -->
    <ScalarVariable name="pump.operating_mode" valueReference="135" description="1: pump (delivers into the higher-pressure port), -1: motor, 0: no flow" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- Index 137 -->
    <ScalarVariable name="mmc.spool.d" valueReference="136" description="Spool diameter (measuring face under system pressure)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.01" min="0.001" max="0.1"/>
    </ScalarVariable>
    <!-- Index 138 -->
    <ScalarVariable name="mmc.spool.mass" valueReference="137" description="Moving mass: spool plus a third of the spring masses" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0.025" min="0.0001" max="10.0"/>
    </ScalarVariable>
    <!-- Index 139 -->
    <ScalarVariable name="mmc.spool.damping" valueReference="138" description="Viscous damping of the spool beyond the shear in its clearance (spool.damping_shear) and its damping orifice (spool.damping_orifice)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="0.0" min="0.0" max="100000.0"/>
    </ScalarVariable>
    <!-- Index 140 -->
    <ScalarVariable name="mmc.spool.stroke" valueReference="139" description="Spool travel from the neutral stop to the far stop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0045" min="0.0001" max="0.05"/>
    </ScalarVariable>
    <!-- Index 141 -->
    <ScalarVariable name="mmc.spool.x_start" valueReference="140" description="Spool position at the start time, at most spool.stroke; negative: at rest in equilibrium with the start inputs" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.001" min="-0.001" max="0.05"/>
    </ScalarVariable>
    <!-- Index 142 -->
    <ScalarVariable name="mmc.spring1.k" valueReference="141" description="Rate of the small spring (acts over the whole travel)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" displayUnit="N/mm" start="30000.0" min="1.0" max="100000000.0"/>
    </ScalarVariable>
    <!-- Index 143 -->
    <ScalarVariable name="mmc.spring1.preload" valueReference="142" description="Force of the small spring at the neutral stop" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N" start="40.0" min="0.0" max="100000.0"/>
    </ScalarVariable>
    <!-- Index 144 -->
    <ScalarVariable name="mmc.spring2.k" valueReference="143" description="Rate of the larger spring, reached at the control position" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" displayUnit="N/mm" start="150000.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 145 -->
    <ScalarVariable name="mmc.control.dp" valueReference="144" description="Differential pressure across the spool at the control position (sets the control position)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="1499999.9999999998" min="100000.0" max="10000000.0"/>
    </ScalarVariable>
    <!-- Index 146 -->
    <ScalarVariable name="mmc.metering.w_PA" valueReference="145" description="Area gradient of the P-&gt;A edge (open area per spool travel)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.02" min="1e-5" max="1.0"/>
    </ScalarVariable>
    <!-- Index 147 -->
    <ScalarVariable name="mmc.metering.w_AT" valueReference="146" description="Area gradient of the A-&gt;T edge" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.02" min="1e-5" max="1.0"/>
    </ScalarVariable>
    <!-- Index 148 -->
    <ScalarVariable name="mmc.metering.overlap" valueReference="147" description="Overlap of each edge at the control position (negative: underlap, 0: zero lap)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="2e-5" min="-0.001" max="0.001"/>
    </ScalarVariable>
    <!-- Index 149 -->
    <ScalarVariable name="mmc.metering.area_max" valueReference="148" description="Largest open area of an edge (port bore)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m2" displayUnit="mm2" start="4e-5" min="1e-8" max="0.01"/>
    </ScalarVariable>
    <!-- Index 150 -->
    <ScalarVariable name="mmc.leak.conductance" valueReference="149" description="Laminar leakage conductance over each land (P-&gt;A and A-&gt;T), pi d c^3 / (12 mu L)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/(s.Pa)" displayUnit="(L/min)/bar" start="3.35e-14" min="0.0" max="1e-9"/>
    </ScalarVariable>
    <!-- Index 151 -->
    <ScalarVariable name="mmc.flow_force.jet_angle" valueReference="150" description="Jet angle of the steady flow force at the metering edges" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="1.2042771838760873" min="0.0" max="1.5707963267948966"/>
    </ScalarVariable>
    <!-- Index 152 -->
    <ScalarVariable name="mmc.flow_force.scale" valueReference="151" description="Scaling factor of the steady flow forces (0: off)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="1.0" min="0.0" max="3.0"/>
    </ScalarVariable>
    <!-- Index 153 -->
    <ScalarVariable name="mmc.fluid.Cd" valueReference="152" description="Discharge coefficient of the metering edges (the machine&apos;s chamber.Cd)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.7" min="0.1" max="1.0"/>
    </ScalarVariable>
    <!-- Index 154 -->
    <ScalarVariable name="mmc.fluid.rho" valueReference="153" description="Oil density (the machine&apos;s fluid.rho)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="870.0" min="500.0" max="1500.0"/>
    </ScalarVariable>
    <!-- Index 155 -->
    <ScalarVariable name="mmc.fluid.dp_transition" valueReference="154" description="Laminar-turbulent transition of the edges (the machine&apos;s chamber.dp_transition)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="20000.0" min="1.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- Index 156 -->
    <ScalarVariable name="mmc.stop.stiffness" valueReference="155" description="Contact stiffness of the spool end stops" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N/m" displayUnit="N/mm" start="100000000.0" min="10000.0" max="10000000000.0"/>
    </ScalarVariable>
    <!-- Index 157 -->
    <ScalarVariable name="mmc.stop.damping" valueReference="156" description="Contact damping of the spool end stops" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.s/m" start="3000.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- Index 158 -->
    <ScalarVariable name="mmc.spool.land_length" valueReference="157" description="Length of the spool lands sliding in the bore (the length of the sheared clearance)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.024" min="0.0" max="0.5"/>
    </ScalarVariable>
    <!-- Index 159 -->
    <ScalarVariable name="mmc.damping_orifice.d" valueReference="158" description="Diameter of the damping bore through which the spring chamber exchanges the oil the spool displaces with the pilot line (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0012" min="0.0" max="0.005"/>
    </ScalarVariable>
    <!-- Index 160 -->
    <ScalarVariable name="mmc.damping_orifice.length" valueReference="159" description="Length of the damping bore (laminar: Hagen-Poiseuille)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.005" min="0.0001" max="0.05"/>
    </ScalarVariable>
    <!-- Index 161 -->
    <ScalarVariable name="mmc.spool.clearance" valueReference="160" description="Radial clearance between the lands and the bore" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="8e-6" min="1e-7" max="0.001"/>
    </ScalarVariable>
    <!-- Index 162 -->
    <ScalarVariable name="mmc.flow_force.damping_length_PA" valueReference="161" description="Damping length of the transient flow force of the P-&gt;A edge: the axial length of the oil column in the spool annulus between the edge and the port it flows to; negative where the oil enters the annulus through the edge (the force then feeds the spool motion), positive where it flows towards the edge (it damps); 0: off" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.008" min="-0.1" max="0.1"/>
    </ScalarVariable>
    <!-- Index 163 -->
    <ScalarVariable name="mmc.flow_force.damping_length_AT" valueReference="162" description="Damping length of the transient flow force of the A-&gt;T edge (as flow_force.damping_length_PA; the oil leaving the annulus through the edge: positive, it damps)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="-0.003" min="-0.1" max="0.1"/>
    </ScalarVariable>
    <!-- Index 164 -->
    <ScalarVariable name="mmc.fluid.mu" valueReference="163" description="Dynamic viscosity of the oil in the spool clearance" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa.s" start="0.04" min="0.0001" max="10.0"/>
    </ScalarVariable>
    <!-- Index 165 -->
    <ScalarVariable name="mmc.spool.area" valueReference="164" description="Measuring area A_s = pi d^2 / 4" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m2" displayUnit="mm2"/>
    </ScalarVariable>
    <!-- Index 166 -->
    <ScalarVariable name="mmc.spool.x_control" valueReference="165" description="Control position: travel to the second spring, x_c = (dp A_s - F1) / k1" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- Index 167 -->
    <ScalarVariable name="mmc.control.regulation_offset" valueReference="166" description="Static offset of the regulated pressure above p_ref at the opening point of P-&gt;A, (k1 + k2) u / A_s" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <!-- Index 168 -->
    <ScalarVariable name="mmc.control.p_band" valueReference="167" description="Pressure rise from the opening point of P-&gt;A to full spool travel, (k1 + k2)(stroke - x_c - u) / A_s" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <!-- Index 169 -->
    <ScalarVariable name="mmc.spool.damping_shear" valueReference="168" description="Viscous damping of the shear in the spool clearance, mu pi d L / h (fluid.mu, spool.d, spool.land_length, spool.clearance)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <!-- Index 170 -->
    <ScalarVariable name="mmc.spool.damping_orifice" valueReference="169" description="Viscous damping of the spring chamber&apos;s damping bore: the spool displaces A_s v through it, laminar, so A_s^2 128 mu l / (pi d^4) (damping_orifice.d, .length, fluid.mu)" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <!-- Index 171 -->
    <ScalarVariable name="mmc.spool.damping_total" valueReference="170" description="Viscous damping of the spool: spool.damping_shear + spool.damping_orifice + spool.damping" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="N.s/m"/>
    </ScalarVariable>
    <!-- Index 172 -->
    <ScalarVariable name="mmc.valve.area_PA" valueReference="171" description="Open area P-&gt;A into the setting chamber (metering plus leakage equivalent); to the machine&apos;s valve.area_PA" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2" displayUnit="mm2"/>
    </ScalarVariable>
    <!-- Index 173 -->
    <ScalarVariable name="mmc.valve.area_AT" valueReference="172" description="Open area A-&gt;T from the setting chamber (metering plus leakage equivalent); to the machine&apos;s valve.area_AT" causality="output" variability="continuous" initial="calculated">
      <Real unit="m2" displayUnit="mm2"/>
    </ScalarVariable>
    <!-- Index 174 -->
    <ScalarVariable name="mmc.spool.position" valueReference="173" description="Spool travel from the neutral stop" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- Index 175 -->
    <ScalarVariable name="mmc.spool.velocity" valueReference="174" description="Spool velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- Index 176 -->
    <ScalarVariable name="mmc.spool.opening_PA" valueReference="175" description="Opening of the P-&gt;A edge (negative: A-&gt;T side, overlap subtracted)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- Index 177 -->
    <ScalarVariable name="mmc.p_spring" valueReference="176" description="Spring-chamber pressure, min(p_sys, max(p_ref - dp, p_tank))" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <!-- Index 178 -->
    <ScalarVariable name="mmc.force.hydraulic" valueReference="177" description="Pressure force on the spool, (p_sys - p_spring) A_s" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 179 -->
    <ScalarVariable name="mmc.force.spring" valueReference="178" description="Force of the two springs (negative: towards neutral)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 180 -->
    <ScalarVariable name="mmc.force.flow" valueReference="179" description="Steady flow force of the metering edges" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 181 -->
    <ScalarVariable name="mmc.power.loss" valueReference="180" description="Power dissipated by the spool damping and the stop contact" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <!-- Index 182 -->
    <ScalarVariable name="mmc.energy.stored" valueReference="181" description="Kinetic energy of the spool plus the energy of the springs and the stop contact" causality="output" variability="continuous" initial="calculated">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- Index 183 -->
    <ScalarVariable name="mmc.power.hydraulic" valueReference="182" description="Power of the pressure and flow forces on the spool, (force.hydraulic + force.flow) v" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <!-- Index 184 -->
    <ScalarVariable name="mmc.force.flow_transient" valueReference="183" description="Transient flow force of the metering edges (part of force.flow), -rho L_d dQ/dt at the spool velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 185 -->
    <ScalarVariable name="fmu.input_range" valueReference="184" description="What an input set outside its declared min/max does: error (the call fails, fmi2Error) or clamp (the input takes the nearest bound, fmi2Warning, logged once per input until it is back in range); NaN is always an error" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="InputRangePolicy" start="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="93" dependencies=""/>
      <Unknown index="94" dependencies=""/>
      <Unknown index="95" dependencies=""/>
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies="1 2 3 5"/>
      <Unknown index="98" dependencies="1 2 3 5"/>
      <Unknown index="99" dependencies="1 2 3"/>
      <Unknown index="100" dependencies="1 2 3 5"/>
      <Unknown index="101" dependencies=""/>
      <Unknown index="102" dependencies=""/>
      <Unknown index="103" dependencies="1 2 3"/>
      <Unknown index="104" dependencies="1 2 3"/>
      <Unknown index="105" dependencies=""/>
      <Unknown index="106" dependencies="3"/>
      <Unknown index="107" dependencies=""/>
      <Unknown index="108" dependencies=""/>
      <Unknown index="109" dependencies=""/>
      <Unknown index="110" dependencies="2 3"/>
      <Unknown index="111" dependencies="2 3"/>
      <Unknown index="112" dependencies="1 2 3 5"/>
      <Unknown index="113" dependencies=""/>
      <Unknown index="114" dependencies="5"/>
      <Unknown index="115" dependencies="1 2 3 5"/>
      <Unknown index="116" dependencies="1 2 3 5"/>
      <Unknown index="117" dependencies="1 2 3 5"/>
      <Unknown index="118" dependencies="1 2 3 5"/>
      <Unknown index="119" dependencies="1 2 3 5"/>
      <Unknown index="120" dependencies="1 2 3 5"/>
      <Unknown index="121" dependencies="1 2 3 5"/>
      <Unknown index="122" dependencies=""/>
      <Unknown index="123" dependencies=""/>
      <Unknown index="124" dependencies=""/>
      <Unknown index="125" dependencies=""/>
      <Unknown index="126" dependencies=""/>
      <Unknown index="127" dependencies="1 2 3 5"/>
      <Unknown index="128" dependencies="1 2 5"/>
      <Unknown index="129" dependencies="1 2 3 5"/>
      <Unknown index="130" dependencies="1 2 3 5"/>
      <Unknown index="131" dependencies="1 2 3 5"/>
      <Unknown index="132" dependencies="1 2 3 5"/>
      <Unknown index="133" dependencies="1 2 3 5"/>
      <Unknown index="134" dependencies="1 2 3 5"/>
      <Unknown index="135" dependencies=""/>
      <Unknown index="136" dependencies="1 2 5"/>
      <Unknown index="172" dependencies="2 3"/>
      <Unknown index="173" dependencies="2 3"/>
      <Unknown index="174" dependencies=""/>
      <Unknown index="175" dependencies=""/>
      <Unknown index="176" dependencies=""/>
      <Unknown index="177" dependencies="2 3 4"/>
      <Unknown index="178" dependencies="2 3 4"/>
      <Unknown index="179" dependencies=""/>
      <Unknown index="180" dependencies="2 3"/>
      <Unknown index="181" dependencies=""/>
      <Unknown index="182" dependencies=""/>
      <Unknown index="183" dependencies="2 3 4"/>
      <Unknown index="184" dependencies="2 3"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="91" dependencies="6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="92" dependencies="6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="93" dependencies="1 2 3 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="94" dependencies="1 2 3 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="95" dependencies="1 2 3 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="96" dependencies="1 2 3 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="97" dependencies="1 2 3 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="98" dependencies="1 2 3 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="99" dependencies="1 2 3 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="100" dependencies="1 2 3 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="101" dependencies="1 2 3 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="102" dependencies="1 2 3 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="103" dependencies="1 2 3 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="104" dependencies="1 2 3 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="105" dependencies="1 2 3 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="106" dependencies="1 2 3 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="107" dependencies="1 2 3 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="108" dependencies="1 2 3 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="109" dependencies="1 2 3 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="110" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="111" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="112" dependencies="1 2 3 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="113" dependencies="1 2 3 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="114" dependencies="1 2 3 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="115" dependencies="1 2 3 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="116" dependencies="1 2 3 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="117" dependencies="1 2 3 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="118" dependencies="1 2 3 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="119" dependencies="1 2 3 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="120" dependencies="1 2 3 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="121" dependencies="1 2 3 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="122" dependencies="1 2 3 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="123" dependencies="1 2 3 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="124" dependencies="1 2 3 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="125" dependencies="1 2 3 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="126" dependencies="1 2 3 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="127" dependencies="1 2 3 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="128" dependencies="1 2 3 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="129" dependencies="1 2 3 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="130" dependencies="1 2 3 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="131" dependencies="1 2 3 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="132" dependencies="1 2 3 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="133" dependencies="1 2 3 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="134" dependencies="1 2 3 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="135" dependencies="1 2 3 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="136" dependencies="1 2 3 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="165" dependencies="6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="166" dependencies="6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="167" dependencies="6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="168" dependencies="6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="169" dependencies="6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="170" dependencies="6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="171" dependencies="6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="172" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="173" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="174" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="175" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="176" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="177" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="178" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="179" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="180" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="181" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="182" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="183" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
      <Unknown index="184" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 82 83 84 85 86 87 88 89 90 137 138 139 140 141 142 143 144 145 146 147 148 149 150 151 152 153 154 155 156 157 158 159 160 161 162 163 164 185"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
