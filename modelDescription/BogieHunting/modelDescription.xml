<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="BogieHunting" guid="{3202b74f-49c2-f5d0-6ba5-707a3864cbc7}" description="Bogie of two wheelsets (the paper&apos;s, with their dampers and contact options) on a frame with secondary suspension, as one unit: the reference for co-simulations of the wheelset and frame FMUs" version="0.1.0" generationTool="wheelset_hunting 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="12">
  <ModelExchange modelIdentifier="BogieHunting" completedIntegratorStepNotNeeded="true" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="BogieHunting" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
  <DefaultExperiment startTime="0.0" stopTime="2.0" tolerance="1e-8" stepSize="0.001"/>
  <ModelVariables>
    <!-- index 1 -->
    <ScalarVariable name="front.m0" valueReference="0" description="Wheelset mass" causality="parameter" variability="fixed">
      <Real unit="kg" min="1.0" max="1e18" start="1500.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="front.I0z" valueReference="1" description="Central yaw moment of inertia of the wheelset" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="1.0" max="1e18" start="874.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="front.b" valueReference="2" description="Lateral semi-spacing of the longitudinal springs and dampers, their yaw arm" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="0.01" max="100.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="front.e" valueReference="3" description="Half the lateral distance between the wheel-rail contact points" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="0.01" max="100.0" start="0.75"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="front.r" valueReference="4" description="Nominal rolling radius" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="0.01" max="100.0" start="0.46"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="front.lambda" valueReference="5" description="Equivalent conicity of the wheel treads" causality="parameter" variability="fixed">
      <Real min="0.0" max="1.0" start="0.13"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="front.Q" valueReference="6" description="Axle load (the paper prints 75,000 kN; it is 75 kN)" causality="parameter" variability="fixed">
      <Real unit="N" displayUnit="kN" min="1000.0" max="10000000.0" start="75000.0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="front.chi" valueReference="7" description="Creep (pseudo-sliding) coefficient, equal lateral and longitudinal, eq. (1); the paper covers 50 to 400; tunable during the run (wet or dry rail)" causality="parameter" variability="tunable">
      <Real min="0.0" max="10000.0" start="100.0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="front.kx" valueReference="8" description="Longitudinal stiffness of each elastic joint" causality="parameter" variability="fixed">
      <Real unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="900000.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="front.ky" valueReference="9" description="Lateral stiffness of each elastic joint" causality="parameter" variability="fixed">
      <Real unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="543000.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="front.damper_x.c" valueReference="10" description="Linear viscous coefficient c of each longitudinal damper, eq. (4)" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0.0" max="1e18" start="500.0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="front.damper_x.a" valueReference="11" description="Coefficient a of the nonlinear term of each longitudinal damper, eq. (4), in N*(s/m)^beta/m^alpha" causality="parameter" variability="fixed">
      <Real min="0.0" max="1e18" start="600000000.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="front.damper_x.alpha" valueReference="12" description="Stroke exponent alpha of each longitudinal damper, eq. (4)" causality="parameter" variability="fixed">
      <Real min="0.0" max="4.0" start="1.1"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="front.damper_x.beta" valueReference="13" description="Stroke-rate exponent beta of each longitudinal damper, eq. (4)" causality="parameter" variability="fixed">
      <Real min="0.0" max="4.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="front.damper_x.eps" valueReference="14" description="Asymmetry eps of each longitudinal damper, eq. (4): the nonlinear force is scaled by 1+eps on strokes away from centre, 1-eps towards it" causality="parameter" variability="fixed">
      <Real min="-1.0" max="1.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="front.damper_y.c" valueReference="15" description="Linear viscous coefficient c of each lateral damper, eq. (4)" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0.0" max="1e18" start="500.0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="front.damper_y.a" valueReference="16" description="Coefficient a of the nonlinear term of each lateral damper, eq. (4), in N*(s/m)^beta/m^alpha" causality="parameter" variability="fixed">
      <Real min="0.0" max="1e18" start="600000000.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="front.damper_y.alpha" valueReference="17" description="Stroke exponent alpha of each lateral damper, eq. (4)" causality="parameter" variability="fixed">
      <Real min="0.0" max="4.0" start="1.1"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="front.damper_y.beta" valueReference="18" description="Stroke-rate exponent beta of each lateral damper, eq. (4)" causality="parameter" variability="fixed">
      <Real min="0.0" max="4.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="front.damper_y.eps" valueReference="19" description="Asymmetry eps of each lateral damper, eq. (4): the nonlinear force is scaled by 1+eps on strokes away from centre, 1-eps towards it" causality="parameter" variability="fixed">
      <Real min="-1.0" max="1.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="front.mu" valueReference="20" description="Friction coefficient of the saturated creep law" causality="parameter" variability="fixed">
      <Real min="0.01" max="2.0" start="0.3"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="front.flange_stiffness" valueReference="21" description="Lateral stiffness k0 of the flange contact; 0: no flange (the paper); the classic single-wheelset value is 1.823e7 N/m" causality="parameter" variability="fixed">
      <Real unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="0.0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="front.flange_clearance" valueReference="22" description="Lateral clearance delta before the flange touches" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="0.0" max="0.1" start="0.0091"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="front.creep_law" valueReference="23" description="Creep law: 0 = linear, eq. (1) (the paper); 1 = saturated, Johnson-Vermeulen on each wheel with normal load Q/2: T = chi*Q*xi*phi(u)/u, u = chi*Q*|xi|/(mu*Q/2), phi = u - u^2/3 + u^3/27 below u = 3 and 1 above" causality="parameter" variability="fixed">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="rear.m0" valueReference="30" description="Wheelset mass" causality="parameter" variability="fixed">
      <Real unit="kg" min="1.0" max="1e18" start="1500.0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="rear.I0z" valueReference="31" description="Central yaw moment of inertia of the wheelset" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="1.0" max="1e18" start="874.0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="rear.b" valueReference="32" description="Lateral semi-spacing of the longitudinal springs and dampers, their yaw arm" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="0.01" max="100.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="rear.e" valueReference="33" description="Half the lateral distance between the wheel-rail contact points" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="0.01" max="100.0" start="0.75"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="rear.r" valueReference="34" description="Nominal rolling radius" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="0.01" max="100.0" start="0.46"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="rear.lambda" valueReference="35" description="Equivalent conicity of the wheel treads" causality="parameter" variability="fixed">
      <Real min="0.0" max="1.0" start="0.13"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="rear.Q" valueReference="36" description="Axle load (the paper prints 75,000 kN; it is 75 kN)" causality="parameter" variability="fixed">
      <Real unit="N" displayUnit="kN" min="1000.0" max="10000000.0" start="75000.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="rear.chi" valueReference="37" description="Creep (pseudo-sliding) coefficient, equal lateral and longitudinal, eq. (1); the paper covers 50 to 400; tunable during the run (wet or dry rail)" causality="parameter" variability="tunable">
      <Real min="0.0" max="10000.0" start="100.0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="rear.kx" valueReference="38" description="Longitudinal stiffness of each elastic joint" causality="parameter" variability="fixed">
      <Real unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="900000.0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="rear.ky" valueReference="39" description="Lateral stiffness of each elastic joint" causality="parameter" variability="fixed">
      <Real unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="543000.0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="rear.damper_x.c" valueReference="40" description="Linear viscous coefficient c of each longitudinal damper, eq. (4)" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0.0" max="1e18" start="500.0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="rear.damper_x.a" valueReference="41" description="Coefficient a of the nonlinear term of each longitudinal damper, eq. (4), in N*(s/m)^beta/m^alpha" causality="parameter" variability="fixed">
      <Real min="0.0" max="1e18" start="600000000.0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="rear.damper_x.alpha" valueReference="42" description="Stroke exponent alpha of each longitudinal damper, eq. (4)" causality="parameter" variability="fixed">
      <Real min="0.0" max="4.0" start="1.1"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="rear.damper_x.beta" valueReference="43" description="Stroke-rate exponent beta of each longitudinal damper, eq. (4)" causality="parameter" variability="fixed">
      <Real min="0.0" max="4.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="rear.damper_x.eps" valueReference="44" description="Asymmetry eps of each longitudinal damper, eq. (4): the nonlinear force is scaled by 1+eps on strokes away from centre, 1-eps towards it" causality="parameter" variability="fixed">
      <Real min="-1.0" max="1.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="rear.damper_y.c" valueReference="45" description="Linear viscous coefficient c of each lateral damper, eq. (4)" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0.0" max="1e18" start="500.0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="rear.damper_y.a" valueReference="46" description="Coefficient a of the nonlinear term of each lateral damper, eq. (4), in N*(s/m)^beta/m^alpha" causality="parameter" variability="fixed">
      <Real min="0.0" max="1e18" start="600000000.0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="rear.damper_y.alpha" valueReference="47" description="Stroke exponent alpha of each lateral damper, eq. (4)" causality="parameter" variability="fixed">
      <Real min="0.0" max="4.0" start="1.1"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="rear.damper_y.beta" valueReference="48" description="Stroke-rate exponent beta of each lateral damper, eq. (4)" causality="parameter" variability="fixed">
      <Real min="0.0" max="4.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="rear.damper_y.eps" valueReference="49" description="Asymmetry eps of each lateral damper, eq. (4): the nonlinear force is scaled by 1+eps on strokes away from centre, 1-eps towards it" causality="parameter" variability="fixed">
      <Real min="-1.0" max="1.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="rear.mu" valueReference="50" description="Friction coefficient of the saturated creep law" causality="parameter" variability="fixed">
      <Real min="0.01" max="2.0" start="0.3"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="rear.flange_stiffness" valueReference="51" description="Lateral stiffness k0 of the flange contact; 0: no flange (the paper); the classic single-wheelset value is 1.823e7 N/m" causality="parameter" variability="fixed">
      <Real unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="0.0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="rear.flange_clearance" valueReference="52" description="Lateral clearance delta before the flange touches" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="0.0" max="0.1" start="0.0091"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="rear.creep_law" valueReference="53" description="Creep law: 0 = linear, eq. (1) (the paper); 1 = saturated, Johnson-Vermeulen on each wheel with normal load Q/2: T = chi*Q*xi*phi(u)/u, u = chi*Q*|xi|/(mu*Q/2), phi = u - u^2/3 + u^3/27 below u = 3 and 1 above" causality="parameter" variability="fixed">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="frame.mass" valueReference="60" description="Frame mass m_f" causality="parameter" variability="fixed">
      <Real unit="kg" min="1.0" max="1e18" start="2600.0"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="frame.yaw_inertia" valueReference="61" description="Yaw moment of inertia I_fz of the frame" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="1.0" max="1e18" start="1400.0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="frame.a" valueReference="62" description="Semi-wheelbase: the front wheelset sits at +a, the rear one at -a" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="0.01" max="100.0" start="1.25"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="frame.ky2" valueReference="63" description="Lateral stiffness of each of the two secondary springs" causality="parameter" variability="fixed">
      <Real unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="150000.0"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="frame.cy2" valueReference="64" description="Lateral coefficient of each of the two secondary dampers" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="0.0" max="1e18" start="20000.0"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="frame.kx2" valueReference="65" description="Longitudinal stiffness of each of the two secondary springs, at +/-b2: yaw stiffness 2*b2^2*kx2" causality="parameter" variability="fixed">
      <Real unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="150000.0"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="frame.cx2" valueReference="66" description="Longitudinal coefficient of each of the two secondary (yaw) dampers, at +/-b2" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="0.0" max="1e18" start="0.0"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="frame.b2" valueReference="67" description="Lateral semi-spacing of the secondary springs and dampers" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="0.01" max="100.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="front.y0" valueReference="70" description="Start value of the lateral displacement y" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="-1.0" max="1.0" start="0.005"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="front.yd0" valueReference="71" description="Start value of the lateral velocity yd" causality="parameter" variability="fixed">
      <Real unit="m/s" displayUnit="mm/s" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="front.psi0" valueReference="72" description="Start value of the yaw angle psi" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="mrad" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="front.psid0" valueReference="73" description="Start value of the yaw rate psid" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="mrad/s" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="rear.y0" valueReference="74" description="Start value of the lateral displacement y" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="rear.yd0" valueReference="75" description="Start value of the lateral velocity yd" causality="parameter" variability="fixed">
      <Real unit="m/s" displayUnit="mm/s" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="rear.psi0" valueReference="76" description="Start value of the yaw angle psi" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="mrad" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="rear.psid0" valueReference="77" description="Start value of the yaw rate psid" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="mrad/s" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="frame.y0" valueReference="78" description="Start value of the lateral displacement y" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="frame.yd0" valueReference="79" description="Start value of the lateral velocity yd" causality="parameter" variability="fixed">
      <Real unit="m/s" displayUnit="mm/s" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="frame.psi0" valueReference="80" description="Start value of the yaw angle psi" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="mrad" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="frame.psid0" valueReference="81" description="Start value of the yaw rate psid" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="mrad/s" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="front.track_y" valueReference="85" description="Lateral alignment of the track under the front wheelset" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="front.track_yd" valueReference="86" description="Time rate of front.track_y" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="rear.track_y" valueReference="87" description="Lateral alignment of the track under the rear wheelset (the front one&apos;s 2a/v earlier on one alignment)" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="rear.track_yd" valueReference="88" description="Time rate of rear.track_y" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="v" valueReference="89" description="Forward speed of the bogie" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="km/h" min="1.0" max="300.0" start="30.0"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="front.y" valueReference="100" description="Lateral displacement of the front wheelset" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="front.yd" valueReference="101" description="Lateral velocity of the front wheelset" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="front.psi" valueReference="102" description="Yaw angle of the front wheelset" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="mrad"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="front.psid" valueReference="103" description="Yaw rate of the front wheelset" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="mrad/s"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="front.E_diss" valueReference="104" description="Energy dissipated by the front wheelset&apos;s dampers" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="front.Y" valueReference="105" description="Lateral wheel-rail force of the front wheelset, 2*Ty" causality="output" variability="continuous">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="front.flange_force" valueReference="106" description="Flange force on the front wheelset" causality="output" variability="continuous">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="rear.y" valueReference="107" description="Lateral displacement of the rear wheelset" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="rear.yd" valueReference="108" description="Lateral velocity of the rear wheelset" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="rear.psi" valueReference="109" description="Yaw angle of the rear wheelset" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="mrad"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="rear.psid" valueReference="110" description="Yaw rate of the rear wheelset" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="mrad/s"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="rear.E_diss" valueReference="111" description="Energy dissipated by the rear wheelset&apos;s dampers" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="rear.Y" valueReference="112" description="Lateral wheel-rail force of the rear wheelset, 2*Ty" causality="output" variability="continuous">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="rear.flange_force" valueReference="113" description="Flange force on the rear wheelset" causality="output" variability="continuous">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="frame.y" valueReference="114" description="Lateral displacement of the frame centre" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="frame.yd" valueReference="115" description="Lateral velocity of the frame centre" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="frame.psi" valueReference="116" description="Yaw angle of the frame" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="mrad"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="frame.psid" valueReference="117" description="Yaw rate of the frame" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="mrad/s"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="frame.E_diss" valueReference="118" description="Energy dissipated in the secondary dampers" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="der(front.y)" valueReference="140" description="Time derivative of front.y" causality="local" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" derivative="74"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="der(front.yd)" valueReference="141" description="Time derivative of front.yd, eq. (3)" causality="local" variability="continuous">
      <Real unit="m/s2" derivative="75"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="der(front.psi)" valueReference="142" description="Time derivative of front.psi" causality="local" variability="continuous">
      <Real unit="rad/s" displayUnit="mrad/s" derivative="76"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="der(front.psid)" valueReference="143" description="Time derivative of front.psid, eq. (3)" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="77"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="der(front.E_diss)" valueReference="144" description="Power dissipated by the front wheelset&apos;s dampers" causality="local" variability="continuous">
      <Real unit="W" derivative="78"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="der(rear.y)" valueReference="145" description="Time derivative of rear.y" causality="local" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" derivative="81"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="der(rear.yd)" valueReference="146" description="Time derivative of rear.yd, eq. (3)" causality="local" variability="continuous">
      <Real unit="m/s2" derivative="82"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="der(rear.psi)" valueReference="147" description="Time derivative of rear.psi" causality="local" variability="continuous">
      <Real unit="rad/s" displayUnit="mrad/s" derivative="83"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="der(rear.psid)" valueReference="148" description="Time derivative of rear.psid, eq. (3)" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="84"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="der(rear.E_diss)" valueReference="149" description="Power dissipated by the rear wheelset&apos;s dampers" causality="local" variability="continuous">
      <Real unit="W" derivative="85"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="der(frame.y)" valueReference="150" description="Time derivative of frame.y" causality="local" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" derivative="88"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="der(frame.yd)" valueReference="151" description="Lateral acceleration of the frame" causality="local" variability="continuous">
      <Real unit="m/s2" derivative="89"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="der(frame.psi)" valueReference="152" description="Time derivative of frame.psi" causality="local" variability="continuous">
      <Real unit="rad/s" displayUnit="mrad/s" derivative="90"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="der(frame.psid)" valueReference="153" description="Yaw acceleration of the frame" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="91"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="der(frame.E_diss)" valueReference="154" description="Power dissipated in the secondary dampers" causality="local" variability="continuous">
      <Real unit="W" derivative="92"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="switching.front.damper_y_stroke" valueReference="170" description="Event indicator 0 of the front wheelset (as the wheelset FMU&apos;s switching.damper_y_stroke)" causality="local" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="switching.front.damper_y_rate" valueReference="171" description="Event indicator 1 of the front wheelset (as the wheelset FMU&apos;s switching.damper_y_rate)" causality="local" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="switching.front.damper_x_stroke" valueReference="172" description="Event indicator 2 of the front wheelset (as the wheelset FMU&apos;s switching.damper_x_stroke)" causality="local" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="switching.front.damper_x_rate" valueReference="173" description="Event indicator 3 of the front wheelset (as the wheelset FMU&apos;s switching.damper_x_rate)" causality="local" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="switching.front.flange" valueReference="174" description="Event indicator 4 of the front wheelset (as the wheelset FMU&apos;s switching.flange)" causality="local" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="switching.front.saturation" valueReference="175" description="Event indicator 5 of the front wheelset (as the wheelset FMU&apos;s switching.saturation)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="switching.rear.damper_y_stroke" valueReference="176" description="Event indicator 0 of the rear wheelset (as the wheelset FMU&apos;s switching.damper_y_stroke)" causality="local" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="switching.rear.damper_y_rate" valueReference="177" description="Event indicator 1 of the rear wheelset (as the wheelset FMU&apos;s switching.damper_y_rate)" causality="local" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="switching.rear.damper_x_stroke" valueReference="178" description="Event indicator 2 of the rear wheelset (as the wheelset FMU&apos;s switching.damper_x_stroke)" causality="local" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="switching.rear.damper_x_rate" valueReference="179" description="Event indicator 3 of the rear wheelset (as the wheelset FMU&apos;s switching.damper_x_rate)" causality="local" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="switching.rear.flange" valueReference="180" description="Event indicator 4 of the rear wheelset (as the wheelset FMU&apos;s switching.flange)" causality="local" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="switching.rear.saturation" valueReference="181" description="Event indicator 5 of the rear wheelset (as the wheelset FMU&apos;s switching.saturation)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="front.Y_rate" valueReference="190" description="Time derivative of front.Y with the inputs held (as the wheelset FMU&apos;s Y_rate)" causality="local" variability="continuous">
      <Real unit="N/s" displayUnit="kN/s"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="rear.Y_rate" valueReference="191" description="Time derivative of rear.Y with the inputs held (as the wheelset FMU&apos;s Y_rate)" causality="local" variability="continuous">
      <Real unit="N/s" displayUnit="kN/s"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="74" dependencies="74" dependenciesKind="dependent"/>
      <Unknown index="75" dependencies="75" dependenciesKind="dependent"/>
      <Unknown index="76" dependencies="76" dependenciesKind="dependent"/>
      <Unknown index="77" dependencies="77" dependenciesKind="dependent"/>
      <Unknown index="78" dependencies="78" dependenciesKind="dependent"/>
      <Unknown index="79" dependencies="69 73 74 75 76 77" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="80" dependencies="69 74" dependenciesKind="dependent dependent"/>
      <Unknown index="81" dependencies="81" dependenciesKind="dependent"/>
      <Unknown index="82" dependencies="82" dependenciesKind="dependent"/>
      <Unknown index="83" dependencies="83" dependenciesKind="dependent"/>
      <Unknown index="84" dependencies="84" dependenciesKind="dependent"/>
      <Unknown index="85" dependencies="85" dependenciesKind="dependent"/>
      <Unknown index="86" dependencies="71 73 81 82 83 84" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="87" dependencies="71 81" dependenciesKind="dependent dependent"/>
      <Unknown index="88" dependencies="88" dependenciesKind="dependent"/>
      <Unknown index="89" dependencies="89" dependenciesKind="dependent"/>
      <Unknown index="90" dependencies="90" dependenciesKind="dependent"/>
      <Unknown index="91" dependencies="91" dependenciesKind="dependent"/>
      <Unknown index="92" dependencies="92" dependenciesKind="dependent"/>
    </Outputs>
    <Derivatives>
      <Unknown index="93" dependencies="75" dependenciesKind="dependent"/>
      <Unknown index="94" dependencies="69 73 74 75 76 77 88 89 90 91" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="95" dependencies="77" dependenciesKind="dependent"/>
      <Unknown index="96" dependencies="69 73 74 75 76 77 90 91" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="97" dependencies="74 75 76 77 88 89 90 91" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="98" dependencies="82" dependenciesKind="dependent"/>
      <Unknown index="99" dependencies="71 73 81 82 83 84 88 89 90 91" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="100" dependencies="84" dependenciesKind="dependent"/>
      <Unknown index="101" dependencies="71 73 81 82 83 84 90 91" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="102" dependencies="81 82 83 84 88 89 90 91" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="103" dependencies="89" dependenciesKind="dependent"/>
      <Unknown index="104" dependencies="74 75 81 82 88 89 90 91" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="105" dependencies="91" dependenciesKind="dependent"/>
      <Unknown index="106" dependencies="74 75 76 77 81 82 83 84 88 89 90 91" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="107" dependencies="89 91" dependenciesKind="dependent dependent"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="74" dependencies="57" dependenciesKind="dependent"/>
      <Unknown index="75" dependencies="58" dependenciesKind="dependent"/>
      <Unknown index="76" dependencies="59" dependenciesKind="dependent"/>
      <Unknown index="77" dependencies="60" dependenciesKind="dependent"/>
      <Unknown index="78" dependencies="" dependenciesKind=""/>
      <Unknown index="79" dependencies="4 5 6 7 8 21 24 57 58 59 60 69 73" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="80" dependencies="22 23 57 69" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="81" dependencies="61" dependenciesKind="dependent"/>
      <Unknown index="82" dependencies="62" dependenciesKind="dependent"/>
      <Unknown index="83" dependencies="63" dependenciesKind="dependent"/>
      <Unknown index="84" dependencies="64" dependenciesKind="dependent"/>
      <Unknown index="85" dependencies="" dependenciesKind=""/>
      <Unknown index="86" dependencies="28 29 30 31 32 45 48 61 62 63 64 71 73" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="87" dependencies="46 47 61 71" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="88" dependencies="65" dependenciesKind="dependent"/>
      <Unknown index="89" dependencies="66" dependenciesKind="dependent"/>
      <Unknown index="90" dependencies="67" dependenciesKind="dependent"/>
      <Unknown index="91" dependencies="68" dependenciesKind="dependent"/>
      <Unknown index="92" dependencies="" dependenciesKind=""/>
      <Unknown index="93" dependencies="58" dependenciesKind="dependent"/>
      <Unknown index="94" dependencies="1 4 5 6 7 8 10 16 17 18 19 20 21 22 23 24 51 57 58 59 60 65 66 67 68 69 73" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="95" dependencies="60" dependenciesKind="dependent"/>
      <Unknown index="96" dependencies="2 3 4 5 6 7 8 9 11 12 13 14 15 21 24 57 58 59 60 67 68 69 73" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="97" dependencies="3 11 12 13 14 15 16 17 18 19 20 51 57 58 59 60 65 66 67 68" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="98" dependencies="62" dependenciesKind="dependent"/>
      <Unknown index="99" dependencies="25 28 29 30 31 32 34 40 41 42 43 44 45 46 47 48 51 61 62 63 64 65 66 67 68 71 73" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="100" dependencies="64" dependenciesKind="dependent"/>
      <Unknown index="101" dependencies="26 27 28 29 30 31 32 33 35 36 37 38 39 45 48 61 62 63 64 67 68 71 73" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="102" dependencies="27 35 36 37 38 39 40 41 42 43 44 51 61 62 63 64 65 66 67 68" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="103" dependencies="66" dependenciesKind="dependent"/>
      <Unknown index="104" dependencies="10 16 17 18 19 20 34 40 41 42 43 44 49 51 52 53 57 58 61 62 65 66 67 68" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="105" dependencies="68" dependenciesKind="dependent"/>
      <Unknown index="106" dependencies="3 9 10 11 12 13 14 15 16 17 18 19 20 27 33 34 35 36 37 38 39 40 41 42 43 44 50 51 54 55 56 57 58 59 60 61 62 63 64 65 66 67 68" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="107" dependencies="53 55 56 66 68" dependenciesKind="dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
