<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="V12-060" guid="{4b79394a-e118-952e-2850-6c22508fd847}" description="Bent-axis variable motor V12-060: setting piston acting through a pin on the yoke at angle thetas, bent-axis pumping group." author="the axial-piston-fmu contributors" version="0.1.0" copyright="Copyright (c) 2026 the axial-piston-fmu contributors" license="MIT OR Apache-2.0" generationTool="axial-piston-fmu 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <CoSimulation modelIdentifier="V12_060" needsExecutionTool="false" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="false" maxOutputDerivativeOrder="0" canRunAsynchronuously="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="false"/>
  <UnitDefinitions>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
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
    <Unit name="1">
      <BaseUnit/>
      <DisplayUnit name="%" factor="100.0"/>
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
    <Unit name="Pa">
      <BaseUnit kg="1" m="-1" s="-2"/>
      <DisplayUnit name="bar" factor="1e-5"/>
      <DisplayUnit name="MPa" factor="1e-6"/>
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
    <Unit name="m2">
      <BaseUnit m="2"/>
      <DisplayUnit name="mm2" factor="1000000.0"/>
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
  <DefaultExperiment startTime="0.0" stopTime="0.5" tolerance="1e-6" stepSize="0.0001"/>
  <ModelVariables>
    <!-- Index 1 -->
    <ScalarVariable name="module.setting_piston_A" valueReference="0" description="Connection mechanism of setting piston A (fed by setting chamber A) (module choice)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="setting_piston_A_choice" start="5"/>
    </ScalarVariable>
    <!-- Index 2 -->
    <ScalarVariable name="module.setting_piston_B" valueReference="1" description="Connection mechanism of setting piston B (module choice)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="setting_piston_B_choice" start="1"/>
    </ScalarVariable>
    <!-- Index 3 -->
    <ScalarVariable name="module.setting_piston_B_pressure" valueReference="2" description="What pressurises setting piston B (module choice)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="setting_piston_B_pressure_choice" start="1"/>
    </ScalarVariable>
    <!-- Index 4 -->
    <ScalarVariable name="module.servo_spring" valueReference="3" description="Connection mechanism of the servo spring (module choice)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="servo_spring_choice" start="2"/>
    </ScalarVariable>
    <!-- Index 5 -->
    <ScalarVariable name="module.pumping_group" valueReference="4" description="Pumping group kinematics (module choice)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="pumping_group_choice" start="2"/>
    </ScalarVariable>
    <!-- Index 6 -->
    <ScalarVariable name="module.control_mode" valueReference="5" description="How the setting chambers are driven (module choice)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="control_mode_choice" start="1"/>
    </ScalarVariable>
    <!-- Index 7 -->
    <ScalarVariable name="module.pulsation" valueReference="6" description="Pressure-pulsation torque (module choice)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="pulsation_choice" start="3"/>
    </ScalarVariable>
    <!-- Index 8 -->
    <ScalarVariable name="module.bias_pressure" valueReference="7" description="What pressurises the bias faces of the setting pistons (module choice)" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="bias_pressure_choice" start="2"/>
    </ScalarVariable>
    <!-- Index 9 -->
    <ScalarVariable name="swivel.beta_max" valueReference="8" description="Maximum swivel angle (end stop)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.6108652381980153" min="-0.7853981633974483" max="0.7853981633974483"/>
    </ScalarVariable>
    <!-- Index 10 -->
    <ScalarVariable name="swivel.beta_min" valueReference="9" description="Minimum swivel angle (end stop)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.11344640137963141" min="-0.7853981633974483" max="0.7853981633974483"/>
    </ScalarVariable>
    <!-- Index 11 -->
    <ScalarVariable name="swivel.beta_start" valueReference="10" description="Swivel angle at the start time; must lie between swivel.beta_min and swivel.beta_max (the end stops)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.6108652381980153" min="-0.7853981633974483" max="0.7853981633974483"/>
    </ScalarVariable>
    <!-- Index 12 -->
    <ScalarVariable name="swivel.velocity_start" valueReference="11" description="Swivel velocity at the start time" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0" min="-100.0" max="100.0"/>
    </ScalarVariable>
    <!-- Index 13 -->
    <ScalarVariable name="swivel.J" valueReference="12" description="Inertia of the swash plate (or yoke) about the swivel axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg.m2" start="0.0084" min="1e-7" max="10.0"/>
    </ScalarVariable>
    <!-- Index 14 -->
    <ScalarVariable name="friction.viscous" valueReference="13" description="Viscous friction coefficient of the swivel bearing" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m.s/rad" start="0.308" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <!-- Index 15 -->
    <ScalarVariable name="friction.coulomb" valueReference="14" description="Coulomb friction torque of the swivel bearing" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m" start="1.23" min="0.0" max="100000.0"/>
    </ScalarVariable>
    <!-- Index 16 -->
    <ScalarVariable name="friction.stiction" valueReference="15" description="Stiction (breakaway) torque of the swivel bearing" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.m" start="1.85" min="0.0" max="100000.0"/>
    </ScalarVariable>
    <!-- Index 17 -->
    <ScalarVariable name="friction.stick_band" valueReference="16" description="Karnopp stick band: below this speed a decelerating swivel sticks" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.008726646259971648" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- Index 18 -->
    <ScalarVariable name="setting_piston_A.lact" valueReference="17" description="Distance from the swivel axis along the shaft axis to where the piston axis crosses it" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.102" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <!-- Index 19 -->
    <ScalarVariable name="setting_piston_A.thetas" valueReference="18" description="Inclination of the piston axis from the normal to the shaft axis (0: V14)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.17453292519943295" min="-1.39" max="1.39"/>
    </ScalarVariable>
    <!-- Index 20 -->
    <ScalarVariable name="setting_piston_A.lpin" valueReference="19" description="Pin length between its joint centres" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.058" min="0.001" max="1.0"/>
    </ScalarVariable>
    <!-- Index 21 -->
    <ScalarVariable name="setting_piston_A.lyoke" valueReference="20" description="Yoke joint of the pin at zero angle, along the barrel axis from the swivel axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.094" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <!-- Index 22 -->
    <ScalarVariable name="setting_piston_A.hyoke" valueReference="21" description="Yoke joint of the pin at zero angle, off the barrel axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <!-- Index 23 -->
    <ScalarVariable name="setting_piston_A.branch" valueReference="22" description="Assembly branch of the pin: +1 pulled along the piston axis, -1 pushed" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.0" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <!-- Index 24 -->
    <ScalarVariable name="setting_piston_A.xmin" valueReference="23" description="Setting piston travel at its reference angle (most retracted)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0" min="-1.0" max="1.0"/>
    </ScalarVariable>
    <!-- Index 25 -->
    <ScalarVariable name="setting_piston_A.mass" valueReference="24" description="Mass of the setting piston and its link (lumped on the piston)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0.273" min="0.0" max="100.0"/>
    </ScalarVariable>
    <!-- Index 26 -->
    <ScalarVariable name="setting_piston_A.d_control" valueReference="25" description="Diameter of the piston face under its pressure (setting chamber or system pressure)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0245" min="0.001" max="0.5"/>
    </ScalarVariable>
    <!-- Index 27 -->
    <ScalarVariable name="setting_piston_A.d_bias" valueReference="26" description="Diameter of an opposing face under system pressure (port B); 0: none" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0147" min="0.0" max="0.5"/>
    </ScalarVariable>
    <!-- Index 28 -->
    <ScalarVariable name="chamber_A.dead_volume" valueReference="27" description="Setting chamber volume at zero piston travel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" displayUnit="cm3" start="8.333e-6" min="1e-8" max="0.01"/>
    </ScalarVariable>
    <!-- Index 29 -->
    <ScalarVariable name="chamber_A.leak_conductance" valueReference="28" description="Laminar clearance leakage from the chamber to the case" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/(s.Pa)" displayUnit="(L/min)/bar" start="5.503e-14" min="0.0" max="1e-8"/>
    </ScalarVariable>
    <!-- Index 30 -->
    <ScalarVariable name="chamber_A.lubrication_d" valueReference="29" description="Diameter of a lubrication orifice from the chamber to the case (sharp-edged, the metering edges&apos; Cd; 0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.0" min="0.0" max="0.005"/>
    </ScalarVariable>
    <!-- Index 31 -->
    <ScalarVariable name="chamber_A.p_start" valueReference="30" description="Chamber pressure at the start time (valve mode)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="99999.99999999999" min="0.0" max="100000000.0"/>
    </ScalarVariable>
    <!-- Index 32 -->
    <ScalarVariable name="fluid.K_oil" valueReference="31" description="Bulk modulus of the oil without air (with the wall compliance folded in)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="1599999999.9999998" min="10000000.0" max="10000000000.0"/>
    </ScalarVariable>
    <!-- Index 33 -->
    <ScalarVariable name="fluid.air_ratio" valueReference="32" description="Volume of free (entrained) air per volume of oil at the reference pressure fluid.p_air_ref" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.001" min="0.0" max="0.2"/>
    </ScalarVariable>
    <!-- Index 34 -->
    <ScalarVariable name="fluid.p_air_ref" valueReference="33" description="Reference pressure of the free-air ratio (absolute)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="100000.0" min="10000.0" max="10000000.0"/>
    </ScalarVariable>
    <!-- Index 35 -->
    <ScalarVariable name="fluid.n_air" valueReference="34" description="Polytropic index of the free air (1 isothermal, 1.4 adiabatic)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="1.0" min="1.0" max="1.4"/>
    </ScalarVariable>
    <!-- Index 36 -->
    <ScalarVariable name="fluid.p_release" valueReference="35" description="Release (cavitation) pressure: below it the chamber holds a void at this pressure (absolute)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="10000.0" min="1.0" max="90000.0"/>
    </ScalarVariable>
    <!-- Index 37 -->
    <ScalarVariable name="fluid.rho" valueReference="36" description="Density of the oil (without air) at the reference pressure fluid.p_air_ref" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg/m3" start="870.0" min="500.0" max="1500.0"/>
    </ScalarVariable>
    <!-- Index 38 -->
    <ScalarVariable name="chamber.Cd" valueReference="37" description="Discharge coefficient of the metering edges" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.7" min="0.1" max="1.0"/>
    </ScalarVariable>
    <!-- Index 39 -->
    <ScalarVariable name="chamber.dp_transition" valueReference="38" description="Pressure drop of the laminar-turbulent transition of the metering edges" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="20000.0" min="1.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- Index 40 -->
    <ScalarVariable name="pumping_group.z" valueReference="39" description="Number of pistons" causality="parameter" variability="fixed" initial="exact">
      <Integer start="9" min="1" max="15"/>
    </ScalarVariable>
    <!-- Index 41 -->
    <ScalarVariable name="pumping_group.Rf" valueReference="40" description="Pitch radius of the piston ball joints in the drive flange" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.028904" min="0.001" max="0.5"/>
    </ScalarVariable>
    <!-- Index 42 -->
    <ScalarVariable name="pumping_group.Rb" valueReference="41" description="Pitch radius of the piston bores in the cylinder barrel" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.02629" min="0.001" max="0.5"/>
    </ScalarVariable>
    <!-- Index 43 -->
    <ScalarVariable name="pumping_group.d_piston" valueReference="42" description="Piston diameter" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.016" min="0.001" max="0.2"/>
    </ScalarVariable>
    <!-- Index 44 -->
    <ScalarVariable name="pumping_group.mp" valueReference="43" description="Mass of one piston" causality="parameter" variability="fixed" initial="exact">
      <Real unit="kg" start="0.045" min="0.0" max="10.0"/>
    </ScalarVariable>
    <!-- Index 45 -->
    <ScalarVariable name="pumping_group.lp" valueReference="44" description="Piston length, ball centre to head centre" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.04" min="0.001" max="1.0"/>
    </ScalarVariable>
    <!-- Index 46 -->
    <ScalarVariable name="pumping_group.cgheight" valueReference="45" description="Centre of gravity from the ball centre along the piston axis" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.022" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- Index 47 -->
    <ScalarVariable name="machine.displacement_catalogue" valueReference="46" description="Catalogue maximum displacement per revolution" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" displayUnit="cm3" start="6e-5" min="1e-7" max="0.01"/>
    </ScalarVariable>
    <!-- Index 48 -->
    <ScalarVariable name="machine.pressure_rated" valueReference="47" description="Rated (continuous) pressure; above it a warning is logged" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="42000000.0" min="100000.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 49 -->
    <ScalarVariable name="machine.speed_rated" valueReference="48" description="Rated maximum shaft speed; above it a warning is logged" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" start="418.87902047863906" min="1.0" max="2000.0"/>
    </ScalarVariable>
    <!-- Index 50 -->
    <ScalarVariable name="machine.speed_min" valueReference="49" description="Rated minimum shaft speed (negative: reverse rotation is rated); below it a warning is logged" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" start="-418.87902047863906" min="-2000.0" max="2000.0"/>
    </ScalarVariable>
    <!-- Index 51 -->
    <ScalarVariable name="losses.leak_internal" valueReference="50" description="Cross-port laminar leakage coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/(s.Pa)" displayUnit="(L/min)/bar" start="2.421e-12" min="0.0" max="1e-9"/>
    </ScalarVariable>
    <!-- Index 52 -->
    <ScalarVariable name="losses.leak_external" valueReference="51" description="Leakage coefficient of each port to the case drain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3/(s.Pa)" displayUnit="(L/min)/bar" start="1.211e-12" min="0.0" max="1e-9"/>
    </ScalarVariable>
    <!-- Index 53 -->
    <ScalarVariable name="losses.compression_volume" valueReference="52" description="Dead volume compressed per revolution (compressibility flow loss)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m3" displayUnit="cm3" start="1.667e-5" min="0.0" max="0.01"/>
    </ScalarVariable>
    <!-- Index 54 -->
    <ScalarVariable name="losses.friction_viscous" valueReference="53" description="Viscous shaft friction coefficient" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m.s/rad" start="0.008333" min="0.0" max="100.0"/>
    </ScalarVariable>
    <!-- Index 55 -->
    <ScalarVariable name="losses.friction_coulomb" valueReference="54" description="Constant Coulomb shaft friction torque" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0.8333" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <!-- Index 56 -->
    <ScalarVariable name="losses.friction_pressure" valueReference="55" description="Pressure-dependent shaft friction: torque = value * Vmax * |pB - pA| / (2 pi)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.01" min="0.0" max="0.5"/>
    </ScalarVariable>
    <!-- Index 57 -->
    <ScalarVariable name="losses.speed_smoothing" valueReference="56" description="Speed scale of the shaft&apos;s standstill region: the dry friction fades in over it and its Stribeck rise towards the breakaway torque decays with it" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad/s" displayUnit="rpm" start="1.0" min="0.001" max="100.0"/>
    </ScalarVariable>
    <!-- Index 58 -->
    <ScalarVariable name="scale.setting_piston" valueReference="57" description="Scaling factor of the setting piston forces (tuning; the thesis allows +/-3 %)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="1.0" min="0.5" max="1.5"/>
    </ScalarVariable>
    <!-- Index 59 -->
    <ScalarVariable name="scale.servo_spring" valueReference="58" description="Scaling factor of the servo spring force (tuning; the thesis allows +/-3 %)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="1.0" min="0.5" max="1.5"/>
    </ScalarVariable>
    <!-- Index 60 -->
    <ScalarVariable name="scale.pumping_group" valueReference="59" description="Scaling factor of the pumping-group inertial torque (tuning; the thesis allows +/-3 %)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="1.0" min="0.5" max="1.5"/>
    </ScalarVariable>
    <!-- Index 61 -->
    <ScalarVariable name="scale.pulsation" valueReference="60" description="Scaling factor of the pressure-pulsation torque (tuning; the thesis allows +/-3 %)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="1.0" min="0.5" max="1.5"/>
    </ScalarVariable>
    <!-- Index 62 -->
    <ScalarVariable name="valve_plate.port_width" valueReference="61" description="Angular width of the cylinder port on the valve-plate face" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.4188790204786391" min="0.017453292519943295" max="1.0471975511965976"/>
    </ScalarVariable>
    <!-- Index 63 -->
    <ScalarVariable name="valve_plate.land" valueReference="62" description="Angular width of the land between the kidneys at each dead centre (wider than the port: positive overlap)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.4886921905584123" min="0.017453292519943295" max="1.5707963267948966"/>
    </ScalarVariable>
    <!-- Index 64 -->
    <ScalarVariable name="valve_plate.index" valueReference="63" description="Rotation of both kidneys in the direction of rotation (positive: pre-compression of a pump at positive speed)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.0" min="-0.3490658503988659" max="0.3490658503988659"/>
    </ScalarVariable>
    <!-- Index 65 -->
    <ScalarVariable name="valve_plate.groove_length" valueReference="64" description="Angular length of the V relief groove ahead of each kidney&apos;s leading edge" causality="parameter" variability="fixed" initial="exact">
      <Real unit="rad" displayUnit="deg" start="0.13962634015954636" min="0.0" max="0.5235987755982988"/>
    </ScalarVariable>
    <!-- Index 66 -->
    <ScalarVariable name="valve_plate.groove_area_ratio" valueReference="65" description="Flow area of a relief groove at the kidney edge over the piston area" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.005" min="0.0" max="0.5"/>
    </ScalarVariable>
    <!-- Index 67 -->
    <ScalarVariable name="valve_plate.port_area_ratio" valueReference="66" description="Flow area of a fully open cylinder port over the piston area" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.4" min="0.01" max="2.0"/>
    </ScalarVariable>
    <!-- Index 68 -->
    <ScalarVariable name="friction.stribeck_speed" valueReference="67" description="Stribeck speed: moving, the dry friction falls from stiction to Coulomb as exp(-(v/v_s)^2); 0: no Stribeck curve" causality="parameter" variability="tunable" initial="exact">
      <Real unit="rad/s" displayUnit="deg/s" start="0.0" min="0.0" max="10.0"/>
    </ScalarVariable>
    <!-- Index 69 -->
    <ScalarVariable name="friction.bearing_radius" valueReference="68" description="Friction radius of the swivel bearing (the load-dependent friction torque is mu * radius * load)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.05" min="0.001" max="1.0"/>
    </ScalarVariable>
    <!-- Index 70 -->
    <ScalarVariable name="friction.mu_coulomb" valueReference="69" description="Coulomb friction coefficient of the swivel bearing under its load (added to friction.coulomb)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="0.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- Index 71 -->
    <ScalarVariable name="friction.mu_stiction" valueReference="70" description="Static friction coefficient of the swivel bearing under its load (added to friction.stiction)" causality="parameter" variability="tunable" initial="exact">
      <Real unit="1" start="0.0" min="0.0" max="1.0"/>
    </ScalarVariable>
    <!-- Index 72 -->
    <ScalarVariable name="friction.bearing_span" valueReference="71" description="Distance between the two swivel bearings: the setting forces&apos; side moment Mx loads each with |Mx| / span" causality="parameter" variability="fixed" initial="exact">
      <Real unit="m" displayUnit="mm" start="0.1" min="0.001" max="2.0"/>
    </ScalarVariable>
    <!-- Index 73 -->
    <ScalarVariable name="shuttle.dp_smooth" valueReference="72" description="Pressure difference over which the shuttle valve&apos;s selection of the higher port is smoothed (the bias pressure lies at most half of it above the higher port)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="Pa" displayUnit="bar" start="100000.0" min="1.0" max="10000000.0"/>
    </ScalarVariable>
    <!-- Index 74 -->
    <ScalarVariable name="setting_piston_A.seal_coulomb" valueReference="73" description="Coulomb force of the setting piston&apos;s seal and guide" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0.0" min="0.0" max="100000.0"/>
    </ScalarVariable>
    <!-- Index 75 -->
    <ScalarVariable name="setting_piston_A.seal_stiction" valueReference="74" description="Stiction (breakaway) force of the setting piston&apos;s seal and guide" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N" start="0.0" min="0.0" max="100000.0"/>
    </ScalarVariable>
    <!-- Index 76 -->
    <ScalarVariable name="setting_piston_A.seal_viscous" valueReference="75" description="Viscous friction coefficient of the setting piston&apos;s seal and guide" causality="parameter" variability="tunable" initial="exact">
      <Real unit="N.s/m" start="860.0" min="0.0" max="1000000.0"/>
    </ScalarVariable>
    <!-- Index 77 -->
    <ScalarVariable name="setting_piston_A.seal_pressure" valueReference="76" description="Growth of the seal&apos;s Coulomb and stiction force per pascal it holds (piston pressure minus case)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0" min="0.0" max="0.001"/>
    </ScalarVariable>
    <!-- Index 78 -->
    <ScalarVariable name="losses.friction_breakaway" valueReference="77" description="Constant part of the shaft&apos;s breakaway (starting) friction torque T_b0; the breakaway torque is never below the Coulomb torque" causality="parameter" variability="fixed" initial="exact">
      <Real unit="N.m" start="0.0" min="0.0" max="10000.0"/>
    </ScalarVariable>
    <!-- Index 79 -->
    <ScalarVariable name="losses.friction_breakaway_pressure" valueReference="78" description="Pressure-dependent breakaway friction: T_b = max(T_c, friction_breakaway + value * Vmax * |pB - pA| / (2 pi))" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1" start="0.0" min="0.0" max="0.5"/>
    </ScalarVariable>
    <!-- Index 80 -->
    <ScalarVariable name="pulsation.table" valueReference="79" description="Pulsation table file (pump operation) in the FMU&apos;s resources folder" causality="parameter" variability="fixed" initial="exact">
      <String start="v12_060_pulsation.csv"/>
    </ScalarVariable>
    <!-- Index 81 -->
    <ScalarVariable name="pulsation.table_motor" valueReference="80" description="Pulsation table file (motor operation) in the FMU&apos;s resources folder" causality="parameter" variability="fixed" initial="exact">
      <String start="v12_060_pulsation.csv"/>
    </ScalarVariable>
    <!-- Index 82 -->
    <ScalarVariable name="machine.displacement_max" valueReference="81" description="Geometric displacement at the max swivel angle" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m3" displayUnit="cm3"/>
    </ScalarVariable>
    <!-- Index 83 -->
    <ScalarVariable name="setting_piston_A.stroke" valueReference="82" description="Setting piston A travel between the max and min swivel angles" causality="calculatedParameter" variability="fixed" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- Index 84 -->
    <ScalarVariable name="shaft_speed" valueReference="83" description="Shaft speed" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="rpm" start="157.07963267948966" min="-2000.0" max="2000.0"/>
    </ScalarVariable>
    <!-- Index 85 -->
    <ScalarVariable name="p_A" valueReference="84" description="Pressure at port A (absolute)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="100000.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 86 -->
    <ScalarVariable name="p_B" valueReference="85" description="Pressure at port B (absolute)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="100000.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 87 -->
    <ScalarVariable name="p_case" valueReference="86" description="Case drain pressure (absolute)" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="100000.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 88 -->
    <ScalarVariable name="chamber_A.p_measured" valueReference="87" description="Setting chamber A pressure (absolute), used in control_mode = measured_pressure" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="100000.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 89 -->
    <ScalarVariable name="valve.area_PA" valueReference="88" description="Open area of the P-&gt;A metering edge into setting chamber A, used in control_mode = valve" causality="input" variability="continuous">
      <Real unit="m2" displayUnit="mm2" start="0.0" min="0.0" max="0.01"/>
    </ScalarVariable>
    <!-- Index 90 -->
    <ScalarVariable name="valve.area_AT" valueReference="89" description="Open area of the A-&gt;T metering edge from setting chamber A, used in control_mode = valve" causality="input" variability="continuous">
      <Real unit="m2" displayUnit="mm2" start="0.0" min="0.0" max="0.01"/>
    </ScalarVariable>
    <!-- Index 91 -->
    <ScalarVariable name="valve.p_supply" valueReference="90" description="Control supply pressure at the P edges (absolute), used in control_mode = valve" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="100000.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 92 -->
    <ScalarVariable name="valve.p_tank" valueReference="91" description="Tank pressure at the T edges (absolute), used in control_mode = valve" causality="input" variability="continuous">
      <Real unit="Pa" displayUnit="bar" start="100000.0" min="0.0" max="1000000000.0"/>
    </ScalarVariable>
    <!-- Index 93 -->
    <ScalarVariable name="swivel_angle" valueReference="92" description="Swivel angle (swash plate or yoke)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 94 -->
    <ScalarVariable name="swivel_velocity" valueReference="93" description="Swivel angular velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad/s" displayUnit="deg/s"/>
    </ScalarVariable>
    <!-- Index 95 -->
    <ScalarVariable name="displacement_fraction" valueReference="94" description="Displacement over maximum displacement (negative over centre)" causality="output" variability="continuous" initial="calculated">
      <Real unit="1"/>
    </ScalarVariable>
    <!-- Index 96 -->
    <ScalarVariable name="displacement" valueReference="95" description="Geometric displacement per revolution at the current swivel angle" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3" displayUnit="cm3"/>
    </ScalarVariable>
    <!-- Index 97 -->
    <ScalarVariable name="Q_A" valueReference="96" description="Flow into the machine at port A" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3/s" displayUnit="L/min"/>
    </ScalarVariable>
    <!-- Index 98 -->
    <ScalarVariable name="Q_B" valueReference="97" description="Flow into the machine at port B" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3/s" displayUnit="L/min"/>
    </ScalarVariable>
    <!-- Index 99 -->
    <ScalarVariable name="Q_case" valueReference="98" description="Flow into the machine at the case drain (negative: leakage out, setting-chamber leakage included)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3/s" displayUnit="L/min"/>
    </ScalarVariable>
    <!-- Index 100 -->
    <ScalarVariable name="shaft_torque" valueReference="99" description="Torque applied by the shaft to the machine (positive: pump input)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 101 -->
    <ScalarVariable name="setting_piston_A.position" valueReference="100" description="Setting piston travel from its position at the max swivel angle (LVDT signal)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- Index 102 -->
    <ScalarVariable name="setting_piston_A.velocity" valueReference="101" description="Setting piston velocity" causality="output" variability="continuous" initial="calculated">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- Index 103 -->
    <ScalarVariable name="setting_piston_A.force" valueReference="102" description="Net pressure force on the setting piston (scaled)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 104 -->
    <ScalarVariable name="setting_piston_A.torque" valueReference="103" description="Torque of the setting piston on the swivel" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 105 -->
    <ScalarVariable name="chamber_A.pressure" valueReference="104" description="Setting chamber pressure (absolute)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <!-- Index 106 -->
    <ScalarVariable name="chamber_A.Q_leak" valueReference="105" description="Leakage from the setting chamber to the case (clearance leakage plus the lubrication orifice)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3/s" displayUnit="L/min"/>
    </ScalarVariable>
    <!-- Index 107 -->
    <ScalarVariable name="chamber_A.volume" valueReference="106" description="Setting chamber volume (dead volume plus the piston&apos;s swept volume)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3" displayUnit="cm3"/>
    </ScalarVariable>
    <!-- Index 108 -->
    <ScalarVariable name="chamber_A.void_volume" valueReference="107" description="Volume of the void (released air and vapour) in the chamber below fluid.p_release (valve mode; 0 while filled)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3" displayUnit="cm3"/>
    </ScalarVariable>
    <!-- Index 109 -->
    <ScalarVariable name="chamber_A.oil_mass" valueReference="108" description="Oil mass in the setting chamber: rho(p) (volume - void_volume) (conserved but for the flows in and out)" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg"/>
    </ScalarVariable>
    <!-- Index 110 -->
    <ScalarVariable name="valve.Q_supply" valueReference="109" description="Flow drawn from the control supply through the P edges (valve mode)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3/s" displayUnit="L/min"/>
    </ScalarVariable>
    <!-- Index 111 -->
    <ScalarVariable name="valve.Q_tank" valueReference="110" description="Flow returned to tank through the T edges (valve mode)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3/s" displayUnit="L/min"/>
    </ScalarVariable>
    <!-- Index 112 -->
    <ScalarVariable name="torque.setting_piston" valueReference="111" description="Torque of the setting pistons on the swivel" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 113 -->
    <ScalarVariable name="torque.servo_spring" valueReference="112" description="Torque of the servo spring on the swivel" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 114 -->
    <ScalarVariable name="torque.pumping_group" valueReference="113" description="Inertial torque of the pumping pistons on the swivel" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 115 -->
    <ScalarVariable name="torque.pulsation" valueReference="114" description="Pressure-pulsation torque of the pumping pistons on the swivel (the table read at the speed; in pistons mode the chamber pressures against the case)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 116 -->
    <ScalarVariable name="torque.active" valueReference="115" description="Sum of the active torques (setting pistons, spring, pumping group, pulsation)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 117 -->
    <ScalarVariable name="torque.friction" valueReference="116" description="Friction torque of the swivel bearing (stick reaction while stuck)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 118 -->
    <ScalarVariable name="torque.stop_reaction" valueReference="117" description="Reaction torque of the end stops" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 119 -->
    <ScalarVariable name="torque.resultant" valueReference="118" description="Resultant torque on the swivel (active + friction + stop)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 120 -->
    <ScalarVariable name="torque.Mx" valueReference="119" description="Moment of the setting piston forces about the x axis (loads the swivel bearing; information)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 121 -->
    <ScalarVariable name="torque.Mz" valueReference="120" description="Moment of the setting piston forces about the z axis (information)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 122 -->
    <ScalarVariable name="swivel_inertia_effective" valueReference="121" description="Swivel inertia with the reflected piston masses" causality="output" variability="continuous" initial="calculated">
      <Real unit="kg.m2"/>
    </ScalarVariable>
    <!-- Index 123 -->
    <ScalarVariable name="shaft_angle" valueReference="122" description="Shaft angle of piston 1 from its bottom dead centre, in [0, 2 pi)" causality="output" variability="continuous" initial="calculated">
      <Real unit="rad" displayUnit="deg"/>
    </ScalarVariable>
    <!-- Index 124 -->
    <ScalarVariable name="piston.pressure" valueReference="123" description="Pressure in the displacement chamber of piston 1 (at shaft_angle; absolute; pulsation = pistons, else 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="Pa" displayUnit="bar"/>
    </ScalarVariable>
    <!-- Index 125 -->
    <ScalarVariable name="Q_A_step" valueReference="124" description="Volume delivered into the machine at port A over the last communication step divided by the step (pulsation = pistons; in the other modes Q_A at the end of the last step; at the start the instantaneous Q_A); it does not follow inputs set between steps: connect this one, not Q_A, to a volume for exact volume accounting" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3/s" displayUnit="L/min"/>
    </ScalarVariable>
    <!-- Index 126 -->
    <ScalarVariable name="Q_B_step" valueReference="125" description="Volume delivered into the machine at port B over the last communication step divided by the step (as Q_A_step)" causality="output" variability="continuous" initial="calculated">
      <Real unit="m3/s" displayUnit="L/min"/>
    </ScalarVariable>
    <!-- Index 127 -->
    <ScalarVariable name="power.loss" valueReference="126" description="Power lost in the machine: friction and leakage (&gt;= 0)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <!-- Index 128 -->
    <ScalarVariable name="power.loss_friction" valueReference="127" description="Shaft friction loss" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <!-- Index 129 -->
    <ScalarVariable name="power.loss_leakage" valueReference="128" description="Internal and external leakage loss" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <!-- Index 130 -->
    <ScalarVariable name="power.shaft" valueReference="129" description="Mechanical power into the machine at the shaft" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <!-- Index 131 -->
    <ScalarVariable name="power.swivel" valueReference="130" description="Power the swivel side takes from the shaft and the ports beyond power.loss (shaft + port power - power.loss): the pulsation torque&apos;s work through the swivel flow, the setting pistons&apos; swept volumes, the pumping pistons&apos; inertia, less the setting-chamber leakage leaving at case pressure" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <!-- Index 132 -->
    <ScalarVariable name="swivel.bearing_load" valueReference="131" description="Load on the swivel bearing: the pumping pistons&apos; axial force, the setting pistons&apos; and servo spring&apos;s forces and the side moment over friction.bearing_span, magnitudes added" causality="output" variability="continuous" initial="calculated">
      <Real unit="N"/>
    </ScalarVariable>
    <!-- Index 133 -->
    <ScalarVariable name="torque.friction_limit" valueReference="132" description="Largest friction torque the swivel can hold at rest at this operating point (bearing stiction under its load plus the seals&apos; through their levers)" causality="output" variability="continuous" initial="calculated">
      <Real unit="N.m"/>
    </ScalarVariable>
    <!-- Index 134 -->
    <ScalarVariable name="power.swivel_friction" valueReference="133" description="Power dissipated by the swivel bearing and the setting pistons&apos; seals (&gt;= 0; part of power.swivel)" causality="output" variability="continuous" initial="calculated">
      <Real unit="W" displayUnit="kW"/>
    </ScalarVariable>
    <!-- Index 135 -->
    <ScalarVariable name="swivel_state" valueReference="134" description="Swivel mode: 0 moving, 1 stuck (stiction), 2 at min stop, 3 at max stop" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- Index 136 -->
    <ScalarVariable name="operating_mode" valueReference="135" description="1: pump (delivers into the higher-pressure port), -1: motor, 0: no flow" causality="output" variability="discrete" initial="calculated">
      <Integer/>
    </ScalarVariable>
    <!-- Index 137 -->
    <ScalarVariable name="fmu.input_range" valueReference="136" description="What an input set outside its declared min/max does: error (the call fails, fmi2Error) or clamp (the input takes the nearest bound, fmi2Warning, logged once per input until it is back in range); NaN is always an error" causality="parameter" variability="fixed" initial="exact">
      <Enumeration declaredType="InputRangePolicy" start="1"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="93" dependencies=""/>
      <Unknown index="94" dependencies=""/>
      <Unknown index="95" dependencies=""/>
      <Unknown index="96" dependencies=""/>
      <Unknown index="97" dependencies="84 85 86 87"/>
      <Unknown index="98" dependencies="84 85 86 87"/>
      <Unknown index="99" dependencies="85 86 87 88"/>
      <Unknown index="100" dependencies="84 85 86 87 88"/>
      <Unknown index="101" dependencies=""/>
      <Unknown index="102" dependencies=""/>
      <Unknown index="103" dependencies="85 86 87 88"/>
      <Unknown index="104" dependencies="85 86 87 88"/>
      <Unknown index="105" dependencies="88"/>
      <Unknown index="106" dependencies="87 88"/>
      <Unknown index="107" dependencies=""/>
      <Unknown index="108" dependencies=""/>
      <Unknown index="109" dependencies="88"/>
      <Unknown index="110" dependencies="89 90 91 92"/>
      <Unknown index="111" dependencies="89 90 91 92"/>
      <Unknown index="112" dependencies="84 85 86 87 88"/>
      <Unknown index="113" dependencies=""/>
      <Unknown index="114" dependencies="84"/>
      <Unknown index="115" dependencies="84 85 86 87"/>
      <Unknown index="116" dependencies="84 85 86 87 88"/>
      <Unknown index="117" dependencies="84 85 86 87 88"/>
      <Unknown index="118" dependencies="84 85 86 87 88"/>
      <Unknown index="119" dependencies="84 85 86 87 88"/>
      <Unknown index="120" dependencies="84 85 86 87 88"/>
      <Unknown index="121" dependencies="84 85 86 87 88"/>
      <Unknown index="122" dependencies=""/>
      <Unknown index="123" dependencies=""/>
      <Unknown index="124" dependencies=""/>
      <Unknown index="125" dependencies=""/>
      <Unknown index="126" dependencies=""/>
      <Unknown index="127" dependencies="84 85 86 87"/>
      <Unknown index="128" dependencies="84 85 86"/>
      <Unknown index="129" dependencies="84 85 86 87"/>
      <Unknown index="130" dependencies="84 85 86 87 88"/>
      <Unknown index="131" dependencies="84 85 86 87 88"/>
      <Unknown index="132" dependencies="84 85 86 87 88"/>
      <Unknown index="133" dependencies="84 85 86 87 88"/>
      <Unknown index="134" dependencies="84 85 86 87 88"/>
      <Unknown index="135" dependencies=""/>
      <Unknown index="136" dependencies="84 85 86"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="82" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 137"/>
      <Unknown index="83" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 137"/>
      <Unknown index="93" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 84 85 86 87 88 137"/>
      <Unknown index="94" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 84 85 86 87 88 137"/>
      <Unknown index="95" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 84 85 86 87 88 137"/>
      <Unknown index="96" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 84 85 86 87 88 137"/>
      <Unknown index="97" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 84 85 86 87 88 137"/>
      <Unknown index="98" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 84 85 86 87 88 137"/>
      <Unknown index="99" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 84 85 86 87 88 137"/>
      <Unknown index="100" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 84 85 86 87 88 137"/>
      <Unknown index="101" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 84 85 86 87 88 137"/>
      <Unknown index="102" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 84 85 86 87 88 137"/>
      <Unknown index="103" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 84 85 86 87 88 137"/>
      <Unknown index="104" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 84 85 86 87 88 137"/>
      <Unknown index="105" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 84 85 86 87 88 137"/>
      <Unknown index="106" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 84 85 86 87 88 137"/>
      <Unknown index="107" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 84 85 86 87 88 137"/>
      <Unknown index="108" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 84 85 86 87 88 137"/>
      <Unknown index="109" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 84 85 86 87 88 137"/>
      <Unknown index="110" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 84 85 86 87 88 89 90 91 92 137"/>
      <Unknown index="111" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 84 85 86 87 88 89 90 91 92 137"/>
      <Unknown index="112" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 84 85 86 87 88 137"/>
      <Unknown index="113" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 84 85 86 87 88 137"/>
      <Unknown index="114" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 84 85 86 87 88 137"/>
      <Unknown index="115" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 84 85 86 87 88 137"/>
      <Unknown index="116" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 84 85 86 87 88 137"/>
      <Unknown index="117" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 84 85 86 87 88 137"/>
      <Unknown index="118" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 84 85 86 87 88 137"/>
      <Unknown index="119" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 84 85 86 87 88 137"/>
      <Unknown index="120" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 84 85 86 87 88 137"/>
      <Unknown index="121" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 84 85 86 87 88 137"/>
      <Unknown index="122" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 84 85 86 87 88 137"/>
      <Unknown index="123" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 84 85 86 87 88 137"/>
      <Unknown index="124" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 84 85 86 87 88 137"/>
      <Unknown index="125" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 84 85 86 87 88 137"/>
      <Unknown index="126" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 84 85 86 87 88 137"/>
      <Unknown index="127" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 84 85 86 87 88 137"/>
      <Unknown index="128" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 84 85 86 87 88 137"/>
      <Unknown index="129" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 84 85 86 87 88 137"/>
      <Unknown index="130" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 84 85 86 87 88 137"/>
      <Unknown index="131" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 84 85 86 87 88 137"/>
      <Unknown index="132" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 84 85 86 87 88 137"/>
      <Unknown index="133" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 84 85 86 87 88 137"/>
      <Unknown index="134" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 84 85 86 87 88 137"/>
      <Unknown index="135" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 84 85 86 87 88 137"/>
      <Unknown index="136" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28 29 30 31 32 33 34 35 36 37 38 39 40 41 42 43 44 45 46 47 48 49 50 51 52 53 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68 69 70 71 72 73 74 75 76 77 78 79 80 81 84 85 86 87 88 137"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
