<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="BogieHunting" instantiationToken="{3202b74f-49c2-f5d0-6ba5-707a3864cbc7}" description="Bogie of two wheelsets (the paper&apos;s, with their dampers and contact options) on a frame with secondary suspension, as one unit: the reference for co-simulations of the wheelset and frame FMUs" version="0.1.0" generationTool="wheelset_hunting 0.1.0" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="BogieHunting" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" needsCompletedIntegratorStep="false"/>
  <CoSimulation modelIdentifier="BogieHunting" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="1" hasEventMode="false"/>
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
    <Float64 name="front.m0" valueReference="0" description="Wheelset mass" causality="parameter" variability="fixed" unit="kg" min="1.0" max="1e18" start="1500.0"/>
    <Float64 name="front.I0z" valueReference="1" description="Central yaw moment of inertia of the wheelset" causality="parameter" variability="fixed" unit="kg.m2" min="1.0" max="1e18" start="874.0"/>
    <Float64 name="front.b" valueReference="2" description="Lateral semi-spacing of the longitudinal springs and dampers, their yaw arm" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="0.01" max="100.0" start="1.0"/>
    <Float64 name="front.e" valueReference="3" description="Half the lateral distance between the wheel-rail contact points" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="0.01" max="100.0" start="0.75"/>
    <Float64 name="front.r" valueReference="4" description="Nominal rolling radius" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="0.01" max="100.0" start="0.46"/>
    <Float64 name="front.lambda" valueReference="5" description="Equivalent conicity of the wheel treads" causality="parameter" variability="fixed" min="0.0" max="1.0" start="0.13"/>
    <Float64 name="front.Q" valueReference="6" description="Axle load (the paper prints 75,000 kN; it is 75 kN)" causality="parameter" variability="fixed" unit="N" displayUnit="kN" min="1000.0" max="10000000.0" start="75000.0"/>
    <Float64 name="front.chi" valueReference="7" description="Creep (pseudo-sliding) coefficient, equal lateral and longitudinal, eq. (1); the paper covers 50 to 400; tunable during the run (wet or dry rail)" causality="parameter" variability="tunable" min="0.0" max="10000.0" start="100.0"/>
    <Float64 name="front.kx" valueReference="8" description="Longitudinal stiffness of each elastic joint" causality="parameter" variability="fixed" unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="900000.0"/>
    <Float64 name="front.ky" valueReference="9" description="Lateral stiffness of each elastic joint" causality="parameter" variability="fixed" unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="543000.0"/>
    <Float64 name="front.damper_x.c" valueReference="10" description="Linear viscous coefficient c of each longitudinal damper, eq. (4)" causality="parameter" variability="fixed" unit="N.s/m" min="0.0" max="1e18" start="500.0"/>
    <Float64 name="front.damper_x.a" valueReference="11" description="Coefficient a of the nonlinear term of each longitudinal damper, eq. (4), in N*(s/m)^beta/m^alpha" causality="parameter" variability="fixed" min="0.0" max="1e18" start="600000000.0"/>
    <Float64 name="front.damper_x.alpha" valueReference="12" description="Stroke exponent alpha of each longitudinal damper, eq. (4)" causality="parameter" variability="fixed" min="0.0" max="4.0" start="1.1"/>
    <Float64 name="front.damper_x.beta" valueReference="13" description="Stroke-rate exponent beta of each longitudinal damper, eq. (4)" causality="parameter" variability="fixed" min="0.0" max="4.0" start="2.0"/>
    <Float64 name="front.damper_x.eps" valueReference="14" description="Asymmetry eps of each longitudinal damper, eq. (4): the nonlinear force is scaled by 1+eps on strokes away from centre, 1-eps towards it" causality="parameter" variability="fixed" min="-1.0" max="1.0" start="1.0"/>
    <Float64 name="front.damper_y.c" valueReference="15" description="Linear viscous coefficient c of each lateral damper, eq. (4)" causality="parameter" variability="fixed" unit="N.s/m" min="0.0" max="1e18" start="500.0"/>
    <Float64 name="front.damper_y.a" valueReference="16" description="Coefficient a of the nonlinear term of each lateral damper, eq. (4), in N*(s/m)^beta/m^alpha" causality="parameter" variability="fixed" min="0.0" max="1e18" start="600000000.0"/>
    <Float64 name="front.damper_y.alpha" valueReference="17" description="Stroke exponent alpha of each lateral damper, eq. (4)" causality="parameter" variability="fixed" min="0.0" max="4.0" start="1.1"/>
    <Float64 name="front.damper_y.beta" valueReference="18" description="Stroke-rate exponent beta of each lateral damper, eq. (4)" causality="parameter" variability="fixed" min="0.0" max="4.0" start="2.0"/>
    <Float64 name="front.damper_y.eps" valueReference="19" description="Asymmetry eps of each lateral damper, eq. (4): the nonlinear force is scaled by 1+eps on strokes away from centre, 1-eps towards it" causality="parameter" variability="fixed" min="-1.0" max="1.0" start="1.0"/>
    <Float64 name="front.mu" valueReference="20" description="Friction coefficient of the saturated creep law" causality="parameter" variability="fixed" min="0.01" max="2.0" start="0.3"/>
    <Float64 name="front.flange_stiffness" valueReference="21" description="Lateral stiffness k0 of the flange contact; 0: no flange (the paper); the classic single-wheelset value is 1.823e7 N/m" causality="parameter" variability="fixed" unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="0.0"/>
    <Float64 name="front.flange_clearance" valueReference="22" description="Lateral clearance delta before the flange touches" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="0.0" max="0.1" start="0.0091"/>
    <Int32 name="front.creep_law" valueReference="23" description="Creep law: 0 = linear, eq. (1) (the paper); 1 = saturated, Johnson-Vermeulen on each wheel with normal load Q/2: T = chi*Q*xi*phi(u)/u, u = chi*Q*|xi|/(mu*Q/2), phi = u - u^2/3 + u^3/27 below u = 3 and 1 above" causality="parameter" variability="fixed" min="0" max="1" start="0"/>
    <Float64 name="rear.m0" valueReference="30" description="Wheelset mass" causality="parameter" variability="fixed" unit="kg" min="1.0" max="1e18" start="1500.0"/>
    <Float64 name="rear.I0z" valueReference="31" description="Central yaw moment of inertia of the wheelset" causality="parameter" variability="fixed" unit="kg.m2" min="1.0" max="1e18" start="874.0"/>
    <Float64 name="rear.b" valueReference="32" description="Lateral semi-spacing of the longitudinal springs and dampers, their yaw arm" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="0.01" max="100.0" start="1.0"/>
    <Float64 name="rear.e" valueReference="33" description="Half the lateral distance between the wheel-rail contact points" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="0.01" max="100.0" start="0.75"/>
    <Float64 name="rear.r" valueReference="34" description="Nominal rolling radius" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="0.01" max="100.0" start="0.46"/>
    <Float64 name="rear.lambda" valueReference="35" description="Equivalent conicity of the wheel treads" causality="parameter" variability="fixed" min="0.0" max="1.0" start="0.13"/>
    <Float64 name="rear.Q" valueReference="36" description="Axle load (the paper prints 75,000 kN; it is 75 kN)" causality="parameter" variability="fixed" unit="N" displayUnit="kN" min="1000.0" max="10000000.0" start="75000.0"/>
    <Float64 name="rear.chi" valueReference="37" description="Creep (pseudo-sliding) coefficient, equal lateral and longitudinal, eq. (1); the paper covers 50 to 400; tunable during the run (wet or dry rail)" causality="parameter" variability="tunable" min="0.0" max="10000.0" start="100.0"/>
    <Float64 name="rear.kx" valueReference="38" description="Longitudinal stiffness of each elastic joint" causality="parameter" variability="fixed" unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="900000.0"/>
    <Float64 name="rear.ky" valueReference="39" description="Lateral stiffness of each elastic joint" causality="parameter" variability="fixed" unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="543000.0"/>
    <Float64 name="rear.damper_x.c" valueReference="40" description="Linear viscous coefficient c of each longitudinal damper, eq. (4)" causality="parameter" variability="fixed" unit="N.s/m" min="0.0" max="1e18" start="500.0"/>
    <Float64 name="rear.damper_x.a" valueReference="41" description="Coefficient a of the nonlinear term of each longitudinal damper, eq. (4), in N*(s/m)^beta/m^alpha" causality="parameter" variability="fixed" min="0.0" max="1e18" start="600000000.0"/>
    <Float64 name="rear.damper_x.alpha" valueReference="42" description="Stroke exponent alpha of each longitudinal damper, eq. (4)" causality="parameter" variability="fixed" min="0.0" max="4.0" start="1.1"/>
    <Float64 name="rear.damper_x.beta" valueReference="43" description="Stroke-rate exponent beta of each longitudinal damper, eq. (4)" causality="parameter" variability="fixed" min="0.0" max="4.0" start="2.0"/>
    <Float64 name="rear.damper_x.eps" valueReference="44" description="Asymmetry eps of each longitudinal damper, eq. (4): the nonlinear force is scaled by 1+eps on strokes away from centre, 1-eps towards it" causality="parameter" variability="fixed" min="-1.0" max="1.0" start="1.0"/>
    <Float64 name="rear.damper_y.c" valueReference="45" description="Linear viscous coefficient c of each lateral damper, eq. (4)" causality="parameter" variability="fixed" unit="N.s/m" min="0.0" max="1e18" start="500.0"/>
    <Float64 name="rear.damper_y.a" valueReference="46" description="Coefficient a of the nonlinear term of each lateral damper, eq. (4), in N*(s/m)^beta/m^alpha" causality="parameter" variability="fixed" min="0.0" max="1e18" start="600000000.0"/>
    <Float64 name="rear.damper_y.alpha" valueReference="47" description="Stroke exponent alpha of each lateral damper, eq. (4)" causality="parameter" variability="fixed" min="0.0" max="4.0" start="1.1"/>
    <Float64 name="rear.damper_y.beta" valueReference="48" description="Stroke-rate exponent beta of each lateral damper, eq. (4)" causality="parameter" variability="fixed" min="0.0" max="4.0" start="2.0"/>
    <Float64 name="rear.damper_y.eps" valueReference="49" description="Asymmetry eps of each lateral damper, eq. (4): the nonlinear force is scaled by 1+eps on strokes away from centre, 1-eps towards it" causality="parameter" variability="fixed" min="-1.0" max="1.0" start="1.0"/>
    <Float64 name="rear.mu" valueReference="50" description="Friction coefficient of the saturated creep law" causality="parameter" variability="fixed" min="0.01" max="2.0" start="0.3"/>
    <Float64 name="rear.flange_stiffness" valueReference="51" description="Lateral stiffness k0 of the flange contact; 0: no flange (the paper); the classic single-wheelset value is 1.823e7 N/m" causality="parameter" variability="fixed" unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="0.0"/>
    <Float64 name="rear.flange_clearance" valueReference="52" description="Lateral clearance delta before the flange touches" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="0.0" max="0.1" start="0.0091"/>
    <Int32 name="rear.creep_law" valueReference="53" description="Creep law: 0 = linear, eq. (1) (the paper); 1 = saturated, Johnson-Vermeulen on each wheel with normal load Q/2: T = chi*Q*xi*phi(u)/u, u = chi*Q*|xi|/(mu*Q/2), phi = u - u^2/3 + u^3/27 below u = 3 and 1 above" causality="parameter" variability="fixed" min="0" max="1" start="0"/>
    <Float64 name="frame.mass" valueReference="60" description="Frame mass m_f" causality="parameter" variability="fixed" unit="kg" min="1.0" max="1e18" start="2600.0"/>
    <Float64 name="frame.yaw_inertia" valueReference="61" description="Yaw moment of inertia I_fz of the frame" causality="parameter" variability="fixed" unit="kg.m2" min="1.0" max="1e18" start="1400.0"/>
    <Float64 name="frame.a" valueReference="62" description="Semi-wheelbase: the front wheelset sits at +a, the rear one at -a" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="0.01" max="100.0" start="1.25"/>
    <Float64 name="frame.ky2" valueReference="63" description="Lateral stiffness of each of the two secondary springs" causality="parameter" variability="fixed" unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="150000.0"/>
    <Float64 name="frame.cy2" valueReference="64" description="Lateral coefficient of each of the two secondary dampers" causality="parameter" variability="tunable" unit="N.s/m" min="0.0" max="1e18" start="20000.0"/>
    <Float64 name="frame.kx2" valueReference="65" description="Longitudinal stiffness of each of the two secondary springs, at +/-b2: yaw stiffness 2*b2^2*kx2" causality="parameter" variability="fixed" unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="150000.0"/>
    <Float64 name="frame.cx2" valueReference="66" description="Longitudinal coefficient of each of the two secondary (yaw) dampers, at +/-b2" causality="parameter" variability="tunable" unit="N.s/m" min="0.0" max="1e18" start="0.0"/>
    <Float64 name="frame.b2" valueReference="67" description="Lateral semi-spacing of the secondary springs and dampers" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="0.01" max="100.0" start="1.0"/>
    <Float64 name="front.y0" valueReference="70" description="Start value of the lateral displacement y" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="-1.0" max="1.0" start="0.005"/>
    <Float64 name="front.yd0" valueReference="71" description="Start value of the lateral velocity yd" causality="parameter" variability="fixed" unit="m/s" displayUnit="mm/s" min="-50.0" max="50.0" start="0.0"/>
    <Float64 name="front.psi0" valueReference="72" description="Start value of the yaw angle psi" causality="parameter" variability="fixed" unit="rad" displayUnit="mrad" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="front.psid0" valueReference="73" description="Start value of the yaw rate psid" causality="parameter" variability="fixed" unit="rad/s" displayUnit="mrad/s" min="-50.0" max="50.0" start="0.0"/>
    <Float64 name="rear.y0" valueReference="74" description="Start value of the lateral displacement y" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="rear.yd0" valueReference="75" description="Start value of the lateral velocity yd" causality="parameter" variability="fixed" unit="m/s" displayUnit="mm/s" min="-50.0" max="50.0" start="0.0"/>
    <Float64 name="rear.psi0" valueReference="76" description="Start value of the yaw angle psi" causality="parameter" variability="fixed" unit="rad" displayUnit="mrad" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="rear.psid0" valueReference="77" description="Start value of the yaw rate psid" causality="parameter" variability="fixed" unit="rad/s" displayUnit="mrad/s" min="-50.0" max="50.0" start="0.0"/>
    <Float64 name="frame.y0" valueReference="78" description="Start value of the lateral displacement y" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="frame.yd0" valueReference="79" description="Start value of the lateral velocity yd" causality="parameter" variability="fixed" unit="m/s" displayUnit="mm/s" min="-50.0" max="50.0" start="0.0"/>
    <Float64 name="frame.psi0" valueReference="80" description="Start value of the yaw angle psi" causality="parameter" variability="fixed" unit="rad" displayUnit="mrad" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="frame.psid0" valueReference="81" description="Start value of the yaw rate psid" causality="parameter" variability="fixed" unit="rad/s" displayUnit="mrad/s" min="-50.0" max="50.0" start="0.0"/>
    <Float64 name="front.track_y" valueReference="85" description="Lateral alignment of the track under the front wheelset" causality="input" variability="continuous" unit="m" displayUnit="mm" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="front.track_yd" valueReference="86" description="Time rate of front.track_y" causality="input" variability="continuous" unit="m/s" displayUnit="mm/s" min="-50.0" max="50.0" start="0.0"/>
    <Float64 name="rear.track_y" valueReference="87" description="Lateral alignment of the track under the rear wheelset (the front one&apos;s 2a/v earlier on one alignment)" causality="input" variability="continuous" unit="m" displayUnit="mm" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="rear.track_yd" valueReference="88" description="Time rate of rear.track_y" causality="input" variability="continuous" unit="m/s" displayUnit="mm/s" min="-50.0" max="50.0" start="0.0"/>
    <Float64 name="v" valueReference="89" description="Forward speed of the bogie" causality="input" variability="continuous" unit="m/s" displayUnit="km/h" min="1.0" max="300.0" start="30.0"/>
    <Float64 name="front.y" valueReference="100" description="Lateral displacement of the front wheelset" causality="output" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="front.yd" valueReference="101" description="Lateral velocity of the front wheelset" causality="output" variability="continuous" unit="m/s" displayUnit="mm/s"/>
    <Float64 name="front.psi" valueReference="102" description="Yaw angle of the front wheelset" causality="output" variability="continuous" unit="rad" displayUnit="mrad"/>
    <Float64 name="front.psid" valueReference="103" description="Yaw rate of the front wheelset" causality="output" variability="continuous" unit="rad/s" displayUnit="mrad/s"/>
    <Float64 name="front.E_diss" valueReference="104" description="Energy dissipated by the front wheelset&apos;s dampers" causality="output" variability="continuous" unit="J"/>
    <Float64 name="front.Y" valueReference="105" description="Lateral wheel-rail force of the front wheelset, 2*Ty" causality="output" variability="continuous" unit="N" displayUnit="kN"/>
    <Float64 name="front.flange_force" valueReference="106" description="Flange force on the front wheelset" causality="output" variability="continuous" unit="N" displayUnit="kN"/>
    <Float64 name="rear.y" valueReference="107" description="Lateral displacement of the rear wheelset" causality="output" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="rear.yd" valueReference="108" description="Lateral velocity of the rear wheelset" causality="output" variability="continuous" unit="m/s" displayUnit="mm/s"/>
    <Float64 name="rear.psi" valueReference="109" description="Yaw angle of the rear wheelset" causality="output" variability="continuous" unit="rad" displayUnit="mrad"/>
    <Float64 name="rear.psid" valueReference="110" description="Yaw rate of the rear wheelset" causality="output" variability="continuous" unit="rad/s" displayUnit="mrad/s"/>
    <Float64 name="rear.E_diss" valueReference="111" description="Energy dissipated by the rear wheelset&apos;s dampers" causality="output" variability="continuous" unit="J"/>
    <Float64 name="rear.Y" valueReference="112" description="Lateral wheel-rail force of the rear wheelset, 2*Ty" causality="output" variability="continuous" unit="N" displayUnit="kN"/>
    <Float64 name="rear.flange_force" valueReference="113" description="Flange force on the rear wheelset" causality="output" variability="continuous" unit="N" displayUnit="kN"/>
    <Float64 name="frame.y" valueReference="114" description="Lateral displacement of the frame centre" causality="output" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="frame.yd" valueReference="115" description="Lateral velocity of the frame centre" causality="output" variability="continuous" unit="m/s" displayUnit="mm/s"/>
    <Float64 name="frame.psi" valueReference="116" description="Yaw angle of the frame" causality="output" variability="continuous" unit="rad" displayUnit="mrad"/>
    <Float64 name="frame.psid" valueReference="117" description="Yaw rate of the frame" causality="output" variability="continuous" unit="rad/s" displayUnit="mrad/s"/>
    <Float64 name="frame.E_diss" valueReference="118" description="Energy dissipated in the secondary dampers" causality="output" variability="continuous" unit="J"/>
    <Float64 name="der(front.y)" valueReference="140" description="Time derivative of front.y" causality="local" variability="continuous" unit="m/s" displayUnit="mm/s" derivative="100"/>
    <Float64 name="der(front.yd)" valueReference="141" description="Time derivative of front.yd, eq. (3)" causality="local" variability="continuous" unit="m/s2" derivative="101"/>
    <Float64 name="der(front.psi)" valueReference="142" description="Time derivative of front.psi" causality="local" variability="continuous" unit="rad/s" displayUnit="mrad/s" derivative="102"/>
    <Float64 name="der(front.psid)" valueReference="143" description="Time derivative of front.psid, eq. (3)" causality="local" variability="continuous" unit="rad/s2" derivative="103"/>
    <Float64 name="der(front.E_diss)" valueReference="144" description="Power dissipated by the front wheelset&apos;s dampers" causality="local" variability="continuous" unit="W" derivative="104"/>
    <Float64 name="der(rear.y)" valueReference="145" description="Time derivative of rear.y" causality="local" variability="continuous" unit="m/s" displayUnit="mm/s" derivative="107"/>
    <Float64 name="der(rear.yd)" valueReference="146" description="Time derivative of rear.yd, eq. (3)" causality="local" variability="continuous" unit="m/s2" derivative="108"/>
    <Float64 name="der(rear.psi)" valueReference="147" description="Time derivative of rear.psi" causality="local" variability="continuous" unit="rad/s" displayUnit="mrad/s" derivative="109"/>
    <Float64 name="der(rear.psid)" valueReference="148" description="Time derivative of rear.psid, eq. (3)" causality="local" variability="continuous" unit="rad/s2" derivative="110"/>
    <Float64 name="der(rear.E_diss)" valueReference="149" description="Power dissipated by the rear wheelset&apos;s dampers" causality="local" variability="continuous" unit="W" derivative="111"/>
    <Float64 name="der(frame.y)" valueReference="150" description="Time derivative of frame.y" causality="local" variability="continuous" unit="m/s" displayUnit="mm/s" derivative="114"/>
    <Float64 name="der(frame.yd)" valueReference="151" description="Lateral acceleration of the frame" causality="local" variability="continuous" unit="m/s2" derivative="115"/>
    <Float64 name="der(frame.psi)" valueReference="152" description="Time derivative of frame.psi" causality="local" variability="continuous" unit="rad/s" displayUnit="mrad/s" derivative="116"/>
    <Float64 name="der(frame.psid)" valueReference="153" description="Yaw acceleration of the frame" causality="local" variability="continuous" unit="rad/s2" derivative="117"/>
    <Float64 name="der(frame.E_diss)" valueReference="154" description="Power dissipated in the secondary dampers" causality="local" variability="continuous" unit="W" derivative="118"/>
    <Float64 name="switching.front.damper_y_stroke" valueReference="170" description="Event indicator 0 of the front wheelset (as the wheelset FMU&apos;s switching.damper_y_stroke)" causality="local" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="switching.front.damper_y_rate" valueReference="171" description="Event indicator 1 of the front wheelset (as the wheelset FMU&apos;s switching.damper_y_rate)" causality="local" variability="continuous" unit="m/s" displayUnit="mm/s"/>
    <Float64 name="switching.front.damper_x_stroke" valueReference="172" description="Event indicator 2 of the front wheelset (as the wheelset FMU&apos;s switching.damper_x_stroke)" causality="local" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="switching.front.damper_x_rate" valueReference="173" description="Event indicator 3 of the front wheelset (as the wheelset FMU&apos;s switching.damper_x_rate)" causality="local" variability="continuous" unit="m/s" displayUnit="mm/s"/>
    <Float64 name="switching.front.flange" valueReference="174" description="Event indicator 4 of the front wheelset (as the wheelset FMU&apos;s switching.flange)" causality="local" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="switching.front.saturation" valueReference="175" description="Event indicator 5 of the front wheelset (as the wheelset FMU&apos;s switching.saturation)" causality="local" variability="continuous"/>
    <Float64 name="switching.rear.damper_y_stroke" valueReference="176" description="Event indicator 0 of the rear wheelset (as the wheelset FMU&apos;s switching.damper_y_stroke)" causality="local" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="switching.rear.damper_y_rate" valueReference="177" description="Event indicator 1 of the rear wheelset (as the wheelset FMU&apos;s switching.damper_y_rate)" causality="local" variability="continuous" unit="m/s" displayUnit="mm/s"/>
    <Float64 name="switching.rear.damper_x_stroke" valueReference="178" description="Event indicator 2 of the rear wheelset (as the wheelset FMU&apos;s switching.damper_x_stroke)" causality="local" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="switching.rear.damper_x_rate" valueReference="179" description="Event indicator 3 of the rear wheelset (as the wheelset FMU&apos;s switching.damper_x_rate)" causality="local" variability="continuous" unit="m/s" displayUnit="mm/s"/>
    <Float64 name="switching.rear.flange" valueReference="180" description="Event indicator 4 of the rear wheelset (as the wheelset FMU&apos;s switching.flange)" causality="local" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="switching.rear.saturation" valueReference="181" description="Event indicator 5 of the rear wheelset (as the wheelset FMU&apos;s switching.saturation)" causality="local" variability="continuous"/>
    <Float64 name="front.Y_rate" valueReference="190" description="Time derivative of front.Y with the inputs held (as the wheelset FMU&apos;s Y_rate)" causality="local" variability="continuous" unit="N/s" displayUnit="kN/s"/>
    <Float64 name="rear.Y_rate" valueReference="191" description="Time derivative of rear.Y with the inputs held (as the wheelset FMU&apos;s Y_rate)" causality="local" variability="continuous" unit="N/s" displayUnit="kN/s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="100" dependencies="100" dependenciesKind="dependent"/>
    <Output valueReference="101" dependencies="101" dependenciesKind="dependent"/>
    <Output valueReference="102" dependencies="102" dependenciesKind="dependent"/>
    <Output valueReference="103" dependencies="103" dependenciesKind="dependent"/>
    <Output valueReference="104" dependencies="104" dependenciesKind="dependent"/>
    <Output valueReference="105" dependencies="85 89 100 101 102 103" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="106" dependencies="85 100" dependenciesKind="dependent dependent"/>
    <Output valueReference="107" dependencies="107" dependenciesKind="dependent"/>
    <Output valueReference="108" dependencies="108" dependenciesKind="dependent"/>
    <Output valueReference="109" dependencies="109" dependenciesKind="dependent"/>
    <Output valueReference="110" dependencies="110" dependenciesKind="dependent"/>
    <Output valueReference="111" dependencies="111" dependenciesKind="dependent"/>
    <Output valueReference="112" dependencies="87 89 107 108 109 110" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="113" dependencies="87 107" dependenciesKind="dependent dependent"/>
    <Output valueReference="114" dependencies="114" dependenciesKind="dependent"/>
    <Output valueReference="115" dependencies="115" dependenciesKind="dependent"/>
    <Output valueReference="116" dependencies="116" dependenciesKind="dependent"/>
    <Output valueReference="117" dependencies="117" dependenciesKind="dependent"/>
    <Output valueReference="118" dependencies="118" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="140" dependencies="101" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="141" dependencies="85 89 100 101 102 103 114 115 116 117" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="142" dependencies="103" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="143" dependencies="85 89 100 101 102 103 116 117" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="144" dependencies="100 101 102 103 114 115 116 117" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="145" dependencies="108" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="146" dependencies="87 89 107 108 109 110 114 115 116 117" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="147" dependencies="110" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="148" dependencies="87 89 107 108 109 110 116 117" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="149" dependencies="107 108 109 110 114 115 116 117" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="150" dependencies="115" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="151" dependencies="100 101 107 108 114 115 116 117" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="152" dependencies="117" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="153" dependencies="100 101 102 103 107 108 109 110 114 115 116 117" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="154" dependencies="115 117" dependenciesKind="dependent dependent"/>
    <InitialUnknown valueReference="100" dependencies="70" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="101" dependencies="71" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="102" dependencies="72" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="103" dependencies="73" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="104" dependencies="" dependenciesKind=""/>
    <InitialUnknown valueReference="105" dependencies="3 4 5 6 7 20 23 70 71 72 73 85 89" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="106" dependencies="21 22 70 85" dependenciesKind="dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="107" dependencies="74" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="108" dependencies="75" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="109" dependencies="76" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="110" dependencies="77" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="111" dependencies="" dependenciesKind=""/>
    <InitialUnknown valueReference="112" dependencies="33 34 35 36 37 50 53 74 75 76 77 87 89" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="113" dependencies="51 52 74 87" dependenciesKind="dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="114" dependencies="78" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="115" dependencies="79" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="116" dependencies="80" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="117" dependencies="81" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="118" dependencies="" dependenciesKind=""/>
    <InitialUnknown valueReference="140" dependencies="71" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="141" dependencies="0 3 4 5 6 7 9 15 16 17 18 19 20 21 22 23 62 70 71 72 73 78 79 80 81 85 89" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="142" dependencies="73" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="143" dependencies="1 2 3 4 5 6 7 8 10 11 12 13 14 20 23 70 71 72 73 80 81 85 89" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="144" dependencies="2 10 11 12 13 14 15 16 17 18 19 62 70 71 72 73 78 79 80 81" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="145" dependencies="75" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="146" dependencies="30 33 34 35 36 37 39 45 46 47 48 49 50 51 52 53 62 74 75 76 77 78 79 80 81 87 89" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="147" dependencies="77" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="148" dependencies="31 32 33 34 35 36 37 38 40 41 42 43 44 50 53 74 75 76 77 80 81 87 89" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="149" dependencies="32 40 41 42 43 44 45 46 47 48 49 62 74 75 76 77 78 79 80 81" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="150" dependencies="79" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="151" dependencies="9 15 16 17 18 19 39 45 46 47 48 49 60 62 63 64 70 71 74 75 78 79 80 81" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="152" dependencies="81" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="153" dependencies="2 8 9 10 11 12 13 14 15 16 17 18 19 32 38 39 40 41 42 43 44 45 46 47 48 49 61 62 65 66 67 70 71 72 73 74 75 76 77 78 79 80 81" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="154" dependencies="64 66 67 79 81" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <EventIndicator valueReference="170" dependencies="100 114 116" dependenciesKind="dependent dependent dependent"/>
    <EventIndicator valueReference="171" dependencies="101 115 117" dependenciesKind="dependent dependent dependent"/>
    <EventIndicator valueReference="172" dependencies="102 116" dependenciesKind="dependent dependent"/>
    <EventIndicator valueReference="173" dependencies="103 117" dependenciesKind="dependent dependent"/>
    <EventIndicator valueReference="174" dependencies="100" dependenciesKind="dependent"/>
    <EventIndicator valueReference="175" dependencies="89 100 101 102 103" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <EventIndicator valueReference="176" dependencies="107 114 116" dependenciesKind="dependent dependent dependent"/>
    <EventIndicator valueReference="177" dependencies="108 115 117" dependenciesKind="dependent dependent dependent"/>
    <EventIndicator valueReference="178" dependencies="109 116" dependenciesKind="dependent dependent"/>
    <EventIndicator valueReference="179" dependencies="110 117" dependenciesKind="dependent dependent"/>
    <EventIndicator valueReference="180" dependencies="107" dependenciesKind="dependent"/>
    <EventIndicator valueReference="181" dependencies="89 107 108 109 110" dependenciesKind="dependent dependent dependent dependent dependent"/>
  </ModelStructure>
</fmiModelDescription>
