<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="CarBody" guid="{5fe36c59-9044-a71d-312e-dabf0889275f}" description="Carbody, lateral, yaw and roll, on the secondary suspensions of two bogies, for co-simulation with two BogieFrame FMUs" version="0.1.0" generationTool="wheelset_hunting 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="CarBody" completedIntegratorStepNotNeeded="true" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="CarBody" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
    <!-- index 1 -->
    <ScalarVariable name="mass" valueReference="0" description="Carbody mass m_c (Manchester benchmark vehicle 1: 32 t)" causality="parameter" variability="fixed">
      <Real unit="kg" min="1.0" max="1e18" start="32000.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="roll_inertia" valueReference="1" description="Roll moment of inertia I_cx of the carbody about its centre of gravity" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="1.0" max="1e18" start="56800.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="yaw_inertia" valueReference="2" description="Yaw moment of inertia I_cz of the carbody" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="1.0" max="1e18" start="1970000.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="L" valueReference="3" description="Half the distance between the bogie pivots: the front pivot sits at +L, the rear one at -L" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="0.01" max="100.0" start="9.5"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="h2" valueReference="4" description="Height of the carbody&apos;s centre of gravity above the secondary springs (positive: the springs below it), the lever of the lateral secondary forces on roll" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="ky2" valueReference="5" description="Lateral stiffness of each of the two secondary springs of each bogie (as the BogieFrame&apos;s ky2: set both alike)" causality="parameter" variability="fixed">
      <Real unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="150000.0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="cy2" valueReference="6" description="Lateral coefficient of each of the two secondary dampers of each bogie (as the BogieFrame&apos;s cy2)" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="0.0" max="1e18" start="20000.0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="kx2" valueReference="7" description="Longitudinal stiffness of each of the two secondary springs of each bogie, at +/-b2: yaw stiffness 2*b2^2*kx2 per bogie (as the BogieFrame&apos;s kx2)" causality="parameter" variability="fixed">
      <Real unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="150000.0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="cx2" valueReference="8" description="Longitudinal coefficient of each of the two secondary (yaw) dampers of each bogie, at +/-b2 (as the BogieFrame&apos;s cx2)" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="0.0" max="1e18" start="0.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="kz2" valueReference="9" description="Vertical stiffness of each of the two secondary springs of each bogie, at +/-b2: roll stiffness 2*b2^2*kz2 per bogie (Manchester benchmark: 430 kN/m)" causality="parameter" variability="fixed">
      <Real unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="430000.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="cz2" valueReference="10" description="Vertical coefficient of each of the two secondary dampers of each bogie, at +/-b2 (Manchester benchmark: 20 kN s/m)" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="0.0" max="1e18" start="20000.0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="b2" valueReference="11" description="Lateral semi-spacing of the secondary springs and dampers (as the BogieFrame&apos;s b2)" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="0.01" max="100.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="g" valueReference="12" description="Gravitational acceleration of the destabilising roll moment m_c*g*h2*phi of the weight on the secondary springs; 0 leaves it out" causality="parameter" variability="fixed">
      <Real unit="m/s2" min="0.0" max="100.0" start="9.81"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="y0" valueReference="20" description="Start value of the lateral displacement y" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="yd0" valueReference="21" description="Start value of the lateral velocity yd" causality="parameter" variability="fixed">
      <Real unit="m/s" displayUnit="mm/s" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="psi0" valueReference="22" description="Start value of the yaw angle psi" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="mrad" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="psid0" valueReference="23" description="Start value of the yaw rate psid" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="mrad/s" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="phi0" valueReference="24" description="Start value of the roll angle phi" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="mrad" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="phid0" valueReference="25" description="Start value of the roll rate phid" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="mrad/s" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="front_frame_y" valueReference="30" description="Lateral displacement of the front bogie frame&apos;s centre, below the pivot (that BogieFrame&apos;s y)" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="front_frame_yd" valueReference="31" description="Lateral velocity of the front bogie frame (that BogieFrame&apos;s yd)" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="front_frame_psi" valueReference="32" description="Yaw angle of the front bogie frame (that BogieFrame&apos;s psi)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="mrad" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="front_frame_psid" valueReference="33" description="Yaw rate of the front bogie frame (that BogieFrame&apos;s psid)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="mrad/s" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="rear_frame_y" valueReference="34" description="Lateral displacement of the rear bogie frame&apos;s centre, below the pivot (that BogieFrame&apos;s y)" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="rear_frame_yd" valueReference="35" description="Lateral velocity of the rear bogie frame (that BogieFrame&apos;s yd)" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="rear_frame_psi" valueReference="36" description="Yaw angle of the rear bogie frame (that BogieFrame&apos;s psi)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="mrad" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="rear_frame_psid" valueReference="37" description="Yaw rate of the rear bogie frame (that BogieFrame&apos;s psid)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="mrad/s" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="y" valueReference="40" description="Lateral displacement y_c of the carbody&apos;s centre of gravity" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="yd" valueReference="41" description="Lateral velocity of the carbody&apos;s centre of gravity" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="psi" valueReference="42" description="Yaw angle psi_c of the carbody" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="mrad"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="psid" valueReference="43" description="Yaw rate of the carbody" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="mrad/s"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="phi" valueReference="44" description="Roll angle phi_c of the carbody, about +x (forward)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="mrad"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="phid" valueReference="45" description="Roll rate of the carbody" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="mrad/s"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="E_diss" valueReference="46" description="Energy dissipated in both secondary suspensions&apos; dampers since the start" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="front_pivot_y" valueReference="50" description="Lateral displacement of the carbody at the front pivot, on the level of the secondary springs: y + L*psi + h2*phi (to that BogieFrame&apos;s carbody_y)" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="front_pivot_yd" valueReference="51" description="Lateral velocity of the carbody at the front pivot: yd + L*psid + h2*phid (to that BogieFrame&apos;s carbody_yd)" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="front_pivot_psi" valueReference="52" description="Yaw angle of the carbody, for the front frame (to its carbody_psi)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="mrad"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="front_pivot_psid" valueReference="53" description="Yaw rate of the carbody, for the front frame (to its carbody_psid)" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="mrad/s"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="front_frame_force_y" valueReference="54" description="Lateral force of the front secondary suspension on the front frame, at its centre, positive along +y: minus that BogieFrame&apos;s carbody_force_y for the same motions" causality="output" variability="continuous">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="front_frame_moment_z" valueReference="55" description="Yaw moment of the front secondary suspension on the front frame, positive about +z: minus that BogieFrame&apos;s carbody_moment_z" causality="output" variability="continuous">
      <Real unit="N.m" displayUnit="kN.m"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="rear_pivot_y" valueReference="56" description="Lateral displacement of the carbody at the rear pivot, on the level of the secondary springs: y - L*psi + h2*phi (to that BogieFrame&apos;s carbody_y)" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="rear_pivot_yd" valueReference="57" description="Lateral velocity of the carbody at the rear pivot: yd - L*psid + h2*phid (to that BogieFrame&apos;s carbody_yd)" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="rear_pivot_psi" valueReference="58" description="Yaw angle of the carbody, for the rear frame (to its carbody_psi)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="mrad"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="rear_pivot_psid" valueReference="59" description="Yaw rate of the carbody, for the rear frame (to its carbody_psid)" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="mrad/s"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="rear_frame_force_y" valueReference="60" description="Lateral force of the rear secondary suspension on the rear frame, at its centre, positive along +y: minus that BogieFrame&apos;s carbody_force_y for the same motions" causality="output" variability="continuous">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="rear_frame_moment_z" valueReference="61" description="Yaw moment of the rear secondary suspension on the rear frame, positive about +z: minus that BogieFrame&apos;s carbody_moment_z" causality="output" variability="continuous">
      <Real unit="N.m" displayUnit="kN.m"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="der(y)" valueReference="70" description="Time derivative of y" causality="local" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" derivative="28"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="der(yd)" valueReference="71" description="Lateral acceleration of the carbody" causality="local" variability="continuous">
      <Real unit="m/s2" derivative="29"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="der(psi)" valueReference="72" description="Time derivative of psi" causality="local" variability="continuous">
      <Real unit="rad/s" displayUnit="mrad/s" derivative="30"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="der(psid)" valueReference="73" description="Yaw acceleration of the carbody" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="31"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="der(phi)" valueReference="74" description="Time derivative of phi" causality="local" variability="continuous">
      <Real unit="rad/s" displayUnit="mrad/s" derivative="32"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="der(phid)" valueReference="75" description="Roll acceleration of the carbody" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="33"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="der(E_diss)" valueReference="76" description="Power dissipated in both secondary suspensions&apos; dampers" causality="local" variability="continuous">
      <Real unit="W" derivative="34"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="lower_sway_frequency" valueReference="80" description="Undamped natural frequency of the lower sway mode (sway and roll in phase, about a roll centre below the body), frames held; NaN if the body is statically unstable in roll" causality="calculatedParameter" variability="fixed">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="upper_sway_frequency" valueReference="81" description="Undamped natural frequency of the upper sway mode (roll about a centre above the body), frames held" causality="calculatedParameter" variability="fixed">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="yaw_frequency" valueReference="82" description="Undamped natural frequency of the carbody&apos;s yaw mode, frames held, sqrt((4*ky2*L^2 + 4*b2^2*kx2)/yaw_inertia)/(2*pi)" causality="calculatedParameter" variability="fixed">
      <Real unit="Hz"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="28" dependencies="28" dependenciesKind="dependent"/>
      <Unknown index="29" dependencies="29" dependenciesKind="dependent"/>
      <Unknown index="30" dependencies="30" dependenciesKind="dependent"/>
      <Unknown index="31" dependencies="31" dependenciesKind="dependent"/>
      <Unknown index="32" dependencies="32" dependenciesKind="dependent"/>
      <Unknown index="33" dependencies="33" dependenciesKind="dependent"/>
      <Unknown index="34" dependencies="34" dependenciesKind="dependent"/>
      <Unknown index="35" dependencies="28 30 32" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="36" dependencies="29 31 33" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="37" dependencies="30" dependenciesKind="dependent"/>
      <Unknown index="38" dependencies="31" dependenciesKind="dependent"/>
      <Unknown index="39" dependencies="20 21 28 29 30 31 32 33" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="40" dependencies="22 23 30 31" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="41" dependencies="28 30 32" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="42" dependencies="29 31 33" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="43" dependencies="30" dependenciesKind="dependent"/>
      <Unknown index="44" dependencies="31" dependenciesKind="dependent"/>
      <Unknown index="45" dependencies="24 25 28 29 30 31 32 33" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="46" dependencies="26 27 30 31" dependenciesKind="dependent dependent dependent dependent"/>
    </Outputs>
    <Derivatives>
      <Unknown index="47" dependencies="29" dependenciesKind="dependent"/>
      <Unknown index="48" dependencies="20 21 24 25 28 29 32 33" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="49" dependencies="31" dependenciesKind="dependent"/>
      <Unknown index="50" dependencies="20 21 22 23 24 25 26 27 30 31" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="51" dependencies="33" dependenciesKind="dependent"/>
      <Unknown index="52" dependencies="20 21 24 25 28 29 32 33" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="53" dependencies="21 23 25 27 29 31 33" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="28" dependencies="14" dependenciesKind="dependent"/>
      <Unknown index="29" dependencies="15" dependenciesKind="dependent"/>
      <Unknown index="30" dependencies="16" dependenciesKind="dependent"/>
      <Unknown index="31" dependencies="17" dependenciesKind="dependent"/>
      <Unknown index="32" dependencies="18" dependenciesKind="dependent"/>
      <Unknown index="33" dependencies="19" dependenciesKind="dependent"/>
      <Unknown index="34" dependencies="" dependenciesKind=""/>
      <Unknown index="35" dependencies="4 5 14 16 18" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="36" dependencies="4 5 15 17 19" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="37" dependencies="16" dependenciesKind="dependent"/>
      <Unknown index="38" dependencies="17" dependenciesKind="dependent"/>
      <Unknown index="39" dependencies="4 5 6 7 14 15 16 17 18 19 20 21" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="40" dependencies="8 9 12 16 17 22 23" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="41" dependencies="4 5 14 16 18" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="42" dependencies="4 5 15 17 19" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="43" dependencies="16" dependenciesKind="dependent"/>
      <Unknown index="44" dependencies="17" dependenciesKind="dependent"/>
      <Unknown index="45" dependencies="4 5 6 7 14 15 16 17 18 19 24 25" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="46" dependencies="8 9 12 16 17 26 27" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="47" dependencies="15" dependenciesKind="dependent"/>
      <Unknown index="48" dependencies="1 5 6 7 14 15 18 19 20 21 24 25" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="49" dependencies="17" dependenciesKind="dependent"/>
      <Unknown index="50" dependencies="3 4 6 7 8 9 12 16 17 20 21 22 23 24 25 26 27" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="51" dependencies="19" dependenciesKind="dependent"/>
      <Unknown index="52" dependencies="1 2 5 6 7 10 11 12 13 14 15 18 19 20 21 24 25" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="53" dependencies="4 5 7 9 11 12 15 17 19 21 23 25 27" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="54" dependencies="1 2 5 6 10 12 13" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="55" dependencies="1 2 5 6 10 12 13" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="56" dependencies="3 4 6 8 12" dependenciesKind="dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
