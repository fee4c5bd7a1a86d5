<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="VehicleHunting" instantiationToken="{10a25b87-d3b9-0644-4964-f0262a4dea0e}" description="Railway vehicle as one unit: a carbody (lateral, yaw, roll) on the secondary suspensions of two bogies, each a frame with two of the paper&apos;s wheelsets (their dampers and contact options): the reference for co-simulations of the CarBody, BogieFrame and wheelset FMUs" version="0.1.0" generationTool="wheelset_hunting 0.1.0" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="VehicleHunting" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" needsCompletedIntegratorStep="false"/>
  <CoSimulation modelIdentifier="VehicleHunting" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="1" hasEventMode="false"/>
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
    <Float64 name="time" valueReference="999" causality="independent" variability="continuous" description="Simulation time [s]"/>
    <Float64 name="front.lead.m0" valueReference="0" description="Wheelset mass" causality="parameter" variability="fixed" unit="kg" min="1.0" max="1e18" start="1500.0"/>
    <Float64 name="front.lead.I0z" valueReference="1" description="Central yaw moment of inertia of the wheelset" causality="parameter" variability="fixed" unit="kg.m2" min="1.0" max="1e18" start="874.0"/>
    <Float64 name="front.lead.b" valueReference="2" description="Lateral semi-spacing of the longitudinal springs and dampers, their yaw arm" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="0.01" max="100.0" start="1.0"/>
    <Float64 name="front.lead.e" valueReference="3" description="Half the lateral distance between the wheel-rail contact points" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="0.01" max="100.0" start="0.75"/>
    <Float64 name="front.lead.r" valueReference="4" description="Nominal rolling radius" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="0.01" max="100.0" start="0.46"/>
    <Float64 name="front.lead.lambda" valueReference="5" description="Equivalent conicity of the wheel treads" causality="parameter" variability="fixed" min="0.0" max="1.0" start="0.13"/>
    <Float64 name="front.lead.Q" valueReference="6" description="Axle load (the paper prints 75,000 kN; it is 75 kN)" causality="parameter" variability="fixed" unit="N" displayUnit="kN" min="1000.0" max="10000000.0" start="75000.0"/>
    <Float64 name="front.lead.chi" valueReference="7" description="Creep (pseudo-sliding) coefficient, equal lateral and longitudinal, eq. (1); the paper covers 50 to 400; tunable during the run (wet or dry rail)" causality="parameter" variability="tunable" min="0.0" max="10000.0" start="100.0"/>
    <Float64 name="front.lead.kx" valueReference="8" description="Longitudinal stiffness of each elastic joint" causality="parameter" variability="fixed" unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="900000.0"/>
    <Float64 name="front.lead.ky" valueReference="9" description="Lateral stiffness of each elastic joint" causality="parameter" variability="fixed" unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="543000.0"/>
    <Float64 name="front.lead.damper_x.c" valueReference="10" description="Linear viscous coefficient c of each longitudinal damper, eq. (4)" causality="parameter" variability="fixed" unit="N.s/m" min="0.0" max="1e18" start="500.0"/>
    <Float64 name="front.lead.damper_x.a" valueReference="11" description="Coefficient a of the nonlinear term of each longitudinal damper, eq. (4), in N*(s/m)^beta/m^alpha" causality="parameter" variability="fixed" min="0.0" max="1e18" start="600000000.0"/>
    <Float64 name="front.lead.damper_x.alpha" valueReference="12" description="Stroke exponent alpha of each longitudinal damper, eq. (4)" causality="parameter" variability="fixed" min="0.0" max="4.0" start="1.1"/>
    <Float64 name="front.lead.damper_x.beta" valueReference="13" description="Stroke-rate exponent beta of each longitudinal damper, eq. (4)" causality="parameter" variability="fixed" min="0.0" max="4.0" start="2.0"/>
    <Float64 name="front.lead.damper_x.eps" valueReference="14" description="Asymmetry eps of each longitudinal damper, eq. (4): the nonlinear force is scaled by 1+eps on strokes away from centre, 1-eps towards it" causality="parameter" variability="fixed" min="-1.0" max="1.0" start="1.0"/>
    <Float64 name="front.lead.damper_y.c" valueReference="15" description="Linear viscous coefficient c of each lateral damper, eq. (4)" causality="parameter" variability="fixed" unit="N.s/m" min="0.0" max="1e18" start="500.0"/>
    <Float64 name="front.lead.damper_y.a" valueReference="16" description="Coefficient a of the nonlinear term of each lateral damper, eq. (4), in N*(s/m)^beta/m^alpha" causality="parameter" variability="fixed" min="0.0" max="1e18" start="600000000.0"/>
    <Float64 name="front.lead.damper_y.alpha" valueReference="17" description="Stroke exponent alpha of each lateral damper, eq. (4)" causality="parameter" variability="fixed" min="0.0" max="4.0" start="1.1"/>
    <Float64 name="front.lead.damper_y.beta" valueReference="18" description="Stroke-rate exponent beta of each lateral damper, eq. (4)" causality="parameter" variability="fixed" min="0.0" max="4.0" start="2.0"/>
    <Float64 name="front.lead.damper_y.eps" valueReference="19" description="Asymmetry eps of each lateral damper, eq. (4): the nonlinear force is scaled by 1+eps on strokes away from centre, 1-eps towards it" causality="parameter" variability="fixed" min="-1.0" max="1.0" start="1.0"/>
    <Float64 name="front.lead.mu" valueReference="20" description="Friction coefficient of the saturated creep law" causality="parameter" variability="fixed" min="0.01" max="2.0" start="0.3"/>
    <Float64 name="front.lead.flange_stiffness" valueReference="21" description="Lateral stiffness k0 of the flange contact; 0: no flange (the paper); the classic single-wheelset value is 1.823e7 N/m" causality="parameter" variability="fixed" unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="0.0"/>
    <Float64 name="front.lead.flange_clearance" valueReference="22" description="Lateral clearance delta before the flange touches" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="0.0" max="0.1" start="0.0091"/>
    <Int32 name="front.lead.creep_law" valueReference="23" description="Creep law: 0 = linear, eq. (1) (the paper); 1 = saturated, Johnson-Vermeulen on each wheel with normal load Q/2: T = chi*Q*xi*phi(u)/u, u = chi*Q*|xi|/(mu*Q/2), phi = u - u^2/3 + u^3/27 below u = 3 and 1 above" causality="parameter" variability="fixed" min="0" max="1" start="0"/>
    <Float64 name="front.trail.m0" valueReference="30" description="Wheelset mass" causality="parameter" variability="fixed" unit="kg" min="1.0" max="1e18" start="1500.0"/>
    <Float64 name="front.trail.I0z" valueReference="31" description="Central yaw moment of inertia of the wheelset" causality="parameter" variability="fixed" unit="kg.m2" min="1.0" max="1e18" start="874.0"/>
    <Float64 name="front.trail.b" valueReference="32" description="Lateral semi-spacing of the longitudinal springs and dampers, their yaw arm" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="0.01" max="100.0" start="1.0"/>
    <Float64 name="front.trail.e" valueReference="33" description="Half the lateral distance between the wheel-rail contact points" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="0.01" max="100.0" start="0.75"/>
    <Float64 name="front.trail.r" valueReference="34" description="Nominal rolling radius" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="0.01" max="100.0" start="0.46"/>
    <Float64 name="front.trail.lambda" valueReference="35" description="Equivalent conicity of the wheel treads" causality="parameter" variability="fixed" min="0.0" max="1.0" start="0.13"/>
    <Float64 name="front.trail.Q" valueReference="36" description="Axle load (the paper prints 75,000 kN; it is 75 kN)" causality="parameter" variability="fixed" unit="N" displayUnit="kN" min="1000.0" max="10000000.0" start="75000.0"/>
    <Float64 name="front.trail.chi" valueReference="37" description="Creep (pseudo-sliding) coefficient, equal lateral and longitudinal, eq. (1); the paper covers 50 to 400; tunable during the run (wet or dry rail)" causality="parameter" variability="tunable" min="0.0" max="10000.0" start="100.0"/>
    <Float64 name="front.trail.kx" valueReference="38" description="Longitudinal stiffness of each elastic joint" causality="parameter" variability="fixed" unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="900000.0"/>
    <Float64 name="front.trail.ky" valueReference="39" description="Lateral stiffness of each elastic joint" causality="parameter" variability="fixed" unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="543000.0"/>
    <Float64 name="front.trail.damper_x.c" valueReference="40" description="Linear viscous coefficient c of each longitudinal damper, eq. (4)" causality="parameter" variability="fixed" unit="N.s/m" min="0.0" max="1e18" start="500.0"/>
    <Float64 name="front.trail.damper_x.a" valueReference="41" description="Coefficient a of the nonlinear term of each longitudinal damper, eq. (4), in N*(s/m)^beta/m^alpha" causality="parameter" variability="fixed" min="0.0" max="1e18" start="600000000.0"/>
    <Float64 name="front.trail.damper_x.alpha" valueReference="42" description="Stroke exponent alpha of each longitudinal damper, eq. (4)" causality="parameter" variability="fixed" min="0.0" max="4.0" start="1.1"/>
    <Float64 name="front.trail.damper_x.beta" valueReference="43" description="Stroke-rate exponent beta of each longitudinal damper, eq. (4)" causality="parameter" variability="fixed" min="0.0" max="4.0" start="2.0"/>
    <Float64 name="front.trail.damper_x.eps" valueReference="44" description="Asymmetry eps of each longitudinal damper, eq. (4): the nonlinear force is scaled by 1+eps on strokes away from centre, 1-eps towards it" causality="parameter" variability="fixed" min="-1.0" max="1.0" start="1.0"/>
    <Float64 name="front.trail.damper_y.c" valueReference="45" description="Linear viscous coefficient c of each lateral damper, eq. (4)" causality="parameter" variability="fixed" unit="N.s/m" min="0.0" max="1e18" start="500.0"/>
    <Float64 name="front.trail.damper_y.a" valueReference="46" description="Coefficient a of the nonlinear term of each lateral damper, eq. (4), in N*(s/m)^beta/m^alpha" causality="parameter" variability="fixed" min="0.0" max="1e18" start="600000000.0"/>
    <Float64 name="front.trail.damper_y.alpha" valueReference="47" description="Stroke exponent alpha of each lateral damper, eq. (4)" causality="parameter" variability="fixed" min="0.0" max="4.0" start="1.1"/>
    <Float64 name="front.trail.damper_y.beta" valueReference="48" description="Stroke-rate exponent beta of each lateral damper, eq. (4)" causality="parameter" variability="fixed" min="0.0" max="4.0" start="2.0"/>
    <Float64 name="front.trail.damper_y.eps" valueReference="49" description="Asymmetry eps of each lateral damper, eq. (4): the nonlinear force is scaled by 1+eps on strokes away from centre, 1-eps towards it" causality="parameter" variability="fixed" min="-1.0" max="1.0" start="1.0"/>
    <Float64 name="front.trail.mu" valueReference="50" description="Friction coefficient of the saturated creep law" causality="parameter" variability="fixed" min="0.01" max="2.0" start="0.3"/>
    <Float64 name="front.trail.flange_stiffness" valueReference="51" description="Lateral stiffness k0 of the flange contact; 0: no flange (the paper); the classic single-wheelset value is 1.823e7 N/m" causality="parameter" variability="fixed" unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="0.0"/>
    <Float64 name="front.trail.flange_clearance" valueReference="52" description="Lateral clearance delta before the flange touches" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="0.0" max="0.1" start="0.0091"/>
    <Int32 name="front.trail.creep_law" valueReference="53" description="Creep law: 0 = linear, eq. (1) (the paper); 1 = saturated, Johnson-Vermeulen on each wheel with normal load Q/2: T = chi*Q*xi*phi(u)/u, u = chi*Q*|xi|/(mu*Q/2), phi = u - u^2/3 + u^3/27 below u = 3 and 1 above" causality="parameter" variability="fixed" min="0" max="1" start="0"/>
    <Float64 name="rear.lead.m0" valueReference="60" description="Wheelset mass" causality="parameter" variability="fixed" unit="kg" min="1.0" max="1e18" start="1500.0"/>
    <Float64 name="rear.lead.I0z" valueReference="61" description="Central yaw moment of inertia of the wheelset" causality="parameter" variability="fixed" unit="kg.m2" min="1.0" max="1e18" start="874.0"/>
    <Float64 name="rear.lead.b" valueReference="62" description="Lateral semi-spacing of the longitudinal springs and dampers, their yaw arm" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="0.01" max="100.0" start="1.0"/>
    <Float64 name="rear.lead.e" valueReference="63" description="Half the lateral distance between the wheel-rail contact points" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="0.01" max="100.0" start="0.75"/>
    <Float64 name="rear.lead.r" valueReference="64" description="Nominal rolling radius" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="0.01" max="100.0" start="0.46"/>
    <Float64 name="rear.lead.lambda" valueReference="65" description="Equivalent conicity of the wheel treads" causality="parameter" variability="fixed" min="0.0" max="1.0" start="0.13"/>
    <Float64 name="rear.lead.Q" valueReference="66" description="Axle load (the paper prints 75,000 kN; it is 75 kN)" causality="parameter" variability="fixed" unit="N" displayUnit="kN" min="1000.0" max="10000000.0" start="75000.0"/>
    <Float64 name="rear.lead.chi" valueReference="67" description="Creep (pseudo-sliding) coefficient, equal lateral and longitudinal, eq. (1); the paper covers 50 to 400; tunable during the run (wet or dry rail)" causality="parameter" variability="tunable" min="0.0" max="10000.0" start="100.0"/>
    <Float64 name="rear.lead.kx" valueReference="68" description="Longitudinal stiffness of each elastic joint" causality="parameter" variability="fixed" unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="900000.0"/>
    <Float64 name="rear.lead.ky" valueReference="69" description="Lateral stiffness of each elastic joint" causality="parameter" variability="fixed" unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="543000.0"/>
    <Float64 name="rear.lead.damper_x.c" valueReference="70" description="Linear viscous coefficient c of each longitudinal damper, eq. (4)" causality="parameter" variability="fixed" unit="N.s/m" min="0.0" max="1e18" start="500.0"/>
    <Float64 name="rear.lead.damper_x.a" valueReference="71" description="Coefficient a of the nonlinear term of each longitudinal damper, eq. (4), in N*(s/m)^beta/m^alpha" causality="parameter" variability="fixed" min="0.0" max="1e18" start="600000000.0"/>
    <Float64 name="rear.lead.damper_x.alpha" valueReference="72" description="Stroke exponent alpha of each longitudinal damper, eq. (4)" causality="parameter" variability="fixed" min="0.0" max="4.0" start="1.1"/>
    <Float64 name="rear.lead.damper_x.beta" valueReference="73" description="Stroke-rate exponent beta of each longitudinal damper, eq. (4)" causality="parameter" variability="fixed" min="0.0" max="4.0" start="2.0"/>
    <Float64 name="rear.lead.damper_x.eps" valueReference="74" description="Asymmetry eps of each longitudinal damper, eq. (4): the nonlinear force is scaled by 1+eps on strokes away from centre, 1-eps towards it" causality="parameter" variability="fixed" min="-1.0" max="1.0" start="1.0"/>
    <Float64 name="rear.lead.damper_y.c" valueReference="75" description="Linear viscous coefficient c of each lateral damper, eq. (4)" causality="parameter" variability="fixed" unit="N.s/m" min="0.0" max="1e18" start="500.0"/>
    <Float64 name="rear.lead.damper_y.a" valueReference="76" description="Coefficient a of the nonlinear term of each lateral damper, eq. (4), in N*(s/m)^beta/m^alpha" causality="parameter" variability="fixed" min="0.0" max="1e18" start="600000000.0"/>
    <Float64 name="rear.lead.damper_y.alpha" valueReference="77" description="Stroke exponent alpha of each lateral damper, eq. (4)" causality="parameter" variability="fixed" min="0.0" max="4.0" start="1.1"/>
    <Float64 name="rear.lead.damper_y.beta" valueReference="78" description="Stroke-rate exponent beta of each lateral damper, eq. (4)" causality="parameter" variability="fixed" min="0.0" max="4.0" start="2.0"/>
    <Float64 name="rear.lead.damper_y.eps" valueReference="79" description="Asymmetry eps of each lateral damper, eq. (4): the nonlinear force is scaled by 1+eps on strokes away from centre, 1-eps towards it" causality="parameter" variability="fixed" min="-1.0" max="1.0" start="1.0"/>
    <Float64 name="rear.lead.mu" valueReference="80" description="Friction coefficient of the saturated creep law" causality="parameter" variability="fixed" min="0.01" max="2.0" start="0.3"/>
    <Float64 name="rear.lead.flange_stiffness" valueReference="81" description="Lateral stiffness k0 of the flange contact; 0: no flange (the paper); the classic single-wheelset value is 1.823e7 N/m" causality="parameter" variability="fixed" unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="0.0"/>
    <Float64 name="rear.lead.flange_clearance" valueReference="82" description="Lateral clearance delta before the flange touches" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="0.0" max="0.1" start="0.0091"/>
    <Int32 name="rear.lead.creep_law" valueReference="83" description="Creep law: 0 = linear, eq. (1) (the paper); 1 = saturated, Johnson-Vermeulen on each wheel with normal load Q/2: T = chi*Q*xi*phi(u)/u, u = chi*Q*|xi|/(mu*Q/2), phi = u - u^2/3 + u^3/27 below u = 3 and 1 above" causality="parameter" variability="fixed" min="0" max="1" start="0"/>
    <Float64 name="rear.trail.m0" valueReference="90" description="Wheelset mass" causality="parameter" variability="fixed" unit="kg" min="1.0" max="1e18" start="1500.0"/>
    <Float64 name="rear.trail.I0z" valueReference="91" description="Central yaw moment of inertia of the wheelset" causality="parameter" variability="fixed" unit="kg.m2" min="1.0" max="1e18" start="874.0"/>
    <Float64 name="rear.trail.b" valueReference="92" description="Lateral semi-spacing of the longitudinal springs and dampers, their yaw arm" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="0.01" max="100.0" start="1.0"/>
    <Float64 name="rear.trail.e" valueReference="93" description="Half the lateral distance between the wheel-rail contact points" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="0.01" max="100.0" start="0.75"/>
    <Float64 name="rear.trail.r" valueReference="94" description="Nominal rolling radius" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="0.01" max="100.0" start="0.46"/>
    <Float64 name="rear.trail.lambda" valueReference="95" description="Equivalent conicity of the wheel treads" causality="parameter" variability="fixed" min="0.0" max="1.0" start="0.13"/>
    <Float64 name="rear.trail.Q" valueReference="96" description="Axle load (the paper prints 75,000 kN; it is 75 kN)" causality="parameter" variability="fixed" unit="N" displayUnit="kN" min="1000.0" max="10000000.0" start="75000.0"/>
    <Float64 name="rear.trail.chi" valueReference="97" description="Creep (pseudo-sliding) coefficient, equal lateral and longitudinal, eq. (1); the paper covers 50 to 400; tunable during the run (wet or dry rail)" causality="parameter" variability="tunable" min="0.0" max="10000.0" start="100.0"/>
    <Float64 name="rear.trail.kx" valueReference="98" description="Longitudinal stiffness of each elastic joint" causality="parameter" variability="fixed" unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="900000.0"/>
    <Float64 name="rear.trail.ky" valueReference="99" description="Lateral stiffness of each elastic joint" causality="parameter" variability="fixed" unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="543000.0"/>
    <Float64 name="rear.trail.damper_x.c" valueReference="100" description="Linear viscous coefficient c of each longitudinal damper, eq. (4)" causality="parameter" variability="fixed" unit="N.s/m" min="0.0" max="1e18" start="500.0"/>
    <Float64 name="rear.trail.damper_x.a" valueReference="101" description="Coefficient a of the nonlinear term of each longitudinal damper, eq. (4), in N*(s/m)^beta/m^alpha" causality="parameter" variability="fixed" min="0.0" max="1e18" start="600000000.0"/>
    <Float64 name="rear.trail.damper_x.alpha" valueReference="102" description="Stroke exponent alpha of each longitudinal damper, eq. (4)" causality="parameter" variability="fixed" min="0.0" max="4.0" start="1.1"/>
    <Float64 name="rear.trail.damper_x.beta" valueReference="103" description="Stroke-rate exponent beta of each longitudinal damper, eq. (4)" causality="parameter" variability="fixed" min="0.0" max="4.0" start="2.0"/>
    <Float64 name="rear.trail.damper_x.eps" valueReference="104" description="Asymmetry eps of each longitudinal damper, eq. (4): the nonlinear force is scaled by 1+eps on strokes away from centre, 1-eps towards it" causality="parameter" variability="fixed" min="-1.0" max="1.0" start="1.0"/>
    <Float64 name="rear.trail.damper_y.c" valueReference="105" description="Linear viscous coefficient c of each lateral damper, eq. (4)" causality="parameter" variability="fixed" unit="N.s/m" min="0.0" max="1e18" start="500.0"/>
    <Float64 name="rear.trail.damper_y.a" valueReference="106" description="Coefficient a of the nonlinear term of each lateral damper, eq. (4), in N*(s/m)^beta/m^alpha" causality="parameter" variability="fixed" min="0.0" max="1e18" start="600000000.0"/>
    <Float64 name="rear.trail.damper_y.alpha" valueReference="107" description="Stroke exponent alpha of each lateral damper, eq. (4)" causality="parameter" variability="fixed" min="0.0" max="4.0" start="1.1"/>
    <Float64 name="rear.trail.damper_y.beta" valueReference="108" description="Stroke-rate exponent beta of each lateral damper, eq. (4)" causality="parameter" variability="fixed" min="0.0" max="4.0" start="2.0"/>
    <Float64 name="rear.trail.damper_y.eps" valueReference="109" description="Asymmetry eps of each lateral damper, eq. (4): the nonlinear force is scaled by 1+eps on strokes away from centre, 1-eps towards it" causality="parameter" variability="fixed" min="-1.0" max="1.0" start="1.0"/>
    <Float64 name="rear.trail.mu" valueReference="110" description="Friction coefficient of the saturated creep law" causality="parameter" variability="fixed" min="0.01" max="2.0" start="0.3"/>
    <Float64 name="rear.trail.flange_stiffness" valueReference="111" description="Lateral stiffness k0 of the flange contact; 0: no flange (the paper); the classic single-wheelset value is 1.823e7 N/m" causality="parameter" variability="fixed" unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="0.0"/>
    <Float64 name="rear.trail.flange_clearance" valueReference="112" description="Lateral clearance delta before the flange touches" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="0.0" max="0.1" start="0.0091"/>
    <Int32 name="rear.trail.creep_law" valueReference="113" description="Creep law: 0 = linear, eq. (1) (the paper); 1 = saturated, Johnson-Vermeulen on each wheel with normal load Q/2: T = chi*Q*xi*phi(u)/u, u = chi*Q*|xi|/(mu*Q/2), phi = u - u^2/3 + u^3/27 below u = 3 and 1 above" causality="parameter" variability="fixed" min="0" max="1" start="0"/>
    <Float64 name="front.frame.mass" valueReference="120" description="Frame mass m_f" causality="parameter" variability="fixed" unit="kg" min="1.0" max="1e18" start="2600.0"/>
    <Float64 name="front.frame.yaw_inertia" valueReference="121" description="Yaw moment of inertia I_fz of the frame" causality="parameter" variability="fixed" unit="kg.m2" min="1.0" max="1e18" start="1400.0"/>
    <Float64 name="front.frame.a" valueReference="122" description="Semi-wheelbase: the front wheelset sits at +a, the rear one at -a" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="0.01" max="100.0" start="1.25"/>
    <Float64 name="rear.frame.mass" valueReference="125" description="Frame mass m_f" causality="parameter" variability="fixed" unit="kg" min="1.0" max="1e18" start="2600.0"/>
    <Float64 name="rear.frame.yaw_inertia" valueReference="126" description="Yaw moment of inertia I_fz of the frame" causality="parameter" variability="fixed" unit="kg.m2" min="1.0" max="1e18" start="1400.0"/>
    <Float64 name="rear.frame.a" valueReference="127" description="Semi-wheelbase: the front wheelset sits at +a, the rear one at -a" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="0.01" max="100.0" start="1.25"/>
    <Float64 name="carbody.mass" valueReference="130" description="Carbody mass m_c (Manchester benchmark vehicle 1: 32 t)" causality="parameter" variability="fixed" unit="kg" min="1.0" max="1e18" start="32000.0"/>
    <Float64 name="carbody.roll_inertia" valueReference="131" description="Roll moment of inertia I_cx of the carbody about its centre of gravity" causality="parameter" variability="fixed" unit="kg.m2" min="1.0" max="1e18" start="56800.0"/>
    <Float64 name="carbody.yaw_inertia" valueReference="132" description="Yaw moment of inertia I_cz of the carbody" causality="parameter" variability="fixed" unit="kg.m2" min="1.0" max="1e18" start="1970000.0"/>
    <Float64 name="carbody.L" valueReference="133" description="Half the distance between the bogie pivots: the front pivot sits at +L, the rear one at -L" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="0.01" max="100.0" start="9.5"/>
    <Float64 name="carbody.h2" valueReference="134" description="Height of the carbody&apos;s centre of gravity above the secondary springs (positive: the springs below it), the lever of the lateral secondary forces on roll" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="-10.0" max="10.0" start="1.0"/>
    <Float64 name="carbody.ky2" valueReference="135" description="Lateral stiffness of each of the two secondary springs of each bogie (as the BogieFrame&apos;s ky2: set both alike)" causality="parameter" variability="fixed" unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="150000.0"/>
    <Float64 name="carbody.cy2" valueReference="136" description="Lateral coefficient of each of the two secondary dampers of each bogie (as the BogieFrame&apos;s cy2)" causality="parameter" variability="tunable" unit="N.s/m" min="0.0" max="1e18" start="20000.0"/>
    <Float64 name="carbody.kx2" valueReference="137" description="Longitudinal stiffness of each of the two secondary springs of each bogie, at +/-b2: yaw stiffness 2*b2^2*kx2 per bogie (as the BogieFrame&apos;s kx2)" causality="parameter" variability="fixed" unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="150000.0"/>
    <Float64 name="carbody.cx2" valueReference="138" description="Longitudinal coefficient of each of the two secondary (yaw) dampers of each bogie, at +/-b2 (as the BogieFrame&apos;s cx2)" causality="parameter" variability="tunable" unit="N.s/m" min="0.0" max="1e18" start="0.0"/>
    <Float64 name="carbody.kz2" valueReference="139" description="Vertical stiffness of each of the two secondary springs of each bogie, at +/-b2: roll stiffness 2*b2^2*kz2 per bogie (Manchester benchmark: 430 kN/m)" causality="parameter" variability="fixed" unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="430000.0"/>
    <Float64 name="carbody.cz2" valueReference="140" description="Vertical coefficient of each of the two secondary dampers of each bogie, at +/-b2 (Manchester benchmark: 20 kN s/m)" causality="parameter" variability="tunable" unit="N.s/m" min="0.0" max="1e18" start="20000.0"/>
    <Float64 name="carbody.b2" valueReference="141" description="Lateral semi-spacing of the secondary springs and dampers (as the BogieFrame&apos;s b2)" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="0.01" max="100.0" start="1.0"/>
    <Float64 name="carbody.g" valueReference="142" description="Gravitational acceleration of the destabilising roll moment m_c*g*h2*phi of the weight on the secondary springs; 0 leaves it out" causality="parameter" variability="fixed" unit="m/s2" min="0.0" max="100.0" start="9.81"/>
    <Float64 name="front.lead.y0" valueReference="150" description="Start value of the lateral displacement y" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="-1.0" max="1.0" start="0.005"/>
    <Float64 name="front.lead.yd0" valueReference="151" description="Start value of the lateral velocity yd" causality="parameter" variability="fixed" unit="m/s" displayUnit="mm/s" min="-50.0" max="50.0" start="0.0"/>
    <Float64 name="front.lead.psi0" valueReference="152" description="Start value of the yaw angle psi" causality="parameter" variability="fixed" unit="rad" displayUnit="mrad" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="front.lead.psid0" valueReference="153" description="Start value of the yaw rate psid" causality="parameter" variability="fixed" unit="rad/s" displayUnit="mrad/s" min="-50.0" max="50.0" start="0.0"/>
    <Float64 name="front.trail.y0" valueReference="154" description="Start value of the lateral displacement y" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="front.trail.yd0" valueReference="155" description="Start value of the lateral velocity yd" causality="parameter" variability="fixed" unit="m/s" displayUnit="mm/s" min="-50.0" max="50.0" start="0.0"/>
    <Float64 name="front.trail.psi0" valueReference="156" description="Start value of the yaw angle psi" causality="parameter" variability="fixed" unit="rad" displayUnit="mrad" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="front.trail.psid0" valueReference="157" description="Start value of the yaw rate psid" causality="parameter" variability="fixed" unit="rad/s" displayUnit="mrad/s" min="-50.0" max="50.0" start="0.0"/>
    <Float64 name="rear.lead.y0" valueReference="158" description="Start value of the lateral displacement y" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="rear.lead.yd0" valueReference="159" description="Start value of the lateral velocity yd" causality="parameter" variability="fixed" unit="m/s" displayUnit="mm/s" min="-50.0" max="50.0" start="0.0"/>
    <Float64 name="rear.lead.psi0" valueReference="160" description="Start value of the yaw angle psi" causality="parameter" variability="fixed" unit="rad" displayUnit="mrad" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="rear.lead.psid0" valueReference="161" description="Start value of the yaw rate psid" causality="parameter" variability="fixed" unit="rad/s" displayUnit="mrad/s" min="-50.0" max="50.0" start="0.0"/>
    <Float64 name="rear.trail.y0" valueReference="162" description="Start value of the lateral displacement y" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="rear.trail.yd0" valueReference="163" description="Start value of the lateral velocity yd" causality="parameter" variability="fixed" unit="m/s" displayUnit="mm/s" min="-50.0" max="50.0" start="0.0"/>
    <Float64 name="rear.trail.psi0" valueReference="164" description="Start value of the yaw angle psi" causality="parameter" variability="fixed" unit="rad" displayUnit="mrad" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="rear.trail.psid0" valueReference="165" description="Start value of the yaw rate psid" causality="parameter" variability="fixed" unit="rad/s" displayUnit="mrad/s" min="-50.0" max="50.0" start="0.0"/>
    <Float64 name="front.frame.y0" valueReference="166" description="Start value of the lateral displacement y" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="front.frame.yd0" valueReference="167" description="Start value of the lateral velocity yd" causality="parameter" variability="fixed" unit="m/s" displayUnit="mm/s" min="-50.0" max="50.0" start="0.0"/>
    <Float64 name="front.frame.psi0" valueReference="168" description="Start value of the yaw angle psi" causality="parameter" variability="fixed" unit="rad" displayUnit="mrad" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="front.frame.psid0" valueReference="169" description="Start value of the yaw rate psid" causality="parameter" variability="fixed" unit="rad/s" displayUnit="mrad/s" min="-50.0" max="50.0" start="0.0"/>
    <Float64 name="rear.frame.y0" valueReference="170" description="Start value of the lateral displacement y" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="rear.frame.yd0" valueReference="171" description="Start value of the lateral velocity yd" causality="parameter" variability="fixed" unit="m/s" displayUnit="mm/s" min="-50.0" max="50.0" start="0.0"/>
    <Float64 name="rear.frame.psi0" valueReference="172" description="Start value of the yaw angle psi" causality="parameter" variability="fixed" unit="rad" displayUnit="mrad" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="rear.frame.psid0" valueReference="173" description="Start value of the yaw rate psid" causality="parameter" variability="fixed" unit="rad/s" displayUnit="mrad/s" min="-50.0" max="50.0" start="0.0"/>
    <Float64 name="carbody.y0" valueReference="174" description="Start value of the lateral displacement y" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="carbody.yd0" valueReference="175" description="Start value of the lateral velocity yd" causality="parameter" variability="fixed" unit="m/s" displayUnit="mm/s" min="-50.0" max="50.0" start="0.0"/>
    <Float64 name="carbody.psi0" valueReference="176" description="Start value of the yaw angle psi" causality="parameter" variability="fixed" unit="rad" displayUnit="mrad" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="carbody.psid0" valueReference="177" description="Start value of the yaw rate psid" causality="parameter" variability="fixed" unit="rad/s" displayUnit="mrad/s" min="-50.0" max="50.0" start="0.0"/>
    <Float64 name="carbody.phi0" valueReference="178" description="Start value of the carbody&apos;s roll angle phi" causality="parameter" variability="fixed" unit="rad" displayUnit="mrad" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="carbody.phid0" valueReference="179" description="Start value of the carbody&apos;s roll rate phid" causality="parameter" variability="fixed" unit="rad/s" displayUnit="mrad/s" min="-50.0" max="50.0" start="0.0"/>
    <Float64 name="front.lead.track_y" valueReference="185" description="Lateral alignment of the track under the front.lead. wheelset" causality="input" variability="continuous" unit="m" displayUnit="mm" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="front.lead.track_yd" valueReference="186" description="Time rate of front.lead.track_y" causality="input" variability="continuous" unit="m/s" displayUnit="mm/s" min="-50.0" max="50.0" start="0.0"/>
    <Float64 name="front.trail.track_y" valueReference="187" description="Lateral alignment of the track under the front.trail. wheelset (the leading one&apos;s 2a/v earlier on one alignment)" causality="input" variability="continuous" unit="m" displayUnit="mm" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="front.trail.track_yd" valueReference="188" description="Time rate of front.trail.track_y" causality="input" variability="continuous" unit="m/s" displayUnit="mm/s" min="-50.0" max="50.0" start="0.0"/>
    <Float64 name="rear.lead.track_y" valueReference="189" description="Lateral alignment of the track under the rear.lead. wheelset (the front bogie&apos;s leading one&apos;s 2L/v earlier on one alignment)" causality="input" variability="continuous" unit="m" displayUnit="mm" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="rear.lead.track_yd" valueReference="190" description="Time rate of rear.lead.track_y" causality="input" variability="continuous" unit="m/s" displayUnit="mm/s" min="-50.0" max="50.0" start="0.0"/>
    <Float64 name="rear.trail.track_y" valueReference="191" description="Lateral alignment of the track under the rear.trail. wheelset (the rear bogie&apos;s leading one&apos;s 2a/v earlier on one alignment)" causality="input" variability="continuous" unit="m" displayUnit="mm" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="rear.trail.track_yd" valueReference="192" description="Time rate of rear.trail.track_y" causality="input" variability="continuous" unit="m/s" displayUnit="mm/s" min="-50.0" max="50.0" start="0.0"/>
    <Float64 name="v" valueReference="193" description="Forward speed of the vehicle" causality="input" variability="continuous" unit="m/s" displayUnit="km/h" min="1.0" max="300.0" start="30.0"/>
    <Float64 name="front.lead.y" valueReference="200" description="Lateral displacement of the front bogie&apos;s leading wheelset" causality="output" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="front.lead.yd" valueReference="201" description="Lateral velocity of the front bogie&apos;s leading wheelset" causality="output" variability="continuous" unit="m/s" displayUnit="mm/s"/>
    <Float64 name="front.lead.psi" valueReference="202" description="Yaw angle of the front bogie&apos;s leading wheelset" causality="output" variability="continuous" unit="rad" displayUnit="mrad"/>
    <Float64 name="front.lead.psid" valueReference="203" description="Yaw rate of the front bogie&apos;s leading wheelset" causality="output" variability="continuous" unit="rad/s" displayUnit="mrad/s"/>
    <Float64 name="front.lead.E_diss" valueReference="204" description="Energy dissipated by the front bogie&apos;s leading wheelset&apos;s dampers" causality="output" variability="continuous" unit="J"/>
    <Float64 name="front.lead.Y" valueReference="205" description="Lateral wheel-rail force of the front bogie&apos;s leading wheelset, 2*Ty" causality="output" variability="continuous" unit="N" displayUnit="kN"/>
    <Float64 name="front.lead.flange_force" valueReference="206" description="Flange force on the front bogie&apos;s leading wheelset" causality="output" variability="continuous" unit="N" displayUnit="kN"/>
    <Float64 name="front.trail.y" valueReference="207" description="Lateral displacement of the front bogie&apos;s trailing wheelset" causality="output" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="front.trail.yd" valueReference="208" description="Lateral velocity of the front bogie&apos;s trailing wheelset" causality="output" variability="continuous" unit="m/s" displayUnit="mm/s"/>
    <Float64 name="front.trail.psi" valueReference="209" description="Yaw angle of the front bogie&apos;s trailing wheelset" causality="output" variability="continuous" unit="rad" displayUnit="mrad"/>
    <Float64 name="front.trail.psid" valueReference="210" description="Yaw rate of the front bogie&apos;s trailing wheelset" causality="output" variability="continuous" unit="rad/s" displayUnit="mrad/s"/>
    <Float64 name="front.trail.E_diss" valueReference="211" description="Energy dissipated by the front bogie&apos;s trailing wheelset&apos;s dampers" causality="output" variability="continuous" unit="J"/>
    <Float64 name="front.trail.Y" valueReference="212" description="Lateral wheel-rail force of the front bogie&apos;s trailing wheelset, 2*Ty" causality="output" variability="continuous" unit="N" displayUnit="kN"/>
    <Float64 name="front.trail.flange_force" valueReference="213" description="Flange force on the front bogie&apos;s trailing wheelset" causality="output" variability="continuous" unit="N" displayUnit="kN"/>
    <Float64 name="rear.lead.y" valueReference="214" description="Lateral displacement of the rear bogie&apos;s leading wheelset" causality="output" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="rear.lead.yd" valueReference="215" description="Lateral velocity of the rear bogie&apos;s leading wheelset" causality="output" variability="continuous" unit="m/s" displayUnit="mm/s"/>
    <Float64 name="rear.lead.psi" valueReference="216" description="Yaw angle of the rear bogie&apos;s leading wheelset" causality="output" variability="continuous" unit="rad" displayUnit="mrad"/>
    <Float64 name="rear.lead.psid" valueReference="217" description="Yaw rate of the rear bogie&apos;s leading wheelset" causality="output" variability="continuous" unit="rad/s" displayUnit="mrad/s"/>
    <Float64 name="rear.lead.E_diss" valueReference="218" description="Energy dissipated by the rear bogie&apos;s leading wheelset&apos;s dampers" causality="output" variability="continuous" unit="J"/>
    <Float64 name="rear.lead.Y" valueReference="219" description="Lateral wheel-rail force of the rear bogie&apos;s leading wheelset, 2*Ty" causality="output" variability="continuous" unit="N" displayUnit="kN"/>
    <Float64 name="rear.lead.flange_force" valueReference="220" description="Flange force on the rear bogie&apos;s leading wheelset" causality="output" variability="continuous" unit="N" displayUnit="kN"/>
    <Float64 name="rear.trail.y" valueReference="221" description="Lateral displacement of the rear bogie&apos;s trailing wheelset" causality="output" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="rear.trail.yd" valueReference="222" description="Lateral velocity of the rear bogie&apos;s trailing wheelset" causality="output" variability="continuous" unit="m/s" displayUnit="mm/s"/>
    <Float64 name="rear.trail.psi" valueReference="223" description="Yaw angle of the rear bogie&apos;s trailing wheelset" causality="output" variability="continuous" unit="rad" displayUnit="mrad"/>
    <Float64 name="rear.trail.psid" valueReference="224" description="Yaw rate of the rear bogie&apos;s trailing wheelset" causality="output" variability="continuous" unit="rad/s" displayUnit="mrad/s"/>
    <Float64 name="rear.trail.E_diss" valueReference="225" description="Energy dissipated by the rear bogie&apos;s trailing wheelset&apos;s dampers" causality="output" variability="continuous" unit="J"/>
    <Float64 name="rear.trail.Y" valueReference="226" description="Lateral wheel-rail force of the rear bogie&apos;s trailing wheelset, 2*Ty" causality="output" variability="continuous" unit="N" displayUnit="kN"/>
    <Float64 name="rear.trail.flange_force" valueReference="227" description="Flange force on the rear bogie&apos;s trailing wheelset" causality="output" variability="continuous" unit="N" displayUnit="kN"/>
    <Float64 name="front.frame.y" valueReference="230" description="Lateral displacement of the frame centre" causality="output" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="front.frame.yd" valueReference="231" description="Lateral velocity of the frame centre" causality="output" variability="continuous" unit="m/s" displayUnit="mm/s"/>
    <Float64 name="front.frame.psi" valueReference="232" description="Yaw angle of the frame" causality="output" variability="continuous" unit="rad" displayUnit="mrad"/>
    <Float64 name="front.frame.psid" valueReference="233" description="Yaw rate of the frame" causality="output" variability="continuous" unit="rad/s" displayUnit="mrad/s"/>
    <Float64 name="front.frame.E_diss" valueReference="234" description="Energy dissipated in this bogie&apos;s secondary dampers (as the frame FMU&apos;s E_diss)" causality="output" variability="continuous" unit="J"/>
    <Float64 name="rear.frame.y" valueReference="235" description="Lateral displacement of the frame centre" causality="output" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="rear.frame.yd" valueReference="236" description="Lateral velocity of the frame centre" causality="output" variability="continuous" unit="m/s" displayUnit="mm/s"/>
    <Float64 name="rear.frame.psi" valueReference="237" description="Yaw angle of the frame" causality="output" variability="continuous" unit="rad" displayUnit="mrad"/>
    <Float64 name="rear.frame.psid" valueReference="238" description="Yaw rate of the frame" causality="output" variability="continuous" unit="rad/s" displayUnit="mrad/s"/>
    <Float64 name="rear.frame.E_diss" valueReference="239" description="Energy dissipated in this bogie&apos;s secondary dampers (as the frame FMU&apos;s E_diss)" causality="output" variability="continuous" unit="J"/>
    <Float64 name="carbody.y" valueReference="240" description="Lateral displacement y_c of the carbody&apos;s centre of gravity" causality="output" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="carbody.yd" valueReference="241" description="Lateral velocity of the carbody&apos;s centre of gravity" causality="output" variability="continuous" unit="m/s" displayUnit="mm/s"/>
    <Float64 name="carbody.psi" valueReference="242" description="Yaw angle psi_c of the carbody" causality="output" variability="continuous" unit="rad" displayUnit="mrad"/>
    <Float64 name="carbody.psid" valueReference="243" description="Yaw rate of the carbody" causality="output" variability="continuous" unit="rad/s" displayUnit="mrad/s"/>
    <Float64 name="carbody.phi" valueReference="244" description="Roll angle phi_c of the carbody, about +x (forward)" causality="output" variability="continuous" unit="rad" displayUnit="mrad"/>
    <Float64 name="carbody.phid" valueReference="245" description="Roll rate of the carbody" causality="output" variability="continuous" unit="rad/s" displayUnit="mrad/s"/>
    <Float64 name="carbody.E_diss" valueReference="246" description="Energy dissipated in both secondary suspensions&apos; dampers (as the CarBody FMU&apos;s E_diss: the lateral and yaw ones also in front.frame.E_diss and rear.frame.E_diss)" causality="output" variability="continuous" unit="J"/>
    <Float64 name="E_diss" valueReference="247" description="Energy dissipated by every damper of the vehicle, each once: the four wheelsets&apos; E_diss plus carbody.E_diss" causality="output" variability="continuous" unit="J"/>
    <Float64 name="der(front.lead.y)" valueReference="250" description="Time derivative of front.lead.y" causality="local" variability="continuous" unit="m/s" displayUnit="mm/s" derivative="200"/>
    <Float64 name="der(front.lead.yd)" valueReference="251" description="Time derivative of front.lead.yd, eq. (3)" causality="local" variability="continuous" unit="m/s2" derivative="201"/>
    <Float64 name="der(front.lead.psi)" valueReference="252" description="Time derivative of front.lead.psi" causality="local" variability="continuous" unit="rad/s" displayUnit="mrad/s" derivative="202"/>
    <Float64 name="der(front.lead.psid)" valueReference="253" description="Time derivative of front.lead.psid, eq. (3)" causality="local" variability="continuous" unit="rad/s2" derivative="203"/>
    <Float64 name="der(front.lead.E_diss)" valueReference="254" description="Power dissipated by the front bogie&apos;s leading wheelset&apos;s dampers" causality="local" variability="continuous" unit="W" derivative="204"/>
    <Float64 name="der(front.trail.y)" valueReference="255" description="Time derivative of front.trail.y" causality="local" variability="continuous" unit="m/s" displayUnit="mm/s" derivative="207"/>
    <Float64 name="der(front.trail.yd)" valueReference="256" description="Time derivative of front.trail.yd, eq. (3)" causality="local" variability="continuous" unit="m/s2" derivative="208"/>
    <Float64 name="der(front.trail.psi)" valueReference="257" description="Time derivative of front.trail.psi" causality="local" variability="continuous" unit="rad/s" displayUnit="mrad/s" derivative="209"/>
    <Float64 name="der(front.trail.psid)" valueReference="258" description="Time derivative of front.trail.psid, eq. (3)" causality="local" variability="continuous" unit="rad/s2" derivative="210"/>
    <Float64 name="der(front.trail.E_diss)" valueReference="259" description="Power dissipated by the front bogie&apos;s trailing wheelset&apos;s dampers" causality="local" variability="continuous" unit="W" derivative="211"/>
    <Float64 name="der(rear.lead.y)" valueReference="260" description="Time derivative of rear.lead.y" causality="local" variability="continuous" unit="m/s" displayUnit="mm/s" derivative="214"/>
    <Float64 name="der(rear.lead.yd)" valueReference="261" description="Time derivative of rear.lead.yd, eq. (3)" causality="local" variability="continuous" unit="m/s2" derivative="215"/>
    <Float64 name="der(rear.lead.psi)" valueReference="262" description="Time derivative of rear.lead.psi" causality="local" variability="continuous" unit="rad/s" displayUnit="mrad/s" derivative="216"/>
    <Float64 name="der(rear.lead.psid)" valueReference="263" description="Time derivative of rear.lead.psid, eq. (3)" causality="local" variability="continuous" unit="rad/s2" derivative="217"/>
    <Float64 name="der(rear.lead.E_diss)" valueReference="264" description="Power dissipated by the rear bogie&apos;s leading wheelset&apos;s dampers" causality="local" variability="continuous" unit="W" derivative="218"/>
    <Float64 name="der(rear.trail.y)" valueReference="265" description="Time derivative of rear.trail.y" causality="local" variability="continuous" unit="m/s" displayUnit="mm/s" derivative="221"/>
    <Float64 name="der(rear.trail.yd)" valueReference="266" description="Time derivative of rear.trail.yd, eq. (3)" causality="local" variability="continuous" unit="m/s2" derivative="222"/>
    <Float64 name="der(rear.trail.psi)" valueReference="267" description="Time derivative of rear.trail.psi" causality="local" variability="continuous" unit="rad/s" displayUnit="mrad/s" derivative="223"/>
    <Float64 name="der(rear.trail.psid)" valueReference="268" description="Time derivative of rear.trail.psid, eq. (3)" causality="local" variability="continuous" unit="rad/s2" derivative="224"/>
    <Float64 name="der(rear.trail.E_diss)" valueReference="269" description="Power dissipated by the rear bogie&apos;s trailing wheelset&apos;s dampers" causality="local" variability="continuous" unit="W" derivative="225"/>
    <Float64 name="der(front.frame.y)" valueReference="270" description="Time derivative of front.frame.y" causality="local" variability="continuous" unit="m/s" displayUnit="mm/s" derivative="230"/>
    <Float64 name="der(front.frame.yd)" valueReference="271" description="Lateral acceleration of the frame" causality="local" variability="continuous" unit="m/s2" derivative="231"/>
    <Float64 name="der(front.frame.psi)" valueReference="272" description="Time derivative of front.frame.psi" causality="local" variability="continuous" unit="rad/s" displayUnit="mrad/s" derivative="232"/>
    <Float64 name="der(front.frame.psid)" valueReference="273" description="Yaw acceleration of the frame" causality="local" variability="continuous" unit="rad/s2" derivative="233"/>
    <Float64 name="der(front.frame.E_diss)" valueReference="274" description="Power dissipated in this bogie&apos;s secondary dampers" causality="local" variability="continuous" unit="W" derivative="234"/>
    <Float64 name="der(rear.frame.y)" valueReference="275" description="Time derivative of rear.frame.y" causality="local" variability="continuous" unit="m/s" displayUnit="mm/s" derivative="235"/>
    <Float64 name="der(rear.frame.yd)" valueReference="276" description="Lateral acceleration of the frame" causality="local" variability="continuous" unit="m/s2" derivative="236"/>
    <Float64 name="der(rear.frame.psi)" valueReference="277" description="Time derivative of rear.frame.psi" causality="local" variability="continuous" unit="rad/s" displayUnit="mrad/s" derivative="237"/>
    <Float64 name="der(rear.frame.psid)" valueReference="278" description="Yaw acceleration of the frame" causality="local" variability="continuous" unit="rad/s2" derivative="238"/>
    <Float64 name="der(rear.frame.E_diss)" valueReference="279" description="Power dissipated in this bogie&apos;s secondary dampers" causality="local" variability="continuous" unit="W" derivative="239"/>
    <Float64 name="der(carbody.y)" valueReference="280" description="Time derivative of carbody.y" causality="local" variability="continuous" unit="m/s" displayUnit="mm/s" derivative="240"/>
    <Float64 name="der(carbody.yd)" valueReference="281" description="Lateral acceleration of the carbody" causality="local" variability="continuous" unit="m/s2" derivative="241"/>
    <Float64 name="der(carbody.psi)" valueReference="282" description="Time derivative of carbody.psi" causality="local" variability="continuous" unit="rad/s" displayUnit="mrad/s" derivative="242"/>
    <Float64 name="der(carbody.psid)" valueReference="283" description="Yaw acceleration of the carbody" causality="local" variability="continuous" unit="rad/s2" derivative="243"/>
    <Float64 name="der(carbody.phi)" valueReference="284" description="Time derivative of carbody.phi" causality="local" variability="continuous" unit="rad/s" displayUnit="mrad/s" derivative="244"/>
    <Float64 name="der(carbody.phid)" valueReference="285" description="Roll acceleration of the carbody" causality="local" variability="continuous" unit="rad/s2" derivative="245"/>
    <Float64 name="der(carbody.E_diss)" valueReference="286" description="Power dissipated in both secondary suspensions&apos; dampers" causality="local" variability="continuous" unit="W" derivative="246"/>
    <Float64 name="switching.front.lead.damper_y_stroke" valueReference="300" description="Event indicator 0 of the front.lead wheelset (as the wheelset FMU&apos;s switching.damper_y_stroke)" causality="local" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="switching.front.lead.damper_y_rate" valueReference="301" description="Event indicator 1 of the front.lead wheelset (as the wheelset FMU&apos;s switching.damper_y_rate)" causality="local" variability="continuous" unit="m/s" displayUnit="mm/s"/>
    <Float64 name="switching.front.lead.damper_x_stroke" valueReference="302" description="Event indicator 2 of the front.lead wheelset (as the wheelset FMU&apos;s switching.damper_x_stroke)" causality="local" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="switching.front.lead.damper_x_rate" valueReference="303" description="Event indicator 3 of the front.lead wheelset (as the wheelset FMU&apos;s switching.damper_x_rate)" causality="local" variability="continuous" unit="m/s" displayUnit="mm/s"/>
    <Float64 name="switching.front.lead.flange" valueReference="304" description="Event indicator 4 of the front.lead wheelset (as the wheelset FMU&apos;s switching.flange)" causality="local" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="switching.front.lead.saturation" valueReference="305" description="Event indicator 5 of the front.lead wheelset (as the wheelset FMU&apos;s switching.saturation)" causality="local" variability="continuous"/>
    <Float64 name="switching.front.trail.damper_y_stroke" valueReference="306" description="Event indicator 0 of the front.trail wheelset (as the wheelset FMU&apos;s switching.damper_y_stroke)" causality="local" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="switching.front.trail.damper_y_rate" valueReference="307" description="Event indicator 1 of the front.trail wheelset (as the wheelset FMU&apos;s switching.damper_y_rate)" causality="local" variability="continuous" unit="m/s" displayUnit="mm/s"/>
    <Float64 name="switching.front.trail.damper_x_stroke" valueReference="308" description="Event indicator 2 of the front.trail wheelset (as the wheelset FMU&apos;s switching.damper_x_stroke)" causality="local" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="switching.front.trail.damper_x_rate" valueReference="309" description="Event indicator 3 of the front.trail wheelset (as the wheelset FMU&apos;s switching.damper_x_rate)" causality="local" variability="continuous" unit="m/s" displayUnit="mm/s"/>
    <Float64 name="switching.front.trail.flange" valueReference="310" description="Event indicator 4 of the front.trail wheelset (as the wheelset FMU&apos;s switching.flange)" causality="local" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="switching.front.trail.saturation" valueReference="311" description="Event indicator 5 of the front.trail wheelset (as the wheelset FMU&apos;s switching.saturation)" causality="local" variability="continuous"/>
    <Float64 name="switching.rear.lead.damper_y_stroke" valueReference="312" description="Event indicator 0 of the rear.lead wheelset (as the wheelset FMU&apos;s switching.damper_y_stroke)" causality="local" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="switching.rear.lead.damper_y_rate" valueReference="313" description="Event indicator 1 of the rear.lead wheelset (as the wheelset FMU&apos;s switching.damper_y_rate)" causality="local" variability="continuous" unit="m/s" displayUnit="mm/s"/>
    <Float64 name="switching.rear.lead.damper_x_stroke" valueReference="314" description="Event indicator 2 of the rear.lead wheelset (as the wheelset FMU&apos;s switching.damper_x_stroke)" causality="local" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="switching.rear.lead.damper_x_rate" valueReference="315" description="Event indicator 3 of the rear.lead wheelset (as the wheelset FMU&apos;s switching.damper_x_rate)" causality="local" variability="continuous" unit="m/s" displayUnit="mm/s"/>
    <Float64 name="switching.rear.lead.flange" valueReference="316" description="Event indicator 4 of the rear.lead wheelset (as the wheelset FMU&apos;s switching.flange)" causality="local" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="switching.rear.lead.saturation" valueReference="317" description="Event indicator 5 of the rear.lead wheelset (as the wheelset FMU&apos;s switching.saturation)" causality="local" variability="continuous"/>
    <Float64 name="switching.rear.trail.damper_y_stroke" valueReference="318" description="Event indicator 0 of the rear.trail wheelset (as the wheelset FMU&apos;s switching.damper_y_stroke)" causality="local" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="switching.rear.trail.damper_y_rate" valueReference="319" description="Event indicator 1 of the rear.trail wheelset (as the wheelset FMU&apos;s switching.damper_y_rate)" causality="local" variability="continuous" unit="m/s" displayUnit="mm/s"/>
    <Float64 name="switching.rear.trail.damper_x_stroke" valueReference="320" description="Event indicator 2 of the rear.trail wheelset (as the wheelset FMU&apos;s switching.damper_x_stroke)" causality="local" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="switching.rear.trail.damper_x_rate" valueReference="321" description="Event indicator 3 of the rear.trail wheelset (as the wheelset FMU&apos;s switching.damper_x_rate)" causality="local" variability="continuous" unit="m/s" displayUnit="mm/s"/>
    <Float64 name="switching.rear.trail.flange" valueReference="322" description="Event indicator 4 of the rear.trail wheelset (as the wheelset FMU&apos;s switching.flange)" causality="local" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="switching.rear.trail.saturation" valueReference="323" description="Event indicator 5 of the rear.trail wheelset (as the wheelset FMU&apos;s switching.saturation)" causality="local" variability="continuous"/>
    <Float64 name="front.lead.Y_rate" valueReference="330" description="Time derivative of front.lead.Y with the inputs held (as the wheelset FMU&apos;s Y_rate)" causality="local" variability="continuous" unit="N/s" displayUnit="kN/s"/>
    <Float64 name="front.trail.Y_rate" valueReference="331" description="Time derivative of front.trail.Y with the inputs held" causality="local" variability="continuous" unit="N/s" displayUnit="kN/s"/>
    <Float64 name="rear.lead.Y_rate" valueReference="332" description="Time derivative of rear.lead.Y with the inputs held" causality="local" variability="continuous" unit="N/s" displayUnit="kN/s"/>
    <Float64 name="rear.trail.Y_rate" valueReference="333" description="Time derivative of rear.trail.Y with the inputs held" causality="local" variability="continuous" unit="N/s" displayUnit="kN/s"/>
    <Float64 name="v_crit_linear" valueReference="340" description="Critical speed of the vehicle linearised about the centre (the dampers with their slope at rest, linear creep, no flange): lowest speed with an eigenvalue of the state matrix of the 30 mechanical states in the right half-plane (inf if none up to 2000 m/s, NaN if the eigenvalues cannot be computed for the parameters)" causality="calculatedParameter" variability="tunable" unit="m/s" displayUnit="km/h"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="200" dependencies="200" dependenciesKind="dependent"/>
    <Output valueReference="201" dependencies="201" dependenciesKind="dependent"/>
    <Output valueReference="202" dependencies="202" dependenciesKind="dependent"/>
    <Output valueReference="203" dependencies="203" dependenciesKind="dependent"/>
    <Output valueReference="204" dependencies="204" dependenciesKind="dependent"/>
    <Output valueReference="205" dependencies="185 193 200 201 202 203" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="206" dependencies="185 200" dependenciesKind="dependent dependent"/>
    <Output valueReference="207" dependencies="207" dependenciesKind="dependent"/>
    <Output valueReference="208" dependencies="208" dependenciesKind="dependent"/>
    <Output valueReference="209" dependencies="209" dependenciesKind="dependent"/>
    <Output valueReference="210" dependencies="210" dependenciesKind="dependent"/>
    <Output valueReference="211" dependencies="211" dependenciesKind="dependent"/>
    <Output valueReference="212" dependencies="187 193 207 208 209 210" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="213" dependencies="187 207" dependenciesKind="dependent dependent"/>
    <Output valueReference="214" dependencies="214" dependenciesKind="dependent"/>
    <Output valueReference="215" dependencies="215" dependenciesKind="dependent"/>
    <Output valueReference="216" dependencies="216" dependenciesKind="dependent"/>
    <Output valueReference="217" dependencies="217" dependenciesKind="dependent"/>
    <Output valueReference="218" dependencies="218" dependenciesKind="dependent"/>
    <Output valueReference="219" dependencies="189 193 214 215 216 217" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="220" dependencies="189 214" dependenciesKind="dependent dependent"/>
    <Output valueReference="221" dependencies="221" dependenciesKind="dependent"/>
    <Output valueReference="222" dependencies="222" dependenciesKind="dependent"/>
    <Output valueReference="223" dependencies="223" dependenciesKind="dependent"/>
    <Output valueReference="224" dependencies="224" dependenciesKind="dependent"/>
    <Output valueReference="225" dependencies="225" dependenciesKind="dependent"/>
    <Output valueReference="226" dependencies="191 193 221 222 223 224" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="227" dependencies="191 221" dependenciesKind="dependent dependent"/>
    <Output valueReference="230" dependencies="230" dependenciesKind="dependent"/>
    <Output valueReference="231" dependencies="231" dependenciesKind="dependent"/>
    <Output valueReference="232" dependencies="232" dependenciesKind="dependent"/>
    <Output valueReference="233" dependencies="233" dependenciesKind="dependent"/>
    <Output valueReference="234" dependencies="234" dependenciesKind="dependent"/>
    <Output valueReference="235" dependencies="235" dependenciesKind="dependent"/>
    <Output valueReference="236" dependencies="236" dependenciesKind="dependent"/>
    <Output valueReference="237" dependencies="237" dependenciesKind="dependent"/>
    <Output valueReference="238" dependencies="238" dependenciesKind="dependent"/>
    <Output valueReference="239" dependencies="239" dependenciesKind="dependent"/>
    <Output valueReference="240" dependencies="240" dependenciesKind="dependent"/>
    <Output valueReference="241" dependencies="241" dependenciesKind="dependent"/>
    <Output valueReference="242" dependencies="242" dependenciesKind="dependent"/>
    <Output valueReference="243" dependencies="243" dependenciesKind="dependent"/>
    <Output valueReference="244" dependencies="244" dependenciesKind="dependent"/>
    <Output valueReference="245" dependencies="245" dependenciesKind="dependent"/>
    <Output valueReference="246" dependencies="246" dependenciesKind="dependent"/>
    <Output valueReference="247" dependencies="204 211 218 225 246" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="250" dependencies="201" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="251" dependencies="185 193 200 201 202 203 230 231 232 233" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="252" dependencies="203" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="253" dependencies="185 193 200 201 202 203 232 233" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="254" dependencies="200 201 202 203 230 231 232 233" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="255" dependencies="208" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="256" dependencies="187 193 207 208 209 210 230 231 232 233" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="257" dependencies="210" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="258" dependencies="187 193 207 208 209 210 232 233" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="259" dependencies="207 208 209 210 230 231 232 233" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="260" dependencies="215" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="261" dependencies="189 193 214 215 216 217 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="262" dependencies="217" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="263" dependencies="189 193 214 215 216 217 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="264" dependencies="214 215 216 217 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="265" dependencies="222" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="266" dependencies="191 193 221 222 223 224 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="267" dependencies="224" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="268" dependencies="191 193 221 222 223 224 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="269" dependencies="221 222 223 224 235 236 237 238" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="270" dependencies="231" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="271" dependencies="200 201 207 208 230 231 232 233 240 241 242 243 244 245" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="272" dependencies="233" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="273" dependencies="200 201 202 203 207 208 209 210 230 231 232 233 242 243" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="274" dependencies="231 233 241 243 245" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="275" dependencies="236" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="276" dependencies="214 215 221 222 235 236 237 238 240 241 242 243 244 245" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="277" dependencies="238" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="278" dependencies="214 215 216 217 221 222 223 224 235 236 237 238 242 243" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="279" dependencies="236 238 241 243 245" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="280" dependencies="241" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="281" dependencies="230 231 235 236 240 241 244 245" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="282" dependencies="243" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="283" dependencies="230 231 232 233 235 236 237 238 242 243" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="284" dependencies="245" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="285" dependencies="230 231 235 236 240 241 244 245" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="286" dependencies="231 233 236 238 241 243 245" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="200" dependencies="150" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="201" dependencies="151" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="202" dependencies="152" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="203" dependencies="153" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="204" dependencies="" dependenciesKind=""/>
    <InitialUnknown valueReference="205" dependencies="3 4 5 6 7 20 23 150 151 152 153 185 193" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="206" dependencies="21 22 150 185" dependenciesKind="dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="207" dependencies="154" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="208" dependencies="155" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="209" dependencies="156" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="210" dependencies="157" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="211" dependencies="" dependenciesKind=""/>
    <InitialUnknown valueReference="212" dependencies="33 34 35 36 37 50 53 154 155 156 157 187 193" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="213" dependencies="51 52 154 187" dependenciesKind="dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="214" dependencies="158" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="215" dependencies="159" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="216" dependencies="160" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="217" dependencies="161" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="218" dependencies="" dependenciesKind=""/>
    <InitialUnknown valueReference="219" dependencies="63 64 65 66 67 80 83 158 159 160 161 189 193" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="220" dependencies="81 82 158 189" dependenciesKind="dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="221" dependencies="162" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="222" dependencies="163" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="223" dependencies="164" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="224" dependencies="165" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="225" dependencies="" dependenciesKind=""/>
    <InitialUnknown valueReference="226" dependencies="93 94 95 96 97 110 113 162 163 164 165 191 193" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="227" dependencies="111 112 162 191" dependenciesKind="dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="230" dependencies="166" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="231" dependencies="167" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="232" dependencies="168" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="233" dependencies="169" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="234" dependencies="" dependenciesKind=""/>
    <InitialUnknown valueReference="235" dependencies="170" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="236" dependencies="171" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="237" dependencies="172" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="238" dependencies="173" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="239" dependencies="" dependenciesKind=""/>
    <InitialUnknown valueReference="240" dependencies="174" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="241" dependencies="175" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="242" dependencies="176" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="243" dependencies="177" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="244" dependencies="178" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="245" dependencies="179" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="246" dependencies="" dependenciesKind=""/>
    <InitialUnknown valueReference="247" dependencies="" dependenciesKind=""/>
    <InitialUnknown valueReference="250" dependencies="151" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="251" dependencies="0 3 4 5 6 7 9 15 16 17 18 19 20 21 22 23 122 150 151 152 153 166 167 168 169 185 193" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="252" dependencies="153" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="253" dependencies="1 2 3 4 5 6 7 8 10 11 12 13 14 20 23 150 151 152 153 168 169 185 193" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="254" dependencies="2 10 11 12 13 14 15 16 17 18 19 122 150 151 152 153 166 167 168 169" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="255" dependencies="155" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="256" dependencies="30 33 34 35 36 37 39 45 46 47 48 49 50 51 52 53 122 154 155 156 157 166 167 168 169 187 193" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="257" dependencies="157" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="258" dependencies="31 32 33 34 35 36 37 38 40 41 42 43 44 50 53 154 155 156 157 168 169 187 193" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="259" dependencies="32 40 41 42 43 44 45 46 47 48 49 122 154 155 156 157 166 167 168 169" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="260" dependencies="159" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="261" dependencies="60 63 64 65 66 67 69 75 76 77 78 79 80 81 82 83 127 158 159 160 161 170 171 172 173 189 193" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="262" dependencies="161" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="263" dependencies="61 62 63 64 65 66 67 68 70 71 72 73 74 80 83 158 159 160 161 172 173 189 193" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="264" dependencies="62 70 71 72 73 74 75 76 77 78 79 127 158 159 160 161 170 171 172 173" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="265" dependencies="163" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="266" dependencies="90 93 94 95 96 97 99 105 106 107 108 109 110 111 112 113 127 162 163 164 165 170 171 172 173 191 193" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="267" dependencies="165" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="268" dependencies="91 92 93 94 95 96 97 98 100 101 102 103 104 110 113 162 163 164 165 172 173 191 193" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="269" dependencies="92 100 101 102 103 104 105 106 107 108 109 127 162 163 164 165 170 171 172 173" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="270" dependencies="167" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="271" dependencies="9 15 16 17 18 19 39 45 46 47 48 49 120 122 133 134 135 136 150 151 154 155 166 167 168 169 174 175 176 177 178 179" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="272" dependencies="169" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="273" dependencies="2 8 9 10 11 12 13 14 15 16 17 18 19 32 38 39 40 41 42 43 44 45 46 47 48 49 121 122 137 138 141 150 151 152 153 154 155 156 157 166 167 168 169 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="274" dependencies="133 134 136 138 141 167 169 175 177 179" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="275" dependencies="171" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="276" dependencies="69 75 76 77 78 79 99 105 106 107 108 109 125 127 133 134 135 136 158 159 162 163 170 171 172 173 174 175 176 177 178 179" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="277" dependencies="173" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="278" dependencies="62 68 69 70 71 72 73 74 75 76 77 78 79 92 98 99 100 101 102 103 104 105 106 107 108 109 126 127 137 138 141 158 159 160 161 162 163 164 165 170 171 172 173 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="279" dependencies="133 134 136 138 141 171 173 175 177 179" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="280" dependencies="175" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="281" dependencies="130 134 135 136 166 167 170 171 174 175 178 179" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="282" dependencies="177" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="283" dependencies="132 133 135 136 137 138 141 166 167 168 169 170 171 172 173 176 177" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="284" dependencies="179" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="285" dependencies="130 131 134 135 136 139 140 141 142 166 167 170 171 174 175 178 179" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="286" dependencies="133 134 136 138 140 141 167 169 171 173 175 177 179" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="340" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18 30 31 32 33 34 35 36 37 38 39 40 41 42 43 45 46 47 48 60 61 62 63 64 65 66 67 68 69 70 71 72 73 75 76 77 78 90 91 92 93 94 95 96 97 98 99 100 101 102 103 105 106 107 108 120 121 122 125 126 127 130 131 132 133 134 135 136 137 138 139 140 141 142" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <EventIndicator valueReference="300" dependencies="200 230 232" dependenciesKind="dependent dependent dependent"/>
    <EventIndicator valueReference="301" dependencies="201 231 233" dependenciesKind="dependent dependent dependent"/>
    <EventIndicator valueReference="302" dependencies="202 232" dependenciesKind="dependent dependent"/>
    <EventIndicator valueReference="303" dependencies="203 233" dependenciesKind="dependent dependent"/>
    <EventIndicator valueReference="304" dependencies="200" dependenciesKind="dependent"/>
    <EventIndicator valueReference="305" dependencies="193 200 201 202 203" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <EventIndicator valueReference="306" dependencies="207 230 232" dependenciesKind="dependent dependent dependent"/>
    <EventIndicator valueReference="307" dependencies="208 231 233" dependenciesKind="dependent dependent dependent"/>
    <EventIndicator valueReference="308" dependencies="209 232" dependenciesKind="dependent dependent"/>
    <EventIndicator valueReference="309" dependencies="210 233" dependenciesKind="dependent dependent"/>
    <EventIndicator valueReference="310" dependencies="207" dependenciesKind="dependent"/>
    <EventIndicator valueReference="311" dependencies="193 207 208 209 210" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <EventIndicator valueReference="312" dependencies="214 235 237" dependenciesKind="dependent dependent dependent"/>
    <EventIndicator valueReference="313" dependencies="215 236 238" dependenciesKind="dependent dependent dependent"/>
    <EventIndicator valueReference="314" dependencies="216 237" dependenciesKind="dependent dependent"/>
    <EventIndicator valueReference="315" dependencies="217 238" dependenciesKind="dependent dependent"/>
    <EventIndicator valueReference="316" dependencies="214" dependenciesKind="dependent"/>
    <EventIndicator valueReference="317" dependencies="193 214 215 216 217" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <EventIndicator valueReference="318" dependencies="221 235 237" dependenciesKind="dependent dependent dependent"/>
    <EventIndicator valueReference="319" dependencies="222 236 238" dependenciesKind="dependent dependent dependent"/>
    <EventIndicator valueReference="320" dependencies="223 237" dependenciesKind="dependent dependent"/>
    <EventIndicator valueReference="321" dependencies="224 238" dependenciesKind="dependent dependent"/>
    <EventIndicator valueReference="322" dependencies="221" dependenciesKind="dependent"/>
    <EventIndicator valueReference="323" dependencies="193 221 222 223 224" dependenciesKind="dependent dependent dependent dependent dependent"/>
  </ModelStructure>
</fmiModelDescription>
