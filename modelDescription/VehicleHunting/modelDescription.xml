<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="VehicleHunting" guid="{10a25b87-d3b9-0644-4964-f0262a4dea0e}" description="Railway vehicle as one unit: a carbody (lateral, yaw, roll) on the secondary suspensions of two bogies, each a frame with two of the paper&apos;s wheelsets (their dampers and contact options): the reference for co-simulations of the CarBody, BogieFrame and wheelset FMUs" version="0.1.0" generationTool="wheelset_hunting 0.1.0" variableNamingConvention="structured" numberOfEventIndicators="24">
  <ModelExchange modelIdentifier="VehicleHunting" completedIntegratorStepNotNeeded="true" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
  <CoSimulation modelIdentifier="VehicleHunting" canHandleVariableCommunicationStepSize="true" canInterpolateInputs="true" maxOutputDerivativeOrder="1" canRunAsynchronuously="false" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true" providesDirectionalDerivative="true"/>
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
    <ScalarVariable name="front.lead.m0" valueReference="0" description="Wheelset mass" causality="parameter" variability="fixed">
      <Real unit="kg" min="1.0" max="1e18" start="1500.0"/>
    </ScalarVariable>
    <!-- index 2 -->
    <ScalarVariable name="front.lead.I0z" valueReference="1" description="Central yaw moment of inertia of the wheelset" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="1.0" max="1e18" start="874.0"/>
    </ScalarVariable>
    <!-- index 3 -->
    <ScalarVariable name="front.lead.b" valueReference="2" description="Lateral semi-spacing of the longitudinal springs and dampers, their yaw arm" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="0.01" max="100.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 4 -->
    <ScalarVariable name="front.lead.e" valueReference="3" description="Half the lateral distance between the wheel-rail contact points" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="0.01" max="100.0" start="0.75"/>
    </ScalarVariable>
    <!-- index 5 -->
    <ScalarVariable name="front.lead.r" valueReference="4" description="Nominal rolling radius" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="0.01" max="100.0" start="0.46"/>
    </ScalarVariable>
    <!-- index 6 -->
    <ScalarVariable name="front.lead.lambda" valueReference="5" description="Equivalent conicity of the wheel treads" causality="parameter" variability="fixed">
      <Real min="0.0" max="1.0" start="0.13"/>
    </ScalarVariable>
    <!-- index 7 -->
    <ScalarVariable name="front.lead.Q" valueReference="6" description="Axle load (the paper prints 75,000 kN; it is 75 kN)" causality="parameter" variability="fixed">
      <Real unit="N" displayUnit="kN" min="1000.0" max="10000000.0" start="75000.0"/>
    </ScalarVariable>
    <!-- index 8 -->
    <ScalarVariable name="front.lead.chi" valueReference="7" description="Creep (pseudo-sliding) coefficient, equal lateral and longitudinal, eq. (1); the paper covers 50 to 400; tunable during the run (wet or dry rail)" causality="parameter" variability="tunable">
      <Real min="0.0" max="10000.0" start="100.0"/>
    </ScalarVariable>
    <!-- index 9 -->
    <ScalarVariable name="front.lead.kx" valueReference="8" description="Longitudinal stiffness of each elastic joint" causality="parameter" variability="fixed">
      <Real unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="900000.0"/>
    </ScalarVariable>
    <!-- index 10 -->
    <ScalarVariable name="front.lead.ky" valueReference="9" description="Lateral stiffness of each elastic joint" causality="parameter" variability="fixed">
      <Real unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="543000.0"/>
    </ScalarVariable>
    <!-- index 11 -->
    <ScalarVariable name="front.lead.damper_x.c" valueReference="10" description="Linear viscous coefficient c of each longitudinal damper, eq. (4)" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0.0" max="1e18" start="500.0"/>
    </ScalarVariable>
    <!-- index 12 -->
    <ScalarVariable name="front.lead.damper_x.a" valueReference="11" description="Coefficient a of the nonlinear term of each longitudinal damper, eq. (4), in N*(s/m)^beta/m^alpha" causality="parameter" variability="fixed">
      <Real min="0.0" max="1e18" start="600000000.0"/>
    </ScalarVariable>
    <!-- index 13 -->
    <ScalarVariable name="front.lead.damper_x.alpha" valueReference="12" description="Stroke exponent alpha of each longitudinal damper, eq. (4)" causality="parameter" variability="fixed">
      <Real min="0.0" max="4.0" start="1.1"/>
    </ScalarVariable>
    <!-- index 14 -->
    <ScalarVariable name="front.lead.damper_x.beta" valueReference="13" description="Stroke-rate exponent beta of each longitudinal damper, eq. (4)" causality="parameter" variability="fixed">
      <Real min="0.0" max="4.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 15 -->
    <ScalarVariable name="front.lead.damper_x.eps" valueReference="14" description="Asymmetry eps of each longitudinal damper, eq. (4): the nonlinear force is scaled by 1+eps on strokes away from centre, 1-eps towards it" causality="parameter" variability="fixed">
      <Real min="-1.0" max="1.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 16 -->
    <ScalarVariable name="front.lead.damper_y.c" valueReference="15" description="Linear viscous coefficient c of each lateral damper, eq. (4)" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0.0" max="1e18" start="500.0"/>
    </ScalarVariable>
    <!-- index 17 -->
    <ScalarVariable name="front.lead.damper_y.a" valueReference="16" description="Coefficient a of the nonlinear term of each lateral damper, eq. (4), in N*(s/m)^beta/m^alpha" causality="parameter" variability="fixed">
      <Real min="0.0" max="1e18" start="600000000.0"/>
    </ScalarVariable>
    <!-- index 18 -->
    <ScalarVariable name="front.lead.damper_y.alpha" valueReference="17" description="Stroke exponent alpha of each lateral damper, eq. (4)" causality="parameter" variability="fixed">
      <Real min="0.0" max="4.0" start="1.1"/>
    </ScalarVariable>
    <!-- index 19 -->
    <ScalarVariable name="front.lead.damper_y.beta" valueReference="18" description="Stroke-rate exponent beta of each lateral damper, eq. (4)" causality="parameter" variability="fixed">
      <Real min="0.0" max="4.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 20 -->
    <ScalarVariable name="front.lead.damper_y.eps" valueReference="19" description="Asymmetry eps of each lateral damper, eq. (4): the nonlinear force is scaled by 1+eps on strokes away from centre, 1-eps towards it" causality="parameter" variability="fixed">
      <Real min="-1.0" max="1.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 21 -->
    <ScalarVariable name="front.lead.mu" valueReference="20" description="Friction coefficient of the saturated creep law" causality="parameter" variability="fixed">
      <Real min="0.01" max="2.0" start="0.3"/>
    </ScalarVariable>
    <!-- index 22 -->
    <ScalarVariable name="front.lead.flange_stiffness" valueReference="21" description="Lateral stiffness k0 of the flange contact; 0: no flange (the paper); the classic single-wheelset value is 1.823e7 N/m" causality="parameter" variability="fixed">
      <Real unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="0.0"/>
    </ScalarVariable>
    <!-- index 23 -->
    <ScalarVariable name="front.lead.flange_clearance" valueReference="22" description="Lateral clearance delta before the flange touches" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="0.0" max="0.1" start="0.0091"/>
    </ScalarVariable>
    <!-- index 24 -->
    <ScalarVariable name="front.lead.creep_law" valueReference="23" description="Creep law: 0 = linear, eq. (1) (the paper); 1 = saturated, Johnson-Vermeulen on each wheel with normal load Q/2: T = chi*Q*xi*phi(u)/u, u = chi*Q*|xi|/(mu*Q/2), phi = u - u^2/3 + u^3/27 below u = 3 and 1 above" causality="parameter" variability="fixed">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 25 -->
    <ScalarVariable name="front.trail.m0" valueReference="30" description="Wheelset mass" causality="parameter" variability="fixed">
      <Real unit="kg" min="1.0" max="1e18" start="1500.0"/>
    </ScalarVariable>
    <!-- index 26 -->
    <ScalarVariable name="front.trail.I0z" valueReference="31" description="Central yaw moment of inertia of the wheelset" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="1.0" max="1e18" start="874.0"/>
    </ScalarVariable>
    <!-- index 27 -->
    <ScalarVariable name="front.trail.b" valueReference="32" description="Lateral semi-spacing of the longitudinal springs and dampers, their yaw arm" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="0.01" max="100.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 28 -->
    <ScalarVariable name="front.trail.e" valueReference="33" description="Half the lateral distance between the wheel-rail contact points" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="0.01" max="100.0" start="0.75"/>
    </ScalarVariable>
    <!-- index 29 -->
    <ScalarVariable name="front.trail.r" valueReference="34" description="Nominal rolling radius" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="0.01" max="100.0" start="0.46"/>
    </ScalarVariable>
    <!-- index 30 -->
    <ScalarVariable name="front.trail.lambda" valueReference="35" description="Equivalent conicity of the wheel treads" causality="parameter" variability="fixed">
      <Real min="0.0" max="1.0" start="0.13"/>
    </ScalarVariable>
    <!-- index 31 -->
    <ScalarVariable name="front.trail.Q" valueReference="36" description="Axle load (the paper prints 75,000 kN; it is 75 kN)" causality="parameter" variability="fixed">
      <Real unit="N" displayUnit="kN" min="1000.0" max="10000000.0" start="75000.0"/>
    </ScalarVariable>
    <!-- index 32 -->
    <ScalarVariable name="front.trail.chi" valueReference="37" description="Creep (pseudo-sliding) coefficient, equal lateral and longitudinal, eq. (1); the paper covers 50 to 400; tunable during the run (wet or dry rail)" causality="parameter" variability="tunable">
      <Real min="0.0" max="10000.0" start="100.0"/>
    </ScalarVariable>
    <!-- index 33 -->
    <ScalarVariable name="front.trail.kx" valueReference="38" description="Longitudinal stiffness of each elastic joint" causality="parameter" variability="fixed">
      <Real unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="900000.0"/>
    </ScalarVariable>
    <!-- index 34 -->
    <ScalarVariable name="front.trail.ky" valueReference="39" description="Lateral stiffness of each elastic joint" causality="parameter" variability="fixed">
      <Real unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="543000.0"/>
    </ScalarVariable>
    <!-- index 35 -->
    <ScalarVariable name="front.trail.damper_x.c" valueReference="40" description="Linear viscous coefficient c of each longitudinal damper, eq. (4)" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0.0" max="1e18" start="500.0"/>
    </ScalarVariable>
    <!-- index 36 -->
    <ScalarVariable name="front.trail.damper_x.a" valueReference="41" description="Coefficient a of the nonlinear term of each longitudinal damper, eq. (4), in N*(s/m)^beta/m^alpha" causality="parameter" variability="fixed">
      <Real min="0.0" max="1e18" start="600000000.0"/>
    </ScalarVariable>
    <!-- index 37 -->
    <ScalarVariable name="front.trail.damper_x.alpha" valueReference="42" description="Stroke exponent alpha of each longitudinal damper, eq. (4)" causality="parameter" variability="fixed">
      <Real min="0.0" max="4.0" start="1.1"/>
    </ScalarVariable>
    <!-- index 38 -->
    <ScalarVariable name="front.trail.damper_x.beta" valueReference="43" description="Stroke-rate exponent beta of each longitudinal damper, eq. (4)" causality="parameter" variability="fixed">
      <Real min="0.0" max="4.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 39 -->
    <ScalarVariable name="front.trail.damper_x.eps" valueReference="44" description="Asymmetry eps of each longitudinal damper, eq. (4): the nonlinear force is scaled by 1+eps on strokes away from centre, 1-eps towards it" causality="parameter" variability="fixed">
      <Real min="-1.0" max="1.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 40 -->
    <ScalarVariable name="front.trail.damper_y.c" valueReference="45" description="Linear viscous coefficient c of each lateral damper, eq. (4)" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0.0" max="1e18" start="500.0"/>
    </ScalarVariable>
    <!-- index 41 -->
    <ScalarVariable name="front.trail.damper_y.a" valueReference="46" description="Coefficient a of the nonlinear term of each lateral damper, eq. (4), in N*(s/m)^beta/m^alpha" causality="parameter" variability="fixed">
      <Real min="0.0" max="1e18" start="600000000.0"/>
    </ScalarVariable>
    <!-- index 42 -->
    <ScalarVariable name="front.trail.damper_y.alpha" valueReference="47" description="Stroke exponent alpha of each lateral damper, eq. (4)" causality="parameter" variability="fixed">
      <Real min="0.0" max="4.0" start="1.1"/>
    </ScalarVariable>
    <!-- index 43 -->
    <ScalarVariable name="front.trail.damper_y.beta" valueReference="48" description="Stroke-rate exponent beta of each lateral damper, eq. (4)" causality="parameter" variability="fixed">
      <Real min="0.0" max="4.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 44 -->
    <ScalarVariable name="front.trail.damper_y.eps" valueReference="49" description="Asymmetry eps of each lateral damper, eq. (4): the nonlinear force is scaled by 1+eps on strokes away from centre, 1-eps towards it" causality="parameter" variability="fixed">
      <Real min="-1.0" max="1.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 45 -->
    <ScalarVariable name="front.trail.mu" valueReference="50" description="Friction coefficient of the saturated creep law" causality="parameter" variability="fixed">
      <Real min="0.01" max="2.0" start="0.3"/>
    </ScalarVariable>
    <!-- index 46 -->
    <ScalarVariable name="front.trail.flange_stiffness" valueReference="51" description="Lateral stiffness k0 of the flange contact; 0: no flange (the paper); the classic single-wheelset value is 1.823e7 N/m" causality="parameter" variability="fixed">
      <Real unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="0.0"/>
    </ScalarVariable>
    <!-- index 47 -->
    <ScalarVariable name="front.trail.flange_clearance" valueReference="52" description="Lateral clearance delta before the flange touches" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="0.0" max="0.1" start="0.0091"/>
    </ScalarVariable>
    <!-- index 48 -->
    <ScalarVariable name="front.trail.creep_law" valueReference="53" description="Creep law: 0 = linear, eq. (1) (the paper); 1 = saturated, Johnson-Vermeulen on each wheel with normal load Q/2: T = chi*Q*xi*phi(u)/u, u = chi*Q*|xi|/(mu*Q/2), phi = u - u^2/3 + u^3/27 below u = 3 and 1 above" causality="parameter" variability="fixed">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 49 -->
    <ScalarVariable name="rear.lead.m0" valueReference="60" description="Wheelset mass" causality="parameter" variability="fixed">
      <Real unit="kg" min="1.0" max="1e18" start="1500.0"/>
    </ScalarVariable>
    <!-- index 50 -->
    <ScalarVariable name="rear.lead.I0z" valueReference="61" description="Central yaw moment of inertia of the wheelset" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="1.0" max="1e18" start="874.0"/>
    </ScalarVariable>
    <!-- index 51 -->
    <ScalarVariable name="rear.lead.b" valueReference="62" description="Lateral semi-spacing of the longitudinal springs and dampers, their yaw arm" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="0.01" max="100.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 52 -->
    <ScalarVariable name="rear.lead.e" valueReference="63" description="Half the lateral distance between the wheel-rail contact points" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="0.01" max="100.0" start="0.75"/>
    </ScalarVariable>
    <!-- index 53 -->
    <ScalarVariable name="rear.lead.r" valueReference="64" description="Nominal rolling radius" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="0.01" max="100.0" start="0.46"/>
    </ScalarVariable>
    <!-- index 54 -->
    <ScalarVariable name="rear.lead.lambda" valueReference="65" description="Equivalent conicity of the wheel treads" causality="parameter" variability="fixed">
      <Real min="0.0" max="1.0" start="0.13"/>
    </ScalarVariable>
    <!-- index 55 -->
    <ScalarVariable name="rear.lead.Q" valueReference="66" description="Axle load (the paper prints 75,000 kN; it is 75 kN)" causality="parameter" variability="fixed">
      <Real unit="N" displayUnit="kN" min="1000.0" max="10000000.0" start="75000.0"/>
    </ScalarVariable>
    <!-- index 56 -->
    <ScalarVariable name="rear.lead.chi" valueReference="67" description="Creep (pseudo-sliding) coefficient, equal lateral and longitudinal, eq. (1); the paper covers 50 to 400; tunable during the run (wet or dry rail)" causality="parameter" variability="tunable">
      <Real min="0.0" max="10000.0" start="100.0"/>
    </ScalarVariable>
    <!-- index 57 -->
    <ScalarVariable name="rear.lead.kx" valueReference="68" description="Longitudinal stiffness of each elastic joint" causality="parameter" variability="fixed">
      <Real unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="900000.0"/>
    </ScalarVariable>
    <!-- index 58 -->
    <ScalarVariable name="rear.lead.ky" valueReference="69" description="Lateral stiffness of each elastic joint" causality="parameter" variability="fixed">
      <Real unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="543000.0"/>
    </ScalarVariable>
    <!-- index 59 -->
    <ScalarVariable name="rear.lead.damper_x.c" valueReference="70" description="Linear viscous coefficient c of each longitudinal damper, eq. (4)" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0.0" max="1e18" start="500.0"/>
    </ScalarVariable>
    <!-- index 60 -->
    <ScalarVariable name="rear.lead.damper_x.a" valueReference="71" description="Coefficient a of the nonlinear term of each longitudinal damper, eq. (4), in N*(s/m)^beta/m^alpha" causality="parameter" variability="fixed">
      <Real min="0.0" max="1e18" start="600000000.0"/>
    </ScalarVariable>
    <!-- index 61 -->
    <ScalarVariable name="rear.lead.damper_x.alpha" valueReference="72" description="Stroke exponent alpha of each longitudinal damper, eq. (4)" causality="parameter" variability="fixed">
      <Real min="0.0" max="4.0" start="1.1"/>
    </ScalarVariable>
    <!-- index 62 -->
    <ScalarVariable name="rear.lead.damper_x.beta" valueReference="73" description="Stroke-rate exponent beta of each longitudinal damper, eq. (4)" causality="parameter" variability="fixed">
      <Real min="0.0" max="4.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 63 -->
    <ScalarVariable name="rear.lead.damper_x.eps" valueReference="74" description="Asymmetry eps of each longitudinal damper, eq. (4): the nonlinear force is scaled by 1+eps on strokes away from centre, 1-eps towards it" causality="parameter" variability="fixed">
      <Real min="-1.0" max="1.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 64 -->
    <ScalarVariable name="rear.lead.damper_y.c" valueReference="75" description="Linear viscous coefficient c of each lateral damper, eq. (4)" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0.0" max="1e18" start="500.0"/>
    </ScalarVariable>
    <!-- index 65 -->
    <ScalarVariable name="rear.lead.damper_y.a" valueReference="76" description="Coefficient a of the nonlinear term of each lateral damper, eq. (4), in N*(s/m)^beta/m^alpha" causality="parameter" variability="fixed">
      <Real min="0.0" max="1e18" start="600000000.0"/>
    </ScalarVariable>
    <!-- index 66 -->
    <ScalarVariable name="rear.lead.damper_y.alpha" valueReference="77" description="Stroke exponent alpha of each lateral damper, eq. (4)" causality="parameter" variability="fixed">
      <Real min="0.0" max="4.0" start="1.1"/>
    </ScalarVariable>
    <!-- index 67 -->
    <ScalarVariable name="rear.lead.damper_y.beta" valueReference="78" description="Stroke-rate exponent beta of each lateral damper, eq. (4)" causality="parameter" variability="fixed">
      <Real min="0.0" max="4.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 68 -->
    <ScalarVariable name="rear.lead.damper_y.eps" valueReference="79" description="Asymmetry eps of each lateral damper, eq. (4): the nonlinear force is scaled by 1+eps on strokes away from centre, 1-eps towards it" causality="parameter" variability="fixed">
      <Real min="-1.0" max="1.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 69 -->
    <ScalarVariable name="rear.lead.mu" valueReference="80" description="Friction coefficient of the saturated creep law" causality="parameter" variability="fixed">
      <Real min="0.01" max="2.0" start="0.3"/>
    </ScalarVariable>
    <!-- index 70 -->
    <ScalarVariable name="rear.lead.flange_stiffness" valueReference="81" description="Lateral stiffness k0 of the flange contact; 0: no flange (the paper); the classic single-wheelset value is 1.823e7 N/m" causality="parameter" variability="fixed">
      <Real unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="0.0"/>
    </ScalarVariable>
    <!-- index 71 -->
    <ScalarVariable name="rear.lead.flange_clearance" valueReference="82" description="Lateral clearance delta before the flange touches" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="0.0" max="0.1" start="0.0091"/>
    </ScalarVariable>
    <!-- index 72 -->
    <ScalarVariable name="rear.lead.creep_law" valueReference="83" description="Creep law: 0 = linear, eq. (1) (the paper); 1 = saturated, Johnson-Vermeulen on each wheel with normal load Q/2: T = chi*Q*xi*phi(u)/u, u = chi*Q*|xi|/(mu*Q/2), phi = u - u^2/3 + u^3/27 below u = 3 and 1 above" causality="parameter" variability="fixed">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 73 -->
    <ScalarVariable name="rear.trail.m0" valueReference="90" description="Wheelset mass" causality="parameter" variability="fixed">
      <Real unit="kg" min="1.0" max="1e18" start="1500.0"/>
    </ScalarVariable>
    <!-- index 74 -->
    <ScalarVariable name="rear.trail.I0z" valueReference="91" description="Central yaw moment of inertia of the wheelset" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="1.0" max="1e18" start="874.0"/>
    </ScalarVariable>
    <!-- index 75 -->
    <ScalarVariable name="rear.trail.b" valueReference="92" description="Lateral semi-spacing of the longitudinal springs and dampers, their yaw arm" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="0.01" max="100.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 76 -->
    <ScalarVariable name="rear.trail.e" valueReference="93" description="Half the lateral distance between the wheel-rail contact points" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="0.01" max="100.0" start="0.75"/>
    </ScalarVariable>
    <!-- index 77 -->
    <ScalarVariable name="rear.trail.r" valueReference="94" description="Nominal rolling radius" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="0.01" max="100.0" start="0.46"/>
    </ScalarVariable>
    <!-- index 78 -->
    <ScalarVariable name="rear.trail.lambda" valueReference="95" description="Equivalent conicity of the wheel treads" causality="parameter" variability="fixed">
      <Real min="0.0" max="1.0" start="0.13"/>
    </ScalarVariable>
    <!-- index 79 -->
    <ScalarVariable name="rear.trail.Q" valueReference="96" description="Axle load (the paper prints 75,000 kN; it is 75 kN)" causality="parameter" variability="fixed">
      <Real unit="N" displayUnit="kN" min="1000.0" max="10000000.0" start="75000.0"/>
    </ScalarVariable>
    <!-- index 80 -->
    <ScalarVariable name="rear.trail.chi" valueReference="97" description="Creep (pseudo-sliding) coefficient, equal lateral and longitudinal, eq. (1); the paper covers 50 to 400; tunable during the run (wet or dry rail)" causality="parameter" variability="tunable">
      <Real min="0.0" max="10000.0" start="100.0"/>
    </ScalarVariable>
    <!-- index 81 -->
    <ScalarVariable name="rear.trail.kx" valueReference="98" description="Longitudinal stiffness of each elastic joint" causality="parameter" variability="fixed">
      <Real unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="900000.0"/>
    </ScalarVariable>
    <!-- index 82 -->
    <ScalarVariable name="rear.trail.ky" valueReference="99" description="Lateral stiffness of each elastic joint" causality="parameter" variability="fixed">
      <Real unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="543000.0"/>
    </ScalarVariable>
    <!-- index 83 -->
    <ScalarVariable name="rear.trail.damper_x.c" valueReference="100" description="Linear viscous coefficient c of each longitudinal damper, eq. (4)" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0.0" max="1e18" start="500.0"/>
    </ScalarVariable>
    <!-- index 84 -->
    <ScalarVariable name="rear.trail.damper_x.a" valueReference="101" description="Coefficient a of the nonlinear term of each longitudinal damper, eq. (4), in N*(s/m)^beta/m^alpha" causality="parameter" variability="fixed">
      <Real min="0.0" max="1e18" start="600000000.0"/>
    </ScalarVariable>
    <!-- index 85 -->
    <ScalarVariable name="rear.trail.damper_x.alpha" valueReference="102" description="Stroke exponent alpha of each longitudinal damper, eq. (4)" causality="parameter" variability="fixed">
      <Real min="0.0" max="4.0" start="1.1"/>
    </ScalarVariable>
    <!-- index 86 -->
    <ScalarVariable name="rear.trail.damper_x.beta" valueReference="103" description="Stroke-rate exponent beta of each longitudinal damper, eq. (4)" causality="parameter" variability="fixed">
      <Real min="0.0" max="4.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 87 -->
    <ScalarVariable name="rear.trail.damper_x.eps" valueReference="104" description="Asymmetry eps of each longitudinal damper, eq. (4): the nonlinear force is scaled by 1+eps on strokes away from centre, 1-eps towards it" causality="parameter" variability="fixed">
      <Real min="-1.0" max="1.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 88 -->
    <ScalarVariable name="rear.trail.damper_y.c" valueReference="105" description="Linear viscous coefficient c of each lateral damper, eq. (4)" causality="parameter" variability="fixed">
      <Real unit="N.s/m" min="0.0" max="1e18" start="500.0"/>
    </ScalarVariable>
    <!-- index 89 -->
    <ScalarVariable name="rear.trail.damper_y.a" valueReference="106" description="Coefficient a of the nonlinear term of each lateral damper, eq. (4), in N*(s/m)^beta/m^alpha" causality="parameter" variability="fixed">
      <Real min="0.0" max="1e18" start="600000000.0"/>
    </ScalarVariable>
    <!-- index 90 -->
    <ScalarVariable name="rear.trail.damper_y.alpha" valueReference="107" description="Stroke exponent alpha of each lateral damper, eq. (4)" causality="parameter" variability="fixed">
      <Real min="0.0" max="4.0" start="1.1"/>
    </ScalarVariable>
    <!-- index 91 -->
    <ScalarVariable name="rear.trail.damper_y.beta" valueReference="108" description="Stroke-rate exponent beta of each lateral damper, eq. (4)" causality="parameter" variability="fixed">
      <Real min="0.0" max="4.0" start="2.0"/>
    </ScalarVariable>
    <!-- index 92 -->
    <ScalarVariable name="rear.trail.damper_y.eps" valueReference="109" description="Asymmetry eps of each lateral damper, eq. (4): the nonlinear force is scaled by 1+eps on strokes away from centre, 1-eps towards it" causality="parameter" variability="fixed">
      <Real min="-1.0" max="1.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 93 -->
    <ScalarVariable name="rear.trail.mu" valueReference="110" description="Friction coefficient of the saturated creep law" causality="parameter" variability="fixed">
      <Real min="0.01" max="2.0" start="0.3"/>
    </ScalarVariable>
    <!-- index 94 -->
    <ScalarVariable name="rear.trail.flange_stiffness" valueReference="111" description="Lateral stiffness k0 of the flange contact; 0: no flange (the paper); the classic single-wheelset value is 1.823e7 N/m" causality="parameter" variability="fixed">
      <Real unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="0.0"/>
    </ScalarVariable>
    <!-- index 95 -->
    <ScalarVariable name="rear.trail.flange_clearance" valueReference="112" description="Lateral clearance delta before the flange touches" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="0.0" max="0.1" start="0.0091"/>
    </ScalarVariable>
    <!-- index 96 -->
    <ScalarVariable name="rear.trail.creep_law" valueReference="113" description="Creep law: 0 = linear, eq. (1) (the paper); 1 = saturated, Johnson-Vermeulen on each wheel with normal load Q/2: T = chi*Q*xi*phi(u)/u, u = chi*Q*|xi|/(mu*Q/2), phi = u - u^2/3 + u^3/27 below u = 3 and 1 above" causality="parameter" variability="fixed">
      <Integer min="0" max="1" start="0"/>
    </ScalarVariable>
    <!-- index 97 -->
    <ScalarVariable name="front.frame.mass" valueReference="120" description="Frame mass m_f" causality="parameter" variability="fixed">
      <Real unit="kg" min="1.0" max="1e18" start="2600.0"/>
    </ScalarVariable>
    <!-- index 98 -->
    <ScalarVariable name="front.frame.yaw_inertia" valueReference="121" description="Yaw moment of inertia I_fz of the frame" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="1.0" max="1e18" start="1400.0"/>
    </ScalarVariable>
    <!-- index 99 -->
    <ScalarVariable name="front.frame.a" valueReference="122" description="Semi-wheelbase: the front wheelset sits at +a, the rear one at -a" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="0.01" max="100.0" start="1.25"/>
    </ScalarVariable>
    <!-- index 100 -->
    <ScalarVariable name="rear.frame.mass" valueReference="125" description="Frame mass m_f" causality="parameter" variability="fixed">
      <Real unit="kg" min="1.0" max="1e18" start="2600.0"/>
    </ScalarVariable>
    <!-- index 101 -->
    <ScalarVariable name="rear.frame.yaw_inertia" valueReference="126" description="Yaw moment of inertia I_fz of the frame" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="1.0" max="1e18" start="1400.0"/>
    </ScalarVariable>
    <!-- index 102 -->
    <ScalarVariable name="rear.frame.a" valueReference="127" description="Semi-wheelbase: the front wheelset sits at +a, the rear one at -a" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="0.01" max="100.0" start="1.25"/>
    </ScalarVariable>
    <!-- index 103 -->
    <ScalarVariable name="carbody.mass" valueReference="130" description="Carbody mass m_c (Manchester benchmark vehicle 1: 32 t)" causality="parameter" variability="fixed">
      <Real unit="kg" min="1.0" max="1e18" start="32000.0"/>
    </ScalarVariable>
    <!-- index 104 -->
    <ScalarVariable name="carbody.roll_inertia" valueReference="131" description="Roll moment of inertia I_cx of the carbody about its centre of gravity" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="1.0" max="1e18" start="56800.0"/>
    </ScalarVariable>
    <!-- index 105 -->
    <ScalarVariable name="carbody.yaw_inertia" valueReference="132" description="Yaw moment of inertia I_cz of the carbody" causality="parameter" variability="fixed">
      <Real unit="kg.m2" min="1.0" max="1e18" start="1970000.0"/>
    </ScalarVariable>
    <!-- index 106 -->
    <ScalarVariable name="carbody.L" valueReference="133" description="Half the distance between the bogie pivots: the front pivot sits at +L, the rear one at -L" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="0.01" max="100.0" start="9.5"/>
    </ScalarVariable>
    <!-- index 107 -->
    <ScalarVariable name="carbody.h2" valueReference="134" description="Height of the carbody&apos;s centre of gravity above the secondary springs (positive: the springs below it), the lever of the lateral secondary forces on roll" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="-10.0" max="10.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 108 -->
    <ScalarVariable name="carbody.ky2" valueReference="135" description="Lateral stiffness of each of the two secondary springs of each bogie (as the BogieFrame&apos;s ky2: set both alike)" causality="parameter" variability="fixed">
      <Real unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="150000.0"/>
    </ScalarVariable>
    <!-- index 109 -->
    <ScalarVariable name="carbody.cy2" valueReference="136" description="Lateral coefficient of each of the two secondary dampers of each bogie (as the BogieFrame&apos;s cy2)" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="0.0" max="1e18" start="20000.0"/>
    </ScalarVariable>
    <!-- index 110 -->
    <ScalarVariable name="carbody.kx2" valueReference="137" description="Longitudinal stiffness of each of the two secondary springs of each bogie, at +/-b2: yaw stiffness 2*b2^2*kx2 per bogie (as the BogieFrame&apos;s kx2)" causality="parameter" variability="fixed">
      <Real unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="150000.0"/>
    </ScalarVariable>
    <!-- index 111 -->
    <ScalarVariable name="carbody.cx2" valueReference="138" description="Longitudinal coefficient of each of the two secondary (yaw) dampers of each bogie, at +/-b2 (as the BogieFrame&apos;s cx2)" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="0.0" max="1e18" start="0.0"/>
    </ScalarVariable>
    <!-- index 112 -->
    <ScalarVariable name="carbody.kz2" valueReference="139" description="Vertical stiffness of each of the two secondary springs of each bogie, at +/-b2: roll stiffness 2*b2^2*kz2 per bogie (Manchester benchmark: 430 kN/m)" causality="parameter" variability="fixed">
      <Real unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="430000.0"/>
    </ScalarVariable>
    <!-- index 113 -->
    <ScalarVariable name="carbody.cz2" valueReference="140" description="Vertical coefficient of each of the two secondary dampers of each bogie, at +/-b2 (Manchester benchmark: 20 kN s/m)" causality="parameter" variability="tunable">
      <Real unit="N.s/m" min="0.0" max="1e18" start="20000.0"/>
    </ScalarVariable>
    <!-- index 114 -->
    <ScalarVariable name="carbody.b2" valueReference="141" description="Lateral semi-spacing of the secondary springs and dampers (as the BogieFrame&apos;s b2)" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="0.01" max="100.0" start="1.0"/>
    </ScalarVariable>
    <!-- index 115 -->
    <ScalarVariable name="carbody.g" valueReference="142" description="Gravitational acceleration of the destabilising roll moment m_c*g*h2*phi of the weight on the secondary springs; 0 leaves it out" causality="parameter" variability="fixed">
      <Real unit="m/s2" min="0.0" max="100.0" start="9.81"/>
    </ScalarVariable>
    <!-- index 116 -->
    <ScalarVariable name="front.lead.y0" valueReference="150" description="Start value of the lateral displacement y" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="-1.0" max="1.0" start="0.005"/>
    </ScalarVariable>
    <!-- index 117 -->
    <ScalarVariable name="front.lead.yd0" valueReference="151" description="Start value of the lateral velocity yd" causality="parameter" variability="fixed">
      <Real unit="m/s" displayUnit="mm/s" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 118 -->
    <ScalarVariable name="front.lead.psi0" valueReference="152" description="Start value of the yaw angle psi" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="mrad" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 119 -->
    <ScalarVariable name="front.lead.psid0" valueReference="153" description="Start value of the yaw rate psid" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="mrad/s" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 120 -->
    <ScalarVariable name="front.trail.y0" valueReference="154" description="Start value of the lateral displacement y" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 121 -->
    <ScalarVariable name="front.trail.yd0" valueReference="155" description="Start value of the lateral velocity yd" causality="parameter" variability="fixed">
      <Real unit="m/s" displayUnit="mm/s" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 122 -->
    <ScalarVariable name="front.trail.psi0" valueReference="156" description="Start value of the yaw angle psi" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="mrad" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 123 -->
    <ScalarVariable name="front.trail.psid0" valueReference="157" description="Start value of the yaw rate psid" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="mrad/s" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 124 -->
    <ScalarVariable name="rear.lead.y0" valueReference="158" description="Start value of the lateral displacement y" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 125 -->
    <ScalarVariable name="rear.lead.yd0" valueReference="159" description="Start value of the lateral velocity yd" causality="parameter" variability="fixed">
      <Real unit="m/s" displayUnit="mm/s" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 126 -->
    <ScalarVariable name="rear.lead.psi0" valueReference="160" description="Start value of the yaw angle psi" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="mrad" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 127 -->
    <ScalarVariable name="rear.lead.psid0" valueReference="161" description="Start value of the yaw rate psid" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="mrad/s" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 128 -->
    <ScalarVariable name="rear.trail.y0" valueReference="162" description="Start value of the lateral displacement y" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 129 -->
    <ScalarVariable name="rear.trail.yd0" valueReference="163" description="Start value of the lateral velocity yd" causality="parameter" variability="fixed">
      <Real unit="m/s" displayUnit="mm/s" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 130 -->
    <ScalarVariable name="rear.trail.psi0" valueReference="164" description="Start value of the yaw angle psi" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="mrad" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 131 -->
    <ScalarVariable name="rear.trail.psid0" valueReference="165" description="Start value of the yaw rate psid" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="mrad/s" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 132 -->
    <ScalarVariable name="front.frame.y0" valueReference="166" description="Start value of the lateral displacement y" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 133 -->
    <ScalarVariable name="front.frame.yd0" valueReference="167" description="Start value of the lateral velocity yd" causality="parameter" variability="fixed">
      <Real unit="m/s" displayUnit="mm/s" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 134 -->
    <ScalarVariable name="front.frame.psi0" valueReference="168" description="Start value of the yaw angle psi" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="mrad" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 135 -->
    <ScalarVariable name="front.frame.psid0" valueReference="169" description="Start value of the yaw rate psid" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="mrad/s" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 136 -->
    <ScalarVariable name="rear.frame.y0" valueReference="170" description="Start value of the lateral displacement y" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 137 -->
    <ScalarVariable name="rear.frame.yd0" valueReference="171" description="Start value of the lateral velocity yd" causality="parameter" variability="fixed">
      <Real unit="m/s" displayUnit="mm/s" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 138 -->
    <ScalarVariable name="rear.frame.psi0" valueReference="172" description="Start value of the yaw angle psi" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="mrad" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 139 -->
    <ScalarVariable name="rear.frame.psid0" valueReference="173" description="Start value of the yaw rate psid" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="mrad/s" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 140 -->
    <ScalarVariable name="carbody.y0" valueReference="174" description="Start value of the lateral displacement y" causality="parameter" variability="fixed">
      <Real unit="m" displayUnit="mm" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 141 -->
    <ScalarVariable name="carbody.yd0" valueReference="175" description="Start value of the lateral velocity yd" causality="parameter" variability="fixed">
      <Real unit="m/s" displayUnit="mm/s" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 142 -->
    <ScalarVariable name="carbody.psi0" valueReference="176" description="Start value of the yaw angle psi" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="mrad" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 143 -->
    <ScalarVariable name="carbody.psid0" valueReference="177" description="Start value of the yaw rate psid" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="mrad/s" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 144 -->
    <ScalarVariable name="carbody.phi0" valueReference="178" description="Start value of the carbody&apos;s roll angle phi" causality="parameter" variability="fixed">
      <Real unit="rad" displayUnit="mrad" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 145 -->
    <ScalarVariable name="carbody.phid0" valueReference="179" description="Start value of the carbody&apos;s roll rate phid" causality="parameter" variability="fixed">
      <Real unit="rad/s" displayUnit="mrad/s" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 146 -->
    <ScalarVariable name="front.lead.track_y" valueReference="185" description="Lateral alignment of the track under the front.lead. wheelset" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 147 -->
    <ScalarVariable name="front.lead.track_yd" valueReference="186" description="Time rate of front.lead.track_y" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 148 -->
    <ScalarVariable name="front.trail.track_y" valueReference="187" description="Lateral alignment of the track under the front.trail. wheelset (the leading one&apos;s 2a/v earlier on one alignment)" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 149 -->
    <ScalarVariable name="front.trail.track_yd" valueReference="188" description="Time rate of front.trail.track_y" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 150 -->
    <ScalarVariable name="rear.lead.track_y" valueReference="189" description="Lateral alignment of the track under the rear.lead. wheelset (the front bogie&apos;s leading one&apos;s 2L/v earlier on one alignment)" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 151 -->
    <ScalarVariable name="rear.lead.track_yd" valueReference="190" description="Time rate of rear.lead.track_y" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 152 -->
    <ScalarVariable name="rear.trail.track_y" valueReference="191" description="Lateral alignment of the track under the rear.trail. wheelset (the rear bogie&apos;s leading one&apos;s 2a/v earlier on one alignment)" causality="input" variability="continuous">
      <Real unit="m" displayUnit="mm" min="-1.0" max="1.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 153 -->
    <ScalarVariable name="rear.trail.track_yd" valueReference="192" description="Time rate of rear.trail.track_y" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" min="-50.0" max="50.0" start="0.0"/>
    </ScalarVariable>
    <!-- index 154 -->
    <ScalarVariable name="v" valueReference="193" description="Forward speed of the vehicle" causality="input" variability="continuous">
      <Real unit="m/s" displayUnit="km/h" min="1.0" max="300.0" start="30.0"/>
    </ScalarVariable>
    <!-- index 155 -->
    <ScalarVariable name="front.lead.y" valueReference="200" description="Lateral displacement of the front bogie&apos;s leading wheelset" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 156 -->
    <ScalarVariable name="front.lead.yd" valueReference="201" description="Lateral velocity of the front bogie&apos;s leading wheelset" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 157 -->
    <ScalarVariable name="front.lead.psi" valueReference="202" description="Yaw angle of the front bogie&apos;s leading wheelset" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="mrad"/>
    </ScalarVariable>
    <!-- index 158 -->
    <ScalarVariable name="front.lead.psid" valueReference="203" description="Yaw rate of the front bogie&apos;s leading wheelset" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="mrad/s"/>
    </ScalarVariable>
    <!-- index 159 -->
    <ScalarVariable name="front.lead.E_diss" valueReference="204" description="Energy dissipated by the front bogie&apos;s leading wheelset&apos;s dampers" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 160 -->
    <ScalarVariable name="front.lead.Y" valueReference="205" description="Lateral wheel-rail force of the front bogie&apos;s leading wheelset, 2*Ty" causality="output" variability="continuous">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 161 -->
    <ScalarVariable name="front.lead.flange_force" valueReference="206" description="Flange force on the front bogie&apos;s leading wheelset" causality="output" variability="continuous">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 162 -->
    <ScalarVariable name="front.trail.y" valueReference="207" description="Lateral displacement of the front bogie&apos;s trailing wheelset" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 163 -->
    <ScalarVariable name="front.trail.yd" valueReference="208" description="Lateral velocity of the front bogie&apos;s trailing wheelset" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 164 -->
    <ScalarVariable name="front.trail.psi" valueReference="209" description="Yaw angle of the front bogie&apos;s trailing wheelset" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="mrad"/>
    </ScalarVariable>
    <!-- index 165 -->
    <ScalarVariable name="front.trail.psid" valueReference="210" description="Yaw rate of the front bogie&apos;s trailing wheelset" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="mrad/s"/>
    </ScalarVariable>
    <!-- index 166 -->
    <ScalarVariable name="front.trail.E_diss" valueReference="211" description="Energy dissipated by the front bogie&apos;s trailing wheelset&apos;s dampers" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 167 -->
    <ScalarVariable name="front.trail.Y" valueReference="212" description="Lateral wheel-rail force of the front bogie&apos;s trailing wheelset, 2*Ty" causality="output" variability="continuous">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 168 -->
    <ScalarVariable name="front.trail.flange_force" valueReference="213" description="Flange force on the front bogie&apos;s trailing wheelset" causality="output" variability="continuous">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 169 -->
    <ScalarVariable name="rear.lead.y" valueReference="214" description="Lateral displacement of the rear bogie&apos;s leading wheelset" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 170 -->
    <ScalarVariable name="rear.lead.yd" valueReference="215" description="Lateral velocity of the rear bogie&apos;s leading wheelset" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 171 -->
    <ScalarVariable name="rear.lead.psi" valueReference="216" description="Yaw angle of the rear bogie&apos;s leading wheelset" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="mrad"/>
    </ScalarVariable>
    <!-- index 172 -->
    <ScalarVariable name="rear.lead.psid" valueReference="217" description="Yaw rate of the rear bogie&apos;s leading wheelset" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="mrad/s"/>
    </ScalarVariable>
    <!-- index 173 -->
    <ScalarVariable name="rear.lead.E_diss" valueReference="218" description="Energy dissipated by the rear bogie&apos;s leading wheelset&apos;s dampers" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 174 -->
    <ScalarVariable name="rear.lead.Y" valueReference="219" description="Lateral wheel-rail force of the rear bogie&apos;s leading wheelset, 2*Ty" causality="output" variability="continuous">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 175 -->
    <ScalarVariable name="rear.lead.flange_force" valueReference="220" description="Flange force on the rear bogie&apos;s leading wheelset" causality="output" variability="continuous">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 176 -->
    <ScalarVariable name="rear.trail.y" valueReference="221" description="Lateral displacement of the rear bogie&apos;s trailing wheelset" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 177 -->
    <ScalarVariable name="rear.trail.yd" valueReference="222" description="Lateral velocity of the rear bogie&apos;s trailing wheelset" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 178 -->
    <ScalarVariable name="rear.trail.psi" valueReference="223" description="Yaw angle of the rear bogie&apos;s trailing wheelset" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="mrad"/>
    </ScalarVariable>
    <!-- index 179 -->
    <ScalarVariable name="rear.trail.psid" valueReference="224" description="Yaw rate of the rear bogie&apos;s trailing wheelset" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="mrad/s"/>
    </ScalarVariable>
    <!-- index 180 -->
    <ScalarVariable name="rear.trail.E_diss" valueReference="225" description="Energy dissipated by the rear bogie&apos;s trailing wheelset&apos;s dampers" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 181 -->
    <ScalarVariable name="rear.trail.Y" valueReference="226" description="Lateral wheel-rail force of the rear bogie&apos;s trailing wheelset, 2*Ty" causality="output" variability="continuous">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 182 -->
    <ScalarVariable name="rear.trail.flange_force" valueReference="227" description="Flange force on the rear bogie&apos;s trailing wheelset" causality="output" variability="continuous">
      <Real unit="N" displayUnit="kN"/>
    </ScalarVariable>
    <!-- index 183 -->
    <ScalarVariable name="front.frame.y" valueReference="230" description="Lateral displacement of the frame centre" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 184 -->
    <ScalarVariable name="front.frame.yd" valueReference="231" description="Lateral velocity of the frame centre" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 185 -->
    <ScalarVariable name="front.frame.psi" valueReference="232" description="Yaw angle of the frame" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="mrad"/>
    </ScalarVariable>
    <!-- index 186 -->
    <ScalarVariable name="front.frame.psid" valueReference="233" description="Yaw rate of the frame" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="mrad/s"/>
    </ScalarVariable>
    <!-- index 187 -->
    <ScalarVariable name="front.frame.E_diss" valueReference="234" description="Energy dissipated in this bogie&apos;s secondary dampers (as the frame FMU&apos;s E_diss)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 188 -->
    <ScalarVariable name="rear.frame.y" valueReference="235" description="Lateral displacement of the frame centre" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 189 -->
    <ScalarVariable name="rear.frame.yd" valueReference="236" description="Lateral velocity of the frame centre" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 190 -->
    <ScalarVariable name="rear.frame.psi" valueReference="237" description="Yaw angle of the frame" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="mrad"/>
    </ScalarVariable>
    <!-- index 191 -->
    <ScalarVariable name="rear.frame.psid" valueReference="238" description="Yaw rate of the frame" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="mrad/s"/>
    </ScalarVariable>
    <!-- index 192 -->
    <ScalarVariable name="rear.frame.E_diss" valueReference="239" description="Energy dissipated in this bogie&apos;s secondary dampers (as the frame FMU&apos;s E_diss)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 193 -->
    <ScalarVariable name="carbody.y" valueReference="240" description="Lateral displacement y_c of the carbody&apos;s centre of gravity" causality="output" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 194 -->
    <ScalarVariable name="carbody.yd" valueReference="241" description="Lateral velocity of the carbody&apos;s centre of gravity" causality="output" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 195 -->
    <ScalarVariable name="carbody.psi" valueReference="242" description="Yaw angle psi_c of the carbody" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="mrad"/>
    </ScalarVariable>
    <!-- index 196 -->
    <ScalarVariable name="carbody.psid" valueReference="243" description="Yaw rate of the carbody" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="mrad/s"/>
    </ScalarVariable>
    <!-- index 197 -->
    <ScalarVariable name="carbody.phi" valueReference="244" description="Roll angle phi_c of the carbody, about +x (forward)" causality="output" variability="continuous">
      <Real unit="rad" displayUnit="mrad"/>
    </ScalarVariable>
    <!-- index 198 -->
    <ScalarVariable name="carbody.phid" valueReference="245" description="Roll rate of the carbody" causality="output" variability="continuous">
      <Real unit="rad/s" displayUnit="mrad/s"/>
    </ScalarVariable>
    <!-- index 199 -->
    <ScalarVariable name="carbody.E_diss" valueReference="246" description="Energy dissipated in both secondary suspensions&apos; dampers (as the CarBody FMU&apos;s E_diss: the lateral and yaw ones also in front.frame.E_diss and rear.frame.E_diss)" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 200 -->
    <ScalarVariable name="E_diss" valueReference="247" description="Energy dissipated by every damper of the vehicle, each once: the four wheelsets&apos; E_diss plus carbody.E_diss" causality="output" variability="continuous">
      <Real unit="J"/>
    </ScalarVariable>
    <!-- index 201 -->
    <ScalarVariable name="der(front.lead.y)" valueReference="250" description="Time derivative of front.lead.y" causality="local" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" derivative="155"/>
    </ScalarVariable>
    <!-- index 202 -->
    <ScalarVariable name="der(front.lead.yd)" valueReference="251" description="Time derivative of front.lead.yd, eq. (3)" causality="local" variability="continuous">
      <Real unit="m/s2" derivative="156"/>
    </ScalarVariable>
    <!-- index 203 -->
    <ScalarVariable name="der(front.lead.psi)" valueReference="252" description="Time derivative of front.lead.psi" causality="local" variability="continuous">
      <Real unit="rad/s" displayUnit="mrad/s" derivative="157"/>
    </ScalarVariable>
    <!-- index 204 -->
    <ScalarVariable name="der(front.lead.psid)" valueReference="253" description="Time derivative of front.lead.psid, eq. (3)" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="158"/>
    </ScalarVariable>
    <!-- index 205 -->
    <ScalarVariable name="der(front.lead.E_diss)" valueReference="254" description="Power dissipated by the front bogie&apos;s leading wheelset&apos;s dampers" causality="local" variability="continuous">
      <Real unit="W" derivative="159"/>
    </ScalarVariable>
    <!-- index 206 -->
    <ScalarVariable name="der(front.trail.y)" valueReference="255" description="Time derivative of front.trail.y" causality="local" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" derivative="162"/>
    </ScalarVariable>
    <!-- index 207 -->
    <ScalarVariable name="der(front.trail.yd)" valueReference="256" description="Time derivative of front.trail.yd, eq. (3)" causality="local" variability="continuous">
      <Real unit="m/s2" derivative="163"/>
    </ScalarVariable>
    <!-- index 208 -->
    <ScalarVariable name="der(front.trail.psi)" valueReference="257" description="Time derivative of front.trail.psi" causality="local" variability="continuous">
      <Real unit="rad/s" displayUnit="mrad/s" derivative="164"/>
    </ScalarVariable>
    <!-- index 209 -->
    <ScalarVariable name="der(front.trail.psid)" valueReference="258" description="Time derivative of front.trail.psid, eq. (3)" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="165"/>
    </ScalarVariable>
    <!-- index 210 -->
    <ScalarVariable name="der(front.trail.E_diss)" valueReference="259" description="Power dissipated by the front bogie&apos;s trailing wheelset&apos;s dampers" causality="local" variability="continuous">
      <Real unit="W" derivative="166"/>
    </ScalarVariable>
    <!-- index 211 -->
    <ScalarVariable name="der(rear.lead.y)" valueReference="260" description="Time derivative of rear.lead.y" causality="local" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" derivative="169"/>
    </ScalarVariable>
    <!-- index 212 -->
    <ScalarVariable name="der(rear.lead.yd)" valueReference="261" description="Time derivative of rear.lead.yd, eq. (3)" causality="local" variability="continuous">
      <Real unit="m/s2" derivative="170"/>
    </ScalarVariable>
    <!-- index 213 -->
    <ScalarVariable name="der(rear.lead.psi)" valueReference="262" description="Time derivative of rear.lead.psi" causality="local" variability="continuous">
      <Real unit="rad/s" displayUnit="mrad/s" derivative="171"/>
    </ScalarVariable>
    <!-- index 214 -->
    <ScalarVariable name="der(rear.lead.psid)" valueReference="263" description="Time derivative of rear.lead.psid, eq. (3)" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="172"/>
    </ScalarVariable>
    <!-- index 215 -->
    <ScalarVariable name="der(rear.lead.E_diss)" valueReference="264" description="Power dissipated by the rear bogie&apos;s leading wheelset&apos;s dampers" causality="local" variability="continuous">
      <Real unit="W" derivative="173"/>
    </ScalarVariable>
    <!-- index 216 -->
    <ScalarVariable name="der(rear.trail.y)" valueReference="265" description="Time derivative of rear.trail.y" causality="local" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" derivative="176"/>
    </ScalarVariable>
    <!-- index 217 -->
    <ScalarVariable name="der(rear.trail.yd)" valueReference="266" description="Time derivative of rear.trail.yd, eq. (3)" causality="local" variability="continuous">
      <Real unit="m/s2" derivative="177"/>
    </ScalarVariable>
    <!-- index 218 -->
    <ScalarVariable name="der(rear.trail.psi)" valueReference="267" description="Time derivative of rear.trail.psi" causality="local" variability="continuous">
      <Real unit="rad/s" displayUnit="mrad/s" derivative="178"/>
    </ScalarVariable>
    <!-- index 219 -->
    <ScalarVariable name="der(rear.trail.psid)" valueReference="268" description="Time derivative of rear.trail.psid, eq. (3)" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="179"/>
    </ScalarVariable>
    <!-- index 220 -->
    <ScalarVariable name="der(rear.trail.E_diss)" valueReference="269" description="Power dissipated by the rear bogie&apos;s trailing wheelset&apos;s dampers" causality="local" variability="continuous">
      <Real unit="W" derivative="180"/>
    </ScalarVariable>
    <!-- index 221 -->
    <ScalarVariable name="der(front.frame.y)" valueReference="270" description="Time derivative of front.frame.y" causality="local" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" derivative="183"/>
    </ScalarVariable>
    <!-- index 222 -->
    <ScalarVariable name="der(front.frame.yd)" valueReference="271" description="Lateral acceleration of the frame" causality="local" variability="continuous">
      <Real unit="m/s2" derivative="184"/>
    </ScalarVariable>
    <!-- index 223 -->
    <ScalarVariable name="der(front.frame.psi)" valueReference="272" description="Time derivative of front.frame.psi" causality="local" variability="continuous">
      <Real unit="rad/s" displayUnit="mrad/s" derivative="185"/>
    </ScalarVariable>
    <!-- index 224 -->
    <ScalarVariable name="der(front.frame.psid)" valueReference="273" description="Yaw acceleration of the frame" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="186"/>
    </ScalarVariable>
    <!-- index 225 -->
    <ScalarVariable name="der(front.frame.E_diss)" valueReference="274" description="Power dissipated in this bogie&apos;s secondary dampers" causality="local" variability="continuous">
      <Real unit="W" derivative="187"/>
    </ScalarVariable>
    <!-- index 226 -->
    <ScalarVariable name="der(rear.frame.y)" valueReference="275" description="Time derivative of rear.frame.y" causality="local" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" derivative="188"/>
    </ScalarVariable>
    <!-- index 227 -->
    <ScalarVariable name="der(rear.frame.yd)" valueReference="276" description="Lateral acceleration of the frame" causality="local" variability="continuous">
      <Real unit="m/s2" derivative="189"/>
    </ScalarVariable>
    <!-- index 228 -->
    <ScalarVariable name="der(rear.frame.psi)" valueReference="277" description="Time derivative of rear.frame.psi" causality="local" variability="continuous">
      <Real unit="rad/s" displayUnit="mrad/s" derivative="190"/>
    </ScalarVariable>
    <!-- index 229 -->
    <ScalarVariable name="der(rear.frame.psid)" valueReference="278" description="Yaw acceleration of the frame" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="191"/>
    </ScalarVariable>
    <!-- index 230 -->
    <ScalarVariable name="der(rear.frame.E_diss)" valueReference="279" description="Power dissipated in this bogie&apos;s secondary dampers" causality="local" variability="continuous">
      <Real unit="W" derivative="192"/>
    </ScalarVariable>
    <!-- index 231 -->
    <ScalarVariable name="der(carbody.y)" valueReference="280" description="Time derivative of carbody.y" causality="local" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s" derivative="193"/>
    </ScalarVariable>
    <!-- index 232 -->
    <ScalarVariable name="der(carbody.yd)" valueReference="281" description="Lateral acceleration of the carbody" causality="local" variability="continuous">
      <Real unit="m/s2" derivative="194"/>
    </ScalarVariable>
    <!-- index 233 -->
    <ScalarVariable name="der(carbody.psi)" valueReference="282" description="Time derivative of carbody.psi" causality="local" variability="continuous">
      <Real unit="rad/s" displayUnit="mrad/s" derivative="195"/>
    </ScalarVariable>
    <!-- index 234 -->
    <ScalarVariable name="der(carbody.psid)" valueReference="283" description="Yaw acceleration of the carbody" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="196"/>
    </ScalarVariable>
    <!-- index 235 -->
    <ScalarVariable name="der(carbody.phi)" valueReference="284" description="Time derivative of carbody.phi" causality="local" variability="continuous">
      <Real unit="rad/s" displayUnit="mrad/s" derivative="197"/>
    </ScalarVariable>
    <!-- index 236 -->
    <ScalarVariable name="der(carbody.phid)" valueReference="285" description="Roll acceleration of the carbody" causality="local" variability="continuous">
      <Real unit="rad/s2" derivative="198"/>
    </ScalarVariable>
    <!-- index 237 -->
    <ScalarVariable name="der(carbody.E_diss)" valueReference="286" description="Power dissipated in both secondary suspensions&apos; dampers" causality="local" variability="continuous">
      <Real unit="W" derivative="199"/>
    </ScalarVariable>
    <!-- index 238 -->
    <ScalarVariable name="switching.front.lead.damper_y_stroke" valueReference="300" description="Event indicator 0 of the front.lead wheelset (as the wheelset FMU&apos;s switching.damper_y_stroke)" causality="local" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 239 -->
    <ScalarVariable name="switching.front.lead.damper_y_rate" valueReference="301" description="Event indicator 1 of the front.lead wheelset (as the wheelset FMU&apos;s switching.damper_y_rate)" causality="local" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 240 -->
    <ScalarVariable name="switching.front.lead.damper_x_stroke" valueReference="302" description="Event indicator 2 of the front.lead wheelset (as the wheelset FMU&apos;s switching.damper_x_stroke)" causality="local" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 241 -->
    <ScalarVariable name="switching.front.lead.damper_x_rate" valueReference="303" description="Event indicator 3 of the front.lead wheelset (as the wheelset FMU&apos;s switching.damper_x_rate)" causality="local" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 242 -->
    <ScalarVariable name="switching.front.lead.flange" valueReference="304" description="Event indicator 4 of the front.lead wheelset (as the wheelset FMU&apos;s switching.flange)" causality="local" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 243 -->
    <ScalarVariable name="switching.front.lead.saturation" valueReference="305" description="Event indicator 5 of the front.lead wheelset (as the wheelset FMU&apos;s switching.saturation)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 244 -->
    <ScalarVariable name="switching.front.trail.damper_y_stroke" valueReference="306" description="Event indicator 0 of the front.trail wheelset (as the wheelset FMU&apos;s switching.damper_y_stroke)" causality="local" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 245 -->
    <ScalarVariable name="switching.front.trail.damper_y_rate" valueReference="307" description="Event indicator 1 of the front.trail wheelset (as the wheelset FMU&apos;s switching.damper_y_rate)" causality="local" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 246 -->
    <ScalarVariable name="switching.front.trail.damper_x_stroke" valueReference="308" description="Event indicator 2 of the front.trail wheelset (as the wheelset FMU&apos;s switching.damper_x_stroke)" causality="local" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 247 -->
    <ScalarVariable name="switching.front.trail.damper_x_rate" valueReference="309" description="Event indicator 3 of the front.trail wheelset (as the wheelset FMU&apos;s switching.damper_x_rate)" causality="local" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 248 -->
    <ScalarVariable name="switching.front.trail.flange" valueReference="310" description="Event indicator 4 of the front.trail wheelset (as the wheelset FMU&apos;s switching.flange)" causality="local" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 249 -->
    <ScalarVariable name="switching.front.trail.saturation" valueReference="311" description="Event indicator 5 of the front.trail wheelset (as the wheelset FMU&apos;s switching.saturation)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 250 -->
    <ScalarVariable name="switching.rear.lead.damper_y_stroke" valueReference="312" description="Event indicator 0 of the rear.lead wheelset (as the wheelset FMU&apos;s switching.damper_y_stroke)" causality="local" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 251 -->
    <ScalarVariable name="switching.rear.lead.damper_y_rate" valueReference="313" description="Event indicator 1 of the rear.lead wheelset (as the wheelset FMU&apos;s switching.damper_y_rate)" causality="local" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 252 -->
    <ScalarVariable name="switching.rear.lead.damper_x_stroke" valueReference="314" description="Event indicator 2 of the rear.lead wheelset (as the wheelset FMU&apos;s switching.damper_x_stroke)" causality="local" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 253 -->
    <ScalarVariable name="switching.rear.lead.damper_x_rate" valueReference="315" description="Event indicator 3 of the rear.lead wheelset (as the wheelset FMU&apos;s switching.damper_x_rate)" causality="local" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 254 -->
    <ScalarVariable name="switching.rear.lead.flange" valueReference="316" description="Event indicator 4 of the rear.lead wheelset (as the wheelset FMU&apos;s switching.flange)" causality="local" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 255 -->
    <ScalarVariable name="switching.rear.lead.saturation" valueReference="317" description="Event indicator 5 of the rear.lead wheelset (as the wheelset FMU&apos;s switching.saturation)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 256 -->
    <ScalarVariable name="switching.rear.trail.damper_y_stroke" valueReference="318" description="Event indicator 0 of the rear.trail wheelset (as the wheelset FMU&apos;s switching.damper_y_stroke)" causality="local" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 257 -->
    <ScalarVariable name="switching.rear.trail.damper_y_rate" valueReference="319" description="Event indicator 1 of the rear.trail wheelset (as the wheelset FMU&apos;s switching.damper_y_rate)" causality="local" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 258 -->
    <ScalarVariable name="switching.rear.trail.damper_x_stroke" valueReference="320" description="Event indicator 2 of the rear.trail wheelset (as the wheelset FMU&apos;s switching.damper_x_stroke)" causality="local" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 259 -->
    <ScalarVariable name="switching.rear.trail.damper_x_rate" valueReference="321" description="Event indicator 3 of the rear.trail wheelset (as the wheelset FMU&apos;s switching.damper_x_rate)" causality="local" variability="continuous">
      <Real unit="m/s" displayUnit="mm/s"/>
    </ScalarVariable>
    <!-- index 260 -->
    <ScalarVariable name="switching.rear.trail.flange" valueReference="322" description="Event indicator 4 of the rear.trail wheelset (as the wheelset FMU&apos;s switching.flange)" causality="local" variability="continuous">
      <Real unit="m" displayUnit="mm"/>
    </ScalarVariable>
    <!-- index 261 -->
    <ScalarVariable name="switching.rear.trail.saturation" valueReference="323" description="Event indicator 5 of the rear.trail wheelset (as the wheelset FMU&apos;s switching.saturation)" causality="local" variability="continuous">
      <Real/>
    </ScalarVariable>
    <!-- index 262 -->
    <ScalarVariable name="front.lead.Y_rate" valueReference="330" description="Time derivative of front.lead.Y with the inputs held (as the wheelset FMU&apos;s Y_rate)" causality="local" variability="continuous">
      <Real unit="N/s" displayUnit="kN/s"/>
    </ScalarVariable>
    <!-- index 263 -->
    <ScalarVariable name="front.trail.Y_rate" valueReference="331" description="Time derivative of front.trail.Y with the inputs held" causality="local" variability="continuous">
      <Real unit="N/s" displayUnit="kN/s"/>
    </ScalarVariable>
    <!-- index 264 -->
    <ScalarVariable name="rear.lead.Y_rate" valueReference="332" description="Time derivative of rear.lead.Y with the inputs held" causality="local" variability="continuous">
      <Real unit="N/s" displayUnit="kN/s"/>
    </ScalarVariable>
    <!-- index 265 -->
    <ScalarVariable name="rear.trail.Y_rate" valueReference="333" description="Time derivative of rear.trail.Y with the inputs held" causality="local" variability="continuous">
      <Real unit="N/s" displayUnit="kN/s"/>
    </ScalarVariable>
    <!-- index 266 -->
    <ScalarVariable name="v_crit_linear" valueReference="340" description="Critical speed of the vehicle linearised about the centre (the dampers with their slope at rest, linear creep, no flange): lowest speed with an eigenvalue of the state matrix of the 30 mechanical states in the right half-plane (inf if none up to 2000 m/s, NaN if the eigenvalues cannot be computed for the parameters)" causality="calculatedParameter" variability="tunable">
      <Real unit="m/s" displayUnit="km/h"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="155" dependencies="155" dependenciesKind="dependent"/>
      <Unknown index="156" dependencies="156" dependenciesKind="dependent"/>
      <Unknown index="157" dependencies="157" dependenciesKind="dependent"/>
      <Unknown index="158" dependencies="158" dependenciesKind="dependent"/>
      <Unknown index="159" dependencies="159" dependenciesKind="dependent"/>
      <Unknown index="160" dependencies="146 154 155 156 157 158" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="161" dependencies="146 155" dependenciesKind="dependent dependent"/>
      <Unknown index="162" dependencies="162" dependenciesKind="dependent"/>
      <Unknown index="163" dependencies="163" dependenciesKind="dependent"/>
      <Unknown index="164" dependencies="164" dependenciesKind="dependent"/>
      <Unknown index="165" dependencies="165" dependenciesKind="dependent"/>
      <Unknown index="166" dependencies="166" dependenciesKind="dependent"/>
      <Unknown index="167" dependencies="148 154 162 163 164 165" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="168" dependencies="148 162" dependenciesKind="dependent dependent"/>
      <Unknown index="169" dependencies="169" dependenciesKind="dependent"/>
      <Unknown index="170" dependencies="170" dependenciesKind="dependent"/>
      <Unknown index="171" dependencies="171" dependenciesKind="dependent"/>
      <Unknown index="172" dependencies="172" dependenciesKind="dependent"/>
      <Unknown index="173" dependencies="173" dependenciesKind="dependent"/>
      <Unknown index="174" dependencies="150 154 169 170 171 172" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="175" dependencies="150 169" dependenciesKind="dependent dependent"/>
      <Unknown index="176" dependencies="176" dependenciesKind="dependent"/>
      <Unknown index="177" dependencies="177" dependenciesKind="dependent"/>
      <Unknown index="178" dependencies="178" dependenciesKind="dependent"/>
      <Unknown index="179" dependencies="179" dependenciesKind="dependent"/>
      <Unknown index="180" dependencies="180" dependenciesKind="dependent"/>
      <Unknown index="181" dependencies="152 154 176 177 178 179" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="182" dependencies="152 176" dependenciesKind="dependent dependent"/>
      <Unknown index="183" dependencies="183" dependenciesKind="dependent"/>
      <Unknown index="184" dependencies="184" dependenciesKind="dependent"/>
      <Unknown index="185" dependencies="185" dependenciesKind="dependent"/>
      <Unknown index="186" dependencies="186" dependenciesKind="dependent"/>
      <Unknown index="187" dependencies="187" dependenciesKind="dependent"/>
      <Unknown index="188" dependencies="188" dependenciesKind="dependent"/>
      <Unknown index="189" dependencies="189" dependenciesKind="dependent"/>
      <Unknown index="190" dependencies="190" dependenciesKind="dependent"/>
      <Unknown index="191" dependencies="191" dependenciesKind="dependent"/>
      <Unknown index="192" dependencies="192" dependenciesKind="dependent"/>
      <Unknown index="193" dependencies="193" dependenciesKind="dependent"/>
      <Unknown index="194" dependencies="194" dependenciesKind="dependent"/>
      <Unknown index="195" dependencies="195" dependenciesKind="dependent"/>
      <Unknown index="196" dependencies="196" dependenciesKind="dependent"/>
      <Unknown index="197" dependencies="197" dependenciesKind="dependent"/>
      <Unknown index="198" dependencies="198" dependenciesKind="dependent"/>
      <Unknown index="199" dependencies="199" dependenciesKind="dependent"/>
      <Unknown index="200" dependencies="159 166 173 180 199" dependenciesKind="dependent dependent dependent dependent dependent"/>
    </Outputs>
    <Derivatives>
      <Unknown index="201" dependencies="156" dependenciesKind="dependent"/>
      <Unknown index="202" dependencies="146 154 155 156 157 158 183 184 185 186" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="203" dependencies="158" dependenciesKind="dependent"/>
      <Unknown index="204" dependencies="146 154 155 156 157 158 185 186" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="205" dependencies="155 156 157 158 183 184 185 186" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="206" dependencies="163" dependenciesKind="dependent"/>
      <Unknown index="207" dependencies="148 154 162 163 164 165 183 184 185 186" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="208" dependencies="165" dependenciesKind="dependent"/>
      <Unknown index="209" dependencies="148 154 162 163 164 165 185 186" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="210" dependencies="162 163 164 165 183 184 185 186" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="211" dependencies="170" dependenciesKind="dependent"/>
      <Unknown index="212" dependencies="150 154 169 170 171 172 188 189 190 191" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="213" dependencies="172" dependenciesKind="dependent"/>
      <Unknown index="214" dependencies="150 154 169 170 171 172 190 191" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="215" dependencies="169 170 171 172 188 189 190 191" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="216" dependencies="177" dependenciesKind="dependent"/>
      <Unknown index="217" dependencies="152 154 176 177 178 179 188 189 190 191" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="218" dependencies="179" dependenciesKind="dependent"/>
      <Unknown index="219" dependencies="152 154 176 177 178 179 190 191" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="220" dependencies="176 177 178 179 188 189 190 191" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="221" dependencies="184" dependenciesKind="dependent"/>
      <Unknown index="222" dependencies="155 156 162 163 183 184 185 186 193 194 195 196 197 198" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="223" dependencies="186" dependenciesKind="dependent"/>
      <Unknown index="224" dependencies="155 156 157 158 162 163 164 165 183 184 185 186 195 196" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="225" dependencies="184 186 194 196 198" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="226" dependencies="189" dependenciesKind="dependent"/>
      <Unknown index="227" dependencies="169 170 176 177 188 189 190 191 193 194 195 196 197 198" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="228" dependencies="191" dependenciesKind="dependent"/>
      <Unknown index="229" dependencies="169 170 171 172 176 177 178 179 188 189 190 191 195 196" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="230" dependencies="189 191 194 196 198" dependenciesKind="dependent dependent dependent dependent dependent"/>
      <Unknown index="231" dependencies="194" dependenciesKind="dependent"/>
      <Unknown index="232" dependencies="183 184 188 189 193 194 197 198" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="233" dependencies="196" dependenciesKind="dependent"/>
      <Unknown index="234" dependencies="183 184 185 186 188 189 190 191 195 196" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="235" dependencies="198" dependenciesKind="dependent"/>
      <Unknown index="236" dependencies="183 184 188 189 193 194 197 198" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="237" dependencies="184 186 189 191 194 196 198" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    </Derivatives>
    <InitialUnknowns>
      <Unknown index="155" dependencies="116" dependenciesKind="dependent"/>
      <Unknown index="156" dependencies="117" dependenciesKind="dependent"/>
      <Unknown index="157" dependencies="118" dependenciesKind="dependent"/>
      <Unknown index="158" dependencies="119" dependenciesKind="dependent"/>
      <Unknown index="159" dependencies="" dependenciesKind=""/>
      <Unknown index="160" dependencies="4 5 6 7 8 21 24 116 117 118 119 146 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="161" dependencies="22 23 116 146" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="162" dependencies="120" dependenciesKind="dependent"/>
      <Unknown index="163" dependencies="121" dependenciesKind="dependent"/>
      <Unknown index="164" dependencies="122" dependenciesKind="dependent"/>
      <Unknown index="165" dependencies="123" dependenciesKind="dependent"/>
      <Unknown index="166" dependencies="" dependenciesKind=""/>
      <Unknown index="167" dependencies="28 29 30 31 32 45 48 120 121 122 123 148 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="168" dependencies="46 47 120 148" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="169" dependencies="124" dependenciesKind="dependent"/>
      <Unknown index="170" dependencies="125" dependenciesKind="dependent"/>
      <Unknown index="171" dependencies="126" dependenciesKind="dependent"/>
      <Unknown index="172" dependencies="127" dependenciesKind="dependent"/>
      <Unknown index="173" dependencies="" dependenciesKind=""/>
      <Unknown index="174" dependencies="52 53 54 55 56 69 72 124 125 126 127 150 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="175" dependencies="70 71 124 150" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="176" dependencies="128" dependenciesKind="dependent"/>
      <Unknown index="177" dependencies="129" dependenciesKind="dependent"/>
      <Unknown index="178" dependencies="130" dependenciesKind="dependent"/>
      <Unknown index="179" dependencies="131" dependenciesKind="dependent"/>
      <Unknown index="180" dependencies="" dependenciesKind=""/>
      <Unknown index="181" dependencies="76 77 78 79 80 93 96 128 129 130 131 152 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="182" dependencies="94 95 128 152" dependenciesKind="dependent dependent dependent dependent"/>
      <Unknown index="183" dependencies="132" dependenciesKind="dependent"/>
      <Unknown index="184" dependencies="133" dependenciesKind="dependent"/>
      <Unknown index="185" dependencies="134" dependenciesKind="dependent"/>
      <Unknown index="186" dependencies="135" dependenciesKind="dependent"/>
      <Unknown index="187" dependencies="" dependenciesKind=""/>
      <Unknown index="188" dependencies="136" dependenciesKind="dependent"/>
      <Unknown index="189" dependencies="137" dependenciesKind="dependent"/>
      <Unknown index="190" dependencies="138" dependenciesKind="dependent"/>
      <Unknown index="191" dependencies="139" dependenciesKind="dependent"/>
      <Unknown index="192" dependencies="" dependenciesKind=""/>
      <Unknown index="193" dependencies="140" dependenciesKind="dependent"/>
      <Unknown index="194" dependencies="141" dependenciesKind="dependent"/>
      <Unknown index="195" dependencies="142" dependenciesKind="dependent"/>
      <Unknown index="196" dependencies="143" dependenciesKind="dependent"/>
      <Unknown index="197" dependencies="144" dependenciesKind="dependent"/>
      <Unknown index="198" dependencies="145" dependenciesKind="dependent"/>
      <Unknown index="199" dependencies="" dependenciesKind=""/>
      <Unknown index="200" dependencies="" dependenciesKind=""/>
      <Unknown index="201" dependencies="117" dependenciesKind="dependent"/>
      <Unknown index="202" dependencies="1 4 5 6 7 8 10 16 17 18 19 20 21 22 23 24 99 116 117 118 119 132 133 134 135 146 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="203" dependencies="119" dependenciesKind="dependent"/>
      <Unknown index="204" dependencies="2 3 4 5 6 7 8 9 11 12 13 14 15 21 24 116 117 118 119 134 135 146 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="205" dependencies="3 11 12 13 14 15 16 17 18 19 20 99 116 117 118 119 132 133 134 135" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="206" dependencies="121" dependenciesKind="dependent"/>
      <Unknown index="207" dependencies="25 28 29 30 31 32 34 40 41 42 43 44 45 46 47 48 99 120 121 122 123 132 133 134 135 148 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="208" dependencies="123" dependenciesKind="dependent"/>
      <Unknown index="209" dependencies="26 27 28 29 30 31 32 33 35 36 37 38 39 45 48 120 121 122 123 134 135 148 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="210" dependencies="27 35 36 37 38 39 40 41 42 43 44 99 120 121 122 123 132 133 134 135" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="211" dependencies="125" dependenciesKind="dependent"/>
      <Unknown index="212" dependencies="49 52 53 54 55 56 58 64 65 66 67 68 69 70 71 72 102 124 125 126 127 136 137 138 139 150 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="213" dependencies="127" dependenciesKind="dependent"/>
      <Unknown index="214" dependencies="50 51 52 53 54 55 56 57 59 60 61 62 63 69 72 124 125 126 127 138 139 150 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="215" dependencies="51 59 60 61 62 63 64 65 66 67 68 102 124 125 126 127 136 137 138 139" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="216" dependencies="129" dependenciesKind="dependent"/>
      <Unknown index="217" dependencies="73 76 77 78 79 80 82 88 89 90 91 92 93 94 95 96 102 128 129 130 131 136 137 138 139 152 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="218" dependencies="131" dependenciesKind="dependent"/>
      <Unknown index="219" dependencies="74 75 76 77 78 79 80 81 83 84 85 86 87 93 96 128 129 130 131 138 139 152 154" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="220" dependencies="75 83 84 85 86 87 88 89 90 91 92 102 128 129 130 131 136 137 138 139" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="221" dependencies="133" dependenciesKind="dependent"/>
      <Unknown index="222" dependencies="10 16 17 18 19 20 34 40 41 42 43 44 97 99 106 107 108 109 116 117 120 121 132 133 134 135 140 141 142 143 144 145" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="223" dependencies="135" dependenciesKind="dependent"/>
      <Unknown index="224" dependencies="3 9 10 11 12 13 14 15 16 17 18 19 20 27 33 34 35 36 37 38 39 40 41 42 43 44 98 99 110 111 114 116 117 118 119 120 121 122 123 132 133 134 135 142 143" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="225" dependencies="106 107 109 111 114 133 135 141 143 145" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="226" dependencies="137" dependenciesKind="dependent"/>
      <Unknown index="227" dependencies="58 64 65 66 67 68 82 88 89 90 91 92 100 102 106 107 108 109 124 125 128 129 136 137 138 139 140 141 142 143 144 145" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="228" dependencies="139" dependenciesKind="dependent"/>
      <Unknown index="229" dependencies="51 57 58 59 60 61 62 63 64 65 66 67 68 75 81 82 83 84 85 86 87 88 89 90 91 92 101 102 110 111 114 124 125 126 127 128 129 130 131 136 137 138 139 142 143" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="230" dependencies="106 107 109 111 114 137 139 141 143 145" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="231" dependencies="141" dependenciesKind="dependent"/>
      <Unknown index="232" dependencies="103 107 108 109 132 133 136 137 140 141 144 145" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="233" dependencies="143" dependenciesKind="dependent"/>
      <Unknown index="234" dependencies="105 106 108 109 110 111 114 132 133 134 135 136 137 138 139 142 143" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="235" dependencies="145" dependenciesKind="dependent"/>
      <Unknown index="236" dependencies="103 104 107 108 109 112 113 114 115 132 133 136 137 140 141 144 145" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="237" dependencies="106 107 109 111 113 114 133 135 137 139 141 143 145" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
      <Unknown index="266" dependencies="1 2 3 4 5 6 7 8 9 10 11 12 13 14 16 17 18 19 25 26 27 28 29 30 31 32 33 34 35 36 37 38 40 41 42 43 49 50 51 52 53 54 55 56 57 58 59 60 61 62 64 65 66 67 73 74 75 76 77 78 79 80 81 82 83 84 85 86 88 89 90 91 97 98 99 100 101 102 103 104 105 106 107 108 109 110 111 112 113 114 115" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
