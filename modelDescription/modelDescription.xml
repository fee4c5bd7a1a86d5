<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="WheelsetHunting" guid="{91275f19-4731-ee3f-0577-6ac3261d39ae}" description="Railway wheelset with elastic joints and linear or nonlinear (displacement-dependent) anti-hunting dampers; linear creep forces (the paper), or saturated creep and flange contact as options" version="0.1.0" generationTool="wheelset_hunting 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="6">
  <ModelExchange modelIdentifier="WheelsetHunting" completedIntegratorStepNotNeeded="true" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="WheelsetHunting" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
    <ScalarVariable name="m0" valueReference="0" description="Wheelset mass" causality="parameter" variability="fixed">
      <Real unit="kg" min="1.0" max="1e18" start="1500.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="I0z" valueReference="1" description="Central yaw moment of inertia of the wheelset" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="1.0" max="1e18" start="874.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="b" valueReference="2" description="Lateral semi-spacing of the longitudinal springs and dampers, their yaw arm" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="0.01" max="100.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="e" valueReference="3" description="Half the lateral distance between the wheel-rail contact points" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="0.01" max="100.0" start="0.75"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="r" valueReference="4" description="Nominal rolling radius" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="0.01" max="100.0" start="0.46"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="lambda" valueReference="5" description="Equivalent conicity of the wheel treads" causality="parameter" variability="fixed">
      <Real min="0.0" max="1.0" start="0.13"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="Q" valueReference="6" description="Axle load (the paper prints 75,000 kN; it is 75 kN)" causality="parameter" variability="fixed">
      <Real unit="N" displayUnit="kN" min="1000.0" max="10000000.0" start="75000.0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="chi" valueReference="7" description="Creep (pseudo-sliding) coefficient, equal lateral and longitudinal, eq. (1); the paper covers 50 to 400; tunable during the run (wet or dry rail)" causality="parameter" variability="tunable">
      <Real min="0.0" max="10000.0" start="100.0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="kx" valueReference="8" description="Longitudinal stiffness of each elastic joint" causality="parameter" variability="fixed">
      <Real unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="900000.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="ky" valueReference="9" description="Lateral stiffness of each elastic joint" causality="parameter" variability="fixed">
      <Real unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="543000.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="damper_x.c" valueReference="10" description="Linear viscous coefficient c of each longitudinal damper, eq. (4)" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0.0" max="1e18" start="500.0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="damper_x.a" valueReference="11" description="Coefficient a of the nonlinear term of each longitudinal damper, eq. (4), in N*(s/m)^beta/m^alpha" causality="parameter" variability="fixed">
      <Real min="0.0" max="1e18" start="600000000.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="damper_x.alpha" valueReference="12" description="Stroke exponent alpha of each longitudinal damper, eq. (4)" causality="parameter" variability="fixed">
      <Real min="0.0" max="4.0" start="1.1"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="damper_x.beta" valueReference="13" description="Stroke-rate exponent beta of each longitudinal damper, eq. (4)" causality="parameter" variability="fixed">
      <Real min="0.0" max="4.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="damper_x.eps" valueReference="14" description="Asymmetry eps of each longitudinal damper, eq. (4): the nonlinear force is scaled by 1+eps on strokes away from centre, 1-eps towards it" causality="parameter" variability="fixed">
      <Real min="-1.0" max="1.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="damper_y.c" valueReference="15" description="Linear viscous coefficient c of each lateral damper, eq. (4)" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0.0" max="1e18" start="500.0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="damper_y.a" valueReference="16" description="Coefficient a of the nonlinear term of each lateral damper, eq. (4), in N*(s/m)^beta/m^alpha" causality="parameter" variability="fixed">
      <Real min="0.0" max="1e18" start="600000000.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="damper_y.alpha" valueReference="17" description="Stroke exponent alpha of each lateral damper, eq. (4)" causality="parameter" variability="fixed">
      <Real min="0.0" max="4.0" start="1.1"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="damper_y.beta" valueReference="18" description="Stroke-rate exponent beta of each lateral damper, eq. (4)" causality="parameter" variability="fixed">
      <Real min="0.0" max="4.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="damper_y.eps" valueReference="19" description="Asymmetry eps of each lateral damper, eq. (4): the nonlinear force is scaled by 1+eps on strokes away from centre, 1-eps towards it" causality="parameter" variability="fixed">
      <Real min="-1.0" max="1.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="y0" valueReference="20" description="Start value of the lateral displacement y" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="-1.0" max="1.0" start="0.005"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="yd0" valueReference="21" description="Start value of the lateral velocity yd" causality="parameter" variability="fixed">
      <Real unit="m/s" displayUnit="mm/s" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="psi0" valueReference="22" description="Start value of the yaw angle psi" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="mrad" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="psid0" valueReference="23" description="Start value of the yaw rate psid" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="mrad/s" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="frame_y" valueReference="30" description="Lateral displacement of the bogie frame at the wheelset" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="frame_yd" valueReference="31" description="Lateral velocity of the bogie frame" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="frame_psi" valueReference="32" description="Yaw angle of the bogie frame" causality="input" variability="continuous">
      <Real unit="rad" displayUnit="mrad" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="frame_psid" valueReference="33" description="Yaw rate of the bogie frame" causality="input" variability="continuous">
      <Real unit="rad/s" displayUnit="mrad/s" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="v" valueReference="34" description="Forward speed of the vehicle" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="km/h" min="1.0" max="300.0" start="83.33"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="track_y" valueReference="35" description="Lateral alignment irregularity of the track under the wheelset; the conicity term of eq. (1) sees y - track_y" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="track_yd" valueReference="36" description="Time rate of track_y (v times the rail&apos;s yaw). It does not enter the creep forces: the rail&apos;s lateral velocity and its yaw cancel in the lateral creepage" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="y" valueReference="40" description="Lateral displacement of the wheelset centre from the track centreline" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="yd" valueReference="41" description="Lateral velocity of the wheelset" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="psi" valueReference="42" description="Yaw angle of the wheelset relative to the track" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="mrad"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="psid" valueReference="43" description="Yaw rate of the wheelset" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="mrad/s"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="Tx" valueReference="44" description="Longitudinal creep force on one wheel, eq. (1)" causality="output" variability="continuous">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="Ty" valueReference="45" description="Lateral creep force on one wheel, eq. (1)" causality="output" variability="continuous">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="Y" valueReference="46" description="Total lateral wheel-rail force of the wheelset, 2*Ty" causality="output" variability="continuous">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="Fx" valueReference="47" description="Force of one longitudinal damper, eq. (4), stroke b*(psi - frame_psi)" causality="output" variability="continuous">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="Fy" valueReference="48" description="Force of one lateral damper, eq. (4), stroke y - frame_y" causality="output" variability="continuous">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="frame_force_y" valueReference="49" description="Lateral force of the suspension (springs and dampers, both sides) on the frame" causality="output" variability="continuous">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="frame_moment_z" valueReference="50" description="Yaw moment of the suspension (springs and dampers, both sides) on the frame" causality="output" variability="continuous">
      <Real unit="N.m" displayUnit="kN.m"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="E_diss" valueReference="51" description="Energy dissipated by all four dampers since the start" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="der(y)" valueReference="52" description="Time derivative of y" causality="local" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" derivative="32"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="der(yd)" valueReference="53" description="Time derivative of yd, eq. (3)" causality="local" variability="continuous">
      <Real unit="m/s2" derivative="33"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="der(psi)" valueReference="54" description="Time derivative of psi" causality="local" variability="continuous">
      <Real unit="rad/s" displayUnit="mrad/s" derivative="34"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="der(psid)" valueReference="55" description="Time derivative of psid, eq. (3)" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="35"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="der(E_diss)" valueReference="56" description="Power dissipated by all four dampers" causality="local" variability="continuous">
      <Real unit="W" derivative="43"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="v_crit_linear" valueReference="60" description="Critical speed of the linearised system: lowest speed with an eigenvalue of the state matrix in the right half-plane (inf if none up to 2000 m/s, NaN if the eigenvalues cannot be computed for the parameters)" causality="calculatedParameter" variability="tunable">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="omega_c" valueReference="61" description="Critical pulsation of the undamped wheelset, eq. (8), with I0z = m0*e^2" causality="calculatedParameter" variability="fixed">
      <Real unit="rad/s"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="v_c_formula8" valueReference="62" description="Critical speed of the undamped wheelset by eq. (8), full form" causality="calculatedParameter" variability="tunable">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="v_c_formula8_approx" valueReference="63" description="Critical speed of the undamped wheelset by eq. (8), approximate form omega_c*sqrt(e*r/lambda)" causality="calculatedParameter" variability="fixed">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="switching.damper_y_stroke" valueReference="70" description="Event indicator: the stroke y - frame_y of the lateral dampers, where eq. (4) switches (1 if their nonlinear term a is 0)" causality="local" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="switching.damper_y_rate" valueReference="71" description="Event indicator: the stroke rate of the lateral dampers (1 if a is 0)" causality="local" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="switching.damper_x_stroke" valueReference="72" description="Event indicator: the stroke b*(psi - frame_psi) of the longitudinal dampers, where eq. (4) switches (1 if their nonlinear term a is 0)" causality="local" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="switching.damper_x_rate" valueReference="73" description="Event indicator: the stroke rate of the longitudinal dampers (1 if a is 0)" causality="local" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="switching.flange" valueReference="74" description="Event indicator: |y - track_y| - flange_clearance, where the flange force starts (1 without flange, flange_stiffness = 0)" causality="local" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="switching.saturation" valueReference="75" description="Event indicator: u - 3, where the Johnson-Vermeulen cubic reaches the friction limit (1 under the linear creep law)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="mu" valueReference="80" description="Friction coefficient of the saturated creep law" causality="parameter" variability="fixed">
      <Real min="0.01" max="2.0" start="0.3"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="flange_stiffness" valueReference="81" description="Lateral stiffness k0 of the flange contact; 0: no flange (the paper); the classic single-wheelset value is 1.823e7 N/m" causality="parameter" variability="fixed">
      <Real unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="0.0"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="flange_clearance" valueReference="82" description="Lateral clearance delta before the flange touches" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="0.0" max="0.1" start="0.0091"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="creep_law" valueReference="83" description="Creep law: 0 = linear, eq. (1) (the paper); 1 = saturated, Johnson-Vermeulen on each wheel with normal load Q/2: T = chi*Q*xi*phi(u)/u, u = chi*Q*|xi|/(mu*Q/2), phi = u - u^2/3 + u^3/27 below u = 3 and 1 above" causality="parameter" variability="fixed">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="flange_force" valueReference="90" description="Lateral force of the flange on the wheelset: -k0*(|y_r| - delta)*sgn(y_r) beyond the clearance, y_r = y - track_y" causality="output" variability="continuous">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="Y_rate" valueReference="91" description="Time derivative of Y with the inputs held (fmi2GetRealOutputDerivatives of Y when no input rate is set), read with Y to place its peaks between samples" causality="local" variability="continuous">
      <Real unit="N/s" displayUnit="kN/s"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="32" dependencies="32" dependenciesKind="dependent"/>
      <Unknown index="33" dependencies="33" dependenciesKind="dependent"/>
      <Unknown index="34" dependencies="34" dependenciesKind="dependent"/>
      <Unknown index="35" dependencies="35" dependenciesKind="dependent"/>
      <Unknown index="36" dependencies="29 30 32 33 34 35" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="37" dependencies="29 30 32 33 34 35" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="38" dependencies="29 30 32 33 34 35" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="39" dependencies="27 28 34 35" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="40" dependencies="25 26 32 33" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="41" dependencies="25 26 32 33" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="42" dependencies="27 28 34 35" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="43" dependencies="43" dependenciesKind="dependent"/>
      <Unknown index="63" dependencies="30 32" dependenciesKind="dependent dependent"/>
    </Outputs>
    <Derivatives>
      <Unknown index="44" dependencies="33" dependenciesKind="dependent"/>
      <Unknown index="45" dependencies="25 26 29 30 32 33 34 35" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="46" dependencies="35" dependenciesKind="dependent"/>
      <Unknown index="47" dependencies="27 28 29 30 32 33 34 35" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="48" dependencies="25 26 27 28 32 33 34 35" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="32" dependencies="21" dependenciesKind="dependent"/>
      <Unknown index="33" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="34" dependencies="23" dependenciesKind="dependent"/>
      <Unknown index="35" dependencies="24" dependenciesKind="dependent"/>
      <Unknown index="36" dependencies="4 5 6 7 8 21 22 23 24 29 30 59 62" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="37" dependencies="4 5 6 7 8 21 22 23 24 29 30 59 62" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="38" dependencies="4 5 6 7 8 21 22 23 24 29 30 59 62" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="39" dependencies="3 11 12 13 14 15 23 24 27 28" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="40" dependencies="16 17 18 19 20 21 22 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="41" dependencies="10 16 17 18 19 20 21 22 25 26" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="42" dependencies="3 9 11 12 13 14 15 23 24 27 28" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="43" dependencies="" dependenciesKind=""/>
      <Unknown index="44" dependencies="22" dependenciesKind="dependent"/>
      <Unknown index="45" dependencies="1 4 5 6 7 8 10 16 17 18 19 20 21 22 23 24 25 26 29 30 59 60 61 62" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="46" dependencies="24" dependenciesKind="dependent"/>
      <Unknown index="47" dependencies="2 3 4 5 6 7 8 9 11 12 13 14 15 21 22 23 24 27 28 29 30 59 62" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="48" dependencies="3 11 12 13 14 15 16 17 18 19 20 21 22 23 24 25 26 27 28" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="49" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="50" dependencies="1 3 4 9 10" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="51" dependencies="1 3 4 5 6 7 8 9 10" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="52" dependencies="1 3 4 5 6 9 10" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="63" dependencies="21 30 60 61" dependenciesKind="dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
