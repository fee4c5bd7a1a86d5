<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="BogieFrame" guid="{8858971e-309c-8ba5-dd18-672ab5bbe79f}" description="Bogie frame, lateral and yaw, on a secondary suspension to a carbody (fixed, or moving by its inputs), loaded by the suspension reactions of two wheelsets" version="0.1.0" generationTool="wheelset_hunting 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="0">
  <ModelExchange modelIdentifier="BogieFrame" completedIntegratorStepNotNeeded="true" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="BogieFrame" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
    <ScalarVariable name="mass" valueReference="0" description="Frame mass m_f" causality="parameter" variability="fixed">
      <Real unit="kg" min="1.0" max="1e18" start="2600.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="yaw_inertia" valueReference="1" description="Yaw moment of inertia I_fz of the frame" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="1.0" max="1e18" start="1400.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="a" valueReference="2" description="Semi-wheelbase: the front wheelset sits at +a, the rear one at -a" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="0.01" max="100.0" start="1.25"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="ky2" valueReference="3" description="Lateral stiffness of each of the two secondary springs" causality="parameter" variability="fixed">
      <Real unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="150000.0"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="cy2" valueReference="4" description="Lateral coefficient of each of the two secondary dampers" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="0.0" max="1e18" start="20000.0"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="kx2" valueReference="5" description="Longitudinal stiffness of each of the two secondary springs, at +/-b2: yaw stiffness 2*b2^2*kx2" causality="parameter" variability="fixed">
      <Real unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="150000.0"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="cx2" valueReference="6" description="Longitudinal coefficient of each of the two secondary (yaw) dampers, at +/-b2" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="0.0" max="1e18" start="0.0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="b2" valueReference="7" description="Lateral semi-spacing of the secondary springs and dampers" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="0.01" max="100.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="y0" valueReference="8" description="Start value of the lateral displacement y" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="yd0" valueReference="9" description="Start value of the lateral velocity yd" causality="parameter" variability="fixed">
      <Real unit="m/s" displayUnit="mm/s" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="psi0" valueReference="10" description="Start value of the yaw angle psi" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="mrad" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="psid0" valueReference="11" description="Start value of the yaw rate psid" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="mrad/s" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="front_force_y" valueReference="12" description="Lateral force of the front wheelset&apos;s primary suspension on the frame, at +a (the wheelset FMU&apos;s frame_force_y)" causality="input" variability="continuous">
      <Real unit="N" displayUnit="kN" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="front_moment_z" valueReference="13" description="Yaw moment of the front wheelset&apos;s primary suspension on the frame (the wheelset FMU&apos;s frame_moment_z)" causality="input" variability="continuous">
      <Real unit="N.m" displayUnit="kN.m" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="rear_force_y" valueReference="14" description="Lateral force of the rear wheelset&apos;s primary suspension on the frame, at -a" causality="input" variability="continuous">
      <Real unit="N" displayUnit="kN" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="rear_moment_z" valueReference="15" description="Yaw moment of the rear wheelset&apos;s primary suspension on the frame" causality="input" variability="continuous">
      <Real unit="N.m" displayUnit="kN.m" min="-1000000000000.0" max="1000000000000.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="y" valueReference="16" description="Lateral displacement y_f of the frame centre" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="yd" valueReference="17" description="Lateral velocity of the frame centre" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="psi" valueReference="18" description="Yaw angle psi_f of the frame" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="mrad"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="psid" valueReference="19" description="Yaw rate of the frame" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="mrad/s"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="E_diss" valueReference="20" description="Energy dissipated in the secondary dampers since the start" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="front_y" valueReference="21" description="Lateral displacement of the frame at the front wheelset, y + a*psi (to its frame_y)" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="front_yd" valueReference="22" description="Lateral velocity of the frame at the front wheelset, yd + a*psid (to its frame_yd)" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="front_psi" valueReference="23" description="Yaw angle of the frame, for the front wheelset (to its frame_psi)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="mrad"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="front_psid" valueReference="24" description="Yaw rate of the frame, for the front wheelset (to its frame_psid)" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="mrad/s"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="rear_y" valueReference="25" description="Lateral displacement of the frame at the rear wheelset, y - a*psi (to its frame_y)" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="rear_yd" valueReference="26" description="Lateral velocity of the frame at the rear wheelset, yd - a*psid (to its frame_yd)" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="rear_psi" valueReference="27" description="Yaw angle of the frame, for the rear wheelset (to its frame_psi)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="mrad"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="rear_psid" valueReference="28" description="Yaw rate of the frame, for the rear wheelset (to its frame_psid)" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="mrad/s"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="der(y)" valueReference="29" description="Time derivative of y" causality="local" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" derivative="17"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="der(yd)" valueReference="30" description="Lateral acceleration of the frame" causality="local" variability="continuous">
      <Real unit="m/s2" derivative="18"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="der(psi)" valueReference="31" description="Time derivative of psi" causality="local" variability="continuous">
      <Real unit="rad/s" displayUnit="mrad/s" derivative="19"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="der(psid)" valueReference="32" description="Yaw acceleration of the frame" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="20"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="der(E_diss)" valueReference="33" description="Power dissipated in the secondary dampers" causality="local" variability="continuous">
      <Real unit="W" derivative="21"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="lateral_frequency" valueReference="34" description="Natural frequency of the frame&apos;s lateral mode on the secondary springs alone, sqrt(2*ky2/mass)/(2*pi)" causality="calculatedParameter" variability="fixed">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="yaw_frequency" valueReference="35" description="Natural frequency of the frame&apos;s yaw mode on the secondary springs alone, sqrt(2*b2^2*kx2/yaw_inertia)/(2*pi)" causality="calculatedParameter" variability="fixed">
      <Real unit="Hz"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="carbody_y" valueReference="40" description="Lateral displacement of the carbody at the pivot above the frame centre, the other end of the secondary springs (0: fixed carbody; a CarBody FMU&apos;s front_pivot_y or rear_pivot_y)" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="carbody_yd" valueReference="41" description="Lateral velocity of the carbody at the pivot (the other end of the secondary lateral dampers)" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="carbody_psi" valueReference="42" description="Yaw angle of the carbody (the other end of the secondary longitudinal springs)" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="mrad" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="carbody_psid" valueReference="43" description="Yaw rate of the carbody (the other end of the secondary yaw dampers)" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="mrad/s" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="carbody_force_y" valueReference="44" description="Lateral force of the secondary suspension on the carbody, at the pivot, positive along +y: 2*ky2*(y - carbody_y) + 2*cy2*(yd - carbody_yd); the frame feels its opposite" causality="output" variability="continuous">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="carbody_moment_z" valueReference="45" description="Yaw moment of the secondary suspension on the carbody, about the pivot, positive about +z: 2*b2^2*(kx2*(psi - carbody_psi) + cx2*(psid - carbody_psid)); the frame feels its opposite" causality="output" variability="continuous">
      <Real unit="N.m" displayUnit="kN.m"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="17" dependencies="17" dependenciesKind="dependent"/>
      <Unknown index="18" dependencies="18" dependenciesKind="dependent"/>
      <Unknown index="19" dependencies="19" dependenciesKind="dependent"/>
      <Unknown index="20" dependencies="20" dependenciesKind="dependent"/>
      <Unknown index="21" dependencies="21" dependenciesKind="dependent"/>
      <Unknown index="22" dependencies="17 19" dependenciesKind="dependent dependent"/>
      <Unknown index="23" dependencies="18 20" dependenciesKind="dependent dependent"/>
      <Unknown index="24" dependencies="19" dependenciesKind="dependent"/>
      <Unknown index="25" dependencies="20" dependenciesKind="dependent"/>
      <Unknown index="26" dependencies="17 19" dependenciesKind="dependent dependent"/>
      <Unknown index="27" dependencies="18 20" dependenciesKind="dependent dependent"/>
      <Unknown index="28" dependencies="19" dependenciesKind="dependent"/>
      <Unknown index="29" dependencies="20" dependenciesKind="dependent"/>
      <Unknown index="41" dependencies="17 18 37 38" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="42" dependencies="19 20 39 40" dependenciesKind="dependent dependent dependent dependent"/>
    </Outputs>
    <Derivatives>
      <Unknown index="30" dependencies="18" dependenciesKind="dependent"/>
      <Unknown index="31" dependencies="13 15 17 18 37 38" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="32" dependencies="20" dependenciesKind="dependent"/>
      <Unknown index="33" dependencies="13 14 15 16 19 20 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="34" dependencies="18 20 38 40" dependenciesKind="dependent dependent dependent dependent"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="17" dependencies="9" dependenciesKind="dependent"/>
      <Unknown index="18" dependencies="10" dependenciesKind="dependent"/>
      <Unknown index="19" dependencies="11" dependenciesKind="dependent"/>
      <Unknown index="20" dependencies="12" dependenciesKind="dependent"/>
      <Unknown index="21" dependencies="" dependenciesKind=""/>
      <Unknown index="22" dependencies="3 9 11" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="23" dependencies="3 10 12" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="24" dependencies="11" dependenciesKind="dependent"/>
      <Unknown index="25" dependencies="12" dependenciesKind="dependent"/>
      <Unknown index="26" dependencies="3 9 11" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="27" dependencies="3 10 12" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="28" dependencies="11" dependenciesKind="dependent"/>
      <Unknown index="29" dependencies="12" dependenciesKind="dependent"/>
      <Unknown index="30" dependencies="10" dependenciesKind="dependent"/>
      <Unknown index="31" dependencies="1 4 5 9 10 13 15 37 38" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="32" dependencies="12" dependenciesKind="dependent"/>
      <Unknown index="33" dependencies="2 3 6 7 8 11 12 13 14 15 16 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="34" dependencies="5 7 8 10 12 38 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="35" dependencies="1 4" dependenciesKind="dependent dependent"/>
      <Unknown index="36" dependencies="2 6 8" dependenciesKind="dependent dependent dependent"/>
      <Unknown index="41" dependencies="4 5 9 10 37 38" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="42" dependencies="6 7 8 11 12 39 40" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
