<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="CarBody" instantiationToken="{5fe36c59-9044-a71d-312e-dabf0889275f}" description="Carbody, lateral, yaw and roll, on the secondary suspensions of two bogies, for co-simulation with two BogieFrame FMUs" version="0.1.0" generationTool="wheelset_hunting 0.1.0" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="CarBody" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" needsCompletedIntegratorStep="false"/>
  <CoSimulation modelIdentifier="CarBody" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="1" hasEventMode="false"/>
  <UnitDefinitions>
    <Unit name="kg">
      <BaseUnit kg="1"/>
    </Unit>
    <Unit name="kg.m2">
      <BaseUnit kg="1" m="2"/>
    </Unit>
    <Unit name="m">
      <BaseUnit m="1"/>
      <DisplayUnit name="mm" factor="1000.0"/>
    </Unit>
    <Unit name="m/s">
      <BaseUnit m="1" s="-1"/>
      <DisplayUnit name="km/h" factor="3.6"/>
      <DisplayUnit name="mm/s" factor="1000.0"/>
    </Unit>
    <Unit name="rad">
      <BaseUnit rad="1"/>
      <DisplayUnit name="mrad" factor="1000.0"/>
      <DisplayUnit name="deg" factor="57.29577951308232"/>
    </Unit>
    <Unit name="rad/s">
      <BaseUnit s="-1" rad="1"/>
      <DisplayUnit name="mrad/s" factor="1000.0"/>
      <DisplayUnit name="deg/s" factor="57.29577951308232"/>
    </Unit>
    <Unit name="N">
      <BaseUnit kg="1" m="1" s="-2"/>
      <DisplayUnit name="kN" factor="0.001"/>
    </Unit>
    <Unit name="N/s">
      <BaseUnit kg="1" m="1" s="-3"/>
      <DisplayUnit name="kN/s" factor="0.001"/>
    </Unit>
    <Unit name="N.m">
      <BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="kN.m" factor="0.001"/>
    </Unit>
    <Unit name="N/m">
      <BaseUnit kg="1" s="-2"/>
      <DisplayUnit name="kN/mm" factor="1e-6"/>
    </Unit>
    <Unit name="N.s/m">
      <BaseUnit kg="1" s="-1"/>
    </Unit>
    <Unit name="J">
      <BaseUnit kg="1" m="2" s="-2"/>
      <DisplayUnit name="kJ" factor="0.001"/>
    </Unit>
    <Unit name="W">
      <BaseUnit kg="1" m="2" s="-3"/>
      <DisplayUnit name="kW" factor="0.001"/>
    </Unit>
    <Unit name="m/s2">
      <BaseUnit m="1" s="-2"/>
    </Unit>
    <Unit name="rad/s2">
      <BaseUnit s="-2" rad="1"/>
    </Unit>
    <Unit name="Hz">
      <BaseUnit s="-1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logStatusError" description="Why a call returned Error or Discard"/>
    <Category name="logStatusWarning" description="Why a call returned Warning"/>
    <Category name="logCalls" description="Every FMI function call, with its arguments"/>
    <Category name="logIntegrator" description="Steps, rejections and switching points of each DoStep"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="20.0" tolerance="1e-8" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="999" causality="independent" variability="continuous" description="Simulation time [s]"/>
    <Float64 name="mass" valueReference="0" description="Carbody mass m_c (Manchester benchmark vehicle 1: 32 t)" causality="parameter" variability="fixed" unit="kg" min="1.0" max="1e18" start="32000.0"/>
    <Float64 name="roll_inertia" valueReference="1" description="Roll moment of inertia I_cx of the carbody about its centre of gravity" causality="parameter" variability="fixed" unit="kg.m2" min="1.0" max="1e18" start="56800.0"/>
    <Float64 name="yaw_inertia" valueReference="2" description="Yaw moment of inertia I_cz of the carbody" causality="parameter" variability="fixed" unit="kg.m2" min="1.0" max="1e18" start="1970000.0"/>
    <Float64 name="L" valueReference="3" description="Half the distance between the bogie pivots: the front pivot sits at +L, the rear one at -L" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="0.01" max="100.0" start="9.5"/>
    <Float64 name="h2" valueReference="4" description="Height of the carbody&apos;s centre of gravity above the secondary springs (positive: the springs below it), the lever of the lateral secondary forces on roll" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="-10.0" max="10.0" start="1.0"/>
    <Float64 name="ky2" valueReference="5" description="Lateral stiffness of each of the two secondary springs of each bogie (as the BogieFrame&apos;s ky2: set both alike)" causality="parameter" variability="fixed" unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="150000.0"/>
    <Float64 name="cy2" valueReference="6" description="Lateral coefficient of each of the two secondary dampers of each bogie (as the BogieFrame&apos;s cy2)" causality="parameter" variability="tunable" unit="N.s/m" min="0.0" max="1e18" start="20000.0"/>
    <Float64 name="kx2" valueReference="7" description="Longitudinal stiffness of each of the two secondary springs of each bogie, at +/-b2: yaw stiffness 2*b2^2*kx2 per bogie (as the BogieFrame&apos;s kx2)" causality="parameter" variability="fixed" unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="150000.0"/>
    <Float64 name="cx2" valueReference="8" description="Longitudinal coefficient of each of the two secondary (yaw) dampers of each bogie, at +/-b2 (as the BogieFrame&apos;s cx2)" causality="parameter" variability="tunable" unit="N.s/m" min="0.0" max="1e18" start="0.0"/>
    <Float64 name="kz2" valueReference="9" description="Vertical stiffness of each of the two secondary springs of each bogie, at +/-b2: roll stiffness 2*b2^2*kz2 per bogie (Manchester benchmark: 430 kN/m)" causality="parameter" variability="fixed" unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="430000.0"/>
    <Float64 name="cz2" valueReference="10" description="Vertical coefficient of each of the two secondary dampers of each bogie, at +/-b2 (Manchester benchmark: 20 kN s/m)" causality="parameter" variability="tunable" unit="N.s/m" min="0.0" max="1e18" start="20000.0"/>
    <Float64 name="b2" valueReference="11" description="Lateral semi-spacing of the secondary springs and dampers (as the BogieFrame&apos;s b2)" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="0.01" max="100.0" start="1.0"/>
    <Float64 name="g" valueReference="12" description="Gravitational acceleration of the destabilising roll moment m_c*g*h2*phi of the weight on the secondary springs; 0 leaves it out" causality="parameter" variability="fixed" unit="m/s2" min="0.0" max="100.0" start="9.81"/>
    <Float64 name="y0" valueReference="20" description="Start value of the lateral displacement y" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="yd0" valueReference="21" description="Start value of the lateral velocity yd" causality="parameter" variability="fixed" unit="m/s" displayUnit="mm/s" min="-50.0" max="50.0" start="0.0"/>
    <Float64 name="psi0" valueReference="22" description="Start value of the yaw angle psi" causality="parameter" variability="fixed" unit="rad" displayUnit="mrad" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="psid0" valueReference="23" description="Start value of the yaw rate psid" causality="parameter" variability="fixed" unit="rad/s" displayUnit="mrad/s" min="-50.0" max="50.0" start="0.0"/>
    <Float64 name="phi0" valueReference="24" description="Start value of the roll angle phi" causality="parameter" variability="fixed" unit="rad" displayUnit="mrad" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="phid0" valueReference="25" description="Start value of the roll rate phid" causality="parameter" variability="fixed" unit="rad/s" displayUnit="mrad/s" min="-50.0" max="50.0" start="0.0"/>
    <Float64 name="front_frame_y" valueReference="30" description="Lateral displacement of the front bogie frame&apos;s centre, below the pivot (that BogieFrame&apos;s y)" causality="input" variability="continuous" unit="m" displayUnit="mm" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="front_frame_yd" valueReference="31" description="Lateral velocity of the front bogie frame (that BogieFrame&apos;s yd)" causality="input" variability="continuous" unit="m/s" displayUnit="mm/s" min="-50.0" max="50.0" start="0.0"/>
    <Float64 name="front_frame_psi" valueReference="32" description="Yaw angle of the front bogie frame (that BogieFrame&apos;s psi)" causality="input" variability="continuous" unit="rad" displayUnit="mrad" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="front_frame_psid" valueReference="33" description="Yaw rate of the front bogie frame (that BogieFrame&apos;s psid)" causality="input" variability="continuous" unit="rad/s" displayUnit="mrad/s" min="-50.0" max="50.0" start="0.0"/>
    <Float64 name="rear_frame_y" valueReference="34" description="Lateral displacement of the rear bogie frame&apos;s centre, below the pivot (that BogieFrame&apos;s y)" causality="input" variability="continuous" unit="m" displayUnit="mm" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="rear_frame_yd" valueReference="35" description="Lateral velocity of the rear bogie frame (that BogieFrame&apos;s yd)" causality="input" variability="continuous" unit="m/s" displayUnit="mm/s" min="-50.0" max="50.0" start="0.0"/>
    <Float64 name="rear_frame_psi" valueReference="36" description="Yaw angle of the rear bogie frame (that BogieFrame&apos;s psi)" causality="input" variability="continuous" unit="rad" displayUnit="mrad" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="rear_frame_psid" valueReference="37" description="Yaw rate of the rear bogie frame (that BogieFrame&apos;s psid)" causality="input" variability="continuous" unit="rad/s" displayUnit="mrad/s" min="-50.0" max="50.0" start="0.0"/>
    <Float64 name="y" valueReference="40" description="Lateral displacement y_c of the carbody&apos;s centre of gravity" causality="output" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="yd" valueReference="41" description="Lateral velocity of the carbody&apos;s centre of gravity" causality="output" variability="continuous" unit="m/s" displayUnit="mm/s"/>
    <Float64 name="psi" valueReference="42" description="Yaw angle psi_c of the carbody" causality="output" variability="continuous" unit="rad" displayUnit="mrad"/>
    <Float64 name="psid" valueReference="43" description="Yaw rate of the carbody" causality="output" variability="continuous" unit="rad/s" displayUnit="mrad/s"/>
    <Float64 name="phi" valueReference="44" description="Roll angle phi_c of the carbody, about +x (forward)" causality="output" variability="continuous" unit="rad" displayUnit="mrad"/>
    <Float64 name="phid" valueReference="45" description="Roll rate of the carbody" causality="output" variability="continuous" unit="rad/s" displayUnit="mrad/s"/>
    <Float64 name="E_diss" valueReference="46" description="Energy dissipated in both secondary suspensions&apos; dampers since the start" causality="output" variability="continuous" unit="J"/>
    <Float64 name="front_pivot_y" valueReference="50" description="Lateral displacement of the carbody at the front pivot, on the level of the secondary springs: y + L*psi + h2*phi (to that BogieFrame&apos;s carbody_y)" causality="output" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="front_pivot_yd" valueReference="51" description="Lateral velocity of the carbody at the front pivot: yd + L*psid + h2*phid (to that BogieFrame&apos;s carbody_yd)" causality="output" variability="continuous" unit="m/s" displayUnit="mm/s"/>
    <Float64 name="front_pivot_psi" valueReference="52" description="Yaw angle of the carbody, for the front frame (to its carbody_psi)" causality="output" variability="continuous" unit="rad" displayUnit="mrad"/>
    <Float64 name="front_pivot_psid" valueReference="53" description="Yaw rate of the carbody, for the front frame (to its carbody_psid)" causality="output" variability="continuous" unit="rad/s" displayUnit="mrad/s"/>
    <Float64 name="front_frame_force_y" valueReference="54" description="Lateral force of the front secondary suspension on the front frame, at its centre, positive along +y: minus that BogieFrame&apos;s carbody_force_y for the same motions" causality="output" variability="continuous" unit="N" displayUnit="kN"/>
    <Float64 name="front_frame_moment_z" valueReference="55" description="Yaw moment of the front secondary suspension on the front frame, positive about +z: minus that BogieFrame&apos;s carbody_moment_z" causality="output" variability="continuous" unit="N.m" displayUnit="kN.m"/>
    <Float64 name="rear_pivot_y" valueReference="56" description="Lateral displacement of the carbody at the rear pivot, on the level of the secondary springs: y - L*psi + h2*phi (to that BogieFrame&apos;s carbody_y)" causality="output" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="rear_pivot_yd" valueReference="57" description="Lateral velocity of the carbody at the rear pivot: yd - L*psid + h2*phid (to that BogieFrame&apos;s carbody_yd)" causality="output" variability="continuous" unit="m/s" displayUnit="mm/s"/>
    <Float64 name="rear_pivot_psi" valueReference="58" description="Yaw angle of the carbody, for the rear frame (to its carbody_psi)" causality="output" variability="continuous" unit="rad" displayUnit="mrad"/>
    <Float64 name="rear_pivot_psid" valueReference="59" description="Yaw rate of the carbody, for the rear frame (to its carbody_psid)" causality="output" variability="continuous" unit="rad/s" displayUnit="mrad/s"/>
    <Float64 name="rear_frame_force_y" valueReference="60" description="Lateral force of the rear secondary suspension on the rear frame, at its centre, positive along +y: minus that BogieFrame&apos;s carbody_force_y for the same motions" causality="output" variability="continuous" unit="N" displayUnit="kN"/>
    <Float64 name="rear_frame_moment_z" valueReference="61" description="Yaw moment of the rear secondary suspension on the rear frame, positive about +z: minus that BogieFrame&apos;s carbody_moment_z" causality="output" variability="continuous" unit="N.m" displayUnit="kN.m"/>
    <Float64 name="der(y)" valueReference="70" description="Time derivative of y" causality="local" variability="continuous" unit="m/s" displayUnit="mm/s" derivative="40"/>
    <Float64 name="der(yd)" valueReference="71" description="Lateral acceleration of the carbody" causality="local" variability="continuous" unit="m/s2" derivative="41"/>
    <Float64 name="der(psi)" valueReference="72" description="Time derivative of psi" causality="local" variability="continuous" unit="rad/s" displayUnit="mrad/s" derivative="42"/>
    <Float64 name="der(psid)" valueReference="73" description="Yaw acceleration of the carbody" causality="local" variability="continuous" unit="rad/s2" derivative="43"/>
    <Float64 name="der(phi)" valueReference="74" description="Time derivative of phi" causality="local" variability="continuous" unit="rad/s" displayUnit="mrad/s" derivative="44"/>
    <Float64 name="der(phid)" valueReference="75" description="Roll acceleration of the carbody" causality="local" variability="continuous" unit="rad/s2" derivative="45"/>
    <Float64 name="der(E_diss)" valueReference="76" description="Power dissipated in both secondary suspensions&apos; dampers" causality="local" variability="continuous" unit="W" derivative="46"/>
    <Float64 name="lower_sway_frequency" valueReference="80" description="Undamped natural frequency of the lower sway mode (sway and roll in phase, about a roll centre below the body), frames held; NaN if the body is statically unstable in roll" causality="calculatedParameter" variability="fixed" unit="Hz"/>
    <Float64 name="upper_sway_frequency" valueReference="81" description="Undamped natural frequency of the upper sway mode (roll about a centre above the body), frames held" causality="calculatedParameter" variability="fixed" unit="Hz"/>
    <Float64 name="yaw_frequency" valueReference="82" description="Undamped natural frequency of the carbody&apos;s yaw mode, frames held, sqrt((4*ky2*L^2 + 4*b2^2*kx2)/yaw_inertia)/(2*pi)" causality="calculatedParameter" variability="fixed" unit="Hz"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="40" dependencies="40" dependenciesKind="dependent"/>
    <Output valueReference="41" dependencies="41" dependenciesKind="dependent"/>
    <Output valueReference="42" dependencies="42" dependenciesKind="dependent"/>
    <Output valueReference="43" dependencies="43" dependenciesKind="dependent"/>
    <Output valueReference="44" dependencies="44" dependenciesKind="dependent"/>
    <Output valueReference="45" dependencies="45" dependenciesKind="dependent"/>
    <Output valueReference="46" dependencies="46" dependenciesKind="dependent"/>
    <Output valueReference="50" dependencies="40 42 44" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="51" dependencies="41 43 45" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="52" dependencies="42" dependenciesKind="dependent"/>
    <Output valueReference="53" dependencies="43" dependenciesKind="dependent"/>
    <Output valueReference="54" dependencies="30 31 40 41 42 43 44 45" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="55" dependencies="32 33 42 43" dependenciesKind="dependent dependent dependent dependent"/>
    <Output valueReference="56" dependencies="40 42 44" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="57" dependencies="41 43 45" dependenciesKind="dependent dependent dependent"/>
    <Output valueReference="58" dependencies="42" dependenciesKind="dependent"/>
    <Output valueReference="59" dependencies="43" dependenciesKind="dependent"/>
    <Output valueReference="60" dependencies="34 35 40 41 42 43 44 45" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="61" dependencies="36 37 42 43" dependenciesKind="dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="70" dependencies="41" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="71" dependencies="30 31 34 35 40 41 44 45" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="72" dependencies="43" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="73" dependencies="30 31 32 33 34 35 36 37 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="74" dependencies="45" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="75" dependencies="30 31 34 35 40 41 44 45" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="76" dependencies="31 33 35 37 41 43 45" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="40" dependencies="20" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="41" dependencies="21" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="42" dependencies="22" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="43" dependencies="23" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="44" dependencies="24" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="45" dependencies="25" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="46" dependencies="" dependenciesKind=""/>
    <InitialUnknown valueReference="50" dependencies="3 4 20 22 24" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="51" dependencies="3 4 21 23 25" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="52" dependencies="22" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="53" dependencies="23" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="54" dependencies="3 4 5 6 20 21 22 23 24 25 30 31" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="55" dependencies="7 8 11 22 23 32 33" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="56" dependencies="3 4 20 22 24" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="57" dependencies="3 4 21 23 25" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="58" dependencies="22" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="59" dependencies="23" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="60" dependencies="3 4 5 6 20 21 22 23 24 25 34 35" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="61" dependencies="7 8 11 22 23 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="70" dependencies="21" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="71" dependencies="0 4 5 6 20 21 24 25 30 31 34 35" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="72" dependencies="23" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="73" dependencies="2 3 5 6 7 8 11 22 23 30 31 32 33 34 35 36 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="74" dependencies="25" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="75" dependencies="0 1 4 5 6 9 10 11 12 20 21 24 25 30 31 34 35" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="76" dependencies="3 4 6 8 10 11 21 23 25 31 33 35 37" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="80" dependencies="0 1 4 5 9 11 12" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="81" dependencies="0 1 4 5 9 11 12" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="82" dependencies="2 3 5 7 11" dependenciesKind="dependent dependent dependent dependent dependent"/>
  </ModelStructure>
</fmiModelDescription>
