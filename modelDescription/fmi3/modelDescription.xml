<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="WheelsetHunting" instantiationToken="{91275f19-4731-ee3f-0577-6ac3261d39ae}" description="Railway wheelset with elastic joints and linear or nonlinear (displacement-dependent) anti-hunting dampers; linear creep forces (the paper), or saturated creep and flange contact as options" version="0.1.0" generationTool="wheelset_hunting 0.1.0" variableNamingConvention="structured">
  <ModelExchange modelIdentifier="WheelsetHunting" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" needsCompletedIntegratorStep="false"/>
  <CoSimulation modelIdentifier="WheelsetHunting" needsExecutionTool="false" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" providesDirectionalDerivatives="true" providesAdjointDerivatives="true" canHandleVariableCommunicationStepSize="true" maxOutputDerivativeOrder="1" hasEventMode="false"/>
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
    <Float64 name="m0" valueReference="0" description="Wheelset mass" causality="parameter" variability="fixed" unit="kg" min="1.0" max="1e18" start="1500.0"/>
    <Float64 name="I0z" valueReference="1" description="Central yaw moment of inertia of the wheelset" causality="parameter" variability="fixed" unit="kg.m2" min="1.0" max="1e18" start="874.0"/>
    <Float64 name="b" valueReference="2" description="Lateral semi-spacing of the longitudinal springs and dampers, their yaw arm" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="0.01" max="100.0" start="1.0"/>
    <Float64 name="e" valueReference="3" description="Half the lateral distance between the wheel-rail contact points" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="0.01" max="100.0" start="0.75"/>
    <Float64 name="r" valueReference="4" description="Nominal rolling radius" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="0.01" max="100.0" start="0.46"/>
    <Float64 name="lambda" valueReference="5" description="Equivalent conicity of the wheel treads" causality="parameter" variability="fixed" min="0.0" max="1.0" start="0.13"/>
    <Float64 name="Q" valueReference="6" description="Axle load (the paper prints 75,000 kN; it is 75 kN)" causality="parameter" variability="fixed" unit="N" displayUnit="kN" min="1000.0" max="10000000.0" start="75000.0"/>
    <Float64 name="chi" valueReference="7" description="Creep (pseudo-sliding) coefficient, equal lateral and longitudinal, eq. (1); the paper covers 50 to 400; tunable during the run (wet or dry rail)" causality="parameter" variability="tunable" min="0.0" max="10000.0" start="100.0"/>
    <Float64 name="kx" valueReference="8" description="Longitudinal stiffness of each elastic joint" causality="parameter" variability="fixed" unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="900000.0"/>
    <Float64 name="ky" valueReference="9" description="Lateral stiffness of each elastic joint" causality="parameter" variability="fixed" unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="543000.0"/>
    <Float64 name="damper_x.c" valueReference="10" description="Linear viscous coefficient c of each longitudinal damper, eq. (4)" causality="parameter" variability="fixed" unit="N.s/m" min="0.0" max="1e18" start="500.0"/>
    <Float64 name="damper_x.a" valueReference="11" description="Coefficient a of the nonlinear term of each longitudinal damper, eq. (4), in N*(s/m)^beta/m^alpha" causality="parameter" variability="fixed" min="0.0" max="1e18" start="600000000.0"/>
    <Float64 name="damper_x.alpha" valueReference="12" description="Stroke exponent alpha of each longitudinal damper, eq. (4)" causality="parameter" variability="fixed" min="0.0" max="4.0" start="1.1"/>
    <Float64 name="damper_x.beta" valueReference="13" description="Stroke-rate exponent beta of each longitudinal damper, eq. (4)" causality="parameter" variability="fixed" min="0.0" max="4.0" start="2.0"/>
    <Float64 name="damper_x.eps" valueReference="14" description="Asymmetry eps of each longitudinal damper, eq. (4): the nonlinear force is scaled by 1+eps on strokes away from centre, 1-eps towards it" causality="parameter" variability="fixed" min="-1.0" max="1.0" start="1.0"/>
    <Float64 name="damper_y.c" valueReference="15" description="Linear viscous coefficient c of each lateral damper, eq. (4)" causality="parameter" variability="fixed" unit="N.s/m" min="0.0" max="1e18" start="500.0"/>
    <Float64 name="damper_y.a" valueReference="16" description="Coefficient a of the nonlinear term of each lateral damper, eq. (4), in N*(s/m)^beta/m^alpha" causality="parameter" variability="fixed" min="0.0" max="1e18" start="600000000.0"/>
    <Float64 name="damper_y.alpha" valueReference="17" description="Stroke exponent alpha of each lateral damper, eq. (4)" causality="parameter" variability="fixed" min="0.0" max="4.0" start="1.1"/>
    <Float64 name="damper_y.beta" valueReference="18" description="Stroke-rate exponent beta of each lateral damper, eq. (4)" causality="parameter" variability="fixed" min="0.0" max="4.0" start="2.0"/>
    <Float64 name="damper_y.eps" valueReference="19" description="Asymmetry eps of each lateral damper, eq. (4): the nonlinear force is scaled by 1+eps on strokes away from centre, 1-eps towards it" causality="parameter" variability="fixed" min="-1.0" max="1.0" start="1.0"/>
    <Float64 name="y0" valueReference="20" description="Start value of the lateral displacement y" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="-1.0" max="1.0" start="0.005"/>
    <Float64 name="yd0" valueReference="21" description="Start value of the lateral velocity yd" causality="parameter" variability="fixed" unit="m/s" displayUnit="mm/s" min="-50.0" max="50.0" start="0.0"/>
    <Float64 name="psi0" valueReference="22" description="Start value of the yaw angle psi" causality="parameter" variability="fixed" unit="rad" displayUnit="mrad" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="psid0" valueReference="23" description="Start value of the yaw rate psid" causality="parameter" variability="fixed" unit="rad/s" displayUnit="mrad/s" min="-50.0" max="50.0" start="0.0"/>
    <Float64 name="frame_y" valueReference="30" description="Lateral displacement of the bogie frame at the wheelset" causality="input" variability="continuous" unit="m" displayUnit="mm" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="frame_yd" valueReference="31" description="Lateral velocity of the bogie frame" causality="input" variability="continuous" unit="m/s" displayUnit="mm/s" min="-50.0" max="50.0" start="0.0"/>
    <Float64 name="frame_psi" valueReference="32" description="Yaw angle of the bogie frame" causality="input" variability="continuous" unit="rad" displayUnit="mrad" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="frame_psid" valueReference="33" description="Yaw rate of the bogie frame" causality="input" variability="continuous" unit="rad/s" displayUnit="mrad/s" min="-50.0" max="50.0" start="0.0"/>
    <Float64 name="v" valueReference="34" description="Forward speed of the vehicle" causality="input" variability="continuous" unit="m/s" displayUnit="km/h" min="1.0" max="300.0" start="83.33"/>
    <Float64 name="track_y" valueReference="35" description="Lateral alignment irregularity of the track under the wheelset; the conicity term of eq. (1) sees y - track_y" causality="input" variability="continuous" unit="m" displayUnit="mm" min="-1.0" max="1.0" start="0.0"/>
    <Float64 name="track_yd" valueReference="36" description="Time rate of track_y (v times the rail&apos;s yaw). It does not enter the creep forces: the rail&apos;s lateral velocity and its yaw cancel in the lateral creepage" causality="input" variability="continuous" unit="m/s" displayUnit="mm/s" min="-50.0" max="50.0" start="0.0"/>
    <Float64 name="y" valueReference="40" description="Lateral displacement of the wheelset centre from the track centreline" causality="output" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="yd" valueReference="41" description="Lateral velocity of the wheelset" causality="output" variability="continuous" unit="m/s" displayUnit="mm/s"/>
    <Float64 name="psi" valueReference="42" description="Yaw angle of the wheelset relative to the track" causality="output" variability="continuous" unit="rad" displayUnit="mrad"/>
    <Float64 name="psid" valueReference="43" description="Yaw rate of the wheelset" causality="output" variability="continuous" unit="rad/s" displayUnit="mrad/s"/>
    <Float64 name="Tx" valueReference="44" description="Longitudinal creep force on one wheel, eq. (1)" causality="output" variability="continuous" unit="N" displayUnit="kN"/>
    <Float64 name="Ty" valueReference="45" description="Lateral creep force on one wheel, eq. (1)" causality="output" variability="continuous" unit="N" displayUnit="kN"/>
    <Float64 name="Y" valueReference="46" description="Total lateral wheel-rail force of the wheelset, 2*Ty" causality="output" variability="continuous" unit="N" displayUnit="kN"/>
    <Float64 name="Fx" valueReference="47" description="Force of one longitudinal damper, eq. (4), stroke b*(psi - frame_psi)" causality="output" variability="continuous" unit="N" displayUnit="kN"/>
    <Float64 name="Fy" valueReference="48" description="Force of one lateral damper, eq. (4), stroke y - frame_y" causality="output" variability="continuous" unit="N" displayUnit="kN"/>
    <Float64 name="frame_force_y" valueReference="49" description="Lateral force of the suspension (springs and dampers, both sides) on the frame" causality="output" variability="continuous" unit="N" displayUnit="kN"/>
    <Float64 name="frame_moment_z" valueReference="50" description="Yaw moment of the suspension (springs and dampers, both sides) on the frame" causality="output" variability="continuous" unit="N.m" displayUnit="kN.m"/>
    <Float64 name="E_diss" valueReference="51" description="Energy dissipated by all four dampers since the start" causality="output" variability="continuous" unit="J"/>
    <Float64 name="der(y)" valueReference="52" description="Time derivative of y" causality="local" variability="continuous" unit="m/s" displayUnit="mm/s" derivative="40"/>
    <Float64 name="der(yd)" valueReference="53" description="Time derivative of yd, eq. (3)" causality="local" variability="continuous" unit="m/s2" derivative="41"/>
    <Float64 name="der(psi)" valueReference="54" description="Time derivative of psi" causality="local" variability="continuous" unit="rad/s" displayUnit="mrad/s" derivative="42"/>
    <Float64 name="der(psid)" valueReference="55" description="Time derivative of psid, eq. (3)" causality="local" variability="continuous" unit="rad/s2" derivative="43"/>
    <Float64 name="der(E_diss)" valueReference="56" description="Power dissipated by all four dampers" causality="local" variability="continuous" unit="W" derivative="51"/>
    <Float64 name="v_crit_linear" valueReference="60" description="Critical speed of the linearised system: lowest speed with an eigenvalue of the state matrix in the right half-plane (inf if none up to 2000 m/s, NaN if the eigenvalues cannot be computed for the parameters)" causality="calculatedParameter" variability="tunable" unit="m/s" displayUnit="km/h"/>
    <Float64 name="omega_c" valueReference="61" description="Critical pulsation of the undamped wheelset, eq. (8), with I0z = m0*e^2" causality="calculatedParameter" variability="fixed" unit="rad/s"/>
    <Float64 name="v_c_formula8" valueReference="62" description="Critical speed of the undamped wheelset by eq. (8), full form" causality="calculatedParameter" variability="tunable" unit="m/s" displayUnit="km/h"/>
    <Float64 name="v_c_formula8_approx" valueReference="63" description="Critical speed of the undamped wheelset by eq. (8), approximate form omega_c*sqrt(e*r/lambda)" causality="calculatedParameter" variability="fixed" unit="m/s" displayUnit="km/h"/>
    <Float64 name="switching.damper_y_stroke" valueReference="70" description="Event indicator: the stroke y - frame_y of the lateral dampers, where eq. (4) switches (1 if their nonlinear term a is 0)" causality="local" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="switching.damper_y_rate" valueReference="71" description="Event indicator: the stroke rate of the lateral dampers (1 if a is 0)" causality="local" variability="continuous" unit="m/s" displayUnit="mm/s"/>
    <Float64 name="switching.damper_x_stroke" valueReference="72" description="Event indicator: the stroke b*(psi - frame_psi) of the longitudinal dampers, where eq. (4) switches (1 if their nonlinear term a is 0)" causality="local" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="switching.damper_x_rate" valueReference="73" description="Event indicator: the stroke rate of the longitudinal dampers (1 if a is 0)" causality="local" variability="continuous" unit="m/s" displayUnit="mm/s"/>
    <Float64 name="switching.flange" valueReference="74" description="Event indicator: |y - track_y| - flange_clearance, where the flange force starts (1 without flange, flange_stiffness = 0)" causality="local" variability="continuous" unit="m" displayUnit="mm"/>
    <Float64 name="switching.saturation" valueReference="75" description="Event indicator: u - 3, where the Johnson-Vermeulen cubic reaches the friction limit (1 under the linear creep law)" causality="local" variability="continuous"/>
    <Float64 name="mu" valueReference="80" description="Friction coefficient of the saturated creep law" causality="parameter" variability="fixed" min="0.01" max="2.0" start="0.3"/>
    <Float64 name="flange_stiffness" valueReference="81" description="Lateral stiffness k0 of the flange contact; 0: no flange (the paper); the classic single-wheelset value is 1.823e7 N/m" causality="parameter" variability="fixed" unit="N/m" displayUnit="kN/mm" min="0.0" max="1e18" start="0.0"/>
    <Float64 name="flange_clearance" valueReference="82" description="Lateral clearance delta before the flange touches" causality="parameter" variability="fixed" unit="m" displayUnit="mm" min="0.0" max="0.1" start="0.0091"/>
    <Int32 name="creep_law" valueReference="83" description="Creep law: 0 = linear, eq. (1) (the paper); 1 = saturated, Johnson-Vermeulen on each wheel with normal load Q/2: T = chi*Q*xi*phi(u)/u, u = chi*Q*|xi|/(mu*Q/2), phi = u - u^2/3 + u^3/27 below u = 3 and 1 above" causality="parameter" variability="fixed" min="0" max="1" start="0"/>
    <Float64 name="flange_force" valueReference="90" description="Lateral force of the flange on the wheelset: -k0*(|y_r| - delta)*sgn(y_r) beyond the clearance, y_r = y - track_y" causality="output" variability="continuous" unit="N" displayUnit="kN"/>
    <Float64 name="Y_rate" valueReference="91" description="Time derivative of Y with the inputs held (fmi2GetRealOutputDerivatives of Y when no input rate is set), read with Y to place its peaks between samples" causality="local" variability="continuous" unit="N/s" displayUnit="kN/s"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="40" dependencies="40" dependenciesKind="dependent"/>
    <Output valueReference="41" dependencies="41" dependenciesKind="dependent"/>
    <Output valueReference="42" dependencies="42" dependenciesKind="dependent"/>
    <Output valueReference="43" dependencies="43" dependenciesKind="dependent"/>
    <Output valueReference="44" dependencies="34 35 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="45" dependencies="34 35 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="46" dependencies="34 35 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
    <Output valueReference="47" dependencies="32 33 42 43" dependenciesKind="dependent dependent dependent dependent"/>
    <Output valueReference="48" dependencies="30 31 40 41" dependenciesKind="dependent dependent dependent dependent"/>
    <Output valueReference="49" dependencies="30 31 40 41" dependenciesKind="dependent dependent dependent dependent"/>
    <Output valueReference="50" dependencies="32 33 42 43" dependenciesKind="dependent dependent dependent dependent"/>
    <Output valueReference="51" dependencies="51" dependenciesKind="dependent"/>
    <Output valueReference="90" dependencies="35 40" dependenciesKind="dependent dependent"/>
    <ContinuousStateDerivative valueReference="52" dependencies="41" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="53" dependencies="30 31 34 35 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="54" dependencies="43" dependenciesKind="dependent"/>
    <ContinuousStateDerivative valueReference="55" dependencies="32 33 34 35 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <ContinuousStateDerivative valueReference="56" dependencies="30 31 32 33 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="40" dependencies="20" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="41" dependencies="21" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="42" dependencies="22" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="43" dependencies="23" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="44" dependencies="3 4 5 6 7 20 21 22 23 34 35 80 83" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="45" dependencies="3 4 5 6 7 20 21 22 23 34 35 80 83" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="46" dependencies="3 4 5 6 7 20 21 22 23 34 35 80 83" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="47" dependencies="2 10 11 12 13 14 22 23 32 33" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="48" dependencies="15 16 17 18 19 20 21 30 31" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="49" dependencies="9 15 16 17 18 19 20 21 30 31" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="50" dependencies="2 8 10 11 12 13 14 22 23 32 33" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="51" dependencies="" dependenciesKind=""/>
    <InitialUnknown valueReference="52" dependencies="21" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="53" dependencies="0 3 4 5 6 7 9 15 16 17 18 19 20 21 22 23 30 31 34 35 80 81 82 83" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="54" dependencies="23" dependenciesKind="dependent"/>
    <InitialUnknown valueReference="55" dependencies="1 2 3 4 5 6 7 8 10 11 12 13 14 20 21 22 23 32 33 34 35 80 83" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="56" dependencies="2 10 11 12 13 14 15 16 17 18 19 20 21 22 23 30 31 32 33" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="60" dependencies="0 1 2 3 4 5 6 7 8 9 10 11 12 13 15 16 17 18" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="61" dependencies="0 2 3 8 9" dependenciesKind="dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="62" dependencies="0 2 3 4 5 6 7 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="63" dependencies="0 2 3 4 5 8 9" dependenciesKind="dependent dependent dependent dependent dependent dependent dependent"/>
    <InitialUnknown valueReference="90" dependencies="20 35 81 82" dependenciesKind="dependent dependent dependent dependent"/>
    <EventIndicator valueReference="70" dependencies="30 40" dependenciesKind="dependent dependent"/>
    <EventIndicator valueReference="71" dependencies="31 41" dependenciesKind="dependent dependent"/>
    <EventIndicator valueReference="72" dependencies="32 42" dependenciesKind="dependent dependent"/>
    <EventIndicator valueReference="73" dependencies="33 43" dependenciesKind="dependent dependent"/>
    <EventIndicator valueReference="74" dependencies="35 40" dependenciesKind="dependent dependent"/>
    <EventIndicator valueReference="75" dependencies="34 35 40 41 42 43" dependenciesKind="dependent dependent dependent dependent dependent dependent"/>
  </ModelStructure>
</fmiModelDescription>
